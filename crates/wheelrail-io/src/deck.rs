//! Input decks: raw TOML (with spans) → validated [`wheelrail::Model`], once.
//!
//! Sources are layered: the embedded reference state, then a preset, then a deck file,
//! then `--set KEY=VALUE` overrides, later ones winning. Every value is type- and
//! range-checked against [`crate::spec`]; an error names the key, the value, the allowed
//! range and where the value came from (file line and column, or the `--set` argument).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use toml::de::{DeTable, DeValue};
use wheelrail::Model;

use crate::spec::{self, DeckState, Kind, Param, Value};

mod messages;
mod modes;
pub use messages::{clip, ECHO_LIMIT_CHARS, LINE_LIMIT_CHARS};
use messages::{
    found, is_table, line_window, num, num5, show, table_example, table_keys, unknown_key,
    wrong_shape,
};

/// Where a deck value came from.
#[derive(Debug, Clone, PartialEq)]
pub enum Origin {
    /// The embedded reference state.
    Default,
    /// A named preset.
    Preset(String),
    /// A deck file, at a byte span.
    File {
        /// Path of the file.
        path: PathBuf,
        /// 1-based line.
        line: usize,
        /// 1-based column (characters).
        column: usize,
        /// The text of that line.
        line_text: String,
        /// Length of the underlined span (characters, ≥ 1).
        width: usize,
    },
    /// A `--set KEY=VALUE` argument.
    Set(String),
}

impl Origin {
    fn from_span(path: &Path, text: &str, span: std::ops::Range<usize>) -> Origin {
        let start = span.start.min(text.len());
        let end = span.end.clamp(start, text.len());
        let before = &text[..start];
        let line = before.matches('\n').count() + 1;
        let line_start = before.rfind('\n').map(|i| i + 1).unwrap_or(0);
        let line_end = text[start..]
            .find('\n')
            .map(|i| start + i)
            .unwrap_or(text.len());
        let column = text[line_start..start].chars().count() + 1;
        let width = text[start..end.min(line_end)].chars().count().max(1);
        Origin::File {
            path: path.to_path_buf(),
            line,
            column,
            line_text: text[line_start..line_end]
                .trim_end_matches('\r')
                .to_string(),
            width,
        }
    }
}

/// What class of failure a [`DeckError`] is (the exit code of [`crate::Error::exit_code`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum DeckErrorKind {
    /// Bad input: a value, key or file of the deck (exit 2). The message names the key.
    #[default]
    Input,
    /// A computation made while turning the deck into a model failed numerically (e.g. the
    /// section FE's eigen solver did not converge, a stiffness that should be positive definite
    /// is not): not bad input (exit 1, as a failed computation; docs/model/section_fe.md §9.5).
    Computation,
}

/// A deck error: what is wrong, and where.
#[derive(Debug, Clone, PartialEq)]
pub struct DeckError {
    /// Bad input (the usual case) or a failed computation of the deck's FE parts.
    pub kind: DeckErrorKind,
    /// One-line message naming the key, the value and the allowed range.
    pub message: String,
    /// Where the offending value came from.
    pub origin: Origin,
    /// Optional hint (e.g. the nearest known key).
    pub help: Option<String>,
}

impl std::fmt::Display for DeckError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}", self.message)?;
        match &self.origin {
            Origin::Default => {}
            Origin::Preset(p) => write!(f, "\n  --> preset `{p}`")?,
            Origin::Set(arg) => write!(f, "\n  --> command line: --set {}", clip(arg))?,
            Origin::File {
                path,
                line,
                column,
                line_text,
                width,
            } => {
                let n = line.to_string();
                let pad = " ".repeat(n.len());
                let (shown, caret_at, caret_width) = line_window(line_text, *column, *width);
                write!(
                    f,
                    "\n{pad}--> {}:{line}:{column}\n{pad} |\n{n} | {shown}\n{pad} | {}{}",
                    path.display(),
                    " ".repeat(caret_at),
                    "^".repeat(caret_width)
                )?;
            }
        }
        if let Some(h) = &self.help {
            write!(f, "\n  = help: {h}")?;
        }
        Ok(())
    }
}

impl std::error::Error for DeckError {}

