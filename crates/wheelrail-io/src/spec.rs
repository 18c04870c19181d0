//! The deck schema: every key, its type, unit, allowed range and one-line meaning, and
//! the single mapping between the key and the field of the validated model.
//!
//! Defaults are not typed here: they are read from [`wheelrail::Model::reference`]
//! through each entry's getter, so the reference state lives in one place.

use wheelrail::params::*;
use wheelrail::wheel::{ModalWheel, RigidWheelset};
use wheelrail_time::creep::{FastsimForm, FASTSIM_FORM_NAMES};
use wheelrail_time::pass::{FastsimIteration, FASTSIM_ITERATION_NAMES};

/// The state a deck fills: the model plus the deck values that the model holds only in
/// resolved form (both pad sets, both web-calibration numbers, the lag length).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DeckState {
    /// The model being built.
    pub model: Model,
    /// Soft pad (vertical, lateral) stiffness, N/m².
    pub soft_pad: (f64, f64),
    /// Hard pad (vertical, lateral) stiffness, N/m².
    pub hard_pad: (f64, f64),
    /// Calibration mode: true = solve for the cut-on, false = use the factor.
    pub web_calibrate_cut_on: bool,
    /// Target web-bending cut-on (Hz).
    pub web_cut_on_hz: f64,
    /// Web stiffness factor c_w used when not calibrating (–).
    pub web_stiffness_factor: f64,
    /// Transient-creep model name.
    pub transient: &'static str,
    /// First-order-lag relaxation length over a (–).
    pub lag_length_over_a: f64,
    /// `wheel.model`: `fixed`, `rigid` or `modal` (`docs/model/wheel.md`).
    pub wheel_model: &'static str,
    /// The rigid wheelset's keys (`wheel.unsprung_mass_kg`, …), kept whatever the model.
    pub wheel_rigid: RigidWheelset,
    /// The `[[wheel.mode]]` table, kept whatever the model.
    pub wheel_modes: ModeTable,
    /// Cells per axis of the patch for Kalker's harmonic transient factors
    /// (`contact.transient = "kalker"`, `exact_law.md` §3.2).
    pub harmonic_cells: usize,
    /// The time-domain deck values (`simulate`, issue 13; time_domain.md).
    pub time: TimeDeck,
    /// The section-FE deck values (`rail.model`, `wheel.modes`, issue 14; section_fe.md §9).
    pub fe: crate::fe::FeDeck,
}

/// The deck values of the time-domain commands (issue 13, `docs/model/time_domain.md`):
/// not part of the frequency-domain model, so they live beside it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TimeDeck {
    /// Ripple wavelength λ (m): the sinusoidal ripple of `simulate` has frequency V/λ
    /// (time_domain.md §5).
    pub ripple_wavelength_m: f64,
    /// Raised-cosine fade-in of the ripple, in periods (time_domain.md §5).
    pub ripple_ramp_periods: f64,
    /// Requested time step h (s); the ripple period is divided into whole steps no longer
    /// than this (time_domain.md §4.2, §6).
    pub step_s: f64,
    /// Simulated duration (s).
    pub duration_s: f64,
    /// Highest frequency the step must resolve (Hz): h ≤ 1/(20 f) (time_domain.md §4.2).
    pub resolve_hz: f64,
    /// Write every n-th step to the history CSV (–).
    pub record_every: usize,
    /// `[corrugate]`: total passes N.
    pub passes: u64,
    /// `[corrugate]`: passes per wear update M.
    pub update_every: u64,
    /// `[corrugate]`: wear law, `frictional-work` or `archard` (time_domain.md §8.1).
    pub wear_law: &'static str,
    /// `[corrugate]`: wear coefficient, m³/J (frictional work) or m²/N (Archard k/H).
    pub wear_coefficient: f64,
    /// `[corrugate]`: length of the periodic test section (m).
    pub section_length_m: f64,
    /// `[corrugate]`: grid spacing of the roughness state (m).
    pub grid_spacing_m: f64,
    /// `[corrugate]`: run-in before the section (m).
    pub run_in_m: f64,
    /// `[corrugate]`: a spectrum every this many updates.
    pub spectrum_every: u64,
    /// `[corrugate]`: largest M·max|dΔ|/rms(Δ) of one update (–).
    pub max_relative_update: f64,
    /// `[corrugate]`: second traffic class speed (m/s); the first is the deck's operating
    /// speed and load.
    pub mix_speed_m_s: f64,
    /// `[corrugate]`: second traffic class wheel load (N).
    pub mix_load_n: f64,
    /// `[corrugate]`: share of the second class (0: one class only).
    pub mix_share: f64,
    /// Friction law in time: `constant` (the deck's `contact.friction`) or `falling`
    /// μ(v) = μ_k + (μ_s − μ_k) e^{−v/v0} (time_domain.md §3.5 d).
    pub friction_law: &'static str,
    /// Static friction μ_s of the falling law (–).
    pub static_mu: f64,
    /// Kinetic friction μ_k of the falling law (–).
    pub kinetic_mu: f64,
    /// Decay speed v0 of the falling law (m/s).
    pub decay_speed_m_s: f64,
    /// Roll–slip kick: lateral force pulse on the rail (N) (time_domain.md §7).
    pub kick_force_n: f64,
    /// Roll–slip kick duration (s).
    pub kick_duration_s: f64,
    /// Roll–slip rms window (s).
    pub window_s: f64,
    /// `[roughness]`: the input, `ripple`, `profile` or `spectrum` (time_domain.md §5.1).
    pub roughness_kind: &'static str,
    /// `[roughness]`: the profile or spectrum CSV, relative to the deck file (interned
    /// text, [`intern`]).
    pub roughness_file: &'static str,
    /// `[roughness]`: seed of the spectrum's random phases.
    pub roughness_seed: u64,
    /// `[roughness]`: sinusoids per third-octave band.
    pub roughness_per_band: usize,
    /// `[roughness]`: ψ/Δ of a spectrum (rad/m).
    pub roughness_rotation_per_displacement_per_m: f64,
    /// `[roughness]`: raised-cosine fade-in of a profile or spectrum from the run's start (m).
    pub roughness_fade_in_m: f64,
    /// `[roughness]`: `corrugate` snaps a spectrum's sinusoids to the periodic section's
    /// wavenumbers 2πm/L (time_domain.md §5.1); false (default): as generated.
    pub roughness_periodic: bool,
    /// FASTSIM elements along x on the centre strip at P0 (largest element length 2a0/nx,
    /// time_domain.md §3.5 c).
    pub fastsim_nx: usize,
    /// FASTSIM strips across y (time_domain.md §3.5 c).
    pub fastsim_ny: usize,
    /// How a FASTSIM step is computed (time_domain.md §3.5 f–i).
    pub fastsim_form: FastsimForm,
    /// How a FASTSIM step's contact equations are iterated (time_domain.md §4.1).
    pub fastsim_iteration: FastsimIteration,
}

impl TimeDeck {
    /// The defaults: λ = 50 mm (556 Hz at 27.8 m/s), 5 ramp periods, h = 10 µs, 0.3 s,
    /// 5 kHz resolved, every step recorded.
    pub fn reference() -> Self {
        TimeDeck {
            ripple_wavelength_m: 0.05,
            ripple_ramp_periods: 5.0,
            step_s: 1e-5,
            duration_s: 0.3,
            resolve_hz: 5000.0,
            record_every: 1,
            passes: 1000,
            update_every: 100,
            wear_law: "frictional-work",
            wear_coefficient: 1e-12,
            section_length_m: 0.5,
            grid_spacing_m: 1e-3,
            run_in_m: 3.0,
            spectrum_every: 1,
            max_relative_update: 0.05,
            mix_speed_m_s: 20.0,
            mix_load_n: 100e3,
            mix_share: 0.0,
            friction_law: "constant",
            static_mu: 0.5,
            kinetic_mu: 0.3,
            decay_speed_m_s: 0.1,
            kick_force_n: 2000.0,
            kick_duration_s: 2e-4,
            window_s: 0.01,
            roughness_kind: "ripple",
            roughness_file: "",
            roughness_seed: 0,
            roughness_per_band: 4,
            // ψ/Δ of the reference ripple (0.327 mrad / 5 µm), time_domain.md §5.1
            roughness_rotation_per_displacement_per_m: 0.327e-3 / 5e-6,
            roughness_fade_in_m: 0.25,
            roughness_periodic: false,
            fastsim_nx: 50,
            fastsim_ny: 50,
            fastsim_form: FastsimForm::Flat,
            fastsim_iteration: FastsimIteration::Chord,
        }
    }
}

