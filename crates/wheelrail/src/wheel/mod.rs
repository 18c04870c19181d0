//! The wheel at the contact: `fixed` (Part 2), `rigid` (the wheelset loaded at one wheel),
//! `modal` (rigid body plus wheel modes) (`docs/model/wheel.md`).
//!
//! The wheel receptance H_W (3 × 3, order (lateral v2, vertical v3, roll β) ← (F2, F3, M4),
//! loads on the wheel at the contact; `wheel.md` §1) acts in series with the rail's at the
//! contact; `wheel.md` §5 gives the rows it adds to the closed loops. It is assembled in the
//! wheel's axes ([`WheelModel::receptance`]) and turned into the rail's canted axes, with the
//! wheel's rotation, by [`WheelModel::receptance_at_contact`] (`wheel.md` (1.1), (4.2)).
//! [`WheelModel::Fixed`] gives H_W = 0, which reduces those loops to today's exactly. The
//! parameter types are plain data in [`crate::params`], re-exported here.

mod modal;
mod rigid;

pub use modal::{mode_key, MODE_FIELDS};

pub use crate::params::{ModalWheel, ModeTable, RigidWheelset, WheelMode, WheelModel};

use crate::error::Result;
use crate::params::Model;
use num_complex::Complex64;

/// The wheel receptance matrix at the contact, (v2, v3, β) = H_W (F2, F3, M4) (`wheel.md` §1):
/// m/N on the translational block, rad/(N m) for roll, rad/N (= m/(N m)) for the terms with roll.
pub type WheelMatrix = [[Complex64; 3]; 3];

/// How the wheel rolls over the fixed contact and how its axes sit in the rail's
/// (`docs/model/wheel.md` §1.1, §4.2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rolling {
    /// The wheel's angular speed Ω = V/R1 (rad/s), ≥ 0.
    pub angular_speed_rad_s: f64,
    /// The rail's cant relative to the wheel's axes (rad), equal to the conicity λ
    /// (`conventions.md` §2: γ = λ + α).
    pub cant_rad: f64,
}

impl Rolling {
    /// The deck's: Ω = V/R1, cant = λ.
    pub fn of(model: &Model) -> Self {
        Rolling {
            angular_speed_rad_s: model.operating.speed_m_s / model.wheel.radius_m,
            cant_rad: model.wheel.conicity_rad,
        }
    }
}

/// H in the rail's axes from H in the wheel's: R H Rᵀ with R = [[cos λ, sin λ, 0],
/// [−sin λ, cos λ, 0], [0, 0, 1]] (`docs/model/wheel.md` (1.1)).
pub fn to_rail_axes(h: &WheelMatrix, cant_rad: f64) -> WheelMatrix {
    let (s, c) = cant_rad.sin_cos();
    let r = [[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]];
    let z = Complex64::new(0.0, 0.0);
    let mut rh = [[z; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            rh[i][j] = (0..3).map(|k| h[k][j] * r[i][k]).sum();
        }
    }
    let mut out = [[z; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            out[i][j] = (0..3).map(|k| rh[i][k] * r[j][k]).sum();
        }
    }
    out
}

impl WheelModel {
    /// True for [`WheelModel::Fixed`] (the loops then skip the wheel rows).
    pub fn is_fixed(&self) -> bool {
        matches!(self, WheelModel::Fixed)
    }

    /// The deck's name of the model (`fixed`, `rigid`, `modal`).
    pub fn name(&self) -> &'static str {
        match self {
            WheelModel::Fixed => "fixed",
            WheelModel::Rigid(_) => "rigid",
            WheelModel::Modal(_) => "modal",
        }
    }

    /// The same model with the rolling radius r₀ (m) of its rigid part (the case passes the
    /// deck's `wheel.radius_m`, R1).
    pub fn with_rolling_radius(mut self, radius_m: f64) -> Self {
        match &mut self {
            WheelModel::Fixed => {}
            WheelModel::Rigid(r) => r.rolling_radius_m = radius_m,
            WheelModel::Modal(m) => m.rigid.rolling_radius_m = radius_m,
        }
        self
    }

    /// The highest nodal-diameter count of the modal table (0 otherwise): below
    /// n_max·Ω the rotating wheel's receptance need not be passive (`wheel.md` §4.2).
    pub fn max_nodal_diameters(&self) -> u32 {
        match self {
            WheelModel::Modal(m) => m.modes.iter().map(|x| x.nodal_diameters).max().unwrap_or(0),
            _ => 0,
        }
    }

    /// Check the parameters (`wheel.md` §3, §4.3).
    ///
    /// Errors: [`crate::Error::InvalidParameter`] naming the deck key (with the row of a
    /// mode table, e.g. `wheel.mode[3].damping_ratio`), the value and the allowed range.
    pub fn validate(&self) -> Result<()> {
        match self {
            WheelModel::Fixed => Ok(()),
            WheelModel::Rigid(r) => r.validate(),
            WheelModel::Modal(m) => m.validate(),
        }
    }

    /// H_W of the non-rotating wheel at `freq_hz` (Hz, > 0), in the wheel's axes
    /// (`wheel.md` (3.2), (4.1)); zero for `Fixed`.
    ///
    /// Errors: [`crate::Error::InvalidParameter`] for a bad frequency or invalid parameters.
    pub fn receptance(&self, freq_hz: f64) -> Result<WheelMatrix> {
        self.receptance_rotating(freq_hz, 0.0)
    }

    /// H_W at `freq_hz` of the wheel rolling at `angular_speed_rad_s` (rad/s, ≥ 0) under a
    /// fixed contact, in the wheel's axes (`wheel.md` (4.2); the rigid part does not depend
    /// on the rotation).
    ///
    /// Errors: as [`WheelModel::receptance`], and for a negative or non-finite speed.
    pub fn receptance_rotating(
        &self,
        freq_hz: f64,
        angular_speed_rad_s: f64,
    ) -> Result<WheelMatrix> {
        if !(angular_speed_rad_s.is_finite() && angular_speed_rad_s >= 0.0) {
            return Err(crate::Error::InvalidParameter {
                name: "wheel angular speed (rad/s)",
                value: angular_speed_rad_s,
                allowed: "finite and ≥ 0".into(),
            });
        }
        match self {
            WheelModel::Fixed => {
                crate::numerics::angular_frequency(freq_hz)?;
                Ok([[Complex64::new(0.0, 0.0); 3]; 3])
            }
            WheelModel::Rigid(r) => r.receptance(freq_hz),
            WheelModel::Modal(m) => m.receptance_rotating(freq_hz, angular_speed_rad_s),
        }
    }

    /// H_W as the loops use it: the rolling wheel's receptance turned into the rail's axes,
    /// `to_rail_axes(receptance_rotating(f, Ω), λ)` (`wheel.md` (1.1), (4.2)).
    ///
    /// Errors: as [`WheelModel::receptance_rotating`].
    pub fn receptance_at_contact(&self, freq_hz: f64, rolling: &Rolling) -> Result<WheelMatrix> {
        let h = self.receptance_rotating(freq_hz, rolling.angular_speed_rad_s)?;
        Ok(to_rail_axes(&h, rolling.cant_rad))
    }
}
