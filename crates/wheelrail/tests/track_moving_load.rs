//! The receptance seen by a harmonic load moving along the continuous track
//! (`docs/model/moving_load.md`): against a numerical wavenumber integral written here from the
//! model, and its limit at zero speed, the stationary receptance.
use num_complex::Complex64 as C;
use std::f64::consts::PI;
use wheelrail::numerics::gauss::GaussLegendre;
use wheelrail::track::lateral_torsional::resolve_web_factor;
use wheelrail::track::lateral_torsional::HwfSection;
use wheelrail::track::moving::MovingLoadTrack;
use wheelrail::track::receptance::Track;
use wheelrail::{Error, Model};

use crate::track_discrete::{rel, solve_dense};

/// The wavenumber-domain receptances at R, H̃(k, Ω), with loss factors η·sgn(Ω), written
/// here from the model (independent of `track::moving`): vertical (w/N) from the 2 × 2
/// Timoshenko matrix, lateral (H22, H24, H42, H44) from Z(k, Ω)⁻¹ by Gaussian elimination.
fn wavenumber_receptances(m: &Model, cw: f64, k: f64, om: f64, lateral: bool) -> [C; 5] {
    // (`lateral = false`: the vertical entry only.)
    let sg = om.signum();
    let eta = |e: f64| C::new(1.0, e * sg);
    let r = &m.rail;
    let s = &m.support;
    let e = m.material.youngs_modulus_pa;
    let g = m.material.shear_modulus_pa();
    let rho = m.material.density_kg_per_m3;
    let ei = e * r.second_moment_vertical_m4 * eta(r.loss_factor);
    let kga = r.shear_coefficient_vertical * g * r.mass_kg_per_m / rho * eta(r.loss_factor);
    let ri = rho * r.second_moment_vertical_m4;
    let kp = s.pad_vertical_stiffness_n_per_m2 * eta(s.pad_loss_factor);
    let kb = s.ballast_stiffness_n_per_m2 * eta(s.ballast_loss_factor)
        - s.sleeper_mass_kg_per_m * om * om;
    let sup = kp * kb / (kp + kb);
    let a11 = kga * k * k - r.mass_kg_per_m * om * om + sup;
    let a22 = ei * k * k + kga - ri * om * om;
    let h33 = a22 / (a11 * a22 - kga * kga * k * k);
    if !lateral {
        return [
            h33,
            C::new(0.0, 0.0),
            C::new(0.0, 0.0),
            C::new(0.0, 0.0),
            C::new(0.0, 0.0),
        ];
    }
    let sec = HwfSection::from_params(r, &m.material).unwrap();
    let ks = sec.support_matrix(s, false);
    let lo = eta(sec.loss_factor);
    let lp = eta(s.pad_loss_factor);
    let mut z = vec![vec![C::new(0.0, 0.0); 4]; 4];
    for i in 0..4 {
        for j in 0..4 {
            z[i][j] = lo * (cw * sec.web_bending[i][j] + k * k * sec.web_twist[i][j])
                + lp * ks[i][j].re
                - om * om * sec.mass[i][j];
        }
        z[i][i] += lo * (k * k * sec.torsion[i] + k.powi(4) * sec.bending[i])
            - om * om * k * k * sec.rotary_inertia[i];
    }
    let a = sec.head_lever_m;
    let cr = [1.0, a, 0.0, 0.0];
    let e2 = [0.0, 1.0, 0.0, 0.0];
    let xt = solve_dense(z.clone(), cr.iter().map(|&v| C::new(v, 0.0)).collect());
    let xm = solve_dense(z, e2.iter().map(|&v| C::new(v, 0.0)).collect());
    let dot = |u: &[f64; 4], x: &[C]| -> C { (0..4).map(|i| u[i] * x[i]).sum() };
    [
        h33,
        dot(&cr, &xt),
        dot(&cr, &xm),
        dot(&e2, &xt),
        dot(&e2, &xm),
    ]
}

/// (1/2π)∫ H̃(k, ω + kV) dk by Gauss–Legendre quadrature: 24-point panels of 0.1 1/m for
/// |k| < 40, 0.5 1/m to 200, 2 1/m to 4000 (a panel edge at k* = −ω/V, where the loss factors
/// change sign), and the tails |k| > 4000 by k = 4000/t, t ∈ (0, 1], 64 points. The range
/// reaches the far poles the moving load brings in — where Ω = ω + kV meets the track's
/// higher branches: the sleeper resonance at k = (±√((k_z1 + k_z2)/m_s) − ω)/V, the web
/// cut-on at |k| ≈ (2π·1650 Hz + ω)/V ≈ 750 1/m, the Timoshenko second spectrum at
/// ≈ 1600 1/m (1650 Hz, 27.8 m/s).
fn moving_numeric(m: &Model, cw: f64, f: f64, v: f64) -> [C; 5] {
    let om = 2.0 * PI * f;
    let gl = GaussLegendre::new(24).unwrap();
    let gt = GaussLegendre::new(64).unwrap();
    let kmax: f64 = 4000.0;
    let mut edges = Vec::new();
    let mut k = -kmax;
    while k < kmax - 1e-9 {
        edges.push(k);
        let a: f64 = k.abs();
        k += if a < 40.0 {
            0.1
        } else if a < 200.0 {
            0.5
        } else {
            2.0
        };
    }
    edges.push(kmax);
    if v > 0.0 && (-om / v).abs() < kmax {
        edges.push(-om / v);
        edges.sort_by(|a, b| a.total_cmp(b));
    }
    let mut acc = [C::new(0.0, 0.0); 5];
    let mut add = |k: f64, w: f64| {
        let h = wavenumber_receptances(m, cw, k, om + k * v, true);
        for i in 0..5 {
            acc[i] += h[i] * w;
        }
    };
    for p in edges.windows(2) {
        let (a, b) = (p[0], p[1]);
        if b - a <= 0.0 {
            continue;
        }
        for (t, w) in gl.nodes().iter().zip(gl.weights()) {
            add(0.5 * (a + b) + 0.5 * (b - a) * t, 0.5 * (b - a) * w);
        }
    }
    for (t, w) in gt.nodes().iter().zip(gt.weights()) {
        let u = 0.5 * (t + 1.0); // (0, 1]
        let wu = 0.5 * w * kmax / (u * u);
        add(kmax / u, wu);
        add(-kmax / u, wu);
    }
    acc.map(|x| x / (2.0 * PI))
}

