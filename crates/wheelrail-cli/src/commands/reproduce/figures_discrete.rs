//! The figures of issue 11 beside Part 2's (which are unchanged): discrete supports and the
//! rigid wheelset (`docs/model/discrete_support.md`, `wheel.md`). Each caption ends with a
//! one-line finding computed from the figure's own numbers.
//!
//! - `discrete_a`: vertical and lateral receptances above a support and at mid-span against the
//!   continuous track;
//! - `discrete_b`: the Fig. 2 quantities (high spin) on the discrete track with the rigid
//!   wheelset, above a support and at mid-span, with the continuous track and fixed wheel;
//! - `discrete_c`: Re W′ over frequency × position in the bay;
//! - `discrete_d`: a Fig. 7a-type map (frequency × K), bay-averaged, with the rigid wheelset
//!   on discrete supports.

use wheelrail::case::ContactModel;
use wheelrail::track::layout::{bay_average, pinned_pinned_hz, RailTrack};
use wheelrail::track::receptance::RailReceptance;
use wheelrail::{Complex64, Model};
use wheelrail_io::Deck;
use wheelrail_plot::{Axis, Figure, LineStyle, Surface};

use super::figures::{amp_phase, curve, curves_csv, grid_figure, num, variant, Curve, FigureOut};
use crate::commands::response;
use crate::CliError;

/// The deck keys of the discrete track with the rigid wheelset.
const DISCRETE_RIGID: [&str; 2] = ["support.layout=discrete", "wheel.model=rigid"];

/// Positions across the bay of figure (c) (0:L:N, both supports).
const POSITIONS_C: usize = 13;
/// Positions of the bay average of figure (d) (0:L:N, the periodic trapezoid rule).
const POSITIONS_D: usize = 7;

fn bay(l: f64, n: usize) -> Vec<f64> {
    (0..n).map(|i| l * i as f64 / (n - 1) as f64).collect()
}

/// The index of the grid point nearest `f` (Hz).
fn nearest(freqs: &[f64], f: f64) -> usize {
    let mut best = 0;
    for (i, x) in freqs.iter().enumerate() {
        if (x - f).abs() < (freqs[best] - f).abs() {
            best = i;
        }
    }
    best
}

/// The frequency (Hz) and value of the largest |z|.
fn peak(freqs: &[f64], z: &[Complex64]) -> (f64, f64) {
    let mut best = (freqs[0], 0.0);
    for (f, v) in freqs.iter().zip(z) {
        if v.norm() > best.1 {
            best = (*f, v.norm());
        }
    }
    best
}

fn layout_at(deck: &Deck, position_m: f64, rigid: bool) -> Result<Model, CliError> {
    let mut sets = vec![
        DISCRETE_RIGID[0].to_string(),
        "support.moving_load=false".to_string(),
        format!("support.position_m={position_m}"),
    ];
    if rigid {
        sets.push(DISCRETE_RIGID[1].to_string());
    }
    variant(deck, &sets)
}

