//! Sweeps: running.

use crate::deck::Deck;
use rayon::prelude::*;
use std::ops::Range;
use std::path::Path;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Mutex;

use super::*;

/// Options of [`run`].
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct RunOptions {
    /// Run only this shard's chunks (all chunks when `None`).
    pub shard: Option<Shard>,
    /// Worker threads (≥ 1); `None` = all available cores. More than
    /// [`MAX_THREADS_PER_CORE`] per core are capped ([`thread_count`]).
    pub threads: Option<usize>,
    /// Show a progress bar on stderr (only if stderr is a terminal).
    pub progress: bool,
    /// Replace a different sweep: if the directory's manifest is another sweep's (or
    /// unreadable), delete its chunk files and merged CSV and start this sweep. Without
    /// it, that is an error. A directory already holding this sweep is resumed either
    /// way (force never discards this sweep's finished chunks).
    pub force: bool,
}

/// What [`run`] did.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct RunSummary {
    /// Cases in the sweep.
    pub cases: usize,
    /// Chunks in the sweep.
    pub chunks: usize,
    /// Chunks of this shard (all chunks without a shard).
    pub chunks_in_shard: usize,
    /// Chunks found complete and skipped.
    pub chunks_skipped: usize,
    /// Chunks found present but incomplete or damaged, and recomputed.
    pub chunks_replaced: usize,
    /// Chunks written by this run (replaced ones included).
    pub chunks_written: usize,
    /// Calls of the solver.
    pub cases_solved: usize,
}

/// Most worker threads per core: a sweep's cases are independent and CPU-bound, so more
/// threads than cores only add memory and scheduling (issue 16 item 4: 100 000 threads
/// asked for 2 cases ran for 11 minutes). 8 per core leaves room for a machine whose
/// cores are shared or hyper-threaded.
pub const MAX_THREADS_PER_CORE: usize = 8;

/// The worker threads of a run.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ThreadCount {
    /// Threads to start.
    pub threads: usize,
    /// When the request was capped, the message saying so (for standard error).
    pub capped: Option<String>,
}

/// The threads for a request: `None` → the available cores; `Some(0)` → an error; more
/// than [`MAX_THREADS_PER_CORE`] × cores → that cap, with a message.
pub fn thread_count(requested: Option<usize>) -> Result<ThreadCount, SweepError> {
    let cores = std::thread::available_parallelism()
        .map(|n| n.get())
        .unwrap_or(1);
    let cap = cores.saturating_mul(MAX_THREADS_PER_CORE);
    match requested {
        Some(0) => Err(SweepError::Invalid(
            "--threads 0: the number of threads must be at least 1".into(),
        )),
        None => Ok(ThreadCount {
            threads: cores,
            capped: None,
        }),
        Some(n) if n > cap => Ok(ThreadCount {
            threads: cap,
            capped: Some(format!(
                "--threads {n} is more than {MAX_THREADS_PER_CORE} per core: using {cap} ({cores} cores × {MAX_THREADS_PER_CORE})"
            )),
        }),
        Some(n) => Ok(ThreadCount {
            threads: n,
            capped: None,
        }),
    }
}

pub(super) struct ChunkSlot {
    index: usize,
    cases: Range<usize>,
    parts: Vec<Option<(String, usize)>>,
    remaining: usize,
}

/// Solve the cases of `plan` on `base` and write them, chunk by chunk, into `dir`.
///
/// - Every case deck is validated before any solving; the first invalid case (lowest
///   index) is reported.
/// - `dir/sweep.json` is created, or checked to be this sweep's (else
///   [`SweepError::Mismatch`], unless `opts.force`).
/// - Complete chunks of the selected shard are skipped; the others are solved in
///   parallel over cases on a local rayon pool of `opts.threads` threads, roughly in
///   case order. `solve` may itself use rayon (e.g. over frequencies): it runs inside
///   the same pool. A chunk is written as soon as all its cases are solved.
/// - Output does not depend on the number of threads or their timing.
/// - A solver error or panic stops the run (no new case starts) and is returned as
///   [`SweepError::Solve`] naming the case and its values; chunks already written stay.
pub fn run<F>(
    plan: &SweepPlan,
    base: &Deck,
    dir: &Path,
    opts: &RunOptions,
    solve: F,
) -> Result<RunSummary, SweepError>
where
    F: Fn(&Case) -> Result<Vec<Row>, SolveError> + Sync,
{
    run_dyn(plan, base, dir, opts, &solve)
}

