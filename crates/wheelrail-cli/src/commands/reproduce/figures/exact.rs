//! Report figures of the exact contact law (issue 12, `docs/model/exact_law.md` §8): Fig. 2
//! with the exact law beside the low- and high-spin laws, Fig. 7a for the exact law on a
//! coarser K grid, and the solved patch (traction, stick/slip map) with the table of each
//! law's steady forces and Jacobian at the reference state.

use super::*;
use wheelrail::case::{SinglePointCase, SteadyContact};
use wheelrail::contact::exact::CellState;
use wheelrail_io::outputs::response::ResponseSet;

/// Every `EXACT_K_STRIDE`-th K of the Fig. 7 grid (and the last) for the exact map: each K
/// costs one steady solve and its Jacobian (`exact_law.md` §8).
pub const EXACT_K_STRIDE: usize = 4;

/// The exact-law figures for `model`, with the low- and high-spin responses `lo`, `hi` of
/// Figs 1–2 and the rail receptances `rail` at `surface_freqs` of Fig. 7.
#[allow(clippy::too_many_arguments)]
pub fn figures(
    model: &Model,
    freqs: &[f64],
    surface_freqs: &[f64],
    ks: &[f64],
    rail: &[RailReceptance],
    lo: &ResponseSet,
    hi: &ResponseSet,
) -> Result<Vec<FigureOut>, CliError> {
    let mut out = Vec::new();
    let ex = response::compute(model, ContactModel::Exact, freqs)?;
    let mut mk = *model;
    mk.contact.transient = wheelrail::params::Transient::Kalker { cells_per_axis: 20 };
    let exk = response::compute(&mk, ContactModel::Exact, freqs)?;
    let (l, h, e, k) = (lo.combined(), hi.combined(), ex.combined(), exk.combined());
    let three = |key: &str| {
        [
            curve("low spin", LineStyle::Solid, &l[key]),
            curve("high spin", LineStyle::Dashed, &h[key]),
            curve("exact", LineStyle::DashDot, &e[key]),
            curve("exact, Kalker factors", LineStyle::Dotted, &k[key]),
        ]
    };
    let (qx, qy, rt, w) = (
        three("qx_n"),
        three("qy_n"),
        three("r_theta_m"),
        three("w_w"),
    );
    let n = model.contact.exact.cells_per_axis;
    out.push(FigureOut {
        name: "exact_fig2".into(),
        caption: format!("Fig. 2 with the exact contact law (Kalker's three-dimensional rolling theory by boundary elements on {n} × {n} cells across the Hertz patch, linearised with its exact Jacobian and load term; exact_law.md) beside the low-spin (solid) and high-spin (dashed) laws: exact law with the brush-model transient factors (dash-dot) and with Kalker's exact non-steady factors (dotted, contact.transient = kalker): (a) Q′x, (b) Q′y, (c) rθ, (d) W′. Input {} together.", ripple_text(model)),
        csv: curves_csv(freqs, &[("qx", &qx), ("qy", &qy), ("rtheta", &rt), ("w", &w)]),
        figure: grid_figure(
            "Fig. 2 — exact contact law beside the low- and high-spin laws",
            vec![
                amp_phase("(a) longitudinal force Q′x", "Q′x (N)", freqs, &qx, false, 1.0),
                amp_phase("(b) lateral force Q′y", "Q′y (N)", freqs, &qy, false, 1.0),
                amp_phase("(c) contact displacement rθ", "rθ (mm)", freqs, &rt, true, 1e3),
                amp_phase("(d) frictional power W′", "W′ (W)", freqs, &w, false, 1.0),
            ],
            1600,
            500,
        ),
    });
    // Fig 7a, exact law, coarser K grid
    let mut kc: Vec<f64> = ks.iter().step_by(EXACT_K_STRIDE).copied().collect();
    if let Some(end) = ks.last() {
        if (ks.len() - 1) % EXACT_K_STRIDE != 0 {
            kc.push(*end);
        }
    }
    let z = wheelrail::study::growth_map(model, ContactModel::Exact, &kc, rail)?;
    out.push(surface_figure(
        "exact_fig7a",
        "Fig. 7a — Re W′ over frequency and K, exact contact law",
        &format!("As Fig. 7a with the exact contact law ({n} × {n} cells, brush factors) on every {EXACT_K_STRIDE}th K of Fig. 7's grid ({} values of K from {} to {}; each K is one steady solve and its Jacobian). Blue: Re W′ < 0, the ripple grows; red: it is worn away.", kc.len(), num(kc[0]), num(*kc.last().unwrap_or(&kc[0]))),
        &kc,
        surface_freqs,
        z,
    ));
    out.push(patch_figure(model)?);
    Ok(out)
}

