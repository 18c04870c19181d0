//! Sweeps: manifest.
//!
//! A manifest is checked as a whole when it is read (issue 16 item 12): its derived
//! fields (`model`, `varied_keys`, `cases`, `chunks`, `chunk_size`, `frequencies`,
//! `columns`) against its `plan`, its `fingerprint` against its `plan` and `base_deck`,
//! and its own `checksum` against everything else. A disagreement is
//! [`SweepError::ManifestEdited`], saying what differs (an edited fingerprint, an edited
//! plan, an edited `cases` or `chunk_size`…) and how to recover: re-running the sweep
//! with `--force` rewrites the manifest and keeps the chunks of that sweep (every chunk
//! names its sweep's fingerprint in its completion line).

use crate::deck::Deck;
use serde::{Deserialize, Serialize};
use std::path::Path;

use super::*;

/// The manifest `DIR/sweep.json`: everything needed to interpret, resume and merge a
/// sweep.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Manifest {
    /// Format tag, [`FORMAT`].
    pub format: String,
    /// Program name (`wheelrail`).
    pub program: String,
    /// Version of wheelrail-io that wrote the manifest (not fingerprinted).
    pub version: String,
    /// Sweep fingerprint, `fnv1a64:` + 16 hex digits.
    pub fingerprint: String,
    /// Model name.
    pub model: String,
    /// Varied keys, in plan order (their values are in `plan.varies`).
    pub varied_keys: Vec<String>,
    /// Number of cases.
    pub cases: usize,
    /// Number of chunks.
    pub chunks: usize,
    /// Cases per chunk.
    pub chunk_size: usize,
    /// Number of frequencies per case.
    pub frequencies: usize,
    /// CSV columns.
    pub columns: Vec<String>,
    /// The plan.
    pub plan: SweepPlan,
    /// The resolved base deck (nested JSON), before `plan.base_sets`.
    pub base_deck: serde_json::Value,
    /// The manifest's own checksum: `fnv1a64:` + 16 hex digits of the FNV-1a hash of the
    /// canonical JSON (keys sorted, no white space) of every other field. Absent in
    /// manifests written before it existed (those are checked field by field only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub checksum: Option<String>,
}

/// The checksum of a manifest's JSON object (its `checksum` member left out).
fn checksum_of(raw: &serde_json::Value) -> String {
    let mut v = raw.clone();
    if let Some(m) = v.as_object_mut() {
        m.remove("checksum");
    }
    let mut text = String::new();
    canonical_json(&v, &mut text);
    format!("fnv1a64:{:016x}", fnv1a64(text.as_bytes()))
}

/// How to recover from an edited manifest.
const RECOVERY: &str = "re-run the same `wheelrail sweep` command with --force: it rewrites the manifest and keeps the chunks of that sweep (the others are recomputed)";

impl Manifest {
    /// The manifest of `plan` on `base`.
    pub fn new(plan: &SweepPlan, base: &Deck) -> Result<Manifest, SweepError> {
        let mut m = Manifest {
            format: FORMAT.into(),
            program: "wheelrail".into(),
            version: env!("CARGO_PKG_VERSION").into(),
            fingerprint: plan.fingerprint(base)?,
            model: plan.model.clone(),
            varied_keys: plan.varied_keys(),
            cases: plan.n_cases(),
            chunks: plan.n_chunks(),
            chunk_size: plan.chunk_size,
            frequencies: plan.frequency.len(),
            columns: plan.columns(),
            plan: plan.clone(),
            base_deck: base.to_json(),
            checksum: None,
        };
        let raw = serde_json::to_value(&m)
            .map_err(|e| SweepError::Invalid(format!("cannot serialise the manifest: {e}")))?;
        m.checksum = Some(checksum_of(&raw));
        Ok(m)
    }

