//! Tangential contact laws, linearised about the steady operating point
//! (`docs/model/contact.md` §§3–5).
//!
//! Every law supplies, at each frequency, the linearisation
//! Q′ = S(ω)·[ξ′x, ξ′y, ξ′s]ᵀ + p·P′ with Q = (Q_x, Q_y, M_z) on the wheel
//! (conventions.md §3), packed in [`LinearisedLaw`].

use num_complex::Complex64;

pub mod exact;
pub mod full_slip;
pub mod harmonic;
pub mod kalker;
pub mod low_spin;
pub mod transient;
pub mod two_point;

/// Steady operating point of one contact (forces on the wheel, conventions.md §3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SteadyForces {
    /// Steady longitudinal creep force Q_x0 on the wheel (N).
    pub qx0_n: f64,
    /// Steady lateral creep force Q_y0 on the wheel (N).
    pub qy0_n: f64,
    /// Steady spin moment M_z0 on the wheel, about +z (N m). Zero for laws without spin moment.
    pub mz0_nm: f64,
    /// Mean frictional power W0 = −V(Q_x0 ξx0 + Q_y0 ξy0 + M_z0 ξs0) (W).
    pub w0_w: f64,
}

impl SteadyForces {
    /// The steady forces (Q_x0, Q_y0 N, M_z0 N m, on the wheel) at steady creepages
    /// (ξx0, ξy0 –, ξs0 1/m) and speed V (m/s), with their mean frictional power W0 from
    /// [`crate::wear::power::mean_power_w`] (conventions.md §3).
    pub fn new(speed_m_s: f64, forces: [f64; 3], creepages: [f64; 3]) -> Self {
        SteadyForces {
            qx0_n: forces[0],
            qy0_n: forces[1],
            mz0_nm: forces[2],
            w0_w: crate::wear::power::mean_power_w(speed_m_s, forces, creepages),
        }
    }
}

/// Linearised contact law at one frequency.
///
/// [Q′x, Q′y, M′z]ᵀ = `s_matrix` · [ξ′x, ξ′y, ξ′s]ᵀ + `load_term` · P′.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearisedLaw {
    /// Rows Q_x (N), Q_y (N), M_z (N m); columns ξx (–), ξy (–), ξs (1/m).
    /// Units: [[N, N, N m], [N, N, N m], [N m, N m, N m²]].
    pub s_matrix: [[Complex64; 3]; 3],
    /// ∂(Q_x, Q_y, M_z)/∂P at fixed creepages, including the contact-size change (–, –, m).
    pub load_term: [Complex64; 3],
}

impl LinearisedLaw {
    /// The zero law (no tangential forces).
    pub fn zero() -> Self {
        let z = Complex64::new(0.0, 0.0);
        LinearisedLaw {
            s_matrix: [[z; 3]; 3],
            load_term: [z; 3],
        }
    }
}
