//! Tests of the head–web–foot model.

use super::*;
use crate::numerics::poly::{aberth_roots, abs1, eval_with_derivative, AberthOptions};
use crate::track::vertical::decaying_root;
use std::f64::consts::PI;

#[test]
fn adjugate_identity() {
    let m: Mat4 = [
        [
            C::new(2.0, 0.1),
            C::new(-1.0, 0.0),
            C::new(0.3, 0.2),
            C::new(0.0, 1.0),
        ],
        [
            C::new(0.5, 0.0),
            C::new(3.0, -0.2),
            C::new(-0.7, 0.0),
            C::new(1.1, 0.0),
        ],
        [
            C::new(0.0, 0.4),
            C::new(0.9, 0.0),
            C::new(4.0, 0.0),
            C::new(-2.0, 0.3),
        ],
        [
            C::new(1.0, 0.0),
            C::new(0.0, -0.6),
            C::new(0.2, 0.0),
            C::new(1.5, 0.5),
        ],
    ];
    let (d, adj) = det_adjugate(&m);
    for i in 0..4 {
        for j in 0..4 {
            let s: C = (0..4).map(|p| adj[i][p] * m[p][j]).sum();
            let e = if i == j { d } else { ZERO };
            assert!((s - e).norm() < 1e-12 * d.norm(), "({i},{j})");
        }
    }
}

#[test]
fn polynomial_determinant_matches_pointwise() {
    let m = crate::params::Model::reference();
    let t = LateralTrack::new(&m.rail, &m.material, &m.support).unwrap();
    let zp = t.z_poly(2.0 * PI * 800.0);
    let det = poly_det(&zp);
    assert_eq!(det[7], ZERO);
    assert_eq!(det[8], ZERO);
    for &l in &[C::new(-30.0, 1.0), C::new(50.0, -3.0), C::new(0.0, 200.0)] {
        let (z, _) = eval_z(&zp, l);
        let (d, _) = det_adjugate(&z);
        let dp = crate::numerics::poly::eval(&det[..7], l);
        assert!((d - dp).norm() < 1e-9 * d.norm(), "{d} vs {dp}");
    }
}

/// The per-root loop as it was before the six roots were batched: scalar Z, adjugate
/// and trace for each root, then the same polish and residue (kept as the reference
/// for the bit-for-bit claim of `docs/model/track.md` "Performance").
fn head_block_scalar(zp: &[[[C; 3]; 4]; 4], det: &[C; 9], lam: &[C; 6]) -> Mat4 {
    let mut g = [[ZERO; 4]; 4];
    for &l0 in lam {
        let mut l = l0;
        let (z, dz) = eval_z(zp, l);
        let (mut d, mut adj) = det_adjugate(&z);
        let mut dd = trace_product(&adj, &dz);
        for _ in 0..3 {
            if dd == ZERO || !dd.is_finite() {
                break;
            }
            let step = d / dd;
            if !step.is_finite() || abs1(step) <= 1e-10 * abs1(l) {
                break;
            }
            let cand = l - step;
            if abs1(cand - l0) > 1e-6 * abs1(l0) {
                break;
            }
            l = cand;
            let (z, dz) = eval_z(zp, l);
            (d, adj) = det_adjugate(&z);
            dd = trace_product(&adj, &dz);
        }
        if dd == ZERO || !dd.is_finite() {
            dd = eval_with_derivative(&det[..7], l).1;
        }
        let k = decaying_root(l);
        let f = C::new(0.0, -1.0) / (2.0 * k * dd);
        for i in 0..2 {
            for j in 0..2 {
                g[i][j] += adj[i][j] * f;
            }
        }
    }
    g
}

#[test]
fn batched_roots_and_fast_determinant_are_bit_for_bit() {
    use crate::params::{pad_stiffness_n_per_m2, Model, PadKind};
    let mut decks = vec![Model::reference()];
    let mut hard = Model::reference();
    let (kz, ky) = pad_stiffness_n_per_m2(PadKind::Hard);
    hard.support.pad_vertical_stiffness_n_per_m2 = kz;
    hard.support.pad_lateral_stiffness_n_per_m2 = ky;
    decks.push(hard);
    let mut light = Model::reference();
    light.rail.loss_factor = 1e-3;
    light.support.pad_loss_factor = 1e-3;
    decks.push(light);
    for m in &decks {
        let t = LateralTrack::new(&m.rail, &m.material, &m.support).unwrap();
        let mut f = 5.0;
        while f < 6000.0 {
            let zp = t.z_poly(2.0 * PI * f);
            let det = poly_det(&zp);
            assert_eq!(det, poly_det_general(&zp), "{f} Hz: fast poly_det");
            assert!(t.det_k.is_some());
            assert_eq!(det, t.det_poly(&zp), "{f} Hz: poly_det with constants");
            let mut lam = [ZERO; 6];
            aberth_roots(&det[..7], &mut lam, AberthOptions::default()).unwrap();
            let (g, _) = head_block(&zp, &det, &lam, f, t.section.head_lever_m).unwrap();
            let r = head_block_scalar(&zp, &det, &lam);
            for i in 0..2 {
                for j in 0..2 {
                    assert_eq!(g[i][j], r[i][j], "{f} Hz ({i},{j})");
                }
            }
            f *= 1.013;
        }
    }
}

