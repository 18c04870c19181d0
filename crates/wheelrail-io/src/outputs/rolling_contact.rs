//! `wheelrail rolling-contact`: the exact solver's solution for the deck's single contact
//! (`docs/model/exact_law.md` §6) — the patch, the Kalker coefficients of the deck's source,
//! the steady forces, W0, the Jacobian with its load column, the solver's diagnostics and the
//! fields on the grid (pressure, traction, slip, stick/slip map). Also the extra keys of
//! `creep --model exact --json` ([`exact_diagnostics_json`]).

use serde_json::json;
use wheelrail::case::{ContactModel, SinglePointCase, SteadyContact};
use wheelrail::contact::exact::{CellState, ExactLaw};
use wheelrail::contact::kalker::KalkerCoefficients;
use wheelrail::Model;

use crate::error::{Error, Result};

/// The name of a cell state in the outputs: `exterior`, `stick` or `slip`.
pub fn state_name(s: CellState) -> &'static str {
    match s {
        CellState::Exterior => "exterior",
        CellState::Stick => "stick",
        CellState::Slip => "slip",
    }
}

/// The solver's residual, grid and diagnostics of an exact law (the keys that
/// `creep --model exact --json` adds to those of every law, `exact_law.md` §6).
pub fn exact_diagnostics_json(law: &ExactLaw) -> serde_json::Value {
    let d = &law.diagnostics;
    let grid = &law.solution().grid;
    json!({
        "residual": d.residual,
        "normal_residual": d.normal_residual,
        "grid": {
            "cells_per_axis": d.cells_per_axis,
            "nx": grid.nx(),
            "ny": grid.ny(),
            "dx_m": grid.dx_m(),
            "dy_m": grid.dy_m(),
        },
        "newton_iterations": d.newton_iterations,
        "operator_products": d.operator_products,
        "contact_cells": d.contact_cells,
        "stick_cells": d.stick_cells,
        "slip_cells": d.slip_cells,
        "grid_dissipation_w": d.grid_dissipation_w,
    })
}

/// The exact law of the deck's single contact and the Kalker coefficients of the deck's
/// source (`contact.kalker`) at its patch.
///
/// # Errors
/// [`Error::Compute`] from the solver (grid, non-convergence) or the geometry.
pub fn solve(model: &Model) -> Result<(SinglePointCase, KalkerCoefficients)> {
    let case = SinglePointCase::new(model, ContactModel::Exact)?;
    let kalker = KalkerCoefficients::for_options(
        case.hertz().g,
        model.material.poisson_ratio,
        &model.contact,
    )?;
    Ok((case, kalker))
}

fn exact_of(case: &SinglePointCase) -> Result<&ExactLaw> {
    match case.contact() {
        SteadyContact::Exact(l) => Ok(l),
        _ => Err(Error::Usage("rolling-contact needs the exact law".into())),
    }
}

/// The JSON object of `wheelrail rolling-contact --json` (`exact_law.md` §6). With
/// `fields`, the per-cell arrays (`cells`: x_m, y_m, pressure_pa, traction_x_pa,
/// traction_y_pa, slip_x, slip_y, state; index i·ny + j).
///
/// `case` and `k` from [`solve`].
///
/// # Errors
/// [`Error::Usage`] if the case is not the exact law.
pub fn rolling_contact_json(
    model: &Model,
    case: &SinglePointCase,
    k: &KalkerCoefficients,
    fields: bool,
) -> Result<serde_json::Value> {
    let law = exact_of(case)?;
    let h = &law.hertz;
    let c = &law.creepages;
    let s = &law.steady;
    let mut v = json!({
        "patch": {
            "a_m": h.a_m, "b_m": h.b_m, "g": h.g, "c_m": h.c_m, "p0_pa": h.p0_pa,
            "load_n": h.load_n,
        },
        "creepages": {
            "xi_x0": c.longitudinal, "xi_y0": c.lateral, "spin_per_m": c.spin_per_m,
        },
        "friction": law.friction,
        "speed_m_s": law.speed_m_s,
        "kalker": {
            "source": match model.contact.kalker {
                wheelrail::params::KalkerSource::Table => "table",
                wheelrail::params::KalkerSource::Solver => "solver",
            },
            "c11": k.c11, "c22": k.c22, "c23": k.c23, "c33": k.c33,
        },
        "qx0_n": s.qx0_n,
        "qy0_n": s.qy0_n,
        "mz0_nm": s.mz0_nm,
        "w0_w": s.w0_w,
        "jacobian": law.jacobian,
        "jacobian_rows": ["qx_n", "qy_n", "mz_nm"],
        "jacobian_columns": ["xi_x", "xi_y", "xi_s_per_m", "load_n"],
        "diagnostics": exact_diagnostics_json(law),
    });
    if fields {
        let sol = law.solution();
        let (grid, n, t) = (&sol.grid, &sol.state.normal, &sol.state.tangential);
        let (mut xs, mut ys) = (
            Vec::with_capacity(grid.len()),
            Vec::with_capacity(grid.len()),
        );
        for i in 0..grid.nx() {
            for j in 0..grid.ny() {
                xs.push(grid.x_m(i));
                ys.push(grid.y_m(j));
            }
        }
        let states: Vec<&str> = t.state.iter().map(|s| state_name(*s)).collect();
        if let Some(o) = v.as_object_mut() {
            o.insert(
                "cells".into(),
                json!({
                    "x_m": xs, "y_m": ys,
                    "pressure_pa": n.pressure_pa,
                    "traction_x_pa": t.traction_x_pa, "traction_y_pa": t.traction_y_pa,
                    "slip_x": t.slip_x, "slip_y": t.slip_y,
                    "state": states,
                }),
            );
        }
    }
    Ok(v)
}

/// The fields of the solved patch as CSV, one row per cell: `x_m,y_m,pressure_pa,
/// traction_x_pa,traction_y_pa,slip_x,slip_y,state` (`exact_law.md` §6).
pub fn fields_csv(law: &ExactLaw) -> String {
    let sol = law.solution();
    let (grid, n, t) = (&sol.grid, &sol.state.normal, &sol.state.tangential);
    let mut out =
        String::from("x_m,y_m,pressure_pa,traction_x_pa,traction_y_pa,slip_x,slip_y,state\n");
    for i in 0..grid.nx() {
        for j in 0..grid.ny() {
            let c = grid.index(i, j);
            out.push_str(&format!(
                "{:e},{:e},{:e},{:e},{:e},{:e},{:e},{}\n",
                grid.x_m(i),
                grid.y_m(j),
                n.pressure_pa[c],
                t.traction_x_pa[c],
                t.traction_y_pa[c],
                t.slip_x[c],
                t.slip_y[c],
                state_name(t.state[c])
            ));
        }
    }
    out
}

/// The exact law of a solved case (for the command line's text and CSV outputs).
///
/// # Errors
/// [`Error::Usage`] if the case is not the exact law.
pub fn exact_law(case: &SinglePointCase) -> Result<&ExactLaw> {
    exact_of(case)
}
