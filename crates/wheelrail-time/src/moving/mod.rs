//! The discrete track in time: a moving modal Green's function (`docs/model/moving_green.md`).
//!
//! One set of common poles is fitted over all positions in a bay; the residues R_j(ξ) are
//! factored as c_j(ξ) b_j(ξ) (§2.3) and interpolated over the bay by trigonometric series
//! (periodic or anti-periodic columns), so the state matrix is fixed and the input and
//! output maps move with the wheel, ξ = x_w mod L (§2.4).

use std::f64::consts::PI;

use num_complex::Complex64 as C;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use wheelrail::numerics::laplace_s;
use wheelrail::params::Damping;
use wheelrail::track::damping::causal_model;
use wheelrail::track::discrete::DiscreteTrack;
use wheelrail::track::receptance::RailReceptance;
use wheelrail::Model;

use crate::error::{Error, Result};
use crate::rail::{log_grid, RailFit, RailFitOptions};
use crate::vfit::{fit_residues, initial_poles, vector_fit, RationalFit};

mod stepper;
pub use stepper::{MovingStepper, PositionMaps, StepMaps};

/// How each residue R_j(ξ) is split into output and input maps (moving_green.md §2.3).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum Factorisation {
    /// c = Λ, b = Λᵀ with R = ΛΛᵀ (complex-symmetric Cholesky, eq. 2.5): exact for a modal
    /// expansion (rank-one residues); its square roots are not smooth over the bay for the
    /// fitted poles whose residue passes near zero (§5), so it is an option.
    Symmetric,
    /// c = R(ξ), b = I (eq. 2.5b): exact at a frozen position, smooth in ξ; wrong at O(V)
    /// (§2.3). A sensitivity check.
    Output,
    /// The mean of the frozen-output (c = R, b = I) and frozen-input (c = I, b = R) kernels,
    /// each with weight ½ (eq. 2.5c): exact at a frozen position, reciprocal, right to O(V)
    /// (review R1.2), no square roots. The default.
    #[default]
    Mean,
}

/// Options of the moving fit (moving_green.md §2.3).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MovingFitOptions {
    /// Number N_x of equally spaced positions in the bay where the residues are fitted (even,
    /// 4 … 64).
    pub positions: usize,
    /// The factorisation of the residues.
    pub factorisation: Factorisation,
}

impl Default for MovingFitOptions {
    fn default() -> Self {
        MovingFitOptions {
            positions: 32,
            factorisation: Factorisation::Mean,
        }
    }
}

/// One column of a pole's factor: output map c(ξ) (2 rows: vertical uses row 0; lateral rows
/// w2/T and φ/M) by its trigonometric series (eq. 2.6), and the input map.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Column {
    /// Anti-periodic over a bay (ε = 1 in eq. 2.6).
    pub antiperiodic: bool,
    /// Fourier coefficients ĉ_m of the rows, m = −N/2 ..= N/2.
    pub coefficients: Vec<[C; 2]>,
    /// Which map carries the series (§2.3).
    pub role: Role,
}

/// The role of a column's series (moving_green.md §2.3).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Role {
    /// c = b = the series (symmetric factor).
    Symmetric,
    /// c = the series, b = e_k.
    Output(usize),
    /// c = e_k, b = the series.
    Input(usize),
}

fn unit(k: usize) -> [C; 2] {
    let mut b = [C::new(0.0, 0.0); 2];
    b[k] = C::new(1.0, 0.0);
    b
}

fn unit_series(n: usize, k: usize) -> Vec<[C; 2]> {
    let mut v = vec![[C::new(0.0, 0.0); 2]; n];
    v[n / 2][k] = C::new(1.0, 0.0);
    v
}

