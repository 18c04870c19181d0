//! Complex polynomial arithmetic and roots.
//!
//! Polynomials are stored as coefficient slices in **ascending** order:
//! `c[0] + c[1] z + … + c[n] zⁿ`. Nothing here allocates; callers pass output slices, so
//! these helpers can sit in per-frequency hot loops (`docs/model/track.md` §3.4 uses them
//! for the degree-6 dispersion polynomial of the head–web–foot model).
//!
//! Roots: Aberth–Ehrlich simultaneous iteration (Aberth 1973, Math. Comp. 27; Bini 1996,
//! Numer. Algorithms 13) from deterministic starting points on a circle, followed by one
//! Newton polishing step per root.

use crate::error::{Error, Result};
use num_complex::Complex64;

/// |re| + |im|: a modulus within a factor √2 of |z|, cheap and free of overflow; used for
/// every convergence test here (the true modulus costs a `hypot`).
#[inline]
pub fn abs1(z: Complex64) -> f64 {
    z.re.abs() + z.im.abs()
}

/// Value of the polynomial `c` (ascending coefficients) at `z` (Horner).
pub fn eval(c: &[Complex64], z: Complex64) -> Complex64 {
    let mut p = Complex64::new(0.0, 0.0);
    for &ci in c.iter().rev() {
        p = p * z + ci;
    }
    p
}

/// Value and first derivative of the polynomial `c` (ascending coefficients) at `z`.
pub fn eval_with_derivative(c: &[Complex64], z: Complex64) -> (Complex64, Complex64) {
    let zero = Complex64::new(0.0, 0.0);
    let mut p = zero;
    let mut dp = zero;
    for &ci in c.iter().rev() {
        dp = dp * z + p;
        p = p * z + ci;
    }
    (p, dp)
}

/// Product `a·b` written into `out[..a.len() + b.len() − 1]`; the rest of `out` is zeroed.
///
/// Returns [`Error::InvalidParameter`] if `out` is too short or an input is empty.
pub fn mul_into(a: &[Complex64], b: &[Complex64], out: &mut [Complex64]) -> Result<()> {
    if a.is_empty() || b.is_empty() {
        return Err(Error::InvalidParameter {
            name: "polynomial length",
            value: 0.0,
            allowed: "≥ 1 coefficient".into(),
        });
    }
    let n = a.len() + b.len() - 1;
    if out.len() < n {
        return Err(Error::InvalidParameter {
            name: "output polynomial length",
            value: out.len() as f64,
            allowed: format!("≥ {n}"),
        });
    }
    out.iter_mut().for_each(|o| *o = Complex64::new(0.0, 0.0));
    for (i, &ai) in a.iter().enumerate() {
        for (j, &bj) in b.iter().enumerate() {
            out[i + j] += ai * bj;
        }
    }
    Ok(())
}

/// The two roots of `a z² + b z + c = 0` (a ≠ 0), computed without cancellation:
/// q = −(b + sgn·√(b² − 4ac))/2 with the sign that makes |q| largest; roots q/a and c/q.
///
/// Returns [`Error::InvalidParameter`] when `a = 0`.
pub fn quadratic_roots(a: Complex64, b: Complex64, c: Complex64) -> Result<(Complex64, Complex64)> {
    if is_zero(a) || !a.is_finite() {
        return Err(Error::InvalidParameter {
            name: "leading coefficient of quadratic",
            value: a.norm(),
            allowed: "non-zero and finite".into(),
        });
    }
    let sq = (b * b - 4.0 * a * c).sqrt();
    // Choose the sign so that b and ±sq add constructively.
    let q = if (b.conj() * sq).re >= 0.0 {
        -0.5 * (b + sq)
    } else {
        -0.5 * (b - sq)
    };
    if is_zero(q) {
        // b = 0 and c = 0: double root at zero.
        return Ok((q, q));
    }
    Ok((q / a, c / q))
}