/// A named preset: (name, description, settings as (key, TOML value) pairs).
pub type Preset = (
    &'static str,
    &'static str,
    &'static [(&'static str, &'static str)],
);

/// Named presets.
pub const PRESETS: &[Preset] = &[(
    "paper-1997",
    "closest reproduction of Part 2: Hertz compliance factor 2 and the size-only load term (README items 3, 7)",
    &[
        ("contact.hertz_compliance_factor", "2.0"),
        ("contact.load_term", "\"size-only\""),
    ],
)];

/// A deck being assembled from layered sources.
#[derive(Debug, Clone)]
pub struct Deck {
    state: DeckState,
    origins: BTreeMap<&'static str, Origin>,
}

impl Default for Deck {
    fn default() -> Self {
        Self::new()
    }
}

impl Deck {
    /// The embedded reference state.
    pub fn new() -> Self {
        Deck {
            state: DeckState::reference(),
            origins: BTreeMap::new(),
        }
    }

    /// Apply a named preset.
    pub fn apply_preset(&mut self, name: &str) -> Result<(), DeckError> {
        let Some((_, _, settings)) = PRESETS.iter().find(|(n, _, _)| *n == name) else {
            return Err(DeckError {
                kind: crate::deck::DeckErrorKind::Input,
                message: format!(
                    "unknown preset `{}`; allowed: {}",
                    clip(name),
                    PRESETS
                        .iter()
                        .map(|(n, _, _)| format!("`{n}`"))
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
                origin: Origin::Default,
                help: None,
            });
        };
        for (key, val) in settings.iter() {
            let origin = Origin::Preset(name.to_string());
            let parsed = DeValue::parse(val).map_err(|e| DeckError {
                kind: crate::deck::DeckErrorKind::Input,
                message: format!("preset `{name}`: bad value for `{key}`: {}", e.message()),
                origin: origin.clone(),
                help: None,
            })?;
            self.assign(key, parsed.get_ref(), origin)?;
        }
        Ok(())
    }

    /// Read a deck file.
    pub fn apply_file(&mut self, path: &Path) -> Result<(), DeckError> {
        let text = std::fs::read_to_string(path).map_err(|e| DeckError {
            kind: crate::deck::DeckErrorKind::Input,
            message: format!("cannot read deck file `{}`: {e}", path.display()),
            origin: Origin::Default,
            help: None,
        })?;
        self.apply_text(path, &text)
    }

    /// Read deck text (as if from the file `path`).
    pub fn apply_text(&mut self, path: &Path, text: &str) -> Result<(), DeckError> {
        let table = DeTable::parse(text).map_err(|e| DeckError {
            kind: crate::deck::DeckErrorKind::Input,
            message: format!("invalid TOML: {}", e.message().trim()),
            origin: match e.span() {
                Some(s) => Origin::from_span(path, text, s),
                None => Origin::Default,
            },
            help: None,
        })?;
        self.walk(table.get_ref(), "", &|span| {
            Origin::from_span(path, text, span)
        })
    }

    fn walk(
        &mut self,
        table: &DeTable<'_>,
        prefix: &str,
        origin_of: &dyn Fn(std::ops::Range<usize>) -> Origin,
    ) -> Result<(), DeckError> {
        for (k, v) in table.iter() {
            let path = if prefix.is_empty() {
                k.get_ref().to_string()
            } else {
                format!("{prefix}.{}", k.get_ref())
            };
            match v.get_ref() {
                // the array of tables [[wheel.mode]] (issue 11; deck/modes.rs)
                DeValue::Array(items) if path == spec::MODE_TABLE => {
                    self.apply_modes(items, origin_of(k.span()), origin_of)?;
                }
                DeValue::Table(_) if path == spec::MODE_TABLE => {
                    return Err(DeckError {
                        kind: crate::deck::DeckErrorKind::Input,
                        message: format!(
                            "`{}` expects an array of tables (one [[wheel.mode]] per mode), found a table",
                            spec::MODE_TABLE
                        ),
                        origin: origin_of(k.span()),
                        help: Some("write each mode as [[wheel.mode]] (double brackets), see examples/decks/wheel-modes.toml".into()),
                    });
                }
                // a table where a key's value belongs: `friction = {a = 1}`
                DeValue::Table(_) if spec::find(&path).is_some() => {
                    return Err(wrong_shape(&path, v.get_ref(), origin_of(v.span())));
                }
                DeValue::Table(sub) => {
                    if !is_table(&path) {
                        return Err(unknown_key(&path, origin_of(k.span()), true));
                    }
                    self.walk(sub, &path, origin_of)?;
                }
                // a value (or `[[path]]`) where a table belongs: `[support] soft = 5`
                value if is_table(&path) => {
                    return Err(wrong_shape(&path, value, origin_of(k.span())));
                }
                value => {
                    let origin = origin_of(v.span());
                    if spec::find(&path).is_none() {
                        return Err(unknown_key(&path, origin_of(k.span()), false));
                    }
                    self.assign(&path, value, origin)?;
                }
            }
        }
        Ok(())
    }

    /// Apply one `KEY=VALUE` override (VALUE is TOML; a bare word is taken as a string).
    pub fn apply_set(&mut self, arg: &str) -> Result<(), DeckError> {
        let origin = Origin::Set(arg.to_string());
        let Some((key, raw)) = arg.split_once('=') else {
            return Err(DeckError {
                kind: crate::deck::DeckErrorKind::Input,
                message: format!("--set expects KEY=VALUE, got `{}`", clip(arg)),
                origin,
                help: Some("for example --set contact.conformity=21".into()),
            });
        };
        let key = key.trim();
        let raw = raw.trim();
        if key.starts_with("wheel.mode[") {
            let parsed = DeValue::parse(raw).map_err(|e| DeckError {
                kind: crate::deck::DeckErrorKind::Input,
                message: format!(
                    "--set {}: cannot read `{}`: {}",
                    clip(key),
                    clip(raw),
                    e.message()
                ),
                origin: origin.clone(),
                help: None,
            })?;
            if let Some(r) = self.apply_mode_set(key, parsed.get_ref(), origin.clone()) {
                return r;
            }
        }
        if spec::find(key).is_none() {
            if is_table(key) {
                return Err(DeckError {
                    kind: crate::deck::DeckErrorKind::Input,
                    message: format!(
                        "`{}` is a table, not a key; allowed keys in it: {}",
                        clip(key),
                        table_keys(key).join(", ")
                    ),
                    origin,
                    help: Some(format!("for example --set {}=…", table_example(key))),
                });
            }
            return Err(unknown_key(key, origin, false));
        }
        let quoted;
        let text = match DeValue::parse(raw) {
            Ok(_) => raw,
            Err(_) => {
                quoted = format!("\"{}\"", raw.replace('\\', "\\\\").replace('"', "\\\""));
                quoted.as_str()
            }
        };
        let parsed = DeValue::parse(text).map_err(|e| DeckError {
            kind: crate::deck::DeckErrorKind::Input,
            message: format!(
                "--set {}: cannot read `{}`: {}",
                clip(key),
                clip(raw),
                e.message()
            ),
            origin: origin.clone(),
            help: None,
        })?;
        self.assign(key, parsed.get_ref(), origin)
    }

    fn assign(&mut self, key: &str, value: &DeValue<'_>, origin: Origin) -> Result<(), DeckError> {
        let Some(param) = spec::find(key) else {
            return Err(unknown_key(key, origin, false));
        };
        let v = convert(param, value, &origin)?;
        (param.set)(&mut self.state, &v);
        self.origins.insert(param.key, origin);
        Ok(())
    }

    /// Where a key's value came from.
    pub fn origin(&self, key: &str) -> Origin {
        self.origins.get(key).cloned().unwrap_or(Origin::Default)
    }

    /// The current value of a key.
    pub fn value(&self, key: &str) -> Option<Value> {
        spec::find(key).map(|p| (p.get)(&self.state))
    }

    /// The time-domain deck values (`ripple.wavelength_m`, `ripple.ramp_periods`,
    /// `simulate.*`, `corrugate.*`, `roughness.*`; time_domain.md §10), as the deck's keys set
    /// them (each within its key's range).
    pub fn time_deck(&self) -> spec::TimeDeck {
        self.state.time
    }

    /// The section-FE deck values (`rail.model`, `rail.wfe_*`, `wheel.modes`, `wheel.fe_*`;
    /// section_fe.md §9), as the deck's keys set them.
    pub fn fe_deck(&self) -> crate::fe::FeDeck {
        self.state.fe
    }

    /// Check the relations between keys and build the validated model.
    pub fn validate(&self) -> Result<Model, DeckError> {
        let st = &self.state;
        let m = &st.model;
        let err = |key: &'static str, msg: String| DeckError {
            kind: crate::deck::DeckErrorKind::Input,
            message: msg,
            origin: self.origin(key),
            help: None,
        };
        if m.frequency.stop_hz <= m.frequency.start_hz {
            return Err(err(
                "frequency.stop_hz",
                format!(
                    "frequency.stop_hz = {} must be greater than frequency.start_hz = {} (Hz)",
                    num(m.frequency.stop_hz),
                    num(m.frequency.start_hz)
                ),
            ));
        }
        if m.two_point.offset_b_m <= m.two_point.offset_a_m {
            return Err(err(
                "two_point.offset_b_m",
                format!(
                    "two_point.offset_b_m = {} m must be greater than two_point.offset_a_m = {} m",
                    num(m.two_point.offset_b_m),
                    num(m.two_point.offset_a_m)
                ),
            ));
        }
        let r = &m.rail;
        if !(r.foot_centroid_height_m < r.web_bottom_height_m
            && r.web_bottom_height_m < r.web_top_height_m
            && r.web_top_height_m < r.head_centroid_height_m
            && r.head_centroid_height_m < r.height_m)
        {
            return Err(err(
                "rail.web_top_height_m",
                format!(
                    "rail section heights must satisfy foot centroid ({}) < web bottom ({}) < web top ({}) < head centroid ({}) < height ({}) (m)",
                    num(r.foot_centroid_height_m),
                    num(r.web_bottom_height_m),
                    num(r.web_top_height_m),
                    num(r.head_centroid_height_m),
                    num(r.height_m)
                ),
            ));
        }
        let jsum =
            r.head_torsion_constant_m4 + r.foot_torsion_constant_m4 + r.web_torsion_constant_m4;
        if r.section_torsion_constant_m4 < jsum {
            return Err(err(
                "rail.section_torsion_constant_m4",
                format!(
                    "rail.section_torsion_constant_m4 = {} m^4 must be at least head + foot + web torsion constants = {} m^4",
                    num(r.section_torsion_constant_m4),
                    num(jsum)
                ),
            ));
        }
        let model = st.finish();
        self.validate_layout_and_wheel(&model)?;
        // issue 14: the section FE (section_fe.md §9); the model is unchanged for hwf/table
        crate::fe::attach(model, &st.fe).map_err(|e| DeckError {
            kind: if e.numerical {
                DeckErrorKind::Computation
            } else {
                DeckErrorKind::Input
            },
            message: e.message,
            origin: self.origin(e.key),
            help: None,
        })
    }

