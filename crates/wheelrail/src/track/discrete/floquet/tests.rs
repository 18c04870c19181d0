//! The factorised solve of (7.2) (`docs/model/discrete_support.md` §9.1, (9.1)) against the
//! direct one: C ∓ ΛE assembled entry by entry from (6.1) and factorised on its own.

use super::roots::{
    check_roots, det_from_y, newton_track, newton_track_first_only, newton_track_plain,
    newton_track_scalar, Secular,
};
use super::*;
use crate::track::discrete::DiscreteTrack;
use crate::Model;

/// Largest |x − y| / max|y| over the entries.
fn rel<const N: usize>(x: &[C; N], y: &[C; N]) -> f64 {
    let scale = y.iter().map(|z| z.norm()).fold(0.0, f64::max);
    x.iter()
        .zip(y)
        .map(|(a, b)| (a - b).norm())
        .fold(0.0, f64::max)
        / scale
}

/// The chains' amplitudes (C⁻¹a, C⁻¹b) of (7.2) from C ∓ ΛE of (6.1) directly, and the
/// worst relative difference from [`Bay::amplitudes`] over loads and positions.
fn worst<const NW: usize, const NO: usize, const NS: usize>(bay: &Bay<NW, NO, NS>) -> f64 {
    let (q, mu, kappa) = (bay.q, bay.mu, bay.kappa);
    let cm: [[C; NW]; NW] =
        core::array::from_fn(|j| core::array::from_fn(|p| kappa[j][p] * q[j] / (q[j] - mu[p])));
    let em: [[C; NW]; NW] =
        core::array::from_fn(|j| core::array::from_fn(|p| -kappa[j][p] / (ONE - q[j] * mu[p])));
    let minus = core::array::from_fn(|j| core::array::from_fn(|p| cm[j][p] - q[j] * em[j][p]));
    let plus = core::array::from_fn(|j| core::array::from_fn(|p| cm[j][p] + q[j] * em[j][p]));
    let (Some(lm), Some(lp)) = (Lu::new(minus), Lu::new(plus)) else {
        panic!("C ∓ ΛE singular");
    };
    let mut out: f64 = 0.0;
    for &x0 in &[0.0, 0.1, 0.15, 0.3, 0.45] {
        let p0: [C; NW] = core::array::from_fn(|j| prop(bay.k[j], x0));
        let p1: [C; NW] = core::array::from_fn(|j| prop(bay.k[j], bay.length_m - x0));
        let (b0, b1) = bay.propagators(x0);
        // The propagators of the bay (shortcut at x₀ = 0 included) are these.
        assert!(
            rel(&b0, &p0) <= 1e-15 && rel(&b1, &p1) <= 1e-14,
            "propagators at {x0}"
        );
        for load in 0..NO {
            let e: [C; NW] = core::array::from_fn(|j| bay.rho[j] * bay.obs[j][load]);
            let ru: [C; NW] = core::array::from_fn(|j| (p1[j] + p0[j]) * e[j]);
            let rv: [C; NW] = core::array::from_fn(|j| (p1[j] - p0[j]) * e[j]);
            let (yu, yv) = (lm.solve(&ru), lp.solve(&rv));
            let ga: [C; NW] = core::array::from_fn(|j| 0.5 * (yu[j] + yv[j]));
            let gb: [C; NW] = core::array::from_fn(|j| 0.5 * (yu[j] - yv[j]));
            let (fa, fb) = bay.amplitudes(&e, &b0, &b1);
            out = out.max(rel(&fa, &ga)).max(rel(&fb, &gb));
            if x0 == 0.0 {
                // Above a support, the one-solve form (9.2) that `driving_point` uses.
                let (sa, sb) = bay.amplitudes_at_support(&e);
                out = out.max(rel(&sa, &ga)).max(rel(&sb, &gb));
            }
        }
    }
    out
}

