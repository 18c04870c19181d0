//! The web-factor calibration on the support and the section cut-ons (`docs/model/track.md` §3.6–3.7).

#![allow(clippy::needless_range_loop)]

use crate::error::require_positive as positive;
use crate::error::{Error, Result};
use crate::numerics::eigen;
use crate::params::{pad_stiffness_n_per_m2, PadKind, Support, WebCalibration};

use super::*;

pub(super) fn check_support(support: &Support) -> Result<()> {
    positive(
        "support.pad_lateral_stiffness_n_per_m2",
        support.pad_lateral_stiffness_n_per_m2,
    )?;
    positive(
        "support.pad_vertical_stiffness_n_per_m2",
        support.pad_vertical_stiffness_n_per_m2,
    )?;
    positive("support.pad_width_m", support.pad_width_m)?;
    non_negative("support.pad_loss_factor", support.pad_loss_factor)?;
    Ok(())
}

/// The support on which c_w is calibrated (`docs/model/track.md` §3.7): the deck's support with the pad
/// stiffnesses replaced by Part 2 Table 1's soft pads (k_z1 = 50 MN/m², k_y = 9 MN/m²).
/// Pad width and roll law stay as in the deck. c_w is a property of the rail section,
/// so a hard-pad deck keeps the soft-pad calibration (its cut-on then sits at ≈1688 Hz).
pub fn calibration_support(support: &Support) -> Support {
    let (kz1, ky) = pad_stiffness_n_per_m2(PadKind::Soft);
    Support {
        pad: PadKind::Soft,
        pad_vertical_stiffness_n_per_m2: kz1,
        pad_lateral_stiffness_n_per_m2: ky,
        ..*support
    }
}

/// The web factor c_w such that the third undamped cut-on frequency of the section on
/// `support` equals `target_hz` (`docs/model/track.md` §3.7 rule 1).
///
/// The cut-ons are non-decreasing in c_w (K_w0 is positive semidefinite; Courant–Fischer),
/// the third one runs from its c_w → 0 value (a support mode) to ∞, so the root is unique
/// and found by bracketing and bisection in log c_w to 1e-13 relative.
///
/// Errors: [`Error::InvalidParameter`] if the target is not above the c_w → 0 limit of
/// the third cut-on, or not finite; [`Error::NoConvergence`] if no bracket is found.
pub fn calibrate_web_factor(
    section: &HwfSection,
    support: &Support,
    target_hz: f64,
) -> Result<f64> {
    positive("web calibration cut-on frequency (Hz)", target_hz)?;
    let f3 = |c: f64| -> Result<f64> { Ok(section.cut_on_frequencies_hz(support, c)?[2]) };
    let floor = f3(1e-9)?;
    if target_hz <= floor * (1.0 + 1e-9) {
        return Err(Error::InvalidParameter {
            name: "web calibration cut-on frequency (Hz)",
            value: target_hz,
            allowed: format!("> {floor:.3} Hz (third cut-on with a web of no bending stiffness)"),
        });
    }
    let mut lo = 1e-9;
    let mut hi = 1.0;
    let mut n = 0;
    while f3(hi)? < target_hz {
        lo = hi;
        hi *= 2.0;
        n += 1;
        if n > 200 {
            return Err(Error::NoConvergence {
                what: "web-factor calibration (bracketing)",
                detail: format!("target {target_hz} Hz not reached with c_w = {hi:e}"),
            });
        }
    }
    for _ in 0..200 {
        let mid = (lo * hi).sqrt();
        if f3(mid)? < target_hz {
            lo = mid;
        } else {
            hi = mid;
        }
        if hi - lo <= 1e-13 * hi {
            break;
        }
    }
    Ok(0.5 * (lo + hi))
}

/// Resolve the deck's [`WebCalibration`] to a factor c_w (–): `Factor(c)` gives c,
/// `CutOnHz(f)` calibrates on [`calibration_support`] of the deck's support
/// (`docs/model/track.md` §3.7).
pub fn resolve_web_factor(
    section: &HwfSection,
    support: &Support,
    calibration: WebCalibration,
) -> Result<f64> {
    match calibration {
        WebCalibration::Factor(c) => positive("web factor c_w", c),
        WebCalibration::CutOnHz(f) => {
            calibrate_web_factor(section, &calibration_support(support), f)
        }
    }
}

/// Eigenvalues (ascending) of the HWF's K x = λ M x ([`eigen::generalized_symmetric_eigenvalues`]).
pub(super) fn generalized_symmetric_eigenvalues(k: &RMat4, m: &RMat4) -> Result<[f64; 4]> {
    eigen::generalized_symmetric_eigenvalues(
        k,
        m,
        "HWF mass matrix",
        "4×4 Jacobi eigenvalues (HWF cut-ons)",
    )
}