/// A `&'static str` for a deck text (`Kind::Text`): each distinct text is stored once for
/// the life of the process, so [`DeckState`] stays `Copy`.
pub fn intern(text: &str) -> &'static str {
    use std::collections::BTreeSet;
    use std::sync::{Mutex, OnceLock};
    static POOL: OnceLock<Mutex<BTreeSet<&'static str>>> = OnceLock::new();
    if text.is_empty() {
        return "";
    }
    let mut pool = POOL
        .get_or_init(|| Mutex::new(BTreeSet::new()))
        .lock()
        .unwrap_or_else(|e| e.into_inner());
    if let Some(t) = pool.get(text) {
        return t;
    }
    let t: &'static str = Box::leak(text.to_owned().into_boxed_str());
    pool.insert(t);
    t
}

impl DeckState {
    /// The reference state.
    pub fn reference() -> Self {
        let model = Model::reference();
        let (web_calibrate_cut_on, web_cut_on_hz, web_stiffness_factor) =
            match model.rail.web_calibration {
                WebCalibration::CutOnHz(f) => (true, f, 0.738),
                WebCalibration::Factor(c) => (false, 1650.0, c),
            };
        DeckState {
            model,
            soft_pad: pad_stiffness_n_per_m2(PadKind::Soft),
            hard_pad: pad_stiffness_n_per_m2(PadKind::Hard),
            web_calibrate_cut_on,
            web_cut_on_hz,
            web_stiffness_factor,
            transient: "brush",
            lag_length_over_a: 3.0 * std::f64::consts::PI / 16.0,
            wheel_model: model.wheel_model.name(),
            wheel_rigid: RigidWheelset::coach_920mm(),
            wheel_modes: ModeTable::new(),
            harmonic_cells: 20,
            time: TimeDeck::reference(),
            fe: crate::fe::FeDeck::reference(),
        }
    }

    /// Resolve the derived fields of the model (active pad, calibration, transient).
    pub fn finish(mut self) -> Model {
        let (kz, ky) = match self.model.support.pad {
            PadKind::Soft => self.soft_pad,
            PadKind::Hard => self.hard_pad,
        };
        self.model.support.pad_vertical_stiffness_n_per_m2 = kz;
        self.model.support.pad_lateral_stiffness_n_per_m2 = ky;
        self.model.rail.web_calibration = if self.web_calibrate_cut_on {
            WebCalibration::CutOnHz(self.web_cut_on_hz)
        } else {
            WebCalibration::Factor(self.web_stiffness_factor)
        };
        self.model.contact.transient = match self.transient {
            "lag" => Transient::FirstOrderLag {
                relaxation_length_over_a: self.lag_length_over_a,
            },
            "off" => Transient::Off,
            "kalker" => Transient::Kalker {
                cells_per_axis: self.harmonic_cells,
            },
            _ => Transient::Brush,
        };
        // the wheelset's rolling radius is the deck's wheel radius R1 (wheel.md §3)
        let mut rigid = self.wheel_rigid;
        rigid.rolling_radius_m = self.model.wheel.radius_m;
        self.model.wheel_model = match self.wheel_model {
            "rigid" => WheelModel::Rigid(rigid),
            "modal" => WheelModel::Modal(ModalWheel {
                rigid,
                modes: self.wheel_modes,
            }),
            _ => WheelModel::Fixed,
        };
        self.model
    }
}

/// A bound of a numeric range.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Bound {
    /// No bound.
    Open,
    /// Inclusive bound.
    Incl(f64),
    /// Exclusive bound.
    Excl(f64),
}

/// The type and allowed values of a key.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Kind {
    /// A finite real number within bounds.
    Float {
        /// Lower bound.
        min: Bound,
        /// Upper bound.
        max: Bound,
    },
    /// An integer within inclusive bounds.
    Int {
        /// Smallest allowed.
        min: i64,
        /// Largest allowed.
        max: i64,
    },
    /// One of a list of names.
    Choice(&'static [&'static str]),
    /// `true` or `false`.
    Bool,
    /// Free text (a file path, `roughness.file`), at most [`TEXT_LIMIT_CHARS`] characters.
    Text,
}

/// Longest text of a [`Kind::Text`] key (characters).
pub const TEXT_LIMIT_CHARS: usize = 4096;

impl Kind {
    /// The allowed range, in words, with the unit.
    pub fn describe(&self, unit: &str) -> String {
        let u = if unit == "-" || unit.is_empty() {
            String::new()
        } else {
            format!(" {unit}")
        };
        match *self {
            Kind::Float { min, max } => {
                let lo = match min {
                    Bound::Open => None,
                    Bound::Incl(v) => Some(format!("≥ {v}{u}")),
                    Bound::Excl(v) => Some(format!("> {v}{u}")),
                };
                let hi = match max {
                    Bound::Open => None,
                    Bound::Incl(v) => Some(format!("≤ {v}{u}")),
                    Bound::Excl(v) => Some(format!("< {v}{u}")),
                };
                match (lo, hi) {
                    (None, None) => "any finite number".into(),
                    (Some(l), None) => format!("a finite number {l}"),
                    (None, Some(h)) => format!("a finite number {h}"),
                    (Some(l), Some(h)) => format!("a finite number {l} and {h}"),
                }
            }
            Kind::Int { min, max } => format!("an integer from {min} to {max}"),
            Kind::Bool => "true or false".into(),
            Kind::Text => format!("a string of at most {TEXT_LIMIT_CHARS} characters"),
            Kind::Choice(c) => format!(
                "one of {}",
                c.iter()
                    .map(|s| format!("\"{s}\""))
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        }
    }
}

/// A deck value.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// Real number.
    Float(f64),
    /// Integer.
    Int(i64),
    /// Name.
    Str(String),
    /// Boolean.
    Bool(bool),
}

impl std::fmt::Display for Value {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Value::Float(v) => write!(f, "{}", format_float(*v)),
            Value::Int(v) => write!(f, "{v}"),
            Value::Str(s) => write!(f, "\"{}\"", s.replace('\\', "\\\\").replace('"', "\\\"")),
            Value::Bool(b) => write!(f, "{b}"),
        }
    }
}

/// A float in a form TOML reads back exactly (shortest round-trip digits).
pub fn format_float(v: f64) -> String {
    if v == 0.0 {
        return "0.0".into();
    }
    let a = v.abs();
    let s = if !(1e-3..1e6).contains(&a) {
        format!("{v:e}")
    } else {
        format!("{v}")
    };
    if s.contains('.') || s.contains('e') || s.contains("inf") || s.contains("NaN") {
        s
    } else {
        format!("{s}.0")
    }
}

/// One deck key.
pub struct Param {
    /// Full dotted key, e.g. `contact.load_n`.
    pub key: &'static str,
    /// Type and range.
    pub kind: Kind,
    /// Unit (SI), "-" for dimensionless.
    pub unit: &'static str,
    /// One-line meaning and source.
    pub doc: &'static str,
    /// Read the value from a state.
    pub get: fn(&DeckState) -> Value,
    /// Write a value (already type- and range-checked) into a state.
    pub set: fn(&mut DeckState, &Value),
}

fn f(v: &Value) -> f64 {
    match v {
        Value::Float(x) => *x,
        Value::Int(i) => *i as f64,
        Value::Str(_) | Value::Bool(_) => f64::NAN,
    }
}

/// The integer of an integer parameter's value (0 for any other value, which
/// `deck::convert` never hands an integer parameter).
fn int(v: &Value) -> i64 {
    match v {
        Value::Int(i) => *i,
        _ => 0,
    }
}

fn b(v: &Value) -> bool {
    matches!(v, Value::Bool(true))
}

fn s(v: &Value) -> &str {
    match v {
        Value::Str(s) => s.as_str(),
        _ => "",
    }
}

const POS: Kind = Kind::Float {
    min: Bound::Excl(0.0),
    max: Bound::Open,
};
const LOSS: Kind = Kind::Float {
    min: Bound::Incl(0.0),
    max: Bound::Incl(2.0),
};
const ANY: Kind = Kind::Float {
    min: Bound::Open,
    max: Bound::Open,
};
const CREEP: Kind = Kind::Float {
    min: Bound::Incl(-0.1),
    max: Bound::Incl(0.1),
};

/// An integer parameter: `deck::convert` hands it only a `Value::Int` within its kind's range
/// (every range here starts at ≥ 0), so `int`'s other arm is never taken.
macro_rules! int_param {
    ($key:literal, $kind:expr, $unit:literal, $doc:literal, |$st:ident| $field:expr) => {
        Param {
            key: $key,
            kind: $kind,
            unit: $unit,
            doc: $doc,
            get: |$st: &DeckState| Value::Int($field as i64),
            set: |$st: &mut DeckState, v: &Value| $field = int(v) as _,
        }
    };
}

