//! One position × 1000 log-spaced frequencies (20–2500 Hz) of the rail on discrete supports,
//! the workload of `benches/discrete.rs` (issue 11 §5), repeated `N` times (first argument,
//! default 1), for instruction-count profiles (`valgrind --tool=callgrind`). With a second
//! argument `dump`, prints every receptance of that grid and of a 2000-point log grid
//! 20–3000 Hz at x₀ = 0, L/4, L/2 (full precision), to compare two builds; with `cold`, the same from every frequency solved alone;
//! with `continuous`, the continuous track's `Track::sweep` on both grids (the default model,
//! which a change to the discrete track must leave bit for bit unchanged); with `stability`,
//! the stability reports of the reference deck's three loops (`stability.md`; the crate's LU
//! determinants, which a change to `numerics::linalg` must leave bit for bit unchanged).
//!
//! `cargo run --release -p wheelrail --example discrete_cost -- 1`

use wheelrail::track::discrete::DiscreteTrack;
use wheelrail::track::receptance::Track;
use wheelrail::{Model, Result};

fn log_grid(a: f64, b: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| a * (b / a).powf(i as f64 / (n - 1) as f64))
        .collect()
}

fn main() -> Result<()> {
    let args: Vec<String> = std::env::args().collect();
    let reps: usize = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(1);
    let model = Model::reference();
    let discrete = DiscreteTrack::new(&model, 0.6)?;
    let grid = log_grid(20.0, 2500.0, 1000);
    let mode = args.get(2).map(String::as_str);
    if mode == Some("stability") {
        use wheelrail::case::{ContactModel, SinglePointCase, TwoPointCase};
        use wheelrail::stability::{self, CausalReference};
        let refs = CausalReference::default();
        for which in [ContactModel::LowSpin, ContactModel::HighSpin] {
            let case = SinglePointCase::new(&model, which)?;
            println!(
                "{which:?} {:?}",
                stability::single_point(&case, &refs, 20_000.0)?
            );
        }
        let case = TwoPointCase::new(&model)?;
        println!(
            "two-point {:?}",
            stability::two_point(&case, &refs, 20_000.0)?
        );
        return Ok(());
    }
    if mode == Some("continuous") {
        let track = Track::new(&model)?;
        for g in [grid, log_grid(20.0, 3000.0, 2000)] {
            for r in track.sweep(&g)? {
                println!(
                    "c {:e} {:e} {:e} {:e} {:e} {:e} {:e} {:e} {:e}",
                    r.freq_hz,
                    r.h22.re,
                    r.h22.im,
                    r.h33.re,
                    r.h33.im,
                    r.h44.re,
                    r.h44.im,
                    r.h24.re,
                    r.h24.im
                );
            }
        }
        return Ok(());
    }
    if mode == Some("dump") || mode == Some("cold") {
        for g in [grid, log_grid(20.0, 3000.0, 2000)] {
            let positions = [0.0, 0.15, 0.3];
            let out = if mode == Some("cold") {
                // Every frequency solved alone (no warm start).
                positions
                    .iter()
                    .map(|&x| g.iter().map(|&f| discrete.at(f, x)).collect())
                    .collect::<Result<Vec<Vec<_>>>>()?
            } else {
                discrete.sweep_positions(&g, &positions)?
            };
            for (i, row) in out.iter().enumerate() {
                for r in row {
                    println!(
                        "{i} {:e} {:e} {:e} {:e} {:e} {:e} {:e} {:e} {:e}",
                        r.freq_hz,
                        r.h22.re,
                        r.h22.im,
                        r.h33.re,
                        r.h33.im,
                        r.h44.re,
                        r.h44.im,
                        r.h24.re,
                        r.h24.im
                    );
                }
            }
        }
        return Ok(());
    }
    let mut acc = 0.0;
    for _ in 0..reps {
        let out = discrete.sweep(&grid, 0.0)?;
        acc += out.iter().map(|r| r.h33.norm() + r.h22.norm()).sum::<f64>();
    }
    println!("checksum {acc:.15e}");
    Ok(())
}
