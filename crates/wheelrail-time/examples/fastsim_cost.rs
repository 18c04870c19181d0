//! One workload for instruction counting (issue 13 §5), e.g.
//! `valgrind --tool=callgrind --toggle-collect='*measured*' target/release/examples/fastsim_cost fastsim 0.02`:
//! a pass over the benchmark's broadband roughness (`benches/pass.rs`), continuous track,
//! 10 µs step, with the law `fastsim` (50 × 50) or `full-slip`, for the given simulated time
//! (s), and for FASTSIM the form `flat` (default), `strips`, `buffered`, `substeps`,
//! `merged` or `fused` (time_domain.md §3.5 f, g, h, i) as the third argument and the iteration `linearised`
//! or `corrected` (§4.1; default the chord iteration) as the fourth; prints the number of steps, the mean iterations and the
//! last contact force so nothing is optimised away, and a bitwise digest of the recorded
//! forces and slip fraction (to compare two builds).
use std::ops::ControlFlow;

use wheelrail::Model;
use wheelrail_time::creep::{FastsimForm, LawKind};
use wheelrail_time::pass::{FastsimIteration, Pass, PassOptions};
use wheelrail_time::rail::{RailFit, RailFitOptions};
use wheelrail_time::roughness::Roughness;
use wheelrail_time::Result;

#[inline(never)]
fn measured_pass(pass: &Pass) -> Result<(usize, f64, f64, u64)> {
    let out = pass.run(&mut |_| ControlFlow::Continue(()))?;
    let h = &out.history;
    let p = h.p_n.last().copied().unwrap_or(f64::NAN);
    // a digest of every recorded P, Q_x, Q_y, M_z and slip fraction, bit for bit (FNV-1a),
    // to compare builds (time_domain.md §3.5 j)
    let digest = [&h.p_n, &h.qx_n, &h.qy_n, &h.mz_nm, &h.slip_fraction]
        .iter()
        .flat_map(|v| v.iter())
        .fold(0xcbf2_9ce4_8422_2325u64, |d, x| {
            (d ^ x.to_bits()).wrapping_mul(0x0100_0000_01b3)
        });
    Ok((h.p_n.len(), out.summary.mean_iterations, p, digest))
}

fn main() -> Result<()> {
    let law = match std::env::args().nth(1).as_deref() {
        Some("full-slip") => LawKind::FullSlip { tabulated: true },
        _ => LawKind::Fastsim { nx: 50, ny: 50 },
    };
    let duration_s: f64 = std::env::args()
        .nth(2)
        .and_then(|s| s.parse().ok())
        .unwrap_or(0.02);
    let fastsim_form = match std::env::args().nth(3).as_deref() {
        Some("buffered") => FastsimForm::Buffered,
        Some("substeps") => FastsimForm::Substeps,
        Some("strips") => FastsimForm::Strips,
        Some("merged") => FastsimForm::Merged,
        Some("fused") => FastsimForm::Fused,
        _ => FastsimForm::Flat,
    };
    let single = match std::env::args().nth(4).as_deref() {
        Some("linearised") => FastsimIteration::Linearised,
        Some("corrected") => FastsimIteration::Corrected,
        _ => FastsimIteration::Chord,
    };
    let m = Model::reference();
    let fit = RailFit::new(&m, RailFitOptions::default())?;
    let bands: Vec<(i32, f64)> = (-17..=-8).map(|n| (n, 0.0)).collect();
    let rough = Roughness::from_spectrum(&bands, 4, 1, 66.0)?;
    let pass = Pass::new(
        &m,
        &fit,
        rough,
        PassOptions {
            law,
            step_s: 1e-5,
            duration_s,
            record_every: 10,
            fastsim_form,
            fastsim_iteration: single,
            ..Default::default()
        },
    )?;
    let (n, it, p, digest) = measured_pass(&pass)?;
    println!(
        "{} s ({fastsim_form:?}, {single:?}): {n} records, {it:.3} iterations per step, last P = {p:.9e} N, digest {digest:016x}",
        duration_s
    );
    Ok(())
}
