//! One module per command.

pub mod contact;
pub mod creep;
pub mod deck;
pub mod receptance;
pub mod reproduce;
pub mod response;
pub mod stability;
pub mod sweep;
pub mod wear_modes;

use wheelrail::params::{FrequencyGrid, Spacing};
use wheelrail_io::Deck;

use crate::{CliError, DeckArgs};

/// Build the deck from the reference state, the preset, the file and the overrides.
pub fn load_deck(args: &DeckArgs) -> Result<Deck, CliError> {
    let mut deck = Deck::new();
    if let Some(p) = &args.preset {
        deck.apply_preset(p)?;
    }
    if let Some(f) = &args.deck {
        deck.apply_file(f)?;
    }
    for s in &args.set {
        deck.apply_set(s)?;
    }
    Ok(deck)
}

/// Frequency-grid arguments shared by the frequency-domain commands.
#[derive(clap::Args, Debug, Clone, Default)]
pub struct FreqArgs {
    /// Frequency grid START:STOP:N in Hz (default: the deck's `[frequency]` table).
    #[arg(long, value_name = "START:STOP:N")]
    pub freq: Option<String>,
    /// Linear spacing instead of logarithmic.
    #[arg(long)]
    pub freq_linear: bool,
}

impl FreqArgs {
    /// The grid: the deck's, overridden by `--freq` and `--freq-linear`.
    pub fn grid(&self, deck_grid: FrequencyGrid) -> Result<FrequencyGrid, CliError> {
        let mut g = deck_grid;
        if let Some(spec) = &self.freq {
            let parts: Vec<&str> = spec.split(':').collect();
            let bad = |why: &str| {
                CliError::Usage(format!(
                    "--freq {spec}: {why}; expected START:STOP:N with 0 < START < STOP (Hz) and N ≥ 2, e.g. --freq 20:2500:500"
                ))
            };
            if parts.len() != 3 {
                return Err(bad("need three fields"));
            }
            let start: f64 = parts[0]
                .trim()
                .parse()
                .map_err(|_| bad("START is not a number"))?;
            let stop: f64 = parts[1]
                .trim()
                .parse()
                .map_err(|_| bad("STOP is not a number"))?;
            let n: usize = parts[2]
                .trim()
                .parse()
                .map_err(|_| bad("N is not a whole number"))?;
            if !(start.is_finite() && stop.is_finite() && start > 0.0 && stop > start) {
                return Err(bad("need 0 < START < STOP"));
            }
            if !(2..=10_000_000).contains(&n) {
                return Err(bad("N must be from 2 to 10000000"));
            }
            g.start_hz = start;
            g.stop_hz = stop;
            g.points = n;
        }
        if self.freq_linear {
            g.spacing = Spacing::Linear;
        }
        Ok(g)
    }
}
