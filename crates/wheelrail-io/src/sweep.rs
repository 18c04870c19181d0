//! Parameter sweeps: any deck keys varied over a grid, for any model, over a frequency
//! grid; parallel, deterministic, resumable after interruption, and shardable over the
//! machines of a cluster.
//!
//! # Pieces
//!
//! - [`Vary`]: one varied key and its values, parsed from `KEY=START:STOP:N` (linear),
//!   `KEY=log:START:STOP:N` (log spacing) or `KEY=v1,v2,...` (explicit list; names for
//!   choice keys). Every value is checked against the deck schema at parse time.
//! - [`SweepPlan`]: the base `--set` overrides, the varied keys, the frequency axis, the
//!   model name and the chunk size. It is serialisable (serde, [`SweepPlan::to_json`])
//!   and indexable: [`SweepPlan::case`] decodes case `i` without building the list, and
//!   [`SweepPlan::case_deck`] builds and validates its deck. Cases are numbered in
//!   row-major order (the first varied key changes slowest).
//! - [`run`]: solves the cases of a plan in parallel (a local rayon pool) and writes
//!   the results in chunks of [`SweepPlan::chunk_size`] consecutive cases.
//! - [`merge`]: checks that every chunk is present and joins them into one tidy CSV.
//!
//! # Example
//!
//! ```
//! use wheelrail_io::sweep::{self, FrequencyAxis, Row, RunOptions, SweepPlan, Vary};
//! use wheelrail_io::Deck;
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! let base = Deck::new(); // the reference state, then preset and deck file
//! let plan = SweepPlan::new(
//!     "single-point",
//!     vec!["contact.friction=0.3".into()], // --set, applied first
//!     vec![
//!         Vary::parse("contact.conformity=20:100:5")?,
//!         Vary::parse("support.pad=soft,hard")?,
//!     ],
//!     FrequencyAxis::from_grid(&base.validate()?.frequency),
//!     sweep::DEFAULT_CHUNK_SIZE,
//! )?;
//! # let dir = std::env::temp_dir().join(format!("wheelrail-sweep-doc-{}", std::process::id()));
//! let freqs = plan.frequencies_hz();
//! let summary = sweep::run(&plan, &base, &dir, &RunOptions::default(), |case| {
//!     let (_deck, model) = plan.case_deck(&base, case.index).map_err(|e| e.to_string())?;
//!     Ok(freqs
//!         .iter()
//!         .map(|&f| Row::new(case.index, f, "y", model.operating.conformity * f, 0.0))
//!         .collect())
//! })?;
//! assert_eq!(summary.cases, 10);
//! sweep::merge_dir(&dir)?; // DIR/sweep.csv
//! # std::fs::remove_dir_all(&dir)?;
//! # Ok(())
//! # }
//! ```
//!
//! # Directory layout and file formats
//!
//! ```text
//! DIR/sweep.json               manifest (see Manifest)
//! DIR/chunks/chunk-000000.csv  cases 0 .. chunk_size
//! DIR/chunks/chunk-000001.csv  cases chunk_size .. 2 chunk_size
//! DIR/sweep.csv                merged result (sweep merge)
//! ```
//!
//! **Manifest** (`sweep.json`, [`Manifest`]): `format` (`"wheelrail-sweep/1"`),
//! `program`, `version` (of wheelrail-io), `fingerprint`, `model`, `varied_keys`,
//! `cases`, `chunks`, `chunk_size`, `frequencies`, `columns`, `plan` (the whole
//! [`SweepPlan`], varied values included) and `base_deck` (the resolved base deck as
//! nested JSON, before the plan's `base_sets`). The **fingerprint** is
//! `fnv1a64:` + 16 hex digits of the 64-bit FNV-1a hash of the canonical JSON (object
//! keys sorted, no white space) of `{"format", "plan", "base_deck"}`. The program
//! version is recorded but not fingerprinted.
//!
//! **Rows** (chunks and merged file): the header
//! `case,<varied key>...,frequency_hz,quantity,re,im,magnitude,phase_deg`, one column
//! per varied key named by the key itself (so its unit is in the name), then one line
//! per [`Row`]. Varied values are written as in the plan (shortest round-trip decimal
//! for numbers, bare names for choices); numbers in `{:e}` form (shortest round-trip).
//! `re`, `im` and `magnitude` carry the unit of the quantity (the quantity's name
//! should say it), `phase_deg` is `atan2(im, re)` in degrees. Order: by case, then in
//! the order the solver produced the rows.
//!
//! **Chunk completeness rule**: a chunk file is the header, its rows, and a last line
//!
//! ```text
//! #wheelrail-sweep-chunk chunk=3 cases=30..40 rows=1230 fnv1a64=<16 hex> sweep=<fingerprint>
//! ```
//!
//! where `rows` counts the data lines and `fnv1a64` hashes every byte before this line.
//! A chunk counts as finished only if this line is present and all of it checks out
//! (chunk index, case range, row count, hash, sweep fingerprint, header). Anything else
//! (missing, truncated, edited, from another sweep) is recomputed on the next run.
//! Files are written to a temporary name in the same directory, flushed to disk and
//! renamed, so a crash leaves at worst a stray `.chunk-NNNNNN.csv.tmp-*` file, which is
//! ignored (never read, never deleted: on a shared file system it may belong to a
//! shard that is still running).
//!
//! # Shards
//!
//! A [`Shard`] `K/N` runs only the chunks `c` with `c % N == K`. Shards may run into the
//! same directory (on a shared file system) or into different ones; [`merge`] accepts
//! several directories holding the same sweep.

use std::fmt::Write as _;
use std::io::Write as _;
use std::ops::Range;
use std::path::{Path, PathBuf};
use std::str::FromStr;
use std::sync::atomic::{AtomicBool, AtomicU64, AtomicUsize, Ordering};
use std::sync::Mutex;

use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use wheelrail::params::{FrequencyGrid, Spacing};
use wheelrail::Model;

use crate::deck::{Deck, DeckError, Origin};
use crate::spec::{self, Kind, Param, Value};

/// Format tag of the manifest and chunk files.
pub const FORMAT: &str = "wheelrail-sweep/1";
/// File name of the manifest inside a sweep directory.
pub const MANIFEST_FILE: &str = "sweep.json";
/// Sub-directory of a sweep directory holding the chunk files.
pub const CHUNKS_DIR: &str = "chunks";
/// File name of the merged CSV inside a sweep directory.
pub const MERGED_CSV: &str = "sweep.csv";
/// A chunk size suitable when the caller has no better idea (cases per chunk).
pub const DEFAULT_CHUNK_SIZE: usize = 16;

const FOOTER_TAG: &str = "#wheelrail-sweep-chunk";

// ---------------------------------------------------------------------------------------
// Errors

/// What can go wrong in a sweep.
#[derive(Debug, thiserror::Error)]
pub enum SweepError {
    /// A deck error: bad `--vary` or `--set`, or a case whose deck does not validate.
    #[error("{0}")]
    Deck(#[from] DeckError),
    /// An invalid plan, shard or option (the message names the offending value).
    #[error("{0}")]
    Invalid(String),
    /// A file could not be read or written.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file or directory.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// The directory holds a manifest of a different sweep.
    #[error(
        "{} holds a different sweep (fingerprint {found}, this sweep {expected}); use another directory or --force",
        dir.display()
    )]
    Mismatch {
        /// The sweep directory.
        dir: PathBuf,
        /// Fingerprint found in its manifest.
        found: String,
        /// Fingerprint of the sweep being run or merged.
        expected: String,
    },
    /// A manifest that cannot be read.
    #[error("{}: not a wheelrail sweep manifest: {reason}", path.display())]
    Manifest {
        /// The manifest file.
        path: PathBuf,
        /// What is wrong with it.
        reason: String,
    },
    /// The solver failed for a case; chunks finished before stay on disk.
    #[error("case {case} ({values}) failed: {message}")]
    Solve {
        /// Case index.
        case: usize,
        /// The case's varied values, `key=value, ...`.
        values: String,
        /// The solver's message.
        message: String,
    },
    /// Chunks missing at merge time.
    #[error(
        "{n} of {total} chunks missing (or incomplete) in {dirs}: {list}; run the missing shards (or re-run the sweep) first",
        n = .chunks.len(),
        list = index_ranges(.chunks),
    )]
    Missing {
        /// Indices of the missing chunks, ascending.
        chunks: Vec<usize>,
        /// Number of chunks of the sweep.
        total: usize,
        /// The directories searched, for the message.
        dirs: String,
    },
}

fn io_err(path: &Path) -> impl FnOnce(std::io::Error) -> SweepError + '_ {
    move |source| SweepError::Io {
        path: path.to_path_buf(),
        source,
    }
}

/// `0-3, 7, 9-12`.
fn index_ranges(ix: &[usize]) -> String {
    let mut out = Vec::new();
    let mut i = 0;
    while i < ix.len() {
        let mut j = i;
        while j + 1 < ix.len() && ix[j + 1] == ix[j] + 1 {
            j += 1;
        }
        out.push(if j > i {
            format!("{}-{}", ix[i], ix[j])
        } else {
            ix[i].to_string()
        });
        i = j + 1;
    }
    out.join(", ")
}

