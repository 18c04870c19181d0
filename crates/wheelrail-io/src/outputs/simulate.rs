//! `wheelrail simulate`: one nonlinear wheel pass in the time domain over the deck's
//! sinusoidal ripple (issue 13; `docs/model/time_domain.md`), its harmonic at V/λ with the
//! keys, units and phase reference of `wheelrail response`, a JSON summary, and the time
//! histories streamed to a CSV that appears atomically when the pass is complete.

use std::io::Write;
use std::ops::ControlFlow;
use std::path::{Path, PathBuf};

use serde_json::json;
use wheelrail::Model;
use wheelrail_time::creep::{Friction, LawKind};
use wheelrail_time::geometry::{CentreDistance, Contact};
use wheelrail_time::pass::{History, Kick, Pass, PassOptions, PassOutput};
use wheelrail_time::rail::RailFit;
use wheelrail_time::rollslip::{roll_slip, RollSlipOptions};
use wheelrail_time::roughness::{Ripple, Roughness};
use wheelrail_time::roughness_file::{self, PROFILE_HEADER, SPECTRUM_HEADER};

use super::cpair;
use crate::deck::Origin;
use crate::spec::TimeDeck;
use crate::write::{create_dir_all, AtomicFile, Target};
use crate::{Deck, Error, Result};

/// Names of the time-domain creep laws accepted by `simulate --model` (time_domain.md
/// §3.5): full slip with spin (`high-spin` is the same law), saturated Kalker with the
/// saturation-scaled lag (`low-spin` the same), transient FASTSIM (50 × 50 by default:
/// `simulate.fastsim_nx`, `simulate.fastsim_ny`).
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

/// The time-domain deck values of a deck (`ripple.wavelength_m`, `simulate.*`):
/// [`Deck::time_deck`].
pub fn time_deck(deck: &Deck) -> TimeDeck {
    deck.time_deck()
}

/// The path of `roughness.file`: relative to the deck file's directory when the key came
/// from a deck file, else to the working directory (time_domain.md §5.1).
pub fn roughness_path(deck: &Deck, t: &TimeDeck) -> Option<PathBuf> {
    if t.roughness_file.is_empty() {
        return None;
    }
    let f = PathBuf::from(t.roughness_file);
    if f.is_absolute() {
        return Some(f);
    }
    Some(match deck.origin("roughness.file") {
        Origin::File { path, .. } => path.parent().map_or(f.clone(), |d| d.join(&f)),
        _ => f,
    })
}

/// The roughness of the deck (time_domain.md §5.1): the `[ripple]` sinusoid (with
/// `ramp_periods` of fade-in; `ramp` false: none), or the profile or spectrum of
/// `roughness.file`, checked for a run over `run_m` (m) at contact half-length `a_m` (m).
/// Returns the roughness and the fade-in length of the pass (m).
pub fn deck_roughness(
    deck: &Deck,
    model: &Model,
    t: &TimeDeck,
    run_m: (f64, f64),
    a_m: f64,
    ramp: bool,
) -> Result<(Roughness, f64)> {
    if t.roughness_kind == "ripple" {
        return Ok((
            Roughness::Ripple(Ripple {
                displacement_m: model.ripple.displacement_m,
                rotation_rad: model.ripple.rotation_rad,
                wavelength_m: t.ripple_wavelength_m,
                ramp_periods: if ramp { t.ripple_ramp_periods } else { 0.0 },
                periods: None,
            }),
            0.0,
        ));
    }
    let Some(path) = roughness_path(deck, t) else {
        return Err(Error::Usage(format!(
            "roughness.kind = \"{}\" needs roughness.file: a CSV with the header `{}` (time_domain.md 5.1)",
            t.roughness_kind,
            if t.roughness_kind == "profile" {
                PROFILE_HEADER.join(",")
            } else {
                SPECTRUM_HEADER.join(",")
            }
        )));
    };
    let text = roughness_file::read_text(&path)?;
    let r = if t.roughness_kind == "profile" {
        Roughness::Profile(roughness_file::read_profile(&path, &text, run_m, a_m)?)
    } else {
        roughness_file::spectrum_roughness(
            &path,
            &text,
            t.roughness_per_band,
            t.roughness_seed,
            t.roughness_rotation_per_displacement_per_m,
        )?
    };
    Ok((r, if ramp { t.roughness_fade_in_m } else { 0.0 }))
}

