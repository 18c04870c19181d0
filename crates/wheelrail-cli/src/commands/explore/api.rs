//! The JSON API of `wheelrail explore`: `POST /api/<command>` with a body
//! `{"model": …, "preset": …, "deck": …, "set": {KEY: VALUE, …}, "freq": "START:STOP:N", …}`
//! answered with exactly the command line's `--json` output, built by the same
//! `wheelrail_io` functions from a deck assembled in the same order (reference → preset →
//! deck → `set`), and the same messages for bad input.
//!
//! `"fields": [KEY, …]` (any command) keeps only those top-level keys of the JSON (the
//! same keys and numbers, fewer of them: the page asks `response` for the combined
//! series only, a third of the bytes; `response` does not even build the others). The
//! answer is compact JSON (no indentation), the same values as the command line's text.
//!
//! `"encoding": "f64"` (any command, opt-in) answers the same value as a small JSON header
//! and its arrays of floats as little-endian binary64 columns
//! ([`wheelrail_io::outputs::f64_columns`], content type [`F64_CONTENT_TYPE`]): the very f64
//! values the JSON text parses to, without printing and parsing them (the page's redraws).
//! `"encoding": "json"` or none is the JSON answer, unchanged. Errors are JSON either way.

use serde::Deserialize;
use wheelrail::case::ContactModel;
use wheelrail_io::outputs as out;
use wheelrail_io::Deck;

use crate::commands::FreqArgs;
use crate::CliError;

/// Content type of an `"encoding": "f64"` answer.
pub const F64_CONTENT_TYPE: &str = "application/x-wheelrail-f64";

/// The encodings of an answer (`"encoding"`): JSON text (the default) or binary64 columns.
pub const ENCODINGS: [&str; 2] = ["json", "f64"];

/// Largest frequency grid the server computes (points), so one request stays interactive.
pub const MAX_FREQ_POINTS: usize = 20_000;
/// Largest growth map the server computes (conformities × frequencies).
pub const MAX_MAP_POINTS: usize = 400_000;
/// Largest number of conformities of a growth map.
pub const MAX_MAP_KS: usize = 401;

/// The commands served under `/api/`.
pub const COMMANDS: [&str; 9] = [
    "contact",
    "receptance",
    "creep",
    "response",
    "wear-modes",
    "stability",
    "growth-map",
    "deck",
    "deck-toml",
];

/// A request body. Unknown fields are refused with the list of known ones.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Request {
    /// Contact model name (`--model`).
    pub model: Option<String>,
    /// Contact models of `stability` (repeated `--model`).
    pub models: Option<Vec<String>>,
    /// Preset name (`--preset`).
    pub preset: Option<String>,
    /// A deck: TOML text, or the same tables as a JSON object (`--deck FILE`).
    pub deck: Option<serde_json::Value>,
    /// Overrides, `{KEY: VALUE}` (each one `--set KEY=VALUE`, in key order).
    #[serde(default)]
    pub set: serde_json::Map<String, serde_json::Value>,
    /// Frequency grid `START:STOP:N` (Hz) or list `F1,F2,...` (Hz) (`--freq`).
    pub freq: Option<String>,
    /// Linear spacing (`--freq-linear`).
    #[serde(default)]
    pub freq_linear: bool,
    /// One frequency (Hz) for `creep` (`--freq-hz`).
    pub freq_hz: Option<f64>,
    /// `stability --sweep`.
    #[serde(default)]
    pub sweep: bool,
    /// `stability --max-freq-hz` (Hz).
    pub max_freq_hz: Option<f64>,
    /// Conformities of `growth-map`, `START:STOP:N` (linear, –).
    pub ks: Option<String>,
    /// Keep only these top-level keys of the answer.
    pub fields: Option<Vec<String>>,
    /// `"json"` (default) or `"f64"`: the answer's encoding ([`ENCODINGS`]).
    pub encoding: Option<String>,
}

/// Which request fields each command reads (the others are refused, as the command line
/// refuses an option a command does not have).
fn fields_of(command: &str) -> &'static [&'static str] {
    match command {
        "contact" | "deck" | "deck-toml" => &["preset", "deck", "set"],
        "receptance" => &["preset", "deck", "set", "freq", "freq_linear"],
        "creep" => &["preset", "deck", "set", "model", "freq_hz"],
        "response" => &["preset", "deck", "set", "model", "freq", "freq_linear"],
        "growth-map" => &[
            "preset",
            "deck",
            "set",
            "model",
            "freq",
            "freq_linear",
            "ks",
        ],
        "wear-modes" => &["preset", "deck", "set", "freq", "freq_linear"],
        "stability" => &["preset", "deck", "set", "models", "sweep", "max_freq_hz"],
        _ => &[],
    }
}