macro_rules! float_param {
    ($key:literal, $kind:expr, $unit:literal, $doc:literal, |$st:ident| $field:expr) => {
        Param {
            key: $key,
            kind: $kind,
            unit: $unit,
            doc: $doc,
            get: |$st: &DeckState| Value::Float($field),
            set: |$st: &mut DeckState, v: &Value| $field = f(v),
        }
    };
}

/// The deck schema, in printing order. Sections are the first component of the key.
pub fn params() -> &'static [Param] {
    PARAMS
}

static PARAMS: &[Param] = &[
    // ---- contact
    float_param!("contact.conformity", Kind::Float { min: Bound::Excl(1.0), max: Bound::Incl(1000.0) }, "-",
        "conformity factor K = R'/(R' - rho) (README item 2); 51 reference, 20..100 in Figs 4, 7",
        |st| st.model.operating.conformity),
    float_param!("contact.load_n", Kind::Float { min: Bound::Incl(1.0), max: Bound::Incl(1e7) }, "N",
        "steady normal load P0 (Part 2 Table 2); at least 1 N (a = 0.08 mm at 1 N; below, the contact is too small for the creep and wear laws to stay finite, deck_bounds.md)", |st| st.model.operating.load_n),
    float_param!("contact.speed_m_s", Kind::Float { min: Bound::Incl(1e-3), max: Bound::Incl(200.0) }, "m/s",
        "vehicle speed V (27.8 m/s = 100 km/h); at least 1 mm/s (below, the wheel is at rest for the rolling-contact laws: the creep-velocity terms grow as 1/V and the closed loop is numerically singular, deck_bounds.md)", |st| st.model.operating.speed_m_s),
    float_param!("contact.friction", Kind::Float { min: Bound::Incl(1e-3), max: Bound::Incl(2.0) }, "-",
        "coefficient of friction mu; at least 0.001 (below, the creep forces vanish and the wear-mode ratios are 0/0, deck_bounds.md)", |st| st.model.operating.friction),
    float_param!("contact.location_rad", Kind::Float { min: Bound::Excl(-1.0), max: Bound::Excl(1.0) }, "rad",
        "contact location alpha on the rail profile, from the crown, + towards gauge; the two-point model also needs |rho sin(alpha) + offset| < 0.9 rho for both offsets (alpha < 0.949 rad at the reference, contact.md 5)", |st| st.model.operating.location_rad),
    float_param!("contact.creepage_longitudinal", CREEP, "-",
        "steady longitudinal creepage xi_x0 (> 0 braking); Part 2 gives +/-1.45e-3", |st| st.model.operating.creepage_longitudinal),
    float_param!("contact.creepage_lateral", CREEP, "-",
        "steady lateral creepage xi_y0; Part 2 gives +/-1.45e-3", |st| st.model.operating.creepage_lateral),
    float_param!("contact.hertz_compliance_factor", Kind::Float { min: Bound::Incl(0.1), max: Bound::Incl(10.0) }, "-",
        "Hertz compliance factor kappa_H: E* -> E*/kappa_H in Hertz only (1 physical, 2 = preset paper-1997); at least 0.1 (below, the Hertz patch collapses, deck_bounds.md)",
        |st| st.model.operating.hertz_compliance_factor),
    Param { key: "contact.load_term", kind: Kind::Choice(&["full", "size-only"]), unit: "-",
        doc: "high-spin load term: full (mu*P part + contact-size part) or size-only (README item 7)",
        get: |st| Value::Str(match st.model.contact.load_term { LoadTerm::Full => "full", LoadTerm::SizeOnly => "size-only" }.into()),
        set: |st, v| st.model.contact.load_term = if s(v) == "size-only" { LoadTerm::SizeOnly } else { LoadTerm::Full } },
    Param { key: "contact.linearisation", kind: Kind::Choice(&["secant", "tangent"]), unit: "-",
        doc: "low-spin linearisation about the saturated steady point (contact.md 3.4)",
        get: |st| Value::Str(match st.model.contact.linearisation { Linearisation::Secant => "secant", Linearisation::Tangent => "tangent" }.into()),
        set: |st, v| st.model.contact.linearisation = if s(v) == "tangent" { Linearisation::Tangent } else { Linearisation::Secant } },
    Param { key: "contact.transient", kind: Kind::Choice(&["brush", "lag", "off", "kalker"]), unit: "-",
        doc: "low-spin transient creep: brush-model R_A, R_B; first-order lag; or off (contact.md 3.5); kalker: Kalker's exact non-steady theory, per coefficient (exact_law.md 3; also for the exact law)",
        get: |st| Value::Str(st.transient.into()),
        set: |st, v| st.transient = match s(v) { "lag" => "lag", "off" => "off", "kalker" => "kalker", _ => "brush" } },
    float_param!("contact.lag_length_over_a", POS, "-",
        "relaxation length / a of the first-order lag (3*pi/16 matches the brush model at low frequency)", |st| st.lag_length_over_a),
    // ---- exact contact (issue 12; exact_law.md)
    Param { key: "contact.kalker", kind: Kind::Choice(&["table", "solver"]), unit: "-",
        doc: "Kalker coefficients of the low-spin and two-point laws: Kalker's table (contact.md 3.2) or the exact solver's linear limit for the patch's g, nu (exact_law.md 5)",
        get: |st| Value::Str(match st.model.contact.kalker { KalkerSource::Table => "table", KalkerSource::Solver => "solver" }.into()),
        set: |st, v| st.model.contact.kalker = if s(v) == "solver" { KalkerSource::Solver } else { KalkerSource::Table } },
    int_param!("contact.exact.cells_per_axis", Kind::Int { min: 16, max: 400 }, "-",
        "cells across each axis of the Hertz patch for the exact law's steady solve (--model exact; exact_law.md 1)", |st| st.model.contact.exact.cells_per_axis),
    float_param!("contact.exact.tolerance", Kind::Float { min: Bound::Incl(1e-14), max: Bound::Incl(1e-3) }, "-",
        "relative residual of the exact law's tangential Newton solve (exact_contact.md 5.2)", |st| st.model.contact.exact.tolerance),
    int_param!("contact.exact.kalker_cells", Kind::Int { min: 16, max: 200 }, "-",
        "cells per axis of the coarse grid of the solver's Kalker coefficients (contact.kalker = solver; the fine grid has twice as many; exact_law.md 5)", |st| st.model.contact.exact.kalker_cells),
    int_param!("contact.exact.harmonic_cells", Kind::Int { min: 16, max: 80 }, "-",
        "cells per axis of the patch for Kalker's harmonic transient factors (contact.transient = kalker); kappa_max = 0.15 x cells (exact_law.md 3.2)", |st| st.harmonic_cells),
    // ---- wheel
    float_param!("wheel.radius_m", Kind::Float { min: Bound::Incl(0.01), max: Bound::Incl(5.0) }, "m",
        "wheel rolling radius R1; at least 1 cm (below, the Hertz curvature ratio leaves the tabulated range, deck_bounds.md)", |st| st.model.wheel.radius_m),
    float_param!("wheel.conicity_rad", Kind::Float { min: Bound::Excl(-0.5), max: Bound::Excl(0.5) }, "rad",
        "nominal conicity lambda; contact angle gamma = lambda + alpha (former key wheel.conicity is an alias)", |st| st.model.wheel.conicity_rad),
    // ---- ripple
    float_param!("ripple.displacement_m", Kind::Float { min: Bound::Incl(-1e-3), max: Bound::Incl(1e-3) }, "m",
        "ripple normal displacement Delta (positive at a crest)", |st| st.model.ripple.displacement_m),
    float_param!("ripple.rotation_rad", Kind::Float { min: Bound::Incl(-0.1), max: Bound::Incl(0.1) }, "rad",
        "ripple transverse rotation psi (positive raises the gauge side)", |st| st.model.ripple.rotation_rad),
    // ---- material
    float_param!("material.youngs_modulus_pa", Kind::Float { min: Bound::Incl(1.0), max: Bound::Incl(1e13) }, "Pa",
        "Young's modulus E of wheel and rail (Table 1's 2.07 GPa is a typo for 207 GPa); at least 1 Pa (a value in GPa or MPa is warned about, not refused; near 0 the web-bending cut-on cannot be calibrated, deck_bounds.md)", |st| st.model.material.youngs_modulus_pa),
    float_param!("material.poisson_ratio", Kind::Float { min: Bound::Incl(0.0), max: Bound::Excl(0.5) }, "-",
        "Poisson's ratio nu", |st| st.model.material.poisson_ratio),
    float_param!("material.density_kg_m3", Kind::Float { min: Bound::Incl(70.0), max: Bound::Incl(800000.0) }, "kg/m^3", "steel density (bounds: Part 2's value / 100 to x 100, rounded: the range in which the track model is tested to compute, deck_bounds.md)", |st| st.model.material.density_kg_per_m3),
    // ---- rail
    float_param!("rail.profile_radius_m", Kind::Float { min: Bound::Incl(0.002), max: Bound::Incl(30.0) }, "m", "railhead profile (crown) radius rho = r (bounds: Part 2's value / 100 to x 100, rounded: the range in which the track model is tested to compute, deck_bounds.md)", |st| st.model.rail.profile_radius_m),
    float_param!("rail.mass_kg_per_m", Kind::Float { min: Bound::Incl(0.5), max: Bound::Incl(6000.0) }, "kg/m", "rail mass per metre (vertical beam area = mass/density) (bounds: Part 2's value / 100 to x 100, rounded: the range in which the track model is tested to compute, deck_bounds.md)", |st| st.model.rail.mass_kg_per_m),
    float_param!("rail.height_m", Kind::Float { min: Bound::Incl(0.001), max: Bound::Incl(20.0) }, "m", "rail height H; reference point R at the top of the head (bounds: Part 2's value / 100 to x 100, rounded: the range in which the track model is tested to compute, deck_bounds.md)", |st| st.model.rail.height_m),
    float_param!("rail.second_moment_vertical_m4", Kind::Float { min: Bound::Incl(2e-07), max: Bound::Incl(0.003) }, "m^4", "second moment of area for vertical bending I (bounds: Part 2's value / 100 to x 100, rounded: the range in which the track model is tested to compute, deck_bounds.md)", |st| st.model.rail.second_moment_vertical_m4),
    float_param!("rail.shear_coefficient_vertical", Kind::Float { min: Bound::Incl(0.01), max: Bound::Incl(1.0) }, "-",
        "Timoshenko shear coefficient kappa_z; at least 0.01 (below, the Timoshenko shear wavenumbers coalesce in rounding, deck_bounds.md)", |st| st.model.rail.shear_coefficient_vertical),
    float_param!("rail.loss_factor", LOSS, "-", "rail loss factor eta_r on E and G", |st| st.model.rail.loss_factor),
    Param { key: "rail.beam_theory", kind: Kind::Choice(&["timoshenko", "euler-bernoulli"]), unit: "-",
        doc: "vertical beam theory",
        get: |st| Value::Str(match st.model.rail.beam_theory { BeamTheory::Timoshenko => "timoshenko", BeamTheory::EulerBernoulli => "euler-bernoulli" }.into()),
        set: |st, v| st.model.rail.beam_theory = if s(v) == "euler-bernoulli" { BeamTheory::EulerBernoulli } else { BeamTheory::Timoshenko } },
    float_param!("rail.head_mass_kg_per_m", Kind::Float { min: Bound::Incl(0.2), max: Bound::Incl(3000.0) }, "kg/m", "HWF head mass per metre (area = mass/density) (bounds: Part 2's value / 100 to x 100, rounded: the range in which the track model is tested to compute, deck_bounds.md)", |st| st.model.rail.head_mass_kg_per_m),
    float_param!("rail.head_centroid_height_m", Kind::Float { min: Bound::Incl(0.001), max: Bound::Incl(20.0) }, "m", "HWF head centroid height above the foot base z_h (bounds: Part 2's value / 100 to x 100, rounded: the range in which the track model is tested to compute, deck_bounds.md)", |st| st.model.rail.head_centroid_height_m),
    float_param!("rail.head_lateral_second_moment_m4", Kind::Float { min: Bound::Incl(9e-09), max: Bound::Incl(0.0001) }, "m^4", "HWF head lateral second moment I_zh (bounds: Part 2's value / 100 to x 100, rounded: the range in which the track model is tested to compute, deck_bounds.md)", |st| st.model.rail.head_lateral_second_moment_m4),
    float_param!("rail.head_polar_second_moment_m4", Kind::Float { min: Bound::Incl(1e-08), max: Bound::Incl(0.0002) }, "m^4", "HWF head polar second moment I_ph (bounds: Part 2's value / 100 to x 100, rounded: the range in which the track model is tested to compute, deck_bounds.md)", |st| st.model.rail.head_polar_second_moment_m4),
    float_param!("rail.head_torsion_constant_m4", Kind::Float { min: Bound::Incl(1e-08), max: Bound::Incl(0.0002) }, "m^4", "HWF head torsion constant J_h (bounds: Part 2's value / 100 to x 100, rounded: the range in which the track model is tested to compute, deck_bounds.md)", |st| st.model.rail.head_torsion_constant_m4),
    float_param!("rail.foot_mass_kg_per_m", Kind::Float { min: Bound::Incl(0.2), max: Bound::Incl(3000.0) }, "kg/m", "HWF foot mass per metre (bounds: Part 2's value / 100 to x 100, rounded: the range in which the track model is tested to compute, deck_bounds.md)", |st| st.model.rail.foot_mass_kg_per_m),
    float_param!("rail.foot_centroid_height_m", Kind::Float { min: Bound::Incl(0.0001), max: Bound::Incl(2.0) }, "m", "HWF foot centroid height z_f (bounds: Part 2's value / 100 to x 100, rounded: the range in which the track model is tested to compute, deck_bounds.md)", |st| st.model.rail.foot_centroid_height_m),
    float_param!("rail.foot_lateral_second_moment_m4", Kind::Float { min: Bound::Incl(3e-08), max: Bound::Incl(0.0004) }, "m^4", "HWF foot lateral second moment I_zf (bounds: Part 2's value / 100 to x 100, rounded: the range in which the track model is tested to compute, deck_bounds.md)", |st| st.model.rail.foot_lateral_second_moment_m4),
    float_param!("rail.foot_polar_second_moment_m4", Kind::Float { min: Bound::Incl(3e-08), max: Bound::Incl(0.0004) }, "m^4", "HWF foot polar second moment I_pf (bounds: Part 2's value / 100 to x 100, rounded: the range in which the track model is tested to compute, deck_bounds.md)", |st| st.model.rail.foot_polar_second_moment_m4),
    float_param!("rail.foot_torsion_constant_m4", Kind::Float { min: Bound::Incl(3e-09), max: Bound::Incl(4e-05) }, "m^4", "HWF foot torsion constant J_f (bounds: Part 2's value / 100 to x 100, rounded: the range in which the track model is tested to compute, deck_bounds.md)", |st| st.model.rail.foot_torsion_constant_m4),
    float_param!("rail.web_thickness_m", Kind::Float { min: Bound::Incl(0.0002), max: Bound::Incl(2.0) }, "m", "HWF web thickness t_w (bounds: Part 2's value / 100 to x 100, rounded: the range in which the track model is tested to compute, deck_bounds.md)", |st| st.model.rail.web_thickness_m),
    float_param!("rail.web_bottom_height_m", Kind::Float { min: Bound::Incl(0.0002), max: Bound::Incl(3.0) }, "m", "HWF web bottom height z_wb (bounds: Part 2's value / 100 to x 100, rounded: the range in which the track model is tested to compute, deck_bounds.md)", |st| st.model.rail.web_bottom_height_m),
    float_param!("rail.web_top_height_m", Kind::Float { min: Bound::Incl(0.001), max: Bound::Incl(20.0) }, "m", "HWF web top height z_wt (bounds: Part 2's value / 100 to x 100, rounded: the range in which the track model is tested to compute, deck_bounds.md)", |st| st.model.rail.web_top_height_m),
    float_param!("rail.web_torsion_constant_m4", Kind::Float { min: Bound::Incl(1e-09), max: Bound::Incl(2e-05) }, "m^4", "HWF web torsion constant J_w (bounds: Part 2's value / 100 to x 100, rounded: the range in which the track model is tested to compute, deck_bounds.md)", |st| st.model.rail.web_torsion_constant_m4),
    float_param!("rail.section_torsion_constant_m4", Kind::Float { min: Bound::Incl(1e-08), max: Bound::Incl(0.0002) }, "m^4", "full-section torsion constant J (bounds: Part 2's value / 100 to x 100, rounded: the range in which the track model is tested to compute, deck_bounds.md)", |st| st.model.rail.section_torsion_constant_m4),
    Param { key: "rail.web_calibration", kind: Kind::Choice(&["cut-on", "factor"]), unit: "-",
        doc: "web-bending stiffness: solve c_w for web_cut_on_hz (soft pads), or use web_stiffness_factor (track.md 3.7)",
        get: |st| Value::Str(if st.web_calibrate_cut_on { "cut-on" } else { "factor" }.into()),
        set: |st, v| st.web_calibrate_cut_on = s(v) != "factor" },
    float_param!("rail.web_cut_on_hz", Kind::Float { min: Bound::Excl(200.0), max: Bound::Excl(10000.0) }, "Hz",
        "target web-bending ('second torsional') cut-on (Part 2: 1650 Hz)", |st| st.web_cut_on_hz),
    float_param!("rail.web_stiffness_factor", Kind::Float { min: Bound::Excl(0.0), max: Bound::Incl(10.0) }, "-",
        "web bending stiffness factor c_w, used when web_calibration = \"factor\"", |st| st.web_stiffness_factor),
    // ---- support
    Param { key: "support.pad", kind: Kind::Choice(&["soft", "hard"]), unit: "-",
        doc: "rail pad of Part 2 Table 1: selects [support.soft] or [support.hard]",
        get: |st| Value::Str(match st.model.support.pad { PadKind::Soft => "soft", PadKind::Hard => "hard" }.into()),
        set: |st, v| st.model.support.pad = if s(v) == "hard" { PadKind::Hard } else { PadKind::Soft } },
    float_param!("support.soft.pad_vertical_stiffness_n_per_m2", Kind::Float { min: Bound::Incl(500000.0), max: Bound::Incl(5000000000.0) }, "N/m^2", "soft pad vertical stiffness k_z1 per metre (bounds: Part 2's value / 100 to x 100, rounded: the range in which the track model is tested to compute, deck_bounds.md)", |st| st.soft_pad.0),
    float_param!("support.soft.pad_lateral_stiffness_n_per_m2", Kind::Float { min: Bound::Incl(90000.0), max: Bound::Incl(900000000.0) }, "N/m^2", "soft pad lateral stiffness k_y per metre (bounds: Part 2's value / 100 to x 100, rounded: the range in which the track model is tested to compute, deck_bounds.md)", |st| st.soft_pad.1),
    float_param!("support.hard.pad_vertical_stiffness_n_per_m2", Kind::Float { min: Bound::Incl(2000000.0), max: Bound::Incl(20000000000.0) }, "N/m^2", "hard pad vertical stiffness k_z1 per metre (bounds: Part 2's value / 100 to x 100, rounded: the range in which the track model is tested to compute, deck_bounds.md)", |st| st.hard_pad.0),
    float_param!("support.hard.pad_lateral_stiffness_n_per_m2", Kind::Float { min: Bound::Incl(100000.0), max: Bound::Incl(2000000000.0) }, "N/m^2", "hard pad lateral stiffness k_y per metre (bounds: Part 2's value / 100 to x 100, rounded: the range in which the track model is tested to compute, deck_bounds.md)", |st| st.hard_pad.1),
    float_param!("support.pad_loss_factor", LOSS, "-", "pad loss factor eta_p (all directions)", |st| st.model.support.pad_loss_factor),
    float_param!("support.pad_width_m", Kind::Float { min: Bound::Incl(0.001), max: Bound::Incl(20.0) }, "m", "effective pad width across the foot b_p (bounds: Part 2's value / 100 to x 100, rounded: the range in which the track model is tested to compute, deck_bounds.md)", |st| st.model.support.pad_width_m),
    Param { key: "support.pad_rotation_law", kind: Kind::Choice(&["uniform", "edge-springs"]), unit: "-",
        doc: "pad roll stiffness: uniform k_z1*b^2/12 or edge springs k_z1*b^2/4",
        get: |st| Value::Str(match st.model.support.pad_rotation_law { PadRotationLaw::Uniform => "uniform", PadRotationLaw::EdgeSprings => "edge-springs" }.into()),
        set: |st, v| st.model.support.pad_rotation_law = if s(v) == "edge-springs" { PadRotationLaw::EdgeSprings } else { PadRotationLaw::Uniform } },
    float_param!("support.sleeper_mass_kg_per_m", Kind::Float { min: Bound::Incl(0.0), max: Bound::Incl(8000.0) }, "kg/m", "sleeper mass per rail per metre (Table 1's 150 kg/m is per track; README item 4) (bounds: Part 2's value / 100 to x 100, rounded: the range in which the track model is tested to compute, deck_bounds.md)", |st| st.model.support.sleeper_mass_kg_per_m),
    float_param!("support.ballast_stiffness_n_per_m2", Kind::Float { min: Bound::Incl(500000.0), max: Bound::Incl(5000000000.0) }, "N/m^2", "ballast stiffness k_z2 per metre (bounds: Part 2's value / 100 to x 100, rounded: the range in which the track model is tested to compute, deck_bounds.md)", |st| st.model.support.ballast_stiffness_n_per_m2),
    float_param!("support.ballast_loss_factor", LOSS, "-", "ballast loss factor eta_b", |st| st.model.support.ballast_loss_factor),
    // ---- support: damping model (issue 13, docs/model/damping.md)
    Param { key: "support.damping", kind: Kind::Choice(&["hysteretic", "causal"]), unit: "-",
        doc: "track damping: hysteretic k(1 + i eta) (Part 2) or causal Kelvin-Voigt k(1 + i eta f/f_ref) for pads, ballast and rail (damping.md 1)",
        get: |st| Value::Str(match st.model.support.damping { Damping::Hysteretic => "hysteretic", Damping::Causal => "causal" }.into()),
        set: |st, v| st.model.support.damping = if s(v) == "causal" { Damping::Causal } else { Damping::Hysteretic } },
    float_param!("support.causal_pad_ref_hz", Kind::Float { min: Bound::Incl(1.0), max: Bound::Incl(1e6) }, "Hz",
        "frequency where the causal pad damper equals eta_p (also the stability count's); 1 Hz to 1 MHz (below, the damper eta f/f_ref is so stiff that the dispersion solve is singular at the count's 0.5 Hz, deck_bounds.md)", |st| st.model.support.causal_reference.pad_hz),
    float_param!("support.causal_ballast_ref_hz", Kind::Float { min: Bound::Incl(1.0), max: Bound::Incl(1e6) }, "Hz",
        "frequency where the causal ballast damper equals eta_b (also the stability count's); 1 Hz to 1 MHz (below, the damper eta f/f_ref is so stiff that the dispersion solve is singular at the count's 0.5 Hz, deck_bounds.md)", |st| st.model.support.causal_reference.ballast_hz),
    float_param!("support.causal_rail_ref_hz", Kind::Float { min: Bound::Incl(1.0), max: Bound::Incl(1e6) }, "Hz",
        "frequency where the causal rail damping equals eta_r (also the stability count's); 1 Hz to 1 MHz (below, the damper eta f/f_ref is so stiff that the dispersion solve is singular at the count's 0.5 Hz, deck_bounds.md)", |st| st.model.support.causal_reference.rail_hz),
    // ---- coupling
    Param { key: "coupling.form", kind: Kind::Choice(&["corrected", "track-literal"]), unit: "-",
        doc: "single-point assembly: corrected (README Corrections 1) or track.md 5.5 verbatim",
        get: |st| Value::Str(match st.model.coupling.form { CouplingForm::Corrected => "corrected", CouplingForm::TrackLiteral => "track-literal" }.into()),
        set: |st, v| st.model.coupling.form = if s(v) == "track-literal" { CouplingForm::TrackLiteral } else { CouplingForm::Corrected } },
    float_param!("coupling.force_tilt", Kind::Float { min: Bound::Incl(0.0), max: Bound::Incl(1.0) }, "-",
        "tau: 1 = contact force tilts with the normal (exact), 0 = literal '+/- r theta' moment arm", |st| st.model.coupling.force_tilt),
    // ---- two_point
    float_param!("two_point.offset_a_m", ANY, "m", "lateral offset AC of point A from C (-10 mm)", |st| st.model.two_point.offset_a_m),
    float_param!("two_point.offset_b_m", ANY, "m", "lateral offset BC of point B from C (+20 mm)", |st| st.model.two_point.offset_b_m),
    Param { key: "two_point.spin_reference", kind: Kind::Choice(&["midpoint", "contact-centre"]), unit: "-",
        doc: "where xi_x0 is referred: AB midpoint (equal and opposite offsets, README item 8) or C",
        get: |st| Value::Str(match st.model.two_point.spin_reference { SpinReference::Midpoint => "midpoint", SpinReference::ContactCentre => "contact-centre" }.into()),
        set: |st, v| st.model.two_point.spin_reference = if s(v) == "contact-centre" { SpinReference::ContactCentre } else { SpinReference::Midpoint } },
    // ---- frequency
    float_param!("frequency.start_hz", Kind::Float { min: Bound::Excl(0.0), max: Bound::Incl(crate::deck::MAX_FREQUENCY_HZ) }, "Hz", "first frequency of the default grid; at most 1e12 Hz (deck_bounds.md)", |st| st.model.frequency.start_hz),
    float_param!("frequency.stop_hz", Kind::Float { min: Bound::Excl(0.0), max: Bound::Incl(crate::deck::MAX_FREQUENCY_HZ) }, "Hz", "last frequency of the default grid; at most 1e12 Hz (deck_bounds.md)", |st| st.model.frequency.stop_hz),
    int_param!("frequency.points", Kind::Int { min: 2, max: 10_000_000 }, "-",
        "number of frequencies (>= 2, as for --freq START:STOP:N; one frequency: creep --freq-hz)", |st| st.model.frequency.points),
    Param { key: "frequency.spacing", kind: Kind::Choice(&["log", "linear"]), unit: "-",
        doc: "grid spacing",
        get: |st| Value::Str(match st.model.frequency.spacing { Spacing::Log => "log", Spacing::Linear => "linear" }.into()),
        set: |st, v| st.model.frequency.spacing = if s(v) == "linear" { Spacing::Linear } else { Spacing::Log } },
    // ---- issue 11: discrete supports, the moving load and the wheel (their own section of
    // the schema; sections print by table, so these keys join [support] and [wheel])
    Param { key: "support.layout", kind: Kind::Choice(&["continuous", "discrete"]), unit: "-",
        doc: "rail support: continuous layer (Part 2) or discrete supports at spacing_m, each the per-metre values x spacing (discrete_support.md)",
        get: |st| Value::Str(match st.model.layout.support { SupportLayout::Continuous => "continuous", SupportLayout::Discrete => "discrete" }.into()),
        set: |st, v| st.model.layout.support = if s(v) == "discrete" { SupportLayout::Discrete } else { SupportLayout::Continuous } },
    float_param!("support.spacing_m", Kind::Float { min: Bound::Incl(0.01), max: Bound::Incl(2.0) }, "m",
        "support (sleeper) spacing L of the discrete layout; also the span of the reported pinned-pinned frequencies (discrete_support.md 1, 8; below 0.01 m the Floquet roots lose more than two digits, 9.4)",
        |st| st.model.layout.spacing_m),
    float_param!("support.position_m", Kind::Float { min: Bound::Incl(0.0), max: Bound::Incl(2.0) }, "m",
        "where the wheel stands in the bay, from a support (0 above a support, spacing/2 mid-span, spacing = the next support); discrete layout, <= support.spacing_m (discrete_support.md 1)",
        |st| st.model.layout.position_m),
    Param { key: "support.moving_load", kind: Kind::Bool, unit: "-",
        doc: "rail receptance of a harmonic load moving at contact.speed_m_s (convected Green's function; continuous layout only; moving_load.md)",
        get: |st| Value::Bool(st.model.layout.moving_load),
        set: |st, v| st.model.layout.moving_load = b(v) },
    Param { key: "wheel.model", kind: Kind::Choice(&["fixed", "rigid", "modal"]), unit: "-",
        doc: "wheel dynamics at the contact: fixed (Part 2), rigid wheelset loaded at one wheel, or rigid plus the [[wheel.mode]] table (wheel.md)",
        get: |st| Value::Str(st.wheel_model.into()),
        set: |st, v| st.wheel_model = match s(v) { "rigid" => "rigid", "modal" => "modal", _ => "fixed" } },
    float_param!("wheel.unsprung_mass_kg", Kind::Float { min: Bound::Incl(1.0), max: Bound::Incl(1e5) }, "kg",
        "unsprung mass per wheel m_u; the wheelset bounces with 2 m_u (920 mm coach wheelset: 1813 kg / 2, Iwnicki 1998, VSD 30, Manchester benchmarks; wheel.md 3); bounds 1 kg to 100 t (deck_bounds.md)",
        |st| st.wheel_rigid.unsprung_mass_kg),
    float_param!("wheel.primary_stiffness_n_per_m", Kind::Float { min: Bound::Incl(0.0), max: Bound::Incl(1e10) }, "N/m",
        "primary vertical stiffness per axlebox k_p (Iwnicki 1998: 1.2 MN/m); at most 1e10 N/m, far above the Hertz spring (deck_bounds.md)", |st| st.wheel_rigid.primary_stiffness_n_per_m),
    float_param!("wheel.primary_damping_n_s_per_m", Kind::Float { min: Bound::Incl(0.0), max: Bound::Incl(1e8) }, "N s/m",
        "primary vertical viscous damping per axlebox c_p (Iwnicki 1998: 4 kN s/m); at most 1e8 N s/m (deck_bounds.md)", |st| st.wheel_rigid.primary_damping_n_s_per_m),
    float_param!("wheel.lateral_mass_kg", Kind::Float { min: Bound::Incl(1.0), max: Bound::Incl(1e5) }, "kg",
        "wheelset lateral mass M_y (Iwnicki 1998: 1813 kg); bounds 1 kg to 100 t (deck_bounds.md)", |st| st.wheel_rigid.lateral_mass_kg),
    float_param!("wheel.roll_inertia_kg_m2", Kind::Float { min: Bound::Incl(1.0), max: Bound::Incl(1e5) }, "kg m^2",
        "wheelset roll inertia I_x about its axle-centre longitudinal axis (1120 kg m^2, Iwnicki 1998 as recalled, not checked; wheel.md 3); bounds 1 to 1e5 kg m^2 (deck_bounds.md)", |st| st.wheel_rigid.roll_inertia_kg_m2),
    float_param!("wheel.contact_offset_m", Kind::Float { min: Bound::Excl(0.0), max: Bound::Incl(5.0) }, "m",
        "lateral offset b0 of the contact from the wheelset centre (0.75 m: half the 1.5 m running-circle spacing of standard gauge, as recalled; wheel.md 3)", |st| st.wheel_rigid.contact_offset_m),
    // ---- time domain (issue 13, docs/model/time_domain.md): `wheelrail simulate`
    float_param!("ripple.wavelength_m", Kind::Float { min: Bound::Excl(0.0), max: Bound::Incl(10.0) }, "m",
        "ripple wavelength lambda of the time-domain commands (frequency V/lambda; at least 2 pi a, time_domain.md 5)", |st| st.time.ripple_wavelength_m),
    float_param!("ripple.ramp_periods", Kind::Float { min: Bound::Incl(0.0), max: Bound::Incl(1000.0) }, "-",
        "raised-cosine fade-in of the ripple in the time domain, in periods (time_domain.md 5)", |st| st.time.ripple_ramp_periods),
    float_param!("simulate.step_s", Kind::Float { min: Bound::Excl(0.0), max: Bound::Incl(1e-3) }, "s",
        "largest time step; a ripple period is divided into whole steps (time_domain.md 4.2, 6)", |st| st.time.step_s),
    float_param!("simulate.duration_s", Kind::Float { min: Bound::Excl(0.0), max: Bound::Incl(100.0) }, "s",
        "simulated time (--duration-s overrides)", |st| st.time.duration_s),
    float_param!("simulate.resolve_hz", Kind::Float { min: Bound::Excl(0.0), max: Bound::Incl(1e6) }, "Hz",
        "highest frequency the step resolves: step_s <= 1/(20 f) (time_domain.md 4.2)", |st| st.time.resolve_hz),
    int_param!("simulate.record_every", Kind::Int { min: 1, max: 1_000_000_000 }, "-",
        "write every n-th step to the history CSV", |st| st.time.record_every),
    int_param!("simulate.fastsim_nx", Kind::Int { min: 2, max: 400 }, "-",
        "FASTSIM (--model fastsim): elements along x on the centre strip at the static load; the largest element length is 2 a0 / nx (time_domain.md 3.5 c); cost ~ nx ny", |st| st.time.fastsim_nx),
    int_param!("simulate.fastsim_ny", Kind::Int { min: 2, max: 400 }, "-",
        "FASTSIM (--model fastsim): strips across y (time_domain.md 3.5 c)", |st| st.time.fastsim_ny),
    Param { key: "simulate.fastsim_form", kind: Kind::Choice(FASTSIM_FORM_NAMES), unit: "-",
        doc: "FASTSIM: how a step is computed (time_domain.md 3.5 f-i): flat (default), fused, strips (strips in parallel), buffered, substeps (the reference) give the same numbers to rounding and differ in speed; merged merges a step's sub-steps into one shift, an approximation (3.5 h); fused with simulate.fastsim_iteration = linearised is the fast single evaluation (4.1)",
        get: |st| Value::Str(st.time.fastsim_form.name().into()),
        set: |st, v| st.time.fastsim_form = FastsimForm::from_name(s(v)).unwrap_or_default() },
    Param { key: "simulate.fastsim_iteration", kind: Kind::Choice(FASTSIM_ITERATION_NAMES), unit: "-",
        doc: "FASTSIM: the contact equations of a step (time_domain.md 4.1 Single evaluation): chord iteration to the tolerance (default, ~2.5 law evaluations per step), linearised (one evaluation, the law linearised at the predictor; with fastsim_form flat or fused the state is shifted to the solution, 3.5 i: P, Q within ~4e-6 P0 of the reference), corrected (linearised, then one evaluation at the solution)",
        get: |st| Value::Str(st.time.fastsim_iteration.name().into()),
        set: |st, v| st.time.fastsim_iteration = FastsimIteration::from_name(s(v)).unwrap_or_default() },
    // ---- corrugation over many passes (issue 13, time_domain.md 8, 10.2): `wheelrail corrugate`
    int_param!("corrugate.passes", Kind::Int { min: 1, max: 1_000_000_000 }, "-",
        "total wheel passes", |st| st.time.passes),
    int_param!("corrugate.update_every", Kind::Int { min: 1, max: 1_000_000_000 }, "-",
        "passes per wear update (the wear of one pass per class times this, time_domain.md 8.4)", |st| st.time.update_every),
    Param { key: "corrugate.wear_law", kind: Kind::Choice(&["frictional-work", "archard"]), unit: "-",
        doc: "wear law: depth = k W/V q (frictional work, k in m^3/J) or (k/H) W/(mu V) q (Archard, k/H in m^2/N) (time_domain.md 8.1)",
        get: |st| Value::Str(st.time.wear_law.into()),
        set: |st, v| st.time.wear_law = if s(v) == "archard" { "archard" } else { "frictional-work" } },
    float_param!("corrugate.wear_coefficient", Kind::Float { min: Bound::Excl(0.0), max: Bound::Incl(1e-3) }, "m^3/J or m^2/N",
        "wear coefficient of the wear law", |st| st.time.wear_coefficient),
    float_param!("corrugate.section_length_m", Kind::Float { min: Bound::Excl(0.0), max: Bound::Incl(100.0) }, "m",
        "length of the periodic test section (a whole number of ripple wavelengths)", |st| st.time.section_length_m),
    float_param!("corrugate.grid_spacing_m", Kind::Float { min: Bound::Excl(0.0), max: Bound::Incl(1.0) }, "m",
        "grid spacing of the roughness state (at most section / 8)", |st| st.time.grid_spacing_m),
    float_param!("corrugate.run_in_m", Kind::Float { min: Bound::Incl(0.0), max: Bound::Incl(1000.0) }, "m",
        "run-in before the section over the same periodic roughness (time_domain.md 8.4)", |st| st.time.run_in_m),
    int_param!("corrugate.spectrum_every", Kind::Int { min: 1, max: 1_000_000_000 }, "-",
        "record a third-octave spectrum every this many updates", |st| st.time.spectrum_every),
    float_param!("corrugate.max_relative_update", Kind::Float { min: Bound::Excl(0.0), max: Bound::Incl(1.0) }, "-",
        "largest update M max|dDelta| / rms(Delta) (time_domain.md 8.4)", |st| st.time.max_relative_update),
    float_param!("corrugate.mix_speed_m_s", Kind::Float { min: Bound::Excl(0.0), max: Bound::Incl(150.0) }, "m/s",
        "speed of the second traffic class (the first: operating speed and load)", |st| st.time.mix_speed_m_s),
    float_param!("corrugate.mix_load_n", Kind::Float { min: Bound::Excl(0.0), max: Bound::Incl(1e6) }, "N",
        "wheel load of the second traffic class", |st| st.time.mix_load_n),
    float_param!("corrugate.mix_share", Kind::Float { min: Bound::Incl(0.0), max: Bound::Excl(1.0) }, "-",
        "share of the passes taken by the second class (0: one class)", |st| st.time.mix_share),
    // ---- friction in time and roll-slip (issue 13, time_domain.md 3.5 d, 7)
    Param { key: "simulate.friction_law", kind: Kind::Choice(&["constant", "falling"]), unit: "-",
        doc: "friction in the time domain: constant (contact.friction) or falling mu_k + (mu_s - mu_k) exp(-v/v0) with sliding speed v (time_domain.md 3.5 d)",
        get: |st| Value::Str(st.time.friction_law.into()),
        set: |st, v| st.time.friction_law = if s(v) == "falling" { "falling" } else { "constant" } },
    float_param!("simulate.static_mu", Kind::Float { min: Bound::Excl(0.0), max: Bound::Incl(10.0) }, "-",
        "static friction mu_s of the falling law", |st| st.time.static_mu),
    float_param!("simulate.kinetic_mu", Kind::Float { min: Bound::Excl(0.0), max: Bound::Incl(10.0) }, "-",
        "kinetic friction mu_k of the falling law", |st| st.time.kinetic_mu),
    float_param!("simulate.decay_speed_m_s", Kind::Float { min: Bound::Excl(0.0), max: Bound::Incl(100.0) }, "m/s",
        "decay speed v0 of the falling law", |st| st.time.decay_speed_m_s),
    float_param!("simulate.kick_force_n", Kind::Float { min: Bound::Excl(0.0), max: Bound::Incl(1e6) }, "N",
        "roll-slip: lateral force pulse on the rail at t = 0 (time_domain.md 7)", |st| st.time.kick_force_n),
    float_param!("simulate.kick_duration_s", Kind::Float { min: Bound::Excl(0.0), max: Bound::Incl(1.0) }, "s",
        "roll-slip: duration of the pulse", |st| st.time.kick_duration_s),
    float_param!("simulate.window_s", Kind::Float { min: Bound::Excl(0.0), max: Bound::Incl(10.0) }, "s",
        "roll-slip: window of the rms envelope of Qy - Qy0 (at most a quarter of the duration)", |st| st.time.window_s),
    // ---- roughness input (issue 13, time_domain.md 5.1): `simulate`, `corrugate`
    Param { key: "roughness.kind", kind: Kind::Choice(&["ripple", "profile", "spectrum"]), unit: "-",
        doc: "roughness of the time-domain commands: the [ripple] sinusoid, a profile CSV (x_m,displacement_m,rotation_rad) or a third-octave spectrum CSV (wavelength_m,level_db_re_1um) in roughness.file (time_domain.md 5.1)",
        get: |st| Value::Str(st.time.roughness_kind.into()),
        set: |st, v| st.time.roughness_kind = match s(v) { "profile" => "profile", "spectrum" => "spectrum", _ => "ripple" } },
    Param { key: "roughness.file", kind: Kind::Text, unit: "-",
        doc: "profile or spectrum CSV, relative to the deck file (to the working directory from --set)",
        get: |st| Value::Str(st.time.roughness_file.into()),
        set: |st, v| st.time.roughness_file = intern(s(v)) },
    int_param!("roughness.seed", Kind::Int { min: 0, max: i64::MAX }, "-",
        "seed of the spectrum's random phases (SplitMix64; the same seed gives the same profile)", |st| st.time.roughness_seed),
    int_param!("roughness.per_band", Kind::Int { min: 1, max: 64 }, "-",
        "sinusoids per third-octave band of a spectrum (log-spaced inside the band)", |st| st.time.roughness_per_band),
    float_param!("roughness.rotation_per_displacement_per_m", Kind::Float { min: Bound::Incl(-1e4), max: Bound::Incl(1e4) }, "rad/m",
        "psi/Delta of a spectrum roughness (default that of the reference ripple)", |st| st.time.roughness_rotation_per_displacement_per_m),
    float_param!("roughness.fade_in_m", Kind::Float { min: Bound::Incl(0.0), max: Bound::Incl(1000.0) }, "m",
        "raised-cosine fade-in of a profile or spectrum from the start of the run", |st| st.time.roughness_fade_in_m),
    Param { key: "roughness.periodic", kind: Kind::Bool, unit: "-",
        doc: "corrugate with a spectrum: snap each sinusoid's wavenumber to the nearest 2 pi m / corrugate.section_length_m (m >= 1; sinusoids on one m merged with their summed power), so the periodic section has no wrap jump and no leakage into other bands; false: the sinusoids as generated (time_domain.md 5.1)",
        get: |st| Value::Bool(st.time.roughness_periodic),
        set: |st, v| st.time.roughness_periodic = b(v) },
    // ---- section finite elements (issue 14; section_fe.md 9)
    Param { key: "rail.model", kind: Kind::Choice(&["hwf", "wfe"]), unit: "-",
        doc: "rail model at the railhead: hwf (Timoshenko beam + head-web-foot lateral model, track.md; Part 2) or wfe (waveguide FE of the BS113A section on the deck's support, section_fe.md 9.1; continuous support, stationary load, hysteretic damping)",
        get: |st| Value::Str(st.fe.rail_model.into()),
        set: |st, v| st.fe.rail_model = if s(v) == "wfe" { "wfe" } else { "hwf" } },
    float_param!("rail.wfe_element_size_m", Kind::Float { min: Bound::Incl(0.002), max: Bound::Incl(0.05) }, "m",
        "rail.model = wfe: nominal size h of the 9-node elements of the section mesh (13 mm: 1137 DOF, web-bending cut-on 0.5 % above the converged 1742 Hz; at most a quarter of the shortest wavelength at rail.wfe_max_frequency_hz, section_fe.md 2.3)", |st| st.fe.rail_h_m),
    float_param!("rail.wfe_max_frequency_hz", Kind::Float { min: Bound::Incl(100.0), max: Bound::Incl(20000.0) }, "Hz",
        "rail.model = wfe: highest frequency the rail FE is used at; the mesh rule is checked at it and higher frequencies are refused", |st| st.fe.rail_max_freq_hz),
    float_param!("rail.wfe_head_width_m", Kind::Float { min: Bound::Incl(0.02), max: Bound::Incl(0.2) }, "m",
        "rail.model = wfe: head width of the section (BS113A 69.85 mm); height, web thickness and foot width are rail.height_m, rail.web_thickness_m, support.pad_width_m (section_fe.md 9.1)", |st| st.fe.rail_head_width_m),
    float_param!("rail.wfe_patch_half_length_m", Kind::Float { min: Bound::Incl(0.0005), max: Bound::Incl(0.05) }, "m",
        "rail.model = wfe: half-length a_x of the load patch along the rail (about the Hertz semi-axis a; moves Re H33 above 1 kHz, section_fe.md 4.2, 9.4)", |st| st.fe.rail_patch_half_length_m),
    float_param!("rail.wfe_patch_half_width_m", Kind::Float { min: Bound::Incl(0.001), max: Bound::Incl(0.03) }, "m",
        "rail.model = wfe: half-width of the load patch across the head (section_fe.md 4.2)", |st| st.fe.rail_patch_half_width_m),
    Param { key: "rail.wfe_local_compliance", kind: Kind::Choice(&["subtract", "keep"]), unit: "-",
        doc: "rail.model = wfe: subtract (default) or keep in H33 the half-space compliance of the load patch, which the Hertz spring already holds (review D3, section_fe.md 9.4)",
        get: |st| Value::Str(st.fe.rail_local_compliance.into()),
        set: |st, v| st.fe.rail_local_compliance = if s(v) == "keep" { "keep" } else { "subtract" } },
    Param { key: "wheel.modes", kind: Kind::Choice(&["table", "fe"]), unit: "-",
        doc: "modes of wheel.model = modal: table (the deck's [[wheel.mode]]) or fe (the axisymmetric FE of the 920 mm wheel: its modes n <= wheel.fe_max_order below wheel.fe_max_frequency_hz at the tread, plus their static residual; section_fe.md 9.2)",
        get: |st| Value::Str(st.fe.wheel_modes.into()),
        set: |st, v| st.fe.wheel_modes = if s(v) == "fe" { "fe" } else { "table" } },
    float_param!("wheel.fe_element_size_m", Kind::Float { min: Bound::Incl(0.005), max: Bound::Incl(0.06) }, "m",
        "wheel.modes = fe: element size of the wheel mesh (30 mm: frequencies within 1.2 % above a 7.5 mm mesh, section_fe.md 7)", |st| st.fe.wheel_h_m),
    int_param!("wheel.fe_max_order", Kind::Int { min: 0, max: 20 }, "-",
        "wheel.modes = fe: highest circumferential order n (nodal diameters) of the wheel modes", |st| st.fe.wheel_n_max),
    float_param!("wheel.fe_max_frequency_hz", Kind::Float { min: Bound::Incl(100.0), max: Bound::Incl(20000.0) }, "Hz",
        "wheel.modes = fe: highest natural frequency kept as a mode; the modes above are the static residual (section_fe.md 5.3)", |st| st.fe.wheel_max_freq_hz),
    float_param!("wheel.fe_loss_factor", Kind::Float { min: Bound::Incl(0.0), max: Bound::Incl(0.5) }, "-",
        "wheel.modes = fe: modal loss factor eta_w of the wheel (damping ratio eta_w/2 in the mode table)", |st| st.fe.wheel_loss_factor),
];

