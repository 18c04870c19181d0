//! The head–web–foot section: its real matrices from the rail and material data (`docs/model/track.md` §3.2).

#![allow(clippy::needless_range_loop)]

use crate::error::require_positive as positive;
use crate::error::{Error, Result};
use crate::params::{Material, Rail, Support};
use std::f64::consts::PI;

use super::*;

/// Real (undamped, c_w = 1) section matrices of the head–web–foot model, in the DOF order
/// q = [u_h, φ_h, u_f, φ_f] (`docs/model/track.md` §3.2). Units: translational rows in N/m²
/// (stiffness per metre) or kg/m (mass per metre); rotational rows carry the lever arms.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HwfSection {
    /// Lᵀ K_w0 L with c_w = 1 and η_r = 0: web cross-section bending stiffness (per metre).
    pub web_bending: [[f64; 4]; 4],
    /// Lᵀ K_w2 L with η_r = 0: web twisting stiffness, the k² term of the web (N).
    pub web_twist: [[f64; 4]; 4],
    /// diag(0, G(J_h + J_x), 0, G J_f) (N m²): Saint-Venant torsion of head (with the
    /// junction term J_x = J − J_h − J_f − J_w) and foot.
    pub torsion: [f64; 4],
    /// diag(E I_zh, 0, E I_zf, 0) (N m²): lateral bending of head and foot.
    pub bending: [f64; 4],
    /// Lᵀ M_w L + diag(ρA_h, ρI_ph, ρA_f, ρI_pf): mass per metre at k = 0.
    pub mass: [[f64; 4]; 4],
    /// diag(ρ I_zh, 0, ρ I_zf, 0) (kg m): rotary inertia of lateral bending (k² term).
    pub rotary_inertia: [f64; 4],
    /// Rail loss factor η_r (–), on E and G of every part.
    pub loss_factor: f64,
    /// Height of the foot centroid above the foot base z_f (m); the pad acts at the base.
    pub foot_centroid_height_m: f64,
    /// Height of the reference point R above the head centroid, a = H − z_h (m).
    pub head_lever_m: f64,
}

pub(super) fn non_negative(name: &'static str, v: f64) -> Result<f64> {
    if v.is_finite() && v >= 0.0 {
        Ok(v)
    } else {
        Err(Error::InvalidParameter {
            name,
            value: v,
            allowed: "finite and ≥ 0".into(),
        })
    }
}

/// Lᵀ A L for the 4×4 web matrix A acting on (v_b, θ_b, v_t, θ_t).
pub(super) fn congruence(l: &RMat4, a: &RMat4) -> RMat4 {
    let mut out = [[0.0; 4]; 4];
    for i in 0..4 {
        for j in 0..4 {
            let mut s = 0.0;
            for p in 0..4 {
                for q in 0..4 {
                    s += l[p][i] * a[p][q] * l[q][j];
                }
            }
            out[i][j] = s;
        }
    }
    out
}

