//! Parameter sweeps: any deck keys varied over a grid, for any model, over a frequency
//! grid; parallel, deterministic, resumable after interruption, and shardable over the
//! machines of a cluster.
//!
//! # Pieces
//!
//! - [`Vary`]: one varied key and its values, parsed from `KEY=START:STOP:N` (linear),
//!   `KEY=log:START:STOP:N` (log spacing) or `KEY=v1,v2,...` (explicit list; names for
//!   choice keys). Every value is checked against the deck schema at parse time.
//! - [`FrequencyAxis`]: a grid `START:STOP:N` or a strictly increasing list of
//!   frequencies (`--freq 100,500,1650`, issue 11 §3).
//! - [`SweepPlan`]: the base `--set` overrides, the varied keys, the frequency axis, the
//!   model name and the chunk size. It is serialisable (serde, [`SweepPlan::to_json`])
//!   and indexable: [`SweepPlan::case`] decodes case `i` without building the list, and
//!   [`SweepPlan::case_deck`] builds and validates its deck. Cases are numbered in
//!   row-major order (the first varied key changes slowest).
//! - [`run`]: solves the cases of a plan in parallel (a local rayon pool) and writes
//!   the results in chunks of [`SweepPlan::chunk_size`] consecutive cases.
//! - [`merge`]: checks that every chunk is present and joins them into one tidy CSV.
//!
//! # Example
//!
//! ```
//! use wheelrail_io::sweep::{self, FrequencyAxis, Row, RunOptions, SweepPlan, Vary};
//! use wheelrail_io::Deck;
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! let base = Deck::new(); // the reference state, then preset and deck file
//! let plan = SweepPlan::new(
//!     "single-point",
//!     vec!["contact.friction=0.3".into()], // --set, applied first
//!     vec![
//!         Vary::parse("contact.conformity=20:100:5")?,
//!         Vary::parse("support.pad=soft,hard")?,
//!     ],
//!     FrequencyAxis::from_grid(&base.validate()?.frequency),
//!     sweep::DEFAULT_CHUNK_SIZE,
//! )?;
//! # let dir = std::env::temp_dir().join(format!("wheelrail-sweep-doc-{}", std::process::id()));
//! let freqs = plan.frequencies_hz();
//! let summary = sweep::run(&plan, &base, &dir, &RunOptions::default(), |case| {
//!     let (_deck, model) = plan.case_deck(&base, case.index)?;
//!     Ok(freqs
//!         .iter()
//!         .map(|&f| Row::new(case.index, f, "y", model.operating.conformity * f, 0.0))
//!         .collect())
//! })?;
//! assert_eq!(summary.cases, 10);
//! sweep::merge_dir(&dir)?; // DIR/sweep.csv
//! # std::fs::remove_dir_all(&dir)?;
//! # Ok(())
//! # }
//! ```
//!
//! # Directory layout and file formats
//!
//! ```text
//! DIR/sweep.json               manifest (see Manifest)
//! DIR/chunks/chunk-000000.csv  cases 0 .. chunk_size
//! DIR/chunks/chunk-000001.csv  cases chunk_size .. 2 chunk_size
//! DIR/sweep.csv                merged result (sweep merge)
//! ```
//!
//! **Manifest** (`sweep.json`, [`Manifest`]): `format` (`"wheelrail-sweep/1"`),
//! `program`, `version` (of wheelrail-io), `fingerprint`, `model`, `varied_keys`,
//! `cases`, `chunks`, `chunk_size`, `frequencies`, `columns`, `plan` (the whole
//! [`SweepPlan`], varied values included) and `base_deck` (the resolved base deck as
//! nested JSON, before the plan's `base_sets`) and `checksum`. The plan's `frequency` is
//! a grid `{"start_hz", "stop_hz", "points", "spacing"}` (as written before lists existed,
//! so the fingerprints of grid sweeps are unchanged) or a list `{"list_hz": [...]}`. The **fingerprint** is
//! `fnv1a64:` + 16 hex digits of the 64-bit FNV-1a hash of the canonical JSON (object
//! keys sorted, no white space) of `{"format", "plan", "base_deck"}`. The program
//! version is recorded but not fingerprinted. The **checksum** is the same hash of the
//! canonical JSON of every other field of the manifest. A manifest is checked as a whole
//! when it is read: derived fields against the plan, the fingerprint against the plan
//! and base deck, the checksum against the rest; an edit is reported as
//! [`SweepError::ManifestEdited`] saying what differs (a re-run with `--force` rewrites
//! the manifest and keeps the chunks of that sweep).
//!
//! **Rows** (chunks and merged file): the header
//! `case,<varied key>...,frequency_hz,quantity,re,im,magnitude,phase_deg`, one column
//! per varied key named by the key itself (so its unit is in the name), then one line
//! per [`Row`]. Varied values are written as in the plan (shortest round-trip decimal
//! for numbers, bare names for choices); numbers in `{:e}` form (shortest round-trip).
//! `re`, `im` and `magnitude` carry the unit of the quantity (the quantity's name
//! should say it), `phase_deg` is `atan2(im, re)` in degrees. Order: by case, then in
//! the order the solver produced the rows.
//!
//! **Chunk completeness rule**: a chunk file is the header, its rows, and a last line
//!
//! ```text
//! #wheelrail-sweep-chunk chunk=3 cases=30..40 rows=1230 fnv1a64=<16 hex> sweep=<fingerprint>
//! ```
//!
//! where `rows` counts the data lines and `fnv1a64` hashes every byte before this line.
//! A chunk counts as finished only if this line is present and all of it checks out
//! (chunk index, case range, row count, hash, sweep fingerprint, header). Anything else
//! (missing, truncated, edited, from another sweep) is recomputed on the next run.
//! Files are written to a temporary name in the same directory, flushed to disk and
//! renamed, so a crash leaves at worst a stray `.chunk-NNNNNN.csv.tmp-*` file, which is
//! never read; the next run on the same machine removes it once its writer is
//! certainly dead ([`crate::write::stale`]: temporaries of other hosts, which on a
//! shared file system may belong to a shard still running, are left alone).
//!
//! # Size and threads
//!
//! A plan of more than [`MAX_CASES_UNCONFIRMED`] cases is run only when confirmed
//! (`--yes`), and never one of more than [`MAX_CASES`] ([`SweepPlan::check_size`]);
//! worker threads are capped at [`MAX_THREADS_PER_CORE`] per core ([`thread_count`]).
//!
//! # Shards
//!
//! A [`Shard`] `K/N` runs only the chunks `c` with `c % N == K`. Shards may run into the
//! same directory (on a shared file system) or into different ones; [`merge`] accepts
//! several directories holding the same sweep.

/// Format tag of the manifest and chunk files.
pub const FORMAT: &str = "wheelrail-sweep/1";
/// File name of the manifest inside a sweep directory.
pub const MANIFEST_FILE: &str = "sweep.json";
/// Sub-directory of a sweep directory holding the chunk files.
pub const CHUNKS_DIR: &str = "chunks";
/// File name of the merged CSV inside a sweep directory.
pub const MERGED_CSV: &str = "sweep.csv";
/// A chunk size suitable when the caller has no better idea (cases per chunk).
pub const DEFAULT_CHUNK_SIZE: usize = 16;

const FOOTER_TAG: &str = "#wheelrail-sweep-chunk";

mod axis;
mod chunk;
mod error;
mod hash;
mod manifest;
mod merge;
mod plan;
mod row;
mod run;
mod shard;
#[cfg(test)]
mod tests;
mod vary;

pub use axis::*;
pub use chunk::*;
pub use error::*;
pub use hash::*;
pub use manifest::*;
pub use merge::*;
pub use plan::*;
pub use row::*;
pub use run::*;
pub use shard::*;
pub use vary::*;
