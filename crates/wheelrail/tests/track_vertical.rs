//! Vertical rail receptance H33 (docs/model/track.md §2): independent checks.
//!
//! - static limit against the Euler beam on a Winkler foundation, H = β/(2 s₀);
//! - Euler–Bernoulli limit of the Timoshenko solution against 1/(8E*Iβ³);
//! - a numerical Fourier integral of the k-domain receptance (no roots involved);
//! - the test vectors and extrema of track.md §2.4 (η_r = 0).

use num_complex::Complex64;
use std::f64::consts::PI;
use wheelrail::params::{pad_stiffness_n_per_m2, BeamTheory, PadKind};
use wheelrail::track::receptance::Track;
use wheelrail::track::vertical::VerticalProperties;
use wheelrail::Model;

fn c(re: f64, im: f64) -> Complex64 {
    Complex64::new(re, im)
}

fn rel(a: Complex64, b: Complex64) -> f64 {
    (a - b).norm() / b.norm()
}

/// Reference deck with η_r = 0 and the given pads and sleeper mass (track.md §2.4).
fn deck(pad: PadKind, sleeper: f64) -> Model {
    let mut m = Model::reference();
    m.rail.loss_factor = 0.0;
    let (kz, ky) = pad_stiffness_n_per_m2(pad);
    m.support.pad = pad;
    m.support.pad_vertical_stiffness_n_per_m2 = kz;
    m.support.pad_lateral_stiffness_n_per_m2 = ky;
    m.support.sleeper_mass_kg_per_m = sleeper;
    m
}

fn props(m: &Model) -> VerticalProperties {
    VerticalProperties::from_params(&m.rail, &m.material, &m.support).unwrap()
}

/// Closed-form Euler–Bernoulli point receptance on a (complex) Winkler foundation,
/// H = 1/(8 E*I β³), β = ((s − mω²)/(4E*I))^{1/4} (principal branch, Re β > 0).
fn euler_winkler(p: &VerticalProperties, f: f64) -> Complex64 {
    let w = 2.0 * PI * f;
    let d = p.support_stiffness(w) - p.mass_kg_per_m * w * w;
    let beta = (d / (4.0 * p.bending_stiffness_nm2)).powf(0.25);
    1.0 / (8.0 * p.bending_stiffness_nm2 * beta * beta * beta)
}

#[test]
fn static_limit_matches_beam_on_elastic_foundation() {
    let mut m = Model::reference();
    m.rail.loss_factor = 0.0;
    m.support.pad_loss_factor = 0.0;
    m.support.ballast_loss_factor = 0.0;
    let kz1 = m.support.pad_vertical_stiffness_n_per_m2;
    let kz2 = m.support.ballast_stiffness_n_per_m2;
    let s0 = kz1 * kz2 / (kz1 + kz2);
    let ei = m.material.youngs_modulus_pa * m.rail.second_moment_vertical_m4;
    let beta = (s0 / (4.0 * ei)).powf(0.25);
    let h_static = beta / (2.0 * s0);

    m.rail.beam_theory = BeamTheory::EulerBernoulli;
    let h_eb = props(&m).point_receptance(1e-3).unwrap();
    assert!(
        rel(h_eb, c(h_static, 0.0)) < 1e-8,
        "EB static {h_eb} vs {h_static}"
    );

    // Timoshenko: to first order in ε = √(s₀EI)/κGA the static shear correction is
    // δH/H = (3/4)ε (expand W(k) = (1 + g k²)/(EI k⁴ + s₀ g k² + s₀), g = EI/κGA, to O(g)
    // and use ∫k²/(a k⁴ + s)dk = π/(√2 a^{3/4} s^{1/4})); the remainder is O(ε²).
    m.rail.beam_theory = BeamTheory::Timoshenko;
    for kappa_scale in [1.0, 10.0] {
        let mut mk = m;
        mk.rail.shear_coefficient_vertical *= kappa_scale;
        let kga = mk.rail.shear_coefficient_vertical
            * mk.material.shear_modulus_pa()
            * (mk.rail.mass_kg_per_m / mk.material.density_kg_per_m3);
        let eps = (s0 * ei).sqrt() / kga;
        let h_t = props(&mk).point_receptance(1e-3).unwrap();
        let excess = h_t.re / h_static - 1.0;
        assert!(
            (excess - 0.75 * eps).abs() < eps * eps,
            "κ×{kappa_scale}: excess {excess} vs (3/4)ε = {}",
            0.75 * eps
        );
        assert!(h_t.im.abs() < 1e-12 * h_t.re);
    }
}

