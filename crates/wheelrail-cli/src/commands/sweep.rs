//! `wheelrail sweep`: deck keys varied over a grid, for any model, over a frequency grid;
//! parallel, deterministic, resumable, shardable (`wheelrail_io::sweep`).

use std::path::PathBuf;

use serde_json::json;
use wheelrail::case::ContactModel;
use wheelrail_io::outputs::stream::{self, SWEEP_MAX_FREQUENCIES};
use wheelrail_io::outputs::sweep_rows;
use wheelrail_io::sweep::{self, RunOptions, Shard, SweepPlan, Vary};

use super::FreqArgs;
use crate::output::errln;
use crate::{CliError, DeckArgs};

/// Sweep deck keys over a grid; `wheelrail sweep merge DIR` joins the chunks (and shards).
///
/// The size is stated on standard error before the run; more than 1000000 cases need
/// `--yes`, more than 100000000 are refused. Each case's rows are held until its chunk is
/// written (about 3 kB per frequency and case): at most 100000 frequencies.
#[derive(clap::Args, Debug)]
#[command(
    args_conflicts_with_subcommands = true,
    after_help = "Size and memory: the size (cases × frequencies) is stated on standard error before the run (unless --quiet); more than 1000000 cases need --yes, more than 100000000 are refused. Each case's rows are held until its chunk is written (about 3 kB per frequency and case): at most 100000 frequencies. Threads: at most 8 per core."
)]
pub struct SweepCmd {
    #[command(subcommand)]
    merge: Option<SweepSub>,
    /// A varied key: KEY=START:STOP:N (linear), KEY=log:START:STOP:N, or KEY=v1,v2,...
    /// (repeatable: the first varies slowest).
    #[arg(long, value_name = "KEY=GRID")]
    vary: Vec<String>,
    /// Contact model.
    #[arg(long, default_value = "high-spin", value_parser = ["low-spin", "high-spin", "two-point", "exact"])]
    model: String,
    #[command(flatten)]
    freq: FreqArgs,
    /// Output directory (chunks, manifest sweep.json, merged sweep.csv).
    #[arg(long, default_value = "sweep-out")]
    out: PathBuf,
    /// Worker threads (default: all cores; at most 8 per core, more are capped with a
    /// warning).
    #[arg(long)]
    threads: Option<usize>,
    /// No progress bar, and no statement of the size before the run.
    #[arg(long)]
    quiet: bool,
    /// Run only chunks c with c mod N = K (0 ≤ K < N), for a job array: --shard K/N.
    #[arg(long, value_name = "K/N")]
    shard: Option<String>,
    /// Cases per chunk file.
    #[arg(long, default_value_t = sweep::DEFAULT_CHUNK_SIZE)]
    chunk_size: usize,
    /// Only these quantities (comma separated), e.g. w_w,r_theta_m; default: all.
    #[arg(long, value_delimiter = ',')]
    quantity: Vec<String>,
    /// Replace a different sweep found in the directory (or an edited manifest: the
    /// chunks of this sweep are kept).
    #[arg(long)]
    force: bool,
    /// Run a sweep of more than 1000000 cases (refused without it; at most 100000000 cases
    /// in any case). The size is stated on standard error before the run.
    #[arg(long)]
    yes: bool,
}

#[derive(clap::Subcommand, Debug)]
enum SweepSub {
    /// Join the chunks of one or more sweep directories (shards) into DIR/sweep.csv.
    Merge {
        /// The sweep directory (the merged CSV goes here).
        dir: PathBuf,
        /// Further directories holding shards of the same sweep.
        #[arg(long = "with")]
        with: Vec<PathBuf>,
        /// Also write a Parquet file (needs the `parquet` cargo feature).
        #[arg(long, value_name = "FILE")]
        parquet: Option<PathBuf>,
    },
}