impl HwfSection {
    /// Section matrices from the rail and steel data (`docs/model/track.md` §3.2, §3.6).
    ///
    /// Head area = head mass/ρ_s and foot area = foot mass/ρ_s (README correction 4);
    /// h = z_wt − z_wb, e_h = z_h − z_wt, e_f = z_wb − z_f, a = H − z_h;
    /// D = E t_w³/(12(1 − ν²)).
    ///
    /// Errors: [`Error::InvalidParameter`] for non-positive section data, a web top not
    /// above its bottom, or a negative total head torsion constant J_h + J_x.
    pub fn from_params(rail: &Rail, material: &Material) -> Result<Self> {
        let e = positive("youngs_modulus_pa", material.youngs_modulus_pa)?;
        let rho = positive("density_kg_per_m3", material.density_kg_per_m3)?;
        let nu = material.poisson_ratio;
        if !(nu.is_finite() && nu > -1.0 && nu < 0.5) {
            return Err(Error::InvalidParameter {
                name: "poisson_ratio",
                value: nu,
                allowed: "(−1, 0.5)".into(),
            });
        }
        let g = material.shear_modulus_pa();
        let eta = non_negative("rail.loss_factor", rail.loss_factor)?;
        let mh = positive("rail.head_mass_kg_per_m", rail.head_mass_kg_per_m)?;
        let mf = positive("rail.foot_mass_kg_per_m", rail.foot_mass_kg_per_m)?;
        let izh = positive(
            "rail.head_lateral_second_moment_m4",
            rail.head_lateral_second_moment_m4,
        )?;
        let izf = positive(
            "rail.foot_lateral_second_moment_m4",
            rail.foot_lateral_second_moment_m4,
        )?;
        let iph = positive(
            "rail.head_polar_second_moment_m4",
            rail.head_polar_second_moment_m4,
        )?;
        let ipf = positive(
            "rail.foot_polar_second_moment_m4",
            rail.foot_polar_second_moment_m4,
        )?;
        let jh = non_negative(
            "rail.head_torsion_constant_m4",
            rail.head_torsion_constant_m4,
        )?;
        let jf = positive(
            "rail.foot_torsion_constant_m4",
            rail.foot_torsion_constant_m4,
        )?;
        let jw = non_negative("rail.web_torsion_constant_m4", rail.web_torsion_constant_m4)?;
        let jt = positive(
            "rail.section_torsion_constant_m4",
            rail.section_torsion_constant_m4,
        )?;
        let tw = positive("rail.web_thickness_m", rail.web_thickness_m)?;
        let zh = positive("rail.head_centroid_height_m", rail.head_centroid_height_m)?;
        let zf = positive("rail.foot_centroid_height_m", rail.foot_centroid_height_m)?;
        let zwb = positive("rail.web_bottom_height_m", rail.web_bottom_height_m)?;
        let zwt = positive("rail.web_top_height_m", rail.web_top_height_m)?;
        let height = positive("rail.height_m", rail.height_m)?;
        let h = zwt - zwb;
        if h.is_nan() || h <= 0.0 {
            return Err(Error::InvalidParameter {
                name: "rail.web_top_height_m",
                value: zwt,
                allowed: format!("> web bottom height {zwb}"),
            });
        }
        let jx = jt - jh - jf - jw;
        let jhead = jh + jx;
        if jhead.is_nan() || jhead <= 0.0 {
            return Err(Error::InvalidParameter {
                name: "rail.section_torsion_constant_m4",
                value: jt,
                allowed: format!("> J_f + J_w = {}", jf + jw),
            });
        }
        let e_h = zh - zwt;
        let e_f = zwb - zf;
        let a = height - zh;
        let l: RMat4 = [
            [0.0, 0.0, 1.0, e_f],
            [0.0, 0.0, 0.0, 1.0],
            [1.0, -e_h, 0.0, 0.0],
            [0.0, 1.0, 0.0, 0.0],
        ];
        let d = e * tw.powi(3) / (12.0 * (1.0 - nu * nu));
        let h2 = h * h;
        let kb0 = d / (h * h2);
        let kw0: RMat4 = [
            [12.0, 6.0 * h, -12.0, 6.0 * h],
            [6.0 * h, 4.0 * h2, -6.0 * h, 2.0 * h2],
            [-12.0, -6.0 * h, 12.0, -6.0 * h],
            [6.0 * h, 2.0 * h2, -6.0 * h, 4.0 * h2],
        ]
        .map(|r| r.map(|x| x * kb0));
        let kt = 2.0 * (1.0 - nu) * d / (30.0 * h);
        let kw2: RMat4 = [
            [36.0, 3.0 * h, -36.0, 3.0 * h],
            [3.0 * h, 4.0 * h2, -3.0 * h, -h2],
            [-36.0, -3.0 * h, 36.0, -3.0 * h],
            [3.0 * h, -h2, -3.0 * h, 4.0 * h2],
        ]
        .map(|r| r.map(|x| x * kt));
        let mw0 = rho * tw * h / 420.0;
        let mw: RMat4 = [
            [156.0, 22.0 * h, 54.0, -13.0 * h],
            [22.0 * h, 4.0 * h2, 13.0 * h, -3.0 * h2],
            [54.0, 13.0 * h, 156.0, -22.0 * h],
            [-13.0 * h, -3.0 * h2, -22.0 * h, 4.0 * h2],
        ]
        .map(|r| r.map(|x| x * mw0));
        let mut mass = congruence(&l, &mw);
        let ah = mh / rho;
        let af = mf / rho;
        mass[0][0] += rho * ah;
        mass[1][1] += rho * iph;
        mass[2][2] += rho * af;
        mass[3][3] += rho * ipf;
        Ok(HwfSection {
            web_bending: congruence(&l, &kw0),
            web_twist: congruence(&l, &kw2),
            torsion: [0.0, g * jhead, 0.0, g * jf],
            bending: [e * izh, 0.0, e * izf, 0.0],
            mass,
            rotary_inertia: [rho * izh, 0.0, rho * izf, 0.0],
            loss_factor: eta,
            foot_centroid_height_m: zf,
            head_lever_m: a,
        })
    }

