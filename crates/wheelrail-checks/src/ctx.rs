//! Shared state of one evaluation: the frequency grid, the decks, and caches of rail
//! receptances and closed-loop sweeps (a sweep over K or over the creepage signs reuses the
//! rail receptances of its track; identical sweeps are computed once).

use std::cell::RefCell;
use std::collections::HashMap;
use std::rc::Rc;

use num_complex::Complex64;
use wheelrail::case::{ContactModel, SinglePointCase, TwoPointCase};
use wheelrail::coupling::single_point::{Input, Response};
use wheelrail::coupling::two_point::Response as TwoResponse;
use wheelrail::params::{LoadTerm, Model};
use wheelrail::track::receptance::{RailReceptance, Track};
use wheelrail::wear::{track_modes, WearModes};
use wheelrail::{Error, Result};

/// Number of points of the standard grid (log-spaced, 20–2500 Hz).
pub(crate) const GRID_POINTS: usize = 300;
/// Ends of the standard grid (Hz).
pub(crate) const GRID_HZ: (f64, f64) = (20.0, 2500.0);

/// Part 2 §2.2.1: the two-point inputs (Δ at the AB midpoint, ψ).
pub(crate) const TWO_POINT_DELTA_M: f64 = 5.01e-6;
/// Part 2 §2.2.1: ψ = (Δ_B − Δ_A)/AB.
pub(crate) const TWO_POINT_PSI_RAD: f64 = 3.27e-4;

/// Magnitude of the steady creepages of Table 2 (Part 2 gives "±1.45e-3").
pub(crate) const CREEPAGE: f64 = 1.45e-3;

/// The four sign combinations (σx, σy) of (ξx0, ξy0) = (σx, σy)·1.45e-3; the first is the
/// reference (README "The reference state").
pub(crate) const SIGNS: [(f64, f64); 4] = [(1.0, -1.0), (1.0, 1.0), (-1.0, -1.0), (-1.0, 1.0)];

/// Label of a sign combination, e.g. "(+,−)".
pub(crate) fn sign_label(s: (f64, f64)) -> &'static str {
    match (s.0 > 0.0, s.1 > 0.0) {
        (true, false) => "(+,−)",
        (true, true) => "(+,+)",
        (false, false) => "(−,−)",
        (false, true) => "(−,+)",
    }
}

/// The physical reference deck (κ_H = 1, full load term; README "The reference state").
pub(crate) fn reference() -> Model {
    Model::reference()
}

/// The `paper-1997` preset: κ_H = 2 and the size-only load term (README items 3, 7).
pub(crate) fn paper() -> Model {
    let mut m = Model::reference();
    m.operating.hertz_compliance_factor = 2.0;
    m.contact.load_term = LoadTerm::SizeOnly;
    m
}

/// `m` with the steady creepages (σx, σy)·1.45e-3.
pub(crate) fn signed(m: &Model, s: (f64, f64)) -> Model {
    let mut m = *m;
    m.operating.creepage_longitudinal = s.0 * CREEPAGE;
    m.operating.creepage_lateral = s.1 * CREEPAGE;
    m
}

/// `m` with conformity K.
pub(crate) fn with_k(m: &Model, k: f64) -> Model {
    let mut m = *m;
    m.operating.conformity = k;
    m
}

/// Closed-loop responses of a single-point case on a frequency grid.
pub(crate) struct Sweep {
    /// Frequencies (Hz).
    pub f: Vec<f64>,
    /// Response to the deck's Δ alone (ψ = 0: Part 2 Fig 3).
    pub d: Vec<Response>,
    /// Response to the deck's ψ alone (Δ = 0).
    pub p: Vec<Response>,
    /// Response to Δ and ψ together (Figs 1, 2).
    pub c: Vec<Response>,
    /// The case (steady state, Hertz, geometry).
    pub case: SinglePointCase,
}

/// Closed-loop responses of the two-point case on a frequency grid.
pub(crate) struct TwoSweep {
    /// Frequencies (Hz).
    pub f: Vec<f64>,
    /// Combined input Δ = 5.01 µm, ψ = 3.27e-4 (Fig 8).
    pub comb: Vec<TwoResponse>,
    /// Δ = 0 (ψ only).
    pub psi: Vec<TwoResponse>,
    /// ψ = 0 (Δ only).
    pub dlt: Vec<TwoResponse>,
    /// Wear modes, tracked through the sweep (mode 0 = displacement mode at the first frequency).
    pub modes: Vec<WearModes>,
    /// The case.
    pub case: TwoPointCase,
}