    /// Read `DIR/sweep.json`; `Ok(None)` when there is none.
    pub fn read(dir: &Path) -> Result<Option<Manifest>, SweepError> {
        let path = dir.join(MANIFEST_FILE);
        match std::fs::metadata(&path) {
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(None),
            _ => Manifest::read_file(&path).map(Some),
        }
    }

    /// Read a manifest file (e.g. the one [`merge`] writes beside its output) and check
    /// it as a whole (module documentation).
    pub fn read_file(path: &Path) -> Result<Manifest, SweepError> {
        let path = path.to_path_buf();
        let text = std::fs::read_to_string(&path).map_err(io_err("read", &path))?;
        let bad = |reason: String| SweepError::Manifest {
            path: path.clone(),
            reason,
        };
        let raw: serde_json::Value = serde_json::from_str(&text).map_err(|e| bad(e.to_string()))?;
        if let Some(f) = raw.get("format").and_then(|f| f.as_str()) {
            if f != FORMAT {
                return Err(bad(format!("format `{f}`, this program reads `{FORMAT}`")));
            }
        }
        let m: Manifest = serde_json::from_value(raw.clone()).map_err(|e| bad(e.to_string()))?;
        let chunks_of = path.parent().map(Path::to_path_buf);
        if let Some(what) = m.problem(&raw, chunks_of.as_deref()) {
            return Err(SweepError::ManifestEdited {
                path,
                what,
                recovery: RECOVERY.into(),
            });
        }
        Ok(m)
    }

    /// What disagrees in the manifest whose JSON is `raw` (the first problem found), or
    /// `None`. `dir`, the sweep directory, lets an edited fingerprint be told from an
    /// edited plan by the chunks' completion lines.
    fn problem(&self, raw: &serde_json::Value, dir: Option<&Path>) -> Option<String> {
        let p = &self.plan;
        let derived: [(&str, String, String); 7] = [
            (
                "model",
                format!("`{}`", self.model),
                format!("`{}`", p.model),
            ),
            (
                "varied_keys",
                format!("{:?}", self.varied_keys),
                format!("{:?}", p.varied_keys()),
            ),
            ("cases", self.cases.to_string(), p.n_cases().to_string()),
            ("chunks", self.chunks.to_string(), p.n_chunks().to_string()),
            (
                "chunk_size",
                self.chunk_size.to_string(),
                p.chunk_size.to_string(),
            ),
            (
                "frequencies",
                self.frequencies.to_string(),
                p.frequency.len().to_string(),
            ),
            (
                "columns",
                format!("{:?}", self.columns),
                format!("{:?}", p.columns()),
            ),
        ];
        for (field, found, from_plan) in derived {
            if found != from_plan {
                return Some(format!(
                    "`{field}` is {found}, but its plan gives {from_plan}"
                ));
            }
        }
        let null = serde_json::Value::Null;
        let fp = fingerprint_of(
            raw.get("plan").unwrap_or(&null),
            raw.get("base_deck").unwrap_or(&null),
        );
        if fp != self.fingerprint {
            let chunk_fps: Vec<String> = dir
                .map(chunk_files)
                .unwrap_or_default()
                .iter()
                .filter_map(|c| chunk_fingerprint(c))
                .collect();
            let with = |f: &str| chunk_fps.iter().filter(|c| *c == f).count();
            let (of_recorded, of_plan) = (with(&self.fingerprint), with(&fp));
            return Some(if of_plan > 0 {
                format!(
                    "its fingerprint was edited: it reads {}, but its plan and base deck give {fp}, as do {of_plan} of its chunks",
                    self.fingerprint
                )
            } else if of_recorded > 0 {
                format!(
                    "its plan or base deck was edited after {of_recorded} chunks were written: they and its fingerprint are {}, but its plan and base deck now give {fp}",
                    self.fingerprint
                )
            } else {
                format!(
                    "its fingerprint {} is not that of its plan and base deck ({fp})",
                    self.fingerprint
                )
            });
        }
        match &self.checksum {
            Some(c) if *c != checksum_of(raw) => Some(format!(
                "its checksum {c} does not match its contents ({}): a field such as `version` or `program` was changed",
                checksum_of(raw)
            )),
            _ => None,
        }
    }

