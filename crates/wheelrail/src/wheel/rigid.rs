//! The rigid wheelset loaded at one wheel (`docs/model/wheel.md` §3).

use crate::error::{Error, Result};
use crate::numerics::angular_frequency;
use crate::wheel::{RigidWheelset, WheelMatrix};
use num_complex::Complex64;

fn positive(name: &'static str, v: f64) -> Result<()> {
    crate::error::require_positive(name, v).map(|_| ())
}

fn non_negative(name: &'static str, v: f64) -> Result<()> {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err(Error::InvalidParameter {
            name,
            value: v,
            allowed: "finite and ≥ 0".into(),
        })
    }
}

impl RigidWheelset {
    /// A 920 mm coach wheelset, the Manchester benchmark vehicle's (Iwnicki 1998; values
    /// and sources in `docs/model/wheel.md` §3): m_u = 906.5 kg, k_p = 1.2 MN/m,
    /// c_p = 4 kN s/m, M_y = 1813 kg, I_x = 1120 kg m² (recalled, not checked), r₀ = 0.46 m
    /// (Part 2's R1), b₀ = 0.75 m (half the running-circle spacing of standard gauge).
    pub fn coach_920mm() -> Self {
        RigidWheelset {
            unsprung_mass_kg: 906.5,
            primary_stiffness_n_per_m: 1.2e6,
            primary_damping_n_s_per_m: 4.0e3,
            lateral_mass_kg: 1813.0,
            roll_inertia_kg_m2: 1120.0,
            rolling_radius_m: 0.46,
            contact_offset_m: 0.75,
        }
    }

    /// Check the ranges (masses, inertia, radius and offset finite and > 0; stiffness and
    /// damping finite and ≥ 0).
    ///
    /// Errors: [`Error::InvalidParameter`] naming the deck key.
    pub fn validate(&self) -> Result<()> {
        positive("wheel.unsprung_mass_kg", self.unsprung_mass_kg)?;
        non_negative(
            "wheel.primary_stiffness_n_per_m",
            self.primary_stiffness_n_per_m,
        )?;
        non_negative(
            "wheel.primary_damping_n_s_per_m",
            self.primary_damping_n_s_per_m,
        )?;
        positive("wheel.lateral_mass_kg", self.lateral_mass_kg)?;
        positive("wheel.roll_inertia_kg_m2", self.roll_inertia_kg_m2)?;
        positive("wheel.radius_m", self.rolling_radius_m)?;
        positive("wheel.contact_offset_m", self.contact_offset_m)
    }

    /// The body's receptances in its own coordinates (Y, Z, Φ) at the axle centre
    /// (`docs/model/wheel.md` (3.2)): d_Y = −1/(M_yω²), d_Z = 1/(2(k_p + iωc_p − m_uω²)),
    /// d_Φ = −1/(I_xω²).
    fn body(&self, omega: f64) -> [Complex64; 3] {
        let w2 = omega * omega;
        let dz = Complex64::new(
            2.0 * (self.primary_stiffness_n_per_m - self.unsprung_mass_kg * w2),
            2.0 * omega * self.primary_damping_n_s_per_m,
        )
        .inv();
        [
            Complex64::new(-1.0 / (self.lateral_mass_kg * w2), 0.0),
            dz,
            Complex64::new(-1.0 / (self.roll_inertia_kg_m2 * w2), 0.0),
        ]
    }

    /// H_W of the wheelset loaded at one wheel, in the wheel's axes, at `freq_hz`
    /// (`docs/model/wheel.md` (3.3)): J D Jᵀ with J = [[1, 0, −r₀], [0, 1, −b₀], [0, 0, 1]],
    /// i.e. H22 = d_Y + r₀²d_Φ, H23 = r₀b₀d_Φ, H24 = −r₀d_Φ, H33 = d_Z + b₀²d_Φ,
    /// H34 = −b₀d_Φ, H44 = d_Φ.
    ///
    /// Errors: [`Error::InvalidParameter`] for a bad frequency or invalid parameters.
    pub fn receptance(&self, freq_hz: f64) -> Result<WheelMatrix> {
        self.validate()?;
        let w = angular_frequency(freq_hz)?;
        let [dy, dz, dp] = self.body(w);
        let (r0, b0) = (self.rolling_radius_m, self.contact_offset_m);
        let h22 = dy + dp * (r0 * r0);
        let h23 = dp * (r0 * b0);
        let h24 = -dp * r0;
        let h33 = dz + dp * (b0 * b0);
        let h34 = -dp * b0;
        Ok([[h22, h23, h24], [h23, h33, h34], [h24, h34, dp]])
    }
}
