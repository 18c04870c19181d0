//! `wheelrail corrugate --out DIR`: corrugation growth over many passes (issue 13;
//! `docs/model/time_domain.md` §8, §10.2), resumable.
//!
//! DIR holds `manifest.json` (the run's fingerprint: the resolved deck and the law, then
//! the status), `state.json` (the [`CorrugationState`] after the last finished update,
//! every float stored by its bits so that a resumed run is bit-identical), and when the
//! run is complete `spectrum.csv` (pass, band centre wavelength, level dB re 1 µm) and
//! `growth.csv` (band centre, growth dB per pass). Every file is written atomically; a
//! killed run restarted with the same deck continues from the last saved update.

use std::ops::ControlFlow;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};
use serde_json::json;
use wheelrail::Model;
use wheelrail_time::creep::LawKind;
use wheelrail_time::geometry::{CentreDistance, Contact};
use wheelrail_time::pass::PassOptions;
use wheelrail_time::roughness::Roughness;
use wheelrail_time::wear::{
    Corrugation, CorrugationOptions, CorrugationState, SpectrumRecord, TrafficClass, WearLaw,
};

use super::simulate::{deck_roughness, time_deck, MODELS};
use crate::write::write_atomic;
use crate::{Deck, Error, Result};

/// The state with every float as its IEEE bits (exact round trip through JSON).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct StateBits {
    passes_done: u64,
    updates_done: usize,
    displacement_bits: Vec<u64>,
    rotation_bits: Vec<u64>,
    spectra: Vec<(u64, Vec<u64>, Vec<u64>)>,
}

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

fn floats(v: &[u64]) -> Vec<f64> {
    v.iter().map(|b| f64::from_bits(*b)).collect()
}

impl StateBits {
    fn of(s: &CorrugationState) -> Self {
        StateBits {
            passes_done: s.passes_done,
            updates_done: s.updates_done,
            displacement_bits: bits(&s.displacement_m),
            rotation_bits: bits(&s.rotation_rad),
            spectra: s
                .spectra
                .iter()
                .map(|r| (r.pass, bits(&r.band_centre_m), bits(&r.level_db)))
                .collect(),
        }
    }

    fn state(&self) -> CorrugationState {
        CorrugationState {
            passes_done: self.passes_done,
            updates_done: self.updates_done,
            displacement_m: floats(&self.displacement_bits),
            rotation_rad: floats(&self.rotation_bits),
            spectra: self
                .spectra
                .iter()
                .map(|(p, c, l)| SpectrumRecord {
                    pass: *p,
                    band_centre_m: floats(c),
                    level_db: floats(l),
                })
                .collect(),
        }
    }
}

/// A prepared corrugation run in a directory.
pub struct CorrugateRun {
    dir: PathBuf,
    fingerprint: serde_json::Value,
    corrugation: Corrugation,
    initial: Roughness,
    passes: u64,
}

/// What a finished or interrupted call did.
#[derive(Debug, Clone, PartialEq)]
pub struct CorrugateOutcome {
    /// Passes done at the start of this call (0 for a fresh run).
    pub resumed_from_pass: u64,
    /// Passes done now.
    pub passes_done: u64,
    /// Total passes of the run.
    pub passes: u64,
    /// Growth per band (band centre m, dB per pass) over the recorded spectra.
    pub growth_db_per_pass: Vec<(f64, f64)>,
}

/// Prepare the run of `deck` (validated as `model`) with the creep law `model_name` in
/// `dir`. Bad deck values are input errors (exit 2) naming the key.
pub fn prepare(deck: &Deck, model: &Model, model_name: &str, dir: &Path) -> Result<CorrugateRun> {
    let t = time_deck(deck);
    let law = LawKind::from_name(model_name).map_err(|_| {
        Error::Usage(format!(
            "unknown model `{model_name}` for corrugate; allowed: {}",
            MODELS.join(", ")
        ))
    })?;
    let wear = WearLaw::from_name(t.wear_law, t.wear_coefficient)?;
    let op = &model.operating;
    let mut traffic = vec![TrafficClass {
        speed_m_s: op.speed_m_s,
        load_n: op.load_n,
        share: 1.0 - t.mix_share,
    }];
    if t.mix_share > 0.0 {
        traffic.push(TrafficClass {
            speed_m_s: t.mix_speed_m_s,
            load_n: t.mix_load_n,
            share: t.mix_share,
        });
    }
    let periods = t.section_length_m / t.ripple_wavelength_m;
    if t.roughness_kind == "ripple" && (periods - periods.round()).abs() > 1e-9 * periods.max(1.0) {
        return Err(Error::Usage(format!(
            "corrugate.section_length_m = {} is not a whole number of ripple.wavelength_m = {} (the section is periodic)",
            t.section_length_m, t.ripple_wavelength_m
        )));
    }
    let options = CorrugationOptions {
        passes: t.passes,
        update_every: t.update_every,
        law: wear,
        traffic,
        section_length_m: t.section_length_m,
        grid_spacing_m: t.grid_spacing_m,
        run_in_m: t.run_in_m,
        spectrum_every: t.spectrum_every as usize,
        pass: PassOptions {
            law: super::simulate::deck_law(law, &t),
            step_s: t.step_s,
            resolve_hz: t.resolve_hz,
            fastsim_form: t.fastsim_form,
            fastsim_iteration: t.fastsim_iteration,
            ..Default::default()
        },
        max_relative_update: t.max_relative_update,
    };
    let fit = crate::fit_cache::rail_fit(model)?;
    let corrugation = Corrugation::new(model, fit, options)?;
    // the initial state: the deck's roughness sampled on the periodic section's grid
    // (time_domain.md §5.1, §8.4); a profile must cover the grid [0, L − Δx]
    let a_m = Contact::new(model, CentreDistance::Undeformed)?.hertz.a_m;
    let run_m = (0.0, t.section_length_m - t.grid_spacing_m);
    let (initial, _) = deck_roughness(deck, model, &t, run_m, a_m, false)?;
    // `roughness.periodic`: a spectrum's sinusoids snapped to the section (§5.1)
    let initial = if t.roughness_periodic {
        initial.periodic_on(t.section_length_m)?
    } else {
        initial
    };
    Ok(CorrugateRun {
        dir: dir.to_path_buf(),
        fingerprint: json!({"model": model_name, "deck": deck.to_json()}),
        corrugation,
        initial,
        passes: t.passes,
    })
}