/// Options of [`aberth_roots`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AberthOptions {
    /// Relative tolerance on the Newton correction, |Δz| ≤ tol·max(|z|, tiny) (–).
    pub relative_tolerance: f64,
    /// Maximum number of simultaneous sweeps.
    pub max_iterations: usize,
}

impl Default for AberthOptions {
    fn default() -> Self {
        AberthOptions {
            relative_tolerance: 1e-14,
            max_iterations: 200,
        }
    }
}

/// All roots of the polynomial `c` (ascending coefficients, degree n = c.len() − 1 ≥ 1,
/// `c[n]` ≠ 0), written into `roots[..n]`, by the Aberth–Ehrlich iteration
///
/// z_j ← z_j − w_j / (1 − w_j Σ_{m≠j} 1/(z_j − z_m)),  w_j = p(z_j)/p′(z_j),
///
/// started from n points on the circle of radius (|c0|/|cn|)^{1/n} (the geometric mean of
/// the root moduli) at angles 2πj/n + 0.4 (deterministic), then polished by one Newton
/// step each. A root is converged when its correction is below `relative_tolerance`
/// or when |p(z)| ≤ 8nε Σ|c_i||z|ⁱ (the rounding level of Horner's rule: nothing more can
/// be resolved). Returns the number of sweeps.
///
/// Errors: [`Error::InvalidParameter`] for a zero or non-finite leading coefficient or a
/// short `roots`; [`Error::NoConvergence`] if the tolerance is not met in
/// `opts.max_iterations` sweeps.
pub fn aberth_roots(
    c: &[Complex64],
    roots: &mut [Complex64],
    opts: AberthOptions,
) -> Result<usize> {
    let n = check_polynomial(c, roots)?;
    // Zero roots are deflated exactly (c0 = c1 = … = 0).
    let zeros = c.iter().take_while(|x| is_zero(**x)).count();
    for r in roots.iter_mut().take(zeros) {
        *r = Complex64::new(0.0, 0.0);
    }
    let c = &c[zeros..];
    let m = n - zeros;
    if m == 0 {
        return Ok(0);
    }
    let roots = &mut roots[zeros..zeros + m];
    initial_guesses(c, roots);
    aberth_iterate(c, roots, opts)
}

