//! Sweeps: frequency axis.
//!
//! The axis is a grid (`START:STOP:N`, log or linear) or, since issue 11 §3, an explicit
//! list of frequencies (`--freq 100,500,1650`). In the manifest a grid is written as it
//! always was, `{"start_hz", "stop_hz", "points", "spacing"}`, so that the manifests and
//! fingerprints of grid sweeps written before lists existed are unchanged; a list is
//! `{"list_hz": [F1, F2, ...]}` (shortest round-trip decimals, read back exactly).

use serde::{Deserialize, Deserializer, Serialize};
use wheelrail::error::compact;
use wheelrail::params::{FrequencyGrid, Spacing};

use super::*;

/// Spacing of the sweep's frequency axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum FrequencySpacing {
    /// Logarithmic.
    Log,
    /// Linear.
    Linear,
}

/// The frequency axis of a sweep (the same for every case).
///
/// Serialised untagged: a grid as the four fields of the grid, a list as `list_hz`.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum FrequencyAxis {
    /// A grid: `points` frequencies from `start_hz` to `stop_hz`.
    Grid {
        /// First frequency (Hz), > 0.
        start_hz: f64,
        /// Last frequency (Hz), > start when `points` > 1.
        stop_hz: f64,
        /// Number of frequencies, ≥ 1 (`start_hz` only when 1).
        points: usize,
        /// Spacing.
        spacing: FrequencySpacing,
    },
    /// An explicit list of frequencies (Hz): at least one, each finite, > 0 and
    /// ≤ [`crate::deck::MAX_FREQUENCY_HZ`], strictly increasing (no duplicates: every
    /// row of a case is then named by its frequency, as on a grid).
    List {
        /// The frequencies (Hz), strictly increasing.
        list_hz: Vec<f64>,
    },
}

/// What a manifest's `frequency` object may hold (every field optional, so that the
/// error says which form was meant and what is missing).
#[derive(Deserialize)]
struct AxisRepr {
    start_hz: Option<f64>,
    stop_hz: Option<f64>,
    points: Option<usize>,
    spacing: Option<FrequencySpacing>,
    list_hz: Option<Vec<f64>>,
}

impl<'de> Deserialize<'de> for FrequencyAxis {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        use serde::de::Error;
        let r = AxisRepr::deserialize(d)?;
        let grid_fields = [
            ("start_hz", r.start_hz.is_some()),
            ("stop_hz", r.stop_hz.is_some()),
            ("points", r.points.is_some()),
            ("spacing", r.spacing.is_some()),
        ];
        match (r.list_hz, r.start_hz, r.stop_hz, r.points, r.spacing) {
            (Some(list_hz), None, None, None, None) => Ok(FrequencyAxis::List { list_hz }),
            (Some(_), ..) => Err(D::Error::custom(
                "the frequency axis has both `list_hz` and grid fields (start_hz, stop_hz, points, spacing): give one form",
            )),
            (None, Some(start_hz), Some(stop_hz), Some(points), Some(spacing)) => {
                Ok(FrequencyAxis::Grid {
                    start_hz,
                    stop_hz,
                    points,
                    spacing,
                })
            }
            _ => {
                let missing: Vec<&str> = grid_fields
                    .iter()
                    .filter(|(_, present)| !present)
                    .map(|(k, _)| *k)
                    .collect();
                Err(D::Error::custom(format!(
                    "the frequency axis lacks {}: a grid has start_hz, stop_hz, points and spacing, a list has list_hz",
                    missing.join(", ")
                )))
            }
        }
    }
}

impl FrequencyAxis {
    /// The axis of a model's frequency grid (the deck's `frequency.*` keys).
    pub fn from_grid(grid: &FrequencyGrid) -> Self {
        FrequencyAxis::Grid {
            start_hz: grid.start_hz,
            stop_hz: grid.stop_hz,
            points: grid.points,
            spacing: match grid.spacing {
                Spacing::Log => FrequencySpacing::Log,
                Spacing::Linear => FrequencySpacing::Linear,
            },
        }
    }

    /// A checked list axis (see [`FrequencyAxis::check`]): the frequencies (Hz) as given.
    pub fn list(list_hz: Vec<f64>) -> Result<Self, SweepError> {
        let axis = FrequencyAxis::List { list_hz };
        axis.check()?;
        Ok(axis)
    }

