//! Helpers of the sweep tests: temporary directories, a small plan and a synthetic solver
//! (quantity `y` = conformity · frequency + i · frequency, `z` = 1 + i).

#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

use wheelrail_io::sweep::{
    Case, FrequencyAxis, FrequencySpacing, Row, RunOptions, SweepPlan, Vary,
};

/// A fresh, empty directory under the system temp dir, removed on drop.
pub struct TempDir(PathBuf);

impl TempDir {
    pub fn new(name: &str) -> TempDir {
        static N: AtomicUsize = AtomicUsize::new(0);
        let p = std::env::temp_dir().join(format!(
            "wheelrail-sweep-util-{}-{name}-{}",
            std::process::id(),
            N.fetch_add(1, Ordering::SeqCst)
        ));
        let _ = std::fs::remove_dir_all(&p);
        std::fs::create_dir_all(&p).expect("temp dir");
        TempDir(p)
    }
    pub fn path(&self) -> &Path {
        &self.0
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

pub fn axis() -> FrequencyAxis {
    FrequencyAxis::Grid {
        start_hz: 10.0,
        stop_hz: 1000.0,
        points: 5,
        spacing: FrequencySpacing::Log,
    }
}

/// 4 conformities × 3 pads = 12 cases, chunks of 3 → 4 chunks.
pub fn plan_2d() -> SweepPlan {
    SweepPlan::new(
        "synthetic",
        vec!["contact.friction=0.3".into()],
        vec![
            Vary::parse("contact.conformity=20:50:4").expect("conformity"),
            Vary::parse("support.pad=soft,hard,soft").expect("pad"),
        ],
        axis(),
        3,
    )
    .expect("plan")
}

/// The value of `key` in the case (NaN if absent or not a number).
pub fn value_of(case: &Case, key: &str) -> f64 {
    case.values
        .iter()
        .find(|(k, _)| k == key)
        .and_then(|(_, v)| v.parse().ok())
        .unwrap_or(f64::NAN)
}

pub fn synthetic(plan: &SweepPlan, case: &Case) -> Vec<Row> {
    let k = value_of(case, "contact.conformity");
    let mut rows = Vec::new();
    for f in plan.frequencies_hz() {
        rows.push(Row::new(case.index, f, "y", k * f, f));
        rows.push(Row::new(case.index, f, "z", 1.0, 1.0));
    }
    rows
}

pub fn opts(threads: usize) -> RunOptions {
    RunOptions {
        threads: Some(threads),
        ..RunOptions::default()
    }
}

pub fn read(p: &Path) -> String {
    std::fs::read_to_string(p).expect("read")
}
