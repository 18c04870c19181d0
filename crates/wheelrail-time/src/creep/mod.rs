//! Nonlinear creep laws in time: full slip with spin (tabulated over the scaled spin pole),
//! saturated Kalker with a saturation-dependent first-order lag, transient FASTSIM on a
//! sub-cycled space-fixed grid; the falling-friction option (`docs/model/time_domain.md`
//! §3.5).

use std::sync::Arc;

use serde::{Deserialize, Serialize};
use wheelrail::contact::kalker::KalkerCoefficients;
use wheelrail::Model;

use crate::error::{positive, Error, Result};

mod fastsim;
mod full_slip;
mod lag;

pub use fastsim::{FastsimState, Sensitivity};
pub use full_slip::FullSlipTable;

/// Friction coefficient as a function of the sliding speed (time_domain.md §3.5 d).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum Friction {
    /// Constant μ (–).
    Constant(f64),
    /// μ(v) = μ_k + (μ_s − μ_k) e^{−v/v0}.
    Falling {
        /// Static μ_s (–).
        static_mu: f64,
        /// Kinetic μ_k (–).
        kinetic_mu: f64,
        /// Decay speed v0 (m/s).
        decay_speed_m_s: f64,
    },
}

impl Friction {
    /// μ and dμ/dv (s/m) at sliding speed v (m/s) (time_domain.md §3.5 d).
    pub fn mu(&self, v_m_s: f64) -> (f64, f64) {
        match *self {
            Friction::Constant(m) => (m, 0.0),
            Friction::Falling {
                static_mu,
                kinetic_mu,
                decay_speed_m_s,
            } => {
                let e = (-v_m_s.abs() / decay_speed_m_s).exp();
                (
                    kinetic_mu + (static_mu - kinetic_mu) * e,
                    -(static_mu - kinetic_mu) * e / decay_speed_m_s,
                )
            }
        }
    }

    fn validate(&self) -> Result<()> {
        match *self {
            Friction::Constant(m) => positive("contact.friction", m).map(|_| ()),
            Friction::Falling {
                static_mu,
                kinetic_mu,
                decay_speed_m_s,
            } => {
                positive("rollslip.static_friction", static_mu)?;
                positive("rollslip.kinetic_friction", kinetic_mu)?;
                positive("rollslip.decay_speed_m_s", decay_speed_m_s)?;
                Ok(())
            }
        }
    }
}

/// The default relaxation length over a of the lagged law, c_ℓ = 3π/16 (time_domain.md
/// §3.5 b; contact.md §3.5).
pub const BRUSH_LAG_LENGTH_OVER_A: f64 = 3.0 * std::f64::consts::PI / 16.0;

/// The creep law (time_domain.md §3.5).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum LawKind {
    /// Full slip with spin (the core's `FullSlip`, §3.5 a); `tabulated`: the pole-table
    /// evaluation for poles outside the patch (else the exact ray quadrature throughout).
    FullSlip {
        /// Use the table of G over the scaled spin pole (time_domain.md §3.5 a).
        tabulated: bool,
    },
    /// Kalker linear + Shen–Hedrick–Elkins saturation, creepages relaxed over
    /// ℓ = c·a·(1 − u/3) (or c·a if not `saturation_scaled`) (§3.5 b).
    KalkerLag {
        /// c = ℓ/a in full stick (–); 3π/16 matches the brush model's low-frequency phase.
        relaxation_length_over_a: f64,
        /// Scale ℓ by the stick-zone length 1 − u/3 (review D2); `false`: the former law.
        saturation_scaled: bool,
    },
    /// Kalker's FASTSIM with spin, transient form, sub-cycled on a space-fixed grid of
    /// element length ≤ 2a0/nx, ny strips (§3.5 c).
    Fastsim {
        /// Elements on the centre strip at P0 (sets the largest element length 2a0/nx).
        nx: usize,
        /// Strips across y.
        ny: usize,
    },
}

