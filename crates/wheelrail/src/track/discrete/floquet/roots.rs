//! The Floquet roots w_p of (5.3) at one frequency: cold (polynomial and Aberth–Ehrlich),
//! warm (Newton tracking of each root, Aberth–Ehrlich fallback) and their checks
//! (`docs/model/discrete_support.md` §9.1 step 2, §9.2).

use super::{csqrt, recip, C, ONE, ZERO};
use crate::error::{Error, Result};
use crate::numerics::poly::{aberth_roots, abs1, quadratic_roots, AberthOptions};

/// Largest number of free waves handled (polynomial buffers).
pub(super) const MAX_WAVES: usize = 7;

/// Relative distance below which two Floquet roots, or a root and a pole w_j, count as
/// coincident (`docs/model/discrete_support.md` §9.2).
const COINCIDENCE: f64 = 1e-12;
/// Largest relative residual |det A(w)| / (1 + Σ|terms|) accepted after the polish (§9.2).
const MAX_RESIDUAL: f64 = 1e-8;
/// The rounding floor of a root in f64 (`docs/model/discrete_support.md` §9.2): a residual
/// |det A(w)| ≤ `ROUNDING_FLOOR` · |w|₁ · |(det A)′(w)| (a Newton correction within ≈ 4 units
/// of the last place of w, 4 · 2⁻⁵³) is the smallest that the representable w near the root
/// can give, and passes the test as well.
const ROUNDING_FLOOR: f64 = 2.0 * f64::EPSILON;

/// The relative residual of the checks of §9.2 for the cold polish and the warm Aberth
/// fallback (`docs/model/discrete_support.md` §9.2): |det A(w)| over the larger of the
/// terms' scale `mag` = 1 + Σ|T_j/(w − w_j)| and the rounding floor
/// [`ROUNDING_FLOOR`] · |w|₁ · |(det A)′(w)| / [`MAX_RESIDUAL`], so that the 1e-8 test passes
/// a root whose residual is either 1e-8 of the terms or at the floor that the rounding of w
/// itself sets (a root within ≈ 1e-10 relative of a pole w_j whose T_j is small: there
/// det A ≈ a + b/(w − w_j), |(det A)′| ≈ |a|/|w − w_j| is ~5e9 at the root and no f64 w has
/// |det A| ≤ 1e-8 mag). Only
/// the acceptance depends on it, never an iterate. The floor is formed only when the terms'
/// test fails (the common case pays one comparison; a passing residual is the same number).
#[inline]
fn cold_residual(f: C, df: C, mag: f64, w: C) -> f64 {
    let r = abs1(f) / mag;
    if r <= MAX_RESIDUAL {
        return r;
    }
    let floor = ROUNDING_FLOOR * abs1(w) * abs1(df) * (1.0 / MAX_RESIDUAL);
    abs1(f) / mag.max(floor)
}

/// det(I + X) and its derivative for the N_s × N_s matrix X = Σ_j T_j/(w − w_j)
/// (`docs/model/discrete_support.md` (5.3)); returns (det, d det/dw, magnitude of the terms,
/// Σ_j 1/(w − w_j)).
fn det_a<const NW: usize, const NS: usize>(
    t: &[[[C; NS]; NS]; NW],
    wj: &[C; NW],
    w: C,
) -> (C, C, f64, C) {
    let mut x = [[ZERO; NS]; NS];
    let mut dx = [[ZERO; NS]; NS];
    let mut mag = 1.0;
    let mut sr = ZERO;
    for j in 0..NW {
        let r = recip(w - wj[j]);
        sr += r;
        let r2 = r * r;
        for a in 0..NS {
            for b in 0..NS {
                x[a][b] += t[j][a][b] * r;
                dx[a][b] -= t[j][a][b] * r2;
            }
        }
        mag += abs1(t[j][0][0] * r)
            + if NS > 1 {
                abs1(t[j][NS - 1][NS - 1] * r)
            } else {
                0.0
            };
    }
    match NS {
        1 => (ONE + x[0][0], dx[0][0], mag, sr),
        _ => {
            let a00 = ONE + x[0][0];
            let a11 = ONE + x[1][1];
            let det = a00 * a11 - x[0][1] * x[1][0];
            let d = dx[0][0] * a11 + a00 * dx[1][1] - dx[0][1] * x[1][0] - x[0][1] * dx[1][0];
            (det, d, mag, sr)
        }
    }
}