fn read_json(path: &Path) -> Result<Option<serde_json::Value>> {
    match std::fs::read(path) {
        Ok(b) => serde_json::from_slice(&b).map(Some).map_err(|e| {
            Error::Usage(format!(
                "{}: not a wheelrail corrugate file: {e}",
                path.display()
            ))
        }),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(None),
        Err(e) => Err(Error::File {
            op: "read",
            path: path.to_path_buf(),
            source: e,
        }),
    }
}

fn write_json(path: &Path, v: &serde_json::Value) -> Result<()> {
    let text = super::json_string(v)?;
    Ok(write_atomic(path, text.as_bytes())?)
}

impl CorrugateRun {
    /// Run (or resume) to the end; `progress(done, total)` after every update may stop the
    /// run, which keeps everything finished so far ([`Error::Time`] `Interrupted`).
    pub fn run(
        &self,
        progress: &mut dyn FnMut(u64, u64) -> ControlFlow<()>,
    ) -> Result<CorrugateOutcome> {
        let dir = &self.dir;
        std::fs::create_dir_all(dir).map_err(Error::file("create directory", dir))?;
        let man_path = dir.join("manifest.json");
        let state_path = dir.join("state.json");
        if let Some(m) = read_json(&man_path)? {
            if m.get("fingerprint") != Some(&self.fingerprint) {
                return Err(Error::Usage(format!(
                    "{} holds a corrugate run of a different deck or model; use another --out",
                    dir.display()
                )));
            }
        }
        let total = self.passes;
        let manifest = |status: &str, done: u64| {
            json!({
                "command": "corrugate",
                "fingerprint": self.fingerprint,
                "status": status,
                "passes_done": done,
                "passes": total,
                "files": ["state.json", "spectrum.csv", "growth.csv"],
            })
        };
        let mut st = match read_json(&state_path)? {
            Some(v) => {
                let b: StateBits = serde_json::from_value(v).map_err(|e| {
                    Error::Usage(format!(
                        "{}: not a corrugate state: {e}",
                        state_path.display()
                    ))
                })?;
                b.state()
            }
            None => self.corrugation.initial_state(&self.initial),
        };
        let resumed_from_pass = st.passes_done;
        write_json(&man_path, &manifest("running", st.passes_done))?;
        let save = |st: &CorrugationState| -> Result<()> {
            let v = serde_json::to_value(StateBits::of(st))
                .map_err(|e| Error::Usage(format!("cannot encode the corrugate state: {e}")))?;
            write_json(&state_path, &v)
        };
        save(&st)?;
        let mut failed: Option<Error> = None;
        let r = self.corrugation.run(&mut st, &mut |s| {
            if let Err(e) = save(s) {
                failed = Some(e);
                return ControlFlow::Break(());
            }
            progress(s.passes_done, total)
        });
        if let Some(e) = failed {
            return Err(e);
        }
        r?;
        write_atomic(&dir.join("spectrum.csv"), spectrum_csv(&st).as_bytes())?;
        let growth = Corrugation::growth_db_per_pass(&st);
        let mut g = String::from("band_centre_m,growth_db_per_pass\n");
        for (c, r) in &growth {
            g.push_str(&format!("{c:e},{r:e}\n"));
        }
        write_atomic(&dir.join("growth.csv"), g.as_bytes())?;
        write_json(&man_path, &manifest("complete", st.passes_done))?;
        Ok(CorrugateOutcome {
            resumed_from_pass,
            passes_done: st.passes_done,
            passes: total,
            growth_db_per_pass: growth,
        })
    }
}

/// `spectrum.csv`: one row per recorded spectrum and band.
fn spectrum_csv(st: &CorrugationState) -> String {
    let mut s = String::from("pass,band_centre_m,level_db_re_1um\n");
    for r in &st.spectra {
        for (c, l) in r.band_centre_m.iter().zip(&r.level_db) {
            s.push_str(&format!("{},{c:e},{l:e}\n", r.pass));
        }
    }
    s
}
