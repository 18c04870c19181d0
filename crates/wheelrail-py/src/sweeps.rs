//! Sweeps: the indexed cases of a sweep and the pure `solve_case`.

use numpy::IntoPyArray;
use pyo3::exceptions::PyIndexError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyTuple, PyType};
use rayon::prelude::*;
use wheelrail::case::ContactModel;
use wheelrail_io::outputs::{self};
use wheelrail_io::spec::{self, Kind};
use wheelrail_io::sweep::{self, SweepError, SweepPlan, Vary};
use wheelrail_io::Deck;

use crate::inputs::{DeckInput, FreqInput};

use crate::inputs;
use crate::Failure;

/// `vary=`: a mapping `{key: grid}` (a grid string `START:STOP:N`, `log:START:STOP:N`,
/// `v1,v2,...`, or a sequence of values) or a sequence of `KEY=GRID` strings.
pub(crate) fn varies(vary: &Bound<'_, PyAny>) -> PyResult<Vec<Vary>> {
    let bad = |m: String| PyErr::from(Failure::usage(m));
    let mut out = Vec::new();
    if let Ok(d) = vary.cast::<PyDict>() {
        for (k, v) in d.iter() {
            let key: String = k
                .extract()
                .map_err(|_| bad("vary= keys must be deck keys (str)".into()))?;
            let parsed = if let Ok(s) = v.extract::<String>() {
                Vary::parse(&format!("{key}={s}"))
            } else {
                let items = v.try_iter().map_err(|_| {
                    bad(format!(
                        "vary= value of `{key}` must be a grid string (START:STOP:N, log:START:STOP:N, v1,v2,...) or a sequence of values"
                    ))
                })?;
                let mut vals = Vec::new();
                for it in items {
                    let it = it?;
                    let text = match it.extract::<String>() {
                        Ok(s) => s,
                        Err(_) => inputs::scalar_text(&it).ok_or_else(|| {
                            bad(format!(
                                "vary= values of `{key}` must be numbers or names, found {}",
                                it.repr().map(|r| r.to_string()).unwrap_or_default()
                            ))
                        })?,
                    };
                    vals.push(text);
                }
                Vary::list(&key, &vals)
            };
            out.push(parsed.map_err(Failure::from)?);
        }
        return Ok(out);
    }
    let args: Vec<String> = if let Ok(s) = vary.extract::<String>() {
        vec![s]
    } else {
        vary.extract::<Vec<String>>().map_err(|_| {
            bad("vary= must be a dict {key: grid} or a list of `KEY=GRID` strings".into())
        })?
    };
    for a in &args {
        out.push(Vary::parse(a).map_err(Failure::from)?);
    }
    Ok(out)
}

/// The cases of a sweep: the plan (as the command line would write it in its
/// manifest), the base deck as `KEY=VALUE` overrides (self-contained: no file is read
/// again), the quantities kept, and what a solve needs, prepared once.
#[pyclass(module = "wheelrail._wheelrail", name = "SweepCases", frozen)]
pub struct SweepCases {
    plan: SweepPlan,
    plan_json: String,
    base_sets: Vec<String>,
    base: Deck,
    quantity: Vec<String>,
    which: ContactModel,
    freqs: Vec<f64>,
}

/// The result of one case, before conversion: its values and its rows by quantity.
pub(crate) struct CaseResult {
    index: usize,
    values: Vec<(String, String)>,
    quantities: Vec<(String, Vec<numpy::Complex64>)>,
}

impl SweepCases {
    fn build(
        plan_json: &str,
        base_sets: Vec<String>,
        quantity: Vec<String>,
    ) -> Result<SweepCases, Failure> {
        let plan = SweepPlan::from_json(plan_json)?;
        let which = inputs::model(&plan.model)?;
        let mut base = Deck::new();
        for s in &base_sets {
            base.apply_set(s)?;
        }
        base.validate()?;
        let freqs = plan.frequencies_hz();
        Ok(SweepCases {
            plan_json: plan.to_json(),
            plan,
            base_sets,
            base,
            quantity,
            which,
            freqs,
        })
    }

