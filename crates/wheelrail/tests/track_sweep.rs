//! `Track::sweep` (warm-started lateral roots, docs/model/track.md "Performance") against
//! `Track::at` frequency by frequency.
//!
//! - reference (soft-pad), hard-pad and lightly damped decks: ≤ 1e-10 relative on H22,
//!   H24, H44 and H33 bit for bit, on a 1000-point log grid and on fine grids through the
//!   47/130 Hz and 1650 Hz cut-ons;
//! - unsorted, reversed and repeated frequencies, a single frequency, a coarse grid (all
//!   cold starts: bit for bit), an empty grid, invalid frequencies;
//! - the warm start is really used;
//! - a wide set of extreme decks as a sanity check (no mis-selected root).

use num_complex::Complex64;
use wheelrail::params::{pad_stiffness_n_per_m2, PadKind, PadRotationLaw, WebCalibration};
use wheelrail::track::lateral_torsional::RootTracker;
use wheelrail::track::receptance::{RailReceptance, Track};
use wheelrail::{Error, Model};

fn with_pads(mut m: Model, pad: PadKind) -> Model {
    let (kz, ky) = pad_stiffness_n_per_m2(pad);
    m.support.pad = pad;
    m.support.pad_vertical_stiffness_n_per_m2 = kz;
    m.support.pad_lateral_stiffness_n_per_m2 = ky;
    m
}

/// Reference (soft pads), hard pads, and the reference with η_r = η_p = 1e-3.
fn decks() -> Vec<(&'static str, Track)> {
    let mut light = Model::reference();
    light.rail.loss_factor = 1e-3;
    light.support.pad_loss_factor = 1e-3;
    [
        ("reference", Model::reference()),
        ("hard pads", with_pads(Model::reference(), PadKind::Hard)),
        ("lightly damped", light),
    ]
    .into_iter()
    .map(|(n, m)| (n, Track::new(&m).unwrap()))
    .collect()
}

fn log_grid(a: f64, b: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| a * (b / a).powf(i as f64 / (n - 1) as f64))
        .collect()
}

fn lin_grid(a: f64, b: f64, step: f64) -> Vec<f64> {
    let n = ((b - a) / step).round() as usize;
    (0..=n).map(|i| a + step * i as f64).collect()
}

fn rel(a: Complex64, b: Complex64) -> f64 {
    (a - b).norm() / b.norm()
}

/// Worst relative difference of H22, H24, H44 between `sweep` and `at` over the grid;
/// H33 and the frequency must agree exactly.
fn worst_vs_at(t: &Track, grid: &[f64], what: &str) -> f64 {
    let s = t.sweep(grid).unwrap();
    assert_eq!(s.len(), grid.len(), "{what}");
    let mut worst: f64 = 0.0;
    for (r, &f) in s.iter().zip(grid) {
        let a = t.at(f).unwrap();
        assert_eq!(r.freq_hz.to_bits(), f.to_bits(), "{what}: frequency order");
        assert_eq!(r.h33, a.h33, "{what} {f} Hz: H33");
        for (x, y) in [(r.h22, a.h22), (r.h24, a.h24), (r.h44, a.h44)] {
            worst = worst.max(rel(x, y));
        }
    }
    worst
}

#[test]
fn sweep_equals_at_on_the_log_grid() {
    let grid = log_grid(20.0, 2500.0, 1000);
    for (name, t) in decks() {
        let w = worst_vs_at(&t, &grid, name);
        assert!(w <= 1e-10, "{name}: sweep vs at {w:e}");
    }
}

#[test]
fn sweep_equals_at_through_the_cut_ons() {
    // Soft: 47.2, 129.7, 1650 Hz; hard: 76.5, 221.0, 1687.8 Hz (track.md §3.8). Fine
    // linear grids through all of them, hitting 1650 Hz exactly.
    let grids = [
        lin_grid(40.0, 140.0, 0.25),
        lin_grid(60.0, 240.0, 0.25),
        lin_grid(1600.0, 1700.0, 0.1),
        vec![1649.9, 1650.0, 1650.0, 1650.1, 1687.75, 1687.8],
    ];
    for (name, t) in decks() {
        for g in &grids {
            let w = worst_vs_at(&t, g, name);
            assert!(w <= 1e-10, "{name}, {}–{} Hz: {w:e}", g[0], g[g.len() - 1]);
        }
    }
}

