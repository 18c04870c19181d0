//! `wheelrail response --positions START:STOP:N`: the forced response at each position of
//! the wheel in a bay of the discrete supports, and the bay average of Re W′
//! (`docs/model/discrete_support.md` §10: quasi-static passage — at each instant the response
//! is the stationary one at the wheel's current position; the parametric excitation at the
//! sleeper-passing frequency belongs to the time domain).

use serde_json::json;
use wheelrail::case::{Case, ContactModel};
use wheelrail::params::SupportLayout;
use wheelrail::track::layout::RailTrack;
use wheelrail::wear::Verdict;
use wheelrail::{Complex64, Model};

use super::quantity;
use super::response::{layout_json, Series};
use crate::error::{Error, Result};
use crate::Deck;

/// The assumption behind positions and bay averages, as written into the outputs.
pub const QUASI_STATIC: &str = "quasi-static passage: at each instant the response is the stationary one with the wheel at its current position in the bay (x0 = V t mod L sweeps the bay uniformly); the parametric excitation at the sleeper-passing frequency V/L and its sidebands are not included (docs/model/discrete_support.md 10)";

/// The responses of a deck at positions in a bay.
pub struct PositionSet {
    /// The contact model.
    pub which: ContactModel,
    /// Frequencies (Hz).
    pub freqs: Vec<f64>,
    /// Positions of the wheel in the bay, from a support (m).
    pub positions_m: Vec<f64>,
    /// The combined response (Δ and ψ together) at each position.
    pub responses: Vec<Series>,
    /// ⟨Re W′⟩ over the positions at each frequency (W): [`bay_average`].
    pub bay_average_re_w_w: Vec<f64>,
    /// Whether the wheel is rigid or modal (its motion is then among the series).
    pub wheel: bool,
}

/// The bay average (`docs/model/discrete_support.md` §10): the one rule, in the core crate.
pub use wheelrail::track::layout::bay_average;

/// Positions from `START:STOP:N` (evenly spaced, both ends included, m) or a list
/// `x1,x2,...` (m, increasing), each within the bay [0, `spacing_m`]. The error names
/// `--positions`, the value and the allowed range.
pub fn parse_positions(spec: &str, spacing_m: f64) -> std::result::Result<Vec<f64>, String> {
    let bad = |why: String| {
        format!(
            "--positions {}: {why}; expected START:STOP:N (m, both ends included, N ≥ 1) or x1,x2,... within the bay 0 to support.spacing_m = {spacing_m} m, e.g. --positions 0:{spacing_m}:13",
            crate::deck::clip(spec)
        )
    };
    let xs: Vec<f64> = if spec.contains(':') {
        let parts: Vec<&str> = spec.split(':').collect();
        if parts.len() != 3 {
            return Err(bad("need three fields".into()));
        }
        let num = |t: &str, what: &str| -> std::result::Result<f64, String> {
            t.trim()
                .parse::<f64>()
                .map_err(|_| bad(format!("{what} is not a number")))
        };
        let (a, b) = (num(parts[0], "START")?, num(parts[1], "STOP")?);
        let n: usize = parts[2]
            .trim()
            .parse()
            .map_err(|_| bad("N is not a whole number".into()))?;
        if !(1..=100_000).contains(&n) {
            return Err(bad("N must be from 1 to 100000".into()));
        }
        if n > 1 && b.partial_cmp(&a) != Some(std::cmp::Ordering::Greater) {
            return Err(bad("need START < STOP".into()));
        }
        (0..n)
            .map(|i| {
                if i + 1 == n && n > 1 {
                    b
                } else {
                    a + (b - a) * i as f64 / (n.max(2) - 1) as f64
                }
            })
            .collect()
    } else {
        spec.split(',')
            .map(|t| {
                t.trim()
                    .parse::<f64>()
                    .map_err(|_| bad(format!("`{}` is not a number", crate::deck::clip(t.trim()))))
            })
            .collect::<std::result::Result<_, _>>()?
    };
    for w in xs.windows(2) {
        if w[1].partial_cmp(&w[0]) != Some(std::cmp::Ordering::Greater) {
            return Err(bad("positions must increase".into()));
        }
    }
    for &x in &xs {
        if !(x.is_finite() && (0.0..=spacing_m).contains(&x)) {
            return Err(bad(format!("position {x} m is outside the bay")));
        }
    }
    Ok(xs)
}

