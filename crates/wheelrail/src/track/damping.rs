//! The damping model of the track: hysteretic or causal Kelvin–Voigt
//! (`docs/model/damping.md`). The one place of the substitution k(1 + iη) → k(1 + iη f/f_ref).

use crate::params::{CausalReference, Damping, Model, WebCalibration};

/// The model whose hysteretic loss factors, evaluated at `freq_hz` (Hz), equal the
/// Kelvin–Voigt dampers matched at the reference frequencies `refs` (`docs/model/damping.md`
/// eq. 1): η_p → η_p f/f_pad, η_b → η_b f/f_ballast, η_r → η_r f/f_rail. `web_factor` freezes
/// the calibrated c_w (`docs/model/track.md` §3.7) so that it does not depend on the
/// damping. The returned model has [`Damping::Hysteretic`]: its loss factors are those of
/// this one frequency.
pub fn causal_model(model: &Model, freq_hz: f64, refs: &CausalReference, web_factor: f64) -> Model {
    let mut m = *model;
    m.support.pad_loss_factor *= freq_hz / refs.pad_hz;
    m.support.ballast_loss_factor *= freq_hz / refs.ballast_hz;
    m.rail.loss_factor *= freq_hz / refs.rail_hz;
    m.rail.web_calibration = WebCalibration::Factor(web_factor);
    m.support.damping = Damping::Hysteretic;
    m
}

/// The reference frequencies of a causal model, `None` for a hysteretic one.
pub fn causal_reference(model: &Model) -> Option<CausalReference> {
    match model.support.damping {
        Damping::Hysteretic => None,
        Damping::Causal => Some(model.support.causal_reference),
    }
}