    /// Pretty JSON text.
    pub fn to_json(&self) -> String {
        let mut s = serde_json::to_string_pretty(self).unwrap_or_default();
        s.push('\n');
        s
    }
}

/// What differs between the sweeps of manifests `a` and `b`, in words, `a`'s value first
/// (`model (`low-spin`, not `high-spin`); values of `contact.conformity` (2: 60 … 70, not
/// 4: 20 … 50)`); empty when nothing visible differs.
pub fn differences(a: &Manifest, b: &Manifest) -> String {
    let mut out = Vec::new();
    if a.model != b.model {
        out.push(format!("model (`{}`, not `{}`)", a.model, b.model));
    }
    if a.varied_keys != b.varied_keys {
        out.push(format!(
            "varied keys ({}, not {})",
            a.varied_keys.join(", "),
            b.varied_keys.join(", ")
        ));
    } else {
        let span = |v: &Vary| match v.values.as_slice() {
            [] => "0".to_string(),
            [x] => format!("1: {x}"),
            [x, .., y] => format!("{}: {x} … {y}", v.values.len()),
        };
        for (va, vb) in a.plan.varies.iter().zip(&b.plan.varies) {
            if va.values != vb.values {
                out.push(format!(
                    "values of `{}` ({}, not {})",
                    va.key,
                    span(va),
                    span(vb)
                ));
            }
        }
    }
    if a.plan.frequency != b.plan.frequency {
        out.push(format!(
            "frequency axis ({}, not {})",
            a.plan.frequency.describe(),
            b.plan.frequency.describe()
        ));
    }
    if a.plan.chunk_size != b.plan.chunk_size {
        out.push(format!(
            "chunk size ({}, not {})",
            a.plan.chunk_size, b.plan.chunk_size
        ));
    }
    if a.plan.base_sets != b.plan.base_sets {
        out.push(format!(
            "--set overrides ([{}], not [{}])",
            a.plan.base_sets.join(" "),
            b.plan.base_sets.join(" ")
        ));
    }
    let (fa, fb) = (flatten(&a.base_deck), flatten(&b.base_deck));
    let value_in = |f: &[(String, String)], k: &str| {
        f.iter()
            .find(|(kb, _)| kb == k)
            .map_or("absent".to_string(), |(_, w)| w.clone())
    };
    let mut keys: Vec<String> = Vec::new();
    for (k, v) in &fa {
        let w = value_in(&fb, k);
        if *v != w {
            keys.push(format!("`{k}` ({v}, not {w})"));
        }
    }
    for (k, w) in &fb {
        if !fa.iter().any(|(ka, _)| ka == k) {
            keys.push(format!("`{k}` (absent, not {w})"));
        }
    }
    if !keys.is_empty() {
        let n = keys.len();
        let shown: Vec<String> = keys.into_iter().take(4).collect();
        out.push(format!(
            "base deck {}{}",
            shown.join(", "),
            if n > 4 {
                format!(" and {} more keys", n - 4)
            } else {
                String::new()
            }
        ));
    }
    out.join("; ")
}

/// A nested JSON object as (dotted key, value text) pairs, in key order.
fn flatten(v: &serde_json::Value) -> Vec<(String, String)> {
    fn walk(v: &serde_json::Value, prefix: &str, out: &mut Vec<(String, String)>) {
        match v {
            serde_json::Value::Object(m) => {
                let mut keys: Vec<&String> = m.keys().collect();
                keys.sort();
                for k in keys {
                    let p = if prefix.is_empty() {
                        k.clone()
                    } else {
                        format!("{prefix}.{k}")
                    };
                    walk(&m[k], &p, out);
                }
            }
            other => out.push((prefix.to_string(), other.to_string())),
        }
    }
    let mut out = Vec::new();
    walk(v, "", &mut out);
    out
}