/// The fitted rail on discrete supports (moving_green.md §2.3).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MovingFit {
    /// Support spacing L (m).
    pub spacing_m: f64,
    /// Options used.
    pub options: MovingFitOptions,
    /// Vertical poles (rad/s), as [`RationalFit::poles`].
    pub vertical_poles: Vec<C>,
    /// Lateral/torsional poles (rad/s).
    pub lateral_poles: Vec<C>,
    /// Per vertical pole, its column(s).
    pub vertical: Vec<Vec<Column>>,
    /// Per lateral pole, its columns.
    pub lateral: Vec<Vec<Column>>,
    /// Max relative error of H22, H33, H44, H24 over the accuracy band at the fit positions
    /// ξ_k = kL/N_x (–).
    pub sample_error: [f64; 4],
    /// The same at the mid positions (k + ½)L/N_x, through the interpolation (2.6) (–).
    pub midpoint_error: [f64; 4],
}

/// Fewest pole pairs (vertical, lateral) of a discrete-track fit (moving_green.md §5).
pub const DISCRETE_MIN_PAIRS: [usize; 2] = [28, 48];

/// Version of the moving fit's code in its cache fingerprint (moving_green.md §8): bump it when
/// the same inputs give a different fit.
pub const MODEL_VERSION: u64 = 1;

/// Everything the fit [`fit_discrete`] of `model` with `o`, `mo` depends on, as text
/// (moving_green.md §8): the steel, the rail section, the support, the spacing, both options
/// and [`MODEL_VERSION`], each by its `Debug` form (an `f64` prints as the shortest decimal that
/// reads back to the same bits). Not the speed, the load, the contact or the wheel: the fit is of
/// the frozen receptance over the whole bay (§1 item 3). The cache's fingerprint hashes it.
pub fn fit_inputs(model: &Model, o: &RailFitOptions, mo: &MovingFitOptions) -> String {
    format!(
        "moving-green v{MODEL_VERSION}; material {:?}; rail {:?}; support {:?}; layout {:?} \
         spacing_m {:?} moving_load {:?}; fit {:?}; moving {:?}",
        model.material,
        model.rail,
        model.support,
        model.layout.support,
        model.layout.spacing_m,
        model.layout.moving_load,
        o,
        mo
    )
}

/// Driving-point receptances of the deck's discrete track, `out[i][n]` at `positions_m[i]`
/// and `freqs_hz[n]`; with `support.damping = "causal"` the causal discrete track frequency
/// by frequency (moving_green.md §1 item 4).
///
/// Errors: the core's discrete-track errors; a causal reference frequency not finite > 0.
pub fn discrete_receptances(
    model: &Model,
    freqs_hz: &[f64],
    positions_m: &[f64],
) -> Result<Vec<Vec<RailReceptance>>> {
    let l = model.layout.spacing_m;
    let base = DiscreteTrack::new(model, l)?;
    match model.support.damping {
        Damping::Hysteretic => Ok(base.sweep_positions_par(freqs_hz, positions_m)?),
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
            let cw = base.web_factor();
            let per_f: Vec<Vec<RailReceptance>> = freqs_hz
                .par_iter()
                .map(|&f| {
                    let m = causal_model(model, f, &refs, cw);
                    let s = DiscreteTrack::new(&m, l)?.solve(f)?;
                    Ok(positions_m.iter().map(|&x| s.at(x)).collect())
                })
                .collect::<Result<_>>()?;
            Ok((0..positions_m.len())
                .map(|i| per_f.iter().map(|r| r[i]).collect())
                .collect())
        }
    }
}

/// Continuous branch of √r along the samples, and whether the column comes back with the
/// opposite sign after one bay (moving_green.md §2.3).
fn branch(prev: Option<C>, v: C) -> C {
    match prev {
        Some(p) if (v * p.conj()).re < 0.0 => -v,
        _ => v,
    }
}

