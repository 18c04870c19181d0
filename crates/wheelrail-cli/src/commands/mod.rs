//! One module per command.

pub mod contact;
pub mod corrugate;
pub mod creep;
pub mod deck;
pub mod explore;
pub mod receptance;
pub mod reproduce;
pub mod response;
pub mod rolling_contact;
pub mod simulate;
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
    // valid values that look like a unit slip: a warning on stderr, never in an output
    for w in deck.unit_slip_warnings() {
        crate::output::errln!("warning: {w}");
    }
    Ok(deck)
}

/// Frequency-grid arguments shared by the frequency-domain commands.
#[derive(clap::Args, Debug, Clone, Default)]
pub struct FreqArgs {
    /// Frequency grid START:STOP:N in Hz, or an explicit list F1,F2,... (e.g. 100,500,1650)
    /// (default: the deck's `[frequency]` table).
    // hyphen values accepted, so that `--freq -10:2500:10` reaches the range check
    #[arg(
        long,
        value_name = "START:STOP:N|F1,F2,...",
        allow_hyphen_values = true
    )]
    pub freq: Option<String>,
    /// Linear spacing instead of logarithmic.
    #[arg(long)]
    pub freq_linear: bool,
}

impl FreqArgs {
    /// The frequencies (Hz): an explicit `--freq F1,F2,...` list as given, else the grid of
    /// [`FreqArgs::grid`].
    pub fn frequencies(&self, deck_grid: FrequencyGrid) -> Result<Vec<f64>, CliError> {
        if let Some(list) = self
            .freq
            .as_deref()
            .and_then(wheelrail_io::deck::parse_freq_list)
        {
            if self.freq_linear {
                return Err(CliError::Usage(
                    "--freq-linear applies to a START:STOP:N grid or the deck's, not to a list of frequencies".into(),
                ));
            }
            return list.map_err(CliError::Usage);
        }
        Ok(self.grid(deck_grid)?.frequencies_hz())
    }

    /// The grid: the deck's, overridden by `--freq` and `--freq-linear`.
    pub fn grid(&self, deck_grid: FrequencyGrid) -> Result<FrequencyGrid, CliError> {
        let mut g = deck_grid;
        if let Some(spec) = &self.freq {
            g = wheelrail_io::deck::parse_freq_grid(spec, g).map_err(CliError::Usage)?;
        }
        if self.freq_linear {
            g.spacing = Spacing::Linear;
        }
        Ok(g)
    }
}