/// Tolerance 1e-12 relative (the two factorisations differ by rounding only; above a support
/// also the one-solve form (9.2)): reference deck,
/// L = 0.6 m and 0.3 m, 20 Hz–2.5 kHz including the lateral and vertical pinned–pinned
/// frequencies.
#[test]
fn factorised_bay_solve_equals_the_direct_one() {
    let model = Model::reference();
    for &l in &[0.6, 0.3] {
        let track = DiscreteTrack::new(&model, l).unwrap();
        let pp = track.pinned_pinned_hz().unwrap();
        let mut freqs = vec![20.0, 115.9, 400.0, 1000.0, 2500.0, pp.vertical_hz];
        freqs.extend(pp.lateral_all_hz.iter().filter(|&&f| f < 3000.0));
        for f in freqs {
            let sol = track.solve(f).unwrap();
            let (v, h) = (worst(&sol.vertical), worst(&sol.lateral));
            assert!(
                v <= 1e-12 && h <= 1e-12,
                "L {l} m, {f} Hz: vertical {v:e}, HWF {h:e}"
            );
        }
    }
}

/// The lane-wise Newton tracking of the Floquet roots ([`newton_track`]) against the kept
/// one-root-at-a-time reference ([`newton_track_scalar`]): identical bits (tolerance 0) at
/// every frequency of the 1000-point log grid 20–2500 Hz, from the sweep's own starts.
/// The factored form of (5.3) at one frequency of a sweep, as `Bay::fill` builds it.
fn secular_at(
    track: &DiscreteTrack,
    kd: &[[C; 2]; 2],
    l: f64,
    f: f64,
    free_roots: &mut [C; 6],
    warm: bool,
) -> ([C; 6], Secular<6>) {
    use crate::track::discrete::free;
    let (waves, _) = free::lateral_waves(&track.lateral_free, f, free_roots, warm).unwrap();
    let mut wj = [ZERO; 6];
    let mut sec = Secular {
        g: [[ZERO; 3]; 6],
        kd: [kd[0][0], kd[0][1], kd[1][0], kd[1][1]],
        tmag: [0.0; 6],
        two: true,
        diag: kd[0][1] == ZERO && kd[1][0] == ZERO,
    };
    for j in 0..6 {
        let (s, c, _) = half_angle(waves.k[j] * (0.5 * l));
        wj[j] = s * s;
        let fj = 0.5 * C::new(0.0, 1.0) * (2.0 * s * c) * waves.rho[j];
        let (s0, s1) = (waves.sup[j][0], waves.sup[j][1]);
        sec.g[j] = [fj * s0 * s0, fj * s0 * s1, fj * s1 * s1];
        sec.tmag[j] = (fj * s0 * (s0 * kd[0][0])).norm() + (fj * s1 * (s1 * kd[1][1])).norm();
    }
    (wj, sec)
}

#[test]
fn lane_newton_tracking_equals_the_scalar_one_bit_for_bit() {
    use crate::track::discrete::{free, DiscreteTracker};
    let model = Model::reference();
    let l = 0.6;
    let track = DiscreteTrack::new(&model, l).unwrap();
    let kd = free::lateral_support(&model.support, l);
    let mut tracker = DiscreteTracker::new();
    let mut compared = 0;
    for i in 0..1000 {
        let f = 20.0 * (2500.0_f64 / 20.0).powf(i as f64 / 999.0);
        let (mut free_roots, start, warm) = tracker.start(f);
        let (wj, sec) = secular_at(&track, &kd, l, f, &mut free_roots, warm);
        if warm {
            let (mut a, mut b) = (start, start);
            let (ra, rb) = (
                newton_track(&sec, &wj, &mut a),
                newton_track_scalar(&sec, &wj, &mut b),
            );
            let bits = |w: &[C; 6]| w.map(|z| (z.re.to_bits(), z.im.to_bits()));
            let rbits = |r: Option<[f64; 6]>| r.map(|r| r.map(f64::to_bits));
            assert_eq!(rbits(ra), rbits(rb), "{f} Hz: residuals");
            if ra.is_some() {
                assert_eq!(bits(&a), bits(&b), "{f} Hz: roots");
                compared += 1;
            }
        }
        // Advance the tracker as the sweep does.
        let mut t2 = tracker;
        track.solve_tracked(f, &mut t2).unwrap();
        tracker = t2;
    }
    assert!(compared > 900, "only {compared} warm frequencies compared");
}

