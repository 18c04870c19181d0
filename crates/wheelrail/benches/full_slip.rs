//! Benchmark of the full-slip (high-spin) law at the reference point of
//! `docs/model/reconstruction/contact.md` §4.3 (K = 51, κ_H = 1, P0 = 50 kN, μ = 0.4, ξ0 = (+1.45e-3,
//! −1.45e-3), ξs = sin(0.071)/0.46): steady forces + exact tangent + linearisation, and the
//! pole-inside case ξy0 = −0.29e-3. Target: well under 50 µs per steady state.
//!
//! The `unwrap`/`expect` calls here cannot be reached by user input: every input is a fixed
//! constant of this file or the embedded reference deck, valid by construction, and a failure
//! would be a failed benchmark run, which is what a panic reports.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use wheelrail::contact::full_slip::{FullSlip, FullSlipInput};
use wheelrail::params::LoadTerm;

fn reference(creepage_y: f64) -> FullSlipInput {
    FullSlipInput {
        semi_axis_x_m: 2.870e-3,
        semi_axis_y_m: 23.08e-3,
        load_n: 50e3,
        friction: 0.4,
        creepage_x: 1.45e-3,
        creepage_y,
        spin_per_m: (0.071f64).sin() / 0.46,
    }
}

fn bench(c: &mut Criterion) {
    for (name, xy) in [
        (
            "full_slip steady+tangent, pole outside (reference)",
            -1.45e-3,
        ),
        (
            "full_slip steady+tangent, pole inside (ξy0 = −0.29e-3)",
            -0.29e-3,
        ),
    ] {
        let inp = reference(xy);
        c.bench_function(name, |bch| {
            bch.iter(|| {
                let fs = FullSlip::new(black_box(inp)).expect("valid input");
                black_box(fs.linearise(LoadTerm::Full))
            })
        });
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
