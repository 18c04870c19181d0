//! `wheelrail stability`: zeros of det A(s) in the right half-plane (argument principle).

use wheelrail::case::ContactModel;
use wheelrail::stability;

use crate::output::outln;
use crate::{CliError, DeckArgs};

/// Linear stability of the closed loop for the deck, or over a built-in sweep.
#[derive(clap::Args, Debug)]
pub struct StabilityCmd {
    /// Contact model(s); default: all three.
    #[arg(long, value_parser = ["low-spin", "high-spin", "two-point", "exact"])]
    model: Vec<String>,
    /// Upper end of the frequency axis of the contour (Hz). There is no `--freq` grid or
    /// list: the argument principle needs the whole imaginary axis up to this frequency,
    /// not chosen frequencies.
    #[arg(long, default_value_t = stability::DEFAULT_RANGE_HZ.1, allow_hyphen_values = true)]
    max_freq_hz: f64,
    /// Also run the sweep over K, steady creepages (four sign combinations, two magnitudes), V and mu.
    #[arg(long)]
    sweep: bool,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

impl StabilityCmd {
    /// Run.
    pub fn run(&self, args: &DeckArgs) -> Result<(), CliError> {
        wheelrail_io::deck::check_max_freq_hz(self.max_freq_hz).map_err(CliError::Usage)?;
        let deck = super::load_deck(args)?;
        let models: Vec<ContactModel> = if self.model.is_empty() {
            ContactModel::ALL.to_vec()
        } else {
            self.model
                .iter()
                .filter_map(|m| ContactModel::from_name(m))
                .collect()
        };
        // the two-point geometry is checked only when the two-point model is run
        deck.validate_for(&models)?;
        let rows =
            wheelrail_io::outputs::stability_rows(&deck, &models, self.sweep, self.max_freq_hz)?;
        let all_stable = rows.iter().all(|(_, _, r)| r.unstable_roots == 0);
        if self.json {
            let out = wheelrail_io::outputs::stability_json(&rows);
            outln!("{}", wheelrail_io::outputs::json_string(&out)?)?;
        } else {
            outln!("# argument principle on det A(i omega), 0.5 Hz .. {} Hz; causal (Kelvin-Voigt) damping", self.max_freq_hz)?;
            outln!(
                "{:<10} {:>9} {:>9} {:>10} {:>12}  overrides",
                "model",
                "unstable",
                "rail",
                "margin",
                "at_hz"
            )?;
            for (sets, w, r) in &rows {
                outln!(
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
                )?;
            }
            outln!(
                "{}",
                if all_stable {
                    "stable: no closed-loop root in Re s > 0"
                } else {
                    "UNSTABLE case(s) found"
                }
            )?;
        }
        Ok(())
    }
}
