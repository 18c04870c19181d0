//! Rail on discrete supports (`docs/model/discrete_support.md`): tests against truths that do
//! not come from the code under test (continuous limit, reciprocity, passivity, closed forms, an
//! independent transfer-matrix solution, a truncated direct superposition). The moving load on
//! the continuous track is tested in `track_moving_load.rs`.

use num_complex::Complex64 as C;
use std::f64::consts::PI;
use wheelrail::params::{pad_stiffness_n_per_m2, BeamTheory, PadKind};
use wheelrail::track::discrete::{DiscreteSupport, DiscreteTrack};
use wheelrail::track::lateral_torsional::{HwfSection, LateralTrack};
use wheelrail::track::receptance::Track;
use wheelrail::track::vertical::VerticalProperties;
use wheelrail::{Error, Model};

/// |a − b| / |b|.
pub(crate) fn rel(a: C, b: C) -> f64 {
    (a - b).norm() / b.norm()
}

fn hard(mut m: Model) -> Model {
    let (kz, ky) = pad_stiffness_n_per_m2(PadKind::Hard);
    m.support.pad = PadKind::Hard;
    m.support.pad_vertical_stiffness_n_per_m2 = kz;
    m.support.pad_lateral_stiffness_n_per_m2 = ky;
    m
}

// ---- continuous limit ------------------------------------------------------------------

/// L → 0 with per-support values ∝ L recovers the continuous track at O(L²)
/// (`discrete_support.md` §7.5). Tolerance: at L = 0.025 m every quantity (H33, H22, H44,
/// H24 at 100–2000 Hz, above a support and at mid-span) within 1.5e-4 of the continuous
/// track (measured worst 7.3e-5, H44 at 100 Hz); the rate: halving L from 0.05 to 0.025 m
/// divides the worst error by 3.6–4.4 (second order).
#[test]
fn spacing_to_zero_recovers_the_continuous_track_at_second_order() {
    let m = Model::reference();
    let t = Track::new(&m).unwrap();
    let freqs = [100.0, 500.0, 1000.0, 1650.0, 2000.0];
    let worst = |l: f64| -> f64 {
        let d = DiscreteTrack::new(&m, l).unwrap();
        let mut w: f64 = 0.0;
        for &f in &freqs {
            let c = t.at(f).unwrap();
            for x in [0.0, 0.5 * l] {
                let r = d.at(f, x).unwrap();
                for (a, b) in [
                    (r.h33, c.h33),
                    (r.h22, c.h22),
                    (r.h44, c.h44),
                    (r.h24, c.h24),
                ] {
                    w = w.max(rel(a, b));
                }
            }
        }
        w
    };
    let (e1, e2) = (worst(0.05), worst(0.025));
    assert!(e2 < 1.5e-4, "L = 0.025 m: worst relative difference {e2:e}");
    let rate = e1 / e2;
    assert!(
        (3.6..=4.4).contains(&rate),
        "error ratio for L halved: {rate} ({e1:e} → {e2:e})"
    );
}

// ---- reciprocity and passivity -----------------------------------------------------------

/// H(x1, x2) = H(x2, x1) (H24 ↔ H42), within and across bays, to 1e-10 relative
/// (measured ≤ 1e-14).
#[test]
fn transfer_receptances_are_reciprocal() {
    for m in [Model::reference(), hard(Model::reference())] {
        let d = DiscreteTrack::new(&m, 0.6).unwrap();
        for &f in &[50.0, 300.0, 999.0, 1650.0, 2400.0] {
            let s = d.solve(f).unwrap();
            for &(x1, x2) in &[
                (0.1, 0.45),
                (0.0, 0.3),
                (0.1, 2.45),
                (0.25, -1.3),
                (-0.7, 3.1),
                (0.55, 0.6),
            ] {
                let a = s.transfer(x1, x2);
                let b = s.transfer(x2, x1);
                let scale = a.h24.norm().max(a.h42.norm());
                assert!(rel(a.h33, b.h33) < 1e-10, "{f} Hz ({x1}, {x2}): H33");
                assert!(rel(a.h22, b.h22) < 1e-10, "{f} Hz ({x1}, {x2}): H22");
                assert!(rel(a.h44, b.h44) < 1e-10, "{f} Hz ({x1}, {x2}): H44");
                assert!((a.h24 - b.h42).norm() < 1e-10 * scale, "{f} Hz: H24/H42");
                assert!((a.h42 - b.h24).norm() < 1e-10 * scale, "{f} Hz: H42/H24");
            }
            // At one point H24 = H42 (the symmetrised value is then exact to round-off).
            for &x in &[0.0, 0.2, 0.3] {
                let t = s.transfer(x, x);
                assert!(
                    (t.h24 - t.h42).norm() < 1e-10 * t.h24.norm(),
                    "{f} Hz x = {x}"
                );
            }
        }
    }
}