    /// Warnings for values that are valid but look like a unit slip (issue 16): a speed
    /// above [`SLIP_SPEED_M_S`] (km/h given as m/s?), a Young's modulus below
    /// [`SLIP_MODULUS_PA`] (GPa or MPa given as Pa?), a load below [`SLIP_LOAD_N`] (kN or
    /// tonnes given as N?). One line each, for standard error; never part of an output.
    pub fn unit_slip_warnings(&self) -> Vec<String> {
        let op = &self.state.model.operating;
        let e = self.state.model.material.youngs_modulus_pa;
        let mut out = Vec::new();
        if op.speed_m_s > SLIP_SPEED_M_S {
            out.push(format!(
                "`contact.speed_m_s` = {} m/s ({} km/h) is above {SLIP_SPEED_M_S} m/s: is it in km/h? Deck values are SI (100 km/h = 27.8 m/s)",
                num(op.speed_m_s),
                num5(op.speed_m_s * 3.6)
            ));
        }
        if e < SLIP_MODULUS_PA {
            out.push(format!(
                "`material.youngs_modulus_pa` = {} Pa is below {} Pa: is it in GPa or MPa? Deck values are SI (steel: 2.07e11 Pa)",
                num(e),
                num(SLIP_MODULUS_PA)
            ));
        }
        if op.load_n < SLIP_LOAD_N {
            out.push(format!(
                "`contact.load_n` = {} N is below {SLIP_LOAD_N} N: is it in kN or tonnes? Deck values are SI (Part 2: 50000 N)",
                num(op.load_n)
            ));
        }
        out
    }

