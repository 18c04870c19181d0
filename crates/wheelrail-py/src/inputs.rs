//! Arguments from Python, read while the GIL is held into plain Rust values, and the
//! deck and frequency grid built from them exactly as the command line builds them
//! (`crates/wheelrail-cli/src/commands/mod.rs`: `load_deck`, `FreqArgs::grid`).

use std::path::{Path, PathBuf};

use numpy::PyReadonlyArray1;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};
use wheelrail::case::ContactModel;
use wheelrail::params::{FrequencyGrid, Spacing};
use wheelrail_io::sweep::FrequencyAxis;
use wheelrail_io::{Deck, DeckError};

use crate::Failure;

/// The file name shown in errors about a deck given as a Python dict.
pub const DICT_DECK_NAME: &str = "<deck dict>";

/// Where the deck comes from besides the reference state.
#[derive(Debug, Clone)]
pub enum DeckSource {
    /// Only the reference state (and preset, sets).
    None,
    /// A TOML file (`--deck FILE`).
    File(PathBuf),
    /// A Python dict, rendered as TOML text (read as if from a file named
    /// [`DICT_DECK_NAME`], so every check and message is the file's).
    Table(String),
}

/// The deck arguments of every function: `deck=`, `preset=`, `set=`.
#[derive(Debug, Clone)]
pub struct DeckInput {
    /// `deck=`.
    pub source: DeckSource,
    /// `preset=`.
    pub preset: Option<String>,
    /// `set=`, as `KEY=VALUE` arguments in order.
    pub sets: Vec<String>,
}

fn usage(msg: impl Into<String>) -> PyErr {
    PyErr::from(Failure::usage(msg.into()))
}

