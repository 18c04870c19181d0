//! The modal wheel: the rigid wheelset plus a table of modes (`docs/model/wheel.md` §4).

use crate::error::{Error, Result};
use crate::numerics::angular_frequency;
use crate::wheel::{ModalWheel, ModeTable, RigidWheelset, WheelMatrix, WheelMode};
use num_complex::Complex64;
use std::f64::consts::PI;

impl WheelMode {
    /// A mode from a shape ψ = (axial, radial, roll (rad/m)) at the contact and a modal mass
    /// m (kg) for that shape: A = ψψᵀ/m (`docs/model/wheel.md` §4), axisymmetric (no nodal
    /// diameter; see [`WheelMode::with_nodal_diameters`]).
    pub fn from_shape(
        frequency_hz: f64,
        damping_ratio: f64,
        modal_mass_kg: f64,
        shape: [f64; 3],
    ) -> Self {
        let [a, r, t] = shape;
        let m = modal_mass_kg;
        WheelMode {
            frequency_hz,
            damping_ratio,
            nodal_diameters: 0,
            axial_per_kg: a * a / m,
            radial_per_kg: r * r / m,
            roll_per_kg_m2: t * t / m,
            axial_radial_per_kg: a * r / m,
            axial_roll_per_kg_m: a * t / m,
            radial_roll_per_kg_m: r * t / m,
        }
    }

    /// The same mode with `n` nodal diameters (`docs/model/wheel.md` §4.2).
    pub fn with_nodal_diameters(mut self, n: u32) -> Self {
        self.nodal_diameters = n;
        self
    }

    /// A_n in the order (axial, radial, roll), symmetric.
    pub fn residue_matrix(&self) -> [[f64; 3]; 3] {
        [
            [
                self.axial_per_kg,
                self.axial_radial_per_kg,
                self.axial_roll_per_kg_m,
            ],
            [
                self.axial_radial_per_kg,
                self.radial_per_kg,
                self.radial_roll_per_kg_m,
            ],
            [
                self.axial_roll_per_kg_m,
                self.radial_roll_per_kg_m,
                self.roll_per_kg_m2,
            ],
        ]
    }
}

macro_rules! mode_keys {
    ($($i:literal)*) => {
        [$([
            concat!("wheel.mode[", $i, "].frequency_hz"),
            concat!("wheel.mode[", $i, "].damping_ratio"),
            concat!("wheel.mode[", $i, "].nodal_diameters"),
            concat!("wheel.mode[", $i, "].axial_per_kg"),
            concat!("wheel.mode[", $i, "].radial_per_kg"),
            concat!("wheel.mode[", $i, "].roll_per_kg_m2"),
            concat!("wheel.mode[", $i, "].axial_radial_per_kg"),
            concat!("wheel.mode[", $i, "].axial_roll_per_kg_m"),
            concat!("wheel.mode[", $i, "].radial_roll_per_kg_m"),
            concat!("wheel.mode[", $i, "]"),
        ]),*]
    };
}

/// The deck keys of the mode table's fields, per row (0-based), as static strings for
/// [`Error::InvalidParameter`].
const MODE_KEYS: [[&str; 10]; ModalWheel::MAX_MODES] = mode_keys!(
    0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31
);

/// The fields of a mode-table row, in deck order (`wheel.mode[n].<field>`).
pub const MODE_FIELDS: [&str; 9] = [
    "frequency_hz",
    "damping_ratio",
    "nodal_diameters",
    "axial_per_kg",
    "radial_per_kg",
    "roll_per_kg_m2",
    "axial_radial_per_kg",
    "axial_roll_per_kg_m",
    "radial_roll_per_kg_m",
];

/// The deck key `wheel.mode[row].field` as a static string (the name the errors carry), or
/// `wheel.mode[row]` for an empty `field`; `None` beyond [`ModalWheel::MAX_MODES`] rows or
/// for an unknown field.
pub fn mode_key(row: usize, field: &str) -> Option<&'static str> {
    let keys = MODE_KEYS.get(row)?;
    if field.is_empty() {
        return Some(keys[F_ROW]);
    }
    MODE_FIELDS
        .iter()
        .position(|f| *f == field)
        .map(|i| keys[i])
}

