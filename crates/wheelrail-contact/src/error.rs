//! The crate's error type: every variant names the parameter, the offending value and what
//! is allowed, so that a caller can report it without further context.

/// Errors of the exact contact solver.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A scalar input outside its allowed range.
    #[error("invalid parameter `{name}` = {value}: must be {allowed}")]
    InvalidParameter {
        /// Parameter name, with its unit suffix.
        name: &'static str,
        /// The value given.
        value: f64,
        /// The allowed range, in words.
        allowed: &'static str,
    },
    /// The grid has too few cells across a semi-axis of the patch (`exact_contact.md` §4.1).
    #[error(
        "grid too coarse: {cells} cells across the {axis} extent of the patch, at least {min} needed \
         (increase the number of cells, or the grid does not cover the patch)"
    )]
    GridTooCoarse {
        /// "x (rolling)" or "y (lateral)".
        axis: &'static str,
        /// Cells found across the patch along that axis.
        cells: usize,
        /// Minimum required.
        min: usize,
    },
    /// Cells too elongated for the resolution rule (`exact_contact.md` §4.1).
    #[error(
        "cell aspect ratio dx/dy = {ratio} outside [1/64, 64]: the patch ratio a/b = {a_over_b} is not \
         resolved by this grid; choose the cell counts in proportion to the semi-axes"
    )]
    CellAspect {
        /// Δx/Δy.
        ratio: f64,
        /// a/b of the patch the grid was built for (NaN when unknown).
        a_over_b: f64,
    },
    /// A sampled field does not have one value per cell.
    #[error("`{name}` has {len} values, the grid has {cells} cells")]
    FieldSize {
        /// Field name.
        name: &'static str,
        /// Number of values given.
        len: usize,
        /// Number of cells of the grid.
        cells: usize,
    },
    /// The contact area reaches the edge of the grid, so the patch is not covered.
    #[error(
        "the contact area touches the grid boundary ({side}): enlarge the grid margin or the extent \
         of the grid"
    )]
    PatchNotCovered {
        /// Which side.
        side: &'static str,
    },
    /// No cell is in contact (zero or negative load, or the approach smaller than the gap).
    #[error("no cell in contact: {reason}")]
    NoContact {
        /// Why, in words.
        reason: &'static str,
    },
    /// An iterative solver did not reach its tolerance.
    #[error(
        "{solver} did not converge in {iterations} iterations: residual {residual:e} > tolerance \
         {tolerance:e}{hint}"
    )]
    NotConverged {
        /// Which solver ("normal (Polonsky–Keer)", "tangential (Newton)", …).
        solver: &'static str,
        /// Iterations done.
        iterations: usize,
        /// Residual reached (the solver's relative measure).
        residual: f64,
        /// Tolerance asked for.
        tolerance: f64,
        /// What to change, prefixed by "; ".
        hint: &'static str,
    },
    /// An operation that needs a three-dimensional (half-space) grid got a line-contact one,
    /// or the reverse.
    #[error("{what} is not defined for the {mode} grid")]
    WrongMode {
        /// The operation.
        what: &'static str,
        /// "line-contact" or "half-space".
        mode: &'static str,
    },
    /// An operation that needs a Hertzian (quadratic) gap got a sampled one
    /// (`exact_contact.md` §5.3).
    #[error("{what} needs a quadratic (Hertz) gap: {why}")]
    NeedsHertzGap {
        /// The operation.
        what: &'static str,
        /// Why, and what to use instead.
        why: &'static str,
    },
}

/// Result alias of the crate.
pub type Result<T> = std::result::Result<T, Error>;

/// Checks that `value` is finite and > 0.
pub(crate) fn positive(name: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(Error::InvalidParameter {
            name,
            value,
            allowed: "finite and > 0",
        })
    }
}

/// Checks that `value` is finite.
pub(crate) fn finite(name: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(Error::InvalidParameter {
            name,
            value,
            allowed: "finite",
        })
    }
}
