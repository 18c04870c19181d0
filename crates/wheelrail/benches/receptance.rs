//! Cost of the rail receptances (docs/model/track.md §4 and "Performance"): `Track::at` at
//! one frequency (the full H22, H33, H44, H24 set, from which the 3×3 matrices are
//! assembled); a 1000-point log grid 20–2500 Hz on the reference (soft-pad) deck, once as
//! one `at` per frequency and once as `Track::sweep` (warm-started roots; also
//! `sweep_into` a reused vector); and the one-off `Track::new` (including the c_w
//! calibration). Divide the grid times by 1000 for the cost per frequency.

use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use wheelrail::track::receptance::Track;
use wheelrail::Model;

/// `n` log-spaced frequencies from `a` to `b` (Hz), ascending.
fn log_grid(a: f64, b: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| a * (b / a).powf(i as f64 / (n - 1) as f64))
        .collect()
}

fn bench(c: &mut Criterion) {
    let model = Model::reference();
    let track = match Track::new(&model) {
        Ok(t) => t,
        Err(e) => panic!("reference track: {e}"),
    };
    c.bench_function("Track::at 1000 Hz (3x3 at offset)", |b| {
        b.iter(|| {
            let r = track.at(black_box(1000.0));
            r.map(|r| r.at_offset(black_box(4.83e-3)))
        })
    });
    c.bench_function("Track::at 1650 Hz", |b| {
        b.iter(|| track.at(black_box(1650.0)))
    });
    c.bench_function("Track::at 100 Hz", |b| {
        b.iter(|| track.at(black_box(100.0)))
    });
    let grid = log_grid(20.0, 2500.0, 1000);
    c.bench_function("Track::at x 1000 log 20-2500 Hz", |b| {
        b.iter(|| {
            black_box(&grid)
                .iter()
                .map(|&f| track.at(f))
                .collect::<Result<Vec<_>, _>>()
        })
    });
    c.bench_function("Track::sweep 1000 log 20-2500 Hz", |b| {
        b.iter(|| track.sweep(black_box(&grid)))
    });
    let mut out = Vec::with_capacity(grid.len());
    c.bench_function("Track::sweep_into 1000 log 20-2500 Hz", |b| {
        b.iter(|| track.sweep_into(black_box(&grid), &mut out))
    });
    c.bench_function("vertical H33 1000 Hz", |b| {
        b.iter(|| track.vertical().point_receptance(black_box(1000.0)))
    });
    c.bench_function("Track::new (with c_w calibration)", |b| {
        b.iter(|| Track::new(black_box(&model)))
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