impl DeckInput {
    /// Read `deck`, `preset` and `set` from Python, and emit the deck's unit-slip
    /// warnings ([`DeckInput::warn_unit_slips`]).
    pub fn extract(
        py: Python<'_>,
        deck: Option<&Bound<'_, PyAny>>,
        preset: Option<&Bound<'_, PyAny>>,
        set: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<DeckInput> {
        let source = match deck {
            None => DeckSource::None,
            Some(d) if d.is_none() => DeckSource::None,
            Some(d) => match d.cast::<PyDict>() {
                Ok(dict) => DeckSource::Table(dict_to_toml(dict)?),
                Err(_) => match d.extract::<PathBuf>() {
                    Ok(p) => DeckSource::File(p),
                    Err(_) => {
                        return Err(usage(format!(
                            "deck= must be a path (str or os.PathLike) or a dict of deck tables, not {}",
                            type_name(d)
                        )))
                    }
                },
            },
        };
        let preset = match preset {
            None => None,
            Some(p) if p.is_none() => None,
            Some(p) => Some(
                p.extract::<String>()
                    .map_err(|_| usage(format!("preset= must be a str, not {}", type_name(p))))?,
            ),
        };
        let sets = match set {
            None => Vec::new(),
            Some(s) if s.is_none() => Vec::new(),
            Some(s) => set_args(s)?,
        };
        let input = DeckInput {
            source,
            preset,
            sets,
        };
        input.warn_unit_slips(py)?;
        Ok(input)
    }

    /// Emit the warnings of the deck for values that are valid but look like a unit slip
    /// ([`Deck::unit_slip_warnings`]: the command line's `warning:` lines) as Python
    /// warnings of category `wheelrail.UnitWarning` (a `UserWarning`), pointing at the
    /// caller of the `wheelrail` function. A deck that does not load is left to the
    /// command, which raises its `DeckError`. Under `warnings.simplefilter("error")` the
    /// warning is raised as an exception.
    pub fn warn_unit_slips(&self, py: Python<'_>) -> PyResult<()> {
        let Ok(deck) = self.load() else {
            return Ok(());
        };
        let category = py.get_type::<crate::UnitWarning>();
        for w in deck.unit_slip_warnings() {
            let text = std::ffi::CString::new(w.replace('\0', " ")).unwrap_or_default();
            // stack level 2: the user's call of the function in `wheelrail/__init__.py`
            PyErr::warn(py, &category, &text, 2)?;
        }
        Ok(())
    }

    /// The deck: reference state, then preset, then file (or dict), then the sets.
    pub fn load(&self) -> Result<Deck, DeckError> {
        let mut deck = self.base()?;
        for s in &self.sets {
            deck.apply_set(s)?;
        }
        Ok(deck)
    }

    /// The deck without the sets (the base of a sweep).
    pub fn base(&self) -> Result<Deck, DeckError> {
        let mut deck = Deck::new();
        if let Some(p) = &self.preset {
            deck.apply_preset(p)?;
        }
        match &self.source {
            DeckSource::None => {}
            DeckSource::File(f) => deck.apply_file(f)?,
            DeckSource::Table(text) => deck.apply_text(Path::new(DICT_DECK_NAME), text)?,
        }
        Ok(deck)
    }
}

fn type_name(o: &Bound<'_, PyAny>) -> String {
    o.get_type()
        .name()
        .map(|n| n.to_string())
        .unwrap_or_else(|_| "?".into())
}

/// The TOML text of a Python number or bool given as a deck, set or varied value
/// (`None` for other types).
pub fn scalar_text(v: &Bound<'_, PyAny>) -> Option<String> {
    if v.is_instance_of::<PyBool>() {
        return v.extract::<bool>().ok().map(|b| b.to_string());
    }
    if v.is_instance_of::<PyInt>() {
        return v.extract::<i128>().ok().map(|i| i.to_string());
    }
    if v.is_instance_of::<PyFloat>() {
        return v.extract::<f64>().ok().map(float_text);
    }
    // numpy scalars and other numbers: integers by __index__, others by __float__.
    if v.hasattr("__index__").unwrap_or(false) {
        if let Ok(i) = v.extract::<i128>() {
            return Some(i.to_string());
        }
    }
    if v.hasattr("__float__").unwrap_or(false) {
        if let Ok(x) = v.extract::<f64>() {
            return Some(float_text(x));
        }
    }
    None
}

/// A float as TOML that reads back to the same bits (shortest round-trip digits).
pub fn float_text(x: f64) -> String {
    if x.is_nan() {
        "nan".into()
    } else if x.is_infinite() {
        if x > 0.0 { "inf" } else { "-inf" }.into()
    } else if x == 0.0 && x.is_sign_negative() {
        "-0.0".into()
    } else {
        wheelrail_io::spec::format_float(x)
    }
}

/// `set=`: a mapping `{key: value}` (numbers, booleans, or strings taken as the text
/// after `=` of the command line's `--set KEY=VALUE`), or a sequence of `KEY=VALUE`
/// strings.
fn set_args(s: &Bound<'_, PyAny>) -> PyResult<Vec<String>> {
    if let Ok(d) = s.cast::<PyDict>() {
        let mut out = Vec::with_capacity(d.len());
        for (k, v) in d.iter() {
            let key: String = k
                .extract()
                .map_err(|_| usage(format!("set= keys must be str, not {}", type_name(&k))))?;
            let text = if let Ok(st) = v.cast::<PyString>() {
                st.to_str()?.to_string()
            } else {
                scalar_text(&v).ok_or_else(|| {
                    usage(format!(
                        "set= value of `{key}` must be a number, a bool or a str, not {}",
                        type_name(&v)
                    ))
                })?
            };
            out.push(format!("{key}={text}"));
        }
        return Ok(out);
    }
    if s.is_instance_of::<PyString>() {
        return Ok(vec![s.extract::<String>()?]);
    }
    if s.is_instance_of::<PyList>() || s.is_instance_of::<PyTuple>() {
        return s
            .extract::<Vec<String>>()
            .map_err(|_| usage("set= as a sequence must hold `KEY=VALUE` strings".to_string()));
    }
    Err(usage(format!(
        "set= must be a dict {{key: value}} or a list of `KEY=VALUE` strings, not {}",
        type_name(s)
    )))
}

/// A dict of deck tables as TOML text: nested dicts are tables, and a key may also be
/// dotted (`{"contact.conformity": 21}`), as in a TOML file.
fn dict_to_toml(d: &Bound<'_, PyDict>) -> PyResult<String> {
    let table = dict_to_table(d, "")?;
    Ok(toml::Table::to_string(&table))
}

fn dict_to_table(d: &Bound<'_, PyDict>, prefix: &str) -> PyResult<toml::Table> {
    let mut t = toml::Table::new();
    for (k, v) in d.iter() {
        let key: String = k.extract().map_err(|_| {
            usage(format!(
                "deck dict keys must be str, not {} (under `{prefix}`)",
                type_name(&k)
            ))
        })?;
        let path = if prefix.is_empty() {
            key.clone()
        } else {
            format!("{prefix}.{key}")
        };
        t.insert(key, to_toml(&v, &path)?);
    }
    Ok(t)
}

fn to_toml(v: &Bound<'_, PyAny>, path: &str) -> PyResult<toml::Value> {
    if let Ok(d) = v.cast::<PyDict>() {
        return Ok(toml::Value::Table(dict_to_table(d, path)?));
    }
    if let Ok(s) = v.cast::<PyString>() {
        return Ok(toml::Value::String(s.to_str()?.to_string()));
    }
    if v.is_instance_of::<PyBool>() {
        return Ok(toml::Value::Boolean(v.extract::<bool>()?));
    }
    if v.is_instance_of::<PyList>() || v.is_instance_of::<PyTuple>() {
        let items = v
            .try_iter()?
            .map(|it| to_toml(&it?, path))
            .collect::<PyResult<Vec<_>>>()?;
        return Ok(toml::Value::Array(items));
    }
    if let Some(text) = scalar_text(v) {
        if let Ok(i) = text.parse::<i64>() {
            return Ok(toml::Value::Integer(i));
        }
        if let Ok(x) = v.extract::<f64>() {
            return Ok(toml::Value::Float(x));
        }
    }
    Err(usage(format!(
        "deck dict value of `{path}` must be a number, a bool, a str or a dict, not {}",
        type_name(v)
    )))
}

/// The frequency argument `freq_hz=` of the frequency-domain functions.
#[derive(Debug, Clone)]
pub enum FreqInput {
    /// The deck's `[frequency]` grid.
    Deck,
    /// `START:STOP:N` (the command line's `--freq`).
    Grid(String),
    /// These frequencies (Hz), in this order.
    Values(Vec<f64>),
}

impl FreqInput {
    /// Read `freq_hz`: `None`, a `"START:STOP:N"` string, a `"F1,F2,..."` list, a number or
    /// a 1-D array of frequencies (Hz).
    pub fn extract(f: Option<&Bound<'_, PyAny>>) -> PyResult<FreqInput> {
        let Some(f) = f else {
            return Ok(FreqInput::Deck);
        };
        if f.is_none() {
            return Ok(FreqInput::Deck);
        }
        if let Ok(s) = f.cast::<PyString>() {
            let s = s.to_str()?;
            // "F1,F2,..." is a list of frequencies, as the command line's `--freq 100,500,1650`
            if let Some(list) = wheelrail_io::deck::parse_freq_list(s) {
                return list.map(FreqInput::Values).map_err(usage);
            }
            return Ok(FreqInput::Grid(s.to_string()));
        }
        if let Ok(a) = f.extract::<PyReadonlyArray1<'_, f64>>() {
            if let Ok(s) = a.as_slice() {
                return Ok(FreqInput::Values(s.to_vec()));
            }
            return Ok(FreqInput::Values(a.as_array().to_vec()));
        }
        if let Ok(x) = f.extract::<f64>() {
            return Ok(FreqInput::Values(vec![x]));
        }
        if let Ok(v) = f.extract::<Vec<f64>>() {
            return Ok(FreqInput::Values(v));
        }
        // Other array-likes (integer arrays, nested sequences): through numpy.
        let np = f.py().import("numpy")?;
        let arr = np.call_method1("asarray", (f, "float64"));
        if let Ok(arr) = arr {
            let ndim: usize = arr.getattr("ndim")?.extract()?;
            if ndim == 1 {
                if let Ok(v) = arr.call_method0("tolist")?.extract::<Vec<f64>>() {
                    return Ok(FreqInput::Values(v));
                }
            }
            return Err(usage(format!(
                "freq_hz must be one-dimensional (Hz), got an array of {ndim} dimensions"
            )));
        }
        Err(usage(format!(
            "freq_hz must be None (the deck's grid), a \"START:STOP:N\" string or an array of frequencies in Hz, not {}",
            type_name(f)
        )))
    }

