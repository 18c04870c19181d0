//! Low-spin law: Kalker linear + Shen–Hedrick–Elkins saturation, secant/tangent
//! linearisation (`docs/model/contact.md` §§3.3–3.4; source `docs/model/reconstruction/contact.md` §§3.1,
//! 3.3–3.4 and README item 6).
//!
//! - Linear forces on the wheel (contact.md §3.1): F_lin = (−f11 ξx, −f22 ξy − f23 ξs) with
//!   f11 = G c² C11, f22 = G c² C22, f23 = G c³ C23, the true G and c = √(ab) from Hertz
//!   (with κ_H). M_z is dropped (Part 2 §3(a)): the M_z row and W0's spin term are zero.
//! - Saturation (Shen, Hedrick & Elkins 1983; Johnson–Vermeulen cubic):
//!   u = |F_lin|/(μP), F_R = μP(u − u²/3 + u³/27) for u < 3, μP otherwise;
//!   Q0 = ε F_lin with ε = F_R/|F_lin| = φ(u), φ = 1 − u/3 + u²/27 (u < 3), 1/u (u ≥ 3).
//! - Linearisation at frequency ω, κ = ωa/V, transient factors (R_A, R_B)
//!   ([`crate::contact::transient`]):
//!   secant (default) S = −ε diag(f11 R_A, f22 R_A), s = −ε (0, f23 R_B);
//!   tangent: the analytic Jacobian J = ∂Q0/∂(ξx, ξy, ξs) of the saturated law with its ξx, ξy
//!   columns multiplied by R_A and its ξs column by R_B.
//! - Load term p = ∂Q0/∂P at fixed creepages with a, b ∝ P^{1/3} (f11, f22 ∝ P^{2/3},
//!   f23 ∝ P, μP ∝ P), analytic; quasi-static (no transient factor), for both
//!   linearisations.

use crate::contact::kalker::{KalkerCoefficients, KalkerForces};
use crate::contact::transient::{factor_matrix, reduced_frequency, transient_factors};
use crate::contact::{LinearisedLaw, SteadyForces};
use crate::error::{require_finite as finite, require_positive as positive};
use crate::error::{Error, Result};
use crate::geometry::hertz::Hertz;
use crate::geometry::SteadyGeometry;
use crate::params::{Linearisation, Model, Transient};
use num_complex::Complex64;

/// Steady creepages of one contact (conventions.md §3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Creepages {
    /// Longitudinal creepage ξx (–); > 0 is braking.
    pub longitudinal: f64,
    /// Lateral creepage ξy (–).
    pub lateral: f64,
    /// Physical spin creepage ξs (1/m), about +z.
    pub spin_per_m: f64,
}

/// Result of the Shen–Hedrick–Elkins saturation of a linear force vector.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Saturation {
    /// Saturated force Q = ε F_lin (N).
    pub force_n: [f64; 2],
    /// u = |F_lin|/(μP) (–).
    pub u: f64,
    /// ε = F_R/|F_lin| (–), 1 at F_lin = 0.
    pub epsilon: f64,
}

/// φ(u) = F_R/(μP u) and its derivative φ′(u) of the SHE law (–) (contact.md §3.3).
pub fn she_phi(u: f64) -> (f64, f64) {
    if u < 3.0 {
        (1.0 - u / 3.0 + u * u / 27.0, -1.0 / 3.0 + 2.0 * u / 27.0)
    } else {
        (1.0 / u, -1.0 / (u * u))
    }
}

/// Shen–Hedrick–Elkins saturation of the linear force F_lin (N) at the friction limit μP (N)
/// (contact.md §3.3).
pub fn she_saturation(f_lin: [f64; 2], mu_p_n: f64) -> Saturation {
    let norm = f_lin[0].hypot(f_lin[1]);
    let u = norm / mu_p_n;
    let (phi, _) = she_phi(u);
    Saturation {
        force_n: [phi * f_lin[0], phi * f_lin[1]],
        u,
        epsilon: phi,
    }
}