    fn solve_one(&self, i: usize) -> Result<CaseResult, Failure> {
        let case = self.plan.case(i).ok_or_else(|| {
            Failure::usage(format!(
                "case {i} does not exist: the sweep has {} cases (0 to {})",
                self.plan.n_cases(),
                self.plan.n_cases().saturating_sub(1)
            ))
        })?;
        let (_, model) = self.plan.case_deck(&self.base, i)?;
        let rows = outputs::sweep_rows(i, &model, self.which, &self.freqs, &self.quantity)
            .map_err(|e| {
                Failure::from(SweepError::Solve {
                    case: i,
                    values: case.describe(),
                    source: Box::new(e),
                })
            })?;
        let mut quantities: Vec<(String, Vec<numpy::Complex64>)> = Vec::new();
        for r in rows {
            let z = numpy::Complex64::new(r.re, r.im);
            match quantities.last_mut() {
                Some((q, v)) if *q == r.quantity => v.push(z),
                _ => quantities.push((r.quantity, vec![z])),
            }
        }
        for (q, v) in &quantities {
            if v.len() != self.freqs.len() {
                return Err(Failure::internal(format!(
                    "case {i}: {} values of `{q}` for {} frequencies",
                    v.len(),
                    self.freqs.len()
                )));
            }
            if let Some(j) = v
                .iter()
                .position(|z| !(z.re.is_finite() && z.im.is_finite()))
            {
                return Err(Failure::internal(format!(
                    "case {i} ({}), `{q}` at {} Hz",
                    case.describe(),
                    self.freqs[j]
                )));
            }
        }
        Ok(CaseResult {
            index: i,
            values: case.values,
            quantities,
        })
    }

    fn case_py<'py>(&self, py: Python<'py>, r: CaseResult) -> PyResult<Bound<'py, PyAny>> {
        let d = PyDict::new(py);
        d.set_item("case", r.index)?;
        d.set_item("varied", self.values_py(py, &r.values)?)?;
        d.set_item("frequency_hz", self.freqs.clone().into_pyarray(py))?;
        let resp = PyDict::new(py);
        for (q, v) in r.quantities {
            resp.set_item(q, v.into_pyarray(py))?;
        }
        d.set_item("response", resp)?;
        Ok(d.into_any())
    }

    /// A case's varied values, typed by the schema: `float` for real keys, `int` for
    /// whole-number keys, `str` for choice keys.
    fn values_py<'py>(
        &self,
        py: Python<'py>,
        values: &[(String, String)],
    ) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for (k, v) in values {
            match spec::find(k).map(|p| &p.kind) {
                Some(Kind::Float { .. }) => match v.parse::<f64>() {
                    Ok(x) => d.set_item(k, x)?,
                    Err(_) => d.set_item(k, v)?,
                },
                Some(Kind::Int { .. }) => match v.parse::<i64>() {
                    Ok(x) => d.set_item(k, x)?,
                    Err(_) => d.set_item(k, v)?,
                },
                _ => d.set_item(k, v)?,
            }
        }
        Ok(d)
    }

    fn check_index(&self, i: isize) -> PyResult<usize> {
        let n = self.plan.n_cases();
        let j = if i < 0 { i + n as isize } else { i };
        if j < 0 || j as usize >= n {
            return Err(PyIndexError::new_err(format!(
                "case {i} does not exist: the sweep has {n} cases (0 to {})",
                n.saturating_sub(1)
            )));
        }
        Ok(j as usize)
    }
}

#[pymethods]
impl SweepCases {
    /// Rebuild from the plan JSON, the base overrides and the kept quantities (what
    /// pickling stores).
    #[new]
    #[pyo3(signature = (plan, base_sets, quantity=Vec::new()))]
    fn new(
        py: Python<'_>,
        plan: &str,
        base_sets: Vec<String>,
        quantity: Vec<String>,
    ) -> PyResult<Self> {
        let plan = plan.to_string();
        Ok(py.detach(move || SweepCases::build(&plan, base_sets, quantity))?)
    }