// ---------------------------------------------------------------------------------------
// Varied keys

/// How the values of a [`Vary`] were generated.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "lowercase")]
pub enum Grid {
    /// `START:STOP:N`, evenly spaced, both ends included (`START` alone when N = 1).
    Linear {
        /// First value (the key's unit).
        start: f64,
        /// Last value (the key's unit).
        stop: f64,
        /// Number of values, ≥ 1.
        points: usize,
    },
    /// `log:START:STOP:N`, evenly spaced in the logarithm, both ends included.
    Log {
        /// First value (the key's unit), > 0.
        start: f64,
        /// Last value (the key's unit), > 0.
        stop: f64,
        /// Number of values, ≥ 1.
        points: usize,
    },
    /// `v1,v2,...`, an explicit list.
    List,
}

/// One varied deck key and its values, in sweep order.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Vary {
    /// Full dotted deck key, e.g. `contact.conformity`.
    pub key: String,
    /// How the values were generated.
    pub grid: Grid,
    /// The values in canonical deck form: shortest round-trip decimal for numbers
    /// (`20.0`, `1e-7`), bare names for choices (`soft`).
    pub values: Vec<String>,
}

fn vary_error(arg: &str, message: String, help: Option<String>) -> DeckError {
    DeckError {
        message: format!("--vary {arg}: {message}"),
        origin: Origin::Default,
        help,
    }
}

const VARY_HELP: &str =
    "use KEY=START:STOP:N, KEY=log:START:STOP:N or KEY=v1,v2,... (e.g. contact.conformity=20:100:81)";

/// The schema entry of a key that may be varied, or an error naming the key.
fn varied_param(key: &str, arg: &str) -> Result<&'static Param, DeckError> {
    match spec::find(key) {
        Some(p) if p.key.starts_with("frequency.") => Err(vary_error(
            arg,
            format!(
                "`{key}` cannot be varied: the frequency grid is the sweep's own axis (give it as the sweep's frequency grid)"
            ),
            None,
        )),
        Some(p) => Ok(p),
        None => {
            // Reuse the deck's unknown-key message and its "did you mean" hint.
            let probe = Deck::new().apply_set(&format!("{key}=0"));
            let (message, help) = match probe {
                Err(e) => (e.message, e.help),
                Ok(()) => (format!("unknown key `{key}`"), None),
            };
            Err(vary_error(arg, message, help))
        }
    }
}

/// The `KEY=VALUE` text that sets `raw` for `param` (choice names quoted for TOML).
fn set_arg(param: &Param, raw: &str) -> String {
    match param.kind {
        Kind::Choice(_) if !raw.starts_with('"') => format!("{}=\"{raw}\"", param.key),
        _ => format!("{}={raw}", param.key),
    }
}

/// Check `raw` against the schema by applying it to a deck; return its canonical text.
fn canonical_value(param: &'static Param, raw: &str, arg: &str) -> Result<String, DeckError> {
    let raw = raw.trim();
    if raw.is_empty() {
        return Err(vary_error(
            arg,
            format!("empty value for `{}`", param.key),
            Some(VARY_HELP.into()),
        ));
    }
    let mut deck = Deck::new();
    deck.apply_set(&set_arg(param, raw))
        .map_err(|e| vary_error(arg, format!("value `{raw}` refused: {}", e.message), e.help))?;
    match deck.value(param.key) {
        Some(Value::Float(x)) => Ok(spec::format_float(x)),
        Some(Value::Int(i)) => Ok(i.to_string()),
        Some(Value::Str(s)) => Ok(s),
        None => Err(vary_error(
            arg,
            format!("unknown key `{}`", param.key),
            None,
        )),
    }
}

fn grid_number(text: &str, what: &str, arg: &str) -> Result<f64, DeckError> {
    let t = text.trim();
    let x: f64 = t.parse().map_err(|_| {
        vary_error(
            arg,
            format!("{what} `{t}` is not a number"),
            Some(VARY_HELP.into()),
        )
    })?;
    if !x.is_finite() {
        return Err(vary_error(
            arg,
            format!("{what} `{t}` is not finite"),
            Some(VARY_HELP.into()),
        ));
    }
    Ok(x)
}

/// Grid values: both ends exact, interior points computed from the ends (not by
/// accumulation) and rounded to 15 significant digits, so that a decimal grid gives
/// decimal values (`0.2:0.4:3` → 0.2, 0.3, 0.4, not 0.30000000000000004).
fn grid_values(start: f64, stop: f64, points: usize, log: bool) -> Vec<f64> {
    if points == 1 {
        return vec![start];
    }
    let m = (points - 1) as f64;
    (0..points)
        .map(|i| {
            if i == 0 {
                start
            } else if i == points - 1 {
                stop
            } else if log {
                let (a, b) = (start.log10(), stop.log10());
                round15(10f64.powf((a * (m - i as f64) + b * i as f64) / m))
            } else {
                round15((start * (m - i as f64) + stop * i as f64) / m)
            }
        })
        .collect()
}

/// `x` rounded to 15 significant digits (the most that survive a decimal round trip).
fn round15(x: f64) -> f64 {
    format!("{x:.14e}").parse().unwrap_or(x)
}

impl Vary {
    /// Parse `KEY=START:STOP:N`, `KEY=lin:START:STOP:N`, `KEY=log:START:STOP:N` or
    /// `KEY=v1,v2,...` (a single value is a list of one). The key must be a deck key
    /// (not `frequency.*`, which is the sweep's own axis); every value is checked
    /// against the key's type and range. Errors name the argument, key and value.
    pub fn parse(arg: &str) -> Result<Vary, DeckError> {
        let Some((key, rhs)) = arg.split_once('=') else {
            return Err(vary_error(
                arg,
                "expected KEY=VALUES".into(),
                Some(VARY_HELP.into()),
            ));
        };
        let key = key.trim();
        let rhs = rhs.trim();
        let param = varied_param(key, arg)?;
        let (log, grid_text) = if let Some(r) = rhs.strip_prefix("log:") {
            (true, Some(r))
        } else if let Some(r) = rhs.strip_prefix("lin:") {
            (false, Some(r))
        } else if rhs.contains(':') {
            (false, Some(rhs))
        } else {
            (false, None)
        };
        match grid_text {
            Some(g) => {
                let parts: Vec<&str> = g.split(':').collect();
                if parts.len() != 3 {
                    return Err(vary_error(
                        arg,
                        format!("a grid needs START:STOP:N, found `{rhs}`"),
                        Some(VARY_HELP.into()),
                    ));
                }
                let start = grid_number(parts[0], "START", arg)?;
                let stop = grid_number(parts[1], "STOP", arg)?;
                let n_text = parts[2].trim();
                let points: usize = n_text.parse().map_err(|_| {
                    vary_error(
                        arg,
                        format!("N `{n_text}` is not a whole number ≥ 1"),
                        Some(VARY_HELP.into()),
                    )
                })?;
                Self::grid_in(param, start, stop, points, log, arg)
            }
            None => {
                let items: Vec<&str> = rhs.split(',').collect();
                Self::list_in(param, &items, arg)
            }
        }
    }

    /// `points` evenly spaced values of `key` from `start` to `stop` (both included).
    pub fn linear(key: &str, start: f64, stop: f64, points: usize) -> Result<Vary, DeckError> {
        let arg = format!("{key}={start}:{stop}:{points}");
        let param = varied_param(key, &arg)?;
        Self::grid_in(param, start, stop, points, false, &arg)
    }

    /// `points` log-spaced values of `key` from `start` to `stop` (both > 0, included).
    pub fn log(key: &str, start: f64, stop: f64, points: usize) -> Result<Vary, DeckError> {
        let arg = format!("{key}=log:{start}:{stop}:{points}");
        let param = varied_param(key, &arg)?;
        Self::grid_in(param, start, stop, points, true, &arg)
    }

    /// An explicit list of values of `key` (numbers, or names for choice keys).
    pub fn list<S: AsRef<str>>(key: &str, values: &[S]) -> Result<Vary, DeckError> {
        let items: Vec<&str> = values.iter().map(|v| v.as_ref()).collect();
        let arg = format!("{key}={}", items.join(","));
        let param = varied_param(key, &arg)?;
        Self::list_in(param, &items, &arg)
    }