#[test]
fn unsorted_reversed_and_repeated_frequencies() {
    let grid = log_grid(20.0, 2500.0, 400);
    // A fixed permutation (multiplicative step coprime to 400), then repeats.
    let mut shuffled: Vec<f64> = (0..400).map(|i| grid[(i * 157) % 400]).collect();
    shuffled.extend_from_slice(&[1000.0, 1000.0, 1000.0, 47.2, 47.2]);
    let mut reversed = grid.clone();
    reversed.reverse();
    let mut zigzag = Vec::new();
    for w in grid.windows(2) {
        zigzag.extend_from_slice(&[w[1], w[0], w[1]]);
    }
    for (name, t) in decks() {
        for (g, what) in [
            (&shuffled, "shuffled"),
            (&reversed, "reversed"),
            (&zigzag, "zigzag"),
        ] {
            let w = worst_vs_at(&t, g, name);
            assert!(w <= 1e-10, "{name} {what}: {w:e}");
        }
    }
}

#[test]
fn single_frequency_coarse_grid_and_empty_grid_are_at_itself() {
    for (name, t) in decks() {
        // Nothing to warm-start from: the cold path, bit for bit.
        for f in [20.0, 47.2, 1650.0, 2500.0] {
            assert_eq!(t.sweep(&[f]).unwrap(), vec![t.at(f).unwrap()], "{name} {f}");
        }
        // Steps of a factor 1.29 > RootTracker::MAX_WARM_RATIO: every frequency cold.
        let coarse = log_grid(20.0, 2500.0, 20);
        assert!(coarse[1] / coarse[0] > RootTracker::MAX_WARM_RATIO);
        let at: Vec<RailReceptance> = coarse.iter().map(|&f| t.at(f).unwrap()).collect();
        assert_eq!(t.sweep(&coarse).unwrap(), at, "{name} coarse");
        assert!(t.sweep(&[]).unwrap().is_empty());
    }
}

#[test]
fn the_warm_start_is_used() {
    let grid = log_grid(20.0, 2500.0, 1000);
    for (name, t, min_warm) in [
        ("reference", Track::new(&Model::reference()).unwrap(), 900),
        (
            "hard pads",
            Track::new(&with_pads(Model::reference(), PadKind::Hard)).unwrap(),
            990,
        ),
    ] {
        let mut tracker = RootTracker::new();
        for &f in &grid {
            let r = t.at_tracked(f, &mut tracker).unwrap();
            assert_eq!(r.h33, t.at(f).unwrap().h33);
        }
        assert_eq!(tracker.warm_starts() + tracker.cold_starts(), grid.len());
        assert!(
            tracker.warm_starts() >= min_warm,
            "{name}: only {} warm starts",
            tracker.warm_starts()
        );
    }
}

#[test]
fn invalid_frequencies_fail_like_at() {
    let t = Track::new(&Model::reference()).unwrap();
    for bad in [0.0, -5.0, f64::NAN, f64::INFINITY] {
        assert!(matches!(t.at(bad), Err(Error::InvalidParameter { .. })));
        let r = t.sweep(&[100.0, 101.0, bad, 102.0]);
        assert!(
            matches!(r, Err(Error::InvalidParameter { .. })),
            "{bad}: {r:?}"
        );
        // sweep_into keeps the frequencies before the failing one.
        let mut out = vec![t.at(7.0).unwrap(); 3];
        assert!(t.sweep_into(&[100.0, 101.0, bad], &mut out).is_err());
        assert_eq!(out.len(), 2);
        assert_eq!(out[0], t.at(100.0).unwrap());
    }
    // sweep_into reuses the vector: cleared first.
    let mut out = vec![t.at(7.0).unwrap(); 5];
    t.sweep_into(&[300.0, 301.0], &mut out).unwrap();
    assert_eq!(out.len(), 2);
}

#[test]
fn extreme_decks_sanity() {
    // Pads ×0.1…×10, undamped or η = 0.3, soft or stiff web, both roll laws, 2–6000 Hz.
    // Where the matrix Newton polish of `Track::at` decides on a root whose det Z is at the
    // rounding-noise level, `at` itself moves by up to ~2e-8 under a one-ulp change of the
    // frequency on these decks (track.md "Performance"), so this is a sanity bound only:
    // a mis-selected or lost root would differ by O(1).
    for kp in [0.1, 10.0] {
        for eta in [0.0, 0.3] {
            for cw in [0.3, 3.0] {
                for law in [PadRotationLaw::Uniform, PadRotationLaw::EdgeSprings] {
                    let mut m = Model::reference();
                    m.support.pad_vertical_stiffness_n_per_m2 *= kp;
                    m.support.pad_lateral_stiffness_n_per_m2 *= kp;
                    m.rail.loss_factor = eta;
                    m.support.pad_loss_factor = eta;
                    m.support.pad_rotation_law = law;
                    m.rail.web_calibration = WebCalibration::Factor(cw);
                    let t = Track::new(&m).unwrap();
                    let w = worst_vs_at(&t, &log_grid(2.0, 6000.0, 1500), "extreme");
                    assert!(w <= 1e-6, "kp×{kp} η={eta} c_w={cw} {law:?}: {w:e}");
                }
            }
        }
    }
}