    /// The frequencies (Hz): the deck's grid, overridden like `--freq` and
    /// `--freq-linear`, or the given values (which must be finite and > 0).
    pub fn frequencies(&self, linear: bool, deck_grid: FrequencyGrid) -> Result<Vec<f64>, Failure> {
        match self {
            FreqInput::Values(v) => {
                if linear {
                    return Err(Failure::usage(
                        "freq_linear applies to the deck's grid or a \"START:STOP:N\" grid, not to given frequencies",
                    ));
                }
                check_values(v)?;
                Ok(v.clone())
            }
            _ => Ok(self.grid(linear, deck_grid)?.frequencies_hz()),
        }
    }

    /// The frequency axis of a sweep: given values (a `"F1,F2,..."` string, a number, an
    /// array), which must be strictly increasing, as the command line's
    /// `sweep --freq F1,F2,...`; else the grid of [`FreqInput::grid`].
    pub fn axis(&self, linear: bool, deck_grid: FrequencyGrid) -> Result<FrequencyAxis, Failure> {
        match self {
            FreqInput::Values(v) => {
                if linear {
                    return Err(Failure::usage(
                        "freq_linear applies to the deck's grid or a \"START:STOP:N\" grid, not to given frequencies",
                    ));
                }
                check_values(v)?;
                FrequencyAxis::list(v.clone()).map_err(|e| Failure::usage(format!("freq_hz: {e}")))
            }
            _ => Ok(FrequencyAxis::from_grid(&self.grid(linear, deck_grid)?)),
        }
    }

