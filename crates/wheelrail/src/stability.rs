//! Linear stability of the closed loop by the argument principle (`docs/model/stability.md`;
//! reconstruction/track.md §5.8, method 1).
//!
//! D(s) = det A(s) is analytic in Re s > 0 when the rail is causal and passive and the
//! contact law is causal. Its number of zeros there is Z = −Δarg D / 2π along the imaginary
//! axis traversed upwards and closed through the right half-plane. With real parameters
//! D(−iω) = conj D(iω), so Δarg over ω ∈ [0, Ω] counts twice.
//!
//! Hysteretic loss factors are not causal; for this analysis each is replaced by the
//! Kelvin–Voigt (viscous) damping that equals it at a reference frequency:
//! k(1 + iη) → k(1 + iη f/f_ref), i.e. k + c s with c = kη/(2π f_ref) ([`causal_model`],
//! `docs/model/damping.md` eq. 1, shared with the frequency response of a deck with
//! `support.damping = "causal"`; such a deck's own reference frequencies are used).

use num_complex::Complex64;

use crate::case::{Case, SinglePointCase, TwoPointCase};
use crate::contact::LinearisedLaw;
use crate::numerics::laplace_s;
use crate::numerics::linalg::Lu;
use crate::params::Model;
use crate::track::layout::RailTrack;
use crate::track::receptance::{RailReceptance, Track};
use crate::{Error, Result};

pub use crate::params::CausalReference;
pub use crate::track::damping::causal_model;

/// The reference frequencies of the count for `model`: the deck's own when its damping is
/// already causal (`docs/model/damping.md`: the substitution is made once, never twice),
/// else `refs`.
fn references(model: &Model, refs: &CausalReference) -> CausalReference {
    crate::track::damping::causal_reference(model).unwrap_or(*refs)
}

/// Result of the argument-principle count.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StabilityReport {
    /// Zeros of det A in Re s > 0: closed-loop modes that grow (0 = stable).
    pub unstable_roots: i64,
    /// Zeros of the rail-only determinant (contact law removed) in Re s > 0 (0 expected).
    pub rail_unstable_roots: i64,
    /// Winding of det A along the contour, in turns (counter-clockwise positive).
    pub winding_turns: f64,
    /// Margin: min over ω of |D(iω)/D_rail(iω)|, the return difference of the creep loop
    /// (1 = no feedback, 0 = a root on the imaginary axis).
    pub margin: f64,
    /// Frequency of that minimum (Hz).
    pub margin_freq_hz: f64,
    /// Upper end of the frequency axis used (Hz).
    pub max_freq_hz: f64,
    /// Number of evaluations of D.
    pub evaluations: usize,
}