impl SweepCmd {
    /// Run.
    pub fn run(&self, args: &DeckArgs) -> Result<(), CliError> {
        if let Some(SweepSub::Merge { dir, with, parquet }) = &self.merge {
            let mut dirs = vec![dir.clone()];
            dirs.extend(with.iter().cloned());
            let out = dir.join(sweep::MERGED_CSV);
            let s = sweep::merge(&dirs, &out)?;
            if let Some(p) = parquet {
                #[cfg(feature = "parquet")]
                {
                    sweep::merge_parquet(&dirs, p)?;
                }
                #[cfg(not(feature = "parquet"))]
                {
                    return Err(CliError::Usage(format!(
                        "--parquet {}: this build has no Parquet support; rebuild with `cargo build --release --features parquet`",
                        p.display()
                    )));
                }
            }
            errln!("{s}");
            return Ok(());
        }
        if self.vary.is_empty() {
            return Err(CliError::Usage("sweep needs at least one --vary KEY=GRID, e.g. --vary contact.conformity=20:100:81".into()));
        }
        let which = ContactModel::from_name(&self.model)
            .ok_or_else(|| CliError::Usage(format!("unknown model `{}`", self.model)))?;
        let mut base = wheelrail_io::Deck::new();
        if let Some(p) = &args.preset {
            base.apply_preset(p)?;
        }
        if let Some(f) = &args.deck {
            base.apply_file(f)?;
        }
        let m0 = base.validate()?;
        // the fixed part of every case (the varied keys are checked per case)
        let mut fixed = base.clone();
        for s in &args.set {
            fixed.apply_set(s)?;
        }
        for w in fixed.unit_slip_warnings() {
            errln!("warning: {w}");
        }
        if which == ContactModel::TwoPoint {
            fixed.validate_two_point()?;
        }
        let varies = self
            .vary
            .iter()
            .map(|v| Vary::parse(v))
            .collect::<Result<Vec<_>, _>>()?;
        let axis = self.freq.axis(m0.frequency)?;
        stream::check_held_whole(
            "a sweep case",
            axis.len(),
            SWEEP_MAX_FREQUENCIES,
            "use fewer frequencies (each case's rows are held until its chunk is written)",
        )?;
        let plan = SweepPlan::new(
            which.name(),
            args.set.clone(),
            varies,
            axis,
            self.chunk_size,
        )?;
        let shard = match &self.shard {
            Some(s) => Some(s.parse::<Shard>()?),
            None => None,
        };
        let freqs = plan.frequencies_hz();
        if !self.quantity.is_empty() {
            // refuse unknown quantity names before any work (they would give no rows)
            let (_, m) = plan.case_deck(&base, 0)?;
            let known = wheelrail_io::outputs::compute(&m, which, &freqs[..1])?.combined();
            for q in &self.quantity {
                if !known.contains_key(q.as_str()) {
                    return Err(CliError::Usage(format!(
                        "--quantity {q}: not a quantity of the {} model; known: {}",
                        which.name(),
                        known.keys().copied().collect::<Vec<_>>().join(", ")
                    )));
                }
            }
        }
        plan.check_size(self.yes)?;
        if !self.quiet {
            errln!("sweep: {}", plan.describe_size());
        }
        let threads = sweep::thread_count(self.threads)?;
        if let Some(w) = &threads.capped {
            errln!("warning: {w}");
        }
        let opts = RunOptions {
            shard,
            threads: Some(threads.threads),
            progress: !self.quiet,
            force: self.force,
        };
        let summary = sweep::run(&plan, &base, &self.out, &opts, |case| {
            let (_, model) = plan.case_deck(&base, case.index)?;
            Ok(sweep_rows(
                case.index,
                &model,
                which,
                &freqs,
                &self.quantity,
            )?)
        })?;
        if shard.is_none() {
            sweep::merge_dir(&self.out)?;
        }
        let v = json!({
            "cases": summary.cases, "chunks": summary.chunks, "chunks_skipped": summary.chunks_skipped,
            "chunks_written": summary.chunks_written, "cases_solved": summary.cases_solved,
            "dir": self.out.display().to_string(),
        });
        errln!("{v}");
        Ok(())
    }
}