/// Jacobian ∂Q/∂F_lin (–) of the SHE law: φ I + (φ′(u)/(μP)) F Fᵀ/|F|.
pub fn she_jacobian(f_lin: [f64; 2], mu_p_n: f64) -> [[f64; 2]; 2] {
    let norm = f_lin[0].hypot(f_lin[1]);
    let u = norm / mu_p_n;
    let (phi, dphi) = she_phi(u);
    if norm <= 0.0 {
        return [[phi, 0.0], [0.0, phi]];
    }
    let c = dphi / (mu_p_n * norm);
    [
        [phi + c * f_lin[0] * f_lin[0], c * f_lin[0] * f_lin[1]],
        [c * f_lin[1] * f_lin[0], phi + c * f_lin[1] * f_lin[1]],
    ]
}

/// The low-spin law at one contact, linearised about its steady point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LowSpinLaw {
    /// Hertz contact (with κ_H) at the steady load P0.
    pub hertz: Hertz,
    /// Kalker coefficients at (g, ν).
    pub kalker: KalkerCoefficients,
    /// f11, f22, f23 (f33 informative) with the true G and c from `hertz`.
    pub coefficients: KalkerForces,
    /// Shear modulus G (Pa).
    pub shear_modulus_pa: f64,
    /// Coefficient of friction μ (–).
    pub friction: f64,
    /// Rolling speed V (m/s).
    pub speed_m_s: f64,
    /// Steady creepages.
    pub creepages: Creepages,
    /// Kalker's linear force F_lin = (Q_x, Q_y) (N), including the C23 spin term in Q_y.
    pub linear_force_n: [f64; 2],
    /// u = |F_lin|/(μP0) (–).
    pub saturation_ratio: f64,
    /// ε = F_R/|F_lin| (–).
    pub secant_factor: f64,
    /// Steady forces (M_z0 = 0; W0 = −V(Q_x0 ξx0 + Q_y0 ξy0)).
    pub steady: SteadyForces,
    /// Frequency-independent parts of the linearisation, computed once in `new`:
    /// secant and tangent matrices and the load term (used by `linearise` per frequency).
    cache: LinearCache,
}

/// The frequency-independent parts of a low-spin linearisation.
#[derive(Debug, Clone, Copy, PartialEq)]
struct LinearCache {
    secant: [[f64; 3]; 2],
    tangent: [[f64; 3]; 2],
    load: [f64; 2],
}

impl LowSpinLaw {
    /// The law at a contact with Hertz solution `hertz` (its load is P0), Kalker coefficients
    /// `kalker` (at `hertz.g`, checked), shear modulus G (Pa), friction μ, speed V (m/s) and
    /// steady creepages (`docs/model/contact.md` §§3.3–3.4).
    pub fn new(
        hertz: Hertz,
        kalker: KalkerCoefficients,
        shear_modulus_pa: f64,
        friction: f64,
        speed_m_s: f64,
        creepages: Creepages,
    ) -> Result<Self> {
        let g_mod = positive("shear modulus", shear_modulus_pa)?;
        let mu = positive("friction", friction)?;
        let v = positive("speed", speed_m_s)?;
        let xi_x = finite("creepage_longitudinal", creepages.longitudinal)?;
        let xi_y = finite("creepage_lateral", creepages.lateral)?;
        let xi_s = finite("spin creepage", creepages.spin_per_m)?;
        if (kalker.g - hertz.g).abs() > 1e-9 * hertz.g {
            return Err(Error::InvalidParameter {
                name: "Kalker ellipse ratio",
                value: kalker.g,
                allowed: format!("equal to the Hertz g = {}", hertz.g),
            });
        }
        let coefficients = kalker.forces(g_mod, hertz.c_m);
        let f_lin = [
            -coefficients.f11_n * xi_x,
            -coefficients.f22_n * xi_y - coefficients.f23_nm * xi_s,
        ];
        let sat = she_saturation(f_lin, mu * hertz.load_n);
        let [qx0, qy0] = sat.force_n;
        let mut law = LowSpinLaw {
            hertz,
            kalker,
            coefficients,
            shear_modulus_pa: g_mod,
            friction: mu,
            speed_m_s: v,
            creepages,
            linear_force_n: f_lin,
            saturation_ratio: sat.u,
            secant_factor: sat.epsilon,
            steady: SteadyForces::new(v, [qx0, qy0, 0.0], [xi_x, xi_y, xi_s]),
            cache: LinearCache {
                secant: [[0.0; 3]; 2],
                tangent: [[0.0; 3]; 2],
                load: [0.0; 2],
            },
        };
        law.cache = LinearCache {
            secant: law.secant(),
            tangent: law.tangent(),
            load: law.load_derivative(),
        };
        Ok(law)
    }