    /// The validated model for a run of `models`: with the two-point geometry checked
    /// ([`Deck::validate_two_point`]) when the two-point model is among them, else
    /// [`Deck::validate`]. One rule for the command line and the Python package.
    pub fn validate_for(
        &self,
        models: &[wheelrail::case::ContactModel],
    ) -> Result<Model, DeckError> {
        if models.contains(&wheelrail::case::ContactModel::TwoPoint) {
            self.validate_two_point()
        } else {
            self.validate()
        }
    }

    /// [`validate`](Self::validate), and the two-point geometry (`docs/model/contact.md`
    /// §5): both contact points on the rail profile, |ρ sin α + AC| and |ρ sin α + BC| below
    /// [`PROFILE_LIMIT_FRACTION`]·ρ. For the commands that use the two-point model; the
    /// single-point models need only |α| < 1 rad. The error names the key the user set
    /// (the contact location, an offset or the profile radius) and the range of
    /// `contact.location_rad` that the offsets allow.
    pub fn validate_two_point(&self) -> Result<Model, DeckError> {
        let m = self.validate()?;
        let rho = m.rail.profile_radius_m;
        let alpha = m.operating.location_rad;
        let y0 = wheelrail::geometry::ProfilePoint::at_angle(rho, alpha).y_m;
        let limit = PROFILE_LIMIT_FRACTION * rho;
        let tp = &m.two_point;
        let pts = [
            ("A", "AC", "two_point.offset_a_m", tp.offset_a_m),
            ("B", "BC", "two_point.offset_b_m", tp.offset_b_m),
        ];
        for (point, name, key, off) in pts {
            let y = y0 + off;
            if y.abs() < limit {
                continue;
            }
            // the allowed α: −0.9ρ < ρ sin α + off < 0.9ρ for both offsets, within |α| < 1
            let lo = pts
                .iter()
                .map(|p| {
                    (-PROFILE_LIMIT_FRACTION - p.3 / rho)
                        .clamp(-1.0, 1.0)
                        .asin()
                })
                .fold(-1.0_f64, f64::max);
            let hi = pts
                .iter()
                .map(|p| (PROFILE_LIMIT_FRACTION - p.3 / rho).clamp(-1.0, 1.0).asin())
                .fold(1.0_f64, f64::min);
            let allowed = if lo < hi {
                format!(
                    "with these offsets the two-point model needs {} < contact.location_rad < {} rad",
                    num5(lo),
                    num5(hi)
                )
            } else {
                "no contact location fits both offsets".to_string()
            };
            // blame what the user set: the location, then the offset, then the radius
            let set_by_user = |k: &str| self.origin(k) != Origin::Default;
            let blamed = ["contact.location_rad", key, "rail.profile_radius_m"]
                .into_iter()
                .find(|k| set_by_user(k))
                .unwrap_or("contact.location_rad");
            let (shown, unit) = match blamed {
                "contact.location_rad" => (alpha, "rad"),
                "rail.profile_radius_m" => (rho, "m"),
                _ => (off, "m"),
            };
            return Err(DeckError {
                kind: crate::deck::DeckErrorKind::Input,
                message: format!(
                    "`{blamed}` = {} {unit} puts two-point contact {point} at y = rho sin(alpha) + {name} = {} m, off the rail profile (|y| must be < {} rho = {} m); {allowed}",
                    num(shown),
                    num5(y),
                    PROFILE_LIMIT_FRACTION,
                    num5(limit)
                ),
                origin: self.origin(blamed),
                help: Some(format!(
                    "the two-point geometry uses contact.location_rad = {} rad, {key} = {} m and rail.profile_radius_m = {} m (docs/model/contact.md §5); the single-point models need only |location_rad| < 1 rad",
                    num(alpha),
                    num(off),
                    num(rho)
                )),
            });
        }
        Ok(m)
    }

