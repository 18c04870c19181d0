//! `wheelrail creep`: steady forces and the linearised law at one frequency.

use serde_json::json;
use wheelrail::case::{ContactModel, SinglePointCase, TwoPointCase};
use wheelrail::contact::{LinearisedLaw, SteadyForces};
use wheelrail::{Model, Result};

use super::cpair;

/// The JSON object of one contact: steady forces, S (rows Qx, Qy, Mz; columns ξx, ξy, ξs)
/// and the load term, complex numbers as [re, im].
pub fn law_json(steady: &SteadyForces, law: &LinearisedLaw) -> serde_json::Value {
    let s: Vec<serde_json::Value> = law
        .s_matrix
        .iter()
        .map(|row| serde_json::Value::Array(row.iter().map(|z| cpair(*z)).collect()))
        .collect();
    json!({
        "qx0_n": steady.qx0_n,
        "qy0_n": steady.qy0_n,
        "mz0_nm": steady.mz0_nm,
        "w0_w": steady.w0_w,
        "s_matrix": s,
        "s_matrix_units": [["N", "N", "N m"], ["N", "N", "N m"], ["N m", "N m", "N m^2"]],
        "load_term": law.load_term.iter().map(|z| cpair(*z)).collect::<Vec<_>>(),
        "load_term_units": ["-", "-", "m"],
    })
}

/// `wheelrail creep --json`: steady forces, W0 and the linearised law at `freq_hz` for a
/// single-point model, or per point (`a`, `b`) for the two-point model.
pub fn creep_json(model: &Model, which: ContactModel, freq_hz: f64) -> Result<serde_json::Value> {
    Ok(match which {
        ContactModel::TwoPoint => {
            let case = TwoPointCase::new(model)?;
            let laws = case.laws(freq_hz)?;
            let pts = &case.contact().points;
            let mut a = law_json(&pts[0].law.steady, &laws[0]);
            let mut b = law_json(&pts[1].law.steady, &laws[1]);
            for (v, p) in [(&mut a, &pts[0]), (&mut b, &pts[1])] {
                if let Some(o) = v.as_object_mut() {
                    o.insert("y_m".into(), json!(p.y_m));
                    o.insert("xi_x0".into(), json!(p.law.creepages.longitudinal));
                    o.insert("xi_y0".into(), json!(p.law.creepages.lateral));
                    o.insert(
                        "hertz_stiffness_n_per_m".into(),
                        json!(p.law.hertz.stiffness_n_per_m),
                    );
                }
            }
            let total_w0 = pts[0].law.steady.w0_w + pts[1].law.steady.w0_w;
            json!({"model": which.name(), "freq_hz": freq_hz, "a": a, "b": b, "w0_w": total_w0})
        }
        _ => {
            let case = SinglePointCase::new(model, which)?;
            let law = case.law(freq_hz)?;
            let mut v = law_json(case.steady(), &law);
            if let Some(o) = v.as_object_mut() {
                o.insert("model".into(), json!(which.name()));
                o.insert("freq_hz".into(), json!(freq_hz));
                // the exact law adds its residual, grid and diagnostics (exact_law.md §6)
                if let wheelrail::case::SteadyContact::Exact(l) = case.contact() {
                    if let Some(d) = super::rolling_contact::exact_diagnostics_json(l).as_object() {
                        for (k, x) in d {
                            o.insert(k.clone(), x.clone());
                        }
                    }
                }
            }
            v
        }
    })
}