/// The Floquet roots w_p of (5.3) into `w` (`docs/model/discrete_support.md` §9.1 step 2),
/// checked (§9.2). Warm (`warm`, N_w > 2): each root tracked alone by Newton's method on P
/// from its start ([`newton_track`], §9.1); if that fails or its roots fail the checks,
/// Aberth–Ehrlich on P(w) = det A(w) Π(w − w_j)
/// evaluated through the rational form, P′/P = (det A)′/det A + Σ_j 1/(w − w_j), from the
/// roots in `w`; if it fails, or its roots fail the checks, the cold start: the coefficients
/// of P (§5), its roots (quadratic formula, or Aberth–Ehrlich from the Newton polygon), and
/// Newton polishing on det A(w) itself.
pub(super) fn floquet_roots<const NW: usize, const NS: usize>(
    t: &[[[C; NS]; NS]; NW],
    sec: &Secular<NW>,
    wj: &[C; NW],
    w: &mut [C; NW],
    warm: bool,
    freq_hz: f64,
) -> Result<bool> {
    if warm && NW > 2 && w.iter().all(|z| z.is_finite()) {
        let mut trial = *w;
        if let Some(res) = newton_track(sec, wj, &mut trial) {
            if check_roots(wj, &trial, &res, freq_hz).is_ok() {
                *w = trial;
                return Ok(true);
            }
        }
        let mut trial = *w;
        if let Some(res) = rational_aberth(t, wj, &mut trial) {
            if check_roots(wj, &trial, &res, freq_hz).is_ok() {
                *w = trial;
                return Ok(true);
            }
        }
    }
    let res = cold_roots(t, wj, w)?;
    check_roots(wj, w, &res, freq_hz)?;
    Ok(false)
}

/// det A(w) of (5.3) in the factored form of `docs/model/discrete_support.md` §9.1 step 2:
/// T_j = f_j s_j s_jᵀ K_d (f_j = i sin(k_jL)ρ̂_j/2), so A(w) = I + Y(w) K_d with the
/// symmetric Y(w) = Σ_j f_j s_j s_jᵀ/(w − w_j) (three sums for N_s = 2, one for N_s = 1).
#[derive(Debug, Clone, Copy)]
pub(super) struct Secular<const NW: usize> {
    /// Per wave: f_j s_j0², f_j s_j0 s_j1, f_j s_j1² (the last two zero for N_s = 1).
    pub(super) g: [[C; 3]; NW],
    /// K_d as [k00, k01, k10, k11] (k00 only for N_s = 1).
    pub(super) kd: [C; 4],
    /// |T_j,00| + |T_j,11| (moduli; the residual scale of §9.2).
    pub(super) tmag: [f64; NW],
    /// N_s = 2.
    pub(super) two: bool,
    /// K_d diagonal (k01 = k10 = 0 exactly, as the HWF supports' L·diag(k_y*, k_φ*) of
    /// §3): the products by those zeros are left out (adding a product by an exact zero
    /// does not change a finite sum, so the values are the same).
    pub(super) diag: bool,
}

/// (det A, d det A/dw, 1 + Σ_j (|T_j,00| + |T_j,11|)/|w − w_j|, Σ_j 1/(w − w_j)) from the
/// factored form ([`Secular`]); the same quantities as [`det_a`] (its scale with moduli in
/// place of |re| + |im|).
#[inline]
fn det_fast<const NW: usize>(sec: &Secular<NW>, wj: &[C; NW], w: C) -> (C, C, f64, C) {
    // The same operations in the same order as one loop testing `sec.two` per wave; the
    // test is hoisted so that the two loops are straight-line code.
    let mut y = [ZERO; 3];
    let mut dy = [ZERO; 3];
    let mut mag = 1.0;
    let mut sr = ZERO;
    if sec.two {
        det_terms::<NW, 3>(sec, wj, w, &mut y, &mut dy, &mut mag, &mut sr);
    } else {
        det_terms::<NW, 1>(sec, wj, w, &mut y, &mut dy, &mut mag, &mut sr);
    }
    let (det, ddet) = det_from_y(&y, &dy, &sec.kd, sec.two, sec.diag);
    (det, ddet, mag, sr)
}