    fn grid_in(
        param: &'static Param,
        start: f64,
        stop: f64,
        points: usize,
        log: bool,
        arg: &str,
    ) -> Result<Vary, DeckError> {
        if !start.is_finite() || !stop.is_finite() {
            return Err(vary_error(
                arg,
                format!("START = {start} and STOP = {stop} must be finite"),
                None,
            ));
        }
        if points == 0 {
            return Err(vary_error(arg, "N must be at least 1".into(), None));
        }
        let is_int = match param.kind {
            Kind::Choice(_) => {
                return Err(vary_error(
                    arg,
                    format!(
                        "`{}` is a choice key ({}); list its values, e.g. {}={}",
                        param.key,
                        param.kind.describe(param.unit),
                        param.key,
                        match param.kind {
                            Kind::Choice(c) => c.join(","),
                            _ => String::new(),
                        }
                    ),
                    None,
                ))
            }
            Kind::Int { .. } => true,
            Kind::Float { .. } => false,
        };
        if log && (start <= 0.0 || stop <= 0.0) {
            return Err(vary_error(
                arg,
                format!("log spacing needs START > 0 and STOP > 0, found {start} and {stop}"),
                None,
            ));
        }
        let mut values = Vec::with_capacity(points);
        for x in grid_values(start, stop, points, log) {
            let raw = if is_int {
                let r = x.round();
                if (x - r).abs() > 1e-9 * x.abs().max(1.0) {
                    return Err(vary_error(
                        arg,
                        format!("`{}` takes whole numbers; the grid gives {x}", param.key),
                        None,
                    ));
                }
                format!("{}", r as i64)
            } else {
                spec::format_float(x)
            };
            values.push(canonical_value(param, &raw, arg)?);
        }
        let grid = if log {
            Grid::Log {
                start,
                stop,
                points,
            }
        } else {
            Grid::Linear {
                start,
                stop,
                points,
            }
        };
        Ok(Vary {
            key: param.key.to_string(),
            grid,
            values,
        })
    }

    fn list_in(param: &'static Param, items: &[&str], arg: &str) -> Result<Vary, DeckError> {
        if items.is_empty() {
            return Err(vary_error(arg, "no values".into(), Some(VARY_HELP.into())));
        }
        let values = items
            .iter()
            .map(|raw| canonical_value(param, raw, arg))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Vary {
            key: param.key.to_string(),
            grid: Grid::List,
            values,
        })
    }

    /// Number of values.
    pub fn len(&self) -> usize {
        self.values.len()
    }

    /// True when there are no values (never for a parsed or validated `Vary`).
    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }

    /// Re-check a `Vary` that did not come from the constructors (e.g. read from JSON).
    pub fn check(&self) -> Result<(), DeckError> {
        let arg = format!("{}={}", self.key, self.values.join(","));
        let param = varied_param(&self.key, &arg)?;
        if self.values.is_empty() {
            return Err(vary_error(&arg, "no values".into(), None));
        }
        for v in &self.values {
            canonical_value(param, v, &arg)?;
        }
        Ok(())
    }
}

impl FromStr for Vary {
    type Err = DeckError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Vary::parse(s)
    }
}

// ---------------------------------------------------------------------------------------
// Frequency axis

/// Spacing of the sweep's frequency axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum FrequencySpacing {
    /// Logarithmic.
    Log,
    /// Linear.
    Linear,
}

/// The frequency axis of a sweep (the same for every case).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FrequencyAxis {
    /// First frequency (Hz), > 0.
    pub start_hz: f64,
    /// Last frequency (Hz), > start when `points` > 1.
    pub stop_hz: f64,
    /// Number of frequencies, ≥ 1 (`start_hz` only when 1).
    pub points: usize,
    /// Spacing.
    pub spacing: FrequencySpacing,
}

impl FrequencyAxis {
    /// The axis of a model's frequency grid (the deck's `frequency.*` keys).
    pub fn from_grid(grid: &FrequencyGrid) -> Self {
        FrequencyAxis {
            start_hz: grid.start_hz,
            stop_hz: grid.stop_hz,
            points: grid.points,
            spacing: match grid.spacing {
                Spacing::Log => FrequencySpacing::Log,
                Spacing::Linear => FrequencySpacing::Linear,
            },
        }
    }

    /// The same axis as a model frequency grid.
    pub fn to_grid(&self) -> FrequencyGrid {
        FrequencyGrid {
            start_hz: self.start_hz,
            stop_hz: self.stop_hz,
            points: self.points,
            spacing: match self.spacing {
                FrequencySpacing::Log => Spacing::Log,
                FrequencySpacing::Linear => Spacing::Linear,
            },
        }
    }

    /// The frequencies (Hz), computed exactly as [`FrequencyGrid::frequencies_hz`].
    pub fn frequencies_hz(&self) -> Vec<f64> {
        self.to_grid().frequencies_hz()
    }

    /// Check the axis; the error names the offending values.
    pub fn check(&self) -> Result<(), SweepError> {
        let (a, b, n) = (self.start_hz, self.stop_hz, self.points);
        if !(a.is_finite() && a > 0.0) {
            return Err(SweepError::Invalid(format!(
                "frequency start {a} Hz must be a finite number > 0"
            )));
        }
        if n == 0 {
            return Err(SweepError::Invalid(
                "frequency points must be at least 1".into(),
            ));
        }
        if n > 1 && !(b.is_finite() && b > a) {
            return Err(SweepError::Invalid(format!(
                "frequency stop {b} Hz must be finite and greater than start {a} Hz"
            )));
        }
        Ok(())
    }
}

// ---------------------------------------------------------------------------------------
// Plan and cases

/// One case of a sweep: its index and the varied values.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Case {
    /// Case index, 0-based, row-major over the varied keys (first key slowest).
    pub index: usize,
    /// (key, canonical value) for each varied key, in plan order.
    pub values: Vec<(String, String)>,
}

impl Case {
    /// `key=value, key=value` (or `no varied keys`), for messages.
    pub fn describe(&self) -> String {
        if self.values.is_empty() {
            return "no varied keys".into();
        }
        self.values
            .iter()
            .map(|(k, v)| format!("{k}={v}"))
            .collect::<Vec<_>>()
            .join(", ")
    }
}

/// A whole sweep, serialisable and indexable.
///
/// The base deck (reference state, preset, deck file) is not part of the plan: pass it
/// to [`SweepPlan::case_deck`] and [`run`]. For a self-contained plan (e.g. one handed
/// to Python), put [`resolved_sets`] of the base deck into `base_sets` and use
/// [`Deck::new`] as the base.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SweepPlan {
    /// Name of the model solved for each case (recorded; the solver interprets it).
    pub model: String,
    /// `KEY=VALUE` overrides applied to the base deck before the varied values.
    pub base_sets: Vec<String>,
    /// Varied keys; the first changes slowest.
    pub varies: Vec<Vary>,
    /// The frequency axis.
    pub frequency: FrequencyAxis,
    /// Cases per chunk file, ≥ 1.
    pub chunk_size: usize,
}

/// Every key of a deck as `KEY=VALUE` (TOML values that read back exactly), so that
/// applying them to [`Deck::new`] reproduces the deck.
pub fn resolved_sets(deck: &Deck) -> Vec<String> {
    spec::params()
        .iter()
        .filter_map(|p| deck.value(p.key).map(|v| format!("{}={v}", p.key)))
        .collect()
}

impl SweepPlan {
    /// A checked plan (see [`SweepPlan::validate`]).
    pub fn new(
        model: impl Into<String>,
        base_sets: Vec<String>,
        varies: Vec<Vary>,
        frequency: FrequencyAxis,
        chunk_size: usize,
    ) -> Result<SweepPlan, SweepError> {
        let plan = SweepPlan {
            model: model.into(),
            base_sets,
            varies,
            frequency,
            chunk_size,
        };
        plan.validate()?;
        Ok(plan)
    }

    /// Check the plan: base overrides readable, varied keys valid and distinct, values
    /// in range, frequency axis valid, chunk size ≥ 1, case count representable.
    /// Relations between keys are checked per case by [`SweepPlan::case_deck`].
    pub fn validate(&self) -> Result<(), SweepError> {
        let mut probe = Deck::new();
        for s in &self.base_sets {
            probe.apply_set(s)?;
        }
        for (i, v) in self.varies.iter().enumerate() {
            v.check()?;
            if self.varies[..i].iter().any(|w| w.key == v.key) {
                return Err(SweepError::Invalid(format!(
                    "`{}` is varied twice; give all its values in one --vary",
                    v.key
                )));
            }
        }
        self.frequency.check()?;
        if self.chunk_size == 0 {
            return Err(SweepError::Invalid("chunk size must be at least 1".into()));
        }
        let mut n: usize = 1;
        for v in &self.varies {
            n = n.checked_mul(v.len()).ok_or_else(|| {
                SweepError::Invalid(format!(
                    "the grid has too many cases ({})",
                    self.varies
                        .iter()
                        .map(|v| v.len().to_string())
                        .collect::<Vec<_>>()
                        .join(" × ")
                ))
            })?;
        }
        Ok(())
    }

    /// Number of cases: the product of the numbers of values (1 with no varied key).
    pub fn n_cases(&self) -> usize {
        self.varies
            .iter()
            .fold(1usize, |n, v| n.saturating_mul(v.len()))
    }

    /// Number of chunks.
    pub fn n_chunks(&self) -> usize {
        self.n_cases().div_ceil(self.chunk_size.max(1))
    }