/// One evaluation's shared state: the grid and the caches.
pub struct Ctx {
    grid: Vec<f64>,
    rails: RefCell<HashMap<String, Rc<Vec<RailReceptance>>>>,
    sweeps: RefCell<HashMap<String, Rc<Sweep>>>,
    two: RefCell<HashMap<String, Rc<TwoSweep>>>,
}

impl Default for Ctx {
    fn default() -> Self {
        Self::new()
    }
}

pub(crate) fn log_grid(f0: f64, f1: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| (f0.ln() + (f1.ln() - f0.ln()) * i as f64 / (n - 1) as f64).exp())
        .collect()
}

fn track_key(m: &Model) -> String {
    format!("{:?}|{:?}|{:?}", m.material, m.rail, m.support)
}

impl Ctx {
    /// A fresh context with the standard grid (300 log points, 20–2500 Hz) and empty caches.
    pub fn new() -> Self {
        Ctx {
            grid: log_grid(GRID_HZ.0, GRID_HZ.1, GRID_POINTS),
            rails: RefCell::new(HashMap::new()),
            sweeps: RefCell::new(HashMap::new()),
            two: RefCell::new(HashMap::new()),
        }
    }

    /// The standard grid (Hz).
    pub(crate) fn grid(&self) -> &[f64] {
        &self.grid
    }

    /// Rail receptances of `m`'s track on the standard grid (cached per track).
    pub(crate) fn rails(&self, m: &Model) -> Result<Rc<Vec<RailReceptance>>> {
        let key = track_key(m);
        if let Some(r) = self.rails.borrow().get(&key) {
            return Ok(Rc::clone(r));
        }
        let track = Track::new(m)?;
        let v: Vec<RailReceptance> = self
            .grid
            .iter()
            .map(|f| track.at(*f))
            .collect::<Result<_>>()?;
        let rc = Rc::new(v);
        self.rails.borrow_mut().insert(key, Rc::clone(&rc));
        Ok(rc)
    }

    /// The single-point sweep of `m` with `which` on the standard grid (cached).
    pub(crate) fn sweep(&self, m: &Model, which: ContactModel) -> Result<Rc<Sweep>> {
        let key = format!("{m:?}|{which:?}");
        if let Some(s) = self.sweeps.borrow().get(&key) {
            return Ok(Rc::clone(s));
        }
        let rails = self.rails(m)?;
        let s = Rc::new(compute_sweep(m, which, &rails)?);
        self.sweeps.borrow_mut().insert(key, Rc::clone(&s));
        Ok(s)
    }

    /// The two-point sweep of `m` on the standard grid (cached).
    pub(crate) fn two_sweep(&self, m: &Model) -> Result<Rc<TwoSweep>> {
        let key = format!("{m:?}");
        if let Some(s) = self.two.borrow().get(&key) {
            return Ok(Rc::clone(s));
        }
        let rails = self.rails(m)?;
        let case = TwoPointCase::new(m)?;
        let c = |x: f64| Complex64::new(x, 0.0);
        let inputs = [
            case.point_inputs(c(TWO_POINT_DELTA_M), c(TWO_POINT_PSI_RAD)),
            case.point_inputs(c(0.0), c(TWO_POINT_PSI_RAD)),
            case.point_inputs(c(TWO_POINT_DELTA_M), c(0.0)),
        ];
        let n = rails.len();
        let mut comb = Vec::with_capacity(n);
        let mut psi = Vec::with_capacity(n);
        let mut dlt = Vec::with_capacity(n);
        let mut modes = Vec::with_capacity(n);
        for rail in rails.iter() {
            let r = case.solve(rail, &inputs)?;
            if r.len() != 3 {
                return Err(Error::NoConvergence {
                    what: "two-point sweep",
                    detail: "solver returned the wrong number of responses".into(),
                });
            }
            comb.push(r[0]);
            psi.push(r[1]);
            dlt.push(r[2]);
            let (_, md) = case.wear(rail)?;
            modes.push(md);
        }
        track_modes(&mut modes);
        let s = Rc::new(TwoSweep {
            f: self.grid.clone(),
            comb,
            psi,
            dlt,
            modes,
            case,
        });
        self.two.borrow_mut().insert(key, Rc::clone(&s));
        Ok(s)
    }
}

/// Rail receptances of `m`'s track at `freqs` (uncached; for fine local grids).
pub(crate) fn rails_on(m: &Model, freqs: &[f64]) -> Result<Vec<RailReceptance>> {
    let track = Track::new(m)?;
    freqs.iter().map(|f| track.at(*f)).collect()
}

