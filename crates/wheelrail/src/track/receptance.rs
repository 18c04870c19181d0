//! The receptance matrix at the railhead reference point and at a contact offset y_C (`docs/model/track.md` §4).
//!
//! [`Track`] is built once from a [`Model`] (section matrices, support, calibrated web
//! factor c_w, cut-on frequencies); [`Track::at`] then evaluates the rail receptances at
//! one frequency, and [`Track::sweep`] over many (warm-starting the lateral dispersion roots
//! from one frequency to the next; `docs/model/track.md` "Performance").

use crate::error::{Error, Result};
use crate::params::{CausalReference, Damping, Model};
use crate::track::damping::causal_model;
use crate::track::lateral_torsional::{
    railhead_from_matrix, LateralReceptance, LateralTrack, LateralWaves, Mat4, RootTracker,
};
use crate::track::vertical::{vertical_cut_on_frequencies_hz, VerticalProperties, VerticalWaves};
use num_complex::Complex64;

/// The rail on its continuous support: the vertical beam (`docs/model/track.md` §2) and the
/// lateral/torsional head–web–foot model (§3), with all frequency-independent work done.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Track {
    vertical: VerticalProperties,
    lateral: LateralTrack,
    /// The causal damping model (`docs/model/damping.md`): the deck (with c_w frozen) and
    /// the reference frequencies; `None` for hysteretic damping.
    causal: Option<(Model, CausalReference)>,
}

/// Rail receptances at the railhead reference point R at one frequency (SI), in the
/// conventions of `docs/model/conventions.md` (w3 and N positive downwards, φ positive
/// when the gauge side goes down).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RailReceptance {
    /// Frequency (Hz).
    pub freq_hz: f64,
    /// Lateral H22 = w2/T (m/N) (`docs/model/track.md` §3.5).
    pub h22: Complex64,
    /// Vertical H33 = w3/N (m/N) (§2.3).
    pub h33: Complex64,
    /// Torsional H44 = φ/M (rad/(N m)) (§3.5).
    pub h44: Complex64,
    /// Cross term H24 = w2/M = φ/T (rad/N = m/(N m)) (§3.5; reciprocity H42 = H24).
    pub h24: Complex64,
}

impl RailReceptance {
    /// H_R of `docs/model/reconstruction/track.md` §4.1: (w2, w3, φ) = H_R (T, N, M),
    /// [[H22, 0, H24], [0, H33, 0], [H24, 0, H44]].
    pub fn reference_matrix(&self) -> [[Complex64; 3]; 3] {
        let z = Complex64::new(0.0, 0.0);
        [
            [self.h22, z, self.h24],
            [z, self.h33, z],
            [self.h24, z, self.h44],
        ]
    }

    /// H_C of `docs/model/reconstruction/track.md` §4.2 for a contact at lateral offset `y_c_m` (m) from
    /// the centreline on the top of the head: (w2C, w3C, φ) from (T, N_C, M_extra),
    /// [[H22, y H24, H24], [y H24, H33 + y² H44, y H44], [H24, y H44, H44]].
    /// (w2C = w2 + (z_C − H)φ is taken as w2, i.e. z_C ≈ H.)
    pub fn at_offset(&self, y_c_m: f64) -> [[Complex64; 3]; 3] {
        let y = y_c_m;
        [
            [self.h22, y * self.h24, self.h24],
            [y * self.h24, self.h33 + y * y * self.h44, y * self.h44],
            [self.h24, y * self.h44, self.h44],
        ]
    }
}

/// The [`RailReceptance`] of one frequency from its vertical and lateral parts.
fn assemble(freq_hz: f64, h33: Complex64, lateral: LateralReceptance) -> RailReceptance {
    let LateralReceptance { h22, h24, h42, h44 } = lateral;
    RailReceptance {
        freq_hz,
        h22,
        h33,
        h44,
        // Symmetrise the round-off (|H24 − H42| ~ 1e-13 relative).
        h24: 0.5 * (h24 + h42),
    }
}