    /// Number of cases.
    fn __len__(&self) -> usize {
        self.plan.n_cases()
    }

    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyType>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let me = slf.get();
        let args = PyTuple::new(
            py,
            [
                me.plan_json.clone().into_pyobject(py)?.into_any(),
                PyList::new(py, &me.base_sets)?.into_any(),
                PyList::new(py, &me.quantity)?.into_any(),
            ],
        )?;
        Ok((slf.get_type(), args))
    }

    fn __repr__(&self) -> String {
        format!(
            "SweepCases(model={:?}, cases={}, varied={:?}, frequencies={})",
            self.plan.model,
            self.plan.n_cases(),
            self.plan.varied_keys(),
            self.freqs.len()
        )
    }

    /// The plan as JSON (the `plan` of the command line's `sweep.json`).
    #[getter]
    fn plan(&self) -> String {
        self.plan_json.clone()
    }

    /// The base deck (reference state, preset, deck file) as `KEY=VALUE` overrides.
    #[getter]
    fn base_sets(&self) -> Vec<String> {
        self.base_sets.clone()
    }

    /// The quantities kept (empty: all).
    #[getter]
    fn quantity(&self) -> Vec<String> {
        self.quantity.clone()
    }

    /// The contact model's name.
    #[getter]
    fn model(&self) -> String {
        self.plan.model.clone()
    }

    /// The varied keys, the first varying slowest.
    #[getter]
    fn varied_keys(&self) -> Vec<String> {
        self.plan.varied_keys()
    }

    /// The frequencies of every case (Hz).
    #[getter]
    fn frequency_hz<'py>(&self, py: Python<'py>) -> Bound<'py, numpy::PyArray1<f64>> {
        self.freqs.clone().into_pyarray(py)
    }

    /// The varied values of case `i`, `{key: value}`.
    fn case<'py>(&self, py: Python<'py>, i: isize) -> PyResult<Bound<'py, PyDict>> {
        let j = self.check_index(i)?;
        let case = self
            .plan
            .case(j)
            .ok_or_else(|| PyIndexError::new_err(format!("case {i} does not exist")))?;
        self.values_py(py, &case.values)
    }

    /// The `KEY=VALUE` overrides of case `i` after the base deck: the sweep's `set=`,
    /// then the varied values.
    fn sets(&self, i: isize) -> PyResult<Vec<String>> {
        let j = self.check_index(i)?;
        self.plan
            .case_sets(j)
            .ok_or_else(|| PyIndexError::new_err(format!("case {i} does not exist")))
    }

    /// The number of frequencies of every case.
    #[getter]
    fn n_frequencies(&self) -> usize {
        self.freqs.len()
    }
}

/// The cases of a sweep, mirroring `wheelrail sweep --vary ... [--set ...]`.
#[pyfunction]
#[pyo3(signature = (vary, *, model="high-spin", freq_hz=None, freq_linear=false, quantity=None, chunk_size=sweep::DEFAULT_CHUNK_SIZE, deck=None, preset=None, set=None))]
#[allow(clippy::too_many_arguments)]
pub(crate) fn sweep_cases(
    py: Python<'_>,
    vary: &Bound<'_, PyAny>,
    model: &str,
    freq_hz: Option<&Bound<'_, PyAny>>,
    freq_linear: bool,
    quantity: Option<&Bound<'_, PyAny>>,
    chunk_size: usize,
    deck: Option<&Bound<'_, PyAny>>,
    preset: Option<&Bound<'_, PyAny>>,
    set: Option<&Bound<'_, PyAny>>,
) -> PyResult<SweepCases> {
    let which = inputs::model(model)?;
    let input = DeckInput::extract(py, deck, preset, set)?;
    let freq = FreqInput::extract(freq_hz)?;
    let quantity: Vec<String> = match quantity {
        None => Vec::new(),
        Some(q) if q.is_none() => Vec::new(),
        Some(q) => match q.extract::<String>() {
            Ok(s) => s.split(',').map(|x| x.trim().to_string()).collect(),
            Err(_) => q.extract::<Vec<String>>().map_err(|_| {
                PyErr::from(Failure::usage(
                    "quantity= must be a name, a comma-separated str or a list of names",
                ))
            })?,
        },
    };
    let vs = varies(vary)?;
    let cases = py.detach(move || -> Result<SweepCases, Failure> {
        if vs.is_empty() {
            return Err(Failure::usage(
                "sweep needs at least one --vary KEY=GRID, e.g. --vary contact.conformity=20:100:81",
            ));
        }
        // As the command line: the base deck is reference → preset → file; `set=` goes
        // into the plan (applied to every case before its varied values); the
        // frequency axis comes from the base deck's grid, overridden by `freq_hz` (a grid
        // "START:STOP:N", or a strictly increasing list: a "F1,F2,..." string or an array).
        let base = input.base()?;
        let m0 = base.validate()?;
        let axis = freq.axis(freq_linear, m0.frequency)?;
        let plan = SweepPlan::new(
            which.name(),
            input.sets.clone(),
            vs,
            axis,
            chunk_size,
        )?;
        if !quantity.is_empty() {
            check_quantities(&plan, &base, which, &quantity)?;
        }
        SweepCases::build(&plan.to_json(), sweep::resolved_sets(&base), quantity)
    })?;
    Ok(cases)
}