/// det A(w) and (det A)′(w) from the entries [Y₀₀, Y₀₁, Y₁₁] of the symmetric Y(w) and of
/// Y′(w), and K_d as [k00, k01, k10, k11]: A = I + Y K_d, A′ = Y′ K_d
/// (`docs/model/discrete_support.md` §9.1 step 2, the factored form of (5.3)); for N_s = 1
/// (`two` false) only Y₀₀ and k00 are used. The one place of this formula: [`det_lanes`]
/// (and the test reference [`det_fast`]) call it, so that both do the same operations in the
/// same order.
#[inline(always)]
pub(super) fn det_from_y(y: &[C; 3], dy: &[C; 3], kd: &[C; 4], two: bool, diag: bool) -> (C, C) {
    let [k00, k01, k10, k11] = *kd;
    if !two {
        return (ONE + y[0] * k00, dy[0] * k00);
    }
    if diag {
        // The expressions below with k01 = k10 = 0 (their terms by them dropped).
        let (a00, a01) = (ONE + y[0] * k00, y[1] * k11);
        let (a10, a11) = (y[1] * k00, ONE + y[2] * k11);
        let (d00, d01) = (dy[0] * k00, dy[1] * k11);
        let (d10, d11) = (dy[1] * k00, dy[2] * k11);
        return (
            a00 * a11 - a01 * a10,
            d00 * a11 + a00 * d11 - d01 * a10 - a01 * d10,
        );
    }
    // A = I + Y K, A′ = Y′ K.
    let a00 = ONE + y[0] * k00 + y[1] * k10;
    let a01 = y[0] * k01 + y[1] * k11;
    let a10 = y[1] * k00 + y[2] * k10;
    let a11 = ONE + y[1] * k01 + y[2] * k11;
    let d00 = dy[0] * k00 + dy[1] * k10;
    let d01 = dy[0] * k01 + dy[1] * k11;
    let d10 = dy[1] * k00 + dy[2] * k10;
    let d11 = dy[1] * k01 + dy[2] * k11;
    (
        a00 * a11 - a01 * a10,
        d00 * a11 + a00 * d11 - d01 * a10 - a01 * d10,
    )
}

/// The sums of [`det_fast`] over the waves, for the first `NY` of the three entries of Y.
#[inline(always)]
fn det_terms<const NW: usize, const NY: usize>(
    sec: &Secular<NW>,
    wj: &[C; NW],
    w: C,
    y: &mut [C; 3],
    dy: &mut [C; 3],
    mag: &mut f64,
    sr: &mut C,
) {
    let (mut yl, mut dyl, mut m, mut s) = (*y, *dy, *mag, *sr);
    for j in 0..NW {
        let d = w - wj[j];
        let nd = 1.0 / (d.re * d.re + d.im * d.im);
        let r = C::new(d.re * nd, -d.im * nd);
        s += r;
        let r2 = r * r;
        m += sec.tmag[j] * nd.sqrt();
        let g = &sec.g[j];
        for e in 0..NY {
            yl[e] += g[e] * r;
            dyl[e] -= g[e] * r2;
        }
    }
    (*y, *dy, *mag, *sr) = (yl, dyl, m, s);
}

/// Largest number of Newton steps per root in [`newton_track`].
const MAX_NEWTON: usize = 8;
/// Relative residual below which [`newton_track`] stops (with a step ≤ 1e-8 relative): the
/// check of §9.2, so that a root stopped alone passes it (a root with a small step but a
/// larger residual, near a pole, takes one more step instead of failing).
const NEWTON_RESIDUAL: f64 = MAX_RESIDUAL;

/// [`newton_track`] one root at a time with the scalar [`det_fast`]: the reference the
/// lane-wise version must equal bit for bit (tested).
#[cfg(test)]
pub(super) fn newton_track_scalar<const NW: usize>(
    sec: &Secular<NW>,
    wj: &[C; NW],
    w: &mut [C; NW],
) -> Option<[f64; NW]> {
    let mut res = [0.0; NW];
    // The first evaluation at every start, and the one-step acceptance (§9.1 step 2).
    let mut f = [ZERO; NW];
    let mut df = [ZERO; NW];
    let mut mag = [0.0; NW];
    let mut sr = [ZERO; NW];
    for p in 0..NW {
        (f[p], df[p], mag[p], sr[p]) = det_fast(sec, wj, w[p]);
    }
    let first = first_step(w, &f, &df, &mag, &sr)?;
    for p in 0..NW {
        let (mut z, stop) = first[p];
        if let Some(r) = stop {
            res[p] = r;
            w[p] = z;
            continue;
        }
        let mut done = false;
        for _ in 1..MAX_NEWTON {
            let (f, df, mag, sr) = det_fast(sec, wj, z);
            let (next, stop) = newton_update(z, f, df, mag, sr)?;
            z = next;
            if let Some(r) = stop {
                res[p] = r;
                done = true;
                break;
            }
        }
        if !done {
            return None;
        }
        w[p] = z;
    }
    Some(res)
}

