//! The infinite periodically supported rail, solved exactly by Floquet waves
//! (`docs/model/discrete_support.md` §§4–7).
//!
//! Generic over the rail model through its free waves: `NW` free waves (2 vertical, 6 HWF),
//! `NO` load/response directions (1 vertical, 2 HWF: T and M at R), `NS` support directions
//! (1 vertical, 2 HWF: pad shear and pad roll). Everything is per frequency: [`Bay::new`]
//! does the frequency-dependent work once (Floquet roots, reflection matrix ℛ, the one LU
//! factorisation serving both I ∓ 𝒯, §9.1 (9.1)); [`Bay::response`] is then cheap for any load position and
//! response position.
//!
//! Submodules by concern: `assembly` ([`Bay::fill`]: the per-frequency quantities of §§5–6
//! and the factorisation of (9.1)), `roots` (the Floquet roots of (5.3), §9.1 step 2, §9.2),
//! (the LU factorisation is `numerics::linalg::Lu`); this file holds the free waves, the bay and its
//! solution for a load (§7).

mod assembly;
mod roots;

use crate::numerics::linalg::Lu;
use crate::numerics::poly::abs1;
use num_complex::Complex64;

type C = Complex64;
const ZERO: C = C::new(0.0, 0.0);
const ONE: C = C::new(1.0, 0.0);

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
#[inline(always)]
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

impl<const NW: usize, const NO: usize, const NS: usize> Bay<NW, NO, NS> {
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
        let mut out = [[ZERO; NO]; NO];
        if x0_m <= 0.0 {
            // Above a support the propagators are 1 and q_j (7.3 at x = x₀ = 0):
            // q(0) = e + E γ_b + diag(q) E γ_a, both products of E in one pass for every
            // load, the sums in the order of [`Bay::emit`] (the same values as the general
            // expression, without its products by 1).
            let mut e = [[ZERO; NW]; NO];
            let mut ga = [[ZERO; NW]; NO];
            let mut gb = [[ZERO; NW]; NO];
            for load in 0..NO {
                for j in 0..NW {
                    e[load][j] = self.rho[j] * self.obs[j][load];
                }
                (ga[load], gb[load]) = self.amplitudes_at_support(&e[load]);
            }
            let mut amp = [[ZERO; NW]; NO];
            for j in 0..NW {
                let (mut ra, mut rb) = ([ZERO; NO], [ZERO; NO]);
                for n in 0..NW {
                    let ejn = self.em[j][n];
                    for load in 0..NO {
                        ra[load] += ejn * ga[load][n];
                        rb[load] += ejn * gb[load][n];
                    }
                }
                for load in 0..NO {
                    amp[load][j] = e[load][j] + rb[load] + ra[load] * self.q[j];
                }
            }
            for load in 0..NO {
                out[load] = self.project(&amp[load]);
            }
            return out;
        }
        let (p0, p1) = self.propagators(x0_m);
        for (load, o) in out.iter_mut().enumerate() {
            let e: [C; NW] = core::array::from_fn(|j| self.rho[j] * self.obs[j][load]);
            let (ga, gb) = self.amplitudes(&e, &p0, &p1);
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
mod tests;