    /// The cases of chunk `c`.
    pub fn chunk_cases(&self, c: usize) -> Range<usize> {
        let size = self.chunk_size.max(1);
        let n = self.n_cases();
        let start = c.saturating_mul(size).min(n);
        start..start.saturating_add(size).min(n)
    }

    /// The chunk holding case `i`.
    pub fn chunk_of(&self, i: usize) -> usize {
        i / self.chunk_size.max(1)
    }

    /// The chunks a shard runs (all chunks without a shard), ascending.
    pub fn chunks_for(&self, shard: Option<Shard>) -> Vec<usize> {
        (0..self.n_chunks())
            .filter(|c| shard.is_none_or(|s| s.contains(*c)))
            .collect()
    }

    /// Case `i` (row-major, first varied key slowest), or `None` past the end.
    pub fn case(&self, i: usize) -> Option<Case> {
        if i >= self.n_cases() {
            return None;
        }
        let mut rest = i;
        let mut values = vec![(String::new(), String::new()); self.varies.len()];
        for (slot, v) in values.iter_mut().zip(&self.varies).rev() {
            let n = v.len();
            *slot = (v.key.clone(), v.values[rest % n].clone());
            rest /= n;
        }
        Some(Case { index: i, values })
    }

    /// All cases, in index order.
    pub fn cases(&self) -> Vec<Case> {
        (0..self.n_cases()).filter_map(|i| self.case(i)).collect()
    }

    /// The `KEY=VALUE` overrides of case `i`, in the order they are applied: the base
    /// overrides, then the varied values.
    pub fn case_sets(&self, i: usize) -> Option<Vec<String>> {
        let case = self.case(i)?;
        let mut sets = self.base_sets.clone();
        for (k, v) in &case.values {
            match spec::find(k) {
                Some(p) => sets.push(set_arg(p, v)),
                None => sets.push(format!("{k}={v}")),
            }
        }
        Some(sets)
    }

    /// The deck of case `i`: a clone of `base` (which already holds preset and deck
    /// file) with the base overrides and the case's values applied, and its validated
    /// model. Errors name the case and its values.
    pub fn case_deck(&self, base: &Deck, i: usize) -> Result<(Deck, Model), DeckError> {
        let Some(case) = self.case(i) else {
            return Err(DeckError {
                message: format!(
                    "case {i} does not exist: the sweep has {} cases (0 to {})",
                    self.n_cases(),
                    self.n_cases().saturating_sub(1)
                ),
                origin: Origin::Default,
                help: None,
            });
        };
        let mut deck = base.clone();
        for s in &self.base_sets {
            deck.apply_set(s)?;
        }
        let in_case = |e: DeckError| DeckError {
            message: format!("case {i} ({}): {}", case.describe(), e.message),
            origin: e.origin,
            help: e.help,
        };
        for (k, v) in &case.values {
            let arg = match spec::find(k) {
                Some(p) => set_arg(p, v),
                None => format!("{k}={v}"),
            };
            deck.apply_set(&arg).map_err(in_case)?;
        }
        let model = deck.validate().map_err(in_case)?;
        Ok((deck, model))
    }

    /// The frequencies (Hz) of the axis.
    pub fn frequencies_hz(&self) -> Vec<f64> {
        self.frequency.frequencies_hz()
    }

    /// The varied keys, in plan order.
    pub fn varied_keys(&self) -> Vec<String> {
        self.varies.iter().map(|v| v.key.clone()).collect()
    }

    /// The CSV columns: `case`, the varied keys, `frequency_hz`, `quantity`, `re`,
    /// `im`, `magnitude`, `phase_deg`.
    pub fn columns(&self) -> Vec<String> {
        let mut c = vec!["case".to_string()];
        c.extend(self.varied_keys());
        c.extend(
            [
                "frequency_hz",
                "quantity",
                "re",
                "im",
                "magnitude",
                "phase_deg",
            ]
            .iter()
            .map(|s| s.to_string()),
        );
        c
    }

    /// The CSV header line, with its newline.
    pub fn csv_header(&self) -> String {
        let mut h = self
            .columns()
            .iter()
            .map(|c| csv_field(c))
            .collect::<Vec<_>>()
            .join(",");
        h.push('\n');
        h
    }

    /// Pretty JSON of the plan.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_default()
    }

    /// Read a plan from JSON and check it.
    pub fn from_json(text: &str) -> Result<SweepPlan, SweepError> {
        let plan: SweepPlan = serde_json::from_str(text)
            .map_err(|e| SweepError::Invalid(format!("not a sweep plan: {e}")))?;
        plan.validate()?;
        Ok(plan)
    }

    /// The sweep fingerprint for this plan on `base` (see the module documentation).
    pub fn fingerprint(&self, base: &Deck) -> Result<String, SweepError> {
        let plan = serde_json::to_value(self)
            .map_err(|e| SweepError::Invalid(format!("cannot serialise the plan: {e}")))?;
        let doc = serde_json::json!({
            "format": FORMAT,
            "plan": plan,
            "base_deck": base.to_json(),
        });
        let mut text = String::new();
        canonical_json(&doc, &mut text);
        Ok(format!("fnv1a64:{:016x}", fnv1a64(text.as_bytes())))
    }
}

// ---------------------------------------------------------------------------------------
// Shards

/// Shard `index/count`: the chunks `c` with `c % count == index`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Shard {
    /// This shard, 0-based, < `count`.
    pub index: usize,
    /// Number of shards, ≥ 1.
    pub count: usize,
}

impl Shard {
    /// A checked shard.
    pub fn new(index: usize, count: usize) -> Result<Shard, SweepError> {
        if count == 0 {
            return Err(SweepError::Invalid(format!(
                "--shard {index}/{count}: the number of shards must be at least 1"
            )));
        }
        if index >= count {
            return Err(SweepError::Invalid(format!(
                "--shard {index}/{count}: K must be from 0 to {} (shards are numbered from 0)",
                count - 1
            )));
        }
        Ok(Shard { index, count })
    }

    /// Whether chunk `c` belongs to this shard.
    pub fn contains(&self, c: usize) -> bool {
        self.count > 0 && c % self.count == self.index
    }
}

impl FromStr for Shard {
    type Err = SweepError;
    /// Parse `K/N` (0 ≤ K < N).
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let bad = |why: &str| {
            SweepError::Invalid(format!(
                "--shard `{s}`: {why}; expected K/N with 0 ≤ K < N, e.g. 0/4 (for a Slurm array: $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT)"
            ))
        };
        let Some((k, n)) = s.split_once('/') else {
            return Err(bad("no `/`"));
        };
        let k: usize = k
            .trim()
            .parse()
            .map_err(|_| bad("K is not a whole number"))?;
        let n: usize = n
            .trim()
            .parse()
            .map_err(|_| bad("N is not a whole number"))?;
        Shard::new(k, n)
    }
}

impl std::fmt::Display for Shard {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

// ---------------------------------------------------------------------------------------
// Rows and CSV

/// One result: a complex quantity of one case at one frequency.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// Case index (must be the case being solved).
    pub case: usize,
    /// Frequency (Hz).
    pub frequency_hz: f64,
    /// Quantity name; it should carry the unit, e.g. `h33_m_per_n`.
    pub quantity: String,
    /// Real part (the quantity's unit).
    pub re: f64,
    /// Imaginary part (the quantity's unit).
    pub im: f64,
}

impl Row {
    /// A row.
    pub fn new(
        case: usize,
        frequency_hz: f64,
        quantity: impl Into<String>,
        re: f64,
        im: f64,
    ) -> Row {
        Row {
            case,
            frequency_hz,
            quantity: quantity.into(),
            re,
            im,
        }
    }

    /// |re + i im| (the quantity's unit).
    pub fn magnitude(&self) -> f64 {
        self.re.hypot(self.im)
    }

    /// atan2(im, re) in degrees, in (−180, 180].
    pub fn phase_deg(&self) -> f64 {
        self.im.atan2(self.re).to_degrees()
    }
}

/// A CSV field, quoted when it holds a comma, quote or line break.
fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// Split one CSV line (no line break) into fields, honouring quotes.
#[cfg_attr(not(feature = "parquet"), allow(dead_code))]
fn split_csv_line(line: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut cur = String::new();
    let mut quoted = false;
    let mut chars = line.chars().peekable();
    while let Some(ch) = chars.next() {
        match (quoted, ch) {
            (true, '"') if chars.peek() == Some(&'"') => {
                cur.push('"');
                chars.next();
            }
            (true, '"') => quoted = false,
            (false, '"') if cur.is_empty() => quoted = true,
            (false, ',') => out.push(std::mem::take(&mut cur)),
            (_, c) => cur.push(c),
        }
    }
    out.push(cur);
    out
}