impl LawKind {
    /// By name: `full-slip` (alias `high-spin`), `kalker-lag` (alias `low-spin`), `fastsim`,
    /// with default parameters (tabulated full slip, c = 3π/16 saturation-scaled, 50 × 50).
    pub fn from_name(name: &str) -> Result<Self> {
        match name {
            "full-slip" | "high-spin" => Ok(LawKind::FullSlip { tabulated: true }),
            "kalker-lag" | "low-spin" => Ok(LawKind::KalkerLag {
                relaxation_length_over_a: BRUSH_LAG_LENGTH_OVER_A,
                saturation_scaled: true,
            }),
            "fastsim" => Ok(LawKind::Fastsim { nx: 50, ny: 50 }),
            _ => Err(Error::UnknownName {
                what: "creep law",
                name: name.to_string(),
                allowed: NAMES,
            }),
        }
    }

    /// The canonical name.
    pub fn name(&self) -> &'static str {
        match self {
            LawKind::FullSlip { .. } => "full-slip",
            LawKind::KalkerLag { .. } => "kalker-lag",
            LawKind::Fastsim { .. } => "fastsim",
        }
    }
}

/// How a FASTSIM step is computed (time_domain.md §3.5 f, g, h, i). All but `Merged` evaluate
/// the same scheme (§3.5 c) and agree to rounding (tested to 1e-12 relative); they differ in
/// speed. `Merged` approximates it (§3.5 h).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum FastsimForm {
    /// Every cell of every strip updated in place at every sub-step (§3.5 c): the
    /// reference.
    Substeps,
    /// Double-buffered sub-steps per strip, new state from zeros, sums per strip (§3.5 f),
    /// the strips one after the other (the form before §3.5 g).
    Buffered,
    /// As `Buffered`, with the branch-free projection, the trial tractions written in the
    /// last sub-step only, the vectorised sums and the Jacobian's reciprocals taken once per
    /// strip (§3.5 g). The default.
    #[default]
    Flat,
    /// As `Flat`, with the strips in parallel (rayon) (§3.5 g).
    Strips,
    /// The m sub-steps of a rail step merged into one exact shift by m cells with the summed
    /// path increment and one projection at the step's end, the paths near the bound and at
    /// the patch's edges by sub-steps (§3.5 h): fewer cell updates. Equal to `Substeps` (to
    /// rounding) unless a path slips at an inner sub-step and ends below 0.9 of the bound
    /// (measured: to 1e-12 on the benchmark's pass, §3.5 h).
    Merged,
    /// As `Flat`, with the last sub-step fused with the sums and the Jacobian (one pass over
    /// the final patch, the Jacobian as moments), the new state written once, and the
    /// per-cell data of the single evaluation's state shift (§3.5 i, §4.1).
    Fused,
}

/// The law names [`LawKind::from_name`] accepts.
pub const NAMES: &str = "full-slip (high-spin), kalker-lag (low-spin), fastsim";

/// The names [`FastsimForm::from_name`] accepts (deck key `simulate.fastsim_form`), the
/// default first.
pub const FASTSIM_FORM_NAMES: &[&str] =
    &["flat", "fused", "strips", "buffered", "substeps", "merged"];

impl FastsimForm {
    /// By name ([`FASTSIM_FORM_NAMES`]): `flat` (the default), `fused`, `strips`,
    /// `buffered`, `substeps`, `merged` (time_domain.md §3.5 c, f–i).
    pub fn from_name(name: &str) -> Result<Self> {
        // the names are those of [`FastsimForm::name`]: one mapping
        [
            FastsimForm::Flat,
            FastsimForm::Fused,
            FastsimForm::Strips,
            FastsimForm::Buffered,
            FastsimForm::Substeps,
            FastsimForm::Merged,
        ]
        .into_iter()
        .find(|f| f.name() == name)
        .ok_or_else(|| Error::UnknownName {
            what: "FASTSIM form",
            name: name.to_string(),
            allowed: "flat, fused, strips, buffered, substeps, merged",
        })
    }

