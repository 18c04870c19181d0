//! The figures of Part 2 (Figs 1–10), from a validated model: data, layout, captions.
//!
//! Line styles follow the captions (solid / dashed / dash-dot / dotted). Every figure's
//! data also goes to a tidy CSV beside it.

use wheelrail::case::ContactModel;
use wheelrail::track::receptance::{RailReceptance, Track};
use wheelrail::{Complex64, Model};
use wheelrail_io::Deck;
use wheelrail_plot::{Axis, Figure, Legend, LineStyle, Panel, Series, Surface};

use crate::commands::response;
use crate::commands::wear_modes;
use crate::CliError;

/// The exact contact law's figures (issue 12).
pub mod exact;

/// One output figure.
pub struct FigureOut {
    /// File stem, e.g. `fig1`.
    pub name: String,
    /// Caption (Part 2's, with what we computed).
    pub caption: String,
    /// The figure.
    pub figure: Figure,
    /// Its data as a tidy CSV.
    pub csv: String,
}

/// A curve: label, line style, complex values over frequency.
pub(super) struct Curve {
    pub(super) label: String,
    pub(super) style: LineStyle,
    pub(super) values: Vec<Complex64>,
}

pub(super) fn curve(label: &str, style: LineStyle, values: &[Complex64]) -> Curve {
    Curve {
        label: label.to_string(),
        style,
        values: values.to_vec(),
    }
}

fn freq_axis() -> Axis {
    Axis::log("frequency (Hz)")
}

/// Amplitude (log y unless `linear`) and phase panels of a set of curves.
pub(super) fn amp_phase(
    title: &str,
    y_label: &str,
    freqs: &[f64],
    curves: &[Curve],
    linear: bool,
    scale: f64,
) -> (Panel, Panel) {
    let y = if linear {
        Axis::linear(y_label)
    } else {
        Axis::log(y_label)
    };
    let mut amp =
        Panel::new(format!("{title}: amplitude"), freq_axis(), y).with_legend(Legend::Auto);
    let mut ph = Panel::phase(format!("{title}: phase"), freq_axis(), "phase (°)")
        .with_legend(Legend::Hidden);
    for c in curves {
        amp = amp.with_series(
            Series::new(
                c.label.clone(),
                freqs.to_vec(),
                c.values.iter().map(|z| z.norm() * scale).collect(),
            )
            .with_style(c.style),
        );
        ph = ph.with_series(
            Series::new(
                c.label.clone(),
                freqs.to_vec(),
                c.values.iter().map(|z| z.arg().to_degrees()).collect(),
            )
            .with_style(c.style),
        );
    }
    (amp, ph)
}

/// Tidy CSV of curves: frequency_hz, series, re, im, magnitude, phase_deg.
pub(super) fn curves_csv(freqs: &[f64], groups: &[(&str, &[Curve])]) -> String {
    let mut out = String::from("frequency_hz,panel,series,re,im,magnitude,phase_deg\n");
    for (panel, curves) in groups {
        for c in curves.iter() {
            for (f, z) in freqs.iter().zip(c.values.iter()) {
                out.push_str(&format!(
                    "{f:e},{panel},{},{:e},{:e},{:e},{:.6}\n",
                    c.label.replace(',', ";"),
                    z.re,
                    z.im,
                    z.norm(),
                    z.arg().to_degrees()
                ));
            }
        }
    }
    out
}

pub(super) fn grid_figure(
    title: &str,
    panels: Vec<(Panel, Panel)>,
    width: u32,
    row_height: u32,
) -> Figure {
    let rows = panels.len();
    let mut fig = Figure::new(title, (width, row_height * rows as u32)).with_grid(rows, 2);
    for (a, p) in panels {
        fig = fig.with_plot(a).with_plot(p);
    }
    fig
}