/// Field indices into a [`MODE_KEYS`] row.
const F_FREQ: usize = 0;
const F_ZETA: usize = 1;
const F_NODAL: usize = 2;
const F_AA: usize = 3;
const F_RR: usize = 4;
const F_TT: usize = 5;
const F_AR: usize = 6;
const F_AT: usize = 7;
const F_RT: usize = 8;
const F_ROW: usize = 9;

/// Relative tolerance of the semidefiniteness test on the principal minors (–).
const PSD_TOLERANCE: f64 = 1e-12;

impl ModalWheel {
    /// Largest number of modes accepted ([`ModeTable::CAPACITY`]).
    pub const MAX_MODES: usize = ModeTable::CAPACITY;

    /// Most nodal diameters accepted in a row (`wheel.mode[n].nodal_diameters`).
    pub const MAX_NODAL_DIAMETERS: u32 = 20;

    /// The wheelset `rigid` with the modes `modes`.
    ///
    /// Errors: [`Error::InvalidParameter`] naming `wheel.mode` for more than
    /// [`ModalWheel::MAX_MODES`] rows.
    pub fn new(rigid: RigidWheelset, modes: &[WheelMode]) -> Result<Self> {
        let modes = ModeTable::from_slice(modes).ok_or(Error::InvalidParameter {
            name: "wheel.mode",
            value: modes.len() as f64,
            allowed: format!("at most {} rows", Self::MAX_MODES),
        })?;
        Ok(ModalWheel { rigid, modes })
    }

    /// The illustrative five-mode table of `docs/model/wheel.md` §4 (numbers of
    /// `examples/decks/wheel-modes.toml`; **illustrative, not a real wheel's**) on the
    /// 920 mm coach wheelset.
    pub fn illustrative() -> Self {
        let z = 1e-3;
        let modes = [
            WheelMode::from_shape(360.0, z, 120.0, [1.0, 0.05, 4.0]).with_nodal_diameters(2),
            WheelMode::from_shape(1000.0, z, 80.0, [1.0, 0.08, 4.5]).with_nodal_diameters(3),
            WheelMode::from_shape(1750.0, z, 60.0, [1.0, 0.10, 5.0]).with_nodal_diameters(4),
            WheelMode::from_shape(2100.0, z, 150.0, [0.2, 1.0, 0.5]).with_nodal_diameters(2),
            WheelMode::from_shape(2500.0, z, 50.0, [1.0, 0.10, 5.0]).with_nodal_diameters(5),
        ];
        ModalWheel {
            rigid: RigidWheelset::coach_920mm(),
            modes: ModeTable::from_slice(&modes).unwrap_or_default(),
        }
    }