impl Track {
    /// Build from the model: vertical beam properties (§2.1), HWF section, support, and the
    /// web factor c_w resolved from `model.rail.web_calibration` (§3.7; calibration on the
    /// soft-pad support, see [`crate::track::lateral_torsional::calibration_support`]).
    ///
    /// Errors: [`Error::InvalidParameter`] for out-of-range parameters,
    /// [`Error::NoConvergence`] if the calibration fails.
    ///
    /// With [`Damping::Causal`] (`docs/model/damping.md`) the loss factors are those of
    /// [`causal_model`] at each frequency, with c_w resolved once on the deck and frozen;
    /// [`Track::vertical`] and [`Track::lateral`] then hold the parts at the deck's loss
    /// factors (the reference frequencies), and every frequency-dependent method uses the
    /// causal ones. Errors: also a reference frequency that is not finite and > 0.
    pub fn new(model: &Model) -> Result<Self> {
        let vertical =
            VerticalProperties::from_params(&model.rail, &model.material, &model.support)?;
        let lateral = LateralTrack::new(&model.rail, &model.material, &model.support)?;
        let causal = match model.support.damping {
            Damping::Hysteretic => None,
            Damping::Causal => {
                let refs = model.support.causal_reference;
                for (name, v) in [
                    ("support.causal_pad_ref_hz", refs.pad_hz),
                    ("support.causal_ballast_ref_hz", refs.ballast_hz),
                    ("support.causal_rail_ref_hz", refs.rail_hz),
                ] {
                    if !(v.is_finite() && v > 0.0) {
                        return Err(Error::InvalidParameter {
                            name,
                            value: v,
                            allowed: "finite and > 0 Hz".into(),
                        });
                    }
                }
                let frozen = causal_model(model, 1.0, &refs, lateral.web_factor());
                // causal_model scaled the loss factors to f = 1 Hz; keep the deck's.
                let mut m = frozen;
                m.support.pad_loss_factor = model.support.pad_loss_factor;
                m.support.ballast_loss_factor = model.support.ballast_loss_factor;
                m.rail.loss_factor = model.rail.loss_factor;
                Some((m, refs))
            }
        };
        Ok(Track {
            vertical,
            lateral,
            causal,
        })
    }

    /// Build from already-constructed parts (e.g. with an explicit c_w or modified beam);
    /// hysteretic damping as held by the parts.
    pub fn from_parts(vertical: VerticalProperties, lateral: LateralTrack) -> Self {
        Track {
            vertical,
            lateral,
            causal: None,
        }
    }

