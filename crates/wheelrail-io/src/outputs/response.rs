//! `wheelrail response`: the forced response to the deck's ripple, computed once and
//! written as JSON, CSV or sweep rows from the same result.

use std::collections::BTreeMap;

use serde_json::json;
use wheelrail::case::{Case, ContactModel, Response};
use wheelrail::track::layout::RailTrack;
use wheelrail::wear::Verdict;
use wheelrail::{Complex64, Model, Result};

use super::clist;
use super::quantity;
use crate::Deck;

/// Named complex series for one input (quantity name → values over frequency).
pub type Series = BTreeMap<&'static str, Vec<Complex64>>;

/// The response of a model over a grid: the Δ-only and ψ-only responses and their sum.
pub struct ResponseSet {
    /// The contact model.
    pub which: ContactModel,
    /// Frequencies (Hz).
    pub freqs: Vec<f64>,
    /// Response to (Δ, 0).
    pub displacement: Series,
    /// Response to (0, ψ).
    pub rotation: Series,
    /// Steady state (JSON object).
    pub steady: serde_json::Value,
    /// Whether the wheel is rigid or modal (then the wheel's motion is among the series).
    pub wheel: bool,
}

impl ResponseSet {
    /// The superposed response to (Δ, ψ).
    pub fn combined(&self) -> Series {
        self.displacement
            .iter()
            .map(|(k, v)| {
                let r = &self.rotation[k];
                (*k, v.iter().zip(r.iter()).map(|(a, b)| a + b).collect())
            })
            .collect()
    }

    /// The tidy CSV of `response --csv` (frequency, input, quantity, re, im, magnitude,
    /// phase), for the combined, Δ-only and ψ-only responses: [`CSV_HEADER`] and
    /// [`ResponseSet::write_csv_rows`].
    pub fn to_csv(&self) -> String {
        let mut out = CSV_HEADER.as_bytes().to_vec();
        // writing into a Vec cannot fail
        let _ = self.write_csv_rows(&mut out);
        String::from_utf8_lossy(&out).into_owned()
    }

    /// The data lines of [`ResponseSet::to_csv`] (no header), written to `w` one line at a
    /// time: by input (combined, displacement, rotation), then quantity, then frequency.
    pub fn write_csv_rows<W: std::io::Write>(&self, w: &mut W) -> std::io::Result<()> {
        let comb = self.combined();
        for (name, s) in [
            ("combined", &comb),
            ("displacement", &self.displacement),
            ("rotation", &self.rotation),
        ] {
            for (q, v) in s {
                for (f, z) in self.freqs.iter().zip(v.iter()) {
                    writeln!(
                        w,
                        "{f:e},{name},{q},{:e},{:e},{:e},{:.6}",
                        z.re,
                        z.im,
                        z.norm(),
                        z.arg().to_degrees()
                    )?;
                }
            }
        }
        Ok(())
    }
}

/// The header line of `response --csv`, with its newline.
pub const CSV_HEADER: &str = "frequency_hz,input,quantity,re,im,magnitude,phase_deg\n";

