//! `wheelrail receptance`.

use crate::{CliError, DeckArgs};

/// Placeholder until the physics lands.
#[derive(clap::Args, Debug)]
pub struct ReceptanceCmd {
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

impl ReceptanceCmd {
    /// Run.
    pub fn run(&self, args: &DeckArgs) -> Result<(), CliError> {
        let _ = (self.json, super::load_deck(args)?);
        Err(CliError::Run("not implemented yet".into()))
    }
}