/// Newton's method on P for each root alone, every root stopped only by a measured step
/// ≤ 1e-8 relative and polished by it (no one-step acceptance): the reference against which
/// the roots accepted by [`first_step`] are tested (`docs/model/discrete_support.md` (9.3)).
#[cfg(test)]
pub(super) fn newton_track_plain<const NW: usize>(
    sec: &Secular<NW>,
    wj: &[C; NW],
    w: &mut [C; NW],
) -> Option<[f64; NW]> {
    let mut res = [0.0; NW];
    for p in 0..NW {
        let mut z = w[p];
        let mut done = false;
        for _ in 0..4 * MAX_NEWTON {
            let (f, df, mag, sr) = det_fast(sec, wj, z);
            let (next, stop) = newton_update(z, f, df, mag, sr)?;
            z = next;
            if let Some(r) = stop {
                res[p] = r;
                done = true;
                break;
            }
        }
        if !done {
            return None;
        }
        w[p] = z;
    }
    Some(res)
}

/// For a test: at the starts `w`, the number of roots that [`first_step`] accepts by the
/// estimate (9.3), and the number it would otherwise have left for a second evaluation (those
/// not stopped by the measured step).
#[cfg(test)]
pub(super) fn newton_track_first_only<const NW: usize>(
    sec: &Secular<NW>,
    wj: &[C; NW],
    w: &mut [C; NW],
) -> Option<(usize, usize)> {
    let mut f = [ZERO; NW];
    let mut df = [ZERO; NW];
    let mut mag = [0.0; NW];
    let mut sr = [ZERO; NW];
    for p in 0..NW {
        (f[p], df[p], mag[p], sr[p]) = det_fast(sec, wj, w[p]);
    }
    let first = first_step(w, &f, &df, &mag, &sr)?;
    let (mut accepted, mut needed) = (0, 0);
    for p in 0..NW {
        let (_, stop) = newton_update(w[p], f[p], df[p], mag[p], sr[p])?;
        if stop.is_none() {
            needed += 1;
            if first[p].1.is_some() {
                accepted += 1;
            }
        }
    }
    Some((accepted, needed))
}

/// Largest estimated relative error |e₁|/|z₁| of a root accepted after one evaluation by
/// [`first_step`] (`docs/model/discrete_support.md` §9.1 step 2, (9.3)): below the rounding
/// of the roots that the two-evaluation stop leaves.
const ONE_STEP_ERROR: f64 = 1e-15;
/// Largest |a_m|/|z_p − z_m| (every other root's correction against its distance) for the
/// estimate (9.3) of root p to be used: the starts must be well separated on the scale of
/// their errors (two starts on one root, a missing root, fail it).
const ONE_STEP_SEPARATION: f64 = 1e-3;

