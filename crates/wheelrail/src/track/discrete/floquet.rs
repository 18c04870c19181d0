//! The infinite periodically supported rail, solved exactly by Floquet waves
//! (`docs/model/discrete_support.md` §§4–7).
//!
//! Generic over the rail model through its free waves: `NW` free waves (2 vertical, 6 HWF),
//! `NO` load/response directions (1 vertical, 2 HWF: T and M at R), `NS` support directions
//! (1 vertical, 2 HWF: pad shear and pad roll). Everything is per frequency: [`Bay::new`]
//! does the frequency-dependent work once (Floquet roots, reflection matrix ℛ, the one LU
//! factorisation serving both I ∓ 𝒯, §9.1 (9.1)); [`Bay::response`] is then cheap for any load position and
//! response position.

use crate::error::{Error, Result};
use crate::numerics::poly::{aberth_roots, abs1, quadratic_roots, AberthOptions};
use num_complex::Complex64;

type C = Complex64;
const ZERO: C = C::new(0.0, 0.0);
const ONE: C = C::new(1.0, 0.0);
/// Largest number of free waves handled (polynomial buffers).
const MAX_WAVES: usize = 7;

/// Relative distance below which two Floquet roots, or a root and a pole w_j, count as
/// coincident (`docs/model/discrete_support.md` §9.2).
const COINCIDENCE: f64 = 1e-12;
/// Largest relative residual |det A(w)| / (1 + Σ|terms|) accepted after the polish (§9.2).
const MAX_RESIDUAL: f64 = 1e-8;
/// Relative gap between the two candidate multipliers below which the direction of a
/// Floquet wave is undecidable (undamped propagating wave, §9.3).
const DIRECTION_GAP: f64 = 1e-9;

/// LU factors (row pivoting) of an N × N complex matrix with the pivots stored inverted, so
/// that a solve has no division (`numerics::linalg::Lu` keeps the pivots; the bay solves
/// several right-hand sides per factorisation, `docs/model/discrete_support.md` §9.1).
#[derive(Debug, Clone, Copy)]
struct Lu<const N: usize> {
    lu: [[C; N]; N],
    perm: [usize; N],
}

impl<const N: usize> Lu<N> {
    /// `None` when a pivot is zero, not finite, or below 1e-14 of its column's largest entry.
    fn new(a: [[C; N]; N]) -> Option<Self> {
        let mut lu = Lu {
            lu: a,
            perm: core::array::from_fn(|i| i),
        };
        lu.factor().then_some(lu)
    }

    /// Factor the matrix held in `self.lu` in place (no copy of the factors; the bay
    /// rebuilds its factorisation at every frequency); `false` as [`Lu::new`]'s `None`.
    fn factor(&mut self) -> bool {
        let a = &mut self.lu;
        let perm = &mut self.perm;
        *perm = core::array::from_fn(|i| i);
        for k in 0..N {
            let mut piv = k;
            let mut best = a[k][k].norm_sqr();
            let mut colmax = best;
            for (i, row) in a.iter().enumerate().skip(k + 1) {
                let v = row[k].norm_sqr();
                colmax = colmax.max(v);
                if v > best {
                    best = v;
                    piv = i;
                }
            }
            if best == 0.0 || !best.is_finite() || best < 1e-28 * colmax {
                return false;
            }
            if piv != k {
                a.swap(piv, k);
                perm.swap(piv, k);
            }
            let inv = recip(a[k][k]);
            a[k][k] = inv;
            let (top, rest) = a.split_at_mut(k + 1);
            let rk = &top[k];
            for row in rest.iter_mut() {
                let f = row[k] * inv;
                row[k] = f;
                for j in (k + 1)..N {
                    row[j] -= f * rk[j];
                }
            }
        }
        true
    }

    fn solve(&self, b: &[C; N]) -> [C; N] {
        let mut x: [C; N] = core::array::from_fn(|i| b[self.perm[i]]);
        for i in 0..N {
            let mut s = x[i];
            for j in 0..i {
                s -= self.lu[i][j] * x[j];
            }
            x[i] = s;
        }
        for i in (0..N).rev() {
            let mut s = x[i];
            for j in (i + 1)..N {
                s -= self.lu[i][j] * x[j];
            }
            x[i] = s * self.lu[i][i];
        }
        x
    }
}

