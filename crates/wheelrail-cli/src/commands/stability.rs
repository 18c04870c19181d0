//! `wheelrail stability`: zeros of det A(s) in the right half-plane (argument principle).

use serde_json::json;
use wheelrail::coupling::case::{ContactModel, SinglePointCase, TwoPointCase};
use wheelrail::stability::{self, CausalReference, StabilityReport};
use wheelrail::Model;
use wheelrail_io::Deck;

use crate::{CliError, DeckArgs};

/// Linear stability of the closed loop for the deck, or over a built-in sweep.
#[derive(clap::Args, Debug)]
pub struct StabilityCmd {
    /// Contact model(s); default: all three.
    #[arg(long, value_parser = ["low-spin", "high-spin", "two-point"])]
    model: Vec<String>,
    /// Upper end of the frequency axis of the contour (Hz).
    #[arg(long, default_value_t = stability::DEFAULT_RANGE_HZ.1)]
    max_freq_hz: f64,
    /// Also run the sweep over K, steady creepages (four sign combinations, two magnitudes), V and mu.
    #[arg(long)]
    sweep: bool,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

/// Analyse one model.
pub fn analyse(
    model: &Model,
    which: ContactModel,
    f_max: f64,
) -> Result<StabilityReport, CliError> {
    let refs = CausalReference::default();
    Ok(match which {
        ContactModel::TwoPoint => stability::two_point(&TwoPointCase::new(model)?, &refs, f_max)?,
        _ => stability::single_point(&SinglePointCase::new(model, which)?, &refs, f_max)?,
    })
}

fn report_json(r: &StabilityReport) -> serde_json::Value {
    json!({
        "unstable_roots": r.unstable_roots,
        "rail_unstable_roots": r.rail_unstable_roots,
        "winding_turns": r.winding_turns,
        "margin": r.margin,
        "margin_freq_hz": r.margin_freq_hz,
        "max_freq_hz": r.max_freq_hz,
        "evaluations": r.evaluations,
        "stable": r.unstable_roots == 0,
    })
}

/// The built-in sweep: one-at-a-time variations about the deck (as --set overrides).
pub fn sweep_cases() -> Vec<Vec<String>> {
    let mut v: Vec<Vec<String>> = vec![vec![]];
    for k in [20.0, 21.0, 40.0, 51.0, 80.0, 100.0] {
        v.push(vec![format!("contact.conformity={k}")]);
    }
    for mag in [1.45e-3, 5e-3] {
        for (sx, sy) in [(1.0, 1.0), (1.0, -1.0), (-1.0, 1.0), (-1.0, -1.0)] {
            v.push(vec![
                format!("contact.creepage_longitudinal={}", sx * mag),
                format!("contact.creepage_lateral={}", sy * mag),
            ]);
        }
    }
    v.push(vec![
        "contact.creepage_longitudinal=0".into(),
        "contact.creepage_lateral=0".into(),
    ]);
    for speed in [13.9, 55.6] {
        v.push(vec![format!("contact.speed_m_s={speed}")]);
    }
    for mu in [0.2, 0.6] {
        v.push(vec![format!("contact.friction={mu}")]);
    }
    v
}

impl StabilityCmd {
    /// Run.
    pub fn run(&self, args: &DeckArgs) -> Result<(), CliError> {
        if !(self.max_freq_hz.is_finite() && self.max_freq_hz > 10.0) {
            return Err(CliError::Usage(format!(
                "--max-freq-hz {} must be > 10 Hz",
                self.max_freq_hz
            )));
        }
        let deck = super::load_deck(args)?;
        let models: Vec<ContactModel> = if self.model.is_empty() {
            vec![
                ContactModel::LowSpin,
                ContactModel::HighSpin,
                ContactModel::TwoPoint,
            ]
        } else {
            self.model
                .iter()
                .filter_map(|m| ContactModel::from_name(m))
                .collect()
        };
        let cases: Vec<Vec<String>> = if self.sweep {
            sweep_cases()
        } else {
            vec![vec![]]
        };
        let mut rows = Vec::new();
        let mut all_stable = true;
        for sets in &cases {
            let mut d: Deck = deck.clone();
            for s in sets {
                d.apply_set(s)?;
            }
            let m = d.validate()?;
            for which in &models {
                let r = analyse(&m, *which, self.max_freq_hz)?;
                all_stable &= r.unstable_roots == 0;
                rows.push((sets.clone(), *which, r));
            }
        }
        if self.json {
            let v: Vec<serde_json::Value> = rows
                .iter()
                .map(|(sets, w, r)| {
                    let mut o = report_json(r);
                    if let Some(obj) = o.as_object_mut() {
                        obj.insert("model".into(), json!(w.name()));
                        obj.insert("overrides".into(), json!(sets));
                    }
                    o
                })
                .collect();
            let out = json!({"all_stable": all_stable, "cases": v,
                "damping": "hysteretic loss factors replaced by Kelvin-Voigt dampers equal at 180 Hz (pads), 100 Hz (ballast), 1650 Hz (rail)"});
            println!("{}", crate::output::json_string(&out)?);
        } else {
            println!("# argument principle on det A(i omega), 0.5 Hz .. {} Hz; causal (Kelvin-Voigt) damping", self.max_freq_hz);
            println!(
                "{:<10} {:>9} {:>9} {:>10} {:>12}  overrides",
                "model", "unstable", "rail", "margin", "at_hz"
            );
            for (sets, w, r) in &rows {
                println!(
                    "{:<10} {:>9} {:>9} {:>10.4} {:>12.1}  {}",
                    w.name(),
                    r.unstable_roots,
                    r.rail_unstable_roots,
                    r.margin,
                    r.margin_freq_hz,
                    if sets.is_empty() {
                        "(deck)".to_string()
                    } else {
                        sets.join(" ")
                    }
                );
            }
            println!(
                "{}",
                if all_stable {
                    "stable: no closed-loop root in Re s > 0"
                } else {
                    "UNSTABLE case(s) found"
                }
            );
        }
        Ok(())
    }
}