fn present(r: &Request) -> Vec<&'static str> {
    let mut v = Vec::new();
    let mut add = |on: bool, n: &'static str| {
        if on {
            v.push(n)
        }
    };
    add(r.model.is_some(), "model");
    add(r.models.is_some(), "models");
    add(r.preset.is_some(), "preset");
    add(r.deck.is_some(), "deck");
    add(!r.set.is_empty(), "set");
    add(r.freq.is_some(), "freq");
    add(r.freq_linear, "freq_linear");
    add(r.freq_hz.is_some(), "freq_hz");
    add(r.sweep, "sweep");
    add(r.max_freq_hz.is_some(), "max_freq_hz");
    add(r.ks.is_some(), "ks");
    add(r.fields.is_some(), "fields");
    add(r.encoding.is_some(), "encoding");
    v
}

/// The body of a successful answer.
#[derive(Debug)]
pub enum Body {
    /// The command's JSON, exactly as `wheelrail … --json` prints it (without the newline),
    /// compact.
    Json(String),
    /// The same value as binary64 columns (`"encoding": "f64"`).
    F64(Vec<u8>),
}

impl Body {
    /// The HTTP content type of this body.
    pub fn content_type(&self) -> &'static str {
        match self {
            Body::Json(_) => "application/json; charset=utf-8",
            Body::F64(_) => F64_CONTENT_TYPE,
        }
    }

    /// The bytes of this body.
    pub fn into_bytes(self) -> Vec<u8> {
        match self {
            Body::Json(t) => t.into_bytes(),
            Body::F64(b) => b,
        }
    }
}

/// A successful answer: its body and the deck's warnings (the command line's stderr
/// `warning:` lines).
#[derive(Debug)]
pub struct Answer {
    /// The command's answer, in the requested encoding.
    pub body: Body,
    /// Warnings about valid values that look like a unit slip.
    pub warnings: Vec<String>,
}

/// A failed answer: HTTP status and message: 400 for bad input (the command line's
/// message, exit code 2 there), 404 for an unknown command, 422 for a valid input whose
/// computation failed (a singular loop, no convergence: exit code 1 there), 500 only for
/// an internal error.
#[derive(Debug)]
pub struct Failure {
    /// HTTP status.
    pub status: u16,
    /// The message (the command line's `error:` text, without the prefix).
    pub message: String,
}

impl From<CliError> for Failure {
    fn from(e: CliError) -> Self {
        let status = match &e {
            _ if e.is_input() => 400,
            CliError::Compute(_) | CliError::Sweep(_) => 422,
            _ => 500,
        };
        Failure {
            status,
            message: e.to_string(),
        }
    }
}

impl From<wheelrail::Error> for Failure {
    fn from(e: wheelrail::Error) -> Self {
        CliError::from(e).into()
    }
}

fn usage(msg: String) -> Failure {
    Failure {
        status: 400,
        message: msg,
    }
}

/// Parse a body and answer `command` (one of [`COMMANDS`]).
pub fn handle(command: &str, body: &[u8]) -> Result<Answer, Failure> {
    if !COMMANDS.contains(&command) {
        return Err(Failure {
            status: 404,
            message: format!(
                "unknown command `{}`; allowed: {}",
                command.chars().take(40).collect::<String>(),
                COMMANDS.join(", ")
            ),
        });
    }
    let text = std::str::from_utf8(body).map_err(|_| usage("request body is not UTF-8".into()))?;
    let req: Request = if text.trim().is_empty() {
        Request::default()
    } else {
        serde_json::from_str(text).map_err(|e| usage(format!("bad JSON request: {e}")))?
    };
    let allowed = fields_of(command);
    if let Some(f) = present(&req)
        .into_iter()
        .find(|f| !allowed.contains(f) && *f != "fields" && *f != "encoding")
    {
        return Err(usage(format!(
            "`{f}` does not apply to `{command}`; allowed: {}",
            allowed.join(", ")
        )));
    }
    let binary = match req.encoding.as_deref() {
        None | Some("json") => false,
        Some("f64") => true,
        Some(other) => {
            return Err(usage(format!(
                "encoding: `{}` is not known; allowed: {}",
                other.chars().take(40).collect::<String>(),
                ENCODINGS.join(", ")
            )))
        }
    };
    let deck = load_deck(&req)?;
    let warnings = deck.unit_slip_warnings();
    // `response` knows its keys before computing and builds only the requested ones
    if let (Some(keep), "response") = (&req.fields, command) {
        if let Some(bad) = keep
            .iter()
            .find(|k| !out::RESPONSE_KEYS.contains(&k.as_str()))
        {
            return Err(unknown_field(
                command,
                bad,
                out::RESPONSE_KEYS.iter().copied(),
            ));
        }
    }
    let mut v = run(command, &req, &deck)?;
    if let (Some(keep), serde_json::Value::Object(map)) = (&req.fields, &mut v) {
        if let Some(bad) = keep.iter().find(|k| !map.contains_key(k.as_str())) {
            return Err(unknown_field(command, bad, map.keys().map(|k| k.as_str())));
        }
        map.retain(|k, _| keep.contains(k));
    }
    let body = if binary {
        Body::F64(out::f64_columns(&v).map_err(Failure::from)?)
    } else {
        // compact: the same keys and numbers as the command line's pretty text, a third
        // of the bytes (the indentation of one number per line is most of the pretty form)
        Body::Json(out::json_compact(&v).map_err(Failure::from)?)
    };
    Ok(Answer { body, warnings })
}