/// Linearly spaced grid from `f0` to `f1` (Hz) in steps of `df`.
pub(crate) fn lin_points(f0: f64, f1: f64, df: f64) -> Vec<f64> {
    let n = ((f1 - f0) / df).round() as usize;
    (0..=n).map(|i| f0 + df * i as f64).collect()
}

/// The single-point sweep of `m` with `which` at the frequencies of `rails` (uncached).
pub(crate) fn compute_sweep(
    m: &Model,
    which: ContactModel,
    rails: &[RailReceptance],
) -> Result<Sweep> {
    let case = SinglePointCase::new(m, which)?;
    let [d_in, p_in] = case.deck_inputs();
    let c_in = Input {
        displacement_m: d_in.displacement_m,
        rotation_rad: p_in.rotation_rad,
    };
    let n = rails.len();
    let (mut d, mut p, mut c) = (
        Vec::with_capacity(n),
        Vec::with_capacity(n),
        Vec::with_capacity(n),
    );
    for rail in rails.iter() {
        let r = case.solve(rail, &[d_in, p_in, c_in])?;
        if r.len() != 3 {
            return Err(Error::NoConvergence {
                what: "single-point sweep",
                detail: "solver returned the wrong number of responses".into(),
            });
        }
        d.push(r[0]);
        p.push(r[1]);
        c.push(r[2]);
    }
    Ok(Sweep {
        f: rails.iter().map(|r| r.freq_hz).collect(),
        d,
        p,
        c,
        case,
    })
}

/// Indices of the grid points with f in [lo, hi] (Hz).
pub(crate) fn band(f: &[f64], lo: f64, hi: f64) -> Vec<usize> {
    (0..f.len()).filter(|&i| f[i] >= lo && f[i] <= hi).collect()
}

/// Median of a non-empty slice (NaN if empty).
pub(crate) fn median(v: &[f64]) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    let n = s.len();
    if n % 2 == 1 {
        s[n / 2]
    } else {
        0.5 * (s[n / 2 - 1] + s[n / 2])
    }
}

/// Maximum of a slice (−∞ if empty).
pub(crate) fn max(v: &[f64]) -> f64 {
    v.iter().copied().fold(f64::NEG_INFINITY, f64::max)
}

/// Minimum of a slice (+∞ if empty).
pub(crate) fn min(v: &[f64]) -> f64 {
    v.iter().copied().fold(f64::INFINITY, f64::min)
}

/// Fraction of `true` in a slice (0 if empty).
pub(crate) fn fraction(v: &[bool]) -> f64 {
    if v.is_empty() {
        return 0.0;
    }
    v.iter().filter(|b| **b).count() as f64 / v.len() as f64
}

/// Phase in degrees, wrapped to (−180, 180].
pub(crate) fn deg(z: Complex64) -> f64 {
    z.arg().to_degrees()
}

/// Wrap an angle in degrees to (−180, 180].
pub(crate) fn wrap_deg(a: f64) -> f64 {
    let mut x = a % 360.0;
    if x > 180.0 {
        x -= 360.0;
    }
    if x <= -180.0 {
        x += 360.0;
    }
    x
}

/// Local maxima of `v` on grid `f` as (frequency, prominence), the prominence being the
/// ratio of the maximum to the higher of the two minima that bound it; only those with
/// prominence ≥ `min_ratio` are returned.
pub(crate) fn peaks_with_prominence(f: &[f64], v: &[f64], min_ratio: f64) -> Vec<(f64, f64)> {
    let n = v.len();
    let mut out = Vec::new();
    for i in 1..n.saturating_sub(1) {
        if v[i] > v[i - 1] && v[i] >= v[i + 1] {
            // walk down to the minima on each side
            let mut l = i;
            while l > 0 && v[l - 1] <= v[l] {
                l -= 1;
            }
            let mut r = i;
            while r + 1 < n && v[r + 1] <= v[r] {
                r += 1;
            }
            let base = v[l].max(v[r]);
            if base > 0.0 && v[i] / base >= min_ratio {
                out.push((f[i], v[i] / base));
            }
        }
    }
    out
}

/// Frequencies (Hz) of the local maxima of `v` with prominence ≥ `min_ratio`.
pub(crate) fn peaks(f: &[f64], v: &[f64], min_ratio: f64) -> Vec<f64> {
    peaks_with_prominence(f, v, min_ratio)
        .into_iter()
        .map(|(x, _)| x)
        .collect()
}