/// The free rail's waves at one frequency, factored for the periodic solution
/// (`docs/model/discrete_support.md` §2): G_f(x) = Σ_j ρ̂_j φ̂_j φ̂_jᵀ e^{−ik_j|x|}, given
/// through the projections of φ̂_j on the load/response directions (`obs`) and on the
/// support directions B (`sup`, s_j = Bᵀφ̂_j).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct FreeWaves<const NW: usize, const NO: usize, const NS: usize> {
    /// Wavenumbers k_j (1/m), Im k_j < 0.
    pub k: [C; NW],
    /// ρ̂_j (units of G divided by the squared units of φ̂).
    pub rho: [C; NW],
    /// φ̂_jᵀo for each load/response direction o.
    pub obs: [[C; NO]; NW],
    /// s_j = Bᵀφ̂_j.
    pub sup: [[C; NS]; NW],
}

/// e^{−ik d}.
#[inline]
fn prop(k: C, d: f64) -> C {
    (C::new(0.0, -1.0) * k * d).exp()
}

/// The loaded bay's solution at one frequency (`docs/model/discrete_support.md` §§5–7).
///
/// (7.2) is solved in the form (C ∓ ΛE) y = r with y = C⁻¹(a ± b): then C⁻¹a and C⁻¹b (the
/// chains' Floquet amplitudes γ of §6) and ℛa = E C⁻¹a, ℛb = E C⁻¹b follow without forming
/// C⁻¹ or ℛ.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Bay<const NW: usize, const NO: usize, const NS: usize> {
    length_m: f64,
    k: [C; NW],
    rho: [C; NW],
    obs: [[C; NO]; NW],
    /// q_j = e^{−ik_jL}.
    q: [C; NW],
    /// Floquet multipliers μ_p, |μ_p| < 1.
    mu: [C; NW],
    /// κ_jp (6.1).
    kappa: [[C; NW]; NW],
    /// E (6.1).
    em: [[C; NW]; NW],
    /// LU of M, the common factor of C ∓ ΛE (`docs/model/discrete_support.md` §9.1, (9.1)).
    lu: Lu<NW>,
    /// Row and column scalings of (9.1): 1/(1 + q_j), 1/(1 − q_j), 1/(1 − μ_p), 1/(1 + μ_p).
    row_minus: [C; NW],
    row_plus: [C; NW],
    col_minus: [C; NW],
    col_plus: [C; NW],
}

/// 1/z with one real division (z finite, |z|² representable: the moduli here are within
/// 1e-150…1e150).
#[inline(always)]
fn recip(z: C) -> C {
    let n = 1.0 / (z.re * z.re + z.im * z.im);
    C::new(z.re * n, -z.im * n)
}

/// A square root of z (the principal one), without the polar round trip.
#[inline]
fn csqrt(z: C) -> C {
    let (x, y) = (z.re, z.im);
    let r = (x * x + y * y).sqrt();
    if r == 0.0 {
        return ZERO;
    }
    if x >= 0.0 {
        let a = (0.5 * (r + x)).sqrt();
        C::new(a, y / (2.0 * a))
    } else {
        let b = (0.5 * (r - x)).sqrt().copysign(y);
        C::new(y / (2.0 * b), b)
    }
}