/// The array of tables of wheel modes (`[[wheel.mode]]`; `docs/model/wheel.md` §4): one row
/// per mode, its fields in [`MODE_FIELDS`]. Row keys are `wheel.mode[n].<field>` (0-based).
pub const MODE_TABLE: &str = "wheel.mode";

/// One field of a `[[wheel.mode]]` row: its name, type, unit and meaning, and the mapping
/// to the mode.
pub struct ModeField {
    /// Field name, e.g. `damping_ratio`.
    pub name: &'static str,
    /// Type and range (checked on each row; the relations between rows and the residue
    /// matrix's semidefiniteness are checked by [`wheelrail::wheel::WheelModel::validate`]).
    pub kind: Kind,
    /// Unit (SI).
    pub unit: &'static str,
    /// One-line meaning.
    pub doc: &'static str,
    /// Read the value from a mode.
    pub get: fn(&WheelMode) -> Value,
    /// Write a value (already type- and range-checked) into a mode.
    pub set: fn(&mut WheelMode, &Value),
}

macro_rules! mode_float {
    ($name:literal, $kind:expr, $unit:literal, $doc:literal, $field:ident) => {
        ModeField {
            name: $name,
            kind: $kind,
            unit: $unit,
            doc: $doc,
            get: |m: &WheelMode| Value::Float(m.$field),
            set: |m: &mut WheelMode, v: &Value| m.$field = f(v),
        }
    };
}

