//! `wheelrail simulate`: one nonlinear wheel pass in the time domain over the deck's
//! sinusoidal ripple (issue 13; `docs/model/time_domain.md`), its harmonic at V/λ with the
//! keys, units and phase reference of `wheelrail response`, a JSON summary, and the time
//! histories streamed to a CSV that appears atomically when the pass is complete.

use std::io::Write;
use std::ops::ControlFlow;
use std::path::Path;

use serde_json::json;
use wheelrail::Model;
use wheelrail_time::creep::LawKind;
use wheelrail_time::pass::{History, Pass, PassOptions, PassOutput};
use wheelrail_time::rail::{RailFit, RailFitOptions};
use wheelrail_time::roughness::{Ripple, Roughness};

use super::cpair;
use crate::spec::{TimeDeck, Value};
use crate::write::AtomicFile;
use crate::{Deck, Error, Result};

/// Names of the time-domain creep laws accepted by `simulate --model` (time_domain.md
/// §3.5): full slip with spin (`high-spin` is the same law), saturated Kalker with the
/// saturation-scaled lag (`low-spin` the same), transient FASTSIM 50 × 50.
pub const MODELS: &[&str] = &[
    "full-slip",
    "high-spin",
    "kalker-lag",
    "low-spin",
    "fastsim",
];

/// Columns of the history CSV, each with its unit (time_domain.md §3–4).
pub const HISTORY_COLUMNS: &[&str] = &[
    "time_s",
    "x_m",
    "p_n",
    "qx_n",
    "qy_n",
    "mz_nm",
    "xi_x",
    "xi_y",
    "xi_s_per_m",
    "slip_fraction",
    "w2_m",
    "w3_m",
    "phi_rad",
    "r_theta_m",
    "contact_offset_m",
    "w_w",
    "w_slip_w",
];

/// The time-domain deck values of a deck (`ripple.wavelength_m`, `simulate.*`).
pub fn time_deck(deck: &Deck) -> TimeDeck {
    let mut t = TimeDeck::reference();
    let fl = |k: &str, d: f64| match deck.value(k) {
        Some(Value::Float(x)) => x,
        Some(Value::Int(i)) => i as f64,
        _ => d,
    };
    t.ripple_wavelength_m = fl("ripple.wavelength_m", t.ripple_wavelength_m);
    t.ripple_ramp_periods = fl("ripple.ramp_periods", t.ripple_ramp_periods);
    t.step_s = fl("simulate.step_s", t.step_s);
    t.duration_s = fl("simulate.duration_s", t.duration_s);
    t.resolve_hz = fl("simulate.resolve_hz", t.resolve_hz);
    let int = |k: &str, d: u64| match deck.value(k) {
        Some(Value::Int(i)) => i.max(1) as u64,
        _ => d,
    };
    t.record_every = int("simulate.record_every", t.record_every as u64) as usize;
    t.passes = int("corrugate.passes", t.passes);
    t.update_every = int("corrugate.update_every", t.update_every);
    t.spectrum_every = int("corrugate.spectrum_every", t.spectrum_every);
    if let Some(Value::Str(w)) = deck.value("corrugate.wear_law") {
        t.wear_law = if w == "archard" {
            "archard"
        } else {
            "frictional-work"
        };
    }
    t.wear_coefficient = fl("corrugate.wear_coefficient", t.wear_coefficient);
    t.section_length_m = fl("corrugate.section_length_m", t.section_length_m);
    t.grid_spacing_m = fl("corrugate.grid_spacing_m", t.grid_spacing_m);
    t.run_in_m = fl("corrugate.run_in_m", t.run_in_m);
    t.max_relative_update = fl("corrugate.max_relative_update", t.max_relative_update);
    t.mix_speed_m_s = fl("corrugate.mix_speed_m_s", t.mix_speed_m_s);
    t.mix_load_n = fl("corrugate.mix_load_n", t.mix_load_n);
    t.mix_share = fl("corrugate.mix_share", t.mix_share);
    t
}

