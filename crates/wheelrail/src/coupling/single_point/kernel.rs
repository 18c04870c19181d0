//! W′ alone for a frequency-independent law and the fixed wheel, affine in s: the kernel
//! of the growth map (`docs/model/coupling.md` §2.9). Every matrix of the condensation
//! (§2.7) is split into its parts from Ξ0 and from Ξ1 once per conformity and input; per
//! frequency only C = H_R⁻¹ − (G0 + sG1) (or I − H_R(G0 + sG1) where H_R is ill
//! conditioned), one explicit 3×3 solve (§2.8) and one dot remain.

use num_complex::Complex64;

use super::{idx, re, Input, SinglePoint, CREEP_COLS, N, Z};
use crate::contact::LinearisedLaw;
use crate::numerics::cramer3::Cramer3;
use crate::numerics::laplace_s;
use crate::track::receptance::RailReceptance;
use crate::{Error, Result};

/// What the kernel needs of one frequency, shared by every conformity (computed once per
/// frequency, outside the loop over K; `coupling.md` §2.9): ω = 2πf (s = iω, rad/s), the
/// entries of H_R = [[H22, 0, H24], [0, H33, 0], [H24, 0, H44]] (`reconstruction/track.md`
/// §4.1) and, when H_R is well conditioned, those of its inverse Y = H_R⁻¹.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KernelFrequency {
    /// Frequency (Hz).
    freq_hz: f64,
    /// ω = Im s (rad/s).
    omega: f64,
    /// H22, H24, H33, H44.
    h: [Complex64; 4],
    /// Y22, Y24, Y33, Y44 of Y = H_R⁻¹, or `None` when the lateral–torsional block loses
    /// more than [`KernelFrequency::MIN_BLOCK_RATIO`] to cancellation (§2.9).
    inv: Option<[Complex64; 4]>,
}

impl KernelFrequency {
    /// Smallest |H22 H44 − H24²| / (|H22| |H44| + |H24|²) for which the kernel solves
    /// (Y − G) u = F with Y = H_R⁻¹ instead of (I − H_R G) u = H_R F (`coupling.md` §2.9):
    /// the inverse of the 2 × 2 block then carries at most ≈ 3 digits of cancellation.
    pub const MIN_BLOCK_RATIO: f64 = 1e-3;

    /// The frequency of a rail receptance, its H_R entries and, when H_R is well
    /// conditioned, the entries of H_R⁻¹ (`coupling.md` §2.9).
    pub fn of(rail: &RailReceptance) -> Self {
        let (h22, h24, h33, h44) = (rail.h22, rail.h24, rail.h33, rail.h44);
        // the 2 × 2 block [[H22, H24], [H24, H44]] and the scalar H33 (`reconstruction/track.md` §4.1)
        let det = h22 * h44 - h24 * h24;
        let scale = h22.norm() * h44.norm() + h24.norm_sqr();
        let inv = if det.norm() >= Self::MIN_BLOCK_RATIO * scale && h33.norm() > 0.0 {
            let (id, i33) = (det.inv(), h33.inv());
            let y = [h44 * id, -h24 * id, i33, h22 * id];
            y.iter()
                .all(|v| v.re.is_finite() && v.im.is_finite())
                .then_some(y)
        } else {
            None
        };
        KernelFrequency {
            freq_hz: rail.freq_hz,
            omega: laplace_s(rail.freq_hz).im,
            h: [h22, h24, h33, h44],
            inv,
        }
    }

    /// Whether the kernel uses H_R⁻¹ at this frequency (`coupling.md` §2.9; a diagnostic).
    pub fn uses_inverse(&self) -> bool {
        self.inv.is_some()
    }

    /// s·z for s = iω: (−ω Im z, ω Re z), the product without its zero real part.
    fn s_times(&self, z: Complex64) -> Complex64 {
        Complex64::new(-self.omega * z.im, self.omega * z.re)
    }

    /// H_R v with H_R's exact zeros skipped.
    fn h_times(&self, v: [Complex64; 3]) -> [Complex64; 3] {
        let [h22, h24, h33, h44] = self.h;
        [h22 * v[0] + h24 * v[2], h33 * v[1], h24 * v[0] + h44 * v[2]]
    }
}

