//! `wheelrail receptance`: rail receptances at the railhead reference point R.

use wheelrail::track::receptance::{RailReceptance, Track};
use wheelrail_io::write::{write_atomic, Table};

use super::FreqArgs;
use crate::output::outln;
use crate::{CliError, DeckArgs};

/// Rail receptances H22 (m/N), H33 (m/N), H44 (rad/(N m)), H24 (m/(N m)) over a frequency grid.
#[derive(clap::Args, Debug)]
pub struct ReceptanceCmd {
    #[command(flatten)]
    freq: FreqArgs,
    /// Print JSON: {"frequency_hz": [...], "H22": [[re, im], ...], "H33", "H44", "H24"}.
    #[arg(long)]
    json: bool,
    /// Write a CSV table (one row per frequency, units in the header), atomically.
    #[arg(long, value_name = "FILE")]
    csv: Option<std::path::PathBuf>,
}

/// Receptances over a grid.
impl ReceptanceCmd {
    /// Run.
    pub fn run(&self, args: &DeckArgs) -> Result<(), CliError> {
        let deck = super::load_deck(args)?;
        let model = deck.validate()?;
        let freqs = self.freq.frequencies(model.frequency)?;
        let track = Track::new(&model)?;
        let rs = wheelrail_io::outputs::receptance::layout_receptances(&model, &track, &freqs)?;
        let pick = |f: fn(&RailReceptance) -> wheelrail::Complex64| -> Vec<wheelrail::Complex64> {
            rs.iter().map(f).collect()
        };
        let (h22, h33, h44, h24) = (
            pick(|r| r.h22),
            pick(|r| r.h33),
            pick(|r| r.h44),
            pick(|r| r.h24),
        );
        if let Some(path) = &self.csv {
            let mut t = Table {
                columns: [
                    "frequency_hz",
                    "h22_re_m_per_n",
                    "h22_im_m_per_n",
                    "h33_re_m_per_n",
                    "h33_im_m_per_n",
                    "h44_re_rad_per_n_m",
                    "h44_im_rad_per_n_m",
                    "h24_re_m_per_n_m",
                    "h24_im_m_per_n_m",
                ]
                .iter()
                .map(|s| s.to_string())
                .collect(),
                rows: Vec::with_capacity(freqs.len()),
            };
            for (i, f) in freqs.iter().enumerate() {
                t.rows.push(vec![
                    *f, h22[i].re, h22[i].im, h33[i].re, h33[i].im, h44[i].re, h44[i].im,
                    h24[i].re, h24[i].im,
                ]);
            }
            write_atomic(path, t.to_csv().as_bytes()).map_err(CliError::file("write", path))?;
        }
        let cut_lat = track.lateral_cut_on_frequencies_hz();
        if self.json {
            let v = wheelrail_io::outputs::receptance::receptance_json_layout(
                &model, &track, &freqs, &rs,
            )?;
            outln!("{}", wheelrail_io::outputs::json_string(&v)?)?;
        } else if self.csv.is_none() {
            outln!(
                "# web stiffness factor c_w = {:.4}; lateral/torsional cut-ons (Hz): {}",
                track.web_factor(),
                cut_lat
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
            for (i, f) in freqs.iter().enumerate() {
                outln!(
                    "{:>12.2} {:>14.4e} {:>14.4e} {:>16.4e} {:>16.4e}",
                    f,
                    h22[i].norm(),
                    h33[i].norm(),
                    h44[i].norm(),
                    h24[i].norm()
                )?;
            }
        }
        Ok(())
    }
}
