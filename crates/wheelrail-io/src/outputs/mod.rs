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
pub use explore::{growth_map_json, schema_json};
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
    fn walk(v: &serde_json::Value, path: &str) -> Result<()> {
        match v {
            serde_json::Value::Null => Err(Error::NonFinite {
                at: path.to_string(),
            }),
            serde_json::Value::Array(a) => {
                for (i, x) in a.iter().enumerate() {
                    walk(x, &format!("{path}[{i}]"))?;
                }
                Ok(())
            }
            serde_json::Value::Object(m) => {
                for (k, x) in m {
                    walk(x, &format!("{path}.{k}"))?;
                }
                Ok(())
            }
            _ => Ok(()),
        }
    }
    walk(v, "")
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
