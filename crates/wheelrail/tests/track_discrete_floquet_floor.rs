//! The lateral Floquet root within ≈ 2e-10 of a free-wave pole w_j whose T_j is small
//! (23–25.3 kHz on the reference track, L = 0.6 m; `docs/model/discrete_support.md` §9.2 and
//! §11, "bug fixed"): there |(det A)′| ≈ 5e9 and no f64 w has |det A| ≤ 1e-8 of the terms,
//! so the root is accepted at the rounding floor of w. Truths: the solver succeeds where it
//! failed, the receptances are passive, a warm sweep equals the cold solutions, and H is
//! continuous across the frequencies that failed (a cubic through four neighbours).

use num_complex::Complex64 as C;
use wheelrail::track::discrete::DiscreteTrack;
use wheelrail::track::receptance::RailReceptance;
use wheelrail::Model;

/// |a − b| / |b|.
fn rel(a: C, b: C) -> f64 {
    (a - b).norm() / b.norm()
}

fn entries(r: &RailReceptance) -> [C; 4] {
    [r.h22, r.h33, r.h44, r.h24]
}

/// Im H33, Im H22, Im H44 ≤ 0 and −Im of the lateral 2 × 2 block positive semidefinite.
fn assert_passive(r: &RailReceptance, what: &str) {
    let (a, b, c) = (-r.h22.im, -r.h44.im, -r.h24.im);
    assert!(r.h33.im <= 0.0, "{what} {} Hz H33 {}", r.freq_hz, r.h33);
    assert!(a >= 0.0 && b >= 0.0, "{what} {} Hz: {a} {b}", r.freq_hz);
    assert!(
        a * b - c * c >= -1e-12 * a * b,
        "{what} {} Hz det",
        r.freq_hz
    );
}

/// The frequencies that failed on main 5cad635 (`wheelrail receptance --set
/// support.layout=discrete`, single frequencies and the 11-point log sweep 20–25 kHz).
const FAILED_HZ: [f64; 6] = [
    23020.0,
    23381.211195565542,
    23400.0,
    23459.0,
    24980.0,
    25280.0,
];

/// The 11-point log sweep 20–25 kHz of the CLI (its frequencies as `FrequencyGrid` forms
/// them) and a 20 Hz grid over 23.0–25.3 kHz, above a support and mid-bay: every frequency
/// solves (main: `NoConvergence`, root 1, residual ≈ 1.2e-7 relative), the receptances are
/// passive, and the warm sweep equals the cold solution of each frequency to 1e-10 relative
/// (the tolerance of the sweep tests, `track_discrete.rs`).
#[test]
fn floquet_root_near_a_weakly_coupled_pole_solves_23_to_25_khz() {
    let model = Model::reference();
    let track = DiscreteTrack::new(&model, 0.6).unwrap();
    let (a, b) = (20000f64.ln(), 25000f64.ln());
    let mut log: Vec<f64> = (0..11)
        .map(|i| (a + (i as f64 / 10.0) * (b - a)).exp())
        .collect();
    (log[0], log[10]) = (20000.0, 25000.0);
    let dense: Vec<f64> = (0..=115).map(|i| 23000.0 + 20.0 * i as f64).collect();
    for freqs in [&log, &dense] {
        for x0 in [0.0, 0.3] {
            let warm = track.sweep(freqs, x0).unwrap();
            for (f, w) in freqs.iter().zip(&warm) {
                let cold = track.at(*f, x0).unwrap();
                assert_passive(w, "warm");
                assert_passive(&cold, "cold");
                for (hw, hc) in entries(w).into_iter().zip(entries(&cold)) {
                    assert!(rel(hw, hc) <= 1e-10, "{f} Hz x0 {x0}: warm {hw} cold {hc}");
                }
            }
        }
    }
}

/// Continuity across the failed frequencies: H(f) against the cubic through
/// f(1 ± h), f(1 ± 2h), h = 1e-5 (the cubic's own error there is O(h⁴ f⁴ H⁗) ≪ 1e-9), every
/// entry, above a support and mid-bay, within 1e-9 of max |H| over the four (a root off by
/// more than the rounding floor, or the wrong root, shows as a jump; measured 1.3e-12).
#[test]
fn receptances_are_continuous_across_the_failed_frequencies() {
    let model = Model::reference();
    let track = DiscreteTrack::new(&model, 0.6).unwrap();
    let h = 1e-5;
    let mut worst: f64 = 0.0;
    for f in FAILED_HZ {
        for x0 in [0.0, 0.3] {
            let at = |k: f64| entries(&track.at(f * (1.0 + k * h), x0).unwrap());
            let (m2, m1, c, p1, p2) = (at(-2.0), at(-1.0), at(0.0), at(1.0), at(2.0));
            for e in 0..4 {
                // Lagrange cubic through −2, −1, 1, 2 at 0: (−1, 4, 4, −1)/6.
                let cubic = (-m2[e] + 4.0 * m1[e] + 4.0 * p1[e] - p2[e]) / 6.0;
                let scale = [m2[e], m1[e], p1[e], p2[e]]
                    .iter()
                    .map(|z| z.norm())
                    .fold(0.0, f64::max);
                let d = (c[e] - cubic).norm() / scale;
                worst = worst.max(d);
                assert!(
                    d <= 1e-9,
                    "{f} Hz x0 {x0} entry {e}: {} against {cubic}",
                    c[e]
                );
            }
        }
    }
    eprintln!("worst continuity defect {worst:e}");
}