/// Count the zeros of D(s) in the right half-plane from D(iω), given by `eval(f)` as
/// (D, D_rail) at frequency f (Hz), on [0, f_max]. The grid is geometric from `f_min` and
/// refined by bisection wherever the phase of D or D_rail moves by more than 0.2 rad.
pub fn argument_principle(
    f_min_hz: f64,
    f_max_hz: f64,
    eval: impl Fn(f64) -> Result<(Complex64, Complex64)>,
) -> Result<StabilityReport> {
    let n0 = 600usize;
    let mut fs: Vec<f64> = (0..=n0)
        .map(|i| f_min_hz * (f_max_hz / f_min_hz).powf(i as f64 / n0 as f64))
        .collect();
    let mut vals: Vec<(Complex64, Complex64)> =
        fs.iter().map(|f| eval(*f)).collect::<Result<_>>()?;
    let mut evaluations = vals.len();
    let step = |a: Complex64, b: Complex64| (b / a).arg();
    // adaptive refinement
    let mut i = 0;
    while i + 1 < fs.len() {
        let (d0, r0) = vals[i];
        let (d1, r1) = vals[i + 1];
        if (step(d0, d1).abs() > 0.2 || step(r0, r1).abs() > 0.2)
            && fs[i + 1] - fs[i] > 1e-6 * fs[i]
        {
            let fm = (fs[i] * fs[i + 1]).sqrt();
            let vm = eval(fm)?;
            evaluations += 1;
            fs.insert(i + 1, fm);
            vals.insert(i + 1, vm);
            if evaluations > 200_000 {
                return Err(Error::NoConvergence {
                    what: "argument-principle grid",
                    detail: format!("phase still unresolved near {fm:.3} Hz"),
                });
            }
            continue;
        }
        i += 1;
    }
    for (f, (d, r)) in fs.iter().zip(vals.iter()) {
        if d.norm() == 0.0 || r.norm() == 0.0 || !d.is_finite() || !r.is_finite() {
            return Err(Error::Singular {
                what: "closed-loop determinant on the imaginary axis",
                freq_hz: *f,
            });
        }
    }
    // Segment [0, f_min]: D is real at ω = 0; include the phase from the real axis to D(f_min).
    let unwrap = |k: usize| -> f64 {
        let sel = |v: &(Complex64, Complex64)| if k == 0 { v.0 } else { v.1 };
        let first = sel(&vals[0]);
        let d0 = Complex64::new(first.re.signum().max(0.0) * 2.0 - 1.0, 0.0);
        let mut total = step(d0, first);
        for w in vals.windows(2) {
            total += step(sel(&w[0]), sel(&w[1]));
        }
        total
    };
    let dphi = unwrap(0);
    let dphi_rail = unwrap(1);
    // Full contour: twice the upper half; the closing semicircle adds nothing when D tends to
    // a nonzero constant (checked by the caller's choice of f_max).
    let winding = 2.0 * dphi / (2.0 * std::f64::consts::PI);
    let winding_rail = 2.0 * dphi_rail / (2.0 * std::f64::consts::PI);
    let (mut margin, mut mf) = (f64::INFINITY, f_min_hz);
    for (f, (d, r)) in fs.iter().zip(vals.iter()) {
        let m = (d / r).norm();
        if m < margin {
            margin = m;
            mf = *f;
        }
    }
    Ok(StabilityReport {
        unstable_roots: (-winding).round() as i64,
        rail_unstable_roots: (-winding_rail).round() as i64,
        winding_turns: winding,
        margin,
        margin_freq_hz: mf,
        max_freq_hz: f_max_hz,
        evaluations,
    })
}

fn det<const N: usize>(a: [[Complex64; N]; N]) -> Complex64 {
    Lu::new(a)
        .map(|lu| lu.determinant())
        .unwrap_or(Complex64::new(0.0, 0.0))
}

/// The causal rail receptance at `freq_hz` (hysteretic damping replaced per [`causal_model`]),
/// of the deck's layout: continuous, or discrete supports at the deck's position
/// (`docs/model/stability.md` §5).
///
/// Errors: [`Error::InvalidParameter`] naming `support.moving_load` for the moving load (its
/// loss factors act at Ω = ω + kV, not at the load's frequency, so the per-frequency
/// substitution is not defined), and the tracks' errors.
pub fn causal_receptance(
    model: &Model,
    freq_hz: f64,
    refs: &CausalReference,
    web_factor: f64,
) -> Result<RailReceptance> {
    if model.layout.moving_load {
        return Err(Error::InvalidParameter {
            name: "support.moving_load",
            value: 1.0,
            allowed: "false for the stability count (docs/model/stability.md §5)".into(),
        });
    }
    let refs = references(model, refs);
    // `causal_model` returns the hysteretic loss factors of this one frequency.
    RailTrack::new(&causal_model(model, freq_hz, &refs, web_factor))?.at(freq_hz)
}

