//! The deck schema: every key, its type, unit, allowed range and one-line meaning, and
//! the single mapping between the key and the field of the validated model.
//!
//! Defaults are not typed here: they are read from [`wheelrail::Model::reference`]
//! through each entry's getter, so the reference state lives in one place.

use wheelrail::params::*;
use wheelrail::wheel::{ModalWheel, RigidWheelset};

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
}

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
            Value::Str(s) => write!(f, "\"{s}\""),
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
const NONNEG: Kind = Kind::Float {
    min: Bound::Incl(0.0),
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
    float_param!("contact.load_n", Kind::Float { min: Bound::Excl(0.0), max: Bound::Incl(1e7) }, "N",
        "steady normal load P0 (Part 2 Table 2)", |st| st.model.operating.load_n),
    float_param!("contact.speed_m_s", Kind::Float { min: Bound::Excl(0.0), max: Bound::Incl(200.0) }, "m/s",
        "vehicle speed V (27.8 m/s = 100 km/h)", |st| st.model.operating.speed_m_s),
    float_param!("contact.friction", Kind::Float { min: Bound::Excl(0.0), max: Bound::Incl(2.0) }, "-",
        "coefficient of friction mu", |st| st.model.operating.friction),
    float_param!("contact.location_rad", Kind::Float { min: Bound::Excl(-1.0), max: Bound::Excl(1.0) }, "rad",
        "contact location alpha on the rail profile, from the crown, + towards gauge; the two-point model also needs |rho sin(alpha) + offset| < 0.9 rho for both offsets (alpha < 0.949 rad at the reference, contact.md 5)", |st| st.model.operating.location_rad),
    float_param!("contact.creepage_longitudinal", CREEP, "-",
        "steady longitudinal creepage xi_x0 (> 0 braking); Part 2 gives +/-1.45e-3", |st| st.model.operating.creepage_longitudinal),
    float_param!("contact.creepage_lateral", CREEP, "-",
        "steady lateral creepage xi_y0; Part 2 gives +/-1.45e-3", |st| st.model.operating.creepage_lateral),
    float_param!("contact.hertz_compliance_factor", Kind::Float { min: Bound::Excl(0.0), max: Bound::Incl(10.0) }, "-",
        "Hertz compliance factor kappa_H: E* -> E*/kappa_H in Hertz only (1 physical, 2 = preset paper-1997)",
        |st| st.model.operating.hertz_compliance_factor),
    Param { key: "contact.load_term", kind: Kind::Choice(&["full", "size-only"]), unit: "-",
        doc: "high-spin load term: full (mu*P part + contact-size part) or size-only (README item 7)",
        get: |st| Value::Str(match st.model.contact.load_term { LoadTerm::Full => "full", LoadTerm::SizeOnly => "size-only" }.into()),
        set: |st, v| st.model.contact.load_term = if s(v) == "size-only" { LoadTerm::SizeOnly } else { LoadTerm::Full } },
    Param { key: "contact.linearisation", kind: Kind::Choice(&["secant", "tangent"]), unit: "-",
        doc: "low-spin linearisation about the saturated steady point (contact.md 3.4)",
        get: |st| Value::Str(match st.model.contact.linearisation { Linearisation::Secant => "secant", Linearisation::Tangent => "tangent" }.into()),
        set: |st, v| st.model.contact.linearisation = if s(v) == "tangent" { Linearisation::Tangent } else { Linearisation::Secant } },
    Param { key: "contact.transient", kind: Kind::Choice(&["brush", "lag", "off"]), unit: "-",
        doc: "low-spin transient creep: brush-model R_A, R_B; first-order lag; or off (contact.md 3.5)",
        get: |st| Value::Str(st.transient.into()),
        set: |st, v| st.transient = match s(v) { "lag" => "lag", "off" => "off", _ => "brush" } },
    float_param!("contact.lag_length_over_a", POS, "-",
        "relaxation length / a of the first-order lag (3*pi/16 matches the brush model at low frequency)", |st| st.lag_length_over_a),
    // ---- wheel
    float_param!("wheel.radius_m", Kind::Float { min: Bound::Excl(0.0), max: Bound::Incl(5.0) }, "m",
        "wheel rolling radius R1", |st| st.model.wheel.radius_m),
    float_param!("wheel.conicity_rad", Kind::Float { min: Bound::Excl(-0.5), max: Bound::Excl(0.5) }, "rad",
        "nominal conicity lambda; contact angle gamma = lambda + alpha (former key wheel.conicity is an alias)", |st| st.model.wheel.conicity_rad),
    // ---- ripple
    float_param!("ripple.displacement_m", Kind::Float { min: Bound::Incl(-1e-3), max: Bound::Incl(1e-3) }, "m",
        "ripple normal displacement Delta (positive at a crest)", |st| st.model.ripple.displacement_m),
    float_param!("ripple.rotation_rad", Kind::Float { min: Bound::Incl(-0.1), max: Bound::Incl(0.1) }, "rad",
        "ripple transverse rotation psi (positive raises the gauge side)", |st| st.model.ripple.rotation_rad),
    // ---- material
    float_param!("material.youngs_modulus_pa", Kind::Float { min: Bound::Excl(0.0), max: Bound::Incl(1e13) }, "Pa",
        "Young's modulus E of wheel and rail (Table 1's 2.07 GPa is a typo for 207 GPa)", |st| st.model.material.youngs_modulus_pa),
    float_param!("material.poisson_ratio", Kind::Float { min: Bound::Incl(0.0), max: Bound::Excl(0.5) }, "-",
        "Poisson's ratio nu", |st| st.model.material.poisson_ratio),
    float_param!("material.density_kg_m3", POS, "kg/m^3", "steel density", |st| st.model.material.density_kg_per_m3),
    // ---- rail
    float_param!("rail.profile_radius_m", POS, "m", "railhead profile (crown) radius rho = r", |st| st.model.rail.profile_radius_m),
    float_param!("rail.mass_kg_per_m", POS, "kg/m", "rail mass per metre (vertical beam area = mass/density)", |st| st.model.rail.mass_kg_per_m),
    float_param!("rail.height_m", POS, "m", "rail height H; reference point R at the top of the head", |st| st.model.rail.height_m),
    float_param!("rail.second_moment_vertical_m4", POS, "m^4", "second moment of area for vertical bending I", |st| st.model.rail.second_moment_vertical_m4),
    float_param!("rail.shear_coefficient_vertical", Kind::Float { min: Bound::Excl(0.0), max: Bound::Incl(1.0) }, "-",
        "Timoshenko shear coefficient kappa_z", |st| st.model.rail.shear_coefficient_vertical),
    float_param!("rail.loss_factor", LOSS, "-", "rail loss factor eta_r on E and G", |st| st.model.rail.loss_factor),
    Param { key: "rail.beam_theory", kind: Kind::Choice(&["timoshenko", "euler-bernoulli"]), unit: "-",
        doc: "vertical beam theory",
        get: |st| Value::Str(match st.model.rail.beam_theory { BeamTheory::Timoshenko => "timoshenko", BeamTheory::EulerBernoulli => "euler-bernoulli" }.into()),
        set: |st, v| st.model.rail.beam_theory = if s(v) == "euler-bernoulli" { BeamTheory::EulerBernoulli } else { BeamTheory::Timoshenko } },
    float_param!("rail.head_mass_kg_per_m", POS, "kg/m", "HWF head mass per metre (area = mass/density)", |st| st.model.rail.head_mass_kg_per_m),
    float_param!("rail.head_centroid_height_m", POS, "m", "HWF head centroid height above the foot base z_h", |st| st.model.rail.head_centroid_height_m),
    float_param!("rail.head_lateral_second_moment_m4", POS, "m^4", "HWF head lateral second moment I_zh", |st| st.model.rail.head_lateral_second_moment_m4),
    float_param!("rail.head_polar_second_moment_m4", POS, "m^4", "HWF head polar second moment I_ph", |st| st.model.rail.head_polar_second_moment_m4),
    float_param!("rail.head_torsion_constant_m4", POS, "m^4", "HWF head torsion constant J_h", |st| st.model.rail.head_torsion_constant_m4),
    float_param!("rail.foot_mass_kg_per_m", POS, "kg/m", "HWF foot mass per metre", |st| st.model.rail.foot_mass_kg_per_m),
    float_param!("rail.foot_centroid_height_m", POS, "m", "HWF foot centroid height z_f", |st| st.model.rail.foot_centroid_height_m),
    float_param!("rail.foot_lateral_second_moment_m4", POS, "m^4", "HWF foot lateral second moment I_zf", |st| st.model.rail.foot_lateral_second_moment_m4),
    float_param!("rail.foot_polar_second_moment_m4", POS, "m^4", "HWF foot polar second moment I_pf", |st| st.model.rail.foot_polar_second_moment_m4),
    float_param!("rail.foot_torsion_constant_m4", POS, "m^4", "HWF foot torsion constant J_f", |st| st.model.rail.foot_torsion_constant_m4),
    float_param!("rail.web_thickness_m", POS, "m", "HWF web thickness t_w", |st| st.model.rail.web_thickness_m),
    float_param!("rail.web_bottom_height_m", POS, "m", "HWF web bottom height z_wb", |st| st.model.rail.web_bottom_height_m),
    float_param!("rail.web_top_height_m", POS, "m", "HWF web top height z_wt", |st| st.model.rail.web_top_height_m),
    float_param!("rail.web_torsion_constant_m4", POS, "m^4", "HWF web torsion constant J_w", |st| st.model.rail.web_torsion_constant_m4),
    float_param!("rail.section_torsion_constant_m4", POS, "m^4", "full-section torsion constant J", |st| st.model.rail.section_torsion_constant_m4),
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
    float_param!("support.soft.pad_vertical_stiffness_n_per_m2", POS, "N/m^2", "soft pad vertical stiffness k_z1 per metre", |st| st.soft_pad.0),
    float_param!("support.soft.pad_lateral_stiffness_n_per_m2", POS, "N/m^2", "soft pad lateral stiffness k_y per metre", |st| st.soft_pad.1),
    float_param!("support.hard.pad_vertical_stiffness_n_per_m2", POS, "N/m^2", "hard pad vertical stiffness k_z1 per metre", |st| st.hard_pad.0),
    float_param!("support.hard.pad_lateral_stiffness_n_per_m2", POS, "N/m^2", "hard pad lateral stiffness k_y per metre", |st| st.hard_pad.1),
    float_param!("support.pad_loss_factor", LOSS, "-", "pad loss factor eta_p (all directions)", |st| st.model.support.pad_loss_factor),
    float_param!("support.pad_width_m", POS, "m", "effective pad width across the foot b_p", |st| st.model.support.pad_width_m),
    Param { key: "support.pad_rotation_law", kind: Kind::Choice(&["uniform", "edge-springs"]), unit: "-",
        doc: "pad roll stiffness: uniform k_z1*b^2/12 or edge springs k_z1*b^2/4",
        get: |st| Value::Str(match st.model.support.pad_rotation_law { PadRotationLaw::Uniform => "uniform", PadRotationLaw::EdgeSprings => "edge-springs" }.into()),
        set: |st, v| st.model.support.pad_rotation_law = if s(v) == "edge-springs" { PadRotationLaw::EdgeSprings } else { PadRotationLaw::Uniform } },
    float_param!("support.sleeper_mass_kg_per_m", NONNEG, "kg/m", "sleeper mass per rail per metre (Table 1's 150 kg/m is per track; README item 4)", |st| st.model.support.sleeper_mass_kg_per_m),
    float_param!("support.ballast_stiffness_n_per_m2", POS, "N/m^2", "ballast stiffness k_z2 per metre", |st| st.model.support.ballast_stiffness_n_per_m2),
    float_param!("support.ballast_loss_factor", LOSS, "-", "ballast loss factor eta_b", |st| st.model.support.ballast_loss_factor),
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
    float_param!("frequency.start_hz", POS, "Hz", "first frequency of the default grid", |st| st.model.frequency.start_hz),
    float_param!("frequency.stop_hz", POS, "Hz", "last frequency of the default grid", |st| st.model.frequency.stop_hz),
    Param { key: "frequency.points", kind: Kind::Int { min: 2, max: 10_000_000 }, unit: "-",
        doc: "number of frequencies (>= 2, as for --freq START:STOP:N; one frequency: creep --freq-hz)",
        get: |st| Value::Int(st.model.frequency.points as i64),
        set: |st, v| st.model.frequency.points = match v { Value::Int(i) => *i as usize, _ => 2 } },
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
    float_param!("wheel.unsprung_mass_kg", POS, "kg",
        "unsprung mass per wheel m_u; the wheelset bounces with 2 m_u (920 mm coach wheelset: 1813 kg / 2, Iwnicki 1998, VSD 30, Manchester benchmarks; wheel.md 3)",
        |st| st.wheel_rigid.unsprung_mass_kg),
    float_param!("wheel.primary_stiffness_n_per_m", NONNEG, "N/m",
        "primary vertical stiffness per axlebox k_p (Iwnicki 1998: 1.2 MN/m)", |st| st.wheel_rigid.primary_stiffness_n_per_m),
    float_param!("wheel.primary_damping_n_s_per_m", NONNEG, "N s/m",
        "primary vertical viscous damping per axlebox c_p (Iwnicki 1998: 4 kN s/m)", |st| st.wheel_rigid.primary_damping_n_s_per_m),
    float_param!("wheel.lateral_mass_kg", POS, "kg",
        "wheelset lateral mass M_y (Iwnicki 1998: 1813 kg)", |st| st.wheel_rigid.lateral_mass_kg),
    float_param!("wheel.roll_inertia_kg_m2", POS, "kg m^2",
        "wheelset roll inertia I_x about its axle-centre longitudinal axis (1120 kg m^2, Iwnicki 1998 as recalled, not checked; wheel.md 3)", |st| st.wheel_rigid.roll_inertia_kg_m2),
    float_param!("wheel.contact_offset_m", Kind::Float { min: Bound::Excl(0.0), max: Bound::Incl(5.0) }, "m",
        "lateral offset b0 of the contact from the wheelset centre (0.75 m: half the 1.5 m running-circle spacing of standard gauge, as recalled; wheel.md 3)", |st| st.wheel_rigid.contact_offset_m),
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