/// Refuse quantity names the model does not produce (the command line silently
/// writes no rows for them).
pub(crate) fn check_quantities(
    plan: &SweepPlan,
    base: &Deck,
    which: ContactModel,
    quantity: &[String],
) -> Result<(), Failure> {
    let (_, model) = plan.case_deck(base, 0)?;
    let f0 = plan.frequencies_hz().first().copied().unwrap_or(100.0);
    let set = outputs::compute(&model, which, &[f0])?;
    let known: Vec<&str> = set.displacement.keys().copied().collect();
    for q in quantity {
        if !known.contains(&q.as_str()) {
            return Err(Failure::usage(format!(
                "unknown quantity `{q}` for the {} model; known: {}",
                which.name(),
                known.join(", ")
            )));
        }
    }
    Ok(())
}

/// Solve case `i` of `cases`: a pure function of the two.
#[pyfunction]
pub(crate) fn solve_case<'py>(
    py: Python<'py>,
    cases: &Bound<'py, SweepCases>,
    i: isize,
) -> PyResult<Bound<'py, PyAny>> {
    let c = cases.get();
    let j = c.check_index(i)?;
    let r = py.detach(|| c.solve_one(j))?;
    c.case_py(py, r)
}

/// Solve the cases `indices` (default: all) in parallel on `threads` threads (default:
/// all cores), in index order.
#[pyfunction]
#[pyo3(signature = (cases, indices=None, *, threads=None))]
pub(crate) fn solve_cases<'py>(
    py: Python<'py>,
    cases: &Bound<'py, SweepCases>,
    indices: Option<Vec<isize>>,
    threads: Option<usize>,
) -> PyResult<Bound<'py, PyList>> {
    let c = cases.get();
    let idx: Vec<usize> = match indices {
        None => (0..c.plan.n_cases()).collect(),
        Some(v) => v
            .into_iter()
            .map(|i| c.check_index(i))
            .collect::<PyResult<Vec<_>>>()?,
    };
    if threads == Some(0) {
        return Err(Failure::usage("threads must be at least 1").into());
    }
    // as the command line: at most MAX_THREADS_PER_CORE per core, with a warning
    let threads = match threads {
        None => None,
        Some(n) => {
            let t = sweep::thread_count(Some(n)).map_err(Failure::from)?;
            if let Some(w) = &t.capped {
                let text = std::ffi::CString::new(w.replacen("--threads ", "threads=", 1))
                    .unwrap_or_default();
                PyErr::warn(
                    py,
                    &py.get_type::<pyo3::exceptions::PyRuntimeWarning>(),
                    &text,
                    2,
                )?;
            }
            Some(t.threads)
        }
    };
    let results = py.detach(|| -> Result<Vec<CaseResult>, Failure> {
        let work = || -> Result<Vec<CaseResult>, Failure> {
            idx.par_iter().map(|&i| c.solve_one(i)).collect()
        };
        match threads {
            None => work(),
            Some(n) => rayon::ThreadPoolBuilder::new()
                .num_threads(n)
                .build()
                .map_err(|e| Failure(wheelrail_io::Error::Threads { n, source: e }))?
                .install(work),
        }
    })?;
    let out = PyList::empty(py);
    for r in results {
        out.append(c.case_py(py, r)?)?;
    }
    Ok(out)
}