    /// Pad support matrix K_s = k_y* c cᵀ + k_φ* e₄e₄ᵀ, c = [0, 0, 1, −z_f]
    /// (`docs/model/track.md` §3.2–3.3), with k_y* = k_y(1 + iη_p) and
    /// k_φ* = k_φ(1 + iη_p), k_φ from [`Support::pad_rotational_stiffness_nm_per_rad_m`].
    /// `damped = false` drops the loss factor (used for cut-on frequencies).
    pub fn support_matrix(&self, support: &Support, damped: bool) -> Mat4 {
        let loss = if damped {
            C::new(1.0, support.pad_loss_factor)
        } else {
            C::new(1.0, 0.0)
        };
        let ky = support.pad_lateral_stiffness_n_per_m2 * loss;
        let kphi = support.pad_rotational_stiffness_nm_per_rad_m() * loss;
        let c = [0.0, 0.0, 1.0, -self.foot_centroid_height_m];
        let mut ks = [[ZERO; 4]; 4];
        for i in 0..4 {
            for j in 0..4 {
                ks[i][j] = ky * (c[i] * c[j]);
            }
        }
        ks[3][3] += kphi;
        ks
    }

    /// Undamped k = 0 ("cut-on") frequencies (Hz), ascending: the generalised eigenvalues
    /// of (Z0|_{ω=0}, M0) with η = 0 (`docs/model/track.md` §3.4), for web factor c_w.
    ///
    /// Errors: [`Error::InvalidParameter`] for a non-positive c_w, invalid support data;
    /// [`Error::NoConvergence`] if the 4×4 symmetric eigen-solver fails.
    pub fn cut_on_frequencies_hz(&self, support: &Support, web_factor: f64) -> Result<[f64; 4]> {
        positive("web factor c_w", web_factor)?;
        check_support(support)?;
        let ks = self.support_matrix(support, false);
        let mut k = [[0.0; 4]; 4];
        for i in 0..4 {
            for j in 0..4 {
                k[i][j] = web_factor * self.web_bending[i][j] + ks[i][j].re;
            }
        }
        let lam = generalized_symmetric_eigenvalues(&k, &self.mass)?;
        Ok(lam.map(|l| l.max(0.0).sqrt() / (2.0 * PI)))
    }
}

impl HwfSection {
    /// Undamped frequencies (Hz, ascending) of the free rail's (no support) four waves of
    /// real wavenumber k (1/m): the generalised eigenvalues of
    /// K(k) = c_w Lᵀ K_w0 L + k²(Lᵀ K_w2 L + torsion) + k⁴ bending against
    /// M(k) = M0 + k² diag(ρI_zh, 0, ρI_zf, 0) (`docs/model/track.md` §3.2 with K_s = 0,
    /// η = 0). At k = π/L the lowest is the lateral pinned–pinned frequency of a bay of
    /// length L (`docs/model/discrete_support.md` §8).
    ///
    /// Errors: [`Error::InvalidParameter`] for a non-positive c_w or a non-finite k;
    /// [`Error::NoConvergence`] if the 4×4 eigen-solver fails.
    pub fn free_wave_frequencies_hz(
        &self,
        web_factor: f64,
        wavenumber_per_m: f64,
    ) -> Result<[f64; 4]> {
        positive("web factor c_w", web_factor)?;
        let k2 = crate::error::require_finite("wavenumber_per_m", wavenumber_per_m)?.powi(2);
        let mut kk = [[0.0; 4]; 4];
        let mut mm = self.mass;
        for i in 0..4 {
            for j in 0..4 {
                kk[i][j] = web_factor * self.web_bending[i][j] + k2 * self.web_twist[i][j];
            }
            kk[i][i] += k2 * self.torsion[i] + k2 * k2 * self.bending[i];
            mm[i][i] += k2 * self.rotary_inertia[i];
        }
        let lam = generalized_symmetric_eigenvalues(&kk, &mm)?;
        Ok(lam.map(|l| l.max(0.0).sqrt() / (2.0 * PI)))
    }
}