/// The stability count handles the fixed wheel only: a rigid or modal wheelset is free
/// laterally (no primary lateral stiffness in `wheel.md` §3), so det A has a zero or pole at
/// s = 0 on the contour (`docs/model/stability.md` §5).
fn require_fixed_wheel(model: &Model) -> Result<()> {
    if model.wheel_model.is_fixed() && !model.layout.moving_load {
        return Ok(());
    }
    if model.layout.moving_load {
        return Err(Error::InvalidParameter {
            name: "support.moving_load",
            value: 1.0,
            allowed: "false for the stability count (docs/model/stability.md §5)".into(),
        });
    }
    Err(Error::InvalidParameter {
        name: "wheel.model",
        value: f64::NAN,
        allowed: "\"fixed\" for the stability count (a free wheelset puts a root of det A at s = 0; docs/model/stability.md §5)".into(),
    })
}

/// Default frequency range of the count (Hz): 0.5 Hz to 20 kHz.
pub const DEFAULT_RANGE_HZ: (f64, f64) = (0.5, 20_000.0);

/// Stability of a single-point case (low or high spin).
pub fn single_point(
    case: &SinglePointCase,
    refs: &CausalReference,
    f_max_hz: f64,
) -> Result<StabilityReport> {
    require_fixed_wheel(case.model())?;
    let web = Track::new(case.model())?.web_factor();
    argument_principle(DEFAULT_RANGE_HZ.0, f_max_hz, |f| {
        let rail = causal_receptance(case.model(), f, refs, web)?;
        let h = rail.reference_matrix();
        let s = laplace_s(f);
        let law = case.law(f)?;
        Ok((
            det(case.system().system(s, &h, &law)),
            det(case.system().system(s, &h, &LinearisedLaw::zero())),
        ))
    })
}

/// Stability of a two-point case.
pub fn two_point(
    case: &TwoPointCase,
    refs: &CausalReference,
    f_max_hz: f64,
) -> Result<StabilityReport> {
    require_fixed_wheel(case.model())?;
    let web = Track::new(case.model())?.web_factor();
    argument_principle(DEFAULT_RANGE_HZ.0, f_max_hz, |f| {
        let rail = causal_receptance(case.model(), f, refs, web)?;
        let h = rail.reference_matrix();
        let s = laplace_s(f);
        let laws = case.laws(f)?;
        let zero = [LinearisedLaw::zero(); 2];
        Ok((
            det(case.system().system(s, &h, &laws)),
            det(case.system().system(s, &h, &zero)),
        ))
    })
}

/// Stability of a case of any contact model, with the default frequency range's lower end
/// and the upper end `f_max_hz` (Hz).
pub fn of_case(case: &Case, refs: &CausalReference, f_max_hz: f64) -> Result<StabilityReport> {
    match case {
        Case::Single(c) => single_point(c, refs, f_max_hz),
        Case::Two(c) => two_point(c, refs, f_max_hz),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// D(s) = Π (s − z_k) / (s + 1)^n with known zeros: the count must find the RHP ones.
    fn rational(zeros: &[Complex64], f: f64) -> Complex64 {
        let s = laplace_s(f);
        let mut d = Complex64::new(1.0, 0.0);
        for z in zeros {
            // real-coefficient polynomial: include the conjugate
            d *= (s - z) * (s - z.conj()) / ((s + 300.0) * (s + 300.0));
        }
        d
    }

    #[test]
    fn counts_right_half_plane_zeros() {
        let stable = [Complex64::new(-50.0, 2000.0), Complex64::new(-5.0, 9000.0)];
        let unstable = [Complex64::new(-50.0, 2000.0), Complex64::new(20.0, 6000.0)];
        let one = Complex64::new(1.0, 0.0);
        let r = argument_principle(0.5, 1e5, |f| Ok((rational(&stable, f), one))).expect("runs");
        assert_eq!(r.unstable_roots, 0);
        let r = argument_principle(0.5, 1e5, |f| Ok((rational(&unstable, f), one))).expect("runs");
        assert_eq!(r.unstable_roots, 2, "{r:?}");
    }
}