/// HTTP 400 for a `fields` entry that is not a key of the command's JSON.
fn unknown_field<'a>(command: &str, bad: &str, keys: impl Iterator<Item = &'a str>) -> Failure {
    usage(format!(
        "fields: `{}` is not a key of `{command}`'s JSON; keys: {}",
        bad.chars().take(40).collect::<String>(),
        keys.collect::<Vec<_>>().join(", ")
    ))
}

/// The deck of a request, in the command line's order: reference, preset, deck, overrides.
pub fn load_deck(req: &Request) -> Result<Deck, Failure> {
    let mut deck = Deck::new();
    if let Some(p) = &req.preset {
        deck.apply_preset(p).map_err(CliError::from)?;
    }
    match &req.deck {
        None => {}
        Some(serde_json::Value::String(t)) => deck
            .apply_text(std::path::Path::new("<request deck>"), t)
            .map_err(CliError::from)?,
        Some(v @ serde_json::Value::Object(_)) => {
            let t = toml::to_string(v)
                .map_err(|e| usage(format!("deck: cannot read the JSON deck as TOML: {e}")))?;
            deck.apply_text(std::path::Path::new("<request deck>"), &t)
                .map_err(CliError::from)?
        }
        Some(_) => {
            return Err(usage(
                "deck: expected TOML text or a JSON object of deck tables".into(),
            ))
        }
    }
    for (k, v) in &req.set {
        let value = match v {
            serde_json::Value::String(s) => s.clone(),
            serde_json::Value::Number(_) | serde_json::Value::Bool(_) => v.to_string(),
            _ => {
                return Err(usage(format!(
                    "set: `{}` needs a number or a string",
                    k.chars().take(60).collect::<String>()
                )))
            }
        };
        deck.apply_set(&format!("{k}={value}"))
            .map_err(CliError::from)?;
    }
    Ok(deck)
}

fn model_of(req: &Request, default: &str) -> Result<ContactModel, Failure> {
    let name = req.model.as_deref().unwrap_or(default);
    ContactModel::from_name(name).ok_or_else(|| {
        usage(format!(
            "unknown model `{}`; allowed: {}",
            name.chars().take(40).collect::<String>(),
            ContactModel::NAMED.map(|m| m.name()).join(", ")
        ))
    })
}

fn freqs_of(req: &Request, grid: wheelrail::params::FrequencyGrid) -> Result<Vec<f64>, Failure> {
    // a grid START:STOP:N or a list F1,F2,... (issue 11 §3), as the command line's --freq
    let args = FreqArgs {
        freq: req.freq.clone(),
        freq_linear: req.freq_linear,
    };
    let n = match args.list()? {
        Some(list) => list.len(),
        None => args.grid(grid)?.points,
    };
    if n > MAX_FREQ_POINTS {
        return Err(usage(format!(
            "--freq: {n} points; the server computes at most {MAX_FREQ_POINTS} (use the command line for more)"
        )));
    }
    Ok(args.frequencies(grid)?)
}