/// A prepared pass: the fitted rail, the pass and the law's name.
pub struct Simulation {
    /// Creep-law name as asked for.
    pub model_name: String,
    /// The time-domain deck values used.
    pub time: TimeDeck,
    /// The fitted rail (time_domain.md §2).
    pub fit: RailFit,
    /// The pass, ready to run.
    pub pass: Pass,
}

/// Build the pass for `model` (validated), the law `model_name` ([`MODELS`]) and an optional
/// duration override (s). Bad input (unknown law, a step too large for the ripple, a
/// wavelength below 2πa, a bad duration) is an input error (exit 2) naming the key.
pub fn prepare(
    deck: &Deck,
    model: &Model,
    model_name: &str,
    duration_s: Option<f64>,
) -> Result<Simulation> {
    let mut time = time_deck(deck);
    if let Some(d) = duration_s {
        if !(d.is_finite() && d > 0.0 && d <= 100.0) {
            return Err(Error::Usage(format!(
                "--duration-s = {d} is outside the allowed range (0, 100] s"
            )));
        }
        time.duration_s = d;
    }
    let law = LawKind::from_name(model_name).map_err(|_| {
        Error::Usage(format!(
            "unknown model `{model_name}` for simulate; allowed: {}",
            MODELS.join(", ")
        ))
    })?;
    let fit = RailFit::new(model, RailFitOptions::default())?;
    let rough = Roughness::Ripple(Ripple {
        displacement_m: model.ripple.displacement_m,
        rotation_rad: model.ripple.rotation_rad,
        wavelength_m: time.ripple_wavelength_m,
        ramp_periods: time.ripple_ramp_periods,
        periods: None,
    });
    let opts = PassOptions {
        law,
        step_s: time.step_s,
        duration_s: time.duration_s,
        resolve_hz: time.resolve_hz,
        record_every: time.record_every,
        ..Default::default()
    };
    let pass = Pass::new(model, &fit, rough, opts)?;
    Ok(Simulation {
        model_name: model_name.to_string(),
        time,
        fit,
        pass,
    })
}

/// One CSV row per recorded step of `h` (columns [`HISTORY_COLUMNS`]).
fn write_rows(w: &mut dyn Write, h: &History) -> std::io::Result<()> {
    for i in 0..h.time_s.len() {
        let row = [
            h.time_s[i],
            h.x_m[i],
            h.p_n[i],
            h.qx_n[i],
            h.qy_n[i],
            h.mz_nm[i],
            h.xi_x[i],
            h.xi_y[i],
            h.xi_s_per_m[i],
            h.slip_fraction[i],
            h.w2_m[i],
            h.w3_m[i],
            h.phi_rad[i],
            h.r_theta_m[i],
            h.wear_offset_m[i],
            h.w_w[i],
            h.w_slip_w[i],
        ];
        let line: Vec<String> = row.iter().map(|v| format!("{v:e}")).collect();
        writeln!(w, "{}", line.join(","))?;
    }
    Ok(())
}

/// Steps per chunk between history flushes (bounded memory for long runs).
const CHUNK_STEPS: usize = 20_000;

impl Simulation {
    /// Run the pass. With `csv`, the history is streamed in chunks to a temporary file next
    /// to it, renamed into place only when the pass is complete (an error or an
    /// interruption leaves no file). `progress` gets the fraction done and may stop the run.
    pub fn run(
        &self,
        csv: Option<&Path>,
        progress: &mut dyn FnMut(f64) -> ControlFlow<()>,
    ) -> Result<PassOutput> {
        let pass = &self.pass;
        let (_, steps) = pass.step();
        let mut st = pass.start();
        let mut file = match csv {
            Some(p) => {
                let mut f = std::io::BufWriter::new(AtomicFile::create(p)?);
                writeln!(f, "{}", HISTORY_COLUMNS.join(",")).map_err(Error::file("write", p))?;
                Some((p, f))
            }
            None => None,
        };
        while st.step < steps {
            pass.advance(&mut st, CHUNK_STEPS, progress)?;
            if let Some((p, f)) = file.as_mut() {
                write_rows(f, &st.history).map_err(Error::file("write", *p))?;
                st.history = History::default();
            }
        }
        if let Some((p, f)) = file {
            let inner = f.into_inner().map_err(|e| Error::File {
                op: "write",
                path: p.to_path_buf(),
                source: e.into_error(),
            })?;
            inner.commit()?;
        }
        Ok(pass.finish(st))
    }
}