/// Figs 1–3: the single-point response in four groups (forces, rail motion, rθ, W′).
fn single_point_figure(
    name: &str,
    title: &str,
    caption: &str,
    set: &response::ResponseSet,
) -> FigureOut {
    let c = set.combined();
    let f = &set.freqs;
    let forces = [
        curve("P′", LineStyle::Solid, &c["p_n"]),
        curve("Q′_x", LineStyle::Dashed, &c["qx_n"]),
        curve("Q′_y", LineStyle::DashDot, &c["qy_n"]),
    ];
    let rail = [
        curve("w_3 vertical (m)", LineStyle::Solid, &c["w3_m"]),
        curve("w_2 lateral (m)", LineStyle::Dashed, &c["w2_m"]),
        curve("ϕ (rad)", LineStyle::DashDot, &c["phi_rad"]),
    ];
    let rtheta = [curve("rθ", LineStyle::Solid, &c["r_theta_m"])];
    let power = [curve("W′", LineStyle::Solid, &c["w_w"])];
    let fig = grid_figure(
        title,
        vec![
            amp_phase("(a) contact forces", "force (N)", f, &forces, false, 1.0),
            amp_phase(
                "(b) rail displacements and rotation",
                "|w| (m), |ϕ| (rad)",
                f,
                &rail,
                false,
                1.0,
            ),
            amp_phase(
                "(c) contact displacement rθ",
                "rθ (mm)",
                f,
                &rtheta,
                true,
                1e3,
            ),
            amp_phase("(d) frictional power W′", "W′ (W)", f, &power, false, 1.0),
        ],
        1600,
        500,
    );
    FigureOut {
        name: name.into(),
        caption: caption.into(),
        csv: curves_csv(
            f,
            &[("a", &forces), ("b", &rail), ("c", &rtheta), ("d", &power)],
        ),
        figure: fig,
    }
}

/// The deck with `--set`-style overrides applied, validated: figure variants go through the
/// real deck, so a misspelt key is an error, never a silent no-op.
pub(super) fn variant(deck: &Deck, sets: &[String]) -> Result<Model, CliError> {
    let mut d = deck.clone();
    for s in sets {
        d.apply_set(s)?;
    }
    Ok(d.validate()?)
}

