//! Criterion benchmarks of issue 14 §4: one WFE frequency (~1100 DOF section, reduced basis),
//! a 1000-frequency dispersion on 2 cores, the rail build, the wheel modes n = 0…10.
//!
//! The `unwrap`/`expect` calls here cannot be reached by user input: every input is a fixed
//! constant of this file or the embedded reference deck, valid by construction, and a failure
//! would be a failed benchmark run, which is what a panic reports.
use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use wheelrail_fe::rail::{Foundation, Material, RailProfile, RailWfe, RailWfeOptions};
use wheelrail_fe::wheel::{WheelEigensolver, WheelFe, WheelOptions, WheelProfile};

fn rail() -> RailWfe {
    RailWfe::new(
        RailProfile::bs113a(),
        Material::rail_steel(),
        Some(Foundation::soft_pads()),
        RailWfeOptions::default(),
    )
    .unwrap()
}

fn benches(c: &mut Criterion) {
    let w = rail();
    let mut g = c.benchmark_group("wfe");
    g.sample_size(20);
    for f in [100.0, 1000.0, 1750.0] {
        g.bench_function(
            format!(
                "receptance {f} Hz ({} DOF, reduced {})",
                w.n_dof(),
                w.reduced_size()
            ),
            |b| b.iter(|| w.receptance(black_box(f)).unwrap()),
        );
    }
    g.sample_size(10);
    g.bench_function("build (mesh, assembly, reduced basis)", |b| b.iter(rail));
    let freqs: Vec<f64> = (0..1000)
        .map(|i| 20.0 * (250.0f64).powf(i as f64 / 999.0))
        .collect();
    g.bench_function("dispersion 1000 frequencies 20-5000 Hz (rayon)", |b| {
        b.iter(|| w.dispersion(black_box(&freqs)).unwrap())
    });
    // section_fe.md §5.5 / §8: the default subspace iteration and the dense reference in one run.
    for (name, eigensolver) in [
        (
            "wheel modes n = 0..10 (coach 920)",
            WheelEigensolver::Subspace,
        ),
        (
            "wheel modes n = 0..10 (coach 920), dense reference",
            WheelEigensolver::Dense,
        ),
    ] {
        g.bench_function(name, |b| {
            b.iter(|| {
                WheelFe::new(
                    WheelProfile::coach_920(),
                    Material::rail_steel(),
                    WheelOptions {
                        eigensolver,
                        ..WheelOptions::default()
                    },
                )
                .unwrap()
            })
        });
    }
    g.finish();
}

criterion_group!(fe, benches);
criterion_main!(fe);