/// All roots of the polynomial `c` (ascending, degree N = c.len() − 1), as
/// [`aberth_roots`] finds them, but iterated from the caller's approximations in `roots`:
/// a warm start, e.g. from the roots of a neighbouring member of a family of polynomials
/// (`docs/model/track.md` "Performance"). The order of the roots follows the starting
/// points.
///
/// Each sweep evaluates p and p′ at all N approximations (split real/imaginary arrays,
/// one lane per root, which the compiler vectorises), then either stops or applies the
/// Aberth–Ehrlich correction to all of them at once (total-step form; cubically
/// convergent like the single-step form of [`aberth_roots`]). It stops when the Newton
/// step p(z)/p′(z) of *every* approximation is at most √tol/1000 relative (tol =
/// `relative_tolerance`; 1e-10 by default): that step is then applied as the final
/// polish, which leaves an error of the order of its square (≈ 1e-20 relative), below the
/// rounding level of Horner's rule — the same set of roots as [`aberth_roots`] gives, to
/// that level. From starts within ≈ 1e-3 relative this takes one or two sweeps. A root
/// that cannot be resolved to that level (a near-multiple root, whose rounding-level
/// Newton steps stay larger) makes it fail rather than stop early, so that a caller can
/// fall back on [`aberth_roots`].
///
/// A polynomial with a zero root (c0 = 0) is handed to [`aberth_roots`] (cold start),
/// whose exact deflation needs no start. Returns the number of sweeps.
///
/// Errors: [`Error::InvalidParameter`] for c.len() ≠ N + 1, a zero or non-finite leading
/// coefficient, non-finite coefficients or a non-finite starting point;
/// [`Error::NoConvergence`] if the stopping rule is not met in `opts.max_iterations`
/// sweeps or an approximation becomes non-finite.
pub fn aberth_roots_from<const N: usize>(
    c: &[Complex64],
    roots: &mut [Complex64; N],
    opts: AberthOptions,
) -> Result<usize> {
    if c.len() != N + 1 {
        return Err(Error::InvalidParameter {
            name: "polynomial length",
            value: c.len() as f64,
            allowed: format!("{} (degree {N})", N + 1),
        });
    }
    check_polynomial(c, roots)?;
    if is_zero(c[0]) {
        return aberth_roots(c, roots, opts);
    }
    if roots.iter().any(|z| !z.is_finite()) {
        return Err(Error::InvalidParameter {
            name: "Aberth starting point",
            value: f64::NAN,
            allowed: "finite".into(),
        });
    }
    let accept = opts.relative_tolerance.sqrt() * 1e-3;
    let mut zr = roots.map(|z| z.re);
    let mut zi = roots.map(|z| z.im);
    for it in 1..=opts.max_iterations {
        // p and p′ at every approximation (Horner, lane-wise).
        let (mut pr, mut pi) = ([0.0; N], [0.0; N]);
        let (mut dr, mut di) = ([0.0; N], [0.0; N]);
        for ck in c.iter().rev() {
            for k in 0..N {
                let (nr, ni) = (dr[k] * zr[k] - di[k] * zi[k], dr[k] * zi[k] + di[k] * zr[k]);
                dr[k] = nr + pr[k];
                di[k] = ni + pi[k];
                let (qr, qi) = (pr[k] * zr[k] - pi[k] * zi[k], pr[k] * zi[k] + pi[k] * zr[k]);
                pr[k] = qr + ck.re;
                pi[k] = qi + ck.im;
            }
        }
        // Newton steps w = p/p′.
        let (mut wr, mut wi) = ([0.0; N], [0.0; N]);
        let mut small = true;
        let mut finite = true;
        for k in 0..N {
            let inv = 1.0 / (dr[k] * dr[k] + di[k] * di[k]);
            wr[k] = (pr[k] * dr[k] + pi[k] * di[k]) * inv;
            wi[k] = (pi[k] * dr[k] - pr[k] * di[k]) * inv;
            let w1 = wr[k].abs() + wi[k].abs();
            small &= w1 <= accept * (zr[k].abs() + zi[k].abs());
            finite &= w1.is_finite();
        }
        if !finite {
            break;
        }
        if small {
            for k in 0..N {
                roots[k] = Complex64::new(zr[k] - wr[k], zi[k] - wi[k]);
            }
            return Ok(it);
        }
        if it == opts.max_iterations {
            break;
        }
        // Σ_{m≠k} 1/(z_k − z_m), each pair once (antisymmetric).
        let (mut sr, mut si) = ([0.0; N], [0.0; N]);
        for k in 0..N {
            for m in 0..k {
                let (ar, ai) = (zr[k] - zr[m], zi[k] - zi[m]);
                let r = 1.0 / (ar * ar + ai * ai);
                let (qr, qi) = (ar * r, -ai * r);
                sr[k] += qr;
                si[k] += qi;
                sr[m] -= qr;
                si[m] -= qi;
            }
        }
        // z ← z − w/(1 − w s).
        for k in 0..N {
            let er = 1.0 - (wr[k] * sr[k] - wi[k] * si[k]);
            let ei = -(wr[k] * si[k] + wi[k] * sr[k]);
            let inv = 1.0 / (er * er + ei * ei);
            zr[k] -= (wr[k] * er + wi[k] * ei) * inv;
            zi[k] -= (wi[k] * er - wr[k] * ei) * inv;
        }
    }
    Err(Error::NoConvergence {
        what: "warm-started Aberth–Ehrlich polynomial roots",
        detail: format!(
            "degree {N}, {} sweeps, Newton steps not below {accept:e} relative",
            opts.max_iterations
        ),
    })
}

/// Exact zero test (both parts); equivalent to `z.norm() == 0.0` without the `hypot`.
#[inline]
pub(crate) fn is_zero(z: Complex64) -> bool {
    z.re == 0.0 && z.im == 0.0
}

