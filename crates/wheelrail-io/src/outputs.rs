//! Computations behind the commands, as library functions returning structured results,
//! shared by the command line, sweeps and the Python bindings (one place per output).

use std::collections::BTreeMap;

use serde_json::json;
use wheelrail::coupling::case::{ContactModel, SinglePointCase, TwoPointCase};
use wheelrail::coupling::single_point::idx;
use wheelrail::track::receptance::Track;
use wheelrail::wear::{track_modes, WearModes};
use wheelrail::{Complex64, Model, Result};

/// Named complex series for one input.
pub type Series = BTreeMap<&'static str, Vec<Complex64>>;

/// The response of a model over a grid: the Δ-only and ψ-only responses and their sum.
pub struct ResponseSet {
    /// Frequencies (Hz).
    pub freqs: Vec<f64>,
    /// Response to (Δ, 0).
    pub displacement: Series,
    /// Response to (0, ψ).
    pub rotation: Series,
    /// Steady state (JSON object).
    pub steady: serde_json::Value,
}

impl ResponseSet {
    /// The superposed response to (Δ, ψ).
    pub fn combined(&self) -> Series {
        self.displacement
            .iter()
            .map(|(k, v)| {
                let r = &self.rotation[k];
                (*k, v.iter().zip(r.iter()).map(|(a, b)| a + b).collect())
            })
            .collect()
    }
}

fn push(s: &mut Series, k: &'static str, v: Complex64) {
    s.entry(k).or_default().push(v);
}

/// The forced response of `model` with contact model `which` on `freqs`.
pub fn compute(model: &Model, which: ContactModel, freqs: &[f64]) -> Result<ResponseSet> {
    let track = Track::new(model)?;
    let mut d = Series::new();
    let mut r = Series::new();
    let steady = match which {
        ContactModel::TwoPoint => {
            let case = TwoPointCase::new(model)?;
            let rp = &model.ripple;
            let zero = Complex64::new(0.0, 0.0);
            let ind = case.point_inputs(Complex64::new(rp.displacement_m, 0.0), zero);
            let inr = case.point_inputs(zero, Complex64::new(rp.rotation_rad, 0.0));
            for f in freqs {
                let rail = track.at(*f)?;
                let out = case.solve(&rail, &[ind, inr])?;
                for (s, o) in [(&mut d, &out[0]), (&mut r, &out[1])] {
                    let x = o.x;
                    for (k, i) in [
                        ("w2_m", 0),
                        ("w3_m", 1),
                        ("phi_rad", 2),
                        ("pa_n", 3),
                        ("pb_n", 4),
                        ("qxa_n", 5),
                        ("qya_n", 6),
                        ("qxb_n", 7),
                        ("qyb_n", 8),
                    ] {
                        push(s, k, x[i]);
                    }
                    push(s, "xi_ya", o.xi_y[0]);
                    push(s, "xi_yb", o.xi_y[1]);
                    push(s, "t_n", o.rail_load[0]);
                    push(s, "n_n", o.rail_load[1]);
                    push(s, "m_nm", o.rail_load[2]);
                    push(s, "wa_w", o.w_w[0]);
                    push(s, "wb_w", o.w_w[1]);
                    push(s, "w_w", o.w_w[0] + o.w_w[1]);
                }
            }
            let pts = &case.contact.points;
            json!({
                "a": {"y_m": pts[0].y_m, "xi_x0": pts[0].law.creepages.longitudinal,
                      "qx0_n": pts[0].law.steady.qx0_n, "qy0_n": pts[0].law.steady.qy0_n, "w0_w": pts[0].law.steady.w0_w,
                      "hertz_stiffness_n_per_m": pts[0].law.hertz.stiffness_n_per_m},
                "b": {"y_m": pts[1].y_m, "xi_x0": pts[1].law.creepages.longitudinal,
                      "qx0_n": pts[1].law.steady.qx0_n, "qy0_n": pts[1].law.steady.qy0_n, "w0_w": pts[1].law.steady.w0_w,
                      "hertz_stiffness_n_per_m": pts[1].law.hertz.stiffness_n_per_m},
                "w0_w": pts[0].law.steady.w0_w + pts[1].law.steady.w0_w,
                "delta_a_m": case.point_inputs(Complex64::new(rp.displacement_m, 0.0), Complex64::new(rp.rotation_rad, 0.0))[0].re,
                "delta_b_m": case.point_inputs(Complex64::new(rp.displacement_m, 0.0), Complex64::new(rp.rotation_rad, 0.0))[1].re,
            })
        }
        _ => {
            let case = SinglePointCase::new(model, which)?;
            let inputs = case.deck_inputs();
            for f in freqs {
                let rail = track.at(*f)?;
                let out = case.solve(&rail, &inputs)?;
                for (s, o) in [(&mut d, &out[0]), (&mut r, &out[1])] {
                    let x = o.x;
                    push(s, "w2_m", x[idx::W2]);
                    push(s, "w3_m", x[idx::W3]);
                    push(s, "phi_rad", x[idx::PHI]);
                    push(s, "theta_rad", x[idx::THETA]);
                    push(s, "p_n", x[idx::P]);
                    push(s, "qx_n", x[idx::QX]);
                    push(s, "qy_n", x[idx::QY]);
                    push(s, "mz_nm", x[idx::MZ]);
                    push(s, "r_theta_m", o.r_theta_m);
                    push(s, "xi_x", o.creepage[0]);
                    push(s, "xi_y", o.creepage[1]);
                    push(s, "xi_s", o.creepage[2]);
                    push(s, "t_n", o.rail_load[0]);
                    push(s, "n_n", o.rail_load[1]);
                    push(s, "m_nm", o.rail_load[2]);
                    for (k, w) in [
                        "w_term_qx0_xix",
                        "w_term_qx_xix0",
                        "w_term_qy0_xiy",
                        "w_term_qy_xiy0",
                        "w_term_mz0_xis",
                        "w_term_mz_xis0",
                    ]
                    .iter()
                    .zip(o.w_terms.iter())
                    {
                        push(s, k, *w);
                    }
                    push(s, "w_w", o.w_w);
                }
            }
            json!({
                "qx0_n": case.steady.qx0_n,
                "qy0_n": case.steady.qy0_n,
                "mz0_nm": case.steady.mz0_nm,
                "w0_w": case.steady.w0_w,
                "a_m": case.hertz.a_m,
                "b_m": case.hertz.b_m,
                "hertz_stiffness_n_per_m": case.hertz.stiffness_n_per_m,
                "spin_per_m": case.geometry.spin_per_m,
            })
        }
    };
    Ok(ResponseSet {
        freqs: freqs.to_vec(),
        displacement: d,
        rotation: r,
        steady,
    })
}

