//! Helpers shared by the command-line tests: run the real binary, parse its JSON, make a
//! scratch directory. Declared once in `tests/suite.rs`; each test file uses what it needs.
#![allow(dead_code)]

use std::path::PathBuf;
use std::process::{Command, Output};

/// The `wheelrail` binary built for these tests.
pub fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_wheelrail"))
}

/// Run `wheelrail args…` to completion and return its output (any exit status).
pub fn run(args: &[&str]) -> Output {
    bin().args(args).output().expect("run wheelrail")
}

/// Run `wheelrail args…`, require exit 0, and return its standard output (bytes, for
/// bit-for-bit comparisons).
pub fn ok(args: &[&str]) -> Vec<u8> {
    let out = run(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out.stdout
}

/// Run `wheelrail args…`, require exit 0, and parse its standard output as JSON.
pub fn json(args: &[&str]) -> serde_json::Value {
    serde_json::from_slice(&ok(args)).expect("JSON")
}

/// A scratch directory `wheelrail-<tag>-<pid>-<name>` under the system's temporary
/// directory, created and empty.
pub fn scratch(tag: &str, name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("wheelrail-{tag}-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("scratch dir");
    d
}