    /// The canonical name (one of [`FASTSIM_FORM_NAMES`]).
    pub fn name(&self) -> &'static str {
        match self {
            FastsimForm::Substeps => "substeps",
            FastsimForm::Buffered => "buffered",
            FastsimForm::Flat => "flat",
            FastsimForm::Strips => "strips",
            FastsimForm::Merged => "merged",
            FastsimForm::Fused => "fused",
        }
    }
}

/// Inputs of one law evaluation at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CreepInput {
    /// (ξx, ξy, ξs) (–, –, 1/m).
    pub xi: [f64; 3],
    /// Normal load P (N).
    pub load_n: f64,
    /// Semi-axes (a, b) at P (m).
    pub semi_axes_m: [f64; 2],
}

/// Outputs of one evaluation.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CreepOutput {
    /// (Q_x, Q_y, M_z) on the wheel (N, N, N m).
    pub q: [f64; 3],
    /// ∂q/∂ξ at the end of the step (only when asked for; else zero).
    pub d_xi: [[f64; 3]; 3],
    /// ∂q/∂P (–, –, m) (only when asked for).
    pub d_load: [f64; 3],
    /// Slip fraction of the patch, an area fraction (–) (time_domain.md §3.5 b, c).
    pub slip_fraction: f64,
    /// μ used (–).
    pub mu: f64,
    /// Slip dissipation W_slip (W), the power that drives wear (time_domain.md §3.5 e).
    pub slip_power_w: f64,
}

/// Law state carried between steps (serde-serialisable for resumption).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum LawState {
    /// No state (full slip).
    None,
    /// Relaxed creepages ξ̃ and the last input.
    Lag {
        /// ξ̃ (–, –, 1/m).
        relaxed: [f64; 3],
        /// Input at t_n.
        last: CreepInput,
    },
    /// FASTSIM tractions on the space-fixed grid.
    Fastsim(FastsimState),
}

/// A prepared law: its kind, friction, Kalker coefficients, shear modulus, speed, and for
/// tabulated full slip the pole table.
#[derive(Debug, Clone, PartialEq)]
pub struct Law {
    /// Kind.
    pub kind: LawKind,
    /// Friction.
    pub friction: Friction,
    /// Kalker C11, C22, C23 at the Hertz g (–).
    pub kalker: [f64; 3],
    /// Shear modulus G (Pa).
    pub shear_modulus_pa: f64,
    /// Speed V (m/s).
    pub speed_m_s: f64,
    /// Ellipse ratio a/b (–), constant in a pass.
    pub ratio_a_over_b: f64,
    /// How a FASTSIM step is computed (time_domain.md §3.5 f, g; no effect on the other
    /// laws).
    pub fastsim_form: FastsimForm,
    table: Option<Arc<FullSlipTable>>,
}

fn zero_out(mu: f64) -> CreepOutput {
    CreepOutput {
        mu,
        ..Default::default()
    }
}

