//! One workload for instruction counting (issue 11 §5), e.g.
//! `valgrind --tool=callgrind --toggle-collect='*measured*' target/release/examples/loop_cost disc-rigid`:
//! the closed loop (high spin, the deck's Δ and ψ) at 1000 log-spaced frequencies 20–2500 Hz
//! on receptances computed beforehand (`cont`, `disc`, `disc-rigid`, and `two-…` for the
//! two-point loop), or the receptances themselves (`recept-cont`, `recept-disc`).

use wheelrail::case::{Case, ContactModel};
use wheelrail::params::{FrequencyGrid, Spacing, SupportLayout, WheelModel};
use wheelrail::track::layout::RailTrack;
use wheelrail::track::receptance::RailReceptance;
use wheelrail::wheel::RigidWheelset;
use wheelrail::{Complex64, Model, Result};

fn model(discrete: bool, rigid: bool) -> Model {
    let mut m = Model::reference();
    if discrete {
        m.layout.support = SupportLayout::Discrete;
        m.layout.position_m = 0.3;
    }
    if rigid {
        let mut w = RigidWheelset::coach_920mm();
        w.rolling_radius_m = m.wheel.radius_m;
        m.wheel_model = WheelModel::Rigid(w);
    }
    m
}

#[inline(never)]
fn measured_loop(case: &Case, rails: &[RailReceptance]) -> Result<Complex64> {
    let mut acc = Complex64::new(0.0, 0.0);
    for r in rails {
        let [d, p] = case.solve_deck(r)?;
        acc += d.w_w() + p.w_w();
    }
    Ok(acc)
}

#[inline(never)]
fn measured_receptances(rail: &RailTrack, freqs: &[f64]) -> Result<usize> {
    Ok(rail.sweep(freqs)?.len())
}

fn main() -> Result<()> {
    let what = std::env::args().nth(1).unwrap_or_else(|| "cont".into());
    let freqs = FrequencyGrid {
        start_hz: 20.0,
        stop_hz: 2500.0,
        points: 1000,
        spacing: Spacing::Log,
    }
    .frequencies_hz();
    let (two, rest) = match what.strip_prefix("two-") {
        Some(r) => (true, r.to_string()),
        None => (false, what.clone()),
    };
    let which = if two {
        ContactModel::TwoPoint
    } else {
        ContactModel::HighSpin
    };
    match rest.as_str() {
        "recept-cont" | "recept-disc" => {
            let rail = RailTrack::new(&model(rest == "recept-disc", false))?;
            println!("{what}: {}", measured_receptances(&rail, &freqs)?);
        }
        _ => {
            let m = model(rest != "cont", rest == "disc-rigid");
            let rails = RailTrack::new(&m)?.sweep(&freqs)?;
            let case = Case::new(&m, which)?;
            println!("{what}: {}", measured_loop(&case, &rails)?);
        }
    }
    Ok(())
}
