//! Cost of the exact contact law in the core (`docs/model/exact_law.md` §9): one case of
//! `--model exact` at the reference deck (normal solve, steady tangential solve and the
//! Jacobian with its load column on 40 × 40 cells across the patch), its linearised law at
//! one frequency with the brush factors, and Kalker's harmonic factors at one κ from a
//! built table.
//!
//! The `unwrap`/`expect` calls here cannot be reached by user input: every input is a fixed
//! constant of this file or the embedded reference deck, valid by construction, and a failure
//! would be a failed benchmark run, which is what a panic reports.

use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use std::time::Duration;
use wheelrail::case::{ContactModel, SinglePointCase};
use wheelrail::contact::harmonic;
use wheelrail::Model;

fn bench(c: &mut Criterion) {
    let m = Model::reference();
    let mut g = c.benchmark_group("exact_law");
    g.sample_size(10).measurement_time(Duration::from_secs(4));
    g.bench_function("case (normal + steady + Jacobian, 40 cells)", |b| {
        b.iter(|| SinglePointCase::new(black_box(&m), ContactModel::Exact).expect("case"))
    });
    let case = SinglePointCase::new(&m, ContactModel::Exact).expect("case");
    g.bench_function("law at 1 kHz (brush factors)", |b| {
        b.iter(|| case.law(black_box(1000.0)).expect("law"))
    });
    let t = harmonic::table(case.hertz().g, m.material.poisson_ratio, 20).expect("table");
    g.bench_function("Kalker harmonic ratios at κ = 0.65 (table)", |b| {
        b.iter(|| t.ratios(black_box(0.65)).expect("ratios"))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
