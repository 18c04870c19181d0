//! Outputs over large frequency grids: streamed in blocks, or refused past a documented
//! limit when they must be held whole (issue 16 item 5: `response --freq 20:2500:1000000
//! --csv` held 8.7 GB for a 7.4 GB file).
//!
//! - **Streamed** (memory bounded by the block, not the grid): `response --csv` and its
//!   table, `receptance --csv` and its table. The grid is computed in consecutive blocks of
//!   [`BLOCK_FREQUENCIES`] frequencies, each written as soon as it is computed. A grid of
//!   at most one block gives the same bytes as computing it whole; a larger grid is
//!   written block after block (in `response --csv` each block holds its rows in the order
//!   input, quantity, frequency), and each block's rail receptances are swept with their
//!   own warm start, as [`wheelrail::track::receptance::Track::sweep_par`] does, so values
//!   agree with a whole-grid sweep to its round-off (≤ 1e-10 relative,
//!   `docs/model/track.md` "Performance").
//! - **Held whole**, and refused past a limit with a message naming `--csv`: JSON (one
//!   document whose arrays run over the grid), the two-point wear modes (tracked
//!   continuously over the grid) and sweep cases (each case's rows are one unit of a
//!   chunk). The limits ([`RESPONSE_JSON_MAX_FREQUENCIES`], [`IN_MEMORY_MAX_FREQUENCIES`],
//!   [`SWEEP_MAX_FREQUENCIES`]) keep the peak near 2 GB; the memory per frequency is
//!   stated in the commands' `--help`.

use wheelrail::case::ContactModel;
use wheelrail::Model;

use super::response::{compute, ResponseSet};
use crate::error::{Error, Result};

/// Frequencies per block of a streamed output (about 60 MB of response per block).
pub const BLOCK_FREQUENCIES: usize = 65_536;

/// Most frequencies of `response --json` (about 16 kB per frequency: 1.6 GB here).
pub const RESPONSE_JSON_MAX_FREQUENCIES: usize = 100_000;

/// Most frequencies of the other outputs held whole: `receptance --json` (about 1 kB per
/// frequency) and `wear-modes` (about 1.6 kB per frequency): 1–1.6 GB here.
pub const IN_MEMORY_MAX_FREQUENCIES: usize = 1_000_000;

/// Most frequencies of a sweep's axis: each case's rows are held until its chunk is
/// written (about 3 kB per frequency and case in flight, with every quantity: 300 MB per
/// case here; use a smaller `--chunk-size` or `--quantity` for long axes).
pub const SWEEP_MAX_FREQUENCIES: usize = 100_000;

/// Refuse `n` frequencies for `what` (e.g. `response --json`) past `limit`, naming the
/// alternative (exit 2).
pub fn check_held_whole(what: &str, n: usize, limit: usize, instead: &str) -> Result<()> {
    if n > limit {
        return Err(Error::Usage(format!(
            "{what} holds its whole output in memory and takes at most {limit} frequencies, not {n}; {instead}"
        )));
    }
    Ok(())
}

/// The response of `model` with contact model `which` over `freqs` (Hz), computed in
/// consecutive blocks of at most `block` frequencies (≥ 1; one block when `block` ≥
/// `freqs.len()`), each handed to `sink` in order as soon as it is computed. Errors of
/// the computation or of `sink` stop it.
pub fn response_blocks(
    model: &Model,
    which: ContactModel,
    freqs: &[f64],
    block: usize,
    mut sink: impl FnMut(ResponseSet) -> Result<()>,
) -> Result<()> {
    for part in freqs.chunks(block.max(1)) {
        sink(compute(model, which, part)?)?;
    }
    Ok(())
}