    /// The fully resolved deck as TOML text, every key with unit and meaning.
    pub fn to_toml(&self) -> String {
        let mut out = String::new();
        out.push_str("# wheelrail deck, fully resolved. SI units; each key names its unit.\n");
        out.push_str(
            "# Read it back with `wheelrail --deck FILE ...`; any key may be omitted (the\n",
        );
        out.push_str("# reference state of Part 2 Tables 1-2 fills it in).\n");
        for sec in spec::sections() {
            out.push_str(&format!("\n[{sec}]\n"));
            for p in spec::params()
                .iter()
                .filter(|p| spec::section_of(p.key) == sec)
            {
                let line = format!("{} = {}", spec::leaf_of(p.key), (p.get)(&self.state));
                out.push_str(&format!(
                    "{line:<44} # [{}] {}; {}\n",
                    p.unit,
                    p.doc,
                    p.kind.describe(p.unit)
                ));
            }
            if sec == "wheel" {
                out.push_str(&self.modes_toml());
            }
        }
        out
    }

    /// The fully resolved deck as a nested JSON object.
    pub fn to_json(&self) -> serde_json::Value {
        let mut root = serde_json::Map::new();
        for p in spec::params() {
            let v = match (p.get)(&self.state) {
                Value::Float(x) => serde_json::json!(x),
                Value::Int(i) => serde_json::json!(i),
                Value::Bool(b) => serde_json::json!(b),
                Value::Str(s) => serde_json::json!(s),
            };
            let parts: Vec<&str> = p.key.split('.').collect();
            let mut cur = &mut root;
            for part in &parts[..parts.len() - 1] {
                let entry = cur
                    .entry(part.to_string())
                    .or_insert_with(|| serde_json::Value::Object(serde_json::Map::new()));
                cur = match entry {
                    serde_json::Value::Object(m) => m,
                    _ => unreachable!("deck keys never nest under a value"),
                };
            }
            cur.insert(parts[parts.len() - 1].to_string(), v.clone());
            // The JSON output is a contract too: an aliased key is also written under its
            // former name (spec::ALIASES), with the same value.
            for (alias, _) in spec::ALIASES.iter().filter(|(_, k)| *k == p.key) {
                if let Some(leaf) = alias.rsplit('.').next() {
                    cur.insert(leaf.to_string(), v.clone());
                }
            }
        }
        if let Some(serde_json::Value::Object(w)) = root.get_mut("wheel") {
            w.insert("mode".into(), self.modes_json());
        }
        serde_json::Value::Object(root)
    }
}

