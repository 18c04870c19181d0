//! The reference state of `wheelrail contact --json` (K = 51, P = 50 kN, E = 207 GPa,
//! ν = 0.3, μ = 0.4, ξ = (1.45e-3, −1.45e-3), φ = 0.1542 1/m) solved exactly: Hertz check,
//! steady forces at 20/40/80 cells with Richardson extrapolation, the Jacobian, and Kalker's
//! coefficients from the linear limit. `cargo run --release -p wheelrail-contact --example reference`
use wheelrail_contact::*;

fn main() -> Result<()> {
    let material = Material::from_young(207e9, 0.3)?;
    let (a, b) = (2.8701659150166883e-3, 23.07766405225811e-3);
    let gap = Gap::Quadratic {
        coeff_x_per_m: 1.0869565217391304,
        coeff_y_per_m: 0.042625745950554135,
    };
    let creep = Creepage {
        xi_x: 1.45e-3,
        xi_y: -1.45e-3,
        spin_per_m: 0.15421818086979738,
    };
    let problem = SteadyProblem {
        gap: gap.clone(),
        load_n: 50e3,
        creepage: creep,
        friction: 0.4,
    };
    let (no, to) = (NormalOptions::default(), TangentialOptions::default());
    // W = −V(F·ξ + M_z φ) at V = 27.8 m/s (conventions.md §3; the core's mean_power_w).
    let power = |f: &Forces| {
        -27.8 * (f.fx_n * creep.xi_x + f.fy_n * creep.xi_y + f.mz_nm * creep.spin_per_m)
    };
    let mut forces = Vec::new();
    for n in [20usize, 40, 80] {
        let grid = Grid::covering(a, b, n, n, 0.05)?;
        let solver = Solver::new(grid.clone(), material);
        let state = solver.steady_rolling(&problem, &no, &to)?;
        let (am, bm) = state.normal.moment_semi_axes_m(&grid);
        let t = &state.tangential;
        println!(
            "n = {n}: a = {:.4} mm, b = {:.3} mm, δ = {:.3} µm; Fx = {:.1} N, Fy = {:.1} N, Mz = {:.2} N m, \
             W = {:.0} W (grid ∬p·s: {:.0} W), slip cells {}/{}, residual {:.1e}, Newton {}, products {}",
            am * 1e3,
            bm * 1e3,
            state.normal.approach_m * 1e6,
            t.forces.fx_n,
            t.forces.fy_n,
            t.forces.mz_nm,
            power(&t.forces),
            27.8 * t.dissipation,
            t.slip_cells(),
            state.normal.contact_cells,
            t.residual,
            t.newton_iterations,
            t.gmres_iterations
        );
        forces.push([
            t.forces.fx_n,
            t.forces.fy_n,
            t.forces.mz_nm,
            power(&t.forces),
        ]);
        if n == 40 {
            let j = solver.jacobian(&state, &to)?;
            println!("  Jacobian (rows Fx, Fy, Mz; columns ξx, ξy, φ, P):");
            for row in j.matrix {
                println!(
                    "    {:>12.4e} {:>12.4e} {:>12.4e} {:>12.4e}",
                    row[0], row[1], row[2], row[3]
                );
            }
        }
    }
    let ex: Vec<f64> = (0..4)
        .map(|k| richardson(forces[1][k], forces[2][k], 1.0))
        .collect();
    println!(
        "extrapolated (40, 80): Fx = {:.1} N, Fy = {:.1} N, Mz = {:.2} N m, W = {:.0} W",
        ex[0], ex[1], ex[2], ex[3]
    );
    let (k, k1, k2) = kalker_extrapolated(&material, a, b, 40)?;
    for (name, c) in [("40", k1), ("80", k2), ("extrapolated", k)] {
        println!(
            "Kalker {name}: C11 = {:.4}, C22 = {:.4}, C23 = {:.4} (reciprocal {:.4}), C33 = {:.4}",
            c.c11, c.c22, c.c23, c.c23_reciprocal, c.c33
        );
    }
    Ok(())
}