/// The fields of a `[[wheel.mode]]` row, in the order of
/// [`wheelrail::wheel::MODE_FIELDS`] (the axes are the wheel's: axial along the axle, radial
/// perpendicular to it at the tread; `docs/model/wheel.md` §1.1).
pub static MODE_FIELDS: &[ModeField] = &[
    mode_float!("frequency_hz", POS, "Hz", "natural frequency f_n (rows strictly increasing)", frequency_hz),
    mode_float!("damping_ratio", Kind::Float { min: Bound::Incl(0.0), max: Bound::Excl(1.0) }, "-",
        "viscous damping ratio zeta_n", damping_ratio),
    ModeField { name: "nodal_diameters", kind: Kind::Int { min: 0, max: 20 }, unit: "-",
        doc: "nodal diameters n (0 axisymmetric); a rolling wheel splits the pair into f_n +/- n V/(2 pi R1) (wheel.md 4.2)",
        get: |m| Value::Int(i64::from(m.nodal_diameters)),
        set: |m, v| m.nodal_diameters = match v { Value::Int(i) => u32::try_from(*i).unwrap_or(0), _ => 0 } },
    mode_float!("axial_per_kg", ANY, "1/kg", "modal constant a_aa (axial per axial force)", axial_per_kg),
    mode_float!("radial_per_kg", ANY, "1/kg", "modal constant a_rr (radial per radial force)", radial_per_kg),
    mode_float!("roll_per_kg_m2", ANY, "1/(kg m^2)", "modal constant a_tt (roll per roll moment)", roll_per_kg_m2),
    mode_float!("axial_radial_per_kg", ANY, "1/kg", "modal constant a_ar", axial_radial_per_kg),
    mode_float!("axial_roll_per_kg_m", ANY, "1/(kg m)", "modal constant a_at", axial_roll_per_kg_m),
    mode_float!("radial_roll_per_kg_m", ANY, "1/(kg m)", "modal constant a_rt", radial_roll_per_kg_m),
];

