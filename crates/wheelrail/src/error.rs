//! The error type of the physics core.

/// Errors of the physics core. Variants carry the offending numbers.
#[derive(Debug, thiserror::Error, Clone, PartialEq)]
pub enum Error {
    /// A parameter outside the range a formula accepts (programmer or deck error).
    #[error("parameter `{name}` = {} is outside the allowed range {allowed}", compact(*.value))]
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
    /// The exact rolling-contact solver failed (`exact_law.md` §7): its typed error, which
    /// computation of the case it was, and what to change in the deck.
    #[error("exact contact solver, {context}: {source}{}", advice(source))]
    Contact {
        /// What was being computed, with the case (K, a/b, grid), e.g.
        /// "exact law at K = 51, a/b = 0.1244 on 40 × 40 cells".
        context: String,
        /// The solver's error.
        #[source]
        source: wheelrail_contact::Error,
    },
    /// A linear system was singular (or numerically so).
    #[error("singular system in {what} at {} Hz", compact(*.freq_hz))]
    Singular {
        /// Which system.
        what: &'static str,
        /// Frequency (Hz).
        freq_hz: f64,
    },
}

impl From<wheelrail_contact::Error> for Error {
    fn from(source: wheelrail_contact::Error) -> Self {
        Error::Contact {
            context: "exact contact".into(),
            source,
        }
    }
}

impl Error {
    /// The exact solver's error `source` with the `context` of the computation.
    pub fn contact(context: impl Into<String>, source: wheelrail_contact::Error) -> Self {
        Error::Contact {
            context: context.into(),
            source,
        }
    }
}

/// What to change in the deck for an error of the exact solver (its message says what).
fn advice(e: &wheelrail_contact::Error) -> &'static str {
    use wheelrail_contact::Error as E;
    match e {
        E::GridTooCoarse { .. } => {
            " (raise contact.exact.cells_per_axis, or contact.exact.kalker_cells / \
             harmonic_cells for the Kalker coefficients and factors)"
        }
        E::NotConverged { .. } => {
            " (loosen contact.exact.tolerance, or change the grid: contact.exact.cells_per_axis)"
        }
        E::CellAspect { .. } => {
            " (the patch ratio a/b is outside 1/64 … 64, which an n × n grid of the patch \
             cannot resolve: change contact.conformity or the curvatures)"
        }
        E::InvalidParameter { .. } => " (check the creepages, spin, friction and frequency)",
        _ => "",
    }
}

/// A number as the messages show it: plain in 1e-3 ≤ |v| < 1e6, else in exponent form,
/// shortest round-trip digits either way (so 1e300 is not printed with 301 digits).
pub fn compact(v: f64) -> String {
    let zero = v.classify() == std::num::FpCategory::Zero;
    if zero || !v.is_finite() || (1e-3..1e6).contains(&v.abs()) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_show_extreme_numbers_compactly() {
        let e = Error::InvalidParameter {
            name: "x",
            value: 1.173e300,
            allowed: "finite".into(),
        };
        assert_eq!(
            e.to_string(),
            "parameter `x` = 1.173e300 is outside the allowed range finite"
        );
        let s = Error::Singular {
            what: "loop",
            freq_hz: 1e-300,
        };
        assert_eq!(s.to_string(), "singular system in loop at 1e-300 Hz");
        assert_eq!(compact(27.8), "27.8");
        assert_eq!(compact(f64::NAN), "NaN");
        assert_eq!(compact(0.0), "0");
    }
}