/// Driving-point receptances dissipate: Im H33, Im H22, Im H44 ≤ 0 and −Im of the 2 × 2
/// lateral/torsional block positive semidefinite (so −Im H_R ⪰ 0), 20–3000 Hz, positions
/// 0, L/4, L/2, L = 0.5, 0.6, 0.7 m, soft and hard pads.
#[test]
fn driving_point_receptances_are_passive() {
    let freqs: Vec<f64> = (0..120)
        .map(|i| 20.0 * (150f64).powf(i as f64 / 119.0))
        .collect();
    for m in [Model::reference(), hard(Model::reference())] {
        for &l in &[0.5, 0.6, 0.7] {
            let d = DiscreteTrack::new(&m, l).unwrap();
            let pos = [0.0, 0.25 * l, 0.5 * l];
            let grid = d.sweep_positions(&freqs, &pos).unwrap();
            for row in &grid {
                for r in row {
                    let (a, b, c) = (-r.h22.im, -r.h44.im, -r.h24.im);
                    assert!(r.h33.im <= 0.0, "{} Hz H33 {}", r.freq_hz, r.h33);
                    assert!(a >= 0.0 && b >= 0.0, "{} Hz: {a} {b}", r.freq_hz);
                    assert!(a * b - c * c >= -1e-12 * a * b, "{} Hz det", r.freq_hz);
                }
            }
        }
    }
}

// ---- pinned–pinned -----------------------------------------------------------------------