/// Trigonometric coefficients (eq. 2.6) of samples `s[k]` at ξ_k = kL/N (N even), with the
/// anti-periodic shift removed first.
fn coefficients(s: &[[C; 2]], antiperiodic: bool) -> Vec<[C; 2]> {
    let n = s.len();
    let h = n / 2;
    let shifted: Vec<[C; 2]> = s
        .iter()
        .enumerate()
        .map(|(k, v)| {
            if antiperiodic {
                let e = C::from_polar(1.0, -PI * k as f64 / n as f64);
                [v[0] * e, v[1] * e]
            } else {
                *v
            }
        })
        .collect();
    let dft = |m: i64| -> [C; 2] {
        let mut a = [C::new(0.0, 0.0); 2];
        for (k, v) in shifted.iter().enumerate() {
            let e = C::from_polar(1.0 / n as f64, -2.0 * PI * (m * k as i64) as f64 / n as f64);
            a[0] += v[0] * e;
            a[1] += v[1] * e;
        }
        a
    };
    let mut out: Vec<[C; 2]> = (-(h as i64)..=(h as i64)).map(dft).collect();
    // Nyquist split evenly between ±N/2 (the DFT gives the same value at both ends).
    let last = out.len() - 1;
    for i in [0, last] {
        out[i] = out[i].map(|v| 0.5 * v);
    }
    out
}

/// The powers e^{2πimξ/L}, m = −h ..= h, and e^{iπξ/L}, at rail position x (m), reduced
/// modulo 2L (the anti-periodic columns have period 2L).
struct Phases {
    powers: Vec<C>,
    half: C,
}

fn phases(x_m: f64, l: f64, h: usize) -> Phases {
    let x = x_m.rem_euclid(2.0 * l);
    let e = C::from_polar(1.0, 2.0 * PI * x / l);
    let mut powers = vec![C::new(0.0, 0.0); 2 * h + 1];
    powers[h] = C::new(1.0, 0.0);
    for m in 1..=h {
        powers[h + m] = powers[h + m - 1] * e;
        powers[h - m] = powers[h - m + 1] * e.conj();
    }
    Phases {
        powers,
        half: C::from_polar(1.0, PI * x / l),
    }
}

impl Column {
    /// ∂c/∂x at the phases (1/m times the units of c; eq. 2.6 differentiated).
    fn slope_at(&self, ph: &Phases, l: f64) -> [C; 2] {
        if let Role::Input(_) = self.role {
            return [C::new(0.0, 0.0); 2];
        }
        let h = (self.coefficients.len() / 2) as f64;
        let eps = if self.antiperiodic { 0.5 } else { 0.0 };
        let mut a = [C::new(0.0, 0.0); 2];
        for (m, (c, e)) in self.coefficients.iter().zip(ph.powers.iter()).enumerate() {
            let ik = C::new(0.0, 2.0 * PI * (m as f64 - h + eps) / l);
            a[0] += c[0] * e * ik;
            a[1] += c[1] * e * ik;
        }
        if self.antiperiodic {
            a[0] *= ph.half;
            a[1] *= ph.half;
        }
        a
    }

    /// The maps (c, b) at the phases (§2.3).
    fn maps(&self, ph: &Phases) -> ([C; 2], [C; 2]) {
        let sv = self.series_at(ph);
        match self.role {
            Role::Symmetric => (sv, sv),
            Role::Output(k) => (sv, unit(k)),
            Role::Input(k) => (unit(k), sv),
        }
    }

    /// The series (eq. 2.6) at the phases.
    fn series_at(&self, ph: &Phases) -> [C; 2] {
        let mut a = [C::new(0.0, 0.0); 2];
        for (c, e) in self.coefficients.iter().zip(ph.powers.iter()) {
            a[0] += c[0] * e;
            a[1] += c[1] * e;
        }
        if self.antiperiodic {
            a[0] *= ph.half;
            a[1] *= ph.half;
        }
        a
    }

    /// ε (eq. 2.6) of the input map b: the series' for `Symmetric` and `Input`; 0 for
    /// `Output`, whose b is the constant unit map (periodic whatever the series), eq. (2.8).
    fn input_eps(&self) -> i64 {
        match self.role {
            Role::Output(_) => 0,
            _ => i64::from(self.antiperiodic),
        }
    }

