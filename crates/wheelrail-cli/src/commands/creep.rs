//! `wheelrail creep`: the steady creep forces and the linearised contact law at one frequency.

use wheelrail::case::{ContactModel, SinglePointCase, TwoPointCase};
use wheelrail::contact::{LinearisedLaw, SteadyForces};

use crate::output::outln;
use crate::{CliError, DeckArgs};

/// Steady forces, W0 and the linearised law Q′ = S·[ξ′x, ξ′y, ξ′s] + p·P′ at one frequency.
#[derive(clap::Args, Debug)]
pub struct CreepCmd {
    /// Contact model.
    #[arg(long, default_value = "high-spin", value_parser = ["low-spin", "high-spin", "two-point", "exact"])]
    model: String,
    /// Frequency at which the law is linearised (Hz); matters for transient creep.
    #[arg(long, default_value_t = 1000.0, allow_hyphen_values = true)]
    freq_hz: f64,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

fn print_law(name: &str, steady: &SteadyForces, law: &LinearisedLaw) -> Result<(), CliError> {
    outln!("{name}")?;
    outln!(
        "  steady: Qx0 = {:.1} N, Qy0 = {:.1} N, Mz0 = {:.3} N m, W0 = {:.2} W",
        steady.qx0_n,
        steady.qy0_n,
        steady.mz0_nm,
        steady.w0_w
    )?;
    outln!("  S (rows Qx [N], Qy [N], Mz [N m]; columns xi_x, xi_y, xi_s [1/m]):")?;
    for row in &law.s_matrix {
        let cells: Vec<String> = row
            .iter()
            .map(|z| format!("{:>11.4e} {:+.4e}i", z.re, z.im))
            .collect();
        outln!("    {}", cells.join("   "))?;
    }
    let p: Vec<String> = law
        .load_term
        .iter()
        .map(|z| format!("{:.4e} {:+.4e}i", z.re, z.im))
        .collect();
    outln!("  load term dQ/dP (-, -, m): {}", p.join(", "))
}

impl CreepCmd {
    /// Run.
    pub fn run(&self, args: &DeckArgs) -> Result<(), CliError> {
        let deck = super::load_deck(args)?;
        let which = ContactModel::from_name(&self.model)
            .ok_or_else(|| CliError::Usage(format!("unknown model `{}`", self.model)))?;
        let model = deck.validate_for(&[which])?;
        wheelrail_io::deck::check_frequency_hz("--freq-hz", self.freq_hz)
            .map_err(CliError::Usage)?;
        if self.json {
            let out = wheelrail_io::outputs::creep_json(&model, which, self.freq_hz)?;
            outln!("{}", wheelrail_io::outputs::json_string(&out)?)?;
            return Ok(());
        }
        match which {
            ContactModel::TwoPoint => {
                let case = TwoPointCase::new(&model)?;
                let laws = case.laws(self.freq_hz)?;
                let pts = &case.contact().points;
                for (i, n) in ["A", "B"].iter().enumerate() {
                    print_law(
                        &format!(
                            "point {n}: y = {:.2} mm, xi_x0 = {:.4e}, xi_y0 = {:.4e}",
                            pts[i].y_m * 1e3,
                            pts[i].law.creepages.longitudinal,
                            pts[i].law.creepages.lateral
                        ),
                        &pts[i].law.steady,
                        &laws[i],
                    )?;
                }
            }
            _ => {
                let case = SinglePointCase::new(&model, which)?;
                let law = case.law(self.freq_hz)?;
                print_law(
                    &format!("{} law at {} Hz", which.name(), self.freq_hz),
                    case.steady(),
                    &law,
                )?;
            }
        }
        Ok(())
    }
}
