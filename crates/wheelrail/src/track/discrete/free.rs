//! The free rail's waves and the discrete supports of both rail models
//! (`docs/model/discrete_support.md` §§2–3).

use crate::error::Result;
use crate::params::Support;
use crate::track::discrete::floquet::FreeWaves;
use crate::track::lateral_torsional::LateralTrack;
use crate::track::vertical::VerticalProperties;
use num_complex::Complex64;

type C = Complex64;

/// The vertical beam without its support (s = 0 exactly: pad 0 in series with a unit
/// ballast, no sleeper mass), §2.
pub(crate) fn free_vertical(props: &VerticalProperties) -> VerticalProperties {
    VerticalProperties {
        pad_stiffness_n_per_m2: C::new(0.0, 0.0),
        sleeper_mass_kg_per_m: 0.0,
        ballast_stiffness_n_per_m2: C::new(1.0, 0.0),
        ..*props
    }
}

/// Free vertical waves: one DOF w, φ̂ = 1, ρ̂_j = a_j (`track.md` §2.3 with s = 0).
pub(crate) fn vertical_waves(
    free: &VerticalProperties,
    freq_hz: f64,
) -> Result<FreeWaves<2, 1, 1>> {
    let w = free.waves(freq_hz)?;
    let one = C::new(1.0, 0.0);
    Ok(FreeWaves {
        k: w.wavenumbers_per_m,
        rho: w.amplitudes_m_per_n,
        obs: [[one]; 2],
        sup: [[one]; 2],
    })
}

/// Per-support vertical dynamic stiffness K_d = L·s(ω) (N/m), §3.
pub(crate) fn vertical_support(
    supported: &VerticalProperties,
    omega_rad_s: f64,
    spacing_m: f64,
) -> [[C; 1]; 1] {
    [[supported.support_stiffness(omega_rad_s) * spacing_m]]
}

/// [`lateral_waves_into`] from a zero buffer, the waves returned (the tests' form).
#[cfg(test)]
pub(crate) fn lateral_waves(
    free: &LateralTrack,
    freq_hz: f64,
    roots: &mut [C; 6],
    warm: bool,
) -> Result<(FreeWaves<6, 2, 2>, bool)> {
    let mut waves = zero_lateral_waves();
    let warmed = lateral_waves_into(free, freq_hz, roots, warm, &mut waves)?;
    Ok((waves, warmed))
}

/// Free HWF waves with every entry zero (the buffer [`lateral_waves_into`] fills).
pub(crate) fn zero_lateral_waves() -> FreeWaves<6, 2, 2> {
    let z = C::new(0.0, 0.0);
    FreeWaves {
        k: [z; 6],
        rho: [z; 6],
        obs: [[z; 2]; 6],
        sup: [[z; 2]; 6],
    }
}

/// Free HWF waves factored as R_j = ρ̂_j φ̂_j φ̂_jᵀ (φ̂_j the column of R_j with the largest
/// diagonal entry), projected on c_R = [1, a, 0, 0], e₂ (loads/responses) and on
/// c = [0, 0, 1, −z_f], e₄ (supports), §2; written into `out` in place (no copy of a
/// returned value; `out` starts as [`zero_lateral_waves`]). Returns whether the roots were
/// iterated from `roots` (warm).
pub(crate) fn lateral_waves_into(
    free: &LateralTrack,
    freq_hz: f64,
    roots: &mut [C; 6],
    warm: bool,
    out: &mut FreeWaves<6, 2, 2>,
) -> Result<bool> {
    let a = free.section().head_lever_m;
    let zf = free.section().foot_centroid_height_m;
    let FreeWaves { k, rho, obs, sup } = out;
    // R_j = f_j adj_j (f_j the scalar residue factor), so R_j = ρ̂_j φ̂_j φ̂_jᵀ with
    // φ̂_j = adj_j e_l and ρ̂_j = f_j/adj_j[l][l] — the same factors as from R_j's own column
    // (R_j e_l = f_j φ̂_j, 1/R_j[l][l] = ρ̂_j/f_j²): only the diagonal and the chosen column
    // of adj_j are read, none multiplied by f_j.
    free.visit_waves_from(freq_hz, roots, warm, |j, kj, r| {
        k[j] = kj;
        let diag: [C; 4] = core::array::from_fn(|d| r.adjugate(d, d));
        let mut l = 0;
        for d in 1..4 {
            if diag[d].norm_sqr() > diag[l].norm_sqr() {
                l = d;
            }
        }
        let phi: [C; 4] = core::array::from_fn(|i| if i == l { diag[l] } else { r.adjugate(i, l) });
        rho[j] = r.factor() / diag[l];
        obs[j] = [phi[0] + a * phi[1], phi[1]];
        sup[j] = [phi[2] - zf * phi[3], phi[3]];
    })
}

/// Per-support lateral dynamic stiffness K_d = L·diag(k_y*, k_φ*), §3 (the continuous
/// K_s = k_y* c cᵀ + k_φ* e₄e₄ᵀ of `track.md` §3.3 lumped over one bay).
pub(crate) fn lateral_support(support: &Support, spacing_m: f64) -> [[C; 2]; 2] {
    let loss = C::new(1.0, support.pad_loss_factor);
    let ky = support.pad_lateral_stiffness_n_per_m2 * loss * spacing_m;
    let kphi = support.pad_rotational_stiffness_nm_per_rad_m() * loss * spacing_m;
    [[ky, C::new(0.0, 0.0)], [C::new(0.0, 0.0), kphi]]
}
