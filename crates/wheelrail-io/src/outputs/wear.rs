//! `wheelrail wear-modes`: the two-point wear matrix and its tracked modes.

use serde_json::json;
use wheelrail::case::TwoPointCase;
use wheelrail::track::layout::RailTrack;
use wheelrail::wear::{track_modes, WearModes};
use wheelrail::{Complex64, Model, Result};

use super::clist;

/// A 2×2 wear matrix P_ij (W/m).
pub type WearMatrix = [[Complex64; 2]; 2];

/// Wear matrices and tracked modes over `freqs`, with the rail of the deck's layout and the
/// deck's wheel.
pub fn wear_modes(model: &Model, freqs: &[f64]) -> Result<(Vec<WearMatrix>, Vec<WearModes>)> {
    let track = RailTrack::new(model)?;
    let case = TwoPointCase::new(model)?;
    let mut ps = Vec::with_capacity(freqs.len());
    let mut ms = Vec::with_capacity(freqs.len());
    for rail in track.sweep(freqs)? {
        let (p, m) = case.wear(&rail)?;
        ps.push(p);
        ms.push(m);
    }
    track_modes(&mut ms);
    Ok((ps, ms))
}

/// `wheelrail wear-modes --json`: eigenvalues (W/m) and eigenvector ratios of the
/// two-point wear matrix, tracked continuously, and the matrix itself.
pub fn wear_modes_json(model: &Model, freqs: &[f64]) -> Result<serde_json::Value> {
    let (ps, ms) = wear_modes(model, freqs)?;
    let col =
        |f: &dyn Fn(&WearModes) -> Complex64| -> Vec<Complex64> { ms.iter().map(f).collect() };
    let pij = |i: usize, j: usize| -> Vec<Complex64> { ps.iter().map(|p| p[i][j]).collect() };
    Ok(json!({
        "frequency_hz": freqs,
        "lambda1_w_per_m": clist(&col(&|m| m.eigenvalues[0])),
        "lambda2_w_per_m": clist(&col(&|m| m.eigenvalues[1])),
        "ratio1": clist(&col(&|m| m.ratios[0])),
        "ratio2": clist(&col(&|m| m.ratios[1])),
        "mode_names": ["displacement (ratio phase near 0 deg at the first frequency)", "rotation"],
        "p11_w_per_m": clist(&pij(0, 0)),
        "p12_w_per_m": clist(&pij(0, 1)),
        "p21_w_per_m": clist(&pij(1, 0)),
        "p22_w_per_m": clist(&pij(1, 1)),
    }))
}