/// The one-step acceptance of the Floquet roots ((9.3), [`newton_track`]) against Newton's
/// method with the measured stop only ([`newton_track_plain`]), from the sweep's own starts:
/// every root within 1e-14 relative (the error (9.3) allows 1e-15 plus the rounding of the two
/// polished roots), on the 1000-point log grid 20–2500 Hz and a 0.05 % grid over ±2 % of the
/// lateral pinned–pinned frequencies below 3 kHz, at L = 0.6 and 0.3 m; and at least half of
/// the roots not stopped by the measured step are accepted after one evaluation.
#[test]
fn one_step_roots_equal_the_newton_converged_ones() {
    use crate::track::discrete::{free, DiscreteTracker};
    let model = Model::reference();
    for &l in &[0.6, 0.3] {
        let track = DiscreteTrack::new(&model, l).unwrap();
        let kd = free::lateral_support(&model.support, l);
        let pp = track.pinned_pinned_hz().unwrap();
        let mut grids: Vec<Vec<f64>> = vec![(0..1000)
            .map(|i| 20.0 * (2500.0_f64 / 20.0).powf(i as f64 / 999.0))
            .collect()];
        for &fp in pp.lateral_all_hz.iter().filter(|&&f| f < 3000.0) {
            grids.push((0..81).map(|i| fp * (0.98 + 0.0005 * i as f64)).collect());
        }
        let (mut worst, mut compared, mut one_step, mut needed) = (0.0f64, 0, 0, 0);
        for grid in grids {
            let mut tracker = DiscreteTracker::new();
            for &f in &grid {
                let (mut free_roots, start, warm) = tracker.start(f);
                let (wj, sec) = secular_at(&track, &kd, l, f, &mut free_roots, warm);
                if warm {
                    let (mut a, mut b) = (start, start);
                    let (ra, rb) = (
                        newton_track(&sec, &wj, &mut a),
                        newton_track_plain(&sec, &wj, &mut b),
                    );
                    if let (Some(_), Some(_)) = (ra, rb) {
                        for p in 0..6 {
                            worst = worst.max((a[p] - b[p]).norm() / b[p].norm());
                        }
                        compared += 1;
                    }
                    // How many roots the first evaluation settles, by the measured step
                    // and by (9.3).
                    let mut c = start;
                    if let Some((acc, need)) = newton_track_first_only(&sec, &wj, &mut c) {
                        one_step += acc;
                        needed += need;
                    }
                }
                let mut t2 = tracker;
                track.solve_tracked(f, &mut t2).unwrap();
                tracker = t2;
            }
        }
        assert!(
            compared > 1000,
            "L {l}: only {compared} frequencies compared"
        );
        assert!(worst <= 1e-14, "L {l}: one-step roots differ by {worst:e}");
        assert!(
            2 * one_step >= needed,
            "L {l}: (9.3) accepted {one_step} of {needed} roots"
        );
        eprintln!("L {l}: worst {worst:e}, (9.3) accepted {one_step} of {needed} ({compared} frequencies)");
    }
}

/// Above a support the driving point has its own path (the propagators 1 and q_j written
/// in, the two products of E in one pass): against the general response (7.3) at
/// x = x₀ = 0 through [`Bay::amplitudes`] — 1e-12 relative (rounding only), reference deck,
/// both rail models, 20 Hz–2.5 kHz.
#[test]
fn driving_point_above_a_support_equals_the_general_response() {
    let track = DiscreteTrack::new(&Model::reference(), 0.6).unwrap();
    for f in [20.0, 115.9, 400.0, 1000.0, 2500.0] {
        let sol = track.solve(f).unwrap();
        let v = sol.vertical.driving_point(0.0);
        let lat = sol.lateral.driving_point(0.0);
        assert!(
            rel(&v[0], &sol.vertical.response(0.0, 0.0, 0)) <= 1e-12,
            "{f} Hz vertical"
        );
        for load in 0..2 {
            let r = sol.lateral.response(0.0, 0.0, load);
            let d = rel(&lat[load], &r);
            assert!(d <= 1e-12, "{f} Hz lateral load {load}: {d:e}");
        }
    }
}