/// The JSON description of the deck's roughness input (`input.roughness`).
pub fn roughness_json(deck: &Deck, t: &TimeDeck) -> serde_json::Value {
    json!({
        "kind": t.roughness_kind,
        "file": roughness_path(deck, t).map(|p| p.display().to_string()).unwrap_or_default(),
        "seed": t.roughness_seed,
        "per_band": t.roughness_per_band,
        "rotation_per_displacement_per_m": t.roughness_rotation_per_displacement_per_m,
        "fade_in_m": t.roughness_fade_in_m,
    })
}

/// The law with the deck's FASTSIM grid `simulate.fastsim_nx` × `simulate.fastsim_ny`
/// (time_domain.md §3.5 c); the other laws unchanged.
pub fn deck_law(law: LawKind, t: &TimeDeck) -> LawKind {
    match law {
        LawKind::Fastsim { .. } => LawKind::Fastsim {
            nx: t.fastsim_nx,
            ny: t.fastsim_ny,
        },
        other => other,
    }
}

/// The friction of the time domain (time_domain.md §3.5 d): `None` is the deck's constant
/// `contact.friction`.
pub fn friction(t: &TimeDeck) -> Option<Friction> {
    (t.friction_law == "falling").then_some(Friction::Falling {
        static_mu: t.static_mu,
        kinetic_mu: t.kinetic_mu,
        decay_speed_m_s: t.decay_speed_m_s,
    })
}

