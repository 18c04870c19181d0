//! Assembly of the loaded bay at one frequency: T_j, w_j, q_j, the Floquet roots, μ_p, ν_p,
//! κ, E and the factorisation of M (`docs/model/discrete_support.md` §§5–6, §9.1).

use super::roots::{floquet_roots, Secular, MAX_WAVES};
use super::{csqrt, half_angle, recip, Bay, FreeWaves, Lu, C, ONE, ZERO};
use crate::error::{Error, Result};
use crate::numerics::poly::abs1;

/// Relative gap between the two candidate multipliers below which the direction of a
/// Floquet wave is undecidable (undamped propagating wave, §9.3).
const DIRECTION_GAP: f64 = 1e-9;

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
        let mut bay = Bay {
            length_m,
            k: waves.k,
            rho: waves.rho,
            obs: waves.obs,
            q: [ZERO; NW],
            mu: [ZERO; NW],
            kappa: [[ZERO; NW]; NW],
            em: [[ZERO; NW]; NW],
            lu: Lu::identity(),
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
        // K_d diagonal (always for N_s = 1; the HWF supports of §3): the products by its
        // exact zeros are left out below (the same values, `Secular::diag`).
        let diag = NS == 1 || (kd[0][NS - 1] == ZERO && kd[NS - 1][0] == ZERO);
        let mut sec = Secular {
            g: [[ZERO; 3]; NW],
            kd: [kd[0][0], kd[0][NS - 1], kd[NS - 1][0], kd[NS - 1][NS - 1]],
            tmag: [0.0; NW],
            two: NS == 2,
            diag,
        };
        for j in 0..NW {
            let (s, c, qj) = half_angle(waves.k[j] * (0.5 * l));
            wj[j] = s * s;
            let sin_kl = 2.0 * s * c;
            q[j] = qj;
            // T_j = (i sin(k_j L)/2) ρ̂_j s_j s_jᵀ K_d  (5.3)
            let f = 0.5 * i * sin_kl * waves.rho[j];
            let sj = &waves.sup[j];
            // (s_jᵀ K_d)_b
            let skd: [C; NS] = if diag {
                core::array::from_fn(|b| sj[b] * kd[b][b])
            } else {
                core::array::from_fn(|b| {
                    let mut acc = ZERO;
                    for cc in 0..NS {
                        acc += sj[cc] * kd[cc][b];
                    }
                    acc
                })
            };
            for a in 0..NS {
                for b in 0..NS {
                    t[j][a][b] = f * sj[a] * skd[b];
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
                if diag {
                    kdnu[p][a] = kd[a][a] * nu[p][a];
                    continue;
                }
                let mut acc = ZERO;
                for b in 0..NS {
                    acc += kd[a][b] * nu[p][b];
                }
                kdnu[p][a] = acc;
            }
        }
        for j in 0..NW {
            let qj = q[j];
            // ρ̂_j s_j once per wave: κ_jp = (ρ̂_j s_j)ᵀ K_d ν_p.
            let rs: [C; NS] = core::array::from_fn(|a| waves.rho[j] * waves.sup[j][a]);
            for p in 0..NW {
                let mut kap = ZERO;
                for a in 0..NS {
                    kap += rs[a] * kdnu[p][a];
                }
                kappa[j][p] = kap;
                // 1/(q − μ) and 1/(1 − qμ) from one reciprocal of their product:
                // u = κ/((q − μ)(1 − qμ)), E_jp = −u (q − μ), M_jp = u q.
                let (d1, d2) = (qj - mu[p], ONE - qj * mu[p]);
                let u = kap * recip(d1 * d2);
                em[j][p] = -(u * d1);
                self.lu.matrix_mut()[j][p] = u * qj;
            }
        }
        // (Built only on the error path: constructing and dropping it on every call cost.)
        let singular = || Error::Singular {
            what: "loaded-bay system C ∓ ΛE of the periodic track",
            freq_hz,
        };
        for j in 0..NW {
            // |q_j| < 1 and |μ_p| < 1 with damping; an exact zero factor is singular.
            let f = [ONE + q[j], ONE - q[j], ONE - mu[j], ONE + mu[j]];
            if f.iter().any(|z| z.norm_sqr() == 0.0) {
                return Err(singular());
            }
            self.row_minus[j] = recip(f[0]);
            self.row_plus[j] = recip(f[1]);
            self.col_minus[j] = recip(f[2]);
            self.col_plus[j] = recip(f[3]);
        }
        if !self.lu.refactor() {
            return Err(singular());
        }
        Ok(warmed)
    }
}