/// The ω-form of det Z (`docs/model/discrete_support.md` §9.1 step 1): equal to the
/// frequency-by-frequency expansion where that has no cancellation (500–3000 Hz; at 5 Hz the
/// supported track's c_0 already differs by 1.8e-11), the free rail's structural zeros exact, and
/// nothing zeroed on the supported track.
#[test]
fn omega_form_of_the_determinant_equals_the_expansion() {
    let m = crate::params::Model::reference();
    let supported = LateralTrack::new(&m.rail, &m.material, &m.support).unwrap();
    let s = supported.section;
    let free = LateralTrack::free_rail(s, supported.web_factor).unwrap();
    let wd = free.det_w.expect("free rail has the ω-form");
    assert_eq!(wd.d[0][0], ZERO);
    assert_eq!(wd.d[0][1], ZERO);
    assert_eq!(wd.d[1][0], ZERO);
    let sup = OmegaDet::new(&supported.z_poly(0.0), &s.mass, &s.rotary_inertia);
    assert!(sup.d[0][0] != ZERO && sup.d[0][1] != ZERO && sup.d[1][0] != ZERO);
    for (t, w) in [(&supported, &sup), (&free, &wd)] {
        for f in [500.0, 800.0, 1650.0, 3000.0] {
            let omega = 2.0 * PI * f;
            let a = t.det_poly(&t.z_poly(omega));
            let b = w.at(omega);
            let scale = a.iter().map(|c| c.norm()).fold(0.0, f64::max);
            for i in 0..9 {
                // Each coefficient against its own size (and the polynomial's, for one
                // that is itself a cancellation).
                let tol = 1e-12 * a[i].norm() + 1e-15 * scale;
                assert!(
                    (a[i] - b[i]).norm() <= tol,
                    "{f} Hz c{i}: {} vs {}",
                    a[i],
                    b[i]
                );
            }
        }
    }
}

/// The free rail's smallest dispersion root at low frequency (the roll wave, λ ∝ ω²) is a
/// smooth function of the frequency: its fourth difference on a 0.1 % grid at 5 Hz is at the
/// truncation level (≈ 1e-12 relative). From the frequency-by-frequency expansion, whose
/// λ⁰ coefficient det Z0 is a cancellation of ≈ 10 digits there, the root carries noise of
/// ≈ 1e-7 relative and this fails (`docs/model/discrete_support.md` §9.1 step 1).
#[test]
fn free_rail_low_frequency_root_is_smooth() {
    let m = crate::params::Model::reference();
    let supported = LateralTrack::new(&m.rail, &m.material, &m.support).unwrap();
    let free = LateralTrack::free_rail(supported.section, supported.web_factor).unwrap();
    let mut expansion = free;
    expansion.det_w = None;
    let d4 = |t: &LateralTrack| {
        let lam: Vec<C> = (0..5)
            .map(|n| {
                let f = 5.0 * (1.0 + 1e-3 * n as f64);
                let mut roots = [ZERO; 6];
                let (w, _) = t.waves_from(f, &mut roots, false).unwrap();
                let k = w
                    .wavenumbers_per_m
                    .iter()
                    .copied()
                    .min_by(|a, b| a.norm().total_cmp(&b.norm()))
                    .unwrap();
                k * k
            })
            .collect();
        let d = lam[0] - 4.0 * lam[1] + 6.0 * lam[2] - 4.0 * lam[3] + lam[4];
        d.norm() / lam[2].norm()
    };
    let (new, old) = (d4(&free), d4(&expansion));
    eprintln!("fourth difference: ω-form {new:e}, per-frequency expansion {old:e}");
    assert!(new < 1e-10, "fourth difference {new:e}");
    // The truth the test rests on: the per-frequency expansion is noisy here.
    assert!(old > 1e-10, "expansion {old:e}");
}

/// [`separated_more_than`] decides as `min_separation(λ) > min` (its definition): six
/// roots with one pair placed at 0.5, 0.99, 1.01, 1.5, 2.5 and 10 times the threshold
/// distance (where the branch-free pre-test and the exact test disagree, and where they
/// agree), a repeated root and a NaN.
#[test]
fn separation_pre_test_decides_as_min_separation() {
    let min = RootTracker::MIN_SEPARATION;
    let base = [
        C::new(3.0, -1.0),
        C::new(-2.0, 0.5),
        C::new(0.7, 4.0),
        C::new(-5.0, -3.0),
        C::new(10.0, 0.2),
        C::new(0.1, -0.3),
    ];
    let dir = C::new(0.8, 0.6);
    let mut checked = 0;
    for factor in [0.5, 0.99, 1.01, 1.5, 2.5, 10.0] {
        let mut lam = base;
        lam[5] = lam[0] + dir * (min * factor * abs1(lam[0]) / abs1(dir));
        let exact = min_separation(&lam) > min;
        assert_eq!(separated_more_than(&lam, min), exact, "factor {factor}");
        assert_eq!(exact, factor > 1.0, "factor {factor}");
        checked += 1;
    }
    let mut rep = base;
    rep[3] = rep[1];
    assert!(!separated_more_than(&rep, min));
    let mut nan = base;
    nan[2] = C::new(f64::NAN, 0.0);
    assert!(!separated_more_than(&nan, min));
    assert!(separated_more_than(&base, min));
    assert_eq!(checked, 6);
}