    /// Check the rigid part and the mode table (`docs/model/wheel.md` §4.3). (A table cannot
    /// hold more than [`ModalWheel::MAX_MODES`] rows: [`ModalWheel::new`] refuses them.)
    ///
    /// Errors: [`Error::InvalidParameter`] naming the key with the row, e.g.
    /// `wheel.mode[3].damping_ratio`, the value and the allowed range.
    pub fn validate(&self) -> Result<()> {
        self.rigid.validate()?;
        let mut last = 0.0;
        for (n, m) in self.modes.iter().enumerate() {
            let key = &MODE_KEYS[n];
            let f = m.frequency_hz;
            if !(f.is_finite() && f > last) {
                return Err(Error::InvalidParameter {
                    name: key[F_FREQ],
                    value: f,
                    allowed: if n == 0 {
                        "finite and > 0 Hz".into()
                    } else {
                        format!("finite and > {last} Hz (the previous row's: increasing)")
                    },
                });
            }
            last = f;
            let z = m.damping_ratio;
            if !(z.is_finite() && (0.0..1.0).contains(&z)) {
                return Err(Error::InvalidParameter {
                    name: key[F_ZETA],
                    value: z,
                    allowed: "[0, 1)".into(),
                });
            }
            if m.nodal_diameters > Self::MAX_NODAL_DIAMETERS {
                return Err(Error::InvalidParameter {
                    name: key[F_NODAL],
                    value: f64::from(m.nodal_diameters),
                    allowed: format!("an integer from 0 to {}", Self::MAX_NODAL_DIAMETERS),
                });
            }
            let fields = [
                (F_AA, m.axial_per_kg),
                (F_RR, m.radial_per_kg),
                (F_TT, m.roll_per_kg_m2),
                (F_AR, m.axial_radial_per_kg),
                (F_AT, m.axial_roll_per_kg_m),
                (F_RT, m.radial_roll_per_kg_m),
            ];
            for (i, v) in fields {
                if !v.is_finite() {
                    return Err(Error::InvalidParameter {
                        name: key[i],
                        value: v,
                        allowed: "finite".into(),
                    });
                }
            }
            // Positive semidefinite: every principal minor ≥ 0 (to a relative tolerance).
            let a = m.residue_matrix();
            for (i, f) in [(0, F_AA), (1, F_RR), (2, F_TT)] {
                if a[i][i] < 0.0 {
                    return Err(Error::InvalidParameter {
                        name: key[f],
                        value: a[i][i],
                        allowed: "≥ 0 (a diagonal modal constant)".into(),
                    });
                }
            }
            for (i, j, f) in [(0, 1, F_AR), (0, 2, F_AT), (1, 2, F_RT)] {
                let minor = a[i][i] * a[j][j] - a[i][j] * a[i][j];
                if minor < -PSD_TOLERANCE * a[i][i] * a[j][j] {
                    return Err(Error::InvalidParameter {
                        name: key[f],
                        value: a[i][j],
                        allowed: format!(
                            "|value| ≤ √(product of its two diagonal constants) = {:e} (residue matrix positive semidefinite)",
                            (a[i][i] * a[j][j]).sqrt()
                        ),
                    });
                }
            }
            let det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[1][2])
                - a[0][1] * (a[0][1] * a[2][2] - a[1][2] * a[0][2])
                + a[0][2] * (a[0][1] * a[1][2] - a[1][1] * a[0][2]);
            if det < -PSD_TOLERANCE * a[0][0] * a[1][1] * a[2][2] {
                return Err(Error::InvalidParameter {
                    name: key[F_ROW],
                    value: det,
                    allowed: "a residue matrix with det ≥ 0 (positive semidefinite)".into(),
                });
            }
        }
        Ok(())
    }

    /// H_W of the non-rotating wheel at `freq_hz`, in the wheel's axes
    /// (`docs/model/wheel.md` (4.1)): the rigid part plus Σ_n A_n/(ω_n² − ω² + 2iζ_nω_nω).
    ///
    /// Errors: [`Error::InvalidParameter`] for a bad frequency or an invalid table.
    pub fn receptance(&self, freq_hz: f64) -> Result<WheelMatrix> {
        self.receptance_rotating(freq_hz, 0.0)
    }

    /// H_W at `freq_hz` of the wheel rolling at Ω = `angular_speed_rad_s` (rad/s) under a fixed
    /// contact, in the wheel's axes (`docs/model/wheel.md` (4.2)): a row with n ≥ 1 nodal
    /// diameters contributes ½A_n[1/D_n(ω − nΩ) + 1/D_n(ω + nΩ)], D_n(ω) =
    /// ω_n² − ω² + 2iζ_nω_nω; rows with n = 0, and every row at Ω = 0, contribute A_n/D_n(ω).
    ///
    /// Errors: [`Error::InvalidParameter`] for a bad frequency or an invalid table.
    pub fn receptance_rotating(
        &self,
        freq_hz: f64,
        angular_speed_rad_s: f64,
    ) -> Result<WheelMatrix> {
        self.validate()?;
        let w = angular_frequency(freq_hz)?;
        let mut h = self.rigid.receptance(freq_hz)?;
        let d = |wn: f64, zeta: f64, om: f64| {
            Complex64::new(wn * wn - om * om, 2.0 * zeta * wn * om).inv()
        };
        for m in &*self.modes {
            let wn = 2.0 * PI * m.frequency_hz;
            let shift = f64::from(m.nodal_diameters) * angular_speed_rad_s;
            let g = if shift == 0.0 {
                d(wn, m.damping_ratio, w)
            } else {
                0.5 * (d(wn, m.damping_ratio, w - shift) + d(wn, m.damping_ratio, w + shift))
            };
            let a = m.residue_matrix();
            for i in 0..3 {
                for j in 0..3 {
                    h[i][j] += g * a[i][j];
                }
            }
        }
        Ok(h)
    }
}