#[test]
fn euler_bernoulli_limit_of_timoshenko() {
    let m = Model::reference();
    let mut p = props(&m);
    let kga = p.shear_stiffness_n.unwrap();
    p.shear_stiffness_n = Some(kga * 1e7);
    p.rotary_inertia_kg_m = 0.0;
    let mut eb = m;
    eb.rail.beam_theory = BeamTheory::EulerBernoulli;
    let peb = props(&eb);
    for &f in &[20.0, 100.0, 184.0, 500.0, 1000.0, 3000.0] {
        let exact = euler_winkler(&p, f);
        let h_lim = p.point_receptance(f).unwrap();
        let h_eb = peb.point_receptance(f).unwrap();
        assert!(
            rel(h_eb, exact) < 1e-10,
            "EB option at {f} Hz: {h_eb} vs {exact}"
        );
        assert!(
            rel(h_lim, exact) < 1e-5,
            "Timoshenko limit at {f} Hz: {h_lim} vs {exact}"
        );
    }
    // And the real Timoshenko beam differs visibly at high frequency (shear, rotary inertia).
    let full = props(&m);
    assert!(
        rel(
            full.point_receptance(3000.0).unwrap(),
            euler_winkler(&full, 3000.0)
        ) > 0.05
    );
}

/// (1/2π)∫ W(k) e^{−ikx} dk with W = a22/det of track.md §2.2's 2×2 matrix, by composite
/// Simpson on k ≥ 0 (W is even) plus the analytic tail 2/(κG*A·K) at x = 0.
fn fourier_integral(p: &VerticalProperties, f: f64, x: f64) -> Complex64 {
    let w = 2.0 * PI * f;
    let kga = p.shear_stiffness_n.unwrap();
    let ei = p.bending_stiffness_nm2;
    let rot = p.rotary_inertia_kg_m * w * w;
    let s = p.support_stiffness(w);
    let wk = |k: f64| {
        let a11 = kga * k * k - p.mass_kg_per_m * w * w + s;
        let a22 = ei * k * k + kga - rot;
        let det = a11 * a22 - kga * kga * k * k;
        a22 / det * (k * x).cos()
    };
    let simpson = |a: f64, b: f64, n: usize| {
        let h = (b - a) / n as f64;
        let mut acc = wk(a) + wk(b);
        for i in 1..n {
            let wgt = if i % 2 == 1 { 4.0 } else { 2.0 };
            acc += wgt * wk(a + i as f64 * h);
        }
        acc * h / 3.0
    };
    let kmax = 4000.0;
    let mut integral = simpson(0.0, 40.0, 400_000) + simpson(40.0, kmax, 400_000);
    if x == 0.0 {
        integral += 1.0 / (kga * kmax);
    }
    integral / PI
}

#[test]
fn residue_sum_matches_numerical_fourier_integral() {
    let mut m = Model::reference();
    m.rail.loss_factor = 0.05;
    let p = props(&m);
    for &(f, x) in &[(100.0, 0.0), (1000.0, 0.0), (1000.0, 0.7), (2500.0, 0.0)] {
        let num = fourier_integral(&p, f, x);
        let h = p.transfer_receptance(f, x).unwrap();
        assert!(
            rel(h, num) < 2e-4,
            "f={f} x={x}: residues {h} vs integral {num}"
        );
    }
}

#[test]
fn transfer_receptance_is_even_and_decays() {
    let t = Track::new(&Model::reference()).unwrap();
    let h0 = t.at(500.0).unwrap().h33;
    assert!(rel(t.vertical_transfer(500.0, 0.0).unwrap(), h0) < 1e-14);
    let a = t.vertical_transfer(500.0, 1.3).unwrap();
    let b = t.vertical_transfer(500.0, -1.3).unwrap();
    assert!(rel(a, b) < 1e-14);
    // Both waves are evanescent-dominated at 100 Hz (|Im k| ≥ 0.38/m): e^{−7.6} at 20 m.
    let h100 = t.at(100.0).unwrap().h33;
    assert!(t.vertical_transfer(100.0, 20.0).unwrap().norm() < 1e-3 * h100.norm());
    assert!(t.vertical_transfer(500.0, f64::NAN).is_err());
}

