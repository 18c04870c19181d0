//! `wheelrail response`: forced response to the deck's ripple (Δ, ψ).

use wheelrail::case::ContactModel;
use wheelrail::wear::Verdict;
use wheelrail_io::outputs::response::CSV_HEADER;
use wheelrail_io::outputs::stream::{self, BLOCK_FREQUENCIES, RESPONSE_JSON_MAX_FREQUENCIES};
pub use wheelrail_io::outputs::{compute, ResponseSet};
use wheelrail_io::write::AtomicFile;

use super::FreqArgs;
use crate::output::{out, outln};
use crate::{CliError, DeckArgs};

/// Forced response of the closed loop to the ripple Δ, ψ of the deck.
///
/// The table and `--csv` are written as they are computed, in blocks of 65536
/// frequencies (about 60 MB of memory whatever the grid); `--json` holds the whole result
/// (about 16 kB per frequency) and is refused above 100000 frequencies.
#[derive(clap::Args, Debug)]
pub struct ResponseCmd {
    /// Contact model.
    #[arg(long, default_value = "high-spin", value_parser = ["low-spin", "high-spin", "two-point", "exact"])]
    model: String,
    #[command(flatten)]
    freq: FreqArgs,
    /// Print JSON (held in memory: about 16 kB per frequency; at most 100000 frequencies).
    #[arg(long)]
    json: bool,
    /// Write a tidy CSV (frequency, input, quantity, re, im, magnitude, phase), atomically,
    /// streamed in blocks of 65536 frequencies (a FIFO or device is written directly); a
    /// larger grid's rows come block after block, each in the order input, quantity,
    /// frequency.
    #[arg(long, value_name = "FILE")]
    csv: Option<std::path::PathBuf>,
    /// Positions of the wheel in the bay (discrete supports), START:STOP:N (m, both ends
    /// included) or x1,x2,...: the combined response at each position and the bay average of
    /// Re W' (quasi-static passage, docs/model/discrete_support.md §10).
    #[arg(long, value_name = "START:STOP:N|X1,X2,...")]
    positions: Option<String>,
}

impl ResponseCmd {
    /// Run.
    pub fn run(&self, args: &DeckArgs) -> Result<(), CliError> {
        let deck = super::load_deck(args)?;
        let which = ContactModel::from_name(&self.model)
            .ok_or_else(|| CliError::Usage(format!("unknown model `{}`", self.model)))?;
        let model = deck.validate_for(&[which])?;
        let freqs = self.freq.frequencies(model.frequency)?;
        if let Some(spec) = &self.positions {
            return self.run_positions(&deck, &model, which, &freqs, spec);
        }
        if self.json {
            stream::check_held_whole(
                "response --json",
                freqs.len(),
                RESPONSE_JSON_MAX_FREQUENCIES,
                "write --csv FILE instead (streamed), or use fewer frequencies",
            )?;
        }
        let table = !self.json && self.csv.is_none();
        let main: &[&str] = match which {
            ContactModel::TwoPoint => &["pa_n", "pb_n", "qxa_n", "qxb_n", "phi_rad", "w_w"],
            _ => &["p_n", "qx_n", "qy_n", "r_theta_m", "phi_rad", "w_w"],
        };
        let mut csv = match &self.csv {
            Some(path) => {
                let mut f = AtomicFile::create(path)?;
                f.write_bytes(CSV_HEADER.as_bytes())?;
                Some(f)
            }
            None => None,
        };
        if table {
            outln!(
                "# {} model; magnitudes of the combined response (Delta + psi); W' verdict",
                which.name()
            )?;
            out!("{:>10}", "freq_hz")?;
            for k in main {
                out!(" {k:>12}")?;
            }
            outln!(" {:>11}", "verdict")?;
        }
        // JSON needs the whole grid: one block (refused above its limit, above)
        let block = if self.json {
            freqs.len()
        } else {
            BLOCK_FREQUENCIES
        };
        let mut whole: Option<ResponseSet> = None;
        stream::response_blocks(&model, which, &freqs, block, |set| {
            if let Some(f) = csv.as_mut() {
                let e = f.write_error();
                set.write_csv_rows(f).map_err(e)?;
            }
            if table {
                let comb = set.combined();
                for (i, f) in set.freqs.iter().enumerate() {
                    out!("{f:>10.1}")?;
                    for k in main {
                        out!(" {:>12.4e}", comb[k][i].norm())?;
                    }
                    outln!(" {:>11}", Verdict::of(comb["w_w"][i]).name())?;
                }
            }
            if self.json {
                whole = Some(set);
            }
            Ok(())
        })?;
        if let Some(f) = csv {
            f.commit()?;
        }
        if self.json {
            let set = match whole {
                Some(s) => s,
                None => compute(&model, which, &freqs)?,
            };
            let v = wheelrail_io::outputs::response_json(&deck, &model, &set);
            outln!("{}", wheelrail_io::outputs::json_string(&v)?)?;
        }
        Ok(())
    }

    /// `--positions`: the response at each position in the bay and the bay average of Re W′.
    fn run_positions(
        &self,
        deck: &wheelrail_io::Deck,
        model: &wheelrail::Model,
        which: ContactModel,
        freqs: &[f64],
        spec: &str,
    ) -> Result<(), CliError> {
        use wheelrail_io::outputs::positions as pos;
        let xs = pos::parse_positions(spec, model.layout.spacing_m).map_err(CliError::Usage)?;
        let set = pos::compute_positions(model, which, freqs, &xs)?;
        if let Some(path) = &self.csv {
            wheelrail_io::write::write_atomic(path, pos::positions_csv(&set).as_bytes())?;
        }
        if self.json {
            let v = pos::positions_json(deck, model, &set);
            outln!("{}", wheelrail_io::outputs::json_string(&v)?)?;
        } else if self.csv.is_none() {
            outln!(
                "# {} model; |W'| (W) of the combined response at each position in the bay (m); bay average of Re W'",
                which.name()
            )?;
            outln!("# {}", pos::QUASI_STATIC)?;
            out!("{:>10}", "freq_hz")?;
            for x in &set.positions_m {
                out!(" {:>11}", format!("x={x:.4}"))?;
            }
            outln!(" {:>13} {:>7}", "bay_re_w_w", "verdict")?;
            for (n, f) in set.freqs.iter().enumerate() {
                out!("{f:>10.1}")?;
                for s in &set.responses {
                    out!(" {:>11.3e}", s["w_w"][n].norm())?;
                }
                let w = set.bay_average_re_w_w[n];
                outln!(" {:>13.4e} {:>7}", w, pos::bay_verdict(w))?;
            }
        }
        Ok(())
    }
}