    /// ε (eq. 2.6) of the output map c: the series' for `Symmetric` and `Output`; 0 for
    /// `Input`, whose c is the constant unit map, eq. (2.8).
    fn output_eps(&self) -> i64 {
        match self.role {
            Role::Input(_) => 0,
            _ => i64::from(self.antiperiodic),
        }
    }

    /// Fourier coefficients of the input map, m = −h ..= h (eq. 2.8).
    fn input_coefficients(&self) -> Vec<[C; 2]> {
        match self.role {
            Role::Output(k) => unit_series(self.coefficients.len(), k),
            _ => self.coefficients.clone(),
        }
    }

    /// Fourier coefficients of the output map (eq. 2.8).
    fn output_coefficients(&self) -> Vec<[C; 2]> {
        match self.role {
            Role::Input(k) => unit_series(self.coefficients.len(), k),
            _ => self.coefficients.clone(),
        }
    }
}

/// Residue columns of the vertical pole from its samples r33(ξ_k) (eq. 2.5).
fn vertical_columns(r: &[C], f: Factorisation) -> Vec<Column> {
    match f {
        Factorisation::Output => vec![Column {
            antiperiodic: false,
            coefficients: coefficients(
                &r.iter().map(|&x| [x, C::new(0.0, 0.0)]).collect::<Vec<_>>(),
                false,
            ),
            role: Role::Output(0),
        }],
        Factorisation::Mean => {
            let half: Vec<[C; 2]> = r.iter().map(|&x| [0.5 * x, C::new(0.0, 0.0)]).collect();
            let c = coefficients(&half, false);
            vec![
                Column {
                    antiperiodic: false,
                    coefficients: c.clone(),
                    role: Role::Output(0),
                },
                Column {
                    antiperiodic: false,
                    coefficients: c,
                    role: Role::Input(0),
                },
            ]
        }
        Factorisation::Symmetric => {
            let mut prev = None;
            let mut s = Vec::with_capacity(r.len());
            for &x in r {
                let v = branch(prev, x.sqrt());
                prev = Some(v);
                s.push([v, C::new(0.0, 0.0)]);
            }
            let wrap = branch(prev, r[0].sqrt());
            let anti = (wrap * s[0][0].conj()).re < 0.0;
            vec![Column {
                antiperiodic: anti,
                coefficients: coefficients(&s, anti),
                role: Role::Symmetric,
            }]
        }
    }
}

