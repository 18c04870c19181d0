//! The outputs that only `wheelrail explore` serves (issue 15): the deck schema the page
//! builds its controls from, and the Fig. 7-type growth map Re W′ over frequency × K
//! (`docs/model/coupling.md` §4, computed by [`wheelrail::study::growth_map`]), and the
//! compact transfer of any answer as binary64 columns ([`f64_columns`]).

use serde_json::json;
use wheelrail::case::ContactModel;
use wheelrail::study::growth_map;
use wheelrail::track::receptance::Track;
use wheelrail::Model;

use crate::deck::{Deck, PRESETS};
use crate::error::{Error, Result};
use crate::spec::{self, Bound, Kind};

fn bound_json(b: Bound) -> serde_json::Value {
    match b {
        Bound::Open => json!(null),
        Bound::Incl(v) => json!({"value": v, "inclusive": true}),
        Bound::Excl(v) => json!({"value": v, "inclusive": false}),
    }
}

/// The deck schema: every key with its unit, meaning, type and range (the words of the
/// deck's own messages), its reference value, and the presets and contact models. A
/// page builds its controls from this, so keys added to the deck appear there too.
pub fn schema_json() -> serde_json::Value {
    let reference = Deck::new().to_json();
    let params: Vec<serde_json::Value> = spec::params()
        .iter()
        .map(|p| {
            let kind = match p.kind {
                Kind::Float { min, max } => {
                    json!({"type": "float", "min": bound_json(min), "max": bound_json(max)})
                }
                Kind::Int { min, max } => json!({"type": "int", "min": min, "max": max}),
                Kind::Choice(c) => json!({"type": "choice", "choices": c}),
                Kind::Bool => json!({"type": "bool"}),
                Kind::Text => json!({"type": "text"}),
            };
            let value = p
                .key
                .split('.')
                .try_fold(&reference, |v, part| v.get(part))
                .cloned()
                .unwrap_or(serde_json::Value::Null);
            json!({
                "key": p.key,
                "unit": p.unit,
                "doc": p.doc,
                "range": p.kind.describe(p.unit),
                "kind": kind,
                "reference": value,
            })
        })
        .collect();
    json!({
        "params": params,
        "presets": PRESETS.iter().map(|(n, d, _)| json!({"name": n, "doc": d})).collect::<Vec<_>>(),
        "models": ContactModel::ALL.iter().map(|m| m.name()).collect::<Vec<_>>(),
    })
}

/// Re W′ (W) of the model `which` over conformities `ks` (–) × frequencies `freqs` (Hz):
/// `re_w_w[j][i]` at `ks[j]`, `freqs[i]`, for the deck's ripple (Δ, ψ) together (Part 2
/// Fig. 7; Re W′ < 0: the ripple grows); for the two-point model W′_A + W′_B with its own
/// law ([`growth_map`]). The rail receptance does not depend on K and is computed once.
pub fn growth_map_json(
    deck: &Deck,
    model: &Model,
    which: ContactModel,
    freqs: &[f64],
    ks: &[f64],
) -> Result<serde_json::Value> {
    let track = Track::new(model)?;
    let rail = track.sweep(freqs)?;
    let z = growth_map(model, which, ks, &rail)?;
    Ok(json!({
        "model": which.name(),
        "deck": deck.to_json(),
        "frequency_hz": freqs,
        "conformity": ks,
        "re_w_w": z,
        "units": {"frequency_hz": "Hz", "conformity": "-", "re_w_w": "W"},
    }))
}

/// The explore API's compact transfer (`"encoding": "f64"`, issue 15 §3): an answer as a
/// small JSON header and its arrays of floats as little-endian IEEE 754 binary64 columns —
/// the very f64 values its JSON text parses to (the text holds each number's shortest
/// round-trip form), without printing and parsing them.
///
/// Layout: bytes 0–3, the header's length H (u32, little-endian); bytes 4..4+H, the header:
/// the answer's JSON with every array of floats replaced by `{"$f64": OFFSET, "shape":
/// [N1, N2, …]}`; zero bytes up to the next multiple of 8; then the values, OFFSET counted
/// in values from there, each array row-major. An array is replaced when it is non-empty
/// and all its elements are floats (JSON numbers held as f64: integers stay in the header),
/// or all are such arrays of one shape. Non-finite numbers are refused as by
/// [`check_finite`](super::check_finite).
///
/// Errors: [`Error::NonFinite`] for a non-finite number (or a header that cannot be
/// written).
pub fn f64_columns(v: &serde_json::Value) -> Result<Vec<u8>> {
    super::check_finite(v)?;
    let mut data = Vec::new();
    let head = columnar(v, &mut data);
    let text = serde_json::to_string(&head).map_err(|e| Error::NonFinite {
        at: format!("(serialisation: {e})"),
    })?;
    let h = u32::try_from(text.len()).map_err(|_| Error::NonFinite {
        at: "(header longer than 4 GiB)".into(),
    })?;
    let start = (4 + text.len()).div_ceil(8) * 8;
    let mut out = Vec::with_capacity(start + 8 * data.len());
    out.extend_from_slice(&h.to_le_bytes());
    out.extend_from_slice(text.as_bytes());
    out.resize(start, 0);
    for x in &data {
        out.extend_from_slice(&x.to_le_bytes());
    }
    Ok(out)
}