/// The first evaluation's outcome for every root, from (det A, (det A)′, scale, Σ_j 1/(z − w_j))
/// at the starts `z` (`docs/model/discrete_support.md` §9.1 step 2): for each root the next
/// iterate and, if it is accepted, its relative residual. A root whose Newton step is already
/// ≤ 1e-8 relative (with the residual test) stops as in [`newton_update`] (z − s); otherwise the
/// Ehrlich–Aberth correction a_p = s_p/(1 − s_p S_p), S_p = Σ_{m≠p} 1/(z_p − z_m), is accepted
/// when the estimate (9.3) of its error, |e₁| ≈ |a_p|² Σ_{m≠p} |a_m|/|z_p − z_m|², is below
/// [`ONE_STEP_ERROR`] relative, every other start is separated from it by more than its own
/// correction / [`ONE_STEP_SEPARATION`], and the estimated residual |det A|/scale · |e₁|/|a_p|
/// passes [`NEWTON_RESIDUAL`]; a root not accepted goes on from the Newton iterate z − s.
/// `None` for a step that is not finite.
#[allow(clippy::type_complexity)]
#[inline(always)]
fn first_step<const NW: usize>(
    z: &[C; NW],
    f: &[C; NW],
    df: &[C; NW],
    mag: &[f64; NW],
    sr: &[C; NW],
) -> Option<[(C, Option<f64>); NW]> {
    let mut step = [ZERO; NW];
    let mut res = [0.0; NW];
    for p in 0..NW {
        step[p] = f[p] * recip(df[p] + f[p] * sr[p]);
        if !step[p].is_finite() {
            return None;
        }
        res[p] = abs1(f[p]) / mag[p];
    }
    // S_p and 1/|z_p − z_m|², each pair once (1/(z_m − z_p) = −1/(z_p − z_m)).
    let mut sum = [ZERO; NW];
    let mut inv2 = [[0.0; NW]; NW];
    for p in 0..NW {
        for m in 0..p {
            let d = z[p] - z[m];
            let nd = 1.0 / (d.re * d.re + d.im * d.im);
            let r = C::new(d.re * nd, -d.im * nd);
            sum[p] += r;
            sum[m] -= r;
            inv2[p][m] = nd;
            inv2[m][p] = nd;
        }
    }
    // (A loop rather than `from_fn`, whose closure was left out of line: a call per root.)
    let mut a = [ZERO; NW];
    for p in 0..NW {
        a[p] = step[p] * recip(ONE - step[p] * sum[p]);
    }
    let mut out = [(ZERO, None); NW];
    for p in 0..NW {
        let small = abs1(step[p]) <= 1e-8 * abs1(z[p]);
        if small && res[p] <= NEWTON_RESIDUAL {
            out[p] = (z[p] - step[p], Some(res[p]));
            continue;
        }
        out[p] = (z[p] - step[p], None);
        let mut e = 0.0;
        let mut separated = a[p].is_finite();
        for m in 0..NW {
            if m != p {
                let am = abs1(a[m]);
                separated &= am * am * inv2[p][m] <= ONE_STEP_SEPARATION * ONE_STEP_SEPARATION;
                e += am * inv2[p][m];
            }
        }
        let ap = abs1(a[p]);
        let e1 = ap * ap * e;
        let z1 = z[p] - a[p];
        let r1 = res[p] * (e1 / ap);
        if separated && e1 <= ONE_STEP_ERROR * abs1(z1) && r1 <= NEWTON_RESIDUAL {
            out[p] = (z1, Some(r1));
        }
    }
    Some(out)
}

/// Warm roots by Newton's method on P (P/P′ = det A/((det A)′ + det A Σ_j 1/(w − w_j))),
/// each root alone from its start in `w` (§9.1 step 2): stops when the step is below 1e-8
/// relative and the relative residual below [`NEWTON_RESIDUAL`], and applies the step as the
/// final polish, as [`rational_aberth`] does for all roots at once. Returns the relative
/// residuals of the last evaluations, or `None` if a root did not converge in
/// [`MAX_NEWTON`] steps (the caller then checks the roots, §9.2: a collision of two tracks or
/// a root at a pole sends it to the Aberth fallback).
///
/// The roots are iterated in lockstep, lane p performing exactly the operations of the
/// one-root-at-a-time iteration on root p (the same IEEE operations in the same order, so the
/// same bits; a lane that has stopped is no longer updated): the per-wave sums of det A are
/// then independent across lanes, which the compiler vectorises
/// (`docs/model/discrete_support.md` §9.1 step 2). Once at most [`SCALAR_TAIL`] roots are
/// left, they are finished one by one with the scalar evaluation [`det_fast`] (the same
/// operations as a lane, so again the same bits) instead of evaluating all the lanes.
pub(super) fn newton_track<const NW: usize>(
    sec: &Secular<NW>,
    wj: &[C; NW],
    w: &mut [C; NW],
) -> Option<[f64; NW]> {
    let mut res = [0.0; NW];
    let mut zr = w.map(|z| z.re);
    let mut zi = w.map(|z| z.im);
    let mut done = [false; NW];
    let mut left = NW;
    // The first evaluation at every start, with the one-step acceptance (9.3).
    let mut iter = 1;
    {
        let (f, df, mag, sr) = det_lanes(sec, wj, &zr, &zi);
        let first = first_step(w, &f, &df, &mag, &sr)?;
        for p in 0..NW {
            let (z, stop) = first[p];
            (zr[p], zi[p]) = (z.re, z.im);
            if let Some(r) = stop {
                res[p] = r;
                done[p] = true;
                left -= 1;
            }
        }
    }
    while iter < MAX_NEWTON && left > SCALAR_TAIL {
        iter += 1;
        let (f, df, mag, sr) = det_lanes(sec, wj, &zr, &zi);
        for p in 0..NW {
            if done[p] {
                continue;
            }
            let (z, stop) = newton_update(C::new(zr[p], zi[p]), f[p], df[p], mag[p], sr[p])?;
            (zr[p], zi[p]) = (z.re, z.im);
            if let Some(r) = stop {
                res[p] = r;
                done[p] = true;
                left -= 1;
            }
        }
    }
    for p in 0..NW {
        if done[p] {
            continue;
        }
        // The remaining lanes alone, with the iterations they have left.
        let mut z = C::new(zr[p], zi[p]);
        for _ in iter..MAX_NEWTON {
            let (f, df, mag, sr) = det_fast(sec, wj, z);
            let (next, stop) = newton_update(z, f, df, mag, sr)?;
            z = next;
            if let Some(r) = stop {
                res[p] = r;
                done[p] = true;
                break;
            }
        }
        if !done[p] {
            return None;
        }
        (zr[p], zi[p]) = (z.re, z.im);
    }
    for p in 0..NW {
        w[p] = C::new(zr[p], zi[p]);
    }
    Some(res)
}