/// Residue columns of a lateral pole from its samples (r22, r24, r44)(ξ_k) (eq. 2.5).
fn lateral_columns(r: &[[C; 3]], f: Factorisation) -> Vec<Column> {
    let z = C::new(0.0, 0.0);
    match f {
        Factorisation::Output | Factorisation::Mean => {
            let mean = f == Factorisation::Mean;
            let w = if mean { 0.5 } else { 1.0 };
            let mut out = Vec::new();
            for k in 0..2 {
                let s: Vec<[C; 2]> = r
                    .iter()
                    .map(|x| {
                        if k == 0 {
                            [w * x[0], w * x[1]]
                        } else {
                            [w * x[1], w * x[2]]
                        }
                    })
                    .collect();
                let c = coefficients(&s, false);
                if mean {
                    out.push(Column {
                        antiperiodic: false,
                        coefficients: c.clone(),
                        role: Role::Input(k),
                    });
                }
                out.push(Column {
                    antiperiodic: false,
                    coefficients: c,
                    role: Role::Output(k),
                });
            }
            out
        }
        Factorisation::Symmetric => {
            // Pivot: the diagonal entry least likely to pass through zero over the bay.
            let ratio = |i: usize| {
                let (lo, hi) = r.iter().fold((f64::INFINITY, 0.0_f64), |(a, b), x| {
                    (a.min(x[i].norm()), b.max(x[i].norm()))
                });
                if hi > 0.0 {
                    lo / hi
                } else {
                    0.0
                }
            };
            let q = if ratio(0) >= ratio(2) { 0 } else { 1 };
            let (dq, dother) = if q == 0 { (0, 2) } else { (2, 0) };
            let chol = |x: &[C; 3], p1: Option<C>, p2: Option<C>| -> (C, C, C) {
                let l1 = branch(p1, x[dq].sqrt());
                let l21 = if l1.norm() > 0.0 { x[1] / l1 } else { z };
                let l2 = branch(p2, (x[dother] - l21 * l21).sqrt());
                (l1, l21, l2)
            };
            let (mut p1, mut p2) = (None, None);
            let mut c1 = Vec::with_capacity(r.len());
            let mut c2 = Vec::with_capacity(r.len());
            for x in r {
                let (l1, l21, l2) = chol(x, p1, p2);
                p1 = Some(l1);
                p2 = Some(l2);
                let (mut a, mut b) = ([z; 2], [z; 2]);
                a[q] = l1;
                a[1 - q] = l21;
                b[1 - q] = l2;
                c1.push(a);
                c2.push(b);
            }
            let (w1, _, w2) = chol(&r[0], p1, p2);
            let anti1 = (w1 * c1[0][q].conj()).re < 0.0;
            let anti2 = (w2 * c2[0][1 - q].conj()).re < 0.0;
            vec![
                Column {
                    antiperiodic: anti1,
                    coefficients: coefficients(&c1, anti1),
                    role: Role::Symmetric,
                },
                Column {
                    antiperiodic: anti2,
                    coefficients: coefficients(&c2, anti2),
                    role: Role::Symmetric,
                },
            ]
        }
    }
}

/// R = Σ_columns c bᵀ of one pole at phases `ph` (rows/inputs 0, 1).
fn residue_of(cols: &[Column], ph: &Phases) -> [[C; 2]; 2] {
    let mut r = [[C::new(0.0, 0.0); 2]; 2];
    for col in cols {
        let (c, b) = col.maps(ph);
        for (ri, ci) in r.iter_mut().zip(c) {
            for (rik, bk) in ri.iter_mut().zip(b) {
                *rik += ci * bk;
            }
        }
    }
    r
}

impl MovingFit {
    /// Half the number of positions (the highest harmonic).
    fn harmonics(&self) -> usize {
        self.options.positions / 2
    }

    /// Whether the fit has the shape its realisation needs (moving_green.md §2.3–2.4): one
    /// group of columns per pole, vertical and lateral, and every column's series with
    /// `positions + 1` coefficients (m = −N_x/2 ..= N_x/2, eq. 2.6), as [`fit_discrete`] makes
    /// it. A hand-made or edited fit that breaks it would otherwise lose columns silently.
    ///
    /// Errors: [`Error::InvalidParameter`] naming the first broken count, its value and the
    /// count it must have.
    pub fn check(&self) -> Result<()> {
        let groups = [
            (
                "moving fit: vertical column groups",
                self.vertical.len(),
                self.vertical_poles.len(),
            ),
            (
                "moving fit: lateral column groups",
                self.lateral.len(),
                self.lateral_poles.len(),
            ),
        ];
        for (name, n, poles) in groups {
            if n != poles {
                return Err(Error::InvalidParameter {
                    name,
                    value: n as f64,
                    allowed: format!("{poles} (one group per pole)"),
                });
            }
        }
        let want = 2 * self.harmonics() + 1;
        let bad = self
            .vertical
            .iter()
            .chain(self.lateral.iter())
            .flatten()
            .map(|c| c.coefficients.len())
            .find(|&n| n != want);
        match bad {
            Some(n) => Err(Error::InvalidParameter {
                name: "moving fit: coefficients of a column's series",
                value: n as f64,
                allowed: format!("{want} (positions + 1, moving_green.md eq. 2.6)"),
            }),
            None => Ok(()),
        }
    }

