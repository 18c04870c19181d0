//! Roll–slip map (time_domain.md §7, §9): growth rate σ (1/s) of a kicked steady state over
//! K × steady creepage, with constant and falling friction, full-slip law. CSV on stdout:
//! `conformity,creepage,friction,growth_rate_per_s,mean_slip_fraction`.
use wheelrail::Model;
use wheelrail_time::creep::{Friction, LawKind};
use wheelrail_time::rail::{RailFit, RailFitOptions};
use wheelrail_time::rollslip::{roll_slip, RollSlipOptions};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let base = Model::reference();
    let fit = RailFit::new(&base, RailFitOptions::default())?;
    println!("conformity,creepage,friction,growth_rate_per_s,mean_slip_fraction");
    for k in [20.0, 51.0, 100.0] {
        for xi in [0.0, 1.45e-3, 5e-3] {
            for (name, fr) in [
                ("constant", None),
                (
                    "falling",
                    Some(Friction::Falling {
                        static_mu: 0.6,
                        kinetic_mu: 0.3,
                        decay_speed_m_s: 0.05,
                    }),
                ),
            ] {
                let mut m = base;
                m.operating.conformity = k;
                m.operating.creepage_longitudinal = xi;
                m.operating.creepage_lateral = -xi;
                let mut o = RollSlipOptions::default();
                o.pass.law = LawKind::FullSlip { tabulated: true };
                o.pass.friction = fr;
                o.pass.duration_s = 0.2;
                let r = roll_slip(&m, &fit, &o)?;
                println!(
                    "{k},{xi},{name},{:.4},{:.4}",
                    r.growth_rate_per_s, r.mean_slip_fraction
                );
            }
        }
    }
    Ok(())
}