/// The CSV lines of one case's rows; the number of rows.
fn case_lines(case: &Case, rows: &[Row]) -> Result<(String, usize), String> {
    let mut prefix = case.index.to_string();
    for (_, v) in &case.values {
        prefix.push(',');
        prefix.push_str(&csv_field(v));
    }
    let mut out = String::with_capacity(rows.len() * 96);
    for r in rows {
        if r.quantity.is_empty() || r.quantity.contains(['\n', '\r']) {
            return Err(format!(
                "the solver returned the quantity name {:?}; names must be non-empty, on one line",
                r.quantity
            ));
        }
        if r.case != case.index {
            return Err(format!(
                "the solver returned a row for case {} while solving case {}",
                r.case, case.index
            ));
        }
        let _ = writeln!(
            out,
            "{prefix},{:e},{},{:e},{:e},{:e},{:e}",
            r.frequency_hz,
            csv_field(&r.quantity),
            r.re,
            r.im,
            r.magnitude(),
            r.phase_deg()
        );
    }
    Ok((out, rows.len()))
}

// ---------------------------------------------------------------------------------------
// Hashing

/// 64-bit FNV-1a hash.
pub fn fnv1a64(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in bytes {
        h ^= u64::from(*b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// JSON with object keys sorted and no white space, independent of serde_json's
/// map-order feature.
fn canonical_json(v: &serde_json::Value, out: &mut String) {
    use serde_json::Value as J;
    match v {
        J::Null | J::Bool(_) | J::Number(_) | J::String(_) => out.push_str(&v.to_string()),
        J::Array(items) => {
            out.push('[');
            for (i, x) in items.iter().enumerate() {
                if i > 0 {
                    out.push(',');
                }
                canonical_json(x, out);
            }
            out.push(']');
        }
        J::Object(map) => {
            let mut keys: Vec<&String> = map.keys().collect();
            keys.sort();
            out.push('{');
            for (i, k) in keys.into_iter().enumerate() {
                if i > 0 {
                    out.push(',');
                }
                out.push_str(&J::String(k.clone()).to_string());
                out.push(':');
                if let Some(x) = map.get(k) {
                    canonical_json(x, out);
                }
            }
            out.push('}');
        }
    }
}

// ---------------------------------------------------------------------------------------
// Files

static TMP_COUNTER: AtomicU64 = AtomicU64::new(0);

/// A file written under a temporary name, flushed to disk and renamed into place.
///
/// Unlike [`crate::write::write_atomic`], the temporary name is unique per process,
/// call and time (`.NAME.tmp-PID-NANOS-COUNTER`), so concurrent writers of the same
/// target (two shards on two hosts with the same process id on a shared file system,
/// or two threads) never share a temporary file.
struct AtomicFile {
    path: PathBuf,
    tmp: PathBuf,
    file: Option<std::io::BufWriter<std::fs::File>>,
    done: bool,
}

impl AtomicFile {
    fn create(path: &Path) -> Result<AtomicFile, SweepError> {
        let dir = match path.parent() {
            Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
            _ => PathBuf::from("."),
        };
        std::fs::create_dir_all(&dir).map_err(io_err(&dir))?;
        let name = path
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_else(|| "out".into());
        let nanos = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map(|d| d.as_nanos())
            .unwrap_or(0);
        let tmp = dir.join(format!(
            ".{name}.tmp-{}-{nanos:x}-{}",
            std::process::id(),
            TMP_COUNTER.fetch_add(1, Ordering::Relaxed)
        ));
        let file = std::fs::File::create(&tmp).map_err(io_err(&tmp))?;
        Ok(AtomicFile {
            path: path.to_path_buf(),
            tmp,
            file: Some(std::io::BufWriter::new(file)),
            done: false,
        })
    }

    fn write(&mut self, bytes: &[u8]) -> Result<(), SweepError> {
        match self.file.as_mut() {
            Some(f) => f.write_all(bytes).map_err(io_err(&self.tmp)),
            None => Ok(()),
        }
    }

    fn commit(mut self) -> Result<(), SweepError> {
        if let Some(w) = self.file.take() {
            let f = w.into_inner().map_err(|e| SweepError::Io {
                path: self.tmp.clone(),
                source: e.into_error(),
            })?;
            f.sync_all().map_err(io_err(&self.tmp))?;
            drop(f);
            std::fs::rename(&self.tmp, &self.path).map_err(io_err(&self.path))?;
            // Make the rename itself durable (best effort; not possible everywhere).
            if let Some(d) = self.path.parent() {
                if let Ok(dir) = std::fs::File::open(if d.as_os_str().is_empty() {
                    Path::new(".")
                } else {
                    d
                }) {
                    let _ = dir.sync_all();
                }
            }
        }
        self.done = true;
        Ok(())
    }
}

impl Drop for AtomicFile {
    fn drop(&mut self) {
        if !self.done {
            drop(self.file.take());
            let _ = std::fs::remove_file(&self.tmp);
        }
    }
}

fn write_file_atomic(path: &Path, bytes: &[u8]) -> Result<(), SweepError> {
    let mut f = AtomicFile::create(path)?;
    f.write(bytes)?;
    f.commit()
}

/// Path of chunk `c` in a sweep directory.
pub fn chunk_path(dir: &Path, c: usize) -> PathBuf {
    dir.join(CHUNKS_DIR).join(format!("chunk-{c:06}.csv"))
}

fn is_chunk_file_name(name: &str) -> bool {
    name.strip_prefix("chunk-")
        .and_then(|r| r.strip_suffix(".csv"))
        .is_some_and(|d| !d.is_empty() && d.bytes().all(|b| b.is_ascii_digit()))
}

/// The footer line (with newline) of chunk `c` whose bytes before the footer are `body`.
fn chunk_footer(c: usize, cases: &Range<usize>, rows: usize, body: &[u8], fp: &str) -> String {
    format!(
        "{FOOTER_TAG} chunk={c} cases={}..{} rows={rows} fnv1a64={:016x} sweep={fp}\n",
        cases.start,
        cases.end,
        fnv1a64(body)
    )
}

/// Check a chunk file's text; on success return its data lines (after the header).
fn check_chunk<'a>(
    text: &'a str,
    c: usize,
    plan: &SweepPlan,
    fingerprint: &str,
) -> Result<&'a str, String> {
    let Some(body) = text.strip_suffix('\n') else {
        return Err("truncated (no final line break)".into());
    };
    let (body, footer) = match body.rfind('\n') {
        Some(i) => (&text[..=i], &body[i + 1..]),
        None => return Err("truncated (no completion line)".into()),
    };
    if !footer.starts_with(FOOTER_TAG) {
        return Err("incomplete (no completion line)".into());
    }
    let header = plan.csv_header();
    let Some(data) = body.strip_prefix(header.as_str()) else {
        return Err("its header is not this sweep's".into());
    };
    let rows = data.lines().count();
    let expected = chunk_footer(c, &plan.chunk_cases(c), rows, body.as_bytes(), fingerprint);
    if expected.trim_end() != footer {
        return Err(format!(
            "its completion line `{footer}` does not match its contents (expected `{}`)",
            expected.trim_end()
        ));
    }
    Ok(data)
}

/// State of one chunk file.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ChunkStatus {
    /// Present and complete (see the module documentation for the rule).
    Complete,
    /// No file.
    Missing,
    /// A file that is not a complete chunk of this sweep, and why.
    Invalid(String),
}

/// The state of chunk `c` of `plan` (with `fingerprint`) in `dir`.
pub fn chunk_status(dir: &Path, plan: &SweepPlan, fingerprint: &str, c: usize) -> ChunkStatus {
    let path = chunk_path(dir, c);
    match std::fs::read(&path) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => ChunkStatus::Missing,
        Err(e) => ChunkStatus::Invalid(format!("unreadable: {e}")),
        Ok(bytes) => match std::str::from_utf8(&bytes) {
            Err(_) => ChunkStatus::Invalid("not UTF-8 text".into()),
            Ok(text) => match check_chunk(text, c, plan, fingerprint) {
                Ok(_) => ChunkStatus::Complete,
                Err(why) => ChunkStatus::Invalid(why),
            },
        },
    }
}

// ---------------------------------------------------------------------------------------
// Manifest

/// The manifest `DIR/sweep.json`: everything needed to interpret, resume and merge a
/// sweep.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Manifest {
    /// Format tag, [`FORMAT`].
    pub format: String,
    /// Program name (`wheelrail`).
    pub program: String,
    /// Version of wheelrail-io that wrote the manifest (not fingerprinted).
    pub version: String,
    /// Sweep fingerprint, `fnv1a64:` + 16 hex digits.
    pub fingerprint: String,
    /// Model name.
    pub model: String,
    /// Varied keys, in plan order (their values are in `plan.varies`).
    pub varied_keys: Vec<String>,
    /// Number of cases.
    pub cases: usize,
    /// Number of chunks.
    pub chunks: usize,
    /// Cases per chunk.
    pub chunk_size: usize,
    /// Number of frequencies per case.
    pub frequencies: usize,
    /// CSV columns.
    pub columns: Vec<String>,
    /// The plan.
    pub plan: SweepPlan,
    /// The resolved base deck (nested JSON), before `plan.base_sets`.
    pub base_deck: serde_json::Value,
}