/// The body of [`run`], compiled once: `run` is generic over the solver closure, and each
/// closure would otherwise instantiate the whole engine (its rayon pool, chunk writing and
/// progress bar) in the calling crate; one dynamic call per case costs nothing beside a
/// case's solve.
fn run_dyn(
    plan: &SweepPlan,
    base: &Deck,
    dir: &Path,
    opts: &RunOptions,
    solve: &(dyn Fn(&Case) -> Result<Vec<Row>, SolveError> + Sync),
) -> Result<RunSummary, SweepError> {
    plan.validate()?;
    plan.check_size(true)?;
    let threads = thread_count(opts.threads)?.threads;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .thread_name(|i| format!("wheelrail-sweep-{i}"))
        .build()
        .map_err(|e| SweepError::Invalid(format!("cannot start {threads} threads: {e}")))?;

    let n_cases = plan.n_cases();
    let bad_case = pool.install(|| {
        (0..n_cases)
            .into_par_iter()
            .find_map_first(|i| plan.case_deck(base, i).err())
    });
    if let Some(e) = bad_case {
        return Err(e.into());
    }

    let manifest = Manifest::new(plan, base)?;
    prepare_dir(dir, &manifest, opts.force)?;
    let fp = manifest.fingerprint.as_str();

    let selected = plan.chunks_for(opts.shard);
    let mut summary = RunSummary {
        cases: n_cases,
        chunks: plan.n_chunks(),
        chunks_in_shard: selected.len(),
        ..RunSummary::default()
    };
    let statuses: Vec<ChunkStatus> = pool.install(|| {
        selected
            .par_iter()
            .map(|&c| chunk_status(dir, plan, fp, c))
            .collect()
    });
    let mut slots = Vec::new();
    for (&c, st) in selected.iter().zip(&statuses) {
        match st {
            ChunkStatus::Complete => summary.chunks_skipped += 1,
            ChunkStatus::Missing | ChunkStatus::Invalid(_) => {
                if matches!(st, ChunkStatus::Invalid(_)) {
                    summary.chunks_replaced += 1;
                }
                let cases = plan.chunk_cases(c);
                slots.push(Mutex::new(ChunkSlot {
                    index: c,
                    parts: vec![None; cases.len()],
                    remaining: cases.len(),
                    cases,
                }));
            }
        }
    }
    // (slot index, case index) of every case to solve, in case order.
    let work: Vec<(usize, usize)> = slots
        .iter()
        .enumerate()
        .flat_map(|(s, slot)| {
            let r = slot.lock().map(|g| g.cases.clone()).unwrap_or(0..0);
            r.map(move |i| (s, i))
        })
        .collect();

    let bar = progress_bar(opts.progress, work.len());
    let failed = AtomicBool::new(false);
    let solved = AtomicUsize::new(0);
    let written = AtomicUsize::new(0);
    let errors: Mutex<Vec<SweepError>> = Mutex::new(Vec::new());
    let header = plan.csv_header();
    let record = |e: SweepError| {
        failed.store(true, Ordering::SeqCst);
        if let Ok(mut v) = errors.lock() {
            v.push(e);
        }
    };

    pool.install(|| {
        work.iter().par_bridge().for_each(|&(s, i)| {
            if failed.load(Ordering::SeqCst) {
                return;
            }
            let Some(case) = plan.case(i) else {
                return;
            };
            solved.fetch_add(1, Ordering::SeqCst);
            let outcome = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| solve(&case)))
                .unwrap_or_else(|p| Err(format!("the solver panicked: {}", panic_text(&p)).into()))
                .and_then(|rows| case_lines(&case, &rows).map_err(SolveError::from));
            let part = match outcome {
                Ok(p) => p,
                Err(source) => {
                    record(SweepError::Solve {
                        case: i,
                        values: case.describe(),
                        source,
                    });
                    return;
                }
            };
            if let Some(b) = &bar {
                b.inc(1);
            }
            let finished = match slots[s].lock() {
                Ok(mut g) => {
                    let k = i - g.cases.start;
                    if g.parts[k].is_none() {
                        g.parts[k] = Some(part);
                        g.remaining -= 1;
                    }
                    if g.remaining == 0 {
                        let parts = std::mem::take(&mut g.parts);
                        Some((g.index, g.cases.clone(), parts))
                    } else {
                        None
                    }
                }
                Err(_) => None,
            };
            if let Some((c, cases, parts)) = finished {
                let mut text = header.clone();
                let mut rows = 0;
                for (lines, n) in parts.into_iter().flatten() {
                    text.push_str(&lines);
                    rows += n;
                }
                let footer = chunk_footer(c, &cases, rows, text.as_bytes(), fp);
                text.push_str(&footer);
                match write_file_atomic(&chunk_path(dir, c), text.as_bytes()) {
                    Ok(()) => {
                        let w = written.fetch_add(1, Ordering::SeqCst) + 1;
                        if let Some(b) = &bar {
                            b.set_message(format!("{w} chunks written"));
                        }
                    }
                    Err(e) => record(e),
                }
            }
        });
    });
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    summary.cases_solved = solved.load(Ordering::SeqCst);
    summary.chunks_written = written.load(Ordering::SeqCst);

    let mut errors = errors.into_inner().unwrap_or_default();
    if !errors.is_empty() {
        // Report the failing case with the lowest index (then any I/O error).
        errors.sort_by_key(|e| match e {
            SweepError::Solve { case, .. } => (0, *case),
            _ => (1, 0),
        });
        return Err(errors.swap_remove(0));
    }
    Ok(summary)
}

pub(super) fn panic_text(p: &Box<dyn std::any::Any + Send>) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = p.downcast_ref::<String>() {
        s.clone()
    } else {
        "(no message)".into()
    }
}

pub(super) fn progress_bar(wanted: bool, len: usize) -> Option<indicatif::ProgressBar> {
    use std::io::IsTerminal;
    if !wanted || !std::io::stderr().is_terminal() || len == 0 {
        return None;
    }
    let bar = indicatif::ProgressBar::with_draw_target(
        Some(len as u64),
        indicatif::ProgressDrawTarget::stderr(),
    );
    if let Ok(style) = indicatif::ProgressStyle::with_template(
        "{spinner} [{elapsed_precise}] {wide_bar} {pos}/{len} cases, eta {eta} {msg}",
    ) {
        bar.set_style(style);
    }
    Some(bar)
}
