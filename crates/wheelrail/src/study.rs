//! Studies over a parameter, above the case layer: the Frederick–Valdivia growth map over
//! conformity × frequency (Part 2 Fig. 7; `docs/model/coupling.md` §4, §2.9).

use num_complex::Complex64;
use rayon::prelude::*;

use crate::case::{ContactModel, SinglePointCase, TwoPointCase};
use crate::coupling::single_point::{Input, KernelFrequency};
use crate::params::Model;
use crate::track::receptance::RailReceptance;
use crate::Result;

/// Re W′ (W) of a contact model over conformity × frequency: the Frederick–Valdivia growth
/// map of Part 2 Fig. 7 (Re W′ < 0: the ripple grows). For the two-point model W′ is the
/// total W′_A + W′_B (`coupling.md` §3–4) for the deck's ripple at the two points,
/// Δ_i = Δ + ψ(y_i − y_mid) (§3.3), with its own law (the response's `w_w`).
///
/// `rail[i]` is the rail receptance at the i-th frequency; it does not depend on K, so it
/// is computed once by the caller and shared, as is what the kernel takes of it (s, H_R).
/// The steady state is computed once per K. With a law independent of frequency (high
/// spin) and the fixed wheel, W′ alone is evaluated by the growth kernel
/// (`coupling.md` §2.9, equal to the full solve to rounding); otherwise by
/// [`SinglePointCase::solve`]. Parallel over K with rayon on the current thread pool
/// (explicit: use `rayon::ThreadPool::install` to choose the threads); deterministic.
/// Returns `z[j][i]` at `ks[j]` and the i-th frequency, for the deck's ripple (Δ, ψ)
/// together.
pub fn growth_map(
    model: &Model,
    which: ContactModel,
    ks: &[f64],
    rail: &[RailReceptance],
) -> Result<Vec<Vec<f64>>> {
    if which == ContactModel::TwoPoint {
        return two_point_map(model, ks, rail);
    }
    let at: Vec<KernelFrequency> = rail.iter().map(KernelFrequency::of).collect();
    ks.par_iter()
        .map(|k| {
            let mut m = *model;
            m.operating.conformity = *k;
            let case = SinglePointCase::new(&m, which)?;
            let [d, p] = case.deck_inputs();
            let both = Input {
                displacement_m: d.displacement_m,
                rotation_rad: p.rotation_rad,
            };
            match case.growth_kernel(&both) {
                Some(kernel) => kernel.re_w_w(&at),
                None => rail
                    .iter()
                    .map(|r| Ok(case.solve(r, &[both])?[0].w_w.re))
                    .collect::<Result<Vec<f64>>>(),
            }
        })
        .collect()
}

/// [`growth_map`] of the two-point model: Re(W′_A + W′_B) for the deck's (Δ, ψ) at A and B.
fn two_point_map(model: &Model, ks: &[f64], rail: &[RailReceptance]) -> Result<Vec<Vec<f64>>> {
    ks.par_iter()
        .map(|k| {
            let mut m = *model;
            m.operating.conformity = *k;
            let case = TwoPointCase::new(&m)?;
            let r = &m.ripple;
            let inp = case.point_inputs(
                Complex64::new(r.displacement_m, 0.0),
                Complex64::new(r.rotation_rad, 0.0),
            );
            rail.iter()
                .map(|r| Ok(case.solve(r, &[inp])?[0].w_total_w().re))
                .collect::<Result<Vec<f64>>>()
        })
        .collect()
}
