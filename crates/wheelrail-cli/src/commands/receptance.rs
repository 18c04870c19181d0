//! `wheelrail receptance`: rail receptances at the railhead reference point R.

use wheelrail::track::receptance::{RailReceptance, Track};
use wheelrail_io::outputs::receptance::layout_receptances;
use wheelrail_io::outputs::stream::{self, BLOCK_FREQUENCIES, IN_MEMORY_MAX_FREQUENCIES};
use wheelrail_io::write::{AtomicFile, Table};

use super::FreqArgs;
use crate::output::outln;
use crate::{CliError, DeckArgs};

/// Rail receptances H22 (m/N), H33 (m/N), H44 (rad/(N m)), H24 (m/(N m)) over a frequency grid.
#[derive(clap::Args, Debug)]
pub struct ReceptanceCmd {
    #[command(flatten)]
    freq: FreqArgs,
    /// Print JSON: {"frequency_hz": [...], "H22": [[re, im], ...], "H33", "H44", "H24"}
    /// (held in memory: about 1 kB per frequency; at most 1000000 frequencies).
    #[arg(long)]
    json: bool,
    /// Write a CSV table (one row per frequency, units in the header), atomically,
    /// streamed in blocks of 65536 frequencies (a FIFO or device is written directly).
    #[arg(long, value_name = "FILE")]
    csv: Option<std::path::PathBuf>,
}

/// The columns of `receptance --csv`.
const CSV_COLUMNS: [&str; 9] = [
    "frequency_hz",
    "h22_re_m_per_n",
    "h22_im_m_per_n",
    "h33_re_m_per_n",
    "h33_im_m_per_n",
    "h44_re_rad_per_n_m",
    "h44_im_rad_per_n_m",
    "h24_re_m_per_n_m",
    "h24_im_m_per_n_m",
];

/// Write the CSV lines of `rs` (one per frequency, [`CSV_COLUMNS`]).
fn write_rows(f: &mut AtomicFile, rs: &[RailReceptance]) -> Result<(), CliError> {
    for r in rs {
        f.write_bytes(
            Table::row(&[
                r.freq_hz, r.h22.re, r.h22.im, r.h33.re, r.h33.im, r.h44.re, r.h44.im, r.h24.re,
                r.h24.im,
            ])
            .as_bytes(),
        )?;
    }
    Ok(())
}

/// Receptances over a grid.
impl ReceptanceCmd {
    /// Run.
    pub fn run(&self, args: &DeckArgs) -> Result<(), CliError> {
        let deck = super::load_deck(args)?;
        let model = deck.validate()?;
        let freqs = self.freq.frequencies(model.frequency)?;
        if self.json {
            stream::check_held_whole(
                "receptance --json",
                freqs.len(),
                IN_MEMORY_MAX_FREQUENCIES,
                "write --csv FILE instead (streamed), or use fewer frequencies",
            )?;
        }
        let track = Track::new(&model)?;
        let table = !self.json && self.csv.is_none();
        let mut csv = match &self.csv {
            Some(path) => {
                let mut f = AtomicFile::create(path)?;
                let t = Table {
                    columns: CSV_COLUMNS.iter().map(|s| s.to_string()).collect(),
                    rows: Vec::new(),
                };
                f.write_bytes(t.header().as_bytes())?;
                Some(f)
            }
            None => None,
        };
        if self.json {
            // the JSON needs the whole grid (refused above its limit, above)
            let rs = layout_receptances(&model, &track, &freqs)?;
            if let Some(mut f) = csv {
                write_rows(&mut f, &rs)?;
                f.commit()?;
            }
            let v = wheelrail_io::outputs::receptance::receptance_json_layout(
                &model, &track, &freqs, &rs,
            )?;
            outln!("{}", wheelrail_io::outputs::json_string(&v)?)?;
            return Ok(());
        }
        if table {
            outln!(
                "# web stiffness factor c_w = {:.4}; lateral/torsional cut-ons (Hz): {}",
                track.web_factor(),
                track
                    .lateral_cut_on_frequencies_hz()
                    .iter()
                    .map(|f| format!("{f:.1}"))
                    .collect::<Vec<_>>()
                    .join(", ")
            )?;
            let pp = wheelrail::track::layout::pinned_pinned_hz(&model)?;
            let lay = wheelrail_io::outputs::layout_json(&model);
            outln!(
                "# layout {} (spacing {} m, position {} m, moving load {}); pinned-pinned at the spacing: vertical {:.1} Hz, lateral {:.1} Hz",
                lay["support"].as_str().unwrap_or(""),
                model.layout.spacing_m,
                model.layout.position_m,
                model.layout.moving_load,
                pp.vertical_hz,
                pp.lateral_hz
            )?;
            outln!(
                "{:>12} {:>14} {:>14} {:>16} {:>16}",
                "freq_hz",
                "|H22| m/N",
                "|H33| m/N",
                "|H44| rad/(N m)",
                "|H24| m/(N m)"
            )?;
        }
        // streamed: one block of frequencies at a time (wheelrail_io::outputs::stream)
        for part in freqs.chunks(BLOCK_FREQUENCIES) {
            let rs = layout_receptances(&model, &track, part)?;
            if let Some(f) = csv.as_mut() {
                write_rows(f, &rs)?;
            }
            if table {
                for r in &rs {
                    outln!(
                        "{:>12.2} {:>14.4e} {:>14.4e} {:>16.4e} {:>16.4e}",
                        r.freq_hz,
                        r.h22.norm(),
                        r.h33.norm(),
                        r.h44.norm(),
                        r.h24.norm()
                    )?;
                }
            }
        }
        if let Some(f) = csv {
            f.commit()?;
        }
        Ok(())
    }
}
