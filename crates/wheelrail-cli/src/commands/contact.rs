//! `wheelrail contact`.

use crate::{CliError, DeckArgs};

/// Placeholder until the physics lands.
#[derive(clap::Args, Debug)]
pub struct ContactCmd {
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

impl ContactCmd {
    /// Run.
    pub fn run(&self, args: &DeckArgs) -> Result<(), CliError> {
        let _ = (self.json, super::load_deck(args)?);
        Err(CliError::Run("not implemented yet".into()))
    }
}