#[test]
fn wavenumber_test_vectors_of_track_md_2_4() {
    // (f, m_s, s, k1, k2, H33); rows without s or k have them as None.
    type Row = (
        f64,
        f64,
        Option<Complex64>,
        Option<[Complex64; 2]>,
        Complex64,
    );
    let rows: [Row; 5] = [
        (
            100.0,
            150.0,
            Some(c(3.588e6, 2.453e7)),
            Some([c(1.5667, -0.3773), c(-0.3512, -1.5294)]),
            c(-1.0957e-9, -1.8617e-8),
        ),
        (100.0, 75.0, None, None, c(3.6186e-9, -3.4057e-8)),
        (
            1000.0,
            150.0,
            None,
            Some([c(5.2042, -0.0091), c(-0.0048, -4.0096)]),
            c(-3.7532e-10, -7.1612e-10),
        ),
        (
            1000.0,
            75.0,
            None,
            Some([c(5.2042, -0.0091), c(-0.0048, -4.0096)]),
            c(-3.7532e-10, -7.1612e-10),
        ),
        (
            2000.0,
            150.0,
            None,
            Some([c(8.2552, -0.0040), c(-0.0011, -4.8430)]),
            c(-8.8287e-11, -3.1868e-10),
        ),
    ];
    for (f, ms, s, k, h) in rows {
        let p = props(&deck(PadKind::Soft, ms));
        let waves = p.waves(f).unwrap();
        if let Some(s) = s {
            assert!(rel(p.support_stiffness(2.0 * PI * f), s) < 5e-3);
        }
        if let Some(k) = k {
            for kk in k {
                let best = waves
                    .wavenumbers_per_m
                    .iter()
                    .map(|&x| (x - kk).norm() / kk.norm())
                    .fold(f64::INFINITY, f64::min);
                assert!(
                    best < 5e-3,
                    "f={f} m_s={ms}: k {kk} not found in {:?}",
                    waves.wavenumbers_per_m
                );
            }
            for kk in waves.wavenumbers_per_m {
                assert!(kk.im < 0.0);
            }
        }
        let got = waves.point_receptance();
        assert!(rel(got, h) < 5e-3, "f={f} m_s={ms}: H33 {got} vs {h}");
    }
}

#[test]
fn magnitude_phase_and_contact_force_table_of_track_md_2_4() {
    // f, soft |H|, phase°, P′, hard |H|, phase°, P′ (P′ = Δ/(H33 + 1/k_H)).
    let table: [(f64, f64, f64, f64, f64, f64, f64); 11] = [
        (50.0, 2.56e-8, -21.0, 192.0, 1.72e-8, -23.0, 285.0),
        (100.0, 3.43e-8, -84.0, 146.0, 2.52e-8, -71.0, 197.0),
        (150.0, 1.15e-8, -108.0, 438.0, 1.01e-8, -114.0, 503.0),
        (184.0, 8.13e-9, -92.0, 615.0, 6.12e-9, -116.0, 841.0),
        (250.0, 9.20e-9, -112.0, 552.0, 2.84e-9, -104.0, 1810.0),
        (286.0, 6.66e-9, -122.0, 775.0, 2.18e-9, -82.0, 2196.0),
        (400.0, 3.37e-9, -126.0, 1590.0, 5.13e-9, -71.0, 946.0),
        (500.0, 2.31e-9, -125.0, 2391.0, 3.41e-9, -114.0, 1536.0),
        (1000.0, 8.09e-10, -118.0, 6967.0, 8.55e-10, -117.0, 6581.0),
        (2000.0, 3.31e-10, -105.0, 10867.0, 3.34e-10, -106.0, 10831.0),
        (3000.0, 2.13e-10, -98.0, 11292.0, 2.14e-10, -98.0, 11286.0),
    ];
    let kh = 2.38e9;
    let delta = 5e-6;
    let soft = props(&deck(PadKind::Soft, 75.0));
    let hard = props(&deck(PadKind::Hard, 75.0));
    for (f, ms, ps, fs, mh, ph, fh) in table {
        for (p, mag, phase, force) in [(&soft, ms, ps, fs), (&hard, mh, ph, fh)] {
            let h = p.point_receptance(f).unwrap();
            assert!(
                (h.norm() - mag).abs() / mag < 5e-3,
                "f={f}: |H33| {} vs {mag}",
                h.norm()
            );
            assert!(
                (h.arg().to_degrees() - phase).abs() < 1.0,
                "f={f}: phase {} vs {phase}",
                h.arg().to_degrees()
            );
            let pf = (delta / (h + 1.0 / kh)).norm();
            assert!(
                (pf - force).abs() / force < 5e-3,
                "f={f}: P′ {pf} vs {force}"
            );
        }
    }
}

/// Local extrema (Hz) of `g` on a 0.5 Hz grid from 20 to 3000 Hz.
fn extrema(p: &VerticalProperties, g: impl Fn(Complex64) -> f64) -> (Vec<f64>, Vec<f64>) {
    let fs: Vec<f64> = (40..=6000).map(|i| 0.5 * i as f64).collect();
    let v: Vec<f64> = fs
        .iter()
        .map(|&f| g(p.point_receptance(f).unwrap()))
        .collect();
    let mut max = vec![];
    let mut min = vec![];
    for i in 1..v.len() - 1 {
        if v[i] > v[i - 1] && v[i] >= v[i + 1] {
            max.push(fs[i]);
        }
        if v[i] < v[i - 1] && v[i] <= v[i + 1] {
            min.push(fs[i]);
        }
    }
    (max, min)
}