/// `wheelrail simulate --json`: the deck, the law, the step, the rail fit's accuracy, the
/// harmonic at V/λ (complex `[re, im]` amplitudes relative to the ripple Δ cos ωt, ψ cos ωt:
/// the keys, units and phase reference of `wheelrail response`'s combined response,
/// time_domain.md §6), the run's statistics and energy balance.
pub fn simulate_json(
    deck: &Deck,
    model: &Model,
    sim: &Simulation,
    out: &PassOutput,
) -> serde_json::Value {
    let (h, steps) = sim.pass.step();
    let s = &out.summary;
    let e = &out.energy;
    let harmonic = out.harmonic.as_ref().map(|hm| {
        json!({
            "freq_hz": hm.freq_hz,
            "periods": hm.periods,
            "p_n": cpair(hm.p_n),
            "qx_n": cpair(hm.qx_n),
            "qy_n": cpair(hm.qy_n),
            "mz_nm": cpair(hm.mz_nm),
            "r_theta_m": cpair(hm.r_theta_m),
            "w_w": cpair(hm.w_w),
            "w_slip_w": cpair(hm.w_slip_w),
            "contact_offset_m": cpair(hm.wear_offset_m),
            "w2_m": cpair(hm.rail[0]),
            "w3_m": cpair(hm.rail[1]),
            "phi_rad": cpair(hm.rail[2]),
        })
    });
    let fe = sim.fit.max_relative_error;
    json!({
        "model": sim.model_name,
        "deck": deck.to_json(),
        "input": {
            "displacement_m": model.ripple.displacement_m,
            "rotation_rad": model.ripple.rotation_rad,
            "wavelength_m": sim.time.ripple_wavelength_m,
            "phase_reference": "amplitudes are complex relative to the ripple Delta cos(wt), psi cos(wt) (in phase), as the combined response of `wheelrail response`",
        },
        "step_s": h,
        "steps": steps,
        "duration_s": h * steps as f64,
        "harmonic": harmonic,
        "rail_fit": {
            "max_relative_error": {"H22": fe[0], "H33": fe[1], "H44": fe[2], "H24": fe[3]},
            "passivity_margin": sim.fit.passivity_margin,
            "note": "the hysteretic deck's receptance is not causal: its fit differs by this much (time_domain.md 2.3); support.damping = \"causal\" fits to ~1e-5",
        },
        "summary": {
            "p_min_n": s.p_range_n[0],
            "p_max_n": s.p_range_n[1],
            "loss_of_contact_fraction": s.loss_of_contact_fraction,
            "mean_slip_fraction": s.mean_slip_fraction,
            "mean_iterations": s.mean_iterations,
            "steady_qx_n": s.steady_q[0],
            "steady_qy_n": s.steady_q[1],
            "steady_mz_nm": s.steady_q[2],
            "steady_w_w": s.steady_w_w,
        },
        "energy_j": {
            "drive": e.drive_j,
            "friction": e.friction_j,
            "slip": e.slip_j,
            "rail": e.rail_j,
            "hertz_change": e.hertz_change_j,
            "geometric": e.geometric_j,
            "imbalance": e.imbalance_j(),
        },
        "units": {
            "p_n": "N", "qx_n": "N", "qy_n": "N", "mz_nm": "N m", "r_theta_m": "m",
            "w_w": "W", "w_slip_w": "W", "contact_offset_m": "m", "w2_m": "m", "w3_m": "m",
            "phi_rad": "rad",
        },
        "history_columns": HISTORY_COLUMNS,
    })
}