pub use wheelrail::contact::two_point::PROFILE_LIMIT_FRACTION;

/// Speeds above this look like km/h given as m/s (m/s; 150 m/s = 540 km/h).
pub const SLIP_SPEED_M_S: f64 = 150.0;
/// Young's moduli below this look like GPa or MPa given as Pa (Pa).
pub const SLIP_MODULUS_PA: f64 = 1e9;
/// Loads below this look like kN or tonnes given as N (N).
pub const SLIP_LOAD_N: f64 = 100.0;

/// Highest frequency of any grid, `--freq-hz` or `--max-freq-hz` (Hz): 1 THz, far above
/// any rail or contact dynamics; beyond about 1e15 Hz the track's dispersion polynomials
/// cannot be solved in double precision (docs/model/deck_bounds.md §2).
pub const MAX_FREQUENCY_HZ: f64 = 1e12;

/// `f` if it is a finite frequency > 0 Hz and ≤ [`MAX_FREQUENCY_HZ`], else the error text
/// `"{label} {f} must be a finite frequency > 0 Hz and ≤ 1e12 Hz"` (one message for the
/// command line and the Python package).
pub fn check_frequency_hz(label: &str, f: f64) -> Result<f64, String> {
    if f.is_finite() && f > 0.0 && f <= MAX_FREQUENCY_HZ {
        Ok(f)
    } else {
        Err(format!(
            "{label} {} must be a finite frequency > 0 Hz and ≤ {MAX_FREQUENCY_HZ:e} Hz (deck_bounds.md)",
            num(f)
        ))
    }
}

