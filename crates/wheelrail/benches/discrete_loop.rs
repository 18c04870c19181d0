//! Cost of the closed loop per position (issue 11 §5: "as fast as today's"): the deck's
//! Δ and ψ solved at 1000 log-spaced frequencies 20–2500 Hz on receptances computed
//! beforehand (the loop only), for the continuous track with the fixed wheel (today's),
//! discrete supports at mid-span with the fixed wheel (the same 3 × 3 receptance: the same
//! loop), and with the rigid wheelset (the 11-/12-unknown loops, `coupling.md`); single point
//! (high spin) and two-point. Then the bay average of Re W′ end to end (13 positions × 1000,
//! receptances included) beside the continuous response end to end.

use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use wheelrail::case::{Case, ContactModel};
use wheelrail::params::{FrequencyGrid, Spacing, SupportLayout, WheelModel};
use wheelrail::track::layout::RailTrack;
use wheelrail::track::receptance::RailReceptance;
use wheelrail::wheel::RigidWheelset;
use wheelrail::{Complex64, Model, Result};

fn grid() -> Vec<f64> {
    FrequencyGrid {
        start_hz: 20.0,
        stop_hz: 2500.0,
        points: 1000,
        spacing: Spacing::Log,
    }
    .frequencies_hz()
}

fn discrete(rigid: bool) -> Model {
    let mut m = Model::reference();
    m.layout.support = SupportLayout::Discrete;
    m.layout.position_m = 0.3;
    if rigid {
        let mut w = RigidWheelset::coach_920mm();
        w.rolling_radius_m = m.wheel.radius_m;
        m.wheel_model = WheelModel::Rigid(w);
    }
    m
}

/// The loop alone on receptances `rails`; a checksum so nothing is optimised away.
fn loop_only(case: &Case, rails: &[RailReceptance]) -> Result<Complex64> {
    let mut acc = Complex64::new(0.0, 0.0);
    for r in rails {
        let [d, p] = case.solve_deck(r)?;
        acc += d.w_w() + p.w_w();
    }
    Ok(acc)
}

fn must<T>(r: Result<T>) -> T {
    match r {
        Ok(v) => v,
        Err(e) => panic!("bench setup: {e}"),
    }
}

fn bench(c: &mut Criterion) {
    let freqs = grid();
    let cont = Model::reference();
    let cases = [
        ("continuous, fixed wheel", cont),
        ("discrete mid-span, fixed wheel", discrete(false)),
        ("discrete mid-span, rigid wheelset", discrete(true)),
    ];
    let mut g = c.benchmark_group("closed loop 1000 frequencies");
    g.sample_size(20);
    for which in [ContactModel::HighSpin, ContactModel::TwoPoint] {
        for (name, m) in &cases {
            let rails = must(must(RailTrack::new(m)).sweep(&freqs));
            let case = must(Case::new(m, which));
            g.bench_function(format!("{} {name}", which.name()), |b| {
                b.iter(|| loop_only(black_box(&case), black_box(&rails)))
            });
        }
    }
    g.finish();
    let mut g = c.benchmark_group("end to end 1000 frequencies");
    g.sample_size(10);
    let positions: Vec<f64> = (0..13).map(|i| 0.6 * i as f64 / 12.0).collect();
    let rigid = discrete(true);
    g.bench_function("high-spin continuous response (receptances + loop)", |b| {
        b.iter(|| {
            let case = must(Case::new(&cont, ContactModel::HighSpin));
            let rail = must(RailTrack::new(&cont));
            must(case.sweep_rail(&rail, black_box(&freqs))).len()
        })
    });
    g.bench_function(
        "high-spin bay average, 13 positions, rigid wheelset (pool)",
        |b| {
            b.iter(|| {
                let case = must(Case::new(&rigid, ContactModel::HighSpin));
                let rail = must(RailTrack::new(&rigid));
                must(case.bay_average_re_w_w(&rail, black_box(&freqs), black_box(&positions))).len()
            })
        },
    );
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