/// `wheelrail simulate --roll-slip`: smooth rail, a lateral kick at t = 0, growth rate of
/// the rms of Q_y − Q_y0 (time_domain.md §7), with the deck's friction law.
pub fn roll_slip_json(
    deck: &Deck,
    model: &Model,
    model_name: &str,
    duration_s: Option<f64>,
) -> Result<serde_json::Value> {
    let sim = prepare(deck, model, model_name, duration_s)?;
    let t = sim.time;
    let mut pass = PassOptions {
        law: deck_law(LawKind::from_name(model_name)?, &t),
        friction: friction(&t),
        step_s: t.step_s,
        duration_s: t.duration_s,
        resolve_hz: t.resolve_hz,
        record_every: 1,
        fastsim_form: t.fastsim_form,
        fastsim_iteration: t.fastsim_iteration,
        ..Default::default()
    };
    pass.kick = None;
    let opts = RollSlipOptions {
        pass,
        kick: Kick {
            force_n: t.kick_force_n,
            duration_s: t.kick_duration_s,
        },
        window_s: t.window_s,
    };
    let r = roll_slip(model, &sim.fit, &opts)?;
    // two lists, not [t, rms] pairs: a list of pairs is a complex array in Python
    let env_t: Vec<f64> = r.envelope.iter().map(|e| e.0).collect();
    let env_q: Vec<f64> = r.envelope.iter().map(|e| e.1).collect();
    let rate = if r.growth_rate_per_s.is_finite() {
        json!(r.growth_rate_per_s)
    } else {
        serde_json::Value::String("decayed below round-off".into())
    };
    // The verdict from the envelope itself (time_domain.md §7): the last window against the
    // largest; σ alone can be set by the slow rail modes' residue at the end of the run.
    let peak = r.envelope.iter().fold(0.0_f64, |m, e| m.max(e.1));
    let last = r.envelope.last().map_or(0.0, |e| e.1);
    let ratio = if peak > 0.0 { last / peak } else { 0.0 };
    Ok(json!({
        "model": model_name,
        "deck": deck.to_json(),
        "roll_slip": {
            "growth_rate_per_s": rate,
            "peak_rms_n": peak,
            "final_rms_n": last,
            "final_over_peak": ratio,
            "grows": ratio >= 1.0,
            "friction_law": t.friction_law,
            "mean_slip_fraction": r.mean_slip_fraction,
            "steady_q": {"qx_n": r.steady_q[0], "qy_n": r.steady_q[1], "mz_nm": r.steady_q[2]},
            "envelope": {"time_s": env_t, "qy_rms_n": env_q},
            "kick": {"force_n": t.kick_force_n, "duration_s": t.kick_duration_s},
            "window_s": t.window_s,
        },
    }))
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
    let a_m = Contact::new(model, CentreDistance::Undeformed)?.hertz.a_m;
    let run_m = (0.0, model.operating.speed_m_s * time.duration_s);
    let (rough, fade_in_m) = deck_roughness(deck, model, &time, run_m, a_m, true)?;
    let fit = crate::fit_cache::rail_fit(model)?;
    let opts = PassOptions {
        fade_in_m,
        law: deck_law(law, &time),
        friction: friction(&time),
        step_s: time.step_s,
        duration_s: time.duration_s,
        resolve_hz: time.resolve_hz,
        record_every: time.record_every,
        fastsim_form: time.fastsim_form,
        fastsim_iteration: time.fastsim_iteration,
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
pub const CHUNK_STEPS: usize = 20_000;

/// The part file of a history CSV `FILE`: `FILE.partial` (time_domain.md §10.1).
pub fn partial_path(csv: &Path) -> PathBuf {
    let mut name = csv
        .file_name()
        .map(|n| n.to_os_string())
        .unwrap_or_else(|| "history.csv".into());
    name.push(".partial");
    csv.with_file_name(name)
}

/// Where the history rows go (time_domain.md §10.1): a regular target is written as
/// `FILE.partial`, which holds the header and every finished chunk (flushed to disk at each
/// chunk boundary) and is renamed onto `FILE` when the pass is complete, so a killed or
/// failed run keeps the rows it finished; a FIFO or device is written directly.
enum HistorySink {
    Partial {
        part: PathBuf,
        dest: PathBuf,
        file: std::fs::File,
    },
    Direct(std::io::BufWriter<AtomicFile>),
}

impl HistorySink {
    fn create(csv: &Path) -> Result<HistorySink> {
        let mut head = HISTORY_COLUMNS.join(",");
        head.push('\n');
        match Target::of(csv)? {
            Target::Special(_) => {
                let mut f = std::io::BufWriter::new(AtomicFile::create(csv)?);
                f.write_all(head.as_bytes())
                    .map_err(Error::file("write", csv))?;
                Ok(HistorySink::Direct(f))
            }
            Target::Regular { dest, permissions } => {
                if let Some(d) = dest.parent().filter(|d| !d.as_os_str().is_empty()) {
                    create_dir_all(d)?;
                }
                let part = partial_path(&dest);
                let mut file =
                    std::fs::File::create(&part).map_err(Error::file("create", &part))?;
                if let Some(p) = permissions {
                    // best effort: a replaced file keeps its mode bits
                    let _ = file.set_permissions(p);
                }
                file.write_all(head.as_bytes())
                    .map_err(Error::file("write", &part))?;
                Ok(HistorySink::Partial { part, dest, file })
            }
        }
    }

    /// Append the rows of one chunk (formatted first, written in one call, then flushed
    /// to disk: at a chunk boundary the part file holds whole rows only).
    fn chunk(&mut self, h: &History) -> Result<()> {
        let mut buf = Vec::with_capacity(h.time_s.len() * 17 * 14);
        // writing into a Vec cannot fail
        let _ = write_rows(&mut buf, h);
        match self {
            HistorySink::Partial { part, file, .. } => {
                file.write_all(&buf).map_err(Error::file("write", &*part))?;
                file.sync_data()
                    .map_err(Error::file("flush to disk", &*part))?;
            }
            HistorySink::Direct(f) => {
                let e = f.get_ref().write_error();
                f.write_all(&buf).map_err(|x| Error::from(e(x)))?;
            }
        }
        Ok(())
    }

    fn commit(self) -> Result<()> {
        match self {
            HistorySink::Partial { part, dest, file } => {
                file.sync_all()
                    .map_err(Error::file("flush to disk", &part))?;
                drop(file);
                std::fs::rename(&part, &dest)
                    .map_err(Error::file("rename the part file onto", &dest))?;
                Ok(())
            }
            HistorySink::Direct(f) => {
                let p = f.get_ref().path().to_path_buf();
                let inner = f.into_inner().map_err(|e| Error::File {
                    op: "write",
                    path: p,
                    source: e.into_error(),
                })?;
                Ok(inner.commit()?)
            }
        }
    }
}

impl Simulation {
    /// Run the pass. With `csv`, the history is streamed in chunks of [`CHUNK_STEPS`] steps
    /// to the part file `csv.partial` ([`partial_path`]), flushed to disk at every chunk
    /// boundary and renamed onto `csv` when the pass is complete: a killed or failed run
    /// leaves the rows of its finished chunks in the part file (and no `csv`). A FIFO or
    /// device is written directly. `progress` gets the fraction done and may stop the run.
    pub fn run(
        &self,
        csv: Option<&Path>,
        progress: &mut dyn FnMut(f64) -> ControlFlow<()>,
    ) -> Result<PassOutput> {
        self.run_with(csv, progress, &mut |_| {})
    }

    /// [`Simulation::run`], handing the history of every chunk to `keep` before it is
    /// written and dropped (for a figure of a long run, `simulate --plot`).
    pub fn run_with(
        &self,
        csv: Option<&Path>,
        progress: &mut dyn FnMut(f64) -> ControlFlow<()>,
        keep: &mut dyn FnMut(&History),
    ) -> Result<PassOutput> {
        let pass = &self.pass;
        let (_, steps) = pass.step();
        let mut st = pass.start();
        let mut sink = match csv {
            Some(p) => Some(HistorySink::create(p)?),
            None => None,
        };
        while st.step < steps {
            pass.advance(&mut st, CHUNK_STEPS, progress)?;
            keep(&st.history);
            if let Some(s) = sink.as_mut() {
                s.chunk(&st.history)?;
                st.history = History::default();
            }
        }
        if let Some(s) = sink {
            s.commit()?;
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
    let has_harmonic = harmonic.is_some();
    let mut v = json!({
        "model": sim.model_name,
        "deck": deck.to_json(),
        "input": {
            "displacement_m": model.ripple.displacement_m,
            "rotation_rad": model.ripple.rotation_rad,
            "wavelength_m": sim.time.ripple_wavelength_m,
            "roughness": roughness_json(deck, &sim.time),
            "phase_reference": "amplitudes are complex relative to the ripple Delta cos(wt), psi cos(wt) (in phase), as the combined response of `wheelrail response`",
        },
        "step_s": h,
        "steps": steps,
        "duration_s": h * steps as f64,
        "harmonic": harmonic,
        "rail_fit": {
            "max_relative_error": {"H22": fe[0], "H33": fe[1], "H44": fe[2], "H24": fe[3]},
            "passivity_margin": sim.fit.passivity_margin,
            "note": "the fit's largest relative error over the band: the hysteretic deck's receptance is not causal, so its fit differs by several per cent (time_domain.md 2.3); support.damping = \"causal\" fits the continuous track to ~1e-5 and the discrete track to ~2 % (moving_green.md §5)",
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
    });
    // only a ripple has a harmonic (time_domain.md §6); null is not a JSON number
    if !has_harmonic {
        if let Some(o) = v.as_object_mut() {
            o.remove("harmonic");
        }
    }
    v
}

/// One cell of the roll–slip map (time_domain.md §7, §9.3): [`wheelrail_time::rollslip::MapCell`].
pub use wheelrail_time::rollslip::MapCell as RollSlipCell;

/// The roll–slip map over `conformity` × `creepage`, each with the deck's constant μ and
/// with `falling` friction (time_domain.md §7, §9.3): full-slip law (the cheapest; it
/// slides over the whole patch), kick and window from the deck, `duration_s` each; cells in
/// parallel, returned in the order K, ξ, friction ([`wheelrail_time::rollslip::map`]).
pub fn roll_slip_map(
    deck: &Deck,
    model: &Model,
    conformity: &[f64],
    creepage: &[f64],
    falling: Friction,
    duration_s: f64,
) -> Result<Vec<RollSlipCell>> {
    let t = time_deck(deck);
    let fit = crate::fit_cache::rail_fit(model)?;
    let base = RollSlipOptions {
        pass: PassOptions {
            law: LawKind::FullSlip { tabulated: true },
            step_s: t.step_s,
            duration_s,
            resolve_hz: t.resolve_hz,
            record_every: 1,
            // no effect on the full-slip law of the map; set for a caller that changes it
            fastsim_form: t.fastsim_form,
            fastsim_iteration: t.fastsim_iteration,
            ..Default::default()
        },
        kick: Kick {
            force_n: t.kick_force_n,
            duration_s: t.kick_duration_s,
        },
        window_s: t.window_s,
    };
    Ok(wheelrail_time::rollslip::map(
        model,
        &fit,
        conformity,
        creepage,
        &[("constant", None), ("falling", Some(falling))],
        &base,
    )?)
}

/// The deck's roughness sampled at `x_m` (m) (time_domain.md §5.1), without the pass's
/// fade-in: `x_m`, `displacement_m`, `rotation_rad` (Python `wheelrail.roughness`). A
/// profile must cover [min x, max x].
pub fn roughness_samples_json(
    deck: &Deck,
    model: &Model,
    x_m: &[f64],
) -> Result<serde_json::Value> {
    if x_m.iter().any(|x| !x.is_finite()) {
        return Err(Error::Usage("roughness: every x_m must be finite".into()));
    }
    let t = time_deck(deck);
    let a_m = Contact::new(model, CentreDistance::Undeformed)?.hertz.a_m;
    let lo = x_m.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = x_m.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let run = if x_m.is_empty() { (0.0, 0.0) } else { (lo, hi) };
    let (r, _) = deck_roughness(deck, model, &t, run, a_m, false)?;
    let (d, p): (Vec<f64>, Vec<f64>) = x_m
        .iter()
        .map(|&x| {
            let s = r.at(x);
            (s.displacement_m, s.rotation_rad)
        })
        .unzip();
    Ok(json!({
        "x_m": x_m,
        "displacement_m": d,
        "rotation_rad": p,
        "roughness": roughness_json(deck, &t),
    }))
}
