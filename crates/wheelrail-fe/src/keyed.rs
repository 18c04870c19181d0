//! Fingerprint-keyed plain data for the deck integration (issue 14 §2–4): `rail.model = "wfe"`
//! takes a [`RailReceptanceTable`], `wheel.modes = "fe"` a [`WheelModalData`]. The fingerprints
//! can be computed from the inputs alone ([`rail_fingerprint`], [`wheel_fingerprint`]: mesh only,
//! no solve), so a caller can look up an on-disk cache before building anything; writing the
//! cache (atomically, under the fingerprint) is the caller's. Plain data: numbers only, no FE
//! types, so the records serialise with any format.

use num_complex::Complex64 as C64;

use crate::error::Result;
use crate::rail::{Foundation, Material, RailProfile, RailWfeOptions};
use crate::wheel::{ModeFamily, WheelOptions, WheelProfile, WheelReceptance};

/// Version of the model code in every fingerprint: bump it when the same inputs give different
/// results (2: the static residual and patch loads of the wheel, section_fe.md §5.3; the mirror
/// split of the rail, §3.4).
pub const MODEL_VERSION: u64 = 2;

/// The fingerprint of [`crate::rail::RailWfe::new`] with these inputs (equal to its
/// `fingerprint()`), from the mesh alone. Errors as the mesher's (bad profile or h).
pub fn rail_fingerprint(
    profile: &RailProfile,
    material: &Material,
    foundation: Option<&Foundation>,
    options: &RailWfeOptions,
) -> Result<u64> {
    let mesh = profile.mesh(options.h_m)?;
    Ok(crate::rail::rail_inputs_fingerprint(
        profile,
        material,
        foundation,
        options,
        mesh.fingerprint(),
    ))
}

/// The fingerprint of [`crate::wheel::WheelFe::new`] with these inputs (equal to its
/// `fingerprint()`), from the mesh alone.
pub fn wheel_fingerprint(
    profile: &WheelProfile,
    material: &Material,
    options: &WheelOptions,
) -> Result<u64> {
    let mesh = profile.mesh(options.h_m)?;
    Ok(crate::wheel::wheel_inputs_fingerprint(
        profile,
        material,
        options,
        mesh.fingerprint(),
    ))
}

/// Railhead receptances at R on a frequency grid (section_fe.md §4.1): H\[i\]\[j\] from (T, N, M)
/// to (w2, w3, φ), units m/N, rad/N, rad/(N m).
#[derive(Debug, Clone, PartialEq)]
pub struct RailReceptanceTable {
    /// The rail fingerprint ([`rail_fingerprint`]).
    pub fingerprint: u64,
    /// Frequencies (Hz).
    pub freqs_hz: Vec<f64>,
    /// One 3 × 3 matrix per frequency.
    pub h: Vec<[[C64; 3]; 3]>,
}

/// One wheel mode at the contact (section_fe.md §5.2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactMode {
    /// Circumferential order n.
    pub n: usize,
    /// Natural frequency (Hz).
    pub freq_hz: f64,
    /// Family.
    pub family: ModeFamily,
    /// Nodal circles.
    pub nodal_circles: usize,
    /// Modal constants (ψ_y, ψ_z, ψ_β) at the contact, unit modal mass (kg^{-1/2}; m, m, rad).
    pub contact: [f64; 3],
}

/// The wheel's modal data at the contact (section_fe.md §5.2–5.3): enough to evaluate the
/// receptance at any frequency without the FE.
#[derive(Debug, Clone, PartialEq)]
pub struct WheelModalData {
    /// The wheel fingerprint ([`wheel_fingerprint`]).
    pub fingerprint: u64,
    /// Modal loss factor η_w.
    pub loss_factor: f64,
    /// The modes up to f_max, n = 0…n_max.
    pub modes: Vec<ContactMode>,
    /// Static residual per harmonic n (m/N, rad/N, rad/(N m)), §5.3.
    pub residual: Vec<[[f64; 3]; 3]>,
}

impl WheelModalData {
    /// The receptance in the contact frame (section_fe.md §5.3), the same formula as
    /// [`crate::wheel::WheelFe::receptance`].
    pub fn receptance(&self, freq_hz: f64) -> Result<WheelReceptance> {
        crate::wheel::modal_receptance(
            self.modes.iter().map(|m| (m.freq_hz, &m.contact)),
            &self.residual,
            self.loss_factor,
            freq_hz,
        )
    }
}