    /// The single-point law of a model at its steady geometry (conformal geometry and Hertz
    /// with κ_H at P0, [`SteadyGeometry::of`]): Kalker at (g, ν), creepages
    /// (ξx0, ξy0, sin γ/R1) (`docs/model/contact.md` §§3.3–3.4).
    ///
    /// ```
    /// use wheelrail::contact::low_spin::LowSpinLaw;
    /// use wheelrail::geometry::SteadyGeometry;
    /// use wheelrail::params::{Linearisation, Model, Transient};
    /// let m = Model::reference();
    /// let law = LowSpinLaw::single_point(&m, &SteadyGeometry::of(&m)?)?;
    /// assert!((law.steady.qx0_n + 15.4e3).abs() < 0.1e3); // contact.md §3.3
    /// let lin = law.linearise(1000.0, Linearisation::Secant, &Transient::Brush)?;
    /// assert!(lin.s_matrix[0][0].im > 0.0); // the transient lag
    /// # Ok::<(), wheelrail::Error>(())
    /// ```
    pub fn single_point(model: &Model, geometry: &SteadyGeometry) -> Result<Self> {
        let op = &model.operating;
        let (geo, hertz) = (&geometry.conformal, geometry.hertz);
        let kalker =
            KalkerCoefficients::for_options(hertz.g, model.material.poisson_ratio, &model.contact)?;
        LowSpinLaw::new(
            hertz,
            kalker,
            model.material.shear_modulus_pa(),
            op.friction,
            op.speed_m_s,
            Creepages {
                longitudinal: op.creepage_longitudinal,
                lateral: op.creepage_lateral,
                spin_per_m: geo.spin_per_m,
            },
        )
    }

    /// Friction limit μP0 (N).
    pub fn friction_limit_n(&self) -> f64 {
        self.friction * self.hertz.load_n
    }

    /// ∂F_lin/∂(ξx, ξy, ξs): rows Q_x, Q_y (N, N, N m).
    fn linear_jacobian(&self) -> [[f64; 3]; 2] {
        let f = &self.coefficients;
        [[-f.f11_n, 0.0, 0.0], [0.0, -f.f22_n, -f.f23_nm]]
    }

    /// Consistent (analytic) tangent ∂(Q_x0, Q_y0)/∂(ξx, ξy, ξs) of the saturated law at the
    /// steady point; rows Q_x, Q_y; units (N, N, N m) (contact.md §3.4 L-tan).
    pub fn tangent(&self) -> [[f64; 3]; 2] {
        let dq_df = she_jacobian(self.linear_force_n, self.friction_limit_n());
        let df = self.linear_jacobian();
        let mut t = [[0.0; 3]; 2];
        for (r, row) in t.iter_mut().enumerate() {
            for (c, v) in row.iter_mut().enumerate() {
                *v = dq_df[r][0] * df[0][c] + dq_df[r][1] * df[1][c];
            }
        }
        t
    }

    /// Secant matrix −ε ∂F_lin/∂(ξx, ξy, ξs) at steady state; rows Q_x, Q_y (N, N, N m)
    /// (contact.md §3.4 L-sec).
    pub fn secant(&self) -> [[f64; 3]; 2] {
        let df = self.linear_jacobian();
        let e = self.secant_factor;
        [
            [e * df[0][0], e * df[0][1], e * df[0][2]],
            [e * df[1][0], e * df[1][1], e * df[1][2]],
        ]
    }