/// The moving-load receptance (exact partial fractions) equals an independent numerical
/// k-integral of H̃(k, ω + kV) to 1e-9 relative (vertical H33; lateral H22, H24, H42, H44;
/// V = 27.8 and 55.6 m/s; 20–1650 Hz; η_r = 0.05 so that the quadrature resolves the peaks;
/// measured ≤ 1e-13).
#[test]
fn moving_load_equals_a_numerical_wavenumber_integral() {
    let mut m = Model::reference();
    m.rail.loss_factor = 0.05;
    let sec = HwfSection::from_params(&m.rail, &m.material).unwrap();
    let cw = resolve_web_factor(&sec, &m.support, m.rail.web_calibration).unwrap();
    for &v in &[27.8, 55.6] {
        let t = MovingLoadTrack::new(&m, v).unwrap();
        for &f in &[20.0, 100.0, 400.0, 1650.0] {
            let h33 = t.vertical_receptance(f).unwrap();
            let lat = t.lateral_receptance(f).unwrap();
            let num = moving_numeric(&m, cw, f, v);
            let got = [h33, lat.h22, lat.h24, lat.h42, lat.h44];
            for i in 0..5 {
                assert!(
                    rel(got[i], num[i]) < 1e-9,
                    "V {v} f {f} entry {i}: {} vs {} ({:e})",
                    got[i],
                    num[i],
                    rel(got[i], num[i])
                );
            }
        }
    }
}

/// V → 0 recovers the stationary receptance: bit for bit at V = 0, and continuously for
/// V > 0 (below 1e-7 relative at 1 mm/s for H33, H22, H44, H24). The difference is O(V), not
/// O(V²), because of the causal loss factors: for k < −ω/V the loss changes sign, and the
/// Timoshenko beam's tail H̃ → 1/(κG*A k²) then contributes
/// ∂H33/∂V|₀ = iη_r/(π κGA (1 + η_r²) ω) (derived here from ∫_{−∞}^{−ω/V} dk/k² = V/ω;
/// `moving_load.md` §1): the slope matches it to 2 % at 1 mm/s and 5 % at 10 mm/s (where
/// the O(V²) part shows), 50–1650 Hz.
/// G_V is symmetric: H24 = H42 to 1e-9 relative.
#[test]
fn moving_load_tends_to_the_stationary_receptance() {
    let m = Model::reference();
    let t0 = Track::new(&m).unwrap();
    assert_eq!(
        MovingLoadTrack::new(&m, 0.0).unwrap().at(300.0).unwrap(),
        t0.at(300.0).unwrap()
    );
    let eta = m.rail.loss_factor;
    let kga =
        m.rail.shear_coefficient_vertical * m.material.shear_modulus_pa() * m.rail.mass_kg_per_m
            / m.material.density_kg_per_m3;
    for &f in &[50.0, 300.0, 1000.0, 1650.0] {
        let c = t0.at(f).unwrap();
        let slope = C::new(0.0, eta / (PI * kga * (1.0 + eta * eta) * 2.0 * PI * f));
        for &v in &[1e-3, 1e-2] {
            let t = MovingLoadTrack::new(&m, v).unwrap();
            let r = t.at(f).unwrap();
            let lat = t.lateral_receptance(f).unwrap();
            assert!(
                (lat.h24 - lat.h42).norm() < 1e-9 * lat.h24.norm(),
                "H24 ≠ H42 at {v} m/s {f} Hz"
            );
            let got = (r.h33 - c.h33) / v;
            let tol = if v < 5e-3 { 2e-2 } else { 5e-2 };
            assert!(
                rel(got, slope) < tol,
                "{f} Hz, {v} m/s: slope {got} vs {slope}"
            );
            if v < 5e-3 {
                for (a, b) in [
                    (r.h33, c.h33),
                    (r.h22, c.h22),
                    (r.h44, c.h44),
                    (r.h24, c.h24),
                ] {
                    assert!(rel(a, b) < 1e-7, "{f} Hz at 1 mm/s: {:e}", rel(a, b));
                }
            }
        }
    }
    assert!(matches!(
        MovingLoadTrack::new(&m, -1.0),
        Err(Error::InvalidParameter {
            name: "operating.speed_m_s",
            ..
        })
    ));
    let mut undamped = m;
    undamped.rail.loss_factor = 0.0;
    undamped.support.pad_loss_factor = 0.0;
    undamped.support.ballast_loss_factor = 0.0;
    let t = MovingLoadTrack::new(&undamped, 27.8).unwrap();
    assert!(matches!(t.at(1000.0), Err(Error::Singular { .. })));
}