/// Create the manifest, or check that the directory's manifest is this sweep's.
///
/// With `force`, a manifest of another sweep, or one that is unreadable or edited, is
/// replaced: the merged CSV and the chunk files of other sweeps are removed, the chunks
/// whose completion line names this sweep are kept (so an edited manifest is recovered
/// without recomputing them).
pub(super) fn prepare_dir(dir: &Path, manifest: &Manifest, force: bool) -> Result<(), SweepError> {
    let chunks = dir.join(CHUNKS_DIR);
    crate::write::create_dir_all(&chunks)?;
    let existing = match Manifest::read(dir) {
        // With force, an unreadable or edited manifest is replaced like a different sweep's.
        Err(_) if force => Some(None),
        Err(e) => return Err(e),
        Ok(m) => m.map(Some),
    };
    match &existing {
        // This sweep already: resume, even with force (so that every task of a job
        // array may pass --force without deleting the others' chunks).
        Some(Some(m)) if m.fingerprint == manifest.fingerprint => return Ok(()),
        Some(Some(m)) if !force => {
            return Err(SweepError::Mismatch {
                dir: dir.to_path_buf(),
                found: m.fingerprint.clone(),
                expected: manifest.fingerprint.clone(),
                differs: differences(m, manifest),
            })
        }
        _ => {}
    }
    if force && existing.is_some() {
        // Remove the results of whatever sweep was here (our file names only).
        let merged = dir.join(MERGED_CSV);
        match std::fs::remove_file(&merged) {
            Err(e) if e.kind() != std::io::ErrorKind::NotFound => {
                return Err(io_err("remove", &merged)(e))
            }
            _ => {}
        }
        for p in chunk_files(dir) {
            if chunk_fingerprint(&p).as_deref() != Some(manifest.fingerprint.as_str()) {
                std::fs::remove_file(&p).map_err(io_err("remove", &p))?;
            }
        }
    }
    let path = dir.join(MANIFEST_FILE);
    write_file_atomic(&path, manifest.to_json().as_bytes())?;
    // Another shard may have raced us with a different sweep: read back and compare.
    match Manifest::read(dir)? {
        Some(m) if m.fingerprint == manifest.fingerprint => Ok(()),
        Some(m) => Err(SweepError::Mismatch {
            dir: dir.to_path_buf(),
            found: m.fingerprint.clone(),
            expected: manifest.fingerprint.clone(),
            differs: differences(&m, manifest),
        }),
        None => Err(SweepError::Manifest {
            path,
            reason: "vanished right after it was written".into(),
        }),
    }
}

/// The sweep directory `dir` for a merge: it must exist, be a directory and hold a
/// manifest ([`SweepError::NotASweep`] otherwise, exit 2).
pub(super) fn sweep_dir_manifest(dir: &Path) -> Result<Manifest, SweepError> {
    let not = |reason: &str| SweepError::NotASweep {
        dir: dir.to_path_buf(),
        reason: reason.to_string(),
    };
    match std::fs::metadata(dir) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Err(not("no such directory")),
        Err(e) => return Err(io_err("inspect", dir)(e)),
        Ok(m) if !m.is_dir() => return Err(not("it is not a directory")),
        Ok(_) => {}
    }
    Manifest::read(dir)?.ok_or_else(|| {
        not(&format!(
            "it has no {MANIFEST_FILE} (give the --out directory of a `wheelrail sweep` run)"
        ))
    })
}

/// Paths of a sweep directory, for messages.
pub(super) fn display_dirs<P: AsRef<Path>>(dirs: &[P]) -> String {
    dirs.iter()
        .map(|d| d.as_ref().display().to_string())
        .collect::<Vec<_>>()
        .join(", ")
}
