//! Output helpers shared by the commands.

use crate::CliError;

/// Pretty JSON text, refusing non-finite numbers (never a silent NaN in the output).
pub fn json_string(v: &serde_json::Value) -> Result<String, CliError> {
    check_finite(v, "")?;
    serde_json::to_string_pretty(v).map_err(|e| CliError::Run(format!("JSON: {e}")))
}

fn check_finite(v: &serde_json::Value, path: &str) -> Result<(), CliError> {
    match v {
        serde_json::Value::Null => Err(CliError::Run(format!(
            "internal error: non-finite number in output at `{path}`"
        ))),
        serde_json::Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                check_finite(x, &format!("{path}[{i}]"))?;
            }
            Ok(())
        }
        serde_json::Value::Object(m) => {
            for (k, x) in m {
                check_finite(x, &format!("{path}.{k}"))?;
            }
            Ok(())
        }
        _ => Ok(()),
    }
}