    /// Load term p = ∂(Q_x0, Q_y0)/∂P (–) at fixed creepages with a, b ∝ P^{1/3}, analytic:
    /// ∂F/∂P = −((2/3) f11 ξx, (2/3) f22 ξy + f23 ξs)/P, ∂Q/∂P = φ ∂F/∂P + φ′ (∂u/∂P) F,
    /// ∂u/∂P = F̂·∂F/∂P/(μP) − u/P (contact.md §3.4).
    pub fn load_derivative(&self) -> [f64; 2] {
        let p = self.hertz.load_n;
        let f = &self.coefficients;
        let cr = &self.creepages;
        let e2 = 2.0 * Hertz::SIZE_LOAD_EXPONENT; // c² ∝ P^{2/3}
        let e3 = 3.0 * Hertz::SIZE_LOAD_EXPONENT; // c³ ∝ P
        let df = [
            -e2 * f.f11_n * cr.longitudinal / p,
            -(e2 * f.f22_n * cr.lateral + e3 * f.f23_nm * cr.spin_per_m) / p,
        ];
        let fl = self.linear_force_n;
        let mu_p = self.friction_limit_n();
        let norm = fl[0].hypot(fl[1]);
        let u = self.saturation_ratio;
        let (phi, dphi) = she_phi(u);
        let du = if norm > 0.0 {
            (fl[0] * df[0] + fl[1] * df[1]) / (norm * mu_p) - u / p
        } else {
            0.0
        };
        [
            phi * df[0] + dphi * du * fl[0],
            phi * df[1] + dphi * du * fl[1],
        ]
    }

    /// The linearised law at frequency `freq_hz` (Hz): rows Q_x, Q_y, M_z (M_z row zero),
    /// columns ξx, ξy, ξs; transient factors at κ = 2πf a/V; load term [p_x, p_y, 0]
    /// (`docs/model/contact.md` §§3.3–3.4).
    pub fn linearise(
        &self,
        freq_hz: f64,
        linearisation: Linearisation,
        transient: &Transient,
    ) -> Result<LinearisedLaw> {
        let kappa = reduced_frequency(freq_hz, self.hertz.a_m, self.speed_m_s)?;
        let m = match linearisation {
            Linearisation::Secant => self.cache.secant,
            Linearisation::Tangent => self.cache.tangent,
        };
        let mut law = LinearisedLaw::zero();
        if let Transient::Kalker { .. } = transient {
            // one factor per entry (exact_law.md §3.1)
            let t = factor_matrix(transient, kappa, self.hertz.g, self.kalker.poisson_ratio)?;
            for ((row, mr), tr) in law.s_matrix.iter_mut().zip(m.iter()).zip(t.iter()) {
                for c in 0..3 {
                    row[c] = tr[c] * mr[c];
                }
            }
        } else {
            let (ra, rb) = transient_factors(transient, kappa)?;
            for (row, mr) in law.s_matrix.iter_mut().zip(m.iter()) {
                row[0] = ra * mr[0];
                row[1] = ra * mr[1];
                row[2] = rb * mr[2];
            }
        }
        let p = self.cache.load;
        law.load_term = [
            Complex64::new(p[0], 0.0),
            Complex64::new(p[1], 0.0),
            Complex64::new(0.0, 0.0),
        ];
        Ok(law)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn she_jacobian_matches_finite_difference() {
        let mu_p = 2.0e4;
        for f in [[-2.72e4, 1.6e4], [1e3, -3e2], [7e4, 2e4], [0.0, 5e4]] {
            let j = she_jacobian(f, mu_p);
            for c in 0..2 {
                let h = 1e-3 * f[0].hypot(f[1]);
                let (mut fp, mut fm) = (f, f);
                fp[c] += h;
                fm[c] -= h;
                let qp = she_saturation(fp, mu_p).force_n;
                let qm = she_saturation(fm, mu_p).force_n;
                for r in 0..2 {
                    let num = (qp[r] - qm[r]) / (2.0 * h);
                    assert!(
                        (num - j[r][c]).abs() < 1e-5,
                        "{f:?} [{r}][{c}]: {num} vs {}",
                        j[r][c]
                    );
                }
            }
        }
    }

    #[test]
    fn she_is_continuous_at_saturation() {
        let a = she_saturation([3.0 - 1e-12, 0.0], 1.0);
        let b = she_saturation([3.0 + 1e-12, 0.0], 1.0);
        assert!((a.force_n[0] - 1.0).abs() < 1e-11 && (b.force_n[0] - 1.0).abs() < 1e-11);
    }
}