/// Independent closed form of (8.1) written here: the Timoshenko simply supported span.
fn timoshenko_span_hz(m: &Model, l: f64) -> f64 {
    let e = m.material.youngs_modulus_pa;
    let g = m.material.shear_modulus_pa();
    let a = m.rail.mass_kg_per_m / m.material.density_kg_per_m3;
    let ei = e * m.rail.second_moment_vertical_m4;
    let kga = m.rail.shear_coefficient_vertical * g * a;
    let ri = m.material.density_kg_per_m3 * m.rail.second_moment_vertical_m4;
    let mr = m.rail.mass_kg_per_m;
    let k = PI / l;
    // det [[m ω² − κGA k², κGA k], [κGA k, ρI ω² − EI k² − κGA]] = 0, scanned for the first
    // sign change and bisected (no quadratic formula).
    let det =
        |w: f64| (mr * w * w - kga * k * k) * (ri * w * w - ei * k * k - kga) - (kga * k).powi(2);
    let (mut lo, mut hi) = (1.0, 1.0);
    while det(hi).signum() == det(1.0).signum() {
        lo = hi;
        hi *= 1.01;
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if det(mid).signum() == det(lo).signum() {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi) / (2.0 * PI)
}

/// `pinned_pinned_hz` equals the Timoshenko span's closed form (1e-9), and the spec's table
/// (docs/model/reconstruction/track.md §6.1: 999, 876, 774 Hz at 0.60, 0.65, 0.70 m; ±1 Hz); the
/// Euler–Bernoulli option gives k²√(EI/m) (1278, 1089, 939 Hz).
#[test]
fn pinned_pinned_frequency_is_the_timoshenko_span_closed_form() {
    let m = Model::reference();
    for (l, spec, spec_eb) in [
        (0.6, 999.0, 1278.0),
        (0.65, 876.0, 1089.0),
        (0.7, 774.0, 939.0),
    ] {
        let pp = DiscreteTrack::new(&m, l)
            .unwrap()
            .pinned_pinned_hz()
            .unwrap();
        let cf = timoshenko_span_hz(&m, l);
        assert!(
            (pp.vertical_hz - cf).abs() < 1e-9 * cf,
            "{l}: {} vs {cf}",
            pp.vertical_hz
        );
        assert!(
            (pp.vertical_hz - spec).abs() < 1.0,
            "{l}: {} vs spec {spec}",
            pp.vertical_hz
        );
        let mut eb = m;
        eb.rail.beam_theory = BeamTheory::EulerBernoulli;
        let ppe = DiscreteTrack::new(&eb, l)
            .unwrap()
            .pinned_pinned_hz()
            .unwrap();
        let ei = m.material.youngs_modulus_pa * m.rail.second_moment_vertical_m4;
        let cfe = (PI / l).powi(2) * (ei / m.rail.mass_kg_per_m).sqrt() / (2.0 * PI);
        assert!((ppe.vertical_hz - cfe).abs() < 1e-9 * cfe);
        assert!(
            (ppe.vertical_hz - spec_eb).abs() < 1.0,
            "{l}: EB {}",
            ppe.vertical_hz
        );
    }
}

/// The pinned–pinned wave is an exact Floquet wave with μ = −1 of the (nearly) undamped
/// track (§8): with η_r = 1e-6, at the closed-form frequency a Floquet multiplier of the
/// *periodic solver* lies within 1e-3 of −1 (vertical and lateral), and over a ±2 % scan in
/// 0.1 % steps |μ + 1| is smallest within 0.1 % of it. The receptance feature (reference
/// damping): the mid-span |H33| peaks within 0.5 % of the vertical value and the
/// above-support |H33| has a dip within 1 %; laterally the mid-span |H22| exceeds, and the
/// above-support |H22| falls below, the continuous track's within 1 % of the lateral value.
#[test]
fn pinned_pinned_is_a_floquet_band_edge_and_a_receptance_feature() {
    let mut m = Model::reference();
    m.rail.loss_factor = 1e-6;
    let d = DiscreteTrack::new(&m, 0.6).unwrap();
    let pp = d.pinned_pinned_hz().unwrap();
    let dist = |f: f64, vertical: bool| -> f64 {
        let (v, l) = d.solve(f).unwrap().floquet_multipliers();
        let it: Vec<C> = if vertical { v.to_vec() } else { l.to_vec() };
        it.iter()
            .map(|z| (z + 1.0).norm())
            .fold(f64::INFINITY, f64::min)
    };
    for (f0, vertical) in [(pp.vertical_hz, true), (pp.lateral_hz, false)] {
        assert!(
            dist(f0, vertical) < 1e-3,
            "{f0} Hz: |μ + 1| = {}",
            dist(f0, vertical)
        );
        let best = (-20..=20)
            .map(|i| f0 * (1.0 + 1e-3 * i as f64))
            .min_by(|a, b| dist(*a, vertical).total_cmp(&dist(*b, vertical)))
            .unwrap();
        assert!(
            (best / f0 - 1.0).abs() <= 1.0001e-3,
            "{vertical}: minimum at {best} vs {f0}"
        );
    }
    let m = Model::reference();
    let d = DiscreteTrack::new(&m, 0.6).unwrap();
    let t = Track::new(&m).unwrap();
    let fr: Vec<f64> = (0..801).map(|i| 800.0 + 0.5 * i as f64).collect();
    let sup = d.sweep(&fr, 0.0).unwrap();
    let mid = d.sweep(&fr, 0.3).unwrap();
    let argmax = |v: &[f64]| (0..v.len()).max_by(|&a, &b| v[a].total_cmp(&v[b])).unwrap();
    let mid33: Vec<f64> = mid.iter().map(|r| r.h33.norm()).collect();
    let sup33: Vec<f64> = sup.iter().map(|r| -r.h33.norm()).collect();
    let fm = fr[argmax(&mid33)];
    let fs = fr[argmax(&sup33)];
    assert!(
        (fm / pp.vertical_hz - 1.0).abs() < 5e-3,
        "mid-span peak {fm}"
    );
    assert!(
        (fs / pp.vertical_hz - 1.0).abs() < 1e-2,
        "above-support dip {fs}"
    );
    let fl = pp.lateral_hz;
    let near: Vec<f64> = (0..21).map(|i| fl * (0.99 + 1e-3 * i as f64)).collect();
    let cont: Vec<f64> = near.iter().map(|&f| t.at(f).unwrap().h22.norm()).collect();
    let mids: Vec<f64> = near
        .iter()
        .map(|&f| d.at(f, 0.3).unwrap().h22.norm())
        .collect();
    let sups: Vec<f64> = near
        .iter()
        .map(|&f| d.at(f, 0.0).unwrap().h22.norm())
        .collect();
    assert!(
        (0..21).any(|i| mids[i] > 1.1 * cont[i]),
        "lateral mid-span peak near {fl}"
    );
    assert!(
        (0..21).any(|i| sups[i] < 0.8 * cont[i]),
        "lateral above-support dip near {fl}"
    );
}

// ---- Euler–Bernoulli: independent one-bay transfer matrix --------------------------------

type M4 = [[C; 4]; 4];

fn matmul(a: &M4, b: &M4) -> M4 {
    let mut c = [[C::new(0.0, 0.0); 4]; 4];
    for i in 0..4 {
        for j in 0..4 {
            for k in 0..4 {
                c[i][j] += a[i][k] * b[k][j];
            }
        }
    }
    c
}

/// Gaussian elimination with partial pivoting on an n × n system (dense, test-only).
pub(crate) fn solve_dense(mut a: Vec<Vec<C>>, mut b: Vec<C>) -> Vec<C> {
    let n = b.len();
    for k in 0..n {
        let p = (k..n)
            .max_by(|&i, &j| a[i][k].norm().total_cmp(&a[j][k].norm()))
            .unwrap();
        a.swap(k, p);
        b.swap(k, p);
        for i in (k + 1)..n {
            let f = a[i][k] / a[k][k];
            if f.norm() == 0.0 {
                continue;
            }
            for j in k..n {
                let t = a[k][j];
                a[i][j] -= f * t;
            }
            let t = b[k];
            b[i] -= f * t;
        }
    }
    let mut x = vec![C::new(0.0, 0.0); n];
    for i in (0..n).rev() {
        let mut s = b[i];
        for j in (i + 1)..n {
            s -= a[i][j] * x[j];
        }
        x[i] = s / a[i][i];
    }
    x
}

/// Field transfer matrix of the free Euler–Bernoulli beam over x, state
/// z = (w, w′, EI w″, EI w‴): z′ = A z with A = [[0,1,0,0],[0,0,1/EI,0],[0,0,0,1],[mω²,0,0,0]],
/// exp(Ax) from its eigenvalues ±κ, ±iκ (κ⁴ = mω²/EI) and eigenvectors (1, λ, EIλ², EIλ³).
fn eb_field(ei: C, mw2: f64, x: f64) -> M4 {
    let kap = (C::new(mw2, 0.0) / ei).powf(0.25);
    let i = C::new(0.0, 1.0);
    let lams = [kap, -kap, i * kap, -i * kap];
    let mut v = vec![vec![C::new(0.0, 0.0); 4]; 4];
    for (c, &l) in lams.iter().enumerate() {
        v[0][c] = C::new(1.0, 0.0);
        v[1][c] = l;
        v[2][c] = ei * l * l;
        v[3][c] = ei * l * l * l;
    }
    // T = V diag(e^{λx}) V⁻¹: column j of T solves V y = e_j, then scales.
    let mut t = [[C::new(0.0, 0.0); 4]; 4];
    for j in 0..4 {
        let mut e = vec![C::new(0.0, 0.0); 4];
        e[j] = C::new(1.0, 0.0);
        let y = solve_dense(v.clone(), e);
        for r in 0..4 {
            let mut s = C::new(0.0, 0.0);
            for c in 0..4 {
                s += v[r][c] * (lams[c] * x).exp() * y[c];
            }
            t[r][j] = s;
        }
    }
    t
}

/// The two eigenvectors of the 4 × 4 period map `t` with |μ| < 1 (`inside`) or > 1.
/// Eigenvalues from the palindromic characteristic polynomial (det t = 1, checked):
/// c = μ + 1/μ solves c² − e1 c + (e2 − 2) = 0, e1 = tr t, e2 = Σ principal 2 × 2 minors.
fn floquet_vectors(t: &M4, inside: bool) -> [[C; 4]; 2] {
    let e1: C = (0..4).map(|i| t[i][i]).sum();
    let mut e2 = C::new(0.0, 0.0);
    for i in 0..4 {
        for j in (i + 1)..4 {
            e2 += t[i][i] * t[j][j] - t[i][j] * t[j][i];
        }
    }
    let disc = (e1 * e1 - 4.0 * (e2 - 2.0)).sqrt();
    let mut out = [[C::new(0.0, 0.0); 4]; 2];
    for (n, c) in [(e1 + disc) / 2.0, (e1 - disc) / 2.0].iter().enumerate() {
        let s = (c * c - 4.0).sqrt();
        let (m1, m2) = ((c + s) / 2.0, (c - s) / 2.0);
        let mu = if (m1.norm() < 1.0) == inside { m1 } else { m2 };
        // Null vector of t − μI: fix z0 = 1, solve rows 1..3 for z1..z3.
        let a: Vec<Vec<C>> = (1..4)
            .map(|r| {
                (1..4)
                    .map(|c| t[r][c] - if r == c { mu } else { C::new(0.0, 0.0) })
                    .collect()
            })
            .collect();
        let b: Vec<C> = (1..4).map(|r| -t[r][0]).collect();
        let z = solve_dense(a, b);
        out[n] = [C::new(1.0, 0.0), z[0], z[1], z[2]];
    }
    out
}

/// H33 of the Euler–Bernoulli rail on discrete supports by an independent state-space
/// method: one-bay transfer matrices, the Floquet condition on the period map starting at
/// the load, and the jump of EI w‴ by the load.
fn eb_transfer_matrix_h33(m: &Model, l: f64, x0: f64, f: f64) -> C {
    let w = 2.0 * PI * f;
    let ei = C::new(1.0, m.rail.loss_factor)
        * m.material.youngs_modulus_pa
        * m.rail.second_moment_vertical_m4;
    let mw2 = m.rail.mass_kg_per_m * w * w;
    let s = &m.support;
    let kp = C::new(1.0, s.pad_loss_factor) * s.pad_vertical_stiffness_n_per_m2;
    let kb = C::new(1.0, s.ballast_loss_factor) * s.ballast_stiffness_n_per_m2
        - s.sleeper_mass_kg_per_m * w * w;
    let sd = kp * kb / (kp + kb) * l;
    let mut p = [[C::new(0.0, 0.0); 4]; 4];
    for i in 0..4 {
        p[i][i] = C::new(1.0, 0.0);
    }
    p[3][0] = -sd; // EI w‴ jumps by −s_d w at a support (the support force on the beam)
    let period = matmul(
        &eb_field(ei, mw2, x0),
        &matmul(&p, &eb_field(ei, mw2, l - x0)),
    );
    let right = floquet_vectors(&period, true);
    let left = floquet_vectors(&period, false);
    // z(x0+) − z(x0−) = (0, 0, 0, F), F = 1.
    let mut a = vec![vec![C::new(0.0, 0.0); 4]; 4];
    let mut b = vec![C::new(0.0, 0.0); 4];
    for r in 0..4 {
        a[r][0] = right[0][r];
        a[r][1] = right[1][r];
        a[r][2] = -left[0][r];
        a[r][3] = -left[1][r];
    }
    // At x0 = 0 both families are states just after the support (the left one continued
    // through it), so the jump is the load's alone there too.
    b[3] = C::new(1.0, 0.0);
    let c = solve_dense(a, b);
    c[0] * right[0][0] + c[1] * right[1][0]
}

/// The Euler–Bernoulli rail on discrete supports: H33 equals the independent one-bay
/// transfer-matrix solution to 1e-8 relative (measured ≤ 1e-11), 50–2500 Hz, positions 0,
/// 0.15 and 0.3 m, L = 0.6 m.
#[test]
fn euler_bernoulli_matches_an_independent_transfer_matrix_solution() {
    let mut m = Model::reference();
    m.rail.beam_theory = BeamTheory::EulerBernoulli;
    let d = DiscreteTrack::new(&m, 0.6).unwrap();
    for &f in &[50.0, 200.0, 700.0, 1278.0, 1600.0, 2500.0] {
        for &x0 in &[0.0, 0.15, 0.3] {
            let h = d.at(f, x0).unwrap().h33;
            let h_tm = eb_transfer_matrix_h33(&m, 0.6, x0, f);
            assert!(
                rel(h, h_tm) < 1e-8,
                "{f} Hz x0 = {x0}: {h} vs {h_tm} ({:e})",
                rel(h, h_tm)
            );
        }
    }
}

// ---- direct superposition over a finite row of supports (method D1) -----------------------

/// Method D1 (spec §6.1) as an independent check of the Floquet solution: the free rail's
/// Green's function (from the continuous code with the support removed) and N = 2·100 + 1
/// supports, solved densely; with η_r = 0.2 the truncation error is below 1e-7, so the two
/// agree to 1e-6 relative (vertical H33 and lateral H22, H44, H24), load at 0.2 m, response at
/// 0.2 and 0.5 m, 150/800/1650 Hz.
#[test]
fn floquet_solution_equals_truncated_superposition() {
    let mut m = Model::reference();
    m.rail.loss_factor = 0.2;
    let l = 0.6;
    let d = DiscreteTrack::new(&m, l).unwrap();
    let vp = VerticalProperties::from_params(&m.rail, &m.material, &m.support).unwrap();
    let vfree = VerticalProperties {
        pad_stiffness_n_per_m2: C::new(0.0, 0.0),
        sleeper_mass_kg_per_m: 0.0,
        ballast_stiffness_n_per_m2: C::new(1.0, 0.0),
        ..vp
    };
    let section = HwfSection::from_params(&m.rail, &m.material).unwrap();
    let lfree = LateralTrack::free_rail(section, d.web_factor()).unwrap();
    let n = 100usize;
    let xs: Vec<f64> = (0..=2 * n).map(|i| (i as f64 - n as f64) * l).collect();
    let (x0, xr) = (0.2, [0.2, 0.5]);
    let a = section.head_lever_m;
    let zf = section.foot_centroid_height_m;
    for &f in &[150.0, 800.0, 1650.0] {
        let omega = 2.0 * PI * f;
        // vertical
        let sd = vp.support_stiffness(omega) * l;
        let g = |x: f64| vfree.transfer_receptance(f, x).unwrap();
        let na = xs.len();
        let mut mat = vec![vec![C::new(0.0, 0.0); na]; na];
        let mut rhs = vec![C::new(0.0, 0.0); na];
        for i in 0..na {
            for j in 0..na {
                mat[i][j] = g(xs[i] - xs[j]) * sd;
            }
            mat[i][i] += 1.0;
            rhs[i] = g(xs[i] - x0);
        }
        let u = solve_dense(mat, rhs);
        let s = d.solve(f).unwrap();
        for &x in &xr {
            let mut h = g(x - x0);
            for j in 0..na {
                h -= g(x - xs[j]) * sd * u[j];
            }
            let h_fl = s.transfer(x0, x).h33;
            assert!(rel(h_fl, h) < 1e-6, "{f} Hz vertical at {x}: {h_fl} vs {h}");
        }
        // lateral: support DOFs (c·q, φ_f) per support
        let waves = lfree.waves(f).unwrap();
        let loss = C::new(1.0, m.support.pad_loss_factor);
        let ky = m.support.pad_lateral_stiffness_n_per_m2 * loss * l;
        let kphi = m.support.pad_rotational_stiffness_nm_per_rad_m() * loss * l;
        let bvec = [[0.0, 0.0, 1.0, -zf], [0.0, 0.0, 0.0, 1.0]];
        let kd = [ky, kphi];
        let proj = |gm: &[[C; 4]; 4], u: &[f64; 4], v: &[f64; 4]| -> C {
            let mut s = C::new(0.0, 0.0);
            for i in 0..4 {
                for j in 0..4 {
                    s += u[i] * gm[i][j] * v[j];
                }
            }
            s
        };
        let mut gd = Vec::with_capacity(2 * n + 1);
        for k in 0..=2 * n {
            gd.push(waves.transfer_matrix(k as f64 * l));
        }
        let nb = 2 * na;
        let mut mat = vec![vec![C::new(0.0, 0.0); nb]; nb];
        for i in 0..na {
            for j in 0..na {
                let gm = &gd[(i as i64 - j as i64).unsigned_abs() as usize];
                for p in 0..2 {
                    for q in 0..2 {
                        mat[2 * i + p][2 * j + q] = proj(gm, &bvec[p], &bvec[q]) * kd[q];
                    }
                }
            }
        }
        for i in 0..nb {
            mat[i][i] += 1.0;
        }
        let cr = [1.0, a, 0.0, 0.0];
        let e2 = [0.0, 1.0, 0.0, 0.0];
        for (load, ld) in [(0usize, cr), (1usize, e2)] {
            let mut rhs = vec![C::new(0.0, 0.0); nb];
            for i in 0..na {
                let gm = waves.transfer_matrix(xs[i] - x0);
                for p in 0..2 {
                    rhs[2 * i + p] = proj(&gm, &bvec[p], &ld);
                }
            }
            let u = solve_dense(mat.clone(), rhs);
            for &x in &xr {
                let t = s.transfer(x0, x);
                for (o, od) in [(0usize, cr), (1usize, e2)] {
                    let mut h = proj(&waves.transfer_matrix(x - x0), &od, &ld);
                    for j in 0..na {
                        let gm = waves.transfer_matrix(x - xs[j]);
                        for q in 0..2 {
                            h -= proj(&gm, &od, &bvec[q]) * kd[q] * u[2 * j + q];
                        }
                    }
                    let fl = match (o, load) {
                        (0, 0) => t.h22,
                        (1, 0) => t.h42,
                        (0, 1) => t.h24,
                        _ => t.h44,
                    };
                    assert!(
                        rel(fl, h) < 1e-6,
                        "{f} Hz lateral ({o},{load}) at {x}: {fl} vs {h}"
                    );
                }
            }
        }
    }
}

// ---- sweeps and bad input ---------------------------------------------------------------------

/// `sweep`, `sweep_positions` and `sweep_positions_par` (warm-started roots) equal `at`
/// (cold) to 1e-10 relative (measured ≤ 1e-12), and each other bit for bit within one chunk;
/// the parallel sweep is the same for 1 and 2 threads.
#[test]
fn sweeps_equal_single_evaluations() {
    let m = Model::reference();
    let d = DiscreteTrack::new(&m, 0.6).unwrap();
    let freqs: Vec<f64> = (0..300)
        .map(|i| 20.0 * 125f64.powf(i as f64 / 299.0))
        .collect();
    let pos = [0.0, 0.1, 0.3, 0.55];
    let seq = d.sweep_positions(&freqs, &pos).unwrap();
    let par = d.sweep_positions_par(&freqs, &pos).unwrap();
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let par1 = one.install(|| d.sweep_positions_par(&freqs, &pos).unwrap());
    assert_eq!(par, par1);
    let mut worst: f64 = 0.0;
    for (i, &x) in pos.iter().enumerate() {
        let sw = d.sweep(&freqs, x).unwrap();
        assert_eq!(sw, seq[i]);
        for n in 0..DiscreteTrack::PAR_CHUNK {
            assert_eq!(par[i][n], seq[i][n]);
        }
        for (n, &f) in freqs.iter().enumerate() {
            let a = d.at(f, x).unwrap();
            for r in [&seq[i][n], &par[i][n]] {
                for (u, v) in [
                    (r.h33, a.h33),
                    (r.h22, a.h22),
                    (r.h44, a.h44),
                    (r.h24, a.h24),
                ] {
                    worst = worst.max(rel(u, v));
                }
            }
        }
    }
    assert!(worst < 1e-10, "worst sweep/at difference {worst:e}");
}

/// Bad input names the key, the value and the allowed range; the closed bay [0, L] is
/// accepted, x₀ = L being the next support (the same receptance as x₀ = 0, bit for bit).
#[test]
fn bad_input_is_refused_with_the_key() {
    let m = Model::reference();
    for bad in [0.0, -0.6, f64::NAN, 2.5, f64::INFINITY] {
        match DiscreteTrack::new(&m, bad) {
            Err(Error::InvalidParameter { name, .. }) => assert_eq!(name, "support.spacing_m"),
            other => panic!("spacing {bad}: {other:?}"),
        }
        let s = DiscreteSupport {
            spacing_m: bad,
            position_m: 0.0,
        };
        assert!(matches!(
            s.validate(),
            Err(Error::InvalidParameter {
                name: "support.spacing_m",
                ..
            })
        ));
    }
    let d = DiscreteTrack::new(&m, 0.6).unwrap();
    assert_eq!(d.at(500.0, 0.6).unwrap(), d.at(500.0, 0.0).unwrap());
    for bad in [-0.01, 0.6000001, 0.7, f64::NAN] {
        match d.at(500.0, bad) {
            Err(Error::InvalidParameter { name, allowed, .. }) => {
                assert_eq!(name, "support.position_m");
                assert!(allowed.contains("0.6"), "{allowed}");
            }
            other => panic!("position {bad}: {other:?}"),
        }
        let s = DiscreteSupport {
            spacing_m: 0.6,
            position_m: bad,
        };
        assert!(matches!(
            s.validate(),
            Err(Error::InvalidParameter {
                name: "support.position_m",
                ..
            })
        ));
    }
    assert!(DiscreteSupport::reference().validate().is_ok());
    let mut undamped = m;
    undamped.rail.loss_factor = 0.0;
    assert!(matches!(
        DiscreteTrack::new(&undamped, 0.6),
        Err(Error::InvalidParameter {
            name: "rail.loss_factor",
            ..
        })
    ));
    assert!(matches!(
        d.at(-5.0, 0.0),
        Err(Error::InvalidParameter { .. })
    ));
    assert!(matches!(
        d.transfer(500.0, f64::NAN, 0.0),
        Err(Error::InvalidParameter { .. })
    ));
}

/// Robustness: pads ×0.1 and ×10, η_p 0 and 0.6, m_s 0 and 300, L 0.3…1.2 m, 5 Hz–5 kHz —
/// no solver failure, passive and reciprocal (1e-9).
#[test]
fn robust_over_a_wide_parameter_range() {
    let freqs: Vec<f64> = (0..60)
        .map(|i| 5.0 * 1000f64.powf(i as f64 / 59.0))
        .collect();
    let mut decks = Vec::new();
    for kf in [0.1, 10.0] {
        let mut m = Model::reference();
        m.support.pad_vertical_stiffness_n_per_m2 *= kf;
        m.support.pad_lateral_stiffness_n_per_m2 *= kf;
        decks.push(m);
    }
    for (eta, ms) in [(0.0, 0.0), (0.6, 300.0)] {
        let mut m = Model::reference();
        m.support.pad_loss_factor = eta;
        m.support.sleeper_mass_kg_per_m = ms;
        decks.push(m);
    }
    for m in &decks {
        for &l in &[0.3, 0.6, 1.2] {
            let d = DiscreteTrack::new(m, l).unwrap();
            for &f in &freqs {
                let s = d
                    .solve(f)
                    .unwrap_or_else(|e| panic!("L = {l}, {f} Hz: {e}"));
                let r = s.at(0.37 * l);
                assert!(
                    r.h33.im <= 0.0 && r.h22.im <= 0.0 && r.h44.im <= 0.0,
                    "{f} Hz {r:?}"
                );
                let (a, b) = (s.transfer(0.1 * l, 1.7 * l), s.transfer(1.7 * l, 0.1 * l));
                assert!(
                    rel(a.h33, b.h33) < 1e-9
                        && rel(a.h22, b.h22) < 1e-9
                        && rel(a.h44, b.h44) < 1e-9
                );
            }
        }
    }
}

/// The warm path of a sweep (Floquet roots tracked by Newton's method from the previous
/// frequencies, `docs/model/discrete_support.md` §9.1 step 2) equals the cold path (the
/// polynomial's coefficients, Aberth–Ehrlich from the Newton polygon, Newton polish on
/// det A) at every frequency of a dense grid: 2000 log-spaced points 20–3000 Hz plus a 0.05 %
/// grid across ±2 % of every pinned–pinned frequency below 3 kHz (vertical and the four
/// lateral ones, the band edges of the undamped track, §8), on the reference track and on a
/// nearly undamped rail (η_r = 1e-4, sharp band edges). Tolerances: the Floquet multipliers
/// (matched as sets) to 1e-10 relative to max(|μ|, 1e-3), the receptances above a support
/// and at 0.3 m to 1e-10 relative.
#[test]
fn tracked_roots_equal_the_cold_roots() {
    use wheelrail::track::discrete::DiscreteTracker;
    for eta in [None, Some(1e-4)] {
        let mut m = Model::reference();
        if let Some(e) = eta {
            m.rail.loss_factor = e;
        }
        let d = DiscreteTrack::new(&m, 0.6).unwrap();
        let pp = d.pinned_pinned_hz().unwrap();
        let mut freqs: Vec<f64> = (0..2000)
            .map(|i| 20.0 * 150f64.powf(i as f64 / 1999.0))
            .collect();
        for f0 in std::iter::once(pp.vertical_hz).chain(pp.lateral_all_hz) {
            if f0 < 3000.0 {
                freqs.extend((-40..=40).map(|i| f0 * (1.0 + 5e-4 * i as f64)));
            }
        }
        freqs.sort_by(f64::total_cmp);
        freqs.dedup();
        let mut tracker = DiscreteTracker::new();
        let (mut worst_mu, mut worst_h) = (0.0f64, 0.0f64);
        for &f in &freqs {
            let warm = d.solve_tracked(f, &mut tracker).unwrap();
            let cold = d.solve(f).unwrap();
            let (wv, wl) = warm.floquet_multipliers();
            let (cv, cl) = cold.floquet_multipliers();
            let (mut wmu, cmu): (Vec<C>, Vec<C>) = (
                wv.iter().chain(&wl).copied().collect(),
                cv.iter().chain(&cl).copied().collect(),
            );
            // Match each cold multiplier with the nearest warm one (sets, order free).
            for (n, c) in cmu.iter().enumerate() {
                let group = if n < 2 { 0..2 } else { 2..8 };
                let (k, dist) = group
                    .map(|k| (k, (wmu[k] - c).norm()))
                    .min_by(|a, b| a.1.total_cmp(&b.1))
                    .unwrap();
                worst_mu = worst_mu.max(dist / c.norm().max(1e-3));
                wmu[k] = C::new(f64::NAN, f64::NAN);
            }
            for x in [0.0, 0.3] {
                let (a, b) = (warm.at(x), cold.at(x));
                for (u, v) in [
                    (a.h33, b.h33),
                    (a.h22, b.h22),
                    (a.h44, b.h44),
                    (a.h24, b.h24),
                ] {
                    worst_h = worst_h.max(rel(u, v));
                }
            }
        }
        eprintln!(
            "η_r {eta:?}: {} frequencies, multipliers {worst_mu:e}, receptances {worst_h:e}",
            freqs.len()
        );
        assert!(worst_mu < 1e-10, "η_r {eta:?}: multipliers {worst_mu:e}");
        assert!(worst_h < 1e-10, "η_r {eta:?}: receptances {worst_h:e}");
    }
}
