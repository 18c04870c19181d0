//! The computations behind the commands, as library functions returning structured results
//! and the commands' JSON: one place per output, shared by the command line, sweeps and the
//! Python bindings. Response quantities come from the table in [`quantity`].

pub mod contact;
pub mod corrugate;
pub mod creep;
pub mod explore;
pub mod positions;
pub mod quantity;
pub mod receptance;
pub mod response;
pub mod rolling_contact;
pub mod simulate;
pub mod stability;
pub mod stream;
pub mod wear;

pub use contact::ContactSummary;
pub use creep::{creep_json, law_json};
pub use explore::{f64_columns, growth_map_json, schema_json};
pub use positions::{compute_positions, positions_csv, positions_json, PositionSet};
pub use receptance::receptance_json;
pub use response::{
    compute, layout_json, response_json, response_json_only, sweep_rows, ResponseSet, Series,
    RESPONSE_KEYS,
};
pub use stability::{analyse, stability_json, stability_rows, sweep_cases, StabilityRow};
pub use wear::{wear_modes, wear_modes_json, WearMatrix};

use serde_json::json;
use wheelrail::Complex64;

use crate::error::{Error, Result};

/// A complex number as a JSON `[re, im]` pair.
pub fn cpair(z: Complex64) -> serde_json::Value {
    json!([z.re, z.im])
}

/// A list of complex numbers as `[[re, im], ...]`.
pub fn clist(zs: &[Complex64]) -> serde_json::Value {
    serde_json::Value::Array(zs.iter().map(|z| cpair(*z)).collect())
}

/// Refuse a JSON value holding a non-finite number (serde_json writes those as `null`):
/// never a silent NaN in an output. The error names the JSON path, e.g. `.response.w_w[3]`.
pub fn check_finite(v: &serde_json::Value) -> Result<()> {
    /// One step of a JSON path, innermost first in the list `null_at` returns.
    enum Step<'a> {
        Index(usize),
        Key(&'a str),
    }
    /// The path of the first `null` (innermost step first), or `None`: no string is
    /// built while the walk finds nothing (this check runs over every number of an output).
    fn null_at(v: &serde_json::Value) -> Option<Vec<Step<'_>>> {
        match v {
            serde_json::Value::Null => Some(Vec::new()),
            serde_json::Value::Array(a) => a.iter().enumerate().find_map(|(i, x)| {
                null_at(x).map(|mut p| {
                    p.push(Step::Index(i));
                    p
                })
            }),
            serde_json::Value::Object(m) => m.iter().find_map(|(k, x)| {
                null_at(x).map(|mut p| {
                    p.push(Step::Key(k));
                    p
                })
            }),
            _ => None,
        }
    }
    match null_at(v) {
        None => Ok(()),
        Some(steps) => Err(Error::NonFinite {
            at: steps
                .iter()
                .rev()
                .map(|s| match s {
                    Step::Index(i) => format!("[{i}]"),
                    Step::Key(k) => format!(".{k}"),
                })
                .collect(),
        }),
    }
}

/// Compact JSON text of an output (no whitespace; the same keys and numbers as
/// [`json_string`]), refusing non-finite numbers ([`check_finite`]). For the explore API,
/// where the pretty form's indentation is most of the bytes.
pub fn json_compact(v: &serde_json::Value) -> Result<String> {
    check_finite(v)?;
    serde_json::to_string(v).map_err(|e| Error::NonFinite {
        at: format!("(serialisation: {e})"),
    })
}

/// Pretty JSON text of an output, refusing non-finite numbers ([`check_finite`]).
pub fn json_string(v: &serde_json::Value) -> Result<String> {
    check_finite(v)?;
    serde_json::to_string_pretty(v).map_err(|e| Error::NonFinite {
        at: format!("(serialisation: {e})"),
    })
}

#[cfg(test)]
mod finite_tests {
    use super::*;

    /// A NaN is refused with the JSON path of the first one; finite outputs pass.
    #[test]
    fn check_finite_names_the_path_of_the_first_nan() {
        let v = json!({"a": [1.0, {"b": [2.0, f64::NAN, f64::INFINITY]}], "c": 3.0});
        match check_finite(&v) {
            Err(Error::NonFinite { at }) => assert_eq!(at, ".a[1].b[1]"),
            other => panic!("expected NonFinite, got {other:?}"),
        }
        assert!(check_finite(&json!({"a": [1.0, [2.0]], "s": "x", "n": null})).is_err());
        assert!(check_finite(&json!({"a": [1.0, [2.0]], "s": "x", "t": true})).is_ok());
        assert!(json_compact(&json!([1.5, {"k": "v"}])).is_ok_and(|t| t == r#"[1.5,{"k":"v"}]"#));
    }
}