/// A number for a caption: up to 4 significant digits, trailing zeros dropped.
pub(super) fn num(x: f64) -> String {
    if x == 0.0 {
        return "0".into();
    }
    let digits = (3 - x.abs().log10().floor() as i32).max(0) as usize;
    let s = format!("{x:.digits$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// "Δ = 5 µm, ψ = 0.33 mrad" for the ripple of `m`.
fn ripple_text(m: &Model) -> String {
    format!(
        "Δ = {} µm, ψ = {} mrad",
        num(m.ripple.displacement_m * 1e6),
        num(m.ripple.rotation_rad * 1e3)
    )
}

fn surface_figure(
    name: &str,
    title: &str,
    caption: &str,
    ks: &[f64],
    freqs: &[f64],
    z: Vec<Vec<f64>>,
) -> FigureOut {
    let mut csv = String::from("frequency_hz,conformity,re_w_w\n");
    for (j, k) in ks.iter().enumerate() {
        for (i, f) in freqs.iter().enumerate() {
            csv.push_str(&format!("{f:e},{k},{:e}\n", z[j][i]));
        }
    }
    let surf = Surface::new(
        "",
        freq_axis(),
        Axis::linear("conformity factor K"),
        freqs.to_vec(),
        ks.to_vec(),
        z,
        "Re W′ (W)",
    )
    .with_end_labels("growth", "decay");
    FigureOut {
        name: name.into(),
        caption: caption.into(),
        csv,
        figure: Figure::new(title, (1400, 900)).with_plot(surf),
    }
}

/// Every figure of Part 2 for `model` on `freqs` (high-spin unless the figure says otherwise).
pub fn all(
    deck: &Deck,
    freqs: &[f64],
    surface_freqs: &[f64],
    ks: &[f64],
) -> Result<Vec<FigureOut>, CliError> {
    let model = &deck.validate()?;
    let mut out = Vec::new();
    let lo = response::compute(model, ContactModel::LowSpin, freqs)?;
    let hi = response::compute(model, ContactModel::HighSpin, freqs)?;
    out.push(single_point_figure(
        "fig1",
        "Fig. 1 — low-spin contact model, reference state",
        &format!("Forced response with the low-spin contact model (Kalker linear theory, Shen–Hedrick–Elkins saturation, secant linearisation, brush-model transient creep): (a) contact forces (solid P′, dashed Q′x, dash-dot Q′y); (b) rail displacements (solid vertical w3, dashed lateral w2 — Part 2's caption swaps the names) and rotation ϕ (dash-dot); (c) contact displacement rθ; (d) frictional power W′. Input {} together; phases relative to the input.", ripple_text(model)),
        &lo,
    ));
    out.push(single_point_figure(
        "fig2",
        "Fig. 2 — high-spin contact model, reference state",
        "As Fig. 1 with the high-spin (full slip with spin) contact model.",
        &hi,
    ));
    let psi0 = variant(deck, &["ripple.rotation_rad=0".into()])?;
    let hi0 = response::compute(&psi0, ContactModel::HighSpin, freqs)?;
    out.push(single_point_figure(
        "fig3",
        "Fig. 3 — high-spin model with ψ = 0",
        &format!(
            "As Fig. 2 with the rotational ripple ψ = 0 (displacement input Δ = {} µm only).",
            num(psi0.ripple.displacement_m * 1e6)
        ),
        &hi0,
    ));
    // Fig 4: rθ for K = 20, 40, 60, 80, 100
    let styles = [
        LineStyle::Solid,
        LineStyle::Dashed,
        LineStyle::DashDot,
        LineStyle::Dotted,
        LineStyle::Solid,
    ];
    let mut c4 = Vec::new();
    for (k, st) in [20.0, 40.0, 60.0, 80.0, 100.0].iter().zip(styles) {
        let r = response::compute(
            &variant(deck, &[format!("contact.conformity={k}")])?,
            ContactModel::HighSpin,
            freqs,
        )?;
        c4.push(curve(&format!("K = {k}"), st, &r.combined()["r_theta_m"]));
    }
    out.push(FigureOut {
        name: "fig4".into(),
        caption: format!("Effect of the conformity factor K on the contact displacement rθ (high-spin model, {}), K = 20, 40, 60, 80, 100 from bottom to top.", ripple_text(model)),
        csv: curves_csv(freqs, &[("rtheta", &c4)]),
        figure: grid_figure("Fig. 4 — contact displacement rθ for K = 20…100", vec![amp_phase("rθ", "rθ (mm)", freqs, &c4, true, 1e3)], 1600, 600),
    });
    // Fig 5: ψ, ϕ, θ/K (rotational input)
    let rot = &hi.rotation;
    let k = model.operating.conformity;
    let psi = vec![Complex64::new(model.ripple.rotation_rad, 0.0); freqs.len()];
    let th: Vec<Complex64> = rot["theta_rad"].iter().map(|t| t / k).collect();
    let c5 = [
        curve("input ψ", LineStyle::Solid, &psi),
        curve("rail rotation ϕ", LineStyle::Dashed, &rot["phi_rad"]),
        curve("θ/K", LineStyle::DashDot, &th),
    ];
    out.push(FigureOut {
        name: "fig5".into(),
        caption: format!("Rail rotation and contact displacement for the rotational input ψ = {} mrad alone (high-spin model): solid ψ, dashed rail rotation ϕ, dash-dot θ/K. Part 2 eq. (2): θ/K + ϕ ≈ ψ.", num(model.ripple.rotation_rad * 1e3)),
        csv: curves_csv(freqs, &[("angles", &c5)]),
        figure: grid_figure("Fig. 5 — ψ, ϕ and θ/K", vec![amp_phase("angles", "angle (mrad)", freqs, &c5, true, 1e3)], 1600, 600),
    });
    // Fig 6: soft vs hard pads
    let hard = variant(deck, &["support.pad=hard".into()])?;
    let soft = if model.support.pad == wheelrail::params::PadKind::Soft {
        hi.combined()
    } else {
        let s = variant(deck, &["support.pad=soft".into()])?;
        response::compute(&s, ContactModel::HighSpin, freqs)?.combined()
    };
    let hardr = response::compute(&hard, ContactModel::HighSpin, freqs)?.combined();
    let c6a = [
        curve("soft pads", LineStyle::Solid, &soft["p_n"]),
        curve("hard pads", LineStyle::DashDot, &hardr["p_n"]),
    ];
    let c6b = [
        curve("Q′_x soft", LineStyle::Solid, &soft["qx_n"]),
        curve("Q′_x hard", LineStyle::DashDot, &hardr["qx_n"]),
        curve("Q′_y soft", LineStyle::Dashed, &soft["qy_n"]),
        curve("Q′_y hard", LineStyle::Dotted, &hardr["qy_n"]),
    ];
    out.push(FigureOut {
        name: "fig6".into(),
        caption: "Effect of rail-pad stiffness on the contact forces (high-spin model): (a) normal force P′ (solid soft, dash-dot hard pads); (b) tangential forces (solid Q′x soft, dash-dot Q′x hard, dashed Q′y soft, dotted Q′y hard).".into(),
        csv: curves_csv(freqs, &[("a", &c6a), ("b", &c6b)]),
        figure: grid_figure(
            "Fig. 6 — soft against hard rail pads",
            vec![amp_phase("(a) normal force", "P′ (N)", freqs, &c6a, false, 1.0), amp_phase("(b) tangential forces", "Q′ (N)", freqs, &c6b, false, 1.0)],
            1600,
            550,
        ),
    });
    // Fig 7: Re W′ surfaces; receptances once per frequency
    let track = Track::new(model)?;
    let rail: Vec<RailReceptance> = track.sweep_par(surface_freqs)?;
    let xiy5 = model.operating.creepage_lateral / 5.0;
    let variants = [
        ("fig7a", "Fig. 7a — Re W′ over frequency and K, conditions of Fig. 2", format!("Re W′ (high-spin model) over frequency and conformity K for the conditions of Fig. 2 ({}). Blue: Re W′ < 0, the ripple grows; red: Re W′ > 0, it is worn away; black line: Re W′ = 0.", ripple_text(model)), *model),
        ("fig7b", "Fig. 7b — Re W′, conditions of Fig. 3 (ψ = 0)", "As Fig. 7a with ψ = 0 (conditions of Fig. 3).".to_string(), psi0),
        ("fig7c", "Fig. 7c — Re W′, ψ = 0 and lateral creepage / 5", format!("As Fig. 7b with the steady lateral creepage reduced by a factor 5 (ξy0 = {:e}).", xiy5), variant(deck, &["ripple.rotation_rad=0".into(), format!("contact.creepage_lateral={xiy5}")])?),
    ];
    for (name, title, caption, m) in variants {
        let z = wheelrail::study::growth_map(&m, ContactModel::HighSpin, ks, &rail)?;
        out.push(surface_figure(name, title, &caption, ks, surface_freqs, z));
    }
    // Fig 8: two-point
    let tp = response::compute(model, ContactModel::TwoPoint, freqs)?;
    let t = tp.combined();
    let tcase = wheelrail::case::TwoPointCase::new(model)?;
    let [da, db] = tcase.point_inputs(
        Complex64::new(model.ripple.displacement_m, 0.0),
        Complex64::new(model.ripple.rotation_rad, 0.0),
    );
    let [pa, pb] = &tcase.contact().points;
    let c8a = [
        curve("vertical w_3 (m)", LineStyle::Solid, &t["w3_m"]),
        curve("lateral w_2 (m)", LineStyle::Dashed, &t["w2_m"]),
        curve("rotation ϕ (rad)", LineStyle::DashDot, &t["phi_rad"]),
    ];
    let c8b = [
        curve("P′_A", LineStyle::Solid, &t["pa_n"]),
        curve("Q′_xA", LineStyle::Dashed, &t["qxa_n"]),
        curve("Q′_yA", LineStyle::DashDot, &t["qya_n"]),
    ];
    let c8c = [
        curve("P′_B", LineStyle::Solid, &t["pb_n"]),
        curve("Q′_xB", LineStyle::Dashed, &t["qxb_n"]),
        curve("Q′_yB", LineStyle::DashDot, &t["qyb_n"]),
    ];
    let c8d = [
        curve("W′_A", LineStyle::Solid, &t["wa_w"]),
        curve("W′_B", LineStyle::Dashed, &t["wb_w"]),
    ];
    out.push(FigureOut {
        name: "fig8".into(),
        caption: format!("Two-point contact (AC = {} mm, BC = {} mm, P0/2 each), driven by the deck's ripple ({}, Δ at the AB midpoint), i.e. Δ_A = {} µm, Δ_B = {} µm (Part 2's Δ_A = 0.105 µm, Δ_B = 9.915 µm correspond to Δ = 5.01 µm, ψ = 0.327 mrad): (a) rail displacements (solid vertical, dashed lateral) and rotation (dash-dot); (b) contact forces at A (solid P′, dashed Q′x, dash-dot Q′y); (c) the same at B; (d) frictional power at A (solid) and B (dashed).",
            num(pa.offset_from_c_m * 1e3), num(pb.offset_from_c_m * 1e3), ripple_text(model), num(da.re * 1e6), num(db.re * 1e6)),
        csv: curves_csv(freqs, &[("a", &c8a), ("b", &c8b), ("c", &c8c), ("d", &c8d)]),
        figure: grid_figure(
            "Fig. 8 — two-point contact",
            vec![
                amp_phase("(a) rail displacements and rotation", "|w| (m), |ϕ| (rad)", freqs, &c8a, false, 1.0),
                amp_phase("(b) contact forces at A", "force (N)", freqs, &c8b, false, 1.0),
                amp_phase("(c) contact forces at B", "force (N)", freqs, &c8c, false, 1.0),
                amp_phase("(d) frictional power", "W′ (W)", freqs, &c8d, false, 1.0),
            ],
            1600,
            500,
        ),
    });
    // Figs 9–10: wear modes
    let (_, modes) = wear_modes::compute(model, freqs)?;
    let l_disp: Vec<Complex64> = modes.iter().map(|m| m.eigenvalues[0]).collect();
    let l_rot: Vec<Complex64> = modes.iter().map(|m| m.eigenvalues[1]).collect();
    let r_disp: Vec<Complex64> = modes.iter().map(|m| m.ratios[0]).collect();
    let r_rot: Vec<Complex64> = modes.iter().map(|m| m.ratios[1]).collect();
    let re_im = |title: &str, vals: &[(&str, LineStyle, &Vec<Complex64>)]| -> (Panel, Panel) {
        let mut a = Panel::new(
            format!("{title}: real part"),
            freq_axis(),
            Axis::linear("Re λ (W/m)"),
        )
        .with_legend(Legend::Auto);
        let mut b = Panel::new(
            format!("{title}: imaginary part"),
            freq_axis(),
            Axis::linear("Im λ (W/m)"),
        )
        .with_legend(Legend::Hidden);
        for (l, st, v) in vals {
            a = a.with_series(
                Series::new(*l, freqs.to_vec(), v.iter().map(|z| z.re).collect()).with_style(*st),
            );
            b = b.with_series(
                Series::new(*l, freqs.to_vec(), v.iter().map(|z| z.im).collect()).with_style(*st),
            );
        }
        (a, b)
    };
    let c9 = [
        curve("rotation mode λ", LineStyle::Solid, &l_rot),
        curve("displacement mode λ", LineStyle::Dashed, &l_disp),
    ];
    out.push(FigureOut {
        name: "fig9".into(),
        caption: "Two-point contact: eigenvalues λ1, λ2 of the wear matrix P_ij(ω) of Part 2 eq. (3) (W per metre of ripple); solid: rotation mode, dashed: displacement mode; a mode grows where Re λ < 0.".into(),
        csv: curves_csv(freqs, &[("lambda", &c9)]),
        figure: grid_figure(
            "Fig. 9 — wear eigenvalues",
            vec![re_im("eigenvalues", &[("rotation mode", LineStyle::Solid, &l_rot), ("displacement mode", LineStyle::Dashed, &l_disp)])],
            1600,
            600,
        ),
    });
    let c10 = [
        curve("rotation mode", LineStyle::Solid, &r_rot),
        curve("displacement mode", LineStyle::Dashed, &r_disp),
    ];
    out.push(FigureOut {
        name: "fig10".into(),
        caption: "Eigenvector ratios Δ_A : Δ_B of the modes of Fig. 9 (solid rotation mode, dashed displacement mode), tracked continuously over frequency.".into(),
        csv: curves_csv(freqs, &[("ratio", &c10)]),
        figure: grid_figure("Fig. 10 — eigenvector ratios Δ_A : Δ_B", vec![amp_phase("ratio", "|Δ_A : Δ_B|", freqs, &c10, false, 1.0)], 1600, 600),
    });
    // Extra: the four sign combinations of the steady creepages (README correction 6)
    let mut csig = Vec::new();
    let (x0, y0) = (
        model.operating.creepage_longitudinal.abs(),
        model.operating.creepage_lateral.abs(),
    );
    for ((sx, sy), st) in [(1.0, -1.0), (1.0, 1.0), (-1.0, -1.0), (-1.0, 1.0)]
        .iter()
        .zip([
            LineStyle::Solid,
            LineStyle::Dashed,
            LineStyle::DashDot,
            LineStyle::Dotted,
        ])
    {
        let r = response::compute(
            &variant(
                deck,
                &[
                    format!("contact.creepage_longitudinal={}", sx * x0),
                    format!("contact.creepage_lateral={}", sy * y0),
                ],
            )?,
            ContactModel::HighSpin,
            freqs,
        )?;
        let label = format!(
            "ξ_x0 {} ξ_y0 {}",
            if *sx > 0.0 { "+" } else { "−" },
            if *sy > 0.0 { "+" } else { "−" }
        );
        csig.push(curve(&label, st, &r.combined()["w_w"]));
    }
    let re_panel = |title: &str| {
        let mut a =
            Panel::new(title, freq_axis(), Axis::linear("Re W′ (W)")).with_legend(Legend::Auto);
        for c in &csig {
            a = a.with_series(
                Series::new(
                    c.label.clone(),
                    freqs.to_vec(),
                    c.values.iter().map(|z| z.re).collect(),
                )
                .with_style(c.style),
            );
        }
        a
    };
    let (_, ph) = amp_phase("W′", "W′ (W)", freqs, &csig, false, 1.0);
    out.push(FigureOut {
        name: "signs".into(),
        caption: format!("Re W′ and the phase of W′ (high-spin model, {}) for the four sign combinations of the steady creepages (|ξx0| = {:e}, |ξy0| = {:e}; Part 2 gives only ±). The sign of ξx0 decides the sign of the longitudinal dissipation terms (Part 2 §2.1.9).", ripple_text(model), x0, y0),
        csv: curves_csv(freqs, &[("w", &csig)]),
        figure: Figure::new("Steady-creepage signs: W′ for the four combinations", (1600, 600)).with_grid(1, 2).with_plot(re_panel("Re W′")).with_plot(ph),
    });
    // issue 12: the exact contact law beside the other two
    out.extend(exact::figures(
        model,
        freqs,
        surface_freqs,
        ks,
        &rail,
        &lo,
        &hi,
    )?);
    Ok(out)
}