    /// The track whose (hysteretic) loss factors are those of the damping model at
    /// `freq_hz` (`docs/model/damping.md` eq. 1): `self` for hysteretic damping.
    fn at_frequency(&self, freq_hz: f64) -> Result<std::borrow::Cow<'_, Track>> {
        match &self.causal {
            None => Ok(std::borrow::Cow::Borrowed(self)),
            Some((m, refs)) => {
                let f = crate::error::require_finite("freq_hz", freq_hz)?;
                let mf = causal_model(m, f.abs(), refs, self.lateral.web_factor());
                Ok(std::borrow::Cow::Owned(Track::new(&mf)?))
            }
        }
    }

    /// Whether the track uses the causal damping model (`docs/model/damping.md`).
    pub fn is_causal(&self) -> bool {
        self.causal.is_some()
    }

    /// The receptances at R at `freq_hz` (Hz, > 0) (`docs/model/reconstruction/track.md` §4.1).
    ///
    /// Errors: [`Error::InvalidParameter`] for a non-positive or non-finite frequency;
    /// [`Error::NoConvergence`] / [`Error::Singular`] from the lateral root finder.
    pub fn at(&self, freq_hz: f64) -> Result<RailReceptance> {
        let t = self.at_frequency(freq_hz)?;
        let h33 = t.vertical.point_receptance(freq_hz)?;
        let lateral = t.lateral.railhead_receptance(freq_hz)?;
        Ok(assemble(freq_hz, h33, lateral))
    }

    /// The receptances at R at each of `freqs_hz` (Hz, each > 0), in the same order: equal
    /// to [`Track::at`] at every frequency to round-off (≤ 1e-10 relative, tested), at a
    /// fraction of the cost for a sorted, finely spaced grid (`docs/model/track.md`
    /// "Performance"). The lateral dispersion roots are warm-started from the previous
    /// frequencies ([`LateralTrack::railhead_receptance_tracked`]); unsorted or repeated
    /// frequencies are allowed (a jump of more than a factor
    /// [`RootTracker::MAX_WARM_RATIO`] is cold-started, like [`Track::at`]). An empty
    /// slice gives an empty vector.
    ///
    /// Errors: the first error [`Track::at`] would give on the grid.
    pub fn sweep(&self, freqs_hz: &[f64]) -> Result<Vec<RailReceptance>> {
        let mut out = Vec::with_capacity(freqs_hz.len());
        self.sweep_into(freqs_hz, &mut out)?;
        Ok(out)
    }

    /// [`Track::sweep`] in parallel (rayon, the current pool) over fixed chunks of
    /// [`Track::PAR_CHUNK`] consecutive frequencies, each swept with its own warm start.
    /// The chunking does not depend on the number of threads, so the result is the same
    /// for any thread count (deterministic).
    pub fn sweep_par(&self, freqs_hz: &[f64]) -> Result<Vec<RailReceptance>> {
        use rayon::prelude::*;
        let parts: Vec<Vec<RailReceptance>> = freqs_hz
            .par_chunks(Self::PAR_CHUNK)
            .map(|c| self.sweep(c))
            .collect::<Result<_>>()?;
        Ok(parts.into_iter().flatten().collect())
    }

    /// Chunk length of [`Track::sweep_par`].
    pub const PAR_CHUNK: usize = 256;

    /// [`Track::sweep`] into a caller's vector (cleared first; its allocation is reused).
    /// On an error `out` holds the receptances of the frequencies before the failing one.
    ///
    /// Errors: as [`Track::sweep`].
    pub fn sweep_into(&self, freqs_hz: &[f64], out: &mut Vec<RailReceptance>) -> Result<()> {
        out.clear();
        out.reserve(freqs_hz.len());
        let mut tracker = RootTracker::new();
        for &f in freqs_hz {
            out.push(self.at_tracked(f, &mut tracker)?);
        }
        Ok(())
    }

    /// [`Track::at`] with the lateral roots warm-started from `tracker` (the step of
    /// [`Track::sweep`], for callers that generate frequencies one at a time; start each
    /// sequence with a fresh [`RootTracker`]).
    ///
    /// Errors: as [`Track::at`].
    pub fn at_tracked(&self, freq_hz: f64, tracker: &mut RootTracker) -> Result<RailReceptance> {
        let t = self.at_frequency(freq_hz)?;
        let h33 = t.vertical.point_receptance(freq_hz)?;
        let lateral = t.lateral.railhead_receptance_tracked(freq_hz, tracker)?;
        Ok(assemble(freq_hz, h33, lateral))
    }

    /// Vertical transfer receptance w(x)/F (m/N) at distance `x_m` from the load
    /// (`docs/model/track.md` §2.3).
    pub fn vertical_transfer(&self, freq_hz: f64, x_m: f64) -> Result<Complex64> {
        self.at_frequency(freq_hz)?
            .vertical
            .transfer_receptance(freq_hz, x_m)
    }

    /// The two vertical free waves and their amplitudes (§2.2–2.3).
    pub fn vertical_waves(&self, freq_hz: f64) -> Result<VerticalWaves> {
        self.at_frequency(freq_hz)?.vertical.waves(freq_hz)
    }

    /// The six lateral/torsional free waves and residues (§3.4).
    pub fn lateral_waves(&self, freq_hz: f64) -> Result<LateralWaves> {
        self.at_frequency(freq_hz)?.lateral.waves(freq_hz)
    }

    /// Lateral/torsional receptances at R including both cross terms H24 and H42 (§3.5).
    pub fn lateral_receptance(&self, freq_hz: f64) -> Result<LateralReceptance> {
        self.at_frequency(freq_hz)?
            .lateral
            .railhead_receptance(freq_hz)
    }

    /// Lateral/torsional transfer receptances at R at distance `x_m` along the rail (§3.4–3.5).
    pub fn lateral_transfer(&self, freq_hz: f64, x_m: f64) -> Result<LateralReceptance> {
        if !x_m.is_finite() {
            return Err(Error::InvalidParameter {
                name: "x_m",
                value: x_m,
                allowed: "finite".into(),
            });
        }
        let g: Mat4 = self
            .at_frequency(freq_hz)?
            .lateral
            .waves(freq_hz)?
            .transfer_matrix(x_m);
        Ok(railhead_from_matrix(
            &g,
            self.lateral.section().head_lever_m,
        ))
    }

    /// Undamped lateral/torsional k = 0 cut-on frequencies (Hz) with the deck's support and
    /// c_w, ascending (`docs/model/track.md` §3.6, §3.8): rail sway, rail roll, web bending,
    /// and a fourth mode.
    pub fn lateral_cut_on_frequencies_hz(&self) -> [f64; 4] {
        self.lateral.cut_on_frequencies_hz()
    }

    /// Undamped vertical k = 0 frequencies (Hz): rail and sleeper masses on pad and ballast
    /// (`docs/model/track.md` §2.4).
    pub fn vertical_cut_on_frequencies_hz(&self) -> [f64; 2] {
        vertical_cut_on_frequencies_hz(&self.vertical)
    }

    /// The web-bending stiffness factor c_w in use (–) (§3.7).
    pub fn web_factor(&self) -> f64 {
        self.lateral.web_factor()
    }

    /// The vertical beam properties.
    pub fn vertical(&self) -> &VerticalProperties {
        &self.vertical
    }

    /// The lateral/torsional model.
    pub fn lateral(&self) -> &LateralTrack {
        &self.lateral
    }
}
