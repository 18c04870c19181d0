//! `wheelrail response`: forced response to the deck's ripple (Δ, ψ).

use wheelrail::case::ContactModel;
use wheelrail::wear::Verdict;
pub use wheelrail_io::outputs::{compute, ResponseSet};
use wheelrail_io::write::write_atomic;

use super::FreqArgs;
use crate::output::{out, outln};
use crate::{CliError, DeckArgs};

/// Forced response of the closed loop to the ripple Δ, ψ of the deck.
#[derive(clap::Args, Debug)]
pub struct ResponseCmd {
    /// Contact model.
    #[arg(long, default_value = "high-spin", value_parser = ["low-spin", "high-spin", "two-point", "exact"])]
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

impl ResponseCmd {
    /// Run.
    pub fn run(&self, args: &DeckArgs) -> Result<(), CliError> {
        let deck = super::load_deck(args)?;
        let which = ContactModel::from_name(&self.model)
            .ok_or_else(|| CliError::Usage(format!("unknown model `{}`", self.model)))?;
        let model = deck.validate_for(&[which])?;
        let grid = self.freq.grid(model.frequency)?;
        let freqs = grid.frequencies_hz();
        let set = compute(&model, which, &freqs)?;
        let comb = set.combined();
        if let Some(path) = &self.csv {
            write_atomic(path, set.to_csv().as_bytes()).map_err(CliError::file("write", path))?;
        }
        if self.json {
            let v = wheelrail_io::outputs::response_json(&deck, &model, &set);
            outln!("{}", wheelrail_io::outputs::json_string(&v)?)?;
        } else if self.csv.is_none() {
            let main: &[&str] = match which {
                ContactModel::TwoPoint => &["pa_n", "pb_n", "qxa_n", "qxb_n", "phi_rad", "w_w"],
                _ => &["p_n", "qx_n", "qy_n", "r_theta_m", "phi_rad", "w_w"],
            };
            outln!(
                "# {} model; magnitudes of the combined response (Delta + psi); W' verdict",
                which.name()
            )?;
            out!("{:>10}", "freq_hz")?;
            for k in main {
                out!(" {k:>12}")?;
            }
            outln!(" {:>11}", "verdict")?;
            for (i, f) in set.freqs.iter().enumerate() {
                out!("{f:>10.1}")?;
                for k in main {
                    out!(" {:>12.4e}", comb[k][i].norm())?;
                }
                outln!(" {:>11}", Verdict::of(comb["w_w"][i]).name())?;
            }
        }
        Ok(())
    }
}