    /// The grid: the deck's, overridden by a `START:STOP:N` string and `linear`
    /// (the command line's `FreqArgs::grid`, same checks and messages). Given values
    /// are no grid: an error.
    pub fn grid(&self, linear: bool, deck_grid: FrequencyGrid) -> Result<FrequencyGrid, Failure> {
        let mut g = deck_grid;
        match self {
            FreqInput::Deck => {}
            FreqInput::Values(_) => {
                return Err(Failure::internal(
                    "given frequencies are no grid (FreqInput::axis takes them)",
                ))
            }
            FreqInput::Grid(spec) => {
                g = wheelrail_io::deck::parse_freq_grid(spec, g).map_err(Failure::usage)?;
            }
        }
        if linear {
            g.spacing = Spacing::Linear;
        }
        Ok(g)
    }
}

fn check_values(v: &[f64]) -> Result<(), Failure> {
    if v.is_empty() {
        return Err(Failure::usage(
            "freq_hz is empty: give at least one frequency (Hz)",
        ));
    }
    for (i, x) in v.iter().enumerate() {
        wheelrail_io::deck::check_frequency_hz(&format!("freq_hz[{i}] ="), *x)
            .map_err(Failure::usage)?;
    }
    Ok(())
}

/// The names of the contact models, for messages.
pub const MODEL_NAMES: &str = "`low-spin`, `high-spin`, `two-point`";

/// A contact model by its command-line name.
pub fn model(name: &str) -> Result<ContactModel, Failure> {
    ContactModel::from_name(name)
        .ok_or_else(|| Failure::usage(format!("unknown model `{name}`; allowed: {MODEL_NAMES}")))
}