impl Manifest {
    /// The manifest of `plan` on `base`.
    pub fn new(plan: &SweepPlan, base: &Deck) -> Result<Manifest, SweepError> {
        Ok(Manifest {
            format: FORMAT.into(),
            program: "wheelrail".into(),
            version: env!("CARGO_PKG_VERSION").into(),
            fingerprint: plan.fingerprint(base)?,
            model: plan.model.clone(),
            varied_keys: plan.varied_keys(),
            cases: plan.n_cases(),
            chunks: plan.n_chunks(),
            chunk_size: plan.chunk_size,
            frequencies: plan.frequency.points,
            columns: plan.columns(),
            plan: plan.clone(),
            base_deck: base.to_json(),
        })
    }

    /// Read `DIR/sweep.json`; `Ok(None)` when there is none.
    pub fn read(dir: &Path) -> Result<Option<Manifest>, SweepError> {
        let path = dir.join(MANIFEST_FILE);
        match std::fs::metadata(&path) {
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(None),
            _ => Manifest::read_file(&path).map(Some),
        }
    }

    /// Read a manifest file (e.g. the one [`merge`] writes beside its output).
    pub fn read_file(path: &Path) -> Result<Manifest, SweepError> {
        let path = path.to_path_buf();
        let text = std::fs::read_to_string(&path).map_err(io_err(&path))?;
        let m: Manifest = serde_json::from_str(&text).map_err(|e| SweepError::Manifest {
            path: path.clone(),
            reason: e.to_string(),
        })?;
        if m.format != FORMAT {
            return Err(SweepError::Manifest {
                path,
                reason: format!("format `{}`, this program reads `{FORMAT}`", m.format),
            });
        }
        Ok(m)
    }

    /// Pretty JSON text.
    pub fn to_json(&self) -> String {
        let mut s = serde_json::to_string_pretty(self).unwrap_or_default();
        s.push('\n');
        s
    }
}

/// Create the manifest, or check that the directory's manifest is this sweep's.
fn prepare_dir(dir: &Path, manifest: &Manifest, force: bool) -> Result<(), SweepError> {
    let chunks = dir.join(CHUNKS_DIR);
    std::fs::create_dir_all(&chunks).map_err(io_err(&chunks))?;
    let existing = match Manifest::read(dir) {
        // With force, an unreadable manifest is replaced like a different sweep's.
        Err(_) if force => Some(None),
        Err(e) => return Err(e),
        Ok(m) => m.map(|m| Some(m.fingerprint)),
    };
    match &existing {
        // This sweep already: resume, even with force (so that every task of a job
        // array may pass --force without deleting the others' chunks).
        Some(Some(fp)) if *fp == manifest.fingerprint => return Ok(()),
        Some(Some(fp)) if !force => {
            return Err(SweepError::Mismatch {
                dir: dir.to_path_buf(),
                found: fp.clone(),
                expected: manifest.fingerprint.clone(),
            })
        }
        _ => {}
    }
    if force && existing.is_some() {
        // Remove the results of whatever sweep was here (our file names only).
        let merged = dir.join(MERGED_CSV);
        match std::fs::remove_file(&merged) {
            Err(e) if e.kind() != std::io::ErrorKind::NotFound => return Err(io_err(&merged)(e)),
            _ => {}
        }
        let entries = std::fs::read_dir(&chunks).map_err(io_err(&chunks))?;
        for entry in entries {
            let entry = entry.map_err(io_err(&chunks))?;
            if is_chunk_file_name(&entry.file_name().to_string_lossy()) {
                let p = entry.path();
                std::fs::remove_file(&p).map_err(io_err(&p))?;
            }
        }
    }
    let path = dir.join(MANIFEST_FILE);
    write_file_atomic(&path, manifest.to_json().as_bytes())?;
    // Another shard may have raced us with a different sweep: read back and compare.
    match Manifest::read(dir)? {
        Some(m) if m.fingerprint == manifest.fingerprint => Ok(()),
        Some(m) => Err(SweepError::Mismatch {
            dir: dir.to_path_buf(),
            found: m.fingerprint,
            expected: manifest.fingerprint.clone(),
        }),
        None => Err(SweepError::Manifest {
            path,
            reason: "vanished right after it was written".into(),
        }),
    }
}

// ---------------------------------------------------------------------------------------
// Running

/// Options of [`run`].
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct RunOptions {
    /// Run only this shard's chunks (all chunks when `None`).
    pub shard: Option<Shard>,
    /// Worker threads (≥ 1); `None` = all available cores.
    pub threads: Option<usize>,
    /// Show a progress bar on stderr (only if stderr is a terminal).
    pub progress: bool,
    /// Replace a different sweep: if the directory's manifest is another sweep's (or
    /// unreadable), delete its chunk files and merged CSV and start this sweep. Without
    /// it, that is an error. A directory already holding this sweep is resumed either
    /// way (force never discards this sweep's finished chunks).
    pub force: bool,
}

/// What [`run`] did.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct RunSummary {
    /// Cases in the sweep.
    pub cases: usize,
    /// Chunks in the sweep.
    pub chunks: usize,
    /// Chunks of this shard (all chunks without a shard).
    pub chunks_in_shard: usize,
    /// Chunks found complete and skipped.
    pub chunks_skipped: usize,
    /// Chunks found present but incomplete or damaged, and recomputed.
    pub chunks_replaced: usize,
    /// Chunks written by this run (replaced ones included).
    pub chunks_written: usize,
    /// Calls of the solver.
    pub cases_solved: usize,
}

struct ChunkSlot {
    index: usize,
    cases: Range<usize>,
    parts: Vec<Option<(String, usize)>>,
    remaining: usize,
}

/// Solve the cases of `plan` on `base` and write them, chunk by chunk, into `dir`.
///
/// - Every case deck is validated before any solving; the first invalid case (lowest
///   index) is reported.
/// - `dir/sweep.json` is created, or checked to be this sweep's (else
///   [`SweepError::Mismatch`], unless `opts.force`).
/// - Complete chunks of the selected shard are skipped; the others are solved in
///   parallel over cases on a local rayon pool of `opts.threads` threads, roughly in
///   case order. `solve` may itself use rayon (e.g. over frequencies): it runs inside
///   the same pool. A chunk is written as soon as all its cases are solved.
/// - Output does not depend on the number of threads or their timing.
/// - A solver error or panic stops the run (no new case starts) and is returned as
///   [`SweepError::Solve`] naming the case and its values; chunks already written stay.
pub fn run<F>(
    plan: &SweepPlan,
    base: &Deck,
    dir: &Path,
    opts: &RunOptions,
    solve: F,
) -> Result<RunSummary, SweepError>
where
    F: Fn(&Case) -> Result<Vec<Row>, String> + Sync,
{
    plan.validate()?;
    let threads = match opts.threads {
        Some(0) => {
            return Err(SweepError::Invalid(
                "--threads 0: the number of threads must be at least 1".into(),
            ))
        }
        Some(n) => n,
        None => std::thread::available_parallelism()
            .map(|n| n.get())
            .unwrap_or(1),
    };
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .thread_name(|i| format!("wheelrail-sweep-{i}"))
        .build()
        .map_err(|e| SweepError::Invalid(format!("cannot start {threads} threads: {e}")))?;

    let n_cases = plan.n_cases();
    let bad_case = pool.install(|| {
        (0..n_cases)
            .into_par_iter()
            .find_map_first(|i| plan.case_deck(base, i).err())
    });
    if let Some(e) = bad_case {
        return Err(e.into());
    }

    let manifest = Manifest::new(plan, base)?;
    prepare_dir(dir, &manifest, opts.force)?;
    let fp = manifest.fingerprint.as_str();

    let selected = plan.chunks_for(opts.shard);
    let mut summary = RunSummary {
        cases: n_cases,
        chunks: plan.n_chunks(),
        chunks_in_shard: selected.len(),
        ..RunSummary::default()
    };
    let statuses: Vec<ChunkStatus> = pool.install(|| {
        selected
            .par_iter()
            .map(|&c| chunk_status(dir, plan, fp, c))
            .collect()
    });
    let mut slots = Vec::new();
    for (&c, st) in selected.iter().zip(&statuses) {
        match st {
            ChunkStatus::Complete => summary.chunks_skipped += 1,
            ChunkStatus::Missing | ChunkStatus::Invalid(_) => {
                if matches!(st, ChunkStatus::Invalid(_)) {
                    summary.chunks_replaced += 1;
                }
                let cases = plan.chunk_cases(c);
                slots.push(Mutex::new(ChunkSlot {
                    index: c,
                    parts: vec![None; cases.len()],
                    remaining: cases.len(),
                    cases,
                }));
            }
        }
    }
    // (slot index, case index) of every case to solve, in case order.
    let work: Vec<(usize, usize)> = slots
        .iter()
        .enumerate()
        .flat_map(|(s, slot)| {
            let r = slot.lock().map(|g| g.cases.clone()).unwrap_or(0..0);
            r.map(move |i| (s, i))
        })
        .collect();

    let bar = progress_bar(opts.progress, work.len());
    let failed = AtomicBool::new(false);
    let solved = AtomicUsize::new(0);
    let written = AtomicUsize::new(0);
    let errors: Mutex<Vec<SweepError>> = Mutex::new(Vec::new());
    let header = plan.csv_header();
    let record = |e: SweepError| {
        failed.store(true, Ordering::SeqCst);
        if let Ok(mut v) = errors.lock() {
            v.push(e);
        }
    };

    pool.install(|| {
        work.iter().par_bridge().for_each(|&(s, i)| {
            if failed.load(Ordering::SeqCst) {
                return;
            }
            let Some(case) = plan.case(i) else {
                return;
            };
            solved.fetch_add(1, Ordering::SeqCst);
            let outcome = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| solve(&case)))
                .unwrap_or_else(|p| Err(format!("the solver panicked: {}", panic_text(&p))))
                .and_then(|rows| case_lines(&case, &rows));
            let part = match outcome {
                Ok(p) => p,
                Err(message) => {
                    record(SweepError::Solve {
                        case: i,
                        values: case.describe(),
                        message,
                    });
                    return;
                }
            };
            if let Some(b) = &bar {
                b.inc(1);
            }
            let finished = match slots[s].lock() {
                Ok(mut g) => {
                    let k = i - g.cases.start;
                    if g.parts[k].is_none() {
                        g.parts[k] = Some(part);
                        g.remaining -= 1;
                    }
                    if g.remaining == 0 {
                        let parts = std::mem::take(&mut g.parts);
                        Some((g.index, g.cases.clone(), parts))
                    } else {
                        None
                    }
                }
                Err(_) => None,
            };
            if let Some((c, cases, parts)) = finished {
                let mut text = header.clone();
                let mut rows = 0;
                for (lines, n) in parts.into_iter().flatten() {
                    text.push_str(&lines);
                    rows += n;
                }
                let footer = chunk_footer(c, &cases, rows, text.as_bytes(), fp);
                text.push_str(&footer);
                match write_file_atomic(&chunk_path(dir, c), text.as_bytes()) {
                    Ok(()) => {
                        let w = written.fetch_add(1, Ordering::SeqCst) + 1;
                        if let Some(b) = &bar {
                            b.set_message(format!("{w} chunks written"));
                        }
                    }
                    Err(e) => record(e),
                }
            }
        });
    });
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    summary.cases_solved = solved.load(Ordering::SeqCst);
    summary.chunks_written = written.load(Ordering::SeqCst);

    let mut errors = errors.into_inner().unwrap_or_default();
    if !errors.is_empty() {
        // Report the failing case with the lowest index (then any I/O error).
        errors.sort_by_key(|e| match e {
            SweepError::Solve { case, .. } => (0, *case),
            _ => (1, 0),
        });
        return Err(errors.swap_remove(0));
    }
    Ok(summary)
}