    /// Residues at rail position `x_m` (m): vertical r33 per pole, lateral (r22, r24, r44)
    /// per pole, through the factorised interpolant (eqs 2.5–2.6).
    pub fn residues_at(&self, x_m: f64) -> (Vec<C>, Vec<[C; 3]>) {
        let ph = phases(x_m, self.spacing_m, self.harmonics());
        let v = self
            .vertical
            .iter()
            .map(|c| residue_of(c, &ph)[0][0])
            .collect();
        let l = self
            .lateral
            .iter()
            .map(|c| {
                let r = residue_of(c, &ph);
                [r[0][0], 0.5 * (r[0][1] + r[1][0]), r[1][1]]
            })
            .collect();
        (v, l)
    }

    /// The fit as a rational function at a frozen position `x_m` (m): (vertical, lateral)
    /// with the residues of that position (eq. 2.4).
    pub fn frozen(&self, x_m: f64) -> (RationalFit, RationalFit) {
        let (v, l) = self.residues_at(x_m);
        (
            RationalFit {
                poles: self.vertical_poles.clone(),
                residues: vec![v],
            },
            RationalFit {
                poles: self.lateral_poles.clone(),
                residues: (0..3).map(|e| l.iter().map(|r| r[e]).collect()).collect(),
            },
        )
    }

    /// Fitted transfer receptance, load at `load_m`, response at `response_m` (m), implied by
    /// the factorisation (moving_green.md §3): Σ_j c_j(x) b_j(x′)/(s − p_j) + conjugates,
    /// as [[H22, H24], [H42, H44]] and H33.
    pub fn transfer(&self, freq_hz: f64, load_m: f64, response_m: f64) -> ([[C; 2]; 2], C) {
        let h = self.harmonics();
        let (pl, pr) = (
            phases(load_m, self.spacing_m, h),
            phases(response_m, self.spacing_m, h),
        );
        let s = laplace_s(freq_hz);
        let pair = |p: C, r: C| {
            let mut a = r / (s - p);
            if p.im > 0.0 {
                a += r.conj() / (s - p.conj());
            }
            a
        };
        let mut v = C::new(0.0, 0.0);
        for (p, cols) in self.vertical_poles.iter().zip(self.vertical.iter()) {
            for col in cols {
                let c = col.maps(&pr).0;
                let b = col.maps(&pl).1;
                v += pair(*p, c[0] * b[0]);
            }
        }
        let mut lat = [[C::new(0.0, 0.0); 2]; 2];
        for (p, cols) in self.lateral_poles.iter().zip(self.lateral.iter()) {
            for col in cols {
                let c = col.maps(&pr).0;
                let b = col.maps(&pl).1;
                for (li, ci) in lat.iter_mut().zip(c) {
                    for (lik, bk) in li.iter_mut().zip(b) {
                        *lik += pair(*p, ci * bk);
                    }
                }
            }
        }
        (lat, v)
    }
}

