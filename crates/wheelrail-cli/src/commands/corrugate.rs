//! `wheelrail corrugate --out DIR`: corrugation growth over many passes from the deck's
//! ripple and `[corrugate]` table (issue 13, `docs/model/time_domain.md` §8, §10.2);
//! resumable: a killed run restarted with the same arguments continues where it stopped.

use std::ops::ControlFlow;

use wheelrail_io::outputs::corrugate::prepare;
use wheelrail_io::outputs::simulate::MODELS;

use crate::output::outln;
use crate::{CliError, DeckArgs};

/// Corrugation growth over many passes (resumable).
#[derive(clap::Args, Debug)]
pub struct CorrugateCmd {
    /// Output directory (manifest.json, state.json, spectrum.csv, growth.csv).
    #[arg(long, value_name = "DIR")]
    out: std::path::PathBuf,
    /// Creep law in time (time_domain.md §3.5).
    #[arg(long, default_value = "full-slip", value_parser = MODELS.to_vec())]
    model: String,
}

impl CorrugateCmd {
    /// Run.
    pub fn run(&self, args: &DeckArgs) -> Result<(), CliError> {
        let deck = super::load_deck(args)?;
        let model = deck.validate()?;
        let run = prepare(&deck, &model, &self.model, &self.out)?;
        let bar = super::simulate::progress_bar();
        let mut progress = |done: u64, total: u64| {
            if let Some(b) = &bar {
                b.set_position((1000.0 * done as f64 / total.max(1) as f64) as u64);
            }
            ControlFlow::Continue(())
        };
        let out = run.run(&mut progress);
        if let Some(b) = &bar {
            b.finish_and_clear();
        }
        let out = out?;
        outln!(
            "# corrugate: {} of {} passes (resumed from {}); {}",
            out.passes_done,
            out.passes,
            out.resumed_from_pass,
            self.out.display()
        )?;
        outln!("{:>14} {:>18}", "band_centre_m", "growth_db_per_pass")?;
        for (c, g) in &out.growth_db_per_pass {
            outln!("{c:>14.4e} {g:>18.4e}")?;
        }
        Ok(())
    }
}