fn panic_text(p: &Box<dyn std::any::Any + Send>) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = p.downcast_ref::<String>() {
        s.clone()
    } else {
        "(no message)".into()
    }
}

fn progress_bar(wanted: bool, len: usize) -> Option<indicatif::ProgressBar> {
    use std::io::IsTerminal;
    if !wanted || !std::io::stderr().is_terminal() || len == 0 {
        return None;
    }
    let bar = indicatif::ProgressBar::with_draw_target(
        Some(len as u64),
        indicatif::ProgressDrawTarget::stderr(),
    );
    if let Ok(style) = indicatif::ProgressStyle::with_template(
        "{spinner} [{elapsed_precise}] {wide_bar} {pos}/{len} cases, eta {eta} {msg}",
    ) {
        bar.set_style(style);
    }
    Some(bar)
}

// ---------------------------------------------------------------------------------------
// Merging

/// What [`merge`] wrote.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct MergeSummary {
    /// The merged file.
    pub out: PathBuf,
    /// Cases in the sweep.
    pub cases: usize,
    /// Chunks joined.
    pub chunks: usize,
    /// Data rows written (header excluded).
    pub rows: usize,
}

/// Read the manifests of `dirs` (all the same sweep) and find a complete file for
/// every chunk; error listing the missing chunks otherwise.
fn gather<P: AsRef<Path>>(dirs: &[P]) -> Result<(Manifest, Vec<PathBuf>), SweepError> {
    let Some(first) = dirs.first() else {
        return Err(SweepError::Invalid(
            "merge needs at least one sweep directory".into(),
        ));
    };
    let mut manifest: Option<Manifest> = None;
    for d in dirs {
        let d = d.as_ref();
        let m = Manifest::read(d)?.ok_or_else(|| SweepError::Manifest {
            path: d.join(MANIFEST_FILE),
            reason: "no such file (is this a sweep directory?)".into(),
        })?;
        m.plan.validate()?;
        match &manifest {
            None => manifest = Some(m),
            Some(m0) if m0.fingerprint == m.fingerprint => {}
            Some(m0) => {
                return Err(SweepError::Mismatch {
                    dir: d.to_path_buf(),
                    found: m.fingerprint,
                    expected: m0.fingerprint.clone(),
                })
            }
        }
    }
    let Some(manifest) = manifest else {
        return Err(SweepError::Invalid(format!(
            "no manifest in {}",
            first.as_ref().display()
        )));
    };
    let plan = &manifest.plan;
    let fp = manifest.fingerprint.as_str();
    let found: Vec<Option<PathBuf>> = (0..plan.n_chunks())
        .map(|c| {
            dirs.iter()
                .map(|d| d.as_ref())
                .find(|d| chunk_status(d, plan, fp, c) == ChunkStatus::Complete)
                .map(|d| chunk_path(d, c))
        })
        .collect();
    let missing: Vec<usize> = found
        .iter()
        .enumerate()
        .filter(|(_, p)| p.is_none())
        .map(|(c, _)| c)
        .collect();
    if !missing.is_empty() {
        return Err(SweepError::Missing {
            total: plan.n_chunks(),
            chunks: missing,
            dirs: dirs
                .iter()
                .map(|d| d.as_ref().display().to_string())
                .collect::<Vec<_>>()
                .join(", "),
        });
    }
    Ok((manifest, found.into_iter().flatten().collect()))
}

/// Read chunk `c` again and return its data lines (checked once more).
fn chunk_data(path: &Path, c: usize, m: &Manifest) -> Result<String, SweepError> {
    let text = std::fs::read_to_string(path).map_err(io_err(path))?;
    match check_chunk(&text, c, &m.plan, &m.fingerprint) {
        Ok(data) => Ok(data.to_string()),
        Err(why) => Err(SweepError::Invalid(format!(
            "{} changed during the merge: {why}",
            path.display()
        ))),
    }
}

/// Write the manifest beside a merged output (`OUT` with extension `.json`) unless that
/// file already is this sweep's manifest.
fn manifest_beside(out: &Path, m: &Manifest) -> Result<(), SweepError> {
    let meta = out.with_extension("json");
    if meta == out {
        return Ok(());
    }
    if let Ok(text) = std::fs::read_to_string(&meta) {
        if let Ok(old) = serde_json::from_str::<Manifest>(&text) {
            if old.fingerprint == m.fingerprint {
                return Ok(());
            }
        }
    }
    write_file_atomic(&meta, m.to_json().as_bytes())
}

/// Join the chunks of a sweep into one tidy CSV at `out` (header once, rows in case
/// order), written atomically. `dirs` are one or more directories holding the same
/// sweep (e.g. the shards' directories); each chunk is taken from the first directory
/// holding a complete copy. Errors list the missing chunk indices. The manifest is
/// also written beside `out` (same name, `.json`) unless it is already there.
pub fn merge<P: AsRef<Path>>(dirs: &[P], out: &Path) -> Result<MergeSummary, SweepError> {
    let (m, paths) = gather(dirs)?;
    let mut file = AtomicFile::create(out)?;
    file.write(m.plan.csv_header().as_bytes())?;
    let mut rows = 0;
    for (c, p) in paths.iter().enumerate() {
        let data = chunk_data(p, c, &m)?;
        rows += data.lines().count();
        file.write(data.as_bytes())?;
    }
    file.commit()?;
    manifest_beside(out, &m)?;
    Ok(MergeSummary {
        out: out.to_path_buf(),
        cases: m.cases,
        chunks: paths.len(),
        rows,
    })
}

/// [`merge`] of one directory into `DIR/sweep.csv`.
pub fn merge_dir(dir: &Path) -> Result<MergeSummary, SweepError> {
    merge(&[dir], &dir.join(MERGED_CSV))
}