/// The parts of the growth kernel from Ξ0 (with every constant row) or from Ξ1 (§2.9).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Part {
    /// G (3×3).
    g: [[Complex64; 3]; 3],
    /// f0 = L_e e0 (3).
    f: [Complex64; 3],
    /// W′ = w·u + c: the coefficients w of u.
    w: [Complex64; 3],
    /// … and the constant c (W).
    c: Complex64,
}

/// W′ of one single-point loop, law and input over frequency, as (w0 + s w1)·u + (c0 + s c1)
/// with (I − H_R(G0 + sG1)) u = H_R(F0 + sF1) (`coupling.md` §2.9).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GrowthKernel {
    /// The parts independent of s and the coefficients of s.
    parts: [Part; 2],
}

impl SinglePoint {
    /// The growth kernel of this loop for a law that does not depend on frequency (high
    /// spin) and the input `input`, with the fixed wheel (`coupling.md` §2.9). Its W′ equals
    /// that of [`SinglePoint::solve`] to rounding at every frequency (tested).
    pub fn growth_kernel(&self, law: &LinearisedLaw, input: &Input) -> GrowthKernel {
        GrowthKernel {
            parts: [
                self.kernel_part(&self.maps.creep0, law, input, true),
                self.kernel_part(&self.maps.creep1, law, input, false),
            ],
        }
    }

    /// One part of §2.9: the condensation of §2.7 and W′ of §4 with the creepage map `xi`
    /// (Ξ0 or Ξ1), the constant rows included only in the part independent of s.
    fn kernel_part(
        &self,
        xi: &[[Complex64; N]; 3],
        law: &LinearisedLaw,
        input: &Input,
        constant: bool,
    ) -> Part {
        let (sa, ca) = self.point.point.alpha_rad.sin_cos();
        let rho = self.point.profile_radius_m;
        let k = self.conformity;
        let lf = &self.maps.load;
        // θ = a3·u + θ0 (a3 enters both parts through Ξ_θ, its own row only the constant)
        let a3 = if self.fixed_contact {
            [Z; 3]
        } else {
            [re(k * ca / rho), re(k * sa / rho), re(-k * ca)]
        };
        let theta0 = if self.fixed_contact {
            Z
        } else {
            input.rotation_rad * k
        };
        let nrow = self.point.normal_approach_row(self.hertz_stiffness_n_per_m);
        let n4 = nrow.map(|v| re(-v));
        let p_in = input.displacement_m * self.hertz_stiffness_n_per_m;
        let on = |v: Complex64| if constant { v } else { Z };
        // sx = S·Ξ on the columns w2, w3, φ, θ
        let sm = &law.s_matrix;
        let mut sx = [[Z; 4]; 3];
        for (i, row) in sx.iter_mut().enumerate() {
            for (c, &j) in CREEP_COLS.iter().enumerate() {
                row[c] = sm[i][0] * xi[0][j] + sm[i][1] * xi[1][j] + sm[i][2] * xi[2][j];
            }
        }
        // E rows [θ, P′, Q′x, Q′y, M′z] on u, and e0, this part of them
        let mut e = [[Z; 3]; 5];
        e[0] = a3.map(on);
        e[1] = n4.map(on);
        for i in 0..3 {
            for c in 0..3 {
                e[2 + i][c] = sx[i][c] + sx[i][3] * a3[c] + on(law.load_term[i] * n4[c]);
            }
        }
        let e0 = [
            on(theta0),
            on(p_in),
            sx[0][3] * theta0 + on(law.load_term[0] * p_in),
            sx[1][3] * theta0 + on(law.load_term[1] * p_in),
            sx[2][3] * theta0 + on(law.load_term[2] * p_in),
        ];
        // G = L_u + L_e E, f = L_e e0 (L_f is zero in the Q′x and M′z columns: §1)
        let mut g = [[Z; 3]; 3];
        for (gi, li) in g.iter_mut().zip(lf.iter()) {
            for c in 0..3 {
                gi[c] = on(li[c])
                    + li[idx::THETA] * e[0][c]
                    + li[idx::P] * e[1][c]
                    + li[idx::QY] * e[3][c];
            }
        }
        let f = [0, 1, 2]
            .map(|i| lf[i][idx::THETA] * e0[0] + lf[i][idx::P] * e0[1] + lf[i][idx::QY] * e0[3]);
        // W′ = −V[Q0·ξ′ + ξ0·Q′] (§4), ξ′ = Ξ_u u + Ξ_θ (a3·u + θ0), Q′ = E_Q u + e0_Q
        let v = self.speed_m_s;
        let st = &self.steady;
        let q0 = [st.qx0_n, st.qy0_n, st.mz0_nm];
        let x0 = self.creepage;
        let mut w = [Z; 3];
        for (c, wc) in w.iter_mut().enumerate() {
            let mut acc = Z;
            for i in 0..3 {
                let cr = xi[i][c] + xi[i][idx::THETA] * a3[c];
                acc += cr * q0[i] + e[2 + i][c] * x0[i];
            }
            *wc = acc * (-v);
        }
        let mut cst = Z;
        for i in 0..3 {
            cst += xi[i][idx::THETA] * theta0 * q0[i] + e0[2 + i] * x0[i];
        }
        Part {
            g,
            f,
            w,
            c: cst * (-v),
        }
    }
}

