//! Physical bounds of the keys that had open ranges, and the sweep messages that spoke
//! for the core, through the real binary (issue 16, part 1's notes; docs/model/deck_bounds.md).
//!
//! Before: `contact.friction=1e-300 wear-modes` exited 1 with "internal error: non-finite
//! number in output", `contact.load_n=1e-300` with "singular system", `stability
//! --max-freq-hz 1e7` at `contact.speed_m_s=1e-300` with "singular system in closed-loop
//! determinant", `receptance --freq 1:1e300:3` with "Aberth–Ehrlich … did not converge";
//! sweeping `contact.location_rad` with the two-point model gave the core's "parameter
//! `offset_b` = 0.02 is outside the allowed range"; a 5000-character `--vary` value was
//! echoed whole (over 10 kB of error). Every end of every range is run by `ranges_cli.rs`
//! (which now also requires that no end fails to compute).

use std::path::PathBuf;
use std::process::{Command, Output};

const BIN: &str = env!("CARGO_BIN_EXE_wheelrail");

fn run(args: &[&str]) -> Output {
    Command::new(BIN)
        .args(args)
        .output()
        .expect("run wheelrail")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Exit 2 with a message naming `key` and `allowed` (the bound).
fn refused(args: &[&str], key: &str, allowed: &str) {
    let o = run(args);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    assert!(
        err.contains(key) && err.contains(allowed),
        "{args:?}: {err}"
    );
    assert!(
        !err.contains("internal error") && !err.contains("singular"),
        "{err}"
    );
}

#[test]
fn tiny_values_of_formerly_open_keys_are_refused_with_the_bound() {
    let cases: [(&str, &str, &str); 7] = [
        ("contact.friction=1e-300", "wear-modes", "≥ 0.001"),
        ("contact.load_n=1e-300", "stability", "≥ 1 N"),
        ("contact.speed_m_s=1e-300", "response", "≥ 0.001 m/s"),
        ("contact.hertz_compliance_factor=1e-300", "contact", "≥ 0.1"),
        ("material.youngs_modulus_pa=1e-300", "receptance", "≥ 1 Pa"),
        ("rail.mass_kg_per_m=1e300", "receptance", "≤ 6000 kg/m"),
        (
            "rail.section_torsion_constant_m4=1e300",
            "receptance",
            "≤ 0.0002 m^4",
        ),
    ];
    for (set, cmd, allowed) in cases {
        let key = set.split('=').next().unwrap_or_default();
        refused(&["--set", set, cmd, "--json"], key, allowed);
    }
}

#[test]
fn the_bounds_state_their_reason_in_the_deck() {
    let o = run(&["deck"]);
    assert_eq!(o.status.code(), Some(0));
    let text = String::from_utf8_lossy(&o.stdout);
    for (key, reason) in [
        ("friction", "at least 0.001 (below, the creep forces vanish"),
        ("speed_m_s", "at least 1 mm/s"),
        ("load_n", "at least 1 N"),
        ("mass_kg_per_m", "Part 2's value / 100 to x 100"),
        ("stop_hz", "at most 1e12 Hz"),
    ] {
        let line = text
            .lines()
            .find(|l| l.starts_with(&format!("{key} = ")))
            .unwrap_or_else(|| panic!("no line for {key}"));
        assert!(
            line.contains(reason) && line.contains("deck_bounds.md"),
            "{line}"
        );
    }
}

/// `stability --max-freq-hz 1e7` at the slowest speed allowed computes (exit 0, all three
/// models); at 1e-300 m/s the deck refuses the speed (before: exit 1, "singular system").
#[test]
fn stability_to_1e7_hz_at_the_slowest_speed() {
    refused(
        &[
            "--set",
            "contact.speed_m_s=1e-300",
            "stability",
            "--max-freq-hz",
            "1e7",
        ],
        "contact.speed_m_s",
        "≥ 0.001 m/s",
    );
    let o = run(&[
        "--set",
        "contact.speed_m_s=1e-3",
        "stability",
        "--json",
        "--max-freq-hz",
        "1e7",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("JSON");
    let cases = v["cases"].as_array().expect("cases");
    assert_eq!(cases.len(), 3, "{v}");
    for c in cases {
        assert_eq!(c["max_freq_hz"].as_f64(), Some(1e7), "{c}");
        assert!(c["margin"].as_f64().is_some_and(|m| m > 0.0), "{c}");
    }
}

/// Frequencies above 1e12 Hz are refused where they are given (before: exit 1 from the
/// polynomial root finder).
#[test]
fn frequencies_above_1e12_hz_are_refused() {
    for args in [
        &["receptance", "--freq", "1:1e300:3"][..],
        &["stability", "--max-freq-hz", "1e300"][..],
        &["creep", "--model", "low-spin", "--freq-hz", "1e13"][..],
        &["--set", "frequency.stop_hz=1e300", "receptance"][..],
    ] {
        let o = run(args);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        // "1e12" in the argument checks, "1000000000000 Hz" in the deck's range text
        assert!(
            err.contains("1e12") || err.contains("≤ 1000000000000 Hz"),
            "{args:?}: {err}"
        );
    }
    let o = run(&["receptance", "--json", "--freq", "1e11:1e12:2"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
}

/// A swept `contact.location_rad` outside the two-point geometry: the deck's message
/// naming the key and its allowed range, exit 2, before any case is solved.
#[test]
fn sweeping_location_with_the_two_point_model_gives_the_decks_message() {
    let dir: PathBuf =
        std::env::temp_dir().join(format!("wheelrail-bounds-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let d = dir.display().to_string();
    let o = run(&[
        "sweep",
        "--vary",
        "contact.location_rad=0.9,0.95",
        "--model",
        "two-point",
        "--freq",
        "20:2500:3",
        "--quiet",
        "--out",
        &d,
    ]);
    let err = stderr(&o);
    let _ = std::fs::remove_dir_all(&dir);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("case 1 (contact.location_rad=0.95)")
            && err.contains("`contact.location_rad` = 0.95 rad")
            && err.contains("needs -1 < contact.location_rad < 0.94936 rad"),
        "{err}"
    );
    assert!(!err.contains("offset_b`"), "the core's message: {err}");
    assert!(
        !err.contains("--set"),
        "a --set the user did not give: {err}"
    );
    // the single-point models take the same sweep
    let o = run(&[
        "sweep",
        "--vary",
        "contact.location_rad=0.9,0.95",
        "--freq",
        "20:2500:3",
        "--quiet",
        "--out",
        &d,
    ]);
    let _ = std::fs::remove_dir_all(&dir);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
}

/// `--vary` echoes long values clipped, as the deck does (60 characters, an ellipsis and
/// the full length).
#[test]
fn vary_messages_are_clipped() {
    let long_list = format!("contact.friction={}", "1,".repeat(3000));
    let long_start = format!("contact.friction=log:{}:3:4", "9".repeat(5000));
    let long_word = format!("contact.friction={}", "x".repeat(5000));
    let long_key = format!("contact.{}=1,2", "x".repeat(5000));
    for arg in [&long_list, &long_start, &long_word, &long_key] {
        let o = run(&[
            "sweep",
            "--vary",
            arg,
            "--out",
            "/nonexistent/never-written",
        ]);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{}", &err[..err.len().min(300)]);
        assert!(err.len() < 1000, "{} bytes: {}", err.len(), &err[..300]);
        assert!(err.contains("… ("), "{err}");
    }
}