    /// The same axis as a model frequency grid; `None` for a list.
    pub fn to_grid(&self) -> Option<FrequencyGrid> {
        match *self {
            FrequencyAxis::Grid {
                start_hz,
                stop_hz,
                points,
                spacing,
            } => Some(FrequencyGrid {
                start_hz,
                stop_hz,
                points,
                spacing: match spacing {
                    FrequencySpacing::Log => Spacing::Log,
                    FrequencySpacing::Linear => Spacing::Linear,
                },
            }),
            FrequencyAxis::List { .. } => None,
        }
    }

    /// Number of frequencies.
    pub fn len(&self) -> usize {
        match self {
            FrequencyAxis::Grid { points, .. } => *points,
            FrequencyAxis::List { list_hz } => list_hz.len(),
        }
    }

    /// True when the axis has no frequency (never for a checked axis).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The frequencies (Hz): a grid's computed exactly as
    /// [`FrequencyGrid::frequencies_hz`], a list's as given.
    pub fn frequencies_hz(&self) -> Vec<f64> {
        match (self.to_grid(), self) {
            (Some(g), _) => g.frequencies_hz(),
            (None, FrequencyAxis::List { list_hz }) => list_hz.clone(),
            (None, FrequencyAxis::Grid { .. }) => Vec::new(),
        }
    }

    /// The axis in the command line's form, for messages: `START:STOP:N (log)` or the
    /// list `F1,F2,...` (its first and last three when longer than eight).
    pub fn describe(&self) -> String {
        match self {
            FrequencyAxis::Grid {
                start_hz,
                stop_hz,
                points,
                spacing,
            } => format!(
                "{start_hz}:{stop_hz}:{points} ({})",
                match spacing {
                    FrequencySpacing::Log => "log",
                    FrequencySpacing::Linear => "linear",
                }
            ),
            FrequencyAxis::List { list_hz } => {
                let join = |v: &[f64]| v.iter().map(|&f| compact(f)).collect::<Vec<_>>().join(",");
                let n = list_hz.len();
                if n > 8 {
                    format!(
                        "list of {n}: {},…,{}",
                        join(&list_hz[..3]),
                        join(&list_hz[n - 3..])
                    )
                } else {
                    format!("list {}", join(list_hz))
                }
            }
        }
    }

    /// Check the axis; the error names the offending values.
    ///
    /// A list must hold at least one frequency, each a finite number > 0 and
    /// ≤ [`crate::deck::MAX_FREQUENCY_HZ`] (the bound of every grid,
    /// docs/model/deck_bounds.md §2), strictly increasing: unsorted or repeated
    /// frequencies are refused rather than sorted or merged, so that the rows of a case
    /// are in frequency order and each (case, frequency, quantity) is one row.
    pub fn check(&self) -> Result<(), SweepError> {
        match self {
            FrequencyAxis::Grid {
                start_hz: a,
                stop_hz: b,
                points: n,
                ..
            } => {
                let (a, b, n) = (*a, *b, *n);
                if !(a.is_finite() && a > 0.0) {
                    return Err(SweepError::Invalid(format!(
                        "frequency start {a} Hz must be a finite number > 0"
                    )));
                }
                if n == 0 {
                    return Err(SweepError::Invalid(
                        "frequency points must be at least 1".into(),
                    ));
                }
                if n > 1 && !(b.is_finite() && b > a) {
                    return Err(SweepError::Invalid(format!(
                        "frequency stop {b} Hz must be finite and greater than start {a} Hz"
                    )));
                }
                Ok(())
            }
            FrequencyAxis::List { list_hz } => {
                if list_hz.is_empty() {
                    return Err(SweepError::Invalid(
                        "the frequency list is empty: give at least one frequency (Hz)".into(),
                    ));
                }
                for (i, &f) in list_hz.iter().enumerate() {
                    crate::deck::check_frequency_hz(&format!("frequency {} =", i + 1), f)
                        .map_err(SweepError::Invalid)?;
                    if i > 0 && f <= list_hz[i - 1] {
                        return Err(SweepError::Invalid(format!(
                            "frequency {} = {} Hz is not above frequency {} = {} Hz: a sweep's frequency list must be strictly increasing, without duplicates",
                            i + 1,
                            compact(f),
                            i,
                            compact(list_hz[i - 1])
                        )));
                    }
                }
                Ok(())
            }
        }
    }
}
