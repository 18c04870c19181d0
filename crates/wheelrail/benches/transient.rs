//! Cost of the brush-model transient factors R_A, R_B (`docs/model/contact.md` §3.5) in
//! each of the three evaluation ranges: Chebyshev (κ = 0.65, the reference state at 1 kHz),
//! quadrature (κ = 12), large-κ expansions (κ = 40, and κ = 2.2e7, i.e. V = 1e-6 m/s at
//! 1 kHz, which took ≈ 20 s by quadrature), and the quadrature itself at κ = 40 for scale.
//!
//! The `unwrap`/`expect` calls here cannot be reached by user input: every input is a fixed
//! constant of this file or the embedded reference deck, valid by construction, and a failure
//! would be a failed benchmark run, which is what a panic reports.

use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use wheelrail::contact::transient::{brush_factors, brush_factors_quadrature};

fn bench(c: &mut Criterion) {
    for (name, kappa) in [
        ("brush_factors κ = 0.65 (Chebyshev)", 0.65),
        ("brush_factors κ = 12 (quadrature)", 12.0),
        ("brush_factors κ = 40 (asymptotic)", 40.0),
        ("brush_factors κ = 2.2e7 (asymptotic)", 2.2e7),
    ] {
        c.bench_function(name, |b| {
            b.iter(|| brush_factors(black_box(kappa)).expect("finite κ"))
        });
    }
    c.bench_function("brush_factors_quadrature κ = 40", |b| {
        b.iter(|| brush_factors_quadrature(black_box(40.0)))
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