/// Quantity columns in the order of [`quantity::values_with_wheel`], filled frequency by
/// frequency and turned into a [`Series`] at the end (one map insertion per quantity, not
/// one map search per value).
#[derive(Default)]
struct Columns(Vec<(&'static str, Vec<Complex64>)>);

impl Columns {
    fn push_all(&mut self, r: &Response, wheel: bool) {
        for (i, (k, v)) in quantity::values_with_wheel(r, wheel)
            .into_iter()
            .enumerate()
        {
            match self.0.get_mut(i) {
                Some((name, col)) if *name == k => col.push(v),
                // every frequency lists the same quantities in the same order; should one
                // not, its values still land in their own column
                _ => match self.0.iter_mut().find(|(name, _)| *name == k) {
                    Some((_, col)) => col.push(v),
                    None => self.0.push((k, vec![v])),
                },
            }
        }
    }

    fn into_series(self) -> Series {
        self.0.into_iter().collect()
    }
}

/// The steady state of a case as the `steady` object of `response --json`.
fn steady_json(case: &Case) -> serde_json::Value {
    match case {
        Case::Two(case) => {
            let pts = &case.contact().points;
            let point = |i: usize| {
                let p = &pts[i];
                json!({"y_m": p.y_m, "xi_x0": p.law.creepages.longitudinal,
                       "qx0_n": p.law.steady.qx0_n, "qy0_n": p.law.steady.qy0_n, "w0_w": p.law.steady.w0_w,
                       "hertz_stiffness_n_per_m": p.law.hertz.stiffness_n_per_m})
            };
            let rp = &case.model().ripple;
            let both = case.point_inputs(
                Complex64::new(rp.displacement_m, 0.0),
                Complex64::new(rp.rotation_rad, 0.0),
            );
            json!({
                "a": point(0),
                "b": point(1),
                "w0_w": pts[0].law.steady.w0_w + pts[1].law.steady.w0_w,
                "delta_a_m": both[0].re,
                "delta_b_m": both[1].re,
            })
        }
        Case::Single(case) => {
            let st = case.steady();
            json!({
                "qx0_n": st.qx0_n,
                "qy0_n": st.qy0_n,
                "mz0_nm": st.mz0_nm,
                "w0_w": st.w0_w,
                "a_m": case.hertz().a_m,
                "b_m": case.hertz().b_m,
                "hertz_stiffness_n_per_m": case.hertz().stiffness_n_per_m,
                "spin_per_m": case.geometry().spin_per_m,
            })
        }
    }
}

/// The forced response of `model` with contact model `which` on `freqs` (Hz), with the rail
/// of the deck's layout ([`RailTrack`]: the continuous track — today's —, discrete supports
/// at `support.position_m`, or the moving load) and the deck's wheel.
pub fn compute(model: &Model, which: ContactModel, freqs: &[f64]) -> Result<ResponseSet> {
    let rail = RailTrack::new(model)?;
    let case = Case::new(model, which)?;
    let wheel = !model.wheel_model.is_fixed();
    let mut d = Columns::default();
    let mut r = Columns::default();
    for [rd, rr] in case.sweep_rail(&rail, freqs)? {
        d.push_all(&rd, wheel);
        r.push_all(&rr, wheel);
    }
    Ok(ResponseSet {
        which,
        freqs: freqs.to_vec(),
        displacement: d.into_series(),
        rotation: r.into_series(),
        steady: steady_json(&case),
        wheel,
    })
}

/// The deck's layout and wheel, as the `layout` object of the outputs
/// (`docs/model/discrete_support.md` §1, `wheel.md`).
pub fn layout_json(model: &Model) -> serde_json::Value {
    let lay = &model.layout;
    json!({
        "support": match lay.support {
            wheelrail::params::SupportLayout::Continuous => "continuous",
            wheelrail::params::SupportLayout::Discrete => "discrete",
        },
        "spacing_m": lay.spacing_m,
        "position_m": lay.position_m,
        "moving_load": lay.moving_load,
        "wheel_model": model.wheel_model.name(),
    })
}

/// The rows of one sweep case: every combined-response quantity of `model` with contact
/// model `which` on `freqs`, in a deterministic order (quantity name, then frequency),
/// optionally restricted to `quantities`. This is the pure `solve_case` of a sweep.
pub fn sweep_rows(
    case_index: usize,
    model: &Model,
    which: ContactModel,
    freqs: &[f64],
    quantities: &[String],
) -> Result<Vec<crate::sweep::Row>> {
    let set = compute(model, which, freqs)?;
    let comb = set.combined();
    let mut rows = Vec::new();
    for (q, v) in &comb {
        if !quantities.is_empty() && !quantities.iter().any(|x| x == q) {
            continue;
        }
        for (f, z) in freqs.iter().zip(v.iter()) {
            rows.push(crate::sweep::Row::new(case_index, *f, *q, z.re, z.im));
        }
    }
    Ok(rows)
}

fn series_json(s: &Series) -> serde_json::Value {
    serde_json::Value::Object(s.iter().map(|(k, v)| (k.to_string(), clist(v))).collect())
}

fn verdicts(w: &[Complex64]) -> Vec<&'static str> {
    w.iter().map(|z| Verdict::of(*z).name()).collect()
}

/// The top-level keys of [`response_json`], in their order.
pub const RESPONSE_KEYS: [&str; 13] = [
    "model",
    "deck",
    "steady",
    "frequency_hz",
    "input",
    "response",
    "response_displacement",
    "response_rotation",
    "units",
    "verdict",
    "verdict_displacement",
    "verdict_rotation",
    "layout",
];

/// `wheelrail response --json` of a computed set: the resolved deck, the steady state, and
/// the responses to Δ alone, ψ alone and both (their sum), with the Frederick–Valdivia
/// verdicts and the unit of every quantity (from [`quantity`]).
pub fn response_json(deck: &Deck, model: &Model, set: &ResponseSet) -> serde_json::Value {
    response_json_only(deck, model, set, |_| true)
}

/// [`response_json`] restricted to the top-level keys for which `keep` is true (the others
/// are not built at all: the explore page asks for the combined series only). The kept
/// keys carry exactly the values of [`response_json`], in its order.
pub fn response_json_only(
    deck: &Deck,
    model: &Model,
    set: &ResponseSet,
    keep: impl Fn(&str) -> bool,
) -> serde_json::Value {
    let w = |s: &Series| json!(verdicts(s.get("w_w").map_or(&[][..], |v| &v[..])));
    let needs_combined = keep("response") || keep("verdict");
    let comb = if needs_combined {
        set.combined()
    } else {
        Series::new()
    };
    let mut map = serde_json::Map::new();
    for key in RESPONSE_KEYS {
        if !keep(key) {
            continue;
        }
        let v = match key {
            "model" => json!(set.which.name()),
            "deck" => deck.to_json(),
            "steady" => json!(set.steady),
            "frequency_hz" => json!(set.freqs),
            "input" => {
                json!({"displacement_m": model.ripple.displacement_m, "rotation_rad": model.ripple.rotation_rad,
                  "phase_reference": "amplitudes are complex relative to the input: the displacement response to Delta, the rotation response to psi; Delta and psi are in phase, so the combined response is their sum"})
            }
            "response" => series_json(&comb),
            "response_displacement" => series_json(&set.displacement),
            "response_rotation" => series_json(&set.rotation),
            "units" => serde_json::Value::Object(
                quantity::units_with_wheel(set.which, set.wheel)
                    .into_iter()
                    .map(|(n, u)| (n.to_string(), json!(u)))
                    .collect(),
            ),
            "verdict" => w(&comb),
            "verdict_displacement" => w(&set.displacement),
            "verdict_rotation" => w(&set.rotation),
            "layout" => layout_json(model),
            _ => continue, // every key of RESPONSE_KEYS is matched above
        };
        map.insert(key.to_string(), v);
    }
    serde_json::Value::Object(map)
}
