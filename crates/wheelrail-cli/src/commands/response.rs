//! `wheelrail response`: forced response to the deck's ripple (Δ, ψ).

use std::collections::BTreeMap;

use serde_json::json;
use wheelrail::coupling::case::{ContactModel, SinglePointCase, TwoPointCase};
use wheelrail::coupling::single_point::idx;
use wheelrail::track::receptance::Track;
use wheelrail::wear::Verdict;
use wheelrail::{Complex64, Model};
use wheelrail_io::write::write_atomic;

use super::FreqArgs;
use crate::output::clist;
use crate::{CliError, DeckArgs};

/// Forced response of the closed loop to the ripple Δ, ψ of the deck.
#[derive(clap::Args, Debug)]
pub struct ResponseCmd {
    /// Contact model.
    #[arg(long, default_value = "high-spin", value_parser = ["low-spin", "high-spin", "two-point"])]
    model: String,
    #[command(flatten)]
    freq: FreqArgs,
    /// Print JSON.
    #[arg(long)]
    json: bool,
    /// Write a tidy CSV (frequency, input, quantity, re, im, magnitude, phase), atomically.
    #[arg(long, value_name = "FILE")]
    csv: Option<std::path::PathBuf>,
}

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

/// Compute the response of `model` with contact model `which` on `freqs`.
pub fn compute(model: &Model, which: ContactModel, freqs: &[f64]) -> Result<ResponseSet, CliError> {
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

fn series_json(s: &Series) -> serde_json::Value {
    serde_json::Value::Object(s.iter().map(|(k, v)| (k.to_string(), clist(v))).collect())
}

fn verdicts(w: &[Complex64]) -> Vec<&'static str> {
    w.iter().map(|z| Verdict::of(*z).name()).collect()
}

impl ResponseCmd {
    /// Run.
    pub fn run(&self, args: &DeckArgs) -> Result<(), CliError> {
        let deck = super::load_deck(args)?;
        let model = deck.validate()?;
        let grid = self.freq.grid(model.frequency)?;
        let freqs = grid.frequencies_hz();
        let which = ContactModel::from_name(&self.model)
            .ok_or_else(|| CliError::Usage(format!("unknown model `{}`", self.model)))?;
        let set = compute(&model, which, &freqs)?;
        let comb = set.combined();
        if let Some(path) = &self.csv {
            let mut out = String::from("frequency_hz,input,quantity,re,im,magnitude,phase_deg\n");
            for (name, s) in [
                ("combined", &comb),
                ("displacement", &set.displacement),
                ("rotation", &set.rotation),
            ] {
                for (q, v) in s {
                    for (f, z) in set.freqs.iter().zip(v.iter()) {
                        out.push_str(&format!(
                            "{f:e},{name},{q},{:e},{:e},{:e},{:.6}\n",
                            z.re,
                            z.im,
                            z.norm(),
                            z.arg().to_degrees()
                        ));
                    }
                }
            }
            write_atomic(path, out.as_bytes())?;
        }
        if self.json {
            let v = json!({
                "model": which.name(),
                "deck": deck.to_json(),
                "steady": set.steady,
                "frequency_hz": set.freqs,
                "input": {"displacement_m": model.ripple.displacement_m, "rotation_rad": model.ripple.rotation_rad,
                          "phase_reference": "amplitudes are complex relative to the input: the displacement response to Delta, the rotation response to psi; Delta and psi are in phase, so the combined response is their sum"},
                "response": series_json(&comb),
                "response_displacement": series_json(&set.displacement),
                "response_rotation": series_json(&set.rotation),
                "verdict": verdicts(&comb["w_w"]),
                "verdict_displacement": verdicts(&set.displacement["w_w"]),
                "verdict_rotation": verdicts(&set.rotation["w_w"]),
            });
            println!("{}", crate::output::json_string(&v)?);
        } else if self.csv.is_none() {
            let main: &[&str] = match which {
                ContactModel::TwoPoint => &["pa_n", "pb_n", "qxa_n", "qxb_n", "phi_rad", "w_w"],
                _ => &["p_n", "qx_n", "qy_n", "r_theta_m", "phi_rad", "w_w"],
            };
            println!(
                "# {} model; magnitudes of the combined response (Delta + psi); W' verdict",
                which.name()
            );
            print!("{:>10}", "freq_hz");
            for k in main {
                print!(" {k:>12}");
            }
            println!(" {:>11}", "verdict");
            for (i, f) in set.freqs.iter().enumerate() {
                print!("{f:>10.1}");
                for k in main {
                    print!(" {:>12.4e}", comb[k][i].norm());
                }
                println!(" {:>11}", Verdict::of(comb["w_w"][i]).name());
            }
        }
        Ok(())
    }
}
