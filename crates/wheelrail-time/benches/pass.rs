//! Criterion benchmarks of issue 13 §5: one pass of 1 s at 27.8 m/s with a 10 µs step
//! (resolves 5 kHz), continuous track, full slip and FASTSIM 50 × 50; one wear update.
//!
//! The `unwrap`/`expect` calls here cannot be reached by user input: every input is a fixed
//! constant of this file or the embedded reference deck, valid by construction, and a failure
//! would be a failed benchmark run, which is what a panic reports.
use std::ops::ControlFlow;

use criterion::{criterion_group, criterion_main, Criterion};
use wheelrail::Model;
use wheelrail_time::creep::{FastsimForm, LawKind};
use wheelrail_time::pass::{FastsimIteration, Pass, PassOptions};
use wheelrail_time::rail::{RailFit, RailFitOptions};
use wheelrail_time::roughness::Roughness;
use wheelrail_time::wear::{Corrugation, CorrugationOptions, TrafficClass, WearLaw};

fn spectrum() -> Roughness {
    // A broadband roughness, 20–160 mm, 0 dB re 1 µm per band.
    let bands: Vec<(i32, f64)> = (-17..=-8).map(|n| (n, 0.0)).collect();
    Roughness::from_spectrum(&bands, 4, 1, 66.0).unwrap()
}

fn bench(c: &mut Criterion) {
    // `cargo test --all-targets` runs benchmarks once as tests: keep that run short.
    let full = std::env::args().any(|a| a == "--bench");
    let duration_s = if full { 1.0 } else { 0.002 };
    let m = Model::reference();
    let fit = RailFit::new(&m, RailFitOptions::default()).unwrap();
    let mut g = c.benchmark_group("pass_1s");
    g.sample_size(10);
    // FASTSIM in the forms of time_domain.md §3.5 g (the default `Flat`, and `Strips` in
    // parallel) and in the former one (§3.5 f), for a before/after in the same run;
    // `fastsim_50x50_merged`: the merged step of §3.5 h; `_corrected`: the default form
    // with the `Corrected` iteration of §4.1; `_fused`: the form of §3.5 i, with the chord
    // iteration and with the single evaluation and state shift (`Linearised`, §4.1).
    let fastsim = LawKind::Fastsim { nx: 50, ny: 50 };
    for (name, law, fastsim_form, single) in [
        (
            "full_slip",
            LawKind::FullSlip { tabulated: true },
            FastsimForm::default(),
            FastsimIteration::Chord,
        ),
        (
            "fastsim_50x50",
            fastsim,
            FastsimForm::Flat,
            FastsimIteration::Chord,
        ),
        (
            "fastsim_50x50_merged",
            fastsim,
            FastsimForm::Merged,
            FastsimIteration::Chord,
        ),
        (
            "fastsim_50x50_corrected",
            fastsim,
            FastsimForm::Flat,
            FastsimIteration::Corrected,
        ),
        (
            "fastsim_50x50_fused",
            fastsim,
            FastsimForm::Fused,
            FastsimIteration::Chord,
        ),
        (
            "fastsim_50x50_fused_linearised",
            fastsim,
            FastsimForm::Fused,
            FastsimIteration::Linearised,
        ),
        (
            "fastsim_50x50_parallel_strips",
            fastsim,
            FastsimForm::Strips,
            FastsimIteration::Chord,
        ),
        (
            "fastsim_50x50_buffered",
            fastsim,
            FastsimForm::Buffered,
            FastsimIteration::Chord,
        ),
    ] {
        let pass = Pass::new(
            &m,
            &fit,
            spectrum(),
            PassOptions {
                law,
                step_s: 1e-5,
                duration_s,
                record_every: 10,
                fastsim_form,
                fastsim_iteration: single,
                ..Default::default()
            },
        )
        .unwrap();
        g.bench_function(name, |b| {
            b.iter(|| pass.run(&mut |_| ControlFlow::Continue(())).unwrap())
        });
    }
    g.finish();
    // One update of a wear run (two traffic classes in parallel, 5 m section, 3 m run-in);
    // 10 000 passes as 100 updates cost 100 times this.
    let mut g = c.benchmark_group("wear");
    g.sample_size(10);
    let corr = Corrugation::new(
        &m,
        fit.clone(),
        CorrugationOptions {
            passes: 10_000,
            update_every: 100,
            law: WearLaw::FrictionalWork {
                coefficient_m3_per_j: 1e-14,
            },
            traffic: vec![
                TrafficClass {
                    speed_m_s: 27.8,
                    load_n: 50e3,
                    share: 0.7,
                },
                TrafficClass {
                    speed_m_s: 22.0,
                    load_n: 80e3,
                    share: 0.3,
                },
            ],
            section_length_m: if full { 5.0 } else { 0.05 },
            grid_spacing_m: 1e-3,
            run_in_m: if full { 3.0 } else { 0.0 },
            spectrum_every: 10,
            pass: PassOptions {
                step_s: 1e-5,
                ..Default::default()
            },
            max_relative_update: 0.05,
        },
    )
    .unwrap();
    let st0 = corr.initial_state(&spectrum());
    g.bench_function("update_2_classes", |b| {
        b.iter(|| {
            let mut st = st0.clone();
            corr.update(&mut st).unwrap();
            st
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