/// The response of `model` (discrete layout) with contact model `which` at each of
/// `positions_m` in the bay on `freqs` (Hz); each frequency's Floquet solution serves every
/// position (`docs/model/discrete_support.md` §9.1).
///
/// Errors: [`Error::Usage`] if the deck's layout is not discrete; the computation's errors.
pub fn compute_positions(
    model: &Model,
    which: ContactModel,
    freqs: &[f64],
    positions_m: &[f64],
) -> Result<PositionSet> {
    if model.layout.support != SupportLayout::Discrete {
        return Err(Error::Usage(
            "--positions needs the discrete layout: --set support.layout=discrete (the position of the wheel in a bay; docs/model/discrete_support.md 10)".into(),
        ));
    }
    let rail = RailTrack::new(model)?;
    let case = Case::new(model, which)?;
    let wheel = !model.wheel_model.is_fixed();
    let recs = rail.sweep_positions(freqs, positions_m)?;
    let mut responses = Vec::with_capacity(positions_m.len());
    for at in &recs {
        let mut s = Series::new();
        for r in at {
            let [d, p] = case.solve_deck(r)?;
            let dv = quantity::values_with_wheel(&d, wheel);
            let pv = quantity::values_with_wheel(&p, wheel);
            for ((k, a), (_, b)) in dv.into_iter().zip(pv) {
                s.entry(k).or_default().push(a + b);
            }
        }
        responses.push(s);
    }
    let bay_average_re_w_w = (0..freqs.len())
        .map(|n| {
            let re: Vec<f64> = responses.iter().map(|s| s["w_w"][n].re).collect();
            bay_average(positions_m, &re)
        })
        .collect::<wheelrail::Result<Vec<f64>>>()?;
    Ok(PositionSet {
        which,
        freqs: freqs.to_vec(),
        positions_m: positions_m.to_vec(),
        responses,
        bay_average_re_w_w,
        wheel,
    })
}

fn verdicts(w: &[Complex64]) -> Vec<&'static str> {
    w.iter().map(|z| Verdict::of(*z).name()).collect()
}

/// The Frederick–Valdivia verdict of a bay-averaged Re W′ (W): `grows` below 0, `decays`
/// above (`coupling.md` §4; the phase test needs the complex W′ and is not applied).
pub fn bay_verdict(re_w_w: f64) -> &'static str {
    if re_w_w < 0.0 {
        "grows"
    } else {
        "decays"
    }
}

/// `wheelrail response --positions … --json`.
pub fn positions_json(deck: &Deck, model: &Model, set: &PositionSet) -> serde_json::Value {
    let units: serde_json::Map<String, serde_json::Value> =
        quantity::units_with_wheel(set.which, set.wheel)
            .into_iter()
            .map(|(n, u)| (n.to_string(), json!(u)))
            .collect();
    let at: Vec<serde_json::Value> = set
        .positions_m
        .iter()
        .zip(&set.responses)
        .map(|(x, s)| {
            json!({
                "position_m": x,
                "response": serde_json::Value::Object(
                    s.iter().map(|(k, v)| (k.to_string(), super::clist(v))).collect()
                ),
                "verdict": verdicts(&s["w_w"]),
            })
        })
        .collect();
    json!({
        "model": set.which.name(),
        "deck": deck.to_json(),
        "layout": layout_json(model),
        "frequency_hz": set.freqs,
        "positions_m": set.positions_m,
        "assumption": QUASI_STATIC,
        "input": {"displacement_m": model.ripple.displacement_m, "rotation_rad": model.ripple.rotation_rad,
                  "phase_reference": "the combined response to Delta and psi together (in phase)"},
        "at": at,
        "bay_average": {
            "re_w_w": set.bay_average_re_w_w,
            "verdict": set.bay_average_re_w_w.iter().map(|w| bay_verdict(*w)).collect::<Vec<_>>(),
            "rule": "trapezoid over the positions divided by their range (the periodic trapezoid rule for 0:L:N)",
        },
        "units": units,
    })
}

/// The tidy CSV of `response --positions --csv`: (position_m, frequency_hz, quantity, re,
/// im, magnitude, phase_deg) for the combined response at each position, then the bay
/// average of Re W′ as the quantity `bay_average_re_w_w` with position `bay`.
pub fn positions_csv(set: &PositionSet) -> String {
    let mut out = String::from("position_m,frequency_hz,quantity,re,im,magnitude,phase_deg\n");
    for (x, s) in set.positions_m.iter().zip(&set.responses) {
        for (q, v) in s {
            for (f, z) in set.freqs.iter().zip(v.iter()) {
                out.push_str(&format!(
                    "{x:e},{f:e},{q},{:e},{:e},{:e},{:.6}\n",
                    z.re,
                    z.im,
                    z.norm(),
                    z.arg().to_degrees()
                ));
            }
        }
    }
    for (f, w) in set.freqs.iter().zip(&set.bay_average_re_w_w) {
        out.push_str(&format!(
            "bay,{f:e},bay_average_re_w_w,{w:e},0,{:e},0\n",
            w.abs()
        ));
    }
    out
}
