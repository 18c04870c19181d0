//! The rail fit of the time domain through the on-disk cache (`docs/model/moving_green.md`
//! §8): the moving-Green fit of a discrete track (14–17 s per spacing) is stored once per
//! fingerprint of its inputs ([`wheelrail_time::moving::fit_inputs`]) and loaded, bit for bit,
//! by the next run. The continuous track's fit is not cached (it is cheap).
//!
//! File layout: the [`crate::cache`] family [`MOVING`], kind `moving`; the payload is the serde
//! form of [`RailFit`] with every `f64` taken out into the bit-pattern numbers (placeholders
//! `null` in the shape, filled back in order).

use std::path::Path;

use serde_json::Value;
use wheelrail::params::SupportLayout;
use wheelrail::Model;
use wheelrail_time::moving::{fit_inputs, MovingFitOptions, MODEL_VERSION};
use wheelrail_time::rail::{RailFit, RailFitOptions};

use crate::cache::{file_path, Family};
use crate::Result;

/// The time domain's family of cache files (moving_green.md §8).
pub const MOVING: Family = Family {
    format: "wheelrail-time-cache",
    model_version: MODEL_VERSION,
    subdir: "time",
};

/// Kind (file-name prefix) of the moving-Green fit's files.
pub const KIND: &str = "moving";

/// Where a fit came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FitSource {
    /// Loaded from a trusted cache file.
    Loaded,
    /// Fitted now; `written` says whether the cache file was written.
    Fitted {
        /// The cache file was written.
        written: bool,
    },
}

/// The fingerprint of the moving fit of `model` with `o`, `mo`: FNV-1a of
/// [`fit_inputs`] (moving_green.md §8).
pub fn fingerprint(model: &Model, o: &RailFitOptions, mo: &MovingFitOptions) -> u64 {
    let mut h = wheelrail_fe::mesh::Fnv::new();
    h.bytes(fit_inputs(model, o, mo).as_bytes());
    h.0
}

/// [`RailFit::new`] with the default options, through the cache directory of the environment
/// ([`Family::dir`] of [`MOVING`]).
///
/// Errors: as [`RailFit::new`].
pub fn rail_fit(model: &Model) -> Result<RailFit> {
    let dir = MOVING.dir();
    let (fit, _) = rail_fit_in(
        model,
        RailFitOptions::default(),
        MovingFitOptions::default(),
        dir.as_deref(),
    )?;
    Ok(fit)
}

/// [`RailFit::with_moving`] of `model` with `o`, `mo`: on a discrete track, loaded from the
/// trusted file of `cache_dir` if there is one, else fitted and written there (atomically);
/// `cache_dir = None` turns the cache off. The continuous track is always fitted.
///
/// Errors: as [`RailFit::with_moving`]; a cache file that cannot be read or written is not
/// an error (the fit is recomputed, the run goes on).
pub fn rail_fit_in(
    model: &Model,
    o: RailFitOptions,
    mo: MovingFitOptions,
    cache_dir: Option<&Path>,
) -> Result<(RailFit, FitSource)> {
    let cached = model.layout.support == SupportLayout::Discrete && !model.layout.moving_load;
    let fp = fingerprint(model, &o, &mo);
    let path = cache_dir.filter(|_| cached).map(|d| file_path(d, KIND, fp));
    if let Some(fit) = path.as_deref().and_then(|p| load(p, fp, model)) {
        return Ok((fit, FitSource::Loaded));
    }
    let fit = RailFit::with_moving(model, o, mo)?;
    let written = match path.as_deref() {
        Some(p) => store(p, fp, &fit),
        None => false,
    };
    Ok((fit, FitSource::Fitted { written }))
}

/// Split a serde value into its shape (each `f64` replaced by `null`) and the numbers in
/// order; `None` if the value already holds a `null` (serde writes a non-finite `f64` so).
pub fn split(mut v: Value) -> Option<(Value, Vec<f64>)> {
    fn walk(v: &mut Value, out: &mut Vec<f64>) -> bool {
        match v {
            Value::Null => false,
            Value::Number(n) if n.is_f64() => match n.as_f64() {
                Some(x) => {
                    out.push(x);
                    *v = Value::Null;
                    true
                }
                None => false,
            },
            Value::Array(a) => a.iter_mut().all(|x| walk(x, out)),
            Value::Object(m) => m.values_mut().all(|x| walk(x, out)),
            _ => true,
        }
    }
    let mut out = Vec::new();
    walk(&mut v, &mut out).then_some((v, out))
}

/// Fill the placeholders of `shape` with `numbers` in order ([`split`]'s inverse); `None`
/// unless the counts agree and every number is finite.
pub fn join(mut shape: Value, numbers: &[f64]) -> Option<Value> {
    fn walk(v: &mut Value, it: &mut std::slice::Iter<'_, f64>) -> Option<()> {
        match v {
            Value::Null => {
                let x = *it.next()?;
                *v = Value::Number(serde_json::Number::from_f64(x)?);
                Some(())
            }
            Value::Array(a) => a.iter_mut().try_for_each(|x| walk(x, it)),
            Value::Object(m) => m.values_mut().try_for_each(|x| walk(x, it)),
            _ => Some(()),
        }
    }
    let mut it = numbers.iter();
    walk(&mut shape, &mut it)?;
    it.next().is_none().then_some(shape)
}

fn load(path: &Path, fp: u64, model: &Model) -> Option<RailFit> {
    let (shape, numbers) = MOVING.read(path, KIND, fp)?;
    let fit: RailFit = serde_json::from_value(join(shape, &numbers)?).ok()?;
    // the spacing of this deck, and the shape the realisation needs (a file of the right
    // fingerprint and checksum but another shape is refit, not trusted)
    let usable = fit.moving.as_ref().is_some_and(|m| {
        m.spacing_m.to_bits() == model.layout.spacing_m.to_bits() && m.check().is_ok()
    });
    usable.then_some(fit)
}

fn store(path: &Path, fp: u64, fit: &RailFit) -> bool {
    let Some((shape, numbers)) = serde_json::to_value(fit).ok().and_then(split) else {
        return false;
    };
    MOVING.write(path, KIND, fp, shape, &numbers).is_ok()
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn split_and_join_are_inverse_and_strict() {
        let v = json!({"a": [1.5, -0.0, 3], "b": {"c": 2.0, "d": "x", "e": true}});
        let (shape, nums) = split(v.clone()).unwrap();
        assert_eq!(nums.len(), 3);
        assert_eq!(nums[1].to_bits(), (-0.0_f64).to_bits());
        assert_eq!(shape["a"][2], json!(3)); // integers stay in the shape
        assert_eq!(join(shape.clone(), &nums).unwrap(), v);
        assert!(join(shape.clone(), &nums[..2]).is_none()); // too few
        assert!(join(shape.clone(), &[1.0, 2.0, 3.0, 4.0]).is_none()); // too many
        assert!(join(shape, &[1.0, f64::NAN, 3.0]).is_none()); // not finite
        assert!(split(json!({"a": null})).is_none()); // a non-finite f64 in serde form
    }
}