/// The shape of a float (`[]`) or of a rectangular array of floats (`[N1, N2, …]`);
/// `None` for anything else.
fn float_shape(v: &serde_json::Value) -> Option<Vec<usize>> {
    match v {
        serde_json::Value::Number(n) if n.is_f64() => Some(Vec::new()),
        serde_json::Value::Array(a) => {
            let first = float_shape(a.first()?)?;
            for x in &a[1..] {
                if float_shape(x)? != first {
                    return None;
                }
            }
            let mut s = vec![a.len()];
            s.extend(first);
            Some(s)
        }
        _ => None,
    }
}

/// Append the floats of `v` (a float or an array of them) to `data`, row-major.
fn flatten(v: &serde_json::Value, data: &mut Vec<f64>) {
    match v {
        serde_json::Value::Number(n) => data.extend(n.as_f64()),
        serde_json::Value::Array(a) => a.iter().for_each(|x| flatten(x, data)),
        _ => {}
    }
}

/// `v` with its arrays of floats moved to `data` and replaced by their references.
fn columnar(v: &serde_json::Value, data: &mut Vec<f64>) -> serde_json::Value {
    match v {
        serde_json::Value::Array(a) => match float_shape(v) {
            Some(shape) => {
                let offset = data.len();
                flatten(v, data);
                json!({"$f64": offset, "shape": shape})
            }
            None => serde_json::Value::Array(a.iter().map(|x| columnar(x, data)).collect()),
        },
        serde_json::Value::Object(m) => serde_json::Value::Object(
            m.iter()
                .map(|(k, x)| (k.clone(), columnar(x, data)))
                .collect(),
        ),
        other => other.clone(),
    }
}

#[cfg(test)]
mod columns_tests {
    use super::*;

    /// A decoder written from the layout of [`f64_columns`]' documentation.
    fn decode(b: &[u8]) -> serde_json::Value {
        let h = u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as usize;
        let head: serde_json::Value = serde_json::from_slice(&b[4..4 + h]).expect("header");
        let start = (4 + h).div_ceil(8) * 8;
        assert!(b[4 + h..start].iter().all(|&z| z == 0), "zero padding");
        let vals: Vec<f64> = b[start..]
            .chunks_exact(8)
            .map(|c| f64::from_le_bytes(c.try_into().expect("8 bytes")))
            .collect();
        fn build(v: &serde_json::Value, vals: &[f64]) -> serde_json::Value {
            match v {
                serde_json::Value::Object(m) if m.contains_key("$f64") => {
                    let o = m["$f64"].as_u64().expect("offset") as usize;
                    let shape: Vec<usize> = m["shape"]
                        .as_array()
                        .expect("shape")
                        .iter()
                        .map(|n| n.as_u64().expect("dim") as usize)
                        .collect();
                    fn nest(shape: &[usize], vals: &[f64]) -> serde_json::Value {
                        match shape {
                            [] => json!(vals[0]),
                            [n, rest @ ..] => {
                                let w: usize = rest.iter().product();
                                (0..*n).map(|i| nest(rest, &vals[i * w..])).collect()
                            }
                        }
                    }
                    nest(&shape, &vals[o..])
                }
                serde_json::Value::Object(m) => serde_json::Value::Object(
                    m.iter().map(|(k, x)| (k.clone(), build(x, vals))).collect(),
                ),
                serde_json::Value::Array(a) => a.iter().map(|x| build(x, vals)).collect(),
                other => other.clone(),
            }
        }
        build(&head, &vals)
    }

    /// Decoded, the columns are the JSON value itself (numbers bit for bit); integers,
    /// strings, ragged and mixed arrays stay in the header; non-finite numbers are refused.
    #[test]
    fn columns_decode_to_the_same_value() {
        let v = json!({
            "f": [20.0, 0.1 + 0.2, 1e-300, -3.5e12],
            "z": {"p": [[1.0, -0.0], [2.5, 1.0 / 3.0]]},
            "ints": [1, 2, 3], "mixed": [1.0, 2], "ragged": [[1.0], [1.0, 2.0]],
            "s": ["grows", "decays"], "x": 7.25, "empty": [], "nested": [[[1.0, 2.0]], [[3.0, 4.0]]],
        });
        let b = f64_columns(&v).expect("encode");
        let h = u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as usize;
        let head: serde_json::Value = serde_json::from_slice(&b[4..4 + h]).expect("header");
        assert_eq!(head["f"], json!({"$f64": 0, "shape": [4]}));
        assert_eq!(head["z"]["p"]["shape"], json!([2, 2]));
        assert_eq!(head["ints"], json!([1, 2, 3]));
        assert_eq!(head["ragged"][1]["shape"], json!([2]));
        assert_eq!(head["nested"]["shape"], json!([2, 1, 2]));
        let back = decode(&b);
        assert_eq!(back, v);
        let bits = |x: &serde_json::Value| x.as_f64().map(f64::to_bits);
        assert_eq!(bits(&back["z"]["p"][0][1]), Some((-0.0f64).to_bits()));
        assert_eq!(b.len() % 8, 0);
        assert!(f64_columns(&json!({"a": [1.0, f64::NAN]})).is_err());
    }
}