/// sin z, cos z and e^{−2iz} for z = kL/2 (complex), one `sin_cos` and one exponential:
/// directly from the real and imaginary parts for |z| < 1 (no cancellation as kL → 0), from
/// e^{∓iz} otherwise (no cancellation for strongly decaying waves, whose e^{−2iz} is tiny).
#[inline]
fn half_angle(z: C) -> (C, C, C) {
    if abs1(z) < 1.0 {
        let (sx, cx) = z.re.sin_cos();
        let em = z.im.exp_m1();
        let sh = em * (em + 2.0) / (2.0 * (em + 1.0));
        let ch = 1.0 + em * em / (2.0 * (em + 1.0));
        let s = C::new(sx * ch, cx * sh);
        let c = C::new(cx * ch, -sx * sh);
        let h = c - C::new(0.0, 1.0) * s;
        (s, c, h * h)
    } else {
        let h = (C::new(0.0, -1.0) * z).exp();
        let g = recip(h);
        let s = (g - h) * C::new(0.0, -0.5);
        let c = (g + h) * 0.5;
        (s, c, h * h)
    }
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
fn floquet_roots<const NW: usize, const NS: usize>(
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
struct Secular<const NW: usize> {
    /// Per wave: f_j s_j0², f_j s_j0 s_j1, f_j s_j1² (the last two zero for N_s = 1).
    g: [[C; 3]; NW],
    /// K_d as [k00, k01, k10, k11] (k00 only for N_s = 1).
    kd: [C; 4],
    /// |T_j,00| + |T_j,11| (moduli; the residual scale of §9.2).
    tmag: [f64; NW],
    /// N_s = 2.
    two: bool,
}

#[cfg(test)]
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
    let (det, ddet) = det_from_y(&y, &dy, &sec.kd, sec.two);
    (det, ddet, mag, sr)
}

/// det A(w) and (det A)′(w) from the entries [Y₀₀, Y₀₁, Y₁₁] of the symmetric Y(w) and of
/// Y′(w), and K_d as [k00, k01, k10, k11]: A = I + Y K_d, A′ = Y′ K_d
/// (`docs/model/discrete_support.md` §9.1 step 2, the factored form of (5.3)); for N_s = 1
/// (`two` false) only Y₀₀ and k00 are used. The one place of this formula: [`det_lanes`]
/// (and the test reference [`det_fast`]) call it, so that both do the same operations in the
/// same order.
#[inline(always)]
fn det_from_y(y: &[C; 3], dy: &[C; 3], kd: &[C; 4], two: bool) -> (C, C) {
    let [k00, k01, k10, k11] = *kd;
    if !two {
        return (ONE + y[0] * k00, dy[0] * k00);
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

#[cfg(test)]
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
fn newton_track_scalar<const NW: usize>(
    sec: &Secular<NW>,
    wj: &[C; NW],
    w: &mut [C; NW],
) -> Option<[f64; NW]> {
    let mut res = [0.0; NW];
    for p in 0..NW {
        let mut z = w[p];
        let mut done = false;
        for _ in 0..MAX_NEWTON {
            let (f, df, mag, sr) = det_fast(sec, wj, z);
            let step = f * recip(df + f * sr);
            if !step.is_finite() {
                return None;
            }
            let r = abs1(f) / mag;
            let small = abs1(step) <= 1e-8 * abs1(z);
            z -= step;
            if small && r <= NEWTON_RESIDUAL {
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

/// Warm roots by Newton's method on P (P/P′ = det A/((det A)′ + det A Σ_j 1/(w − w_j))),
/// each root alone from its start in `w` (§9.1 step 2): stops when the step is below 1e-8
/// relative and the relative residual below [`NEWTON_RESIDUAL`], and applies the step as the
/// final polish, as [`rational_aberth`] does for all roots at once. Returns the relative residuals of the last evaluations, or `None` if a root did
/// not converge in [`MAX_NEWTON`] steps (the caller then checks the roots, §9.2: a
/// collision of two tracks or a root at a pole sends it to the Aberth fallback).
///
/// The six roots are iterated in lockstep, lane p performing exactly the operations of the
/// one-root-at-a-time iteration on root p (the same IEEE operations in the same order, so the
/// same bits; a lane that has stopped is no longer updated): the per-wave sums of det A are
/// then independent across lanes, which the compiler vectorises
/// (`docs/model/discrete_support.md` §9.1 step 2).
fn newton_track<const NW: usize>(
    sec: &Secular<NW>,
    wj: &[C; NW],
    w: &mut [C; NW],
) -> Option<[f64; NW]> {
    let mut res = [0.0; NW];
    let mut zr = w.map(|z| z.re);
    let mut zi = w.map(|z| z.im);
    let mut done = [false; NW];
    for _ in 0..MAX_NEWTON {
        let (f, df, mag, sr) = det_lanes(sec, wj, &zr, &zi);
        for p in 0..NW {
            if done[p] {
                continue;
            }
            let z = C::new(zr[p], zi[p]);
            let step = f[p] * recip(df[p] + f[p] * sr[p]);
            if !step.is_finite() {
                return None;
            }
            let r = abs1(f[p]) / mag[p];
            let small = abs1(step) <= 1e-8 * abs1(z);
            let z = z - step;
            (zr[p], zi[p]) = (z.re, z.im);
            if small && r <= NEWTON_RESIDUAL {
                res[p] = r;
                done[p] = true;
            }
        }
        if done.iter().all(|&d| d) {
            break;
        }
    }
    if !done.iter().all(|&d| d) {
        return None;
    }
    for p in 0..NW {
        w[p] = C::new(zr[p], zi[p]);
    }
    Some(res)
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
        (f[p], df[p]) = det_from_y(&y, &dy, &sec.kd, sec.two);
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
            res[p] = abs1(f) / mag;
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
        res[p] = abs1(f) / mag;
    }
    Ok(res)
}

/// The checks of §9.2 on roots `w` with relative residuals `res`.
fn check_roots<const NW: usize>(
    wj: &[C; NW],
    w: &[C; NW],
    res: &[f64; NW],
    freq_hz: f64,
) -> Result<()> {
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
            if abs1(w[p] - wj[j]) <= COINCIDENCE * abs1(wj[j]).max(abs1(w[p])) {
                return Err(Error::Singular {
                    what: "Floquet root at a free-wave pole (a wave the supports do not see)",
                    freq_hz,
                });
            }
        }
        for r in 0..p {
            if abs1(w[p] - w[r]) <= COINCIDENCE * abs1(w[p]).max(abs1(w[r])) {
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

impl<const NW: usize, const NO: usize, const NS: usize> Bay<NW, NO, NS> {
    /// Solve the periodic track at one frequency from the free waves, the per-support dynamic
    /// stiffness `kd` (N_s × N_s, acting through B) and the spacing `length_m`
    /// (`docs/model/discrete_support.md` §9.1).
    ///
    /// Errors: [`Error::Singular`] for coincident Floquet roots, an undecidable wave direction
    /// (no damping) or a singular C or I ∓ 𝒯; [`Error::NoConvergence`] if a Floquet root
    /// cannot be polished to the residual of §9.2.
    pub fn new(
        waves: &FreeWaves<NW, NO, NS>,
        kd: &[[C; NS]; NS],
        length_m: f64,
        freq_hz: f64,
    ) -> Result<Self> {
        let mut w = [ZERO; NW];
        Ok(Self::new_from(waves, kd, length_m, freq_hz, &mut w, false)?.0)
    }

    /// [`Bay::new`] with the Floquet roots w_p iterated from `w` when `warm` (the previous
    /// frequency's roots in a sweep; cold start otherwise, or if the warm iteration fails);
    /// `w` receives the roots used, and the flag says whether they were iterated from the
    /// start (same order). The result equals [`Bay::new`]'s to the rounding level of the
    /// roots.
    pub fn new_from(
        waves: &FreeWaves<NW, NO, NS>,
        kd: &[[C; NS]; NS],
        length_m: f64,
        freq_hz: f64,
        w: &mut [C; NW],
        warm: bool,
    ) -> Result<(Self, bool)> {
        let identity: [[C; NW]; NW] =
            core::array::from_fn(|r| core::array::from_fn(|c| if r == c { ONE } else { ZERO }));
        let lu = Lu::new(identity).ok_or(Error::Singular {
            what: "identity (placeholder factorisation)",
            freq_hz,
        })?;
        let mut bay = Bay {
            length_m,
            k: waves.k,
            rho: waves.rho,
            obs: waves.obs,
            q: [ZERO; NW],
            mu: [ZERO; NW],
            kappa: [[ZERO; NW]; NW],
            em: [[ZERO; NW]; NW],
            lu,
            row_minus: [ONE; NW],
            row_plus: [ONE; NW],
            col_minus: [ONE; NW],
            col_plus: [ONE; NW],
        };
        let warmed = bay.fill(waves, kd, length_m, freq_hz, w, warm)?;
        Ok((bay, warmed))
    }

    /// [`Bay::new_from`] into `self` (no copy of the solution; a sweep reuses one `Bay`).
    /// On an error `self` is left partly overwritten and must not be used.
    pub fn fill(
        &mut self,
        waves: &FreeWaves<NW, NO, NS>,
        kd: &[[C; NS]; NS],
        length_m: f64,
        freq_hz: f64,
        w: &mut [C; NW],
        warm: bool,
    ) -> Result<bool> {
        debug_assert!(NW <= MAX_WAVES && (NS == 1 || NS == 2));
        let l = length_m;
        self.length_m = l;
        self.k = waves.k;
        self.rho = waves.rho;
        self.obs = waves.obs;
        let i = C::new(0.0, 1.0);
        let q = &mut self.q;
        let mut wj = [ZERO; NW];
        let mut t = [[[ZERO; NS]; NS]; NW];
        let mut sec = Secular {
            g: [[ZERO; 3]; NW],
            kd: [kd[0][0], kd[0][NS - 1], kd[NS - 1][0], kd[NS - 1][NS - 1]],
            tmag: [0.0; NW],
            two: NS == 2,
        };
        for j in 0..NW {
            let (s, c, qj) = half_angle(waves.k[j] * (0.5 * l));
            wj[j] = s * s;
            let sin_kl = 2.0 * s * c;
            q[j] = qj;
            // T_j = (i sin(k_j L)/2) ρ̂_j s_j s_jᵀ K_d  (5.3)
            let f = 0.5 * i * sin_kl * waves.rho[j];
            let sj = &waves.sup[j];
            for a in 0..NS {
                for b in 0..NS {
                    let mut skd = ZERO;
                    for cc in 0..NS {
                        skd += sj[cc] * kd[cc][b];
                    }
                    t[j][a][b] = f * sj[a] * skd;
                }
            }
            let (s0, s1) = (sj[0], sj[NS - 1]);
            sec.g[j] = [f * s0 * s0, f * s0 * s1, f * s1 * s1];
            sec.tmag[j] = t[j][0][0].norm_sqr().sqrt()
                + if NS > 1 {
                    t[j][NS - 1][NS - 1].norm_sqr().sqrt()
                } else {
                    0.0
                };
        }
        let warmed = floquet_roots(&t, &sec, &wj, w, warm, freq_hz)?;
        // Multipliers μ_p (|μ| < 1) and null vectors ν_p (§5).
        let mu = &mut self.mu;
        let mut nu = [[ZERO; NS]; NW];
        for p in 0..NW {
            let wp = w[p];
            let root = 2.0 * csqrt(wp * wp - wp);
            let base = ONE - 2.0 * wp;
            let (mp, mm) = (base + root, base - root);
            let (np, nm) = (mp.norm_sqr(), mm.norm_sqr());
            // |m₊|² − |m₋|² relative to the larger: twice the relative gap of the moduli.
            if (np - nm).abs() <= 2.0 * DIRECTION_GAP * np.max(nm) {
                return Err(Error::Singular {
                    what: "undamped propagating Floquet wave (direction undecidable; give the rail a loss factor > 0)",
                    freq_hz,
                });
            }
            mu[p] = if np > nm { recip(mp) } else { recip(mm) };
            if NS == 1 {
                nu[p][0] = ONE;
            } else {
                let mut x = [[ZERO; NS]; NS];
                for j in 0..NW {
                    let r = recip(wp - wj[j]);
                    for a in 0..NS {
                        for b in 0..NS {
                            x[a][b] += t[j][a][b] * r;
                        }
                    }
                }
                let (a00, a01, a10, a11) = (ONE + x[0][0], x[0][1], x[1][0], ONE + x[1][1]);
                let v1 = [-a01, a00];
                let v2 = [a11, -a10];
                let (n1, n2) = (abs1(v1[0]) + abs1(v1[1]), abs1(v2[0]) + abs1(v2[1]));
                let (v, n) = if n1 >= n2 { (v1, n1) } else { (v2, n2) };
                if n.is_nan() || n <= 0.0 {
                    return Err(Error::Singular {
                        what: "Floquet null vector (A(w) vanishes)",
                        freq_hz,
                    });
                }
                nu[p][0] = v[0] / n;
                nu[p][NS - 1] = v[1] / n;
            }
        }
        // κ, E (6.1), and M of (9.1): C ∓ ΛE = diag(1 ± q) M diag(1 ∓ μ) with
        // M_jp = q_j κ_jp/((q_j − μ_p)(1 − q_j μ_p)) (`docs/model/discrete_support.md` §9.1),
        // one factorisation for both systems of (7.2).
        let kappa = &mut self.kappa;
        let em = &mut self.em;
        // K_d ν_p, once per wave p.
        // (Summed from zero in order b = 0, 1, …, as `Iterator::sum` does, without its call.)
        let mut kdnu = [[ZERO; NS]; NW];
        for p in 0..NW {
            for a in 0..NS {
                let mut acc = ZERO;
                for b in 0..NS {
                    acc += kd[a][b] * nu[p][b];
                }
                kdnu[p][a] = acc;
            }
        }
        for j in 0..NW {
            let qj = q[j];
            for p in 0..NW {
                let mut kn = ZERO;
                for a in 0..NS {
                    kn += waves.sup[j][a] * kdnu[p][a];
                }
                let kap = waves.rho[j] * kn;
                kappa[j][p] = kap;
                // 1/(q − μ) and 1/(1 − qμ) from one reciprocal of their product.
                let (d1, d2) = (qj - mu[p], ONE - qj * mu[p]);
                let r = recip(d1 * d2);
                em[j][p] = -kap * (d1 * r);
                self.lu.lu[j][p] = kap * qj * r;
            }
        }
        let singular = Error::Singular {
            what: "loaded-bay system C ∓ ΛE of the periodic track",
            freq_hz,
        };
        for j in 0..NW {
            // |q_j| < 1 and |μ_p| < 1 with damping; an exact zero factor is singular.
            let f = [ONE + q[j], ONE - q[j], ONE - mu[j], ONE + mu[j]];
            if f.iter().any(|z| z.norm_sqr() == 0.0) {
                return Err(singular);
            }
            self.row_minus[j] = recip(f[0]);
            self.row_plus[j] = recip(f[1]);
            self.col_minus[j] = recip(f[2]);
            self.col_plus[j] = recip(f[3]);
        }
        if !self.lu.factor() {
            return Err(singular);
        }
        Ok(warmed)
    }

    /// The Floquet multipliers μ_p (|μ_p| < 1) of the supported rail (§5).
    pub fn multipliers(&self) -> [C; NW] {
        self.mu
    }

    /// The chains' Floquet amplitudes (C⁻¹a, C⁻¹b) for a unit load along `load` at `x0_m`,
    /// with e_j and the propagators e^{−ik_jx₀}, e^{−ik_j(L−x₀)} (7.1–7.2).
    #[allow(clippy::type_complexity)]
    fn amplitudes(&self, e: &[C; NW], p0: &[C; NW], p1: &[C; NW]) -> ([C; NW], [C; NW]) {
        // (C ∓ ΛE) y = r through (9.1): y = diag(1 ∓ μ)⁻¹ M⁻¹ diag(1 ± q)⁻¹ r.
        let mut ru = [ZERO; NW];
        let mut rv = [ZERO; NW];
        for j in 0..NW {
            ru[j] = (p1[j] + p0[j]) * e[j] * self.row_minus[j];
            rv[j] = (p1[j] - p0[j]) * e[j] * self.row_plus[j];
        }
        let yu = self.lu.solve(&ru);
        let yv = self.lu.solve(&rv);
        let mut ga = [ZERO; NW];
        let mut gb = [ZERO; NW];
        for j in 0..NW {
            let (u, v) = (yu[j] * self.col_minus[j], yv[j] * self.col_plus[j]);
            ga[j] = 0.5 * (u + v);
            gb[j] = 0.5 * (u - v);
        }
        (ga, gb)
    }

    /// [`Bay::amplitudes`] for a load above a support (x₀ = 0, propagators 1 and q_j): the
    /// right-hand sides (1 ± q_j)e_j of (7.2) cancel the row factors of (9.1), so one solve
    /// z = M⁻¹e serves both systems, y = ±diag(1 ∓ μ_p)⁻¹ z (`docs/model/discrete_support.md`
    /// §9.1, (9.2)).
    #[allow(clippy::type_complexity)]
    fn amplitudes_at_support(&self, e: &[C; NW]) -> ([C; NW], [C; NW]) {
        let z = self.lu.solve(e);
        let mut ga = [ZERO; NW];
        let mut gb = [ZERO; NW];
        for j in 0..NW {
            let (u, v) = (z[j] * self.col_minus[j], z[j] * self.col_plus[j]);
            ga[j] = 0.5 * (u - v);
            gb[j] = 0.5 * (u + v);
        }
        (ga, gb)
    }

    /// E γ (6.1).
    #[inline]
    fn emit(&self, g: &[C; NW]) -> [C; NW] {
        let mut out = [ZERO; NW];
        for j in 0..NW {
            for n in 0..NW {
                out[j] += self.em[j][n] * g[n];
            }
        }
        out
    }

    fn project(&self, amp: &[C; NW]) -> [C; NO] {
        let mut out = [ZERO; NO];
        for o in 0..NO {
            for j in 0..NW {
                out[o] += self.obs[j][o] * amp[j];
            }
        }
        out
    }

    fn propagators(&self, x0_m: f64) -> ([C; NW], [C; NW]) {
        if x0_m <= 0.0 {
            // Above a support (x₀ ∈ [0, L), so x₀ = 0): e^{−ik·0} = 1 and q/1 = q, the
            // values the general expressions give there, without the exponentials.
            return ([ONE; NW], self.q);
        }
        let p0: [C; NW] = core::array::from_fn(|j| prop(self.k[j], x0_m));
        let p1: [C; NW] = core::array::from_fn(|j| self.q[j] * recip(p0[j]));
        (p0, p1)
    }

    /// Driving-point projections `out[load][o]` = oᵀq(x₀) for a unit load along each
    /// direction at `x0_m` ∈ [0, L) (7.3 at x = x₀; the propagators are shared).
    pub fn driving_point(&self, x0_m: f64) -> [[C; NO]; NO] {
        let (p0, p1) = self.propagators(x0_m);
        let mut out = [[ZERO; NO]; NO];
        for (load, o) in out.iter_mut().enumerate() {
            let e: [C; NW] = core::array::from_fn(|j| self.rho[j] * self.obs[j][load]);
            let (ga, gb) = if x0_m <= 0.0 {
                self.amplitudes_at_support(&e)
            } else {
                self.amplitudes(&e, &p0, &p1)
            };
            let (ra, rb) = (self.emit(&ga), self.emit(&gb));
            let amp: [C; NW] = core::array::from_fn(|j| e[j] + rb[j] * p0[j] + ra[j] * p1[j]);
            *o = self.project(&amp);
        }
        out
    }

    /// Response projections [oᵀq(x)] for a unit load along direction `load` at
    /// `x0_m` ∈ [0, L) and a response at any `x_m` (m) (`docs/model/discrete_support.md`
    /// §7.1–7.2).
    pub fn response(&self, x0_m: f64, x_m: f64, load: usize) -> [C; NO] {
        let l = self.length_m;
        let (p0, p1) = self.propagators(x0_m);
        let e: [C; NW] = core::array::from_fn(|j| self.rho[j] * self.obs[j][load]);
        let (ga, gb) = self.amplitudes(&e, &p0, &p1);
        let mut amp = [ZERO; NW];
        if (0.0..=l).contains(&x_m) {
            // (7.3)
            let (ra, rb) = (self.emit(&ga), self.emit(&gb));
            for j in 0..NW {
                amp[j] = e[j] * prop(self.k[j], (x_m - x0_m).abs())
                    + rb[j] * prop(self.k[j], x_m)
                    + ra[j] * prop(self.k[j], l - x_m);
            }
        } else {
            // (6.3) in the right chain (γ = C⁻¹a), or its mirror image in the left chain
            // (γ = C⁻¹b at x′ = L − x).
            let (gamma, xr) = if x_m > l { (ga, x_m) } else { (gb, l - x_m) };
            let m = (xr / l).floor().max(1.0);
            let xi = (xr - m * l).clamp(0.0, l);
            let mi = m as i32;
            let gm: [C; NW] = core::array::from_fn(|p| gamma[p] * self.mu[p].powi(mi));
            for j in 0..NW {
                let ex = prop(self.k[j], xi);
                let ey = prop(self.k[j], l - xi);
                let mut s = ZERO;
                for p in 0..NW {
                    s += gm[p]
                        * self.kappa[j][p]
                        * (ex * recip(self.mu[p] - self.q[j])
                            + ey * recip(ONE - self.q[j] * self.mu[p]));
                }
                amp[j] = -s;
            }
        }
        self.project(&amp)
    }
}

#[cfg(test)]
#[path = "floquet_tests.rs"]
mod tests;
