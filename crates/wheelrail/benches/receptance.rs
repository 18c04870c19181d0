//! Cost of the rail receptances (docs/model/track.md §4): `Track::at` at one frequency
//! (the full H22, H33, H44, H24 set, from which the 3×3 matrices are assembled) and the
//! one-off `Track::new` (including the c_w calibration).

use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use wheelrail::track::receptance::Track;
use wheelrail::Model;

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
    c.bench_function("vertical H33 1000 Hz", |b| {
        b.iter(|| track.vertical().point_receptance(black_box(1000.0)))
    });
    c.bench_function("Track::new (with c_w calibration)", |b| {
        b.iter(|| Track::new(black_box(&model)))
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
