//! `wheelrail`: the command line of the conformal wheel–rail contact model.
//!
//! A thin layer: parse arguments, build the validated model from the deck, call the
//! physics core, write the results. One module per command in `commands/`.

mod commands;
mod output;

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Args, Parser, Subcommand};

/// Linearised dynamics of a wheel rolling on a rail with closely conformal contact
/// (Bhaskar, Johnson, Wood & Woodhouse 1997), forced by a railhead ripple.
#[derive(Parser, Debug)]
#[command(name = "wheelrail", version, about, long_about = None)]
struct Cli {
    #[command(flatten)]
    deck: DeckArgs,
    #[command(subcommand)]
    command: Command,
}

/// Deck selection, common to every command.
#[derive(Args, Debug, Clone, Default)]
pub struct DeckArgs {
    /// Read the deck from this TOML file (keys not given keep the reference state).
    #[arg(long, global = true, value_name = "FILE")]
    pub deck: Option<PathBuf>,
    /// Apply a named preset before the deck file (`paper-1997`: Hertz compliance 2, size-only load term).
    #[arg(long, global = true, value_name = "NAME")]
    pub preset: Option<String>,
    /// Override one deck key, e.g. `--set contact.conformity=21` (repeatable; applied last).
    #[arg(long = "set", global = true, value_name = "KEY=VALUE")]
    pub set: Vec<String>,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Print the fully resolved deck (every key with unit and meaning).
    Deck(commands::deck::DeckCmd),
    /// Conformal geometry, Hertz contact and Kalker coefficients of the deck.
    Contact(commands::contact::ContactCmd),
    /// Rail receptances H22, H33, H44, H24 at the railhead over a frequency grid.
    Receptance(commands::receptance::ReceptanceCmd),
    /// Steady creep forces and the linearised contact law at one frequency.
    Creep(commands::creep::CreepCmd),
    /// Forced response of the closed loop to the railhead ripple (Delta, psi).
    Response(commands::response::ResponseCmd),
    /// Two-point wear matrix: eigenvalues and eigenvector ratios over frequency.
    WearModes(commands::wear_modes::WearModesCmd),
    /// Stability of the closed loop (argument principle on det A), optionally over a sweep.
    Stability(commands::stability::StabilityCmd),
    /// Regenerate every figure of Part 2 (SVG, PNG, CSV) and the report DIR/index.html.
    Reproduce(commands::reproduce::ReproduceCmd),
    /// Vary deck keys over a grid (parallel, resumable, shardable); `sweep merge DIR` joins shards.
    Sweep(commands::sweep::SweepCmd),
    /// Exact rolling contact of the deck (Kalker's 3-D theory): coefficients, forces, Jacobian, traction and stick/slip map.
    RollingContact(commands::rolling_contact::RollingContactCmd),
    /// Nonlinear wheel pass in the time domain over the deck's ripple (issue 13).
    Simulate(commands::simulate::SimulateCmd),
    /// Corrugation growth over many passes, resumable (`--out DIR`; issue 13).
    Corrugate(commands::corrugate::CorrugateCmd),
    /// Serve the model live in the browser: sliders, Fig 2 panels, the growth map, and a JSON API.
    Explore(commands::explore::ExploreCmd),
}

/// The error of every command: the I/O boundary's one error type, with its exit code
/// (2 for bad input, 1 for a failed computation or file).
pub type CliError = wheelrail_io::Error;

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        // --help and --version go to stdout, through the same error handling
        Err(e) if !e.use_stderr() => {
            let text = e.render();
            let r = if std::io::IsTerminal::is_terminal(&std::io::stdout()) {
                output::out!("{}", text.ansi())
            } else {
                output::out!("{text}")
            };
            let r = r.and_then(|()| output::flush_stdout());
            return exit_code(r);
        }
        Err(e) => e.exit(),
    };
    let result = match &cli.command {
        Command::Deck(c) => c.run(&cli.deck),
        Command::Contact(c) => c.run(&cli.deck),
        Command::Receptance(c) => c.run(&cli.deck),
        Command::Creep(c) => c.run(&cli.deck),
        Command::Response(c) => c.run(&cli.deck),
        Command::WearModes(c) => c.run(&cli.deck),
        Command::Stability(c) => c.run(&cli.deck),
        Command::Reproduce(c) => c.run(&cli.deck),
        Command::Sweep(c) => c.run(&cli.deck),
        Command::RollingContact(c) => c.run(&cli.deck),
        Command::Simulate(c) => c.run(&cli.deck),
        Command::Corrugate(c) => c.run(&cli.deck),
        Command::Explore(c) => c.run(&cli.deck),
    };
    exit_code(result.and_then(|()| output::flush_stdout()))
}

/// Report the outcome: exit 0, 2 for bad input, 1 for a failed computation or output; a
/// broken stdout pipe is a quiet exit 0 (`output`).
fn exit_code(result: Result<(), CliError>) -> ExitCode {
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(CliError::Stdout(e)) if e.kind() == std::io::ErrorKind::BrokenPipe => ExitCode::SUCCESS,
        Err(e) => {
            output::errln!("error: {e}");
            ExitCode::from(e.exit_code())
        }
    }
}