impl Law {
    /// Prepare for the deck (Kalker at the deck's Hertz g = a/b and ν). Tabulated full slip
    /// takes its table from [`FullSlipTable::shared`] (built once per g: ≈ 25 000 exact
    /// evaluations).
    pub fn new(model: &Model, kind: LawKind, friction: Friction, g: f64) -> Result<Self> {
        friction.validate()?;
        match kind {
            LawKind::KalkerLag {
                relaxation_length_over_a: l,
                ..
            } if !(l.is_finite() && l >= 0.0) => {
                return Err(Error::InvalidParameter {
                    name: "simulate.lag_length_over_a",
                    value: l,
                    allowed: "finite and ≥ 0".into(),
                })
            }
            LawKind::Fastsim { nx, ny } if !(2..=400).contains(&nx) || !(2..=400).contains(&ny) => {
                return Err(Error::InvalidParameter {
                    name: if (2..=400).contains(&nx) {
                        "simulate.fastsim_ny"
                    } else {
                        "simulate.fastsim_nx"
                    },
                    value: if (2..=400).contains(&nx) { ny } else { nx } as f64,
                    allowed: "2 … 400 elements each".into(),
                })
            }
            _ => {}
        }
        positive("ellipse ratio g", g)?;
        let k = KalkerCoefficients::new(g, model.material.poisson_ratio)?;
        let table = match kind {
            LawKind::FullSlip { tabulated: true } => Some(FullSlipTable::shared(g)?),
            _ => None,
        };
        Ok(Law {
            kind,
            friction,
            kalker: [k.c11, k.c22, k.c23],
            shear_modulus_pa: model.material.shear_modulus_pa(),
            speed_m_s: model.operating.speed_m_s,
            ratio_a_over_b: g,
            fastsim_form: FastsimForm::default(),
            table,
        })
    }

    /// The same law with another friction (the table is shared).
    pub fn with_friction(&self, friction: Friction) -> Result<Self> {
        friction.validate()?;
        Ok(Law {
            friction,
            ..self.clone()
        })
    }

    /// The steady state for a constant input (time_domain.md §3.5): FASTSIM is marched
    /// with the input held until the material has crossed the patch.
    pub fn steady(&self, input: &CreepInput, step_s: f64) -> Result<(CreepOutput, LawState)> {
        positive("step_s", step_s)?;
        match self.kind {
            LawKind::FullSlip { .. } => Ok((
                self.evaluate(&LawState::None, input, step_s, true)?.0,
                LawState::None,
            )),
            LawKind::KalkerLag { .. } => {
                let st = LawState::Lag {
                    relaxed: input.xi,
                    last: *input,
                };
                self.evaluate(&st, input, step_s, true)
            }
            LawKind::Fastsim { nx, ny } => {
                let st = FastsimState::new(self, input, nx, ny, step_s)?;
                let n = st.crossing_substeps(input);
                let mut st = LawState::Fastsim(st);
                let mut out = CreepOutput::default();
                // Whole rail steps: each is `substeps` sub-steps of the same input.
                let per = match &st {
                    LawState::Fastsim(s) => s.substeps.max(1),
                    _ => 1,
                };
                for _ in 0..n.div_ceil(per) + 1 {
                    let (o, s) = self.evaluate(&st, input, step_s, true)?;
                    out = o;
                    st = s;
                }
                Ok((out, st))
            }
        }
    }

    /// Forces at t_{n+1} for input `input` (at t_{n+1}), from the state at t_n, over the step
    /// h; returns the outputs and the state at t_{n+1} (time_domain.md §3.5). With
    /// `jacobian = false` the derivatives `d_xi`, `d_load` may be left zero (FASTSIM: a
    /// chord iteration reuses the first one).
    pub fn evaluate(
        &self,
        state: &LawState,
        input: &CreepInput,
        step_s: f64,
        jacobian: bool,
    ) -> Result<(CreepOutput, LawState)> {
        self.evaluate_with(state, input, step_s, jacobian, false)
            .map(|(o, s, _)| (o, s))
    }

    /// As [`Law::evaluate`], and for FASTSIM in the `Fused` or `Flat` form with the Jacobian
    /// (time_domain.md §3.5 i) the
    /// [`Sensitivity`] that [`Law::shift_state`] needs to move the returned state to a
    /// nearby input (the single evaluation of §4.1); `None` for the other laws and forms and
    /// for a step that falls back on the sub-step reference.
    pub fn evaluate_with_sensitivity(
        &self,
        state: &LawState,
        input: &CreepInput,
        step_s: f64,
        jacobian: bool,
    ) -> Result<(CreepOutput, LawState, Option<Sensitivity>)> {
        self.evaluate_with(state, input, step_s, jacobian, true)
    }

