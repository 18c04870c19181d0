//! Speed of the exact contact solver (`exact_contact.md` §8, issue 12 §4).
//!
//! The `unwrap`/`expect` calls here cannot be reached by user input: every input is a fixed
//! constant of this file or the embedded reference deck, valid by construction, and a failure
//! would be a failed benchmark run, which is what a panic reports.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use std::hint::black_box;
use std::time::Duration;
use wheelrail_contact::*;

const A_M: f64 = 2.8701659150166883e-3;
const B_M: f64 = 23.07766405225811e-3;
const GAP: Gap = Gap::Quadratic {
    coeff_x_per_m: 1.0869565217391304,
    coeff_y_per_m: 0.042625745950554135,
};
const CREEP: Creepage = Creepage {
    xi_x: 1.45e-3,
    xi_y: -1.45e-3,
    spin_per_m: 0.15421818086979738,
};

fn material() -> Material {
    Material::from_young(207e9, 0.3).expect("valid material")
}

fn reference(n: usize) -> (Solver, NormalSolution) {
    let grid = Grid::covering(A_M, B_M, n, n, 0.05).expect("grid");
    let solver = Solver::new(grid, material());
    let normal = solver
        .normal(&GAP, NormalLoad::Load(50e3), &NormalOptions::default())
        .expect("normal");
    (solver, normal)
}

fn fft_product(c: &mut Criterion) {
    let mut g = c.benchmark_group("tangential_product");
    g.sample_size(20).measurement_time(Duration::from_secs(2));
    for n in [20usize, 40, 80, 160, 200] {
        let grid = Grid::covering(A_M, B_M, n, n, 0.05).expect("grid");
        let solver = Solver::new(grid.clone(), material());
        let px: Vec<f64> = (0..grid.len()).map(|k| (k % 7) as f64).collect();
        let py: Vec<f64> = (0..grid.len()).map(|k| (k % 5) as f64).collect();
        g.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, _| {
            b.iter(|| solver.tangential_displacement_m(black_box(&px), black_box(&py)))
        });
    }
    g.finish();
}

fn solves(c: &mut Criterion) {
    let mut g = c.benchmark_group("reference_40x40");
    g.sample_size(10).measurement_time(Duration::from_secs(4));
    let (solver, normal) = reference(40);
    let to = TangentialOptions::default();
    g.bench_function("normal", |b| {
        b.iter(|| {
            solver.normal(
                black_box(&GAP),
                NormalLoad::Load(50e3),
                &NormalOptions::default(),
            )
        })
    });
    g.bench_function("steady_tangential", |b| {
        b.iter(|| {
            solver.tangential(
                &normal,
                Tangential::Rolling(black_box(CREEP)),
                0.4,
                &to,
                None,
            )
        })
    });
    g.bench_function("linear_theory", |b| {
        b.iter(|| {
            solver.tangential(
                &normal,
                Tangential::Rolling(black_box(Creepage {
                    xi_x: 1e-4,
                    ..Creepage::default()
                })),
                f64::INFINITY,
                &to,
                None,
            )
        })
    });
    let problem = SteadyProblem {
        gap: GAP,
        load_n: 50e3,
        creepage: CREEP,
        friction: 0.4,
    };
    let state = solver
        .steady_rolling(&problem, &NormalOptions::default(), &to)
        .expect("state");
    g.bench_function("jacobian", |b| {
        b.iter(|| solver.jacobian(black_box(&state), &to))
    });
    g.finish();
}

criterion_group!(benches, fft_product, solves);
criterion_main!(benches);