/// The conformities of a growth map: `START:STOP:N`, linear, each a valid K.
fn ks_of(spec: Option<&str>) -> Result<Vec<f64>, Failure> {
    let spec = spec.unwrap_or("20:100:81");
    let bad = |why: &str| {
        usage(format!(
            "ks {}: {why}; expected START:STOP:N with 1 < START < STOP ≤ 1000 and 2 ≤ N ≤ {MAX_MAP_KS}, e.g. 20:100:81",
            spec.chars().take(40).collect::<String>()
        ))
    };
    let p: Vec<&str> = spec.split(':').map(str::trim).collect();
    if p.len() != 3 {
        return Err(bad("need three fields"));
    }
    let a: f64 = p[0].parse().map_err(|_| bad("START is not a number"))?;
    let b: f64 = p[1].parse().map_err(|_| bad("STOP is not a number"))?;
    let n: usize = p[2].parse().map_err(|_| bad("N is not a whole number"))?;
    if !(a.is_finite() && b.is_finite() && a > 1.0 && b > a && b <= 1000.0) {
        return Err(bad("need 1 < START < STOP ≤ 1000"));
    }
    if !(2..=MAX_MAP_KS).contains(&n) {
        return Err(bad("N out of range"));
    }
    Ok((0..n)
        .map(|i| a + (b - a) * i as f64 / (n - 1) as f64)
        .collect())
}

fn run(command: &str, req: &Request, deck: &Deck) -> Result<serde_json::Value, Failure> {
    let v = match command {
        // `wheelrail deck --json`
        "deck" => {
            deck.validate().map_err(CliError::from)?;
            deck.to_json()
        }
        // `wheelrail deck` (TOML) as {"toml": TEXT}, for the page's "download deck"
        "deck-toml" => {
            deck.validate().map_err(CliError::from)?;
            serde_json::json!({ "toml": deck.to_toml() })
        }
        "contact" => {
            let m = deck.validate().map_err(CliError::from)?;
            out::ContactSummary::new(&m)
                .map_err(CliError::from)?
                .to_json()
        }
        "receptance" => {
            let m = deck.validate().map_err(CliError::from)?;
            let freqs = freqs_of(req, m.frequency)?;
            // the CLI's JSON (the deck's layout, pinned_pinned_hz): one function for both
            out::receptance_json(&m, &freqs).map_err(CliError::from)?
        }
        "creep" => {
            let which = model_of(req, "high-spin")?;
            let m = deck.validate_for(&[which]).map_err(CliError::from)?;
            let f = req.freq_hz.unwrap_or(1000.0);
            wheelrail_io::deck::check_frequency_hz("--freq-hz", f).map_err(usage)?;
            out::creep_json(&m, which, f)?
        }
        "response" => {
            let which = model_of(req, "high-spin")?;
            let m = deck.validate_for(&[which]).map_err(CliError::from)?;
            let freqs = freqs_of(req, m.frequency)?;
            let set = out::compute(&m, which, &freqs)?;
            match &req.fields {
                Some(keep) => {
                    out::response_json_only(deck, &m, &set, |k| keep.iter().any(|f| f == k))
                }
                None => out::response_json(deck, &m, &set),
            }
        }
        "wear-modes" => {
            let m = deck.validate_two_point().map_err(CliError::from)?;
            let freqs = freqs_of(req, m.frequency)?;
            out::wear_modes_json(&m, &freqs)?
        }
        "stability" => {
            let max = req
                .max_freq_hz
                .unwrap_or(wheelrail::stability::DEFAULT_RANGE_HZ.1);
            // the CLI's check and message (`stability --max-freq-hz`)
            wheelrail_io::deck::check_max_freq_hz(max).map_err(usage)?;
            let models: Vec<ContactModel> = match &req.models {
                // as the command line without --model: all three
                None => ContactModel::ALL.to_vec(),
                Some(names) if names.is_empty() => ContactModel::ALL.to_vec(),
                Some(names) => names
                    .iter()
                    .map(|n| {
                        ContactModel::from_name(n).ok_or_else(|| {
                            usage(format!(
                                "unknown model `{}`; allowed: low-spin, high-spin, two-point, exact",
                                n.chars().take(40).collect::<String>()
                            ))
                        })
                    })
                    .collect::<Result<_, _>>()?,
            };
            deck.validate_for(&models).map_err(CliError::from)?;
            let rows = out::stability_rows(deck, &models, req.sweep, max)?;
            out::stability_json(&rows)
        }
        "growth-map" => {
            let which = model_of(req, "high-spin")?;
            let m = deck.validate_for(&[which]).map_err(CliError::from)?;
            let freqs = freqs_of(req, m.frequency)?;
            let ks = ks_of(req.ks.as_deref())?;
            if ks.len() * freqs.len() > MAX_MAP_POINTS {
                return Err(usage(format!(
                    "growth-map: {} × {} points; the server computes at most {MAX_MAP_POINTS}",
                    ks.len(),
                    freqs.len()
                )));
            }
            out::growth_map_json(deck, &m, which, &freqs, &ks)?
        }
        _ => unreachable!("checked against COMMANDS"),
    };
    Ok(v)
}