/// `f` if it is a valid upper end of the stability contour, `--max-freq-hz`: finite,
/// above 10 Hz and at most [`MAX_FREQUENCY_HZ`]; else the error text (one message for
/// the command line and the Python package).
pub fn check_max_freq_hz(f: f64) -> Result<f64, String> {
    if f.is_finite() && f > 10.0 && f <= MAX_FREQUENCY_HZ {
        Ok(f)
    } else {
        Err(format!(
            "--max-freq-hz {} must be > 10 Hz and ≤ {MAX_FREQUENCY_HZ:e} Hz (deck_bounds.md)",
            num(f)
        ))
    }
}

/// Apply a frequency-grid override `START:STOP:N` (Hz) to `base` (spacing unchanged), as
/// the command line's `--freq` and the Python `freq_hz="START:STOP:N"` do. The error text
/// names the argument and the expected form.
pub fn parse_freq_grid(
    spec: &str,
    base: wheelrail::params::FrequencyGrid,
) -> Result<wheelrail::params::FrequencyGrid, String> {
    let parts: Vec<&str> = spec.split(':').collect();
    let bad = |why: &str| {
        format!(
            "--freq {}: {why}; expected START:STOP:N with 0 < START < STOP ≤ {MAX_FREQUENCY_HZ:e} (Hz) and N ≥ 2, e.g. --freq 20:2500:500",
            clip(spec)
        )
    };
    if parts.len() != 3 {
        return Err(bad("need three fields"));
    }
    let start: f64 = parts[0]
        .trim()
        .parse()
        .map_err(|_| bad("START is not a number"))?;
    let stop: f64 = parts[1]
        .trim()
        .parse()
        .map_err(|_| bad("STOP is not a number"))?;
    let n: usize = parts[2]
        .trim()
        .parse()
        .map_err(|_| bad("N is not a whole number"))?;
    if !(start.is_finite() && stop.is_finite() && start > 0.0 && stop > start) {
        return Err(bad("need 0 < START < STOP"));
    }
    if stop > MAX_FREQUENCY_HZ {
        return Err(bad(&format!("STOP above {MAX_FREQUENCY_HZ:e} Hz")));
    }
    if !(2..=10_000_000).contains(&n) {
        return Err(bad("N must be from 2 to 10000000"));
    }
    let mut g = base;
    g.start_hz = start;
    g.stop_hz = stop;
    g.points = n;
    Ok(g)
}

/// Frequencies given as an explicit list `F1,F2,...` (Hz; issue 11), as the command line's
/// `--freq 100,500,1650` and the Python `freq_hz="100,500,1650"` take them: each a finite
/// number > 0 and ≤ [`MAX_FREQUENCY_HZ`] (the bound of every grid), in the order given (a
/// sweep's list must moreover be strictly increasing: [`crate::sweep::FrequencyAxis::check`]).
/// `None` if `spec` is not a list (it contains a `:` — the `START:STOP:N` grid of
/// [`parse_freq_grid`]). The error names the argument, the offending entry and the form.
pub fn parse_freq_list(spec: &str) -> Option<Result<Vec<f64>, String>> {
    if spec.contains(':') {
        return None;
    }
    let bad = |why: String| {
        format!(
            "--freq {}: {why}; expected START:STOP:N (Hz) or a list F1,F2,... of frequencies > 0 and ≤ 1e12 Hz, e.g. --freq 100,500,1650",
            clip(spec)
        )
    };
    let mut out = Vec::new();
    for t in spec.split(',') {
        let t = t.trim();
        if t.is_empty() {
            return Some(Err(bad(
                "an empty entry (no frequency between two commas, or at an end)".into(),
            )));
        }
        let Ok(f) = t.parse::<f64>() else {
            return Some(Err(bad(format!("`{}` is not a number", clip(t)))));
        };
        if !(f.is_finite() && f > 0.0 && f <= MAX_FREQUENCY_HZ) {
            return Some(Err(bad(format!(
                "{} Hz is not a finite frequency > 0 and ≤ {MAX_FREQUENCY_HZ:e} Hz",
                clip(t)
            ))));
        }
        out.push(f);
    }
    if out.len() > 10_000_000 {
        return Some(Err(bad("more than 10000000 frequencies".into())));
    }
    Some(Ok(out))
}