/// The figures of discrete supports and the rigid wheelset for `deck` (line figures on
/// `freqs`, surfaces on `surface_freqs`, K on `ks`).
pub fn all(
    deck: &Deck,
    freqs: &[f64],
    surface_freqs: &[f64],
    ks: &[f64],
) -> Result<Vec<FigureOut>, CliError> {
    let model = deck.validate()?;
    let l = model.layout.spacing_m;
    let pp = pinned_pinned_hz(&model)?;
    let support = layout_at(deck, 0.0, false)?;
    let mid = layout_at(deck, 0.5 * l, false)?;
    let mut cont = model;
    cont.layout.support = wheelrail::params::SupportLayout::Continuous;
    cont.layout.moving_load = false;
    let mut out = Vec::new();

    // (a) receptances
    let rs = |m: &Model| -> Result<Vec<RailReceptance>, CliError> {
        Ok(RailTrack::new(m)?.sweep(freqs)?)
    };
    let (rc, r0, rm) = (rs(&cont)?, rs(&support)?, rs(&mid)?);
    let pick = |r: &[RailReceptance], f: fn(&RailReceptance) -> Complex64| -> Vec<Complex64> {
        r.iter().map(f).collect()
    };
    let v = [
        curve("continuous", LineStyle::Solid, &pick(&rc, |r| r.h33)),
        curve("above a support", LineStyle::Dashed, &pick(&r0, |r| r.h33)),
        curve("mid-span", LineStyle::DashDot, &pick(&rm, |r| r.h33)),
    ];
    let lat = [
        curve("continuous", LineStyle::Solid, &pick(&rc, |r| r.h22)),
        curve("above a support", LineStyle::Dashed, &pick(&r0, |r| r.h22)),
        curve("mid-span", LineStyle::DashDot, &pick(&rm, |r| r.h22)),
    ];
    let ip = nearest(freqs, pp.vertical_hz);
    let finding_a = format!(
        "Finding: near the vertical pinned–pinned frequency ({} Hz at L = {} m; lateral {} Hz), |H33| at mid-span is {}× and above a support {}× the continuous track's.",
        num(pp.vertical_hz),
        num(l),
        num(pp.lateral_hz),
        num(v[2].values[ip].norm() / v[0].values[ip].norm()),
        num(v[1].values[ip].norm() / v[0].values[ip].norm()),
    );
    out.push(FigureOut {
        name: "discrete_a".into(),
        caption: format!("Rail receptances on discrete supports (spacing {} m, each support the per-metre pad, sleeper and ballast × spacing; exact Floquet solution, discrete_support.md) above a support (dashed) and at mid-span (dash-dot), against the continuous support of Part 2 (solid): (a) vertical H33, (b) lateral H22. {finding_a}", num(l)),
        csv: curves_csv(freqs, &[("H33", &v), ("H22", &lat)]),
        figure: grid_figure(
            "Discrete supports (a) — receptances above a support and at mid-span",
            vec![
                amp_phase("(a) vertical H33", "|H33| (m/N)", freqs, &v, false, 1.0),
                amp_phase("(b) lateral H22", "|H22| (m/N)", freqs, &lat, false, 1.0),
            ],
            1600,
            550,
        ),
    });

    // (b) the Fig. 2 quantities with the rigid wheelset
    let hs = ContactModel::HighSpin;
    let c_fixed = response::compute(&cont, hs, freqs)?.combined();
    let s_rigid = response::compute(&layout_at(deck, 0.0, true)?, hs, freqs)?.combined();
    let m_rigid = response::compute(&layout_at(deck, 0.5 * l, true)?, hs, freqs)?.combined();
    let three = |key: &str| -> [Curve; 3] {
        [
            curve("continuous, fixed wheel", LineStyle::Solid, &c_fixed[key]),
            curve(
                "rigid wheel above a support",
                LineStyle::Dashed,
                &s_rigid[key],
            ),
            curve("rigid wheel at mid-span", LineStyle::DashDot, &m_rigid[key]),
        ]
    };
    let (p, w3, rt, w) = (
        three("p_n"),
        three("w3_m"),
        three("r_theta_m"),
        three("w_w"),
    );
    let (fp0, p0) = peak(freqs, &p[1].values);
    let (fpm, pm) = peak(freqs, &p[2].values);
    let at_pp = |c: &Curve| c.values[ip].norm() / 1e3;
    let finding_b = format!(
        "Finding: at the pinned–pinned frequency ({} Hz) |P′| is {} kN above a support and {} kN at mid-span with the rigid wheel, against {} kN on the continuous track with the fixed wheel; the largest |P′| is {} kN at {} Hz (support) and {} kN at {} Hz (mid-span).",
        num(freqs[ip]),
        num(at_pp(&p[1])),
        num(at_pp(&p[2])),
        num(at_pp(&p[0])),
        num(p0 / 1e3),
        num(fp0),
        num(pm / 1e3),
        num(fpm)
    );
    out.push(FigureOut {
        name: "discrete_b".into(),
        caption: format!("The Fig. 2 quantities (high-spin model, deck ripple) on discrete supports with the rigid 920 mm wheelset (wheel.md §3): above a support (dashed), at mid-span (dash-dot), and Part 2's continuous track with the fixed wheel (solid): (a) P′, (b) rail vertical displacement w3, (c) rθ, (d) W′. {finding_b}"),
        csv: curves_csv(freqs, &[("p", &p), ("w3", &w3), ("rtheta", &rt), ("w", &w)]),
        figure: grid_figure(
            "Discrete supports (b) — Fig. 2 quantities with the rigid wheelset",
            vec![
                amp_phase("(a) normal force P′", "P′ (N)", freqs, &p, false, 1.0),
                amp_phase("(b) rail vertical displacement w3", "|w3| (m)", freqs, &w3, false, 1.0),
                amp_phase("(c) contact displacement rθ", "rθ (mm)", freqs, &rt, true, 1e3),
                amp_phase("(d) frictional power W′", "W′ (W)", freqs, &w, false, 1.0),
            ],
            1600,
            500,
        ),
    });

    // (c) Re W′ over frequency × position (rigid wheelset, high spin)
    let rigid_model = layout_at(deck, 0.0, true)?;
    let xs = bay(l, POSITIONS_C);
    let rail = RailTrack::new(&rigid_model)?;
    let recs = rail.sweep_positions(surface_freqs, &xs)?;
    let case = wheelrail::case::Case::new(&rigid_model, hs)?;
    let mut zc = Vec::with_capacity(xs.len());
    for at in &recs {
        let mut row = Vec::with_capacity(at.len());
        for r in at {
            let [d, p] = case.solve_deck(r)?;
            row.push((d.w_w() + p.w_w()).re);
        }
        zc.push(row);
    }
    let avg: Vec<f64> = (0..surface_freqs.len())
        .map(|i| bay_average(&xs, &zc.iter().map(|r| r[i]).collect::<Vec<_>>()))
        .collect::<Result<_, _>>()?;
    let spread: Vec<f64> = (0..surface_freqs.len())
        .map(|i| {
            let col: Vec<f64> = zc.iter().map(|r| r[i]).collect();
            let hi = col.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            let lo = col.iter().copied().fold(f64::INFINITY, f64::min);
            hi - lo
        })
        .collect();
    let grow = avg.iter().filter(|w| **w < 0.0).count() as f64 / avg.len() as f64;
    let sign_flip = (0..surface_freqs.len())
        .filter(|&i| {
            let col: Vec<f64> = zc.iter().map(|r| r[i]).collect();
            col.iter().any(|w| *w < 0.0) && col.iter().any(|w| *w >= 0.0)
        })
        .count();
    let imax = (0..spread.len())
        .max_by(|a, b| spread[*a].total_cmp(&spread[*b]))
        .unwrap_or(0);
    let finding_c = format!(
        "Finding: the bay average grows on {} % of {}–{} Hz; the position changes Re W′ most at {} Hz (by {} W across the bay; bay average {} W); the sign depends on the position at {} of {} frequencies.",
        num(100.0 * grow),
        num(surface_freqs[0]),
        num(surface_freqs[surface_freqs.len() - 1]),
        num(surface_freqs[imax]),
        num(spread[imax]),
        num(avg[imax]),
        sign_flip,
        surface_freqs.len()
    );
    let mut csv = String::from("frequency_hz,position_m,re_w_w\n");
    for (j, x) in xs.iter().enumerate() {
        for (i, f) in surface_freqs.iter().enumerate() {
            csv.push_str(&format!("{f:e},{x},{:e}\n", zc[j][i]));
        }
    }
    for (i, f) in surface_freqs.iter().enumerate() {
        csv.push_str(&format!("{f:e},bay_average,{:e}\n", avg[i]));
    }
    out.push(FigureOut {
        name: "discrete_c".into(),
        caption: format!("Re W′ (high-spin model, rigid wheelset, deck ripple) over frequency and the wheel's position in the bay (0 and {} m: above the supports; quasi-static passage, discrete_support.md §10). Blue: the ripple grows; red: it is worn away. {finding_c}", num(l)),
        csv,
        figure: Figure::new("Discrete supports (c) — Re W′ over frequency and position in the bay", (1400, 800)).with_plot(
            Surface::new("", Axis::log("frequency (Hz)"), Axis::linear("position in the bay (m)"), surface_freqs.to_vec(), xs.clone(), zc, "Re W′ (W)")
                .with_end_labels("growth", "decay"),
        ),
    });

    // (d) Fig. 7a-type map, bay-averaged, rigid wheelset on discrete supports
    let xd = bay(l, POSITIONS_D);
    let recs = rail.sweep_positions(surface_freqs, &xd)?;
    let maps = recs
        .iter()
        .map(|r| wheelrail::study::growth_map(&rigid_model, hs, ks, r))
        .collect::<Result<Vec<_>, _>>()?;
    let mut zd = vec![vec![0.0; surface_freqs.len()]; ks.len()];
    for (j, row) in zd.iter_mut().enumerate() {
        for (i, z) in row.iter_mut().enumerate() {
            let col: Vec<f64> = maps.iter().map(|m| m[j][i]).collect();
            *z = bay_average(&xd, &col)?;
        }
    }
    let rail_c: Vec<RailReceptance> = RailTrack::new(&cont)?.sweep(surface_freqs)?;
    let z7 = wheelrail::study::growth_map(&cont, hs, ks, &rail_c)?;
    let frac = |z: &[Vec<f64>]| -> f64 {
        let n: usize = z.iter().map(|r| r.len()).sum();
        z.iter().flatten().filter(|w| **w < 0.0).count() as f64 / n.max(1) as f64
    };
    let finding_d = format!(
        "Finding: growth (bay-averaged Re W′ < 0) covers {} % of the (frequency, K) map, against {} % for Fig. 7a (continuous track, fixed wheel).",
        num(100.0 * frac(&zd)),
        num(100.0 * frac(&z7))
    );
    let mut csv = String::from("frequency_hz,conformity,bay_average_re_w_w\n");
    for (j, k) in ks.iter().enumerate() {
        for (i, f) in surface_freqs.iter().enumerate() {
            csv.push_str(&format!("{f:e},{k},{:e}\n", zd[j][i]));
        }
    }
    out.push(FigureOut {
        name: "discrete_d".into(),
        caption: format!("As Fig. 7a (high-spin model, conditions of Fig. 2) with the rigid wheelset on discrete supports (spacing {} m): Re W′ averaged over the bay ({} positions, periodic trapezoid rule; quasi-static passage). {finding_d}", num(l), POSITIONS_D),
        csv,
        figure: Figure::new("Discrete supports (d) — bay-averaged Re W′ over frequency and K, rigid wheelset", (1400, 900)).with_plot(
            Surface::new("", Axis::log("frequency (Hz)"), Axis::linear("conformity factor K"), surface_freqs.to_vec(), ks.to_vec(), zd, "⟨Re W′⟩ (W)")
                .with_end_labels("growth", "decay"),
        ),
    });
    Ok(out)
}
