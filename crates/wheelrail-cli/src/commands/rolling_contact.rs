//! `wheelrail rolling-contact`: the exact rolling-contact solution of the deck's single
//! contact (`docs/model/exact_law.md` §6): Kalker coefficients, steady forces, Jacobian, and
//! the traction, slip and stick/slip map on the grid.

use wheelrail::contact::exact::CellState;
use wheelrail_io::outputs::rolling_contact as rc;

use crate::output::outln;
use crate::{CliError, DeckArgs};
use wheelrail_io::write::write_atomic;

/// Solve the deck's contact with Kalker's exact theory and print the coefficients and
/// the solution (`--json` adds the per-cell fields; `--csv FILE` writes one row per cell).
#[derive(clap::Args, Debug)]
pub struct RollingContactCmd {
    /// Print one JSON object (with the per-cell fields) instead of a summary.
    #[arg(long)]
    json: bool,
    /// Write the per-cell fields (x, y, pressure, traction, slip, state) to this CSV file.
    #[arg(long, value_name = "FILE")]
    csv: Option<std::path::PathBuf>,
}

impl RollingContactCmd {
    /// Run.
    pub fn run(&self, args: &DeckArgs) -> Result<(), CliError> {
        let deck = super::load_deck(args)?;
        let model = deck.validate()?;
        let (case, k) = rc::solve(&model)?;
        let law = rc::exact_law(&case)?;
        if let Some(path) = &self.csv {
            write_atomic(path, rc::fields_csv(law).as_bytes())?;
        }
        if self.json {
            let v = rc::rolling_contact_json(&model, &case, &k, true)?;
            outln!("{}", wheelrail_io::outputs::json_string(&v)?)?;
            return Ok(());
        }
        let (h, d, s) = (&law.hertz, &law.diagnostics, &law.steady);
        outln!(
            "Exact rolling contact (Kalker's 3-D theory, {} x {} cells across the patch)",
            d.cells_per_axis,
            d.cells_per_axis
        )?;
        outln!(
            "  patch: a = {:.4} mm, b = {:.4} mm, a/b = {:.4}, p0 = {:.4e} Pa",
            h.a_m * 1e3,
            h.b_m * 1e3,
            h.g,
            h.p0_pa
        )?;
        outln!(
            "  creepages: xi_x0 = {:.4e}, xi_y0 = {:.4e}, spin = {:.4e} 1/m; mu = {}",
            law.creepages.longitudinal,
            law.creepages.lateral,
            law.creepages.spin_per_m,
            law.friction
        )?;
        let c33 = k.c33.map_or("-".to_string(), |c| format!("{c:.4}"));
        outln!(
            "  Kalker ({}): C11 = {:.4}, C22 = {:.4}, C23 = {:.4}, C33 = {c33}",
            match model.contact.kalker {
                wheelrail::params::KalkerSource::Table => "table",
                wheelrail::params::KalkerSource::Solver => "solver",
            },
            k.c11,
            k.c22,
            k.c23
        )?;
        outln!(
            "  steady: Qx0 = {:.1} N, Qy0 = {:.1} N, Mz0 = {:.3} N m, W0 = {:.2} W",
            s.qx0_n,
            s.qy0_n,
            s.mz0_nm,
            s.w0_w
        )?;
        outln!(
            "  Jacobian (rows Qx [N], Qy [N], Mz [N m]; columns xi_x, xi_y, xi_s [1/m], P [N]):"
        )?;
        for row in &law.jacobian {
            let cells: Vec<String> = row.iter().map(|x| format!("{x:>12.4e}")).collect();
            outln!("    {}", cells.join(" "))?;
        }
        let t = &law.solution().state.tangential;
        let stick = t.state.iter().filter(|s| **s == CellState::Stick).count();
        outln!(
            "  cells: {} in contact, {} stick, {} slip; residual {:.2e}, {} Newton steps, {} operator products",
            d.contact_cells,
            stick,
            d.slip_cells,
            d.residual,
            d.newton_iterations,
            d.operator_products
        )?;
        Ok(())
    }
}
