//! The error type of the time-domain crate. Variants carry the offending numbers.

/// Errors of the time-domain simulation.
#[derive(Debug, thiserror::Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// An error of the frequency-domain core (geometry, Hertz, laws, track).
    #[error(transparent)]
    Core(#[from] wheelrail::Error),
    /// A parameter outside its allowed range.
    #[error("parameter `{name}` = {value} is outside the allowed range {allowed}")]
    InvalidParameter {
        /// Name of the parameter (deck key where there is one).
        name: &'static str,
        /// Its value.
        value: f64,
        /// The allowed range, in words.
        allowed: String,
    },
    /// The time step is too large for the stated accuracy (time_domain.md §4.2).
    #[error("time step `step_s` = {step_s:e} s is too large: at most {limit_s:e} s (1/(20 f_max), f_max = {f_max_hz} Hz)")]
    StepTooLarge {
        /// The step asked for (s).
        step_s: f64,
        /// The largest allowed step (s).
        limit_s: f64,
        /// The highest frequency to be resolved (Hz).
        f_max_hz: f64,
    },
    /// A roughness wavelength shorter than the contact allows (time_domain.md §5).
    #[error("wavelength `wavelength_m` = {wavelength_m:e} m is shorter than the contact allows: at least 2πa = {limit_m:e} m")]
    WavelengthTooShort {
        /// The wavelength (m).
        wavelength_m: f64,
        /// The shortest allowed wavelength 2πa (m).
        limit_m: f64,
    },
    /// A roughness profile that is not usable.
    #[error("roughness profile: {what} at sample {index} (x = {x_m} m); allowed: strictly increasing x, finite values, at least 2 samples")]
    BadProfile {
        /// What is wrong.
        what: &'static str,
        /// Sample index (0-based).
        index: usize,
        /// Its x (m).
        x_m: f64,
    },
    /// A roughness input file that breaks a rule of time_domain.md §5.1 (line and column
    /// 1-based; 0 when the file cannot be read at all).
    #[error("{}:{line}:{column}: {rule}", path.display())]
    BadRoughnessFile {
        /// The file.
        path: std::path::PathBuf,
        /// 1-based line.
        line: usize,
        /// 1-based column (characters).
        column: usize,
        /// The rule broken, with the offending value.
        rule: String,
    },
    /// An unknown name (law, option).
    #[error("unknown {what} `{name}`; allowed: {allowed}")]
    UnknownName {
        /// What kind of name.
        what: &'static str,
        /// The name given.
        name: String,
        /// The allowed names.
        allowed: &'static str,
    },
    /// The rational fit of the rail receptance is not accurate enough.
    #[error("rail receptance fit of {entry}: max relative error {error:e} over the band exceeds {tolerance:e} (a causal fit of hysteretic loss factors is ≈ 10 % off at best, time_domain.md §2.3: `--set support.damping=causal` is realised exactly)")]
    FitInaccurate {
        /// Which receptance entry.
        entry: &'static str,
        /// Its maximum relative error.
        error: f64,
        /// The tolerance.
        tolerance: f64,
    },
    /// The fitted rail is not passive (time_domain.md §2.4).
    #[error("fitted rail receptance is not passive: min eigenvalue of −Im H = {margin:e} (relative) at {freq_hz} Hz")]
    NotPassive {
        /// Relative margin (negative).
        margin: f64,
        /// Frequency (Hz).
        freq_hz: f64,
    },
    /// The contact equations of a step did not converge.
    #[error("contact equations did not converge at t = {time_s} s after {iterations} iterations (residual {residual_n:e} N)")]
    NoConvergence {
        /// Time of the step (s).
        time_s: f64,
        /// Iterations done.
        iterations: usize,
        /// Residual (N).
        residual_n: f64,
    },
    /// The wear update would change the roughness too much in one grouped step.
    #[error("wear step too large: M × wear changes Δ by {ratio} of its rms (allowed ≤ {limit}); lower `update_every`")]
    WearStepTooLarge {
        /// Relative change.
        ratio: f64,
        /// Limit.
        limit: f64,
    },
    /// The run was stopped by the progress callback.
    #[error("interrupted by the caller at {done} of {total}")]
    Interrupted {
        /// Work units done.
        done: usize,
        /// Work units asked for.
        total: usize,
    },
}

/// Result with this crate's [`Error`].
pub type Result<T> = std::result::Result<T, Error>;

/// `v` if finite and > 0, else [`Error::InvalidParameter`].
pub fn positive(name: &'static str, v: f64) -> Result<f64> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(Error::InvalidParameter {
            name,
            value: v,
            allowed: "finite and > 0".into(),
        })
    }
}

/// `v` if finite, else [`Error::InvalidParameter`].
pub fn finite(name: &'static str, v: f64) -> Result<f64> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(Error::InvalidParameter {
            name,
            value: v,
            allowed: "finite".into(),
        })
    }
}