/// Fit the deck's discrete track (moving_green.md §2.3): poles relocated on the driving
/// points at ξ = 0, L/4, L/2, residues at N_x positions with the poles fixed, factored and
/// interpolated. Returns the [`RailFit`] whose `vertical`/`lateral` are the bay averages and
/// whose `moving` holds the position-dependent fit.
///
/// Errors: positions odd or outside 4 … 64; the discrete track's errors;
/// [`Error::FitInaccurate`] above `options.tolerance` (samples or mid positions);
/// [`Error::NotPassive`] at a fit position.
pub fn fit_discrete(model: &Model, o: RailFitOptions, mo: MovingFitOptions) -> Result<RailFit> {
    // The periodic track's receptances have more features than the continuous track's
    // (Floquet band edges, pinned–pinned peaks): at least 28/48 pole pairs (§5).
    if model.layout.moving_load {
        return Err(Error::InvalidParameter {
            name: "support.moving_load",
            value: 1.0,
            allowed: "false with support.layout = \"discrete\" (the discrete track in time moves its own maps; moving_green.md §1)".into(),
        });
    }
    let mut o = o;
    o.vertical_pairs = o.vertical_pairs.max(DISCRETE_MIN_PAIRS[0]);
    o.lateral_pairs = o.lateral_pairs.max(DISCRETE_MIN_PAIRS[1]);
    let n = mo.positions;
    if !(4..=64).contains(&n) || n % 2 != 0 {
        return Err(Error::InvalidParameter {
            name: "moving fit positions",
            value: n as f64,
            allowed: "even, 4 … 64".into(),
        });
    }
    let l = model.layout.spacing_m;
    let f = log_grid(o.f_lo_hz, o.f_hi_hz, o.points);
    let s: Vec<C> = f.iter().map(|&x| laplace_s(x)).collect();
    // Positions: N samples, N mid positions, and the three pole positions.
    let mut pos: Vec<f64> = (0..n).map(|k| k as f64 * l / n as f64).collect();
    pos.extend((0..n).map(|k| (k as f64 + 0.5) * l / n as f64));
    let pole_pos = [0, n / 4, n / 2];
    let rec = discrete_receptances(model, &f, &pos)?;
    let w = |v: &[C]| v.iter().map(|x| 1.0 / x.norm()).collect::<Vec<f64>>();
    let get = |i: usize, e: usize| -> Vec<C> {
        rec[i]
            .iter()
            .map(|r| match e {
                0 => r.h22,
                1 => r.h24,
                2 => r.h44,
                _ => r.h33,
            })
            .collect()
    };
    let (wlo, whi) = (2.0 * PI * o.f_lo_hz, 2.0 * PI * o.f_hi_hz);
    let fail = |entry| Error::FitInaccurate {
        entry,
        error: f64::INFINITY,
        tolerance: o.tolerance,
    };
    let vdata: Vec<Vec<C>> = pole_pos.iter().map(|&i| get(i, 3)).collect();
    let vw: Vec<Vec<f64>> = vdata.iter().map(|d| w(d)).collect();
    let vfit = vector_fit(
        &s,
        &vdata,
        &vw,
        initial_poles(wlo, whi, o.vertical_pairs),
        o.iterations,
    )
    .ok_or_else(|| fail("H33"))?;
    let ldata: Vec<Vec<C>> = pole_pos
        .iter()
        .flat_map(|&i| [get(i, 0), get(i, 1), get(i, 2)])
        .collect();
    let lw: Vec<Vec<f64>> = ldata.iter().map(|d| w(d)).collect();
    let lfit = vector_fit(
        &s,
        &ldata,
        &lw,
        initial_poles(wlo, whi, o.lateral_pairs),
        o.iterations,
    )
    .ok_or_else(|| fail("H22"))?;
    // Residues at the N sample positions with the poles fixed.
    let mut vs: Vec<Vec<C>> = Vec::with_capacity(n); // [k][pole]
    let mut ls: Vec<Vec<[C; 3]>> = Vec::with_capacity(n);
    for k in 0..n {
        let d = get(k, 3);
        vs.push(fit_residues(&vfit.poles, &s, &d, &w(&d)).ok_or_else(|| fail("H33"))?);
        let r: Vec<Vec<C>> = (0..3)
            .map(|e| {
                let d = get(k, e);
                fit_residues(&lfit.poles, &s, &d, &w(&d)).ok_or_else(|| fail("H22"))
            })
            .collect::<Result<_>>()?;
        ls.push(
            (0..lfit.poles.len())
                .map(|j| [r[0][j], r[1][j], r[2][j]])
                .collect(),
        );
    }
    let vertical: Vec<Vec<Column>> = (0..vfit.poles.len())
        .map(|j| {
            let r: Vec<C> = vs.iter().map(|x| x[j]).collect();
            vertical_columns(&r, mo.factorisation)
        })
        .collect();
    let lateral: Vec<Vec<Column>> = (0..lfit.poles.len())
        .map(|j| {
            let r: Vec<[C; 3]> = ls.iter().map(|x| x[j]).collect();
            lateral_columns(&r, mo.factorisation)
        })
        .collect();
    let mut mf = MovingFit {
        spacing_m: l,
        options: mo,
        vertical_poles: vfit.poles.clone(),
        lateral_poles: lfit.poles.clone(),
        vertical,
        lateral,
        sample_error: [0.0; 4],
        midpoint_error: [0.0; 4],
    };
    // Accuracy over the band, through the factorised interpolant (eq. 2.6).
    for (i, &x) in pos.iter().enumerate() {
        let (fv, fl) = mf.frozen(x);
        let mut err = [0.0_f64; 4];
        for r in rec[i]
            .iter()
            .filter(|r| r.freq_hz >= o.accuracy_lo_hz && r.freq_hz <= o.accuracy_hi_hz)
        {
            let sj = laplace_s(r.freq_hz);
            let e = |fit: &RationalFit, m: usize, v: C| (fit.eval(m, sj) - v).norm() / v.norm();
            err[0] = err[0].max(e(&fl, 0, r.h22));
            err[1] = err[1].max(e(&fv, 0, r.h33));
            err[2] = err[2].max(e(&fl, 2, r.h44));
            err[3] = err[3].max(e(&fl, 1, r.h24));
        }
        let target = if i < n {
            &mut mf.sample_error
        } else {
            &mut mf.midpoint_error
        };
        for (t, e) in target.iter_mut().zip(err) {
            *t = if e.is_nan() { f64::NAN } else { t.max(e) };
        }
    }
    let mut worst = [0.0_f64; 4];
    for (k, name) in ["H22", "H33", "H44", "H24"].iter().enumerate() {
        worst[k] = mf.sample_error[k].max(mf.midpoint_error[k]);
        if worst[k].is_nan() || worst[k] > o.tolerance {
            return Err(Error::FitInaccurate {
                entry: name,
                error: worst[k],
                tolerance: o.tolerance,
            });
        }
    }
    // Bay averages (the rational fit a frequency-domain user of `RailFit` sees).
    let mean_v: Vec<C> = (0..vfit.poles.len())
        .map(|j| vs.iter().map(|x| x[j]).sum::<C>() / n as f64)
        .collect();
    let mean_l: Vec<Vec<C>> = (0..3)
        .map(|e| {
            (0..lfit.poles.len())
                .map(|j| ls.iter().map(|x| x[j][e]).sum::<C>() / n as f64)
                .collect()
        })
        .collect();
    // Passivity (time_domain.md §2.4) at every fit position.
    let mut margin = (f64::INFINITY, 0.0);
    for k in 0..n {
        let (fv, fl) = mf.frozen(k as f64 * l / n as f64);
        let probe = RailFit {
            vertical: fv,
            lateral: fl,
            max_relative_error: worst,
            passivity_margin: 0.0,
            passivity_margin_freq_hz: 0.0,
            options: o,
            moving: None,
        };
        let m = probe.passivity(o.f_lo_hz / 100.0, o.f_hi_hz, 1000);
        if m.0 < margin.0 {
            margin = m;
        }
    }
    let m = if o.tolerance > 100.0 {
        margin.0.max(0.0)
    } else {
        margin.0
    };
    if m < -1e-6 {
        return Err(Error::NotPassive {
            margin: m,
            freq_hz: margin.1,
        });
    }
    Ok(RailFit {
        vertical: RationalFit {
            poles: vfit.poles,
            residues: vec![mean_v],
        },
        lateral: RationalFit {
            poles: lfit.poles,
            residues: mean_l,
        },
        max_relative_error: worst,
        passivity_margin: m,
        passivity_margin_freq_hz: margin.1,
        options: o,
        moving: Some(Box::new(mf)),
    })
}