/// Largest number of roots left that [`newton_track`] finishes one by one with [`det_fast`]
/// rather than with the lanes of [`det_lanes`] (which evaluate every lane): after the first
/// evaluation the lanes are worth it only when no root has stopped (measured on the
/// 1000-frequency sweep: 3 → 38.22 M, 4 → 38.19 M, 5 → 38.14 M, 6 → 38.17 M instructions for
/// the whole `discrete_cost` run; the roots are the same bits for any value).
const SCALAR_TAIL: usize = 5;

/// One Newton step of [`newton_track`] at `z` from (det A, (det A)′, residual scale,
/// Σ_j 1/(z − w_j)) there: the new iterate, and the relative residual if the root has
/// converged (step ≤ 1e-8 relative and residual ≤ [`NEWTON_RESIDUAL`]); `None` for a step
/// that is not finite.
#[inline(always)]
fn newton_update(z: C, f: C, df: C, mag: f64, sr: C) -> Option<(C, Option<f64>)> {
    let step = f * recip(df + f * sr);
    if !step.is_finite() {
        return None;
    }
    let r = abs1(f) / mag;
    let small = abs1(step) <= 1e-8 * abs1(z);
    let stop = (small && r <= NEWTON_RESIDUAL).then_some(r);
    Some((z - step, stop))
}

/// [`det_fast`] at NW points (zr + i zi) at once, lane by lane with exactly its operations
/// (split real and imaginary parts; the complex products written out as `Complex64`'s).
#[allow(clippy::type_complexity)]
#[inline(always)]
fn det_lanes<const NW: usize>(
    sec: &Secular<NW>,
    wj: &[C; NW],
    zr: &[f64; NW],
    zi: &[f64; NW],
) -> ([C; NW], [C; NW], [f64; NW], [C; NW]) {
    let ny = if sec.two { 3 } else { 1 };
    let (mut yr, mut yi) = ([[0.0; NW]; 3], [[0.0; NW]; 3]);
    let (mut dyr, mut dyi) = ([[0.0; NW]; 3], [[0.0; NW]; 3]);
    let mut mag = [1.0; NW];
    let (mut srr, mut sri) = ([0.0; NW], [0.0; NW]);
    for j in 0..NW {
        let (wr, wi) = (wj[j].re, wj[j].im);
        let tm = sec.tmag[j];
        let (mut rr, mut ri) = ([0.0; NW], [0.0; NW]);
        let (mut r2r, mut r2i) = ([0.0; NW], [0.0; NW]);
        for p in 0..NW {
            let (dr, di) = (zr[p] - wr, zi[p] - wi);
            let nd = 1.0 / (dr * dr + di * di);
            rr[p] = dr * nd;
            ri[p] = -di * nd;
            srr[p] += rr[p];
            sri[p] += ri[p];
            r2r[p] = rr[p] * rr[p] - ri[p] * ri[p];
            r2i[p] = rr[p] * ri[p] + ri[p] * rr[p];
            mag[p] += tm * nd.sqrt();
        }
        for e in 0..ny {
            let (gr, gi) = (sec.g[j][e].re, sec.g[j][e].im);
            for p in 0..NW {
                yr[e][p] += gr * rr[p] - gi * ri[p];
                yi[e][p] += gr * ri[p] + gi * rr[p];
                dyr[e][p] -= gr * r2r[p] - gi * r2i[p];
                dyi[e][p] -= gr * r2i[p] + gi * r2r[p];
            }
        }
    }
    let mut f = [ZERO; NW];
    let mut df = [ZERO; NW];
    let mut sr = [ZERO; NW];
    for p in 0..NW {
        let y = [0, 1, 2].map(|e| C::new(yr[e][p], yi[e][p]));
        let dy = [0, 1, 2].map(|e| C::new(dyr[e][p], dyi[e][p]));
        sr[p] = C::new(srr[p], sri[p]);
        (f[p], df[p]) = det_from_y(&y, &dy, &sec.kd, sec.two, sec.diag);
    }
    (f, df, mag, sr)
}