/// Shared argument checks of the root finders; returns the degree n.
fn check_polynomial(c: &[Complex64], roots: &[Complex64]) -> Result<usize> {
    let n = c.len().saturating_sub(1);
    if n == 0 {
        return Err(Error::InvalidParameter {
            name: "polynomial degree",
            value: 0.0,
            allowed: "≥ 1".into(),
        });
    }
    if roots.len() < n {
        return Err(Error::InvalidParameter {
            name: "roots buffer length",
            value: roots.len() as f64,
            allowed: format!("≥ {n}"),
        });
    }
    let lead = c[n];
    if is_zero(lead) || !lead.is_finite() || c.iter().any(|x| !x.is_finite()) {
        return Err(Error::InvalidParameter {
            name: "polynomial coefficients",
            value: lead.norm(),
            allowed: "finite, with a non-zero leading coefficient".into(),
        });
    }
    Ok(n)
}

/// Per-root state of [`aberth_iterate`]: converged, and the (p, p′) of the evaluation
/// that stopped it by the backward-error test (the root has not moved since, so the
/// final Newton polish can reuse them).
#[derive(Clone, Copy)]
struct RootState {
    converged: bool,
    cached: Option<(Complex64, Complex64)>,
}

const FRESH: RootState = RootState {
    converged: false,
    cached: None,
};

/// The Aberth–Ehrlich sweeps and final Newton polish of [`aberth_roots`] from the
/// starting points in `roots` (m = roots.len() = c.len() − 1, c0 ≠ 0). Stack storage for
/// m ≤ 16, heap beyond.
fn aberth_iterate(c: &[Complex64], roots: &mut [Complex64], opts: AberthOptions) -> Result<usize> {
    let m = roots.len();
    if m <= 16 {
        let mut st = [FRESH; 16];
        let mut ac = [0.0; 17];
        aberth_iterate_in(c, roots, opts, &mut st[..m], &mut ac[..=m])
    } else {
        let mut st = vec![FRESH; m];
        let mut ac = vec![0.0; m + 1];
        aberth_iterate_in(c, roots, opts, &mut st, &mut ac)
    }
}

fn aberth_iterate_in(
    c: &[Complex64],
    roots: &mut [Complex64],
    opts: AberthOptions,
    state: &mut [RootState],
    abs_c: &mut [f64],
) -> Result<usize> {
    let m = roots.len();
    for (a, ci) in abs_c.iter_mut().zip(c.iter()) {
        *a = abs1(*ci);
    }
    let abs_c = &*abs_c;
    let tol = opts.relative_tolerance;
    let tiny = f64::MIN_POSITIVE.sqrt();
    let rounding = 8.0 * m as f64 * f64::EPSILON;
    for it in 1..=opts.max_iterations {
        let mut all = true;
        for j in 0..m {
            if state[j].converged {
                continue;
            }
            let z = roots[j];
            let (p, dp) = eval_with_derivative(c, z);
            // Backward-error stop: |p(z)| at the rounding level of Horner's rule.
            if abs1(p) <= rounding * eval_abs(abs_c, abs1(z)) {
                state[j] = RootState {
                    converged: true,
                    cached: Some((p, dp)),
                };
                continue;
            }
            let w = p / dp;
            let mut s = Complex64::new(0.0, 0.0);
            for (k, &zk) in roots.iter().enumerate() {
                if k != j {
                    // 1/(z − z_k) with one real division.
                    let d = z - zk;
                    let r = 1.0 / (d.re * d.re + d.im * d.im);
                    s += Complex64::new(d.re * r, -d.im * r);
                }
            }
            let denom = Complex64::new(1.0, 0.0) - w * s;
            let dz = if denom.is_finite() && abs1(denom) > 0.0 && w.is_finite() {
                w / denom
            } else {
                // Derivative vanished: nudge deterministically on the scale of the
                // geometric mean of the root moduli.
                let radius = (c[0].norm() / c[m].norm()).powf(1.0 / m as f64);
                Complex64::new(radius * 1e-3, radius * 1e-3)
            };
            roots[j] = z - dz;
            if abs1(dz) <= tol * abs1(z).max(tiny) {
                state[j].converged = true;
            } else {
                all = false;
            }
        }
        if all {
            for (r, st) in roots.iter_mut().zip(state.iter()) {
                let (p, dp) = match st.cached {
                    Some(pd) => pd,
                    None => eval_with_derivative(c, *r),
                };
                if abs1(dp) > 0.0 {
                    let step = p / dp;
                    if step.is_finite() {
                        *r -= step;
                    }
                }
            }
            return Ok(it);
        }
    }
    Err(Error::NoConvergence {
        what: "Aberth–Ehrlich polynomial roots",
        detail: format!(
            "degree {m}, {} sweeps, relative tolerance {tol:e}",
            opts.max_iterations
        ),
    })
}