/// The field of a mode row called `name`.
pub fn mode_field(name: &str) -> Option<&'static ModeField> {
    MODE_FIELDS.iter().find(|m| m.name == name)
}

/// Former names of keys, accepted wherever a key is (decks, `--set`, `--vary`, Python):
/// (alias, key). Shipped names are a public contract; a key that gains its unit in its
/// name keeps its old name here (issue 10).
pub const ALIASES: &[(&str, &str)] = &[("wheel.conicity", "wheel.conicity_rad")];

/// The key an alias stands for, or `key` itself.
pub fn canonical(key: &str) -> &str {
    ALIASES
        .iter()
        .find(|(a, _)| *a == key)
        .map_or(key, |(_, k)| k)
}

/// Look a key (or an alias of one) up.
pub fn find(key: &str) -> Option<&'static Param> {
    let key = canonical(key);
    PARAMS.iter().find(|p| p.key == key)
}

/// Sections (first key component) in order of first appearance.
pub fn sections() -> Vec<&'static str> {
    let mut out: Vec<&'static str> = Vec::new();
    for p in PARAMS.iter() {
        let sec = section_of(p.key);
        if !out.contains(&sec) {
            out.push(sec);
        }
    }
    out
}

/// The table path of a key (everything before the last dot).
pub fn section_of(key: &'static str) -> &'static str {
    match key.rfind('.') {
        Some(i) => &key[..i],
        None => "",
    }
}

/// The last component of a key.
pub fn leaf_of(key: &'static str) -> &'static str {
    match key.rfind('.') {
        Some(i) => &key[i + 1..],
        None => key,
    }
}