/// Warm Aberth–Ehrlich iteration (total step, at most 8 sweeps) on P through the rational
/// form; stops when every Newton step P/P′ is below 1e-8 relative and applies it as the
/// final polish (leaving an error of the order of its square). Returns the relative residuals |det A|/Σ|terms| of the last evaluation, or
/// `None` if it did not converge.
fn rational_aberth<const NW: usize, const NS: usize>(
    t: &[[[C; NS]; NS]; NW],
    wj: &[C; NW],
    w: &mut [C; NW],
) -> Option<[f64; NW]> {
    let mut res = [0.0; NW];
    let mut step = [ZERO; NW];
    for _ in 0..8 {
        let mut small = true;
        for p in 0..NW {
            let (f, df, mag, sr) = det_a(t, wj, w[p]);
            res[p] = cold_residual(f, df, mag, w[p]);
            // P/P′ = f/(f′ + f Σ r)
            step[p] = f * recip(df + f * sr);
            if !step[p].is_finite() {
                return None;
            }
            small &= abs1(step[p]) <= 1e-8 * abs1(w[p]);
        }
        if small {
            for p in 0..NW {
                w[p] -= step[p];
            }
            return Some(res);
        }
        let old = *w;
        for p in 0..NW {
            let mut sum = ZERO;
            for m in 0..NW {
                if m != p {
                    sum += recip(old[p] - old[m]);
                }
            }
            w[p] = old[p] - step[p] * recip(ONE - step[p] * sum);
        }
    }
    None
}

/// Cold roots: the polynomial P (§5), its roots, and up to three Newton steps on det A(w)
/// each kept only if it lowers |det A|. Returns the relative residuals.
fn cold_roots<const NW: usize, const NS: usize>(
    t: &[[[C; NS]; NS]; NW],
    wj: &[C; NW],
    w: &mut [C; NW],
) -> Result<[f64; NW]> {
    if NW == 2 && NS == 1 {
        // The vertical bay: P(w) = (w − w₀)(w − w₁) + T₀(w − w₁) + T₁(w − w₀) (§5), with
        // the operations of the general assembly below in its order, less its products by
        // 1 and 0 (the same values).
        let (m0, m1) = (ZERO - wj[0], ZERO - wj[1]);
        let (t0, t1) = (t[0][0][0], t[NW - 1][0][0]);
        let c0 = (ZERO - wj[1] * m0) + t0 * m1 + t1 * m0;
        let c1 = (m0 - wj[1]) + t0 + t1;
        // Its roots as `quadratic_roots` takes them (q = −(c₁ ± √(c₁² − 4c₀))/2 with the sign
        // that adds constructively; roots q and c₀/q), with the algebraic square root
        // [`csqrt`] for the polar one (rounding only; the polish below follows).
        let sq = csqrt(c1 * c1 - 4.0 * c0);
        let q = if (c1.conj() * sq).re >= 0.0 {
            -0.5 * (c1 + sq)
        } else {
            -0.5 * (c1 - sq)
        };
        (w[0], w[NW - 1]) = if q == ZERO { (q, q) } else { (q, c0 / q) };
        return Ok(polish_cold(t, wj, w));
    }
    let mut poly = product_except(wj, [usize::MAX, usize::MAX]);
    for j in 0..NW {
        let tr: C = (0..NS).map(|a| t[j][a][a]).sum();
        let p = product_except(wj, [j, usize::MAX]);
        for n in 0..NW {
            poly[n] += tr * p[n];
        }
    }
    if NS == 2 {
        for a in 0..NW {
            for b in (a + 1)..NW {
                let (x, y) = (&t[a], &t[b]);
                let d = x[0][0] * y[NS - 1][NS - 1] + x[NS - 1][NS - 1] * y[0][0]
                    - x[0][NS - 1] * y[NS - 1][0]
                    - x[NS - 1][0] * y[0][NS - 1];
                let p = product_except(wj, [a, b]);
                for n in 0..NW - 1 {
                    poly[n] += d * p[n];
                }
            }
        }
    }
    if NW == 2 {
        let (r0, r1) = quadratic_roots(poly[2], poly[1], poly[0])?;
        w[0] = r0;
        w[1] = r1;
    } else {
        aberth_roots(&poly[..=NW], &mut w[..], AberthOptions::default())?;
    }
    Ok(polish_cold(t, wj, w))
}