fn assert_close(found: &[f64], expected: &[f64], tol: f64, what: &str) {
    assert_eq!(
        found.len(),
        expected.len(),
        "{what}: found {found:?}, expected {expected:?}"
    );
    for (a, b) in found.iter().zip(expected) {
        assert!(
            (a - b).abs() <= tol,
            "{what}: found {found:?}, expected {expected:?}"
        );
    }
}

#[test]
fn peaks_and_antiresonances_of_track_md_2_4() {
    let kh = 2.38e9;
    let pforce = |h: Complex64| (5e-6 / (h + 1.0 / kh)).norm();
    // (pads, m_s, |H33| maxima, |H33| minima, P′ maximum)
    let cases: [(PadKind, f64, [f64; 2], f64, f64); 4] = [
        (PadKind::Soft, 75.0, [88.5, 227.0], 185.0, 184.0),
        (PadKind::Hard, 75.0, [95.0, 415.0], 291.0, 285.5),
        (PadKind::Soft, 150.0, [73.5, 187.0], 134.0, 133.5),
        (PadKind::Hard, 150.0, [76.5, 359.0], 209.5, 205.5),
    ];
    for (pad, ms, hmax, hmin, pmax) in cases {
        let p = props(&deck(pad, ms));
        let what = format!("{pad:?} m_s={ms}");
        let (mx, mn) = extrema(&p, |h| h.norm());
        assert_close(&mx, &hmax, 1.0, &format!("{what} |H33| maxima"));
        assert_close(&mn, &[hmin], 1.0, &format!("{what} |H33| minima"));
        let (pmx, _) = extrema(&p, pforce);
        assert_close(&pmx, &[pmax], 1.0, &format!("{what} P′ maximum"));
    }
}

#[test]
fn passivity_and_continuity() {
    for pad in [PadKind::Soft, PadKind::Hard] {
        let mut m = Model::reference();
        let (kz, ky) = pad_stiffness_n_per_m2(pad);
        m.support.pad_vertical_stiffness_n_per_m2 = kz;
        m.support.pad_lateral_stiffness_n_per_m2 = ky;
        let p = props(&m);
        for i in 0..=2980 {
            let f = 20.0 + i as f64;
            assert!(
                p.point_receptance(f).unwrap().im < 0.0,
                "{pad:?}: Im H33 ≥ 0 at {f} Hz"
            );
        }
        // 0.5 Hz grid: each point within the smooth variation of its neighbours.
        for (a, b) in [(100.0, 200.0), (1550.0, 1750.0)] {
            let n = ((b - a) / 0.5) as usize;
            let h: Vec<Complex64> = (0..=n)
                .map(|i| p.point_receptance(a + 0.5 * i as f64).unwrap())
                .collect();
            for i in 1..n {
                let second = (h[i] - 0.5 * (h[i - 1] + h[i + 1])).norm();
                assert!(
                    second < 1e-3 * h[i].norm(),
                    "{pad:?}: kink at {} Hz",
                    a + 0.5 * i as f64
                );
            }
        }
    }
}

#[test]
fn vertical_cut_on_frequencies() {
    // Two-mass chain rail–pad–sleeper–ballast at k = 0. With m_s → 0 the single
    // frequency is √(s₀/m_r)/2π.
    let mut m = Model::reference();
    m.support.sleeper_mass_kg_per_m = 0.0;
    let t = Track::new(&m).unwrap();
    let s0: f64 = 25e6;
    let f = (s0 / 56.0).sqrt() / (2.0 * PI);
    let fc = t.vertical_cut_on_frequencies_hz();
    assert!((fc[0] - f).abs() < 1e-9 * f && (fc[1] - f).abs() < 1e-9 * f);
    let t = Track::new(&Model::reference()).unwrap();
    let [lo, hi] = t.vertical_cut_on_frequencies_hz();
    // Rayleigh bounds: lo ≤ the quotient of the rigid mode (1, 1), √(k_z2/(m_r+m_s)) = 98 Hz;
    // hi ≥ the quotient of (0, 1), √((k_z1+k_z2)/m_s) = 184 Hz.
    assert!(lo < 98.5 && hi > 184.0, "{lo} {hi}");
}

#[test]
fn bad_frequency_is_an_error() {
    let t = Track::new(&Model::reference()).unwrap();
    assert!(t.at(0.0).is_err());
    assert!(t.at(-5.0).is_err());
    assert!(t.at(f64::INFINITY).is_err());
}
