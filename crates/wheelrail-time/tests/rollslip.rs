//! Roll–slip (time_domain.md §7): with constant μ the perturbation decays (Part 2's linear
//! stability conclusion, here nonlinearly): σ = −31 1/s measured; the falling-friction
//! case (μ_s 0.6 → μ_k 0.3 over 0.05 m/s) decays too (σ = −35 1/s, time_domain.md §9).

use wheelrail::Model;
use wheelrail_time::creep::{Friction, LawKind};
use wheelrail_time::rollslip::{roll_slip, RollSlipOptions};

use crate::common::reference_fit as fit;

#[test]
fn constant_friction_decays_and_falling_friction_is_finite() {
    let m = Model::reference();
    let mut rates = Vec::new();
    for friction in [
        None,
        Some(Friction::Falling {
            static_mu: 0.6,
            kinetic_mu: 0.3,
            decay_speed_m_s: 0.05,
        }),
    ] {
        let mut o = RollSlipOptions::default();
        o.pass.law = LawKind::FullSlip { tabulated: true };
        o.pass.friction = friction;
        o.pass.duration_s = 0.2;
        let r = roll_slip(&m, fit(), &o).unwrap();
        eprintln!(
            "{friction:?}: σ = {:.2} 1/s, first {:?}, last {:?}",
            r.growth_rate_per_s,
            r.envelope[0],
            r.envelope.last()
        );
        rates.push(r.growth_rate_per_s);
    }
    assert!(rates[0] < 0.0, "constant μ must decay: σ = {}", rates[0]);
    assert!(rates[1].is_finite());
}