/// Deterministic Aberth starting points (Bini 1996, Numer. Algorithms 13, §5): the upper
/// convex hull of (i, log|c_i|) splits the degree into groups; a hull edge from i to j
/// contributes j − i points on the circle of radius (|c_i|/|c_j|)^{1/(j−i)}, at angles
/// 2πl/(j−i) + 2πi/n + 0.4. For degree > 32 a single circle of radius (|c0|/|cn|)^{1/n}.
fn initial_guesses(c: &[Complex64], roots: &mut [Complex64]) {
    let n = c.len() - 1;
    let two_pi = 2.0 * std::f64::consts::PI;
    let mut logs = [f64::NEG_INFINITY; 33];
    if n <= 32 {
        for (l, ci) in logs.iter_mut().zip(c.iter()) {
            let a = ci.norm();
            if a > 0.0 {
                *l = a.ln();
            }
        }
    }
    let logc = |i: usize| logs[i];
    let mut hull = [0usize; 33];
    let mut h = 0;
    if n <= 32 {
        for i in 0..=n {
            if logc(i) == f64::NEG_INFINITY {
                continue;
            }
            // Pop while the last two hull points and i make a non-right turn (upper hull).
            while h >= 2 {
                let (a, b) = (hull[h - 2], hull[h - 1]);
                let cross =
                    (b - a) as f64 * (logc(i) - logc(a)) - (i - a) as f64 * (logc(b) - logc(a));
                if cross >= 0.0 {
                    h -= 1;
                } else {
                    break;
                }
            }
            hull[h] = i;
            h += 1;
        }
    }
    if n > 32 || h < 2 || hull[0] != 0 || hull[h - 1] != n {
        let radius = (c[0].norm() / c[n].norm()).powf(1.0 / n as f64);
        for (j, r) in roots.iter_mut().enumerate().take(n) {
            *r = Complex64::from_polar(radius, two_pi * j as f64 / n as f64 + 0.4);
        }
        return;
    }
    let mut idx = 0;
    for e in 1..h {
        let (a, b) = (hull[e - 1], hull[e]);
        let m = b - a;
        let radius = ((logc(a) - logc(b)) / m as f64).exp();
        for l in 0..m {
            let ang = two_pi * l as f64 / m as f64 + two_pi * a as f64 / n as f64 + 0.4;
            roots[idx] = Complex64::from_polar(radius, ang);
            idx += 1;
        }
    }
}

