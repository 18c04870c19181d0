//! `wheelrail wear-modes`: the two-point wear matrix P_ij(ω), its eigenvalues and
//! eigenvector ratios Δ_A:Δ_B (Part 2 eqs 3–5), modes tracked continuously.

use wheelrail_io::outputs::stream::{self, IN_MEMORY_MAX_FREQUENCIES};
pub use wheelrail_io::outputs::wear_modes as compute;

use super::FreqArgs;
use crate::output::outln;
use crate::{CliError, DeckArgs};

/// Two-point wear eigen-analysis over a frequency grid.
///
/// The modes are tracked continuously over the grid, held in memory (about 1.6 kB per
/// frequency): at most 1000000 frequencies.
#[derive(clap::Args, Debug)]
pub struct WearModesCmd {
    #[command(flatten)]
    freq: FreqArgs,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

impl WearModesCmd {
    /// Run.
    pub fn run(&self, args: &DeckArgs) -> Result<(), CliError> {
        let deck = super::load_deck(args)?;
        let model = deck.validate_two_point()?;
        let freqs = self.freq.frequencies(model.frequency)?;
        // the modes are tracked over the whole grid, in memory
        stream::check_held_whole(
            "wear-modes",
            freqs.len(),
            IN_MEMORY_MAX_FREQUENCIES,
            "use fewer frequencies, or several runs over parts of the range",
        )?;
        if self.json {
            let v = wheelrail_io::outputs::wear_modes_json(&model, &freqs)?;
            outln!("{}", wheelrail_io::outputs::json_string(&v)?)?;
        } else {
            let (_, ms) = compute(&model, &freqs)?;
            outln!("# two-point wear modes: eigenvalues (W/m) and eigenvector ratios Delta_A:Delta_B (magnitude, phase deg)")?;
            outln!(
                "{:>10} {:>12} {:>12} {:>9} {:>8} {:>12} {:>12} {:>9} {:>8}",
                "freq_hz",
                "Re l1",
                "Im l1",
                "|r1|",
                "ph1",
                "Re l2",
                "Im l2",
                "|r2|",
                "ph2"
            )?;
            for (f, m) in freqs.iter().zip(ms.iter()) {
                let [l1, l2] = m.eigenvalues;
                let [r1, r2] = m.ratios;
                outln!(
                    "{f:>10.1} {:>12.4e} {:>12.4e} {:>9.3} {:>8.1} {:>12.4e} {:>12.4e} {:>9.3} {:>8.1}",
                    l1.re, l1.im, r1.norm(), r1.arg().to_degrees(), l2.re, l2.im, r2.norm(), r2.arg().to_degrees()
                )?;
            }
        }
        Ok(())
    }
}