/// The error of a singular condensed system at `at` (that of [`SinglePoint::solve`]).
fn singular(at: &KernelFrequency) -> Error {
    Error::Singular {
        what: "single-point closed loop",
        freq_hz: at.freq_hz,
    }
}

impl GrowthKernel {
    /// W′ (W) at one frequency (`coupling.md` §2.9).
    ///
    /// Errors: [`Error::Singular`] when the condensed 3×3 matrix is numerically singular
    /// ([`Cramer3::new`]), as [`SinglePoint::solve`].
    pub fn w_w(&self, at: &KernelFrequency) -> Result<Complex64> {
        self.w_w_at(at).ok_or_else(|| singular(at))
    }

    /// Re W′ (W) at each frequency of `at`, in order (`coupling.md` §2.9).
    ///
    /// Errors: [`Error::Singular`] at the first frequency whose condensed 3×3 matrix is
    /// numerically singular, as [`GrowthKernel::w_w`].
    pub fn re_w_w(&self, at: &[KernelFrequency]) -> Result<Vec<f64>> {
        let mut out = Vec::with_capacity(at.len());
        for f in at {
            match self.w_w_at(f) {
                Some(w) => out.push(w.re),
                None => return Err(singular(f)),
            }
        }
        Ok(out)
    }

    /// W′ at one frequency, `None` for a singular system (§2.8–2.9).
    #[inline]
    fn w_w_at(&self, at: &KernelFrequency) -> Option<Complex64> {
        let [p0, p1] = &self.parts;
        // G = G0 + sG1 and F = F0 + sF1 (plain loops: `array::map`/`from_fn` closures are
        // not always inlined, and this runs once per point of the map)
        let mut g = [[Z; 3]; 3];
        let mut f = [Z; 3];
        let mut w = [Z; 3];
        for i in 0..3 {
            for c in 0..3 {
                g[i][c] = p0.g[i][c] + at.s_times(p1.g[i][c]);
            }
            f[i] = p0.f[i] + at.s_times(p1.f[i]);
            w[i] = p0.w[i] + at.s_times(p1.w[i]);
        }
        let mut cm = [[Z; 3]; 3];
        let b = match at.inv {
            // (Y − G) u = F, Y = H_R⁻¹: the rows of (I − H_R G) u = H_R F multiplied by Y
            Some([y22, y24, y33, y44]) => {
                let y = [[y22, Z, y24], [Z, y33, Z], [y24, Z, y44]];
                for i in 0..3 {
                    for c in 0..3 {
                        cm[i][c] = y[i][c] - g[i][c];
                    }
                }
                f
            }
            // C = I − H_R G column by column, b = H_R F
            None => {
                for c in 0..3 {
                    let hg = at.h_times([g[0][c], g[1][c], g[2][c]]);
                    for i in 0..3 {
                        cm[i][c] = if i == c { re(1.0) - hg[i] } else { -hg[i] };
                    }
                }
                at.h_times(f)
            }
        };
        Some(Cramer3::solve_dot(&cm, &w, &b)? + p0.c + at.s_times(p1.c))
    }
}