/// A 2×2 wear matrix P_ij (W/m).
pub type WearMatrix = [[Complex64; 2]; 2];

/// Wear matrices and tracked modes over `freqs`.
pub fn wear_modes(model: &Model, freqs: &[f64]) -> Result<(Vec<WearMatrix>, Vec<WearModes>)> {
    let track = Track::new(model)?;
    let case = TwoPointCase::new(model)?;
    let mut ps = Vec::with_capacity(freqs.len());
    let mut ms = Vec::with_capacity(freqs.len());
    for f in freqs {
        let (p, m) = case.wear(&track.at(*f)?)?;
        ps.push(p);
        ms.push(m);
    }
    track_modes(&mut ms);
    Ok((ps, ms))
}

/// The rows of one sweep case: every combined-response quantity of `model` with contact
/// model `which` on `freqs`, in a deterministic order (quantity name, then frequency),
/// optionally restricted to `quantities`. This is the pure `solve_case` of a sweep.
pub fn sweep_rows(
    case_index: usize,
    model: &Model,
    which: ContactModel,
    freqs: &[f64],
    quantities: &[String],
) -> Result<Vec<crate::sweep::Row>> {
    let set = compute(model, which, freqs)?;
    let comb = set.combined();
    let mut rows = Vec::new();
    for (q, v) in &comb {
        if !quantities.is_empty() && !quantities.iter().any(|x| x == q) {
            continue;
        }
        for (f, z) in freqs.iter().zip(v.iter()) {
            rows.push(crate::sweep::Row::new(case_index, *f, *q, z.re, z.im));
        }
    }
    Ok(rows)
}
