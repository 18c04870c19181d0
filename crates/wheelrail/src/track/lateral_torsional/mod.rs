//! Lateral/torsional head–web–foot rail model: H22, H24, H44 with the web-bending cut-on (`docs/model/track.md` §3).
//!
//! Four degrees of freedom per cross-section, q = [u_h, φ_h, u_f, φ_f] (lateral
//! displacement of the head and foot centroids, roll of head and foot). The web is a plate
//! strip whose lateral displacement is a cubic Hermite interpolation between its ends. The
//! wavenumber-domain dynamic stiffness is Z(k, ω) = Z0 + k²Z2 + k⁴Z4 (complex symmetric;
//! `docs/model/track.md` §3.2); the point receptance is the residue sum over the six roots
//! with Im k < 0 (§3.4, route B: det Z as a degree-6 polynomial in λ = k², Aberth roots,
//! Newton polishing on the matrix determinant, adjugate residues).

//!
//! Files: physics in `section` (the section matrices), `calibration` (web factor, cut-ons),
//! `track` (waves and receptances); machinery in `determinant`, `roots`, `lanes`.

#![allow(clippy::needless_range_loop)]

use num_complex::Complex64;

mod calibration;
mod determinant;
mod lanes;
mod roots;
mod section;
#[cfg(test)]
mod tests;
mod track;

pub use calibration::*;
pub use determinant::*;
use lanes::*;
pub use roots::*;
pub use section::*;
pub use track::*;

pub(super) type C = Complex64;
/// A 4×4 complex matrix, row-major.
pub type Mat4 = [[Complex64; 4]; 4];
pub(super) type RMat4 = [[f64; 4]; 4];

pub(super) const ZERO: C = C::new(0.0, 0.0);