/// The checks of §9.2 decide as their definition (coincidence when
/// |a − b|₁ ≤ 1e-12 max(|a|₁, |b|₁), residual ≤ 1e-8), written here independently, on roots
/// placed at 0.5, 0.99, 1.01, 1.5 and 3 times that distance from a pole and from another
/// root (where the branch-free pre-test and the exact test disagree, and where they agree),
/// and on residuals 0, 1e-8, 2e-8 and NaN.
#[test]
fn root_checks_decide_as_their_definition() {
    let wj = [C::new(0.3, -0.2), C::new(-1.1, 0.4), C::new(2.0, 0.7)];
    let base = [C::new(0.9, 0.1), C::new(-0.4, -0.6), C::new(1.3, 0.5)];
    let exact = |w: &[C; 3], res: &[f64; 3]| {
        let close = |a: C, b: C| abs1(a - b) <= 1e-12 * abs1(a).max(abs1(b));
        (0..3).all(|p| {
            !(res[p].is_nan() || res[p] > 1e-8)
                && (0..3).all(|j| !close(w[p], wj[j]))
                && (0..p).all(|r| !close(w[p], w[r]))
        })
    };
    let mut cases = 0;
    for factor in [0.5, 0.99, 1.01, 1.5, 3.0] {
        for res0 in [0.0, 1e-8, 2e-8, f64::NAN] {
            // Root 1 near pole 0 and root 2 near root 0, along a diagonal direction.
            let dir = C::new(0.6, -0.8);
            let mut w = base;
            let s = 1e-12 * abs1(wj[0]) * factor / abs1(dir);
            w[1] = wj[0] + dir * s;
            let t = 1e-12 * abs1(w[0]) * factor / abs1(dir);
            let mut w2 = base;
            w2[2] = w2[0] + dir * t;
            let res = [res0, 0.0, 1e-9];
            for roots in [w, w2, base] {
                let got = check_roots(&wj, &roots, &res, 100.0).is_ok();
                assert_eq!(
                    got,
                    exact(&roots, &res),
                    "factor {factor}, residual {res0}: {roots:?}"
                );
                cases += 1;
            }
        }
    }
    assert_eq!(cases, 60);
}

/// det A and (det A)′ from Y with a diagonal K_d: the form without the products by the
/// zeros (`Secular::diag`) against the full expressions on the same K_d — identical bits
/// (tolerance 0), on 200 pseudo-random Y, Y′ spanning 1e-6…1e6.
#[test]
fn diagonal_support_determinant_equals_the_full_one_bit_for_bit() {
    let mut state = 0x2545_f491_4f6c_dd1du64;
    let mut next = || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        let u = (state >> 11) as f64 / (1u64 << 53) as f64;
        (u - 0.5) * 10f64.powf(12.0 * u - 6.0)
    };
    for _ in 0..200 {
        let kd = [C::new(next(), next()), ZERO, ZERO, C::new(next(), next())];
        let y: [C; 3] = core::array::from_fn(|_| C::new(next(), next()));
        let dy: [C; 3] = core::array::from_fn(|_| C::new(next(), next()));
        let (a, b) = (
            det_from_y(&y, &dy, &kd, true, true),
            det_from_y(&y, &dy, &kd, true, false),
        );
        for (u, v) in [(a.0, b.0), (a.1, b.1)] {
            assert!(
                u.re.to_bits() == v.re.to_bits() && u.im.to_bits() == v.im.to_bits(),
                "{u} vs {v}"
            );
        }
    }
}