/// The cold roots' polish of [`cold_roots`]: up to three Newton steps on det A(w) each kept
/// only if it lowers |det A|; the relative residuals ([`cold_residual`]).
fn polish_cold<const NW: usize, const NS: usize>(
    t: &[[[C; NS]; NS]; NW],
    wj: &[C; NW],
    w: &mut [C; NW],
) -> [f64; NW] {
    let mut res = [0.0; NW];
    for p in 0..NW {
        let (mut f, mut df, mut mag, _) = det_a(t, wj, w[p]);
        for _ in 0..3 {
            if abs1(f) <= 1e-13 * mag || abs1(df).is_nan() || abs1(df) <= 0.0 {
                break;
            }
            let cand = w[p] - f * recip(df);
            let (f2, df2, mag2, _) = det_a(t, wj, cand);
            if cand.is_finite() && abs1(f2) < abs1(f) {
                w[p] = cand;
                (f, df, mag) = (f2, df2, mag2);
            } else {
                break;
            }
        }
        res[p] = cold_residual(f, df, mag, w[p]);
    }
    res
}

/// The checks of §9.2 on roots `w` with relative residuals `res`.
pub(super) fn check_roots<const NW: usize>(
    wj: &[C; NW],
    w: &[C; NW],
    res: &[f64; NW],
    freq_hz: f64,
) -> Result<()> {
    // |w_p|₁ and |w_j|₁ once (the same values the tests below used to recompute).
    let aw = w.map(abs1);
    let awj = wj.map(abs1);
    // All checks passed by the sufficient conditions |a − b|₁ > 1e-12 (|a|₁ + |b|₁) (which
    // imply the tests below, whose scale is the larger of the two), without branches: the
    // common case. Any doubt (a NaN included) falls to the exact tests, which decide.
    let mut clear = true;
    for p in 0..NW {
        clear &= res[p] <= MAX_RESIDUAL;
        for j in 0..NW {
            clear &= abs1(w[p] - wj[j]) > COINCIDENCE * (awj[j] + aw[p]);
        }
        for r in 0..p {
            clear &= abs1(w[p] - w[r]) > COINCIDENCE * (aw[p] + aw[r]);
        }
    }
    if clear {
        return Ok(());
    }
    for p in 0..NW {
        if res[p].is_nan() || res[p] > MAX_RESIDUAL {
            return Err(Error::NoConvergence {
                what: "Floquet root of the discretely supported rail",
                detail: format!(
                    "root {p} at {freq_hz} Hz: residual |det A(w)| = {:e} (relative) > {MAX_RESIDUAL:e}",
                    res[p]
                ),
            });
        }
        for j in 0..NW {
            if abs1(w[p] - wj[j]) <= COINCIDENCE * awj[j].max(aw[p]) {
                return Err(Error::Singular {
                    what: "Floquet root at a free-wave pole (a wave the supports do not see)",
                    freq_hz,
                });
            }
        }
        for r in 0..p {
            if abs1(w[p] - w[r]) <= COINCIDENCE * aw[p].max(aw[r]) {
                return Err(Error::Singular {
                    what: "coincident Floquet roots",
                    freq_hz,
                });
            }
        }
    }
    Ok(())
}

/// Ascending coefficients of Π_{l ∉ skip} (w − w_l), into a buffer of MAX_WAVES + 1.
fn product_except<const NW: usize>(wj: &[C; NW], skip: [usize; 2]) -> [C; MAX_WAVES + 1] {
    let mut p = [ZERO; MAX_WAVES + 1];
    p[0] = ONE;
    let mut deg = 0;
    for (l, &r) in wj.iter().enumerate() {
        if l == skip[0] || l == skip[1] {
            continue;
        }
        // p ← p·(w − r)
        for i in (0..=deg + 1).rev() {
            let hi = if i > 0 { p[i - 1] } else { ZERO };
            let lo = if i <= deg { p[i] } else { ZERO };
            p[i] = hi - r * lo;
        }
        deg += 1;
    }
    p
}