/// Σ |c_i|₁ rⁱ from `abs_c[i]` = |c_i|₁: the scale of the rounding error of Horner's rule
/// at |z|₁ = r.
fn eval_abs(abs_c: &[f64], r: f64) -> f64 {
    abs_c.iter().rev().fold(0.0, |acc, &a| acc * r + a)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn c(re: f64, im: f64) -> Complex64 {
        Complex64::new(re, im)
    }

    /// Ascending coefficients of Π (z − r_j) · lead.
    fn from_roots(r: &[Complex64], lead: Complex64) -> Vec<Complex64> {
        let mut p = vec![lead];
        for &rj in r {
            let mut out = vec![c(0.0, 0.0); p.len() + 1];
            mul_into(&p, &[-rj, c(1.0, 0.0)], &mut out).unwrap();
            p = out;
        }
        p
    }

    fn match_roots(found: &[Complex64], exact: &[Complex64], rel: f64) {
        let mut used = vec![false; exact.len()];
        for f in found {
            let (idx, d) = exact
                .iter()
                .enumerate()
                .filter(|(i, _)| !used[*i])
                .map(|(i, e)| (i, (f - e).norm() / e.norm().max(1e-300)))
                .fold(
                    (usize::MAX, f64::INFINITY),
                    |a, b| if b.1 < a.1 { b } else { a },
                );
            assert!(d < rel, "root {f} not matched (best rel. distance {d:e})");
            used[idx] = true;
        }
    }

    #[test]
    fn eval_and_derivative() {
        // p = 1 + 2z + 3z², p(2) = 17, p'(2) = 14.
        let p = [c(1.0, 0.0), c(2.0, 0.0), c(3.0, 0.0)];
        let (v, d) = eval_with_derivative(&p, c(2.0, 0.0));
        assert!((v - c(17.0, 0.0)).norm() < 1e-14);
        assert!((d - c(14.0, 0.0)).norm() < 1e-14);
        assert!((eval(&p, c(0.0, 1.0)) - c(-2.0, 2.0)).norm() < 1e-14);
    }

    #[test]
    fn quadratic_without_cancellation() {
        // z² − 1e8 z + 1 = 0: roots 1e8 and 1e-8 (naive formula loses the small one).
        let (r1, r2) = quadratic_roots(c(1.0, 0.0), c(-1e8, 0.0), c(1.0, 0.0)).unwrap();
        let (big, small) = if r1.norm() > r2.norm() {
            (r1, r2)
        } else {
            (r2, r1)
        };
        assert!((big.re - 1e8).abs() / 1e8 < 1e-15);
        assert!((small.re - 1e-8).abs() / 1e-8 < 1e-14);
        assert!(quadratic_roots(c(0.0, 0.0), c(1.0, 0.0), c(1.0, 0.0)).is_err());
    }

    #[test]
    fn aberth_degree_six_spread_roots() {
        // Moduli spread like the HWF dispersion polynomial (λ = k² from ~1 to ~300).
        let exact = [
            c(-29.2, 0.03),
            c(32.5, -0.02),
            c(-39.3, 0.03),
            c(63.9, -0.04),
            c(-111.3, 0.05),
            c(-287.1, -0.04),
        ];
        let p = from_roots(&exact, c(3.0e5, 2.0e3));
        let mut r = [c(0.0, 0.0); 6];
        aberth_roots(&p, &mut r, AberthOptions::default()).unwrap();
        match_roots(&r, &exact, 1e-11);
    }

    #[test]
    fn aberth_close_pair_and_zero_root() {
        let exact = [
            c(0.0, 0.0),
            c(1.0, 1e-3),
            c(1.0, -1e-3),
            c(-2.0, 0.5),
            c(1e3, 0.0),
        ];
        let p = from_roots(&exact[1..], c(1.0, 0.0));
        // Multiply by z: zero root deflated exactly.
        let mut pz = vec![c(0.0, 0.0)];
        pz.extend_from_slice(&p);
        let mut r = [c(0.0, 0.0); 5];
        aberth_roots(&pz, &mut r, AberthOptions::default()).unwrap();
        assert!(r.iter().any(|z| z.norm() == 0.0));
        match_roots(&r[1..], &exact[1..], 1e-9);
    }

    #[test]
    fn aberth_wilkinson_like() {
        let exact: Vec<Complex64> = (1..=8).map(|j| c(j as f64, 0.0)).collect();
        let p = from_roots(&exact, c(1.0, 0.0));
        let mut r = [c(0.0, 0.0); 8];
        aberth_roots(&p, &mut r, AberthOptions::default()).unwrap();
        match_roots(&r, &exact, 1e-9);
    }

    #[test]
    fn warm_start_finds_the_cold_roots() {
        let exact = [
            c(-29.2, 0.03),
            c(32.5, -0.02),
            c(-39.3, 0.03),
            c(63.9, -0.04),
            c(-111.3, 0.05),
            c(-287.1, -0.04),
        ];
        let p = from_roots(&exact, c(3.0e5, 2.0e3));
        let mut cold = [c(0.0, 0.0); 6];
        aberth_roots(&p, &mut cold, AberthOptions::default()).unwrap();
        // Starts perturbed by 1e-6 … 1e-2 relative, in a scrambled order.
        for (eps, sweeps_max) in [(1e-6, 2), (1e-3, 3), (1e-2, 4)] {
            let mut warm = [4, 0, 5, 2, 1, 3].map(|i| exact[i] * c(1.0 + eps, -0.7 * eps));
            let it = aberth_roots_from(&p, &mut warm, AberthOptions::default()).unwrap();
            assert!(it <= sweeps_max, "eps {eps}: {it} sweeps");
            // Same roots as the cold start (to round-off), in the order of the starts.
            for (w, i) in warm.iter().zip([4, 0, 5, 2, 1, 3]) {
                let nearest = cold
                    .iter()
                    .map(|z| (w - z).norm() / z.norm())
                    .fold(f64::INFINITY, f64::min);
                assert!(nearest < 1e-14, "eps {eps}: {w} vs cold {nearest:e}");
                assert!((w - exact[i]).norm() / exact[i].norm() < 1e-11);
            }
        }
    }

    #[test]
    fn warm_start_edge_cases() {
        let exact = [c(1.0, 1.0), c(-2.0, 0.5), c(3.0, -0.25)];
        let p = from_roots(&exact, c(1.0, 0.0));
        // Wrong length, non-finite start: errors.
        let mut two = [c(1.0, 0.0); 2];
        assert!(aberth_roots_from(&p, &mut two, AberthOptions::default()).is_err());
        let mut bad = [c(1.0, 1.0), c(f64::NAN, 0.0), c(3.0, 0.0)];
        assert!(aberth_roots_from(&p, &mut bad, AberthOptions::default()).is_err());
        // Starts far off still converge (more sweeps), or report non-convergence.
        let mut far = [c(10.0, 0.0), c(0.0, 10.0), c(-10.0, -1.0)];
        let opts = AberthOptions {
            max_iterations: 50,
            ..AberthOptions::default()
        };
        aberth_roots_from(&p, &mut far, opts).unwrap();
        match_roots(&far, &exact, 1e-12);
        let mut far = [c(10.0, 0.0), c(0.0, 10.0), c(-10.0, -1.0)];
        let once = AberthOptions {
            max_iterations: 1,
            ..AberthOptions::default()
        };
        assert!(matches!(
            aberth_roots_from(&p, &mut far, once),
            Err(Error::NoConvergence { .. })
        ));
        // A zero root is handed to the cold start (exact deflation).
        let mut pz = vec![c(0.0, 0.0)];
        pz.extend_from_slice(&p);
        let mut r = [c(5.0, 5.0); 4];
        aberth_roots_from(&pz, &mut r, AberthOptions::default()).unwrap();
        assert!(r.iter().any(|z| z.norm() == 0.0));
    }

    #[test]
    fn aberth_rejects_bad_input() {
        let mut r = [c(0.0, 0.0); 2];
        assert!(aberth_roots(
            &[c(1.0, 0.0), c(0.0, 0.0)],
            &mut r,
            AberthOptions::default()
        )
        .is_err());
        assert!(aberth_roots(&[c(1.0, 0.0)], &mut r, AberthOptions::default()).is_err());
        assert!(aberth_roots(
            &[c(1.0, 0.0), c(1.0, 0.0), c(1.0, 0.0), c(1.0, 0.0)],
            &mut r,
            AberthOptions::default()
        )
        .is_err());
    }
}