    /// The state `state` returned with `sens` by [`Law::evaluate_with_sensitivity`] moved to
    /// the input `to` along the law linearised at the evaluation's input (time_domain.md
    /// §3.5 i, §4.1): the forces of the moved state are the linearised forces Q + ∂Q/∂ξ δξ +
    /// ∂Q/∂P δP of that evaluation (to rounding). Other states are returned unchanged.
    pub fn shift_state(&self, state: LawState, sens: &Sensitivity, to: &CreepInput) -> LawState {
        match state {
            LawState::Fastsim(s) => LawState::Fastsim(self.fastsim_shift(s, sens, to)),
            other => other,
        }
    }

    /// Hand back `state`, a state this law returned that the caller has replaced by a later
    /// one and not modified (a pass's state at t_n once step n + 1 is committed): with the
    /// `Fused` form its FASTSIM arrays are reused by the next evaluation on the same grid
    /// (time_domain.md §3.5 n). Other states are dropped.
    pub(crate) fn recycle(&self, state: LawState) {
        if let LawState::Fastsim(s) = state {
            if self.fastsim_form == FastsimForm::Fused {
                fastsim::recycle(s);
            }
        }
    }

    pub(crate) fn evaluate_with(
        &self,
        state: &LawState,
        input: &CreepInput,
        step_s: f64,
        jacobian: bool,
        sensitivity: bool,
    ) -> Result<(CreepOutput, LawState, Option<Sensitivity>)> {
        let p = input.load_n;
        if p <= 0.0 {
            // Loss of contact: no forces; relaxation state reset, tractions released.
            let st = match state {
                LawState::None => LawState::None,
                LawState::Lag { .. } => LawState::Lag {
                    relaxed: input.xi,
                    last: *input,
                },
                LawState::Fastsim(s) => LawState::Fastsim(s.released(input)),
            };
            return Ok((zero_out(self.friction.mu(0.0).0), st, None));
        }
        match (self.kind, state) {
            (LawKind::FullSlip { .. }, _) => Ok((self.full_slip(input)?, LawState::None, None)),
            (
                LawKind::KalkerLag {
                    relaxation_length_over_a,
                    saturation_scaled,
                },
                LawState::Lag { relaxed, last },
            ) => {
                let (o, s) = self.kalker_lag(
                    input,
                    relaxed,
                    last,
                    relaxation_length_over_a,
                    saturation_scaled,
                    step_s,
                );
                Ok((o, s, None))
            }
            (LawKind::Fastsim { .. }, LawState::Fastsim(s)) => {
                let (o, s, sens) =
                    self.fastsim(s, input, step_s, jacobian, self.fastsim_form, sensitivity)?;
                Ok((o, LawState::Fastsim(s), sens))
            }
            _ => Err(Error::InvalidParameter {
                name: "law state",
                value: f64::NAN,
                allowed: "the state of the same law".into(),
            }),
        }
    }

    /// Kalker's linear force (−f11 ξx, −f22 ξy − f23 ξs) and its Jacobian (contact.md §3.1),
    /// with f ∝ G c² (f23 ∝ G c³), c = √(ab).
    fn kalker_linear(&self, xi: [f64; 3], a: f64, b: f64) -> ([f64; 2], [[f64; 3]; 2]) {
        let g = self.shear_modulus_pa;
        let c2 = a * b;
        let c = c2.sqrt();
        let f11 = g * c2 * self.kalker[0];
        let f22 = g * c2 * self.kalker[1];
        let f23 = g * c2 * c * self.kalker[2];
        (
            [-f11 * xi[0], -f22 * xi[1] - f23 * xi[2]],
            [[-f11, 0.0, 0.0], [0.0, -f22, -f23]],
        )
    }
}

#[cfg(test)]
mod tests;