fn convert(param: &Param, value: &DeValue<'_>, origin: &Origin) -> Result<Value, DeckError> {
    let key = param.key;
    let allowed = param.kind.describe(param.unit);
    let bad = |msg: String| DeckError {
        kind: crate::deck::DeckErrorKind::Input,
        message: msg,
        origin: origin.clone(),
        help: None,
    };
    let shown = show(value);
    match param.kind {
        Kind::Float { min, max } => {
            let x = match value {
                DeValue::Float(fl) => parse_float(fl.as_str()),
                DeValue::Integer(i) => parse_int(i.as_str(), i.radix()).map(|v| v as f64),
                _ => None,
            };
            let Some(x) = x else {
                return Err(bad(format!(
                    "`{key}` expects a number ({allowed}), found {}",
                    found(value, &shown)
                )));
            };
            if !x.is_finite() {
                return Err(bad(format!(
                    "`{key}` = {shown} is not finite; allowed: {allowed}"
                )));
            }
            let lo_ok = match min {
                spec::Bound::Open => true,
                spec::Bound::Incl(b) => x >= b,
                spec::Bound::Excl(b) => x > b,
            };
            let hi_ok = match max {
                spec::Bound::Open => true,
                spec::Bound::Incl(b) => x <= b,
                spec::Bound::Excl(b) => x < b,
            };
            if !(lo_ok && hi_ok) {
                return Err(bad(format!(
                    "`{key}` = {shown} is out of range; allowed: {allowed}"
                )));
            }
            Ok(Value::Float(x))
        }
        Kind::Int { min, max } => {
            let i = match value {
                DeValue::Integer(i) => parse_int(i.as_str(), i.radix()),
                _ => None,
            };
            let Some(i) = i else {
                return Err(bad(format!(
                    "`{key}` expects {allowed}, found {}",
                    found(value, &shown)
                )));
            };
            if i < min || i > max {
                return Err(bad(format!(
                    "`{key}` = {shown} is out of range; allowed: {allowed}"
                )));
            }
            Ok(Value::Int(i))
        }
        Kind::Bool => match value {
            DeValue::Boolean(b) => Ok(Value::Bool(*b)),
            _ => Err(bad(format!(
                "`{key}` expects {allowed}, found {}",
                found(value, &shown)
            ))),
        },
        Kind::Text => {
            let Some(s) = value.as_str() else {
                return Err(bad(format!(
                    "`{key}` expects {allowed}, found {}",
                    found(value, &shown)
                )));
            };
            if s.chars().count() > spec::TEXT_LIMIT_CHARS || s.contains('\0') {
                return Err(bad(format!(
                    "`{key}` = \"{}\" is not allowed; allowed: {allowed} (no NUL)",
                    clip(s)
                )));
            }
            Ok(Value::Str(s.to_string()))
        }
        Kind::Choice(choices) => {
            let Some(s) = value.as_str() else {
                return Err(bad(format!(
                    "`{key}` expects {allowed}, found {}",
                    found(value, &shown)
                )));
            };
            if !choices.contains(&s) {
                return Err(bad(format!(
                    "`{key}` = \"{}\" is not allowed; allowed: {allowed}",
                    clip(s)
                )));
            }
            Ok(Value::Str(s.to_string()))
        }
    }
}

fn parse_float(text: &str) -> Option<f64> {
    let t: String = text.chars().filter(|c| *c != '_').collect();
    match t.as_str() {
        "inf" | "+inf" => Some(f64::INFINITY),
        "-inf" => Some(f64::NEG_INFINITY),
        "nan" | "+nan" | "-nan" => Some(f64::NAN),
        _ => t.parse().ok(),
    }
}

fn parse_int(text: &str, radix: u32) -> Option<i64> {
    let t: String = text.chars().filter(|c| *c != '_').collect();
    let t = t
        .trim_start_matches("0x")
        .trim_start_matches("0o")
        .trim_start_matches("0b");
    i64::from_str_radix(t, radix).ok()
}

#[cfg(test)]
mod tests;
