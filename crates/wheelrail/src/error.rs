//! The error type of the physics core.

/// Errors of the physics core. Variants carry the offending numbers.
#[derive(Debug, thiserror::Error, Clone, PartialEq)]
pub enum Error {
    /// A parameter outside the range a formula accepts (programmer or deck error).
    #[error("parameter `{name}` = {value} is outside the allowed range {allowed}")]
    InvalidParameter {
        /// Name of the parameter, as in the deck where there is one.
        name: &'static str,
        /// Its value.
        value: f64,
        /// The allowed range, in words.
        allowed: String,
    },
    /// An iterative method did not converge.
    #[error("{what} did not converge: {detail}")]
    NoConvergence {
        /// What was being solved.
        what: &'static str,
        /// Diagnostic detail (residual, iterations, inputs).
        detail: String,
    },
    /// A linear system was singular (or numerically so).
    #[error("singular system in {what} at {freq_hz} Hz")]
    Singular {
        /// Which system.
        what: &'static str,
        /// Frequency (Hz).
        freq_hz: f64,
    },
}

/// Result with the core [`Error`].
pub type Result<T> = std::result::Result<T, Error>;

/// `v` if it is finite and > 0, else [`Error::InvalidParameter`] naming `name`.
pub fn require_positive(name: &'static str, v: f64) -> Result<f64> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(Error::InvalidParameter {
            name,
            value: v,
            allowed: "finite and > 0".to_string(),
        })
    }
}

/// `v` if it is finite, else [`Error::InvalidParameter`] naming `name`.
pub fn require_finite(name: &'static str, v: f64) -> Result<f64> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(Error::InvalidParameter {
            name,
            value: v,
            allowed: "finite".to_string(),
        })
    }
}