/// The solved patch at the reference state (p_x, p_y, stick/slip) and the table of the three
/// laws' steady forces, Jacobians and load terms (quasi-static, f = 0) as its CSV.
fn patch_figure(model: &Model) -> Result<FigureOut, CliError> {
    let case = SinglePointCase::new(model, ContactModel::Exact)?;
    let law = match case.contact() {
        SteadyContact::Exact(l) => l,
        _ => return Err(CliError::Usage("the exact law was expected".into())),
    };
    let sol = law.solution();
    let (g, nrm, t) = (&sol.grid, &sol.state.normal, &sol.state.tangential);
    let xs: Vec<f64> = (0..g.nx()).map(|i| g.x_m(i) * 1e3).collect();
    let ys: Vec<f64> = (0..g.ny()).map(|j| g.y_m(j) * 1e3).collect();
    let field = |f: &dyn Fn(usize) -> f64| -> Vec<Vec<f64>> {
        (0..g.ny())
            .map(|j| (0..g.nx()).map(|i| f(g.index(i, j))).collect())
            .collect()
    };
    let inside = |c: usize| nrm.pressure_pa[c] > 0.0;
    let px = field(&|c| {
        if inside(c) {
            t.traction_x_pa[c] / 1e6
        } else {
            f64::NAN
        }
    });
    let py = field(&|c| {
        if inside(c) {
            t.traction_y_pa[c] / 1e6
        } else {
            f64::NAN
        }
    });
    let st = field(&|c| match t.state[c] {
        CellState::Exterior => f64::NAN,
        CellState::Stick => -1.0,
        CellState::Slip => 1.0,
    });
    let map = |title: &str, z: Vec<Vec<f64>>, label: &str| {
        Surface::new(
            title,
            Axis::linear("x (mm), rolling direction"),
            Axis::linear("y (mm), lateral"),
            xs.clone(),
            ys.clone(),
            z,
            label,
        )
    };
    let mut stick = map("(c) stick (blue) and slip (red)", st, "state");
    stick.zero_contour = false;
    let stick = stick.with_end_labels("stick", "slip").with_limit(1.0);
    let fig = Figure::new(
        "The exact contact patch at the reference state",
        (1800, 700),
    )
    .with_grid(1, 3)
    .with_plot(map("(a) traction p_x on the wheel", px, "p_x (MPa)"))
    .with_plot(map("(b) traction p_y on the wheel", py, "p_y (MPa)"))
    .with_plot(stick);
    // the table: each law's steady forces and quasi-static law against the exact one
    let mut csv = String::from("law,qx0_n,qy0_n,mz0_nm,w0_w,s_xx_n,s_xy_n,s_xs_nm,s_yx_n,s_yy_n,s_ys_nm,s_zx_nm,s_zy_nm,s_zs_nm2,p_x,p_y,p_z_m\n");
    let mut text = Vec::new();
    for which in [
        ContactModel::LowSpin,
        ContactModel::HighSpin,
        ContactModel::Exact,
    ] {
        let c = SinglePointCase::new(model, which)?;
        let s = c.steady();
        let lw = c.law(0.0)?;
        let mut row = format!(
            "{},{:e},{:e},{:e},{:e}",
            which.name(),
            s.qx0_n,
            s.qy0_n,
            s.mz0_nm,
            s.w0_w
        );
        for r in &lw.s_matrix {
            for z in r {
                row.push_str(&format!(",{:e}", z.re));
            }
        }
        for z in &lw.load_term {
            row.push_str(&format!(",{:e}", z.re));
        }
        csv.push_str(&row);
        csv.push('\n');
        text.push(format!(
            "{}: Q_x0 = {:.0} N, Q_y0 = {:.0} N, M_z0 = {:.1} N m, W0 = {:.0} W, S_xx = {:.3e} N, S_yy = {:.3e} N, S_zs = {:.3e} N m², ∂Q_x/∂P = {:.3}",
            which.name(), s.qx0_n, s.qy0_n, s.mz0_nm, s.w0_w, lw.s_matrix[0][0].re, lw.s_matrix[1][1].re, lw.s_matrix[2][2].re, lw.load_term[0].re
        ));
    }
    let d = &law.diagnostics;
    Ok(FigureOut {
        name: "exact_patch".into(),
        caption: format!("The exact solution at the reference state ({} × {} cells across the Hertz patch, a = {} mm, b = {} mm; ξx0 = {:e}, ξy0 = {:e}, spin {} 1/m, μ = {}): (a), (b) traction on the wheel, (c) stick (blue) and slip (red) areas, {} of {} contact cells slipping (residual {:.1e}). The table (CSV) gives each law's steady forces and quasi-static linearised law (f = 0; low spin: secant): {}.",
            d.cells_per_axis, d.cells_per_axis, num(law.hertz.a_m * 1e3), num(law.hertz.b_m * 1e3), law.creepages.longitudinal, law.creepages.lateral, num(law.creepages.spin_per_m), law.friction, d.slip_cells, d.contact_cells, d.residual, text.join("; ")),
        csv,
        figure: fig,
    })
}