/// Join the chunks of a sweep into one Parquet file at `out` (one row group per chunk,
/// snappy compression), written atomically. Columns as in the CSV, typed: `case`
/// UInt64; a varied key Float64, Int64 or Utf8 by its schema type; `frequency_hz`,
/// `re`, `im`, `magnitude`, `phase_deg` Float64; `quantity` Utf8. The manifest is also
/// written beside `out` (same name, `.json`) unless it is already there.
#[cfg(feature = "parquet")]
pub fn merge_parquet<P: AsRef<Path>>(dirs: &[P], out: &Path) -> Result<MergeSummary, SweepError> {
    parquet_out::merge_parquet(dirs, out)
}

#[cfg(feature = "parquet")]
mod parquet_out {
    use super::*;
    use arrow_array::builder::{Float64Builder, Int64Builder, StringBuilder, UInt64Builder};
    use arrow_array::{ArrayRef, RecordBatch};
    use arrow_schema::{DataType, Field, Schema};
    use std::sync::Arc;

    enum Col {
        U(UInt64Builder),
        I(Int64Builder),
        F(Float64Builder),
        S(StringBuilder),
    }

    impl Col {
        fn push(&mut self, text: &str) -> Result<(), String> {
            match self {
                Col::U(b) => b.append_value(text.parse().map_err(|_| text.to_string())?),
                Col::I(b) => b.append_value(text.parse().map_err(|_| text.to_string())?),
                Col::F(b) => b.append_value(text.parse().map_err(|_| text.to_string())?),
                Col::S(b) => b.append_value(text),
            }
            Ok(())
        }
        fn finish(&mut self) -> ArrayRef {
            match self {
                Col::U(b) => Arc::new(b.finish()),
                Col::I(b) => Arc::new(b.finish()),
                Col::F(b) => Arc::new(b.finish()),
                Col::S(b) => Arc::new(b.finish()),
            }
        }
    }

    fn types(plan: &SweepPlan) -> Vec<DataType> {
        let mut t = vec![DataType::UInt64];
        for v in &plan.varies {
            t.push(match spec::find(&v.key).map(|p| p.kind) {
                Some(Kind::Float { .. }) => DataType::Float64,
                Some(Kind::Int { .. }) => DataType::Int64,
                _ => DataType::Utf8,
            });
        }
        t.extend([
            DataType::Float64,
            DataType::Utf8,
            DataType::Float64,
            DataType::Float64,
            DataType::Float64,
            DataType::Float64,
        ]);
        t
    }

    fn builders(types: &[DataType]) -> Vec<Col> {
        types
            .iter()
            .map(|t| match t {
                DataType::UInt64 => Col::U(UInt64Builder::new()),
                DataType::Int64 => Col::I(Int64Builder::new()),
                DataType::Float64 => Col::F(Float64Builder::new()),
                _ => Col::S(StringBuilder::new()),
            })
            .collect()
    }

    pub(super) fn merge_parquet<P: AsRef<Path>>(
        dirs: &[P],
        out: &Path,
    ) -> Result<MergeSummary, SweepError> {
        let (m, paths) = gather(dirs)?;
        let types = types(&m.plan);
        let fields: Vec<Field> = m
            .columns
            .iter()
            .zip(&types)
            .map(|(name, t)| Field::new(name, t.clone(), false))
            .collect();
        let schema = Arc::new(Schema::new(fields));
        let pq = |e: parquet::errors::ParquetError| {
            SweepError::Invalid(format!("{}: Parquet: {e}", out.display()))
        };
        let props = parquet::file::properties::WriterProperties::builder()
            .set_compression(parquet::basic::Compression::SNAPPY)
            .build();
        let mut file = AtomicFile::create(out)?;
        let sink = file.file.take().ok_or_else(|| {
            SweepError::Invalid(format!("{}: cannot open for writing", out.display()))
        })?;
        let mut writer =
            parquet::arrow::ArrowWriter::try_new(sink, schema.clone(), Some(props)).map_err(pq)?;
        let mut rows = 0;
        for (c, p) in paths.iter().enumerate() {
            let data = chunk_data(p, c, &m)?;
            let mut cols = builders(&types);
            for line in data.lines() {
                let fields = split_csv_line(line);
                if fields.len() != cols.len() {
                    return Err(SweepError::Invalid(format!(
                        "{}: a line has {} fields, expected {}",
                        p.display(),
                        fields.len(),
                        cols.len()
                    )));
                }
                for (col, f) in cols.iter_mut().zip(&fields) {
                    col.push(f).map_err(|t| {
                        SweepError::Invalid(format!("{}: bad value `{t}`", p.display()))
                    })?;
                }
                rows += 1;
            }
            let arrays: Vec<ArrayRef> = cols.iter_mut().map(Col::finish).collect();
            let batch = RecordBatch::try_new(schema.clone(), arrays)
                .map_err(|e| SweepError::Invalid(format!("{}: Arrow: {e}", out.display())))?;
            writer.write(&batch).map_err(pq)?;
            writer.flush().map_err(pq)?;
        }
        let sink = writer.into_inner().map_err(pq)?;
        file.file = Some(sink);
        file.commit()?;
        manifest_beside(out, &m)?;
        Ok(MergeSummary {
            out: out.to_path_buf(),
            cases: m.cases,
            chunks: paths.len(),
            rows,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fnv1a64_known_vectors() {
        assert_eq!(fnv1a64(b""), 0xcbf2_9ce4_8422_2325);
        assert_eq!(fnv1a64(b"a"), 0xaf63_dc4c_8601_ec8c);
        assert_eq!(fnv1a64(b"foobar"), 0x8594_4171_f739_67e8);
    }

    #[test]
    fn canonical_json_sorts_keys() {
        let v = serde_json::json!({"b": 1, "a": {"d": [1, "x"], "c": null}});
        let mut s = String::new();
        canonical_json(&v, &mut s);
        assert_eq!(s, r#"{"a":{"c":null,"d":[1,"x"]},"b":1}"#);
    }

    #[test]
    fn index_ranges_compress() {
        assert_eq!(index_ranges(&[0, 1, 2, 3, 7, 9, 10]), "0-3, 7, 9-10");
        assert_eq!(index_ranges(&[5]), "5");
        assert_eq!(index_ranges(&[]), "");
    }

    #[test]
    fn csv_fields_quote_and_split_back() {
        assert_eq!(csv_field("plain"), "plain");
        assert_eq!(csv_field("a,b"), "\"a,b\"");
        assert_eq!(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
        let line = format!("1,{},{}", csv_field("a,b"), csv_field("q\"x"));
        assert_eq!(split_csv_line(&line), vec!["1", "a,b", "q\"x"]);
    }

    #[test]
    fn grid_ends_are_exact_and_interior_is_clean() {
        let v = grid_values(0.0, 1.0, 11, false);
        assert_eq!(v.len(), 11);
        assert_eq!(spec::format_float(v[3]), "0.3");
        assert_eq!(v[10].to_bits(), 1.0f64.to_bits());
        let l = grid_values(1.0, 1000.0, 4, true);
        assert_eq!(
            l.iter().map(|x| spec::format_float(*x)).collect::<Vec<_>>(),
            ["1.0", "10.0", "100.0", "1000.0"]
        );
        assert_eq!(grid_values(5.0, 9.0, 1, false), vec![5.0]);
    }

    #[test]
    fn chunk_file_names() {
        assert!(is_chunk_file_name("chunk-000003.csv"));
        assert!(is_chunk_file_name("chunk-1234567.csv"));
        assert!(!is_chunk_file_name(".chunk-000003.csv.tmp-12-ab-0"));
        assert!(!is_chunk_file_name("chunk-.csv"));
        assert!(!is_chunk_file_name("sweep.csv"));
    }

    fn plan() -> SweepPlan {
        SweepPlan::new(
            "test",
            vec![],
            vec![Vary::parse("contact.conformity=20,30").expect("vary")],
            FrequencyAxis {
                start_hz: 10.0,
                stop_hz: 100.0,
                points: 2,
                spacing: FrequencySpacing::Log,
            },
            1,
        )
        .expect("plan")
    }

    #[test]
    fn footer_round_trip_and_damage() {
        let p = plan();
        let fp = "fnv1a64:0000000000000001";
        let mut text = p.csv_header();
        text.push_str("0,20.0,1e1,y,2e2,0e0,2e2,0e0\n");
        let footer = chunk_footer(0, &p.chunk_cases(0), 1, text.as_bytes(), fp);
        let full = format!("{text}{footer}");
        assert_eq!(
            check_chunk(&full, 0, &p, fp),
            Ok("0,20.0,1e1,y,2e2,0e0,2e2,0e0\n")
        );
        assert!(check_chunk(&full, 1, &p, fp).is_err(), "wrong chunk index");
        assert!(
            check_chunk(&full, 0, &p, "fnv1a64:2").is_err(),
            "other sweep"
        );
        assert!(check_chunk(&text, 0, &p, fp).is_err(), "no footer");
        assert!(check_chunk(&full[..full.len() - 5], 0, &p, fp).is_err());
        let edited = full.replacen("2e2", "3e2", 1);
        assert!(check_chunk(&edited, 0, &p, fp).is_err(), "hash");
    }
}
