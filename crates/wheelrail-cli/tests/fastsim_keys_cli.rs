//! The FASTSIM deck keys `simulate.fastsim_nx`, `simulate.fastsim_ny`, `simulate.fastsim_form`
//! and `simulate.fastsim_iteration` (issue 13 §1, §5; time_domain.md §3.5 c, f–i, §4.1, §10.1),
//! run as the real binary: bad values exit 2 naming the key and its range; the grid reaches
//! `simulate`, `simulate --roll-slip` and `corrugate`; the single evaluation with the state
//! shift (`fused` + `linearised`) is used (one evaluation per step) and agrees with the chord
//! iteration within the documented deviation; the defaults give the former output bit for bit.

use crate::common::{json, ok, run, scratch};

fn tmp(name: &str) -> std::path::PathBuf {
    scratch("fkeys", name)
}

/// A short FASTSIM pass (500 steps of 10 µs over the reference ripple, 2.8 periods).
const SIM: &[&str] = &[
    "simulate",
    "--model",
    "fastsim",
    "--duration-s",
    "0.005",
    "--json",
];

fn with(sets: &[&str], tail: &[&str]) -> Vec<String> {
    let mut a: Vec<String> = Vec::new();
    for s in sets {
        a.push("--set".into());
        a.push((*s).into());
    }
    a.extend(tail.iter().map(|s| s.to_string()));
    a
}

fn strs(v: &[String]) -> Vec<&str> {
    v.iter().map(String::as_str).collect()
}

#[test]
fn bad_fastsim_keys_exit_2_naming_the_key_and_range() {
    for (set, key, range) in [
        (
            "simulate.fastsim_nx=1",
            "simulate.fastsim_nx",
            "from 2 to 400",
        ),
        (
            "simulate.fastsim_nx=401",
            "simulate.fastsim_nx",
            "from 2 to 400",
        ),
        (
            "simulate.fastsim_ny=0",
            "simulate.fastsim_ny",
            "from 2 to 400",
        ),
        (
            "simulate.fastsim_form=foo",
            "simulate.fastsim_form",
            "\"flat\", \"fused\", \"strips\", \"buffered\", \"substeps\", \"merged\"",
        ),
        (
            "simulate.fastsim_iteration=bar",
            "simulate.fastsim_iteration",
            "\"chord\", \"linearised\", \"corrected\"",
        ),
    ] {
        let a = with(&[set], SIM);
        let o = run(&strs(&a));
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{set}: {err}");
        assert!(err.contains(key) && err.contains(range), "{set}: {err}");
        assert!(o.stdout.is_empty(), "{set}: nothing on stdout");
    }
}

#[test]
fn defaults_set_explicitly_give_the_default_output_bit_for_bit() {
    // The defaults are the former fixed choices (50 × 50, `Flat`, chord): the output with the
    // four keys set to them equals the output without them, byte for byte, and the deck echo
    // carries the keys with those values.
    let default = ok(SIM);
    let a = with(
        &[
            "simulate.fastsim_nx=50",
            "simulate.fastsim_ny=50",
            "simulate.fastsim_form=flat",
            "simulate.fastsim_iteration=chord",
        ],
        SIM,
    );
    assert!(
        ok(&strs(&a)) == default,
        "explicit defaults change the output"
    );
    let v: serde_json::Value = serde_json::from_slice(&default).expect("JSON");
    let s = &v["deck"]["simulate"];
    assert_eq!(s["fastsim_nx"], 50, "{s}");
    assert_eq!(s["fastsim_ny"], 50, "{s}");
    assert_eq!(s["fastsim_form"], "flat", "{s}");
    assert_eq!(s["fastsim_iteration"], "chord", "{s}");
}

#[test]
fn the_grid_reaches_simulate_roll_slip_and_corrugate() {
    // A coarser grid (20 elements along x, element length 2a0/20, §3.5 c) is another
    // discretisation: its forces differ from 50 × 50 (measured: steady Q_y 7088.9 N against
    // 7113.9 N, 0.35 %), and the deck echo says which grid ran.
    let base = json(SIM);
    let a = with(&["simulate.fastsim_nx=20"], SIM);
    let coarse = json(&strs(&a));
    assert_eq!(coarse["deck"]["simulate"]["fastsim_nx"], 20);
    let qy = |v: &serde_json::Value| v["summary"]["steady_qy_n"].as_f64().unwrap_or(f64::NAN);
    let d = (qy(&coarse) / qy(&base) - 1.0).abs();
    assert!(
        d > 1e-3,
        "nx = 20 against 50: steady Q_y {} vs {}",
        qy(&coarse),
        qy(&base)
    );
    // ny alone too (measured: steady Q_y 5.3e-5 relative)
    let a = with(&["simulate.fastsim_ny=20"], SIM);
    let q20 = qy(&json(&strs(&a)));
    assert!(
        (q20 / qy(&base) - 1.0).abs() > 1e-6,
        "ny = 20 is used: steady Q_y {q20} vs {}",
        qy(&base)
    );

    // roll–slip (time_domain.md §7): the steady state of the kick's pass uses the grid
    let rs = [
        "simulate",
        "--model",
        "fastsim",
        "--roll-slip",
        "--duration-s",
        "0.01",
        "--json",
    ];
    let w = "simulate.window_s=0.002";
    let r0 = json(&strs(&with(&[w], &rs)));
    let r1 = json(&strs(&with(&[w, "simulate.fastsim_nx=20"], &rs)));
    let q = |v: &serde_json::Value| {
        v["roll_slip"]["steady_q"]["qy_n"]
            .as_f64()
            .unwrap_or(f64::NAN)
    };
    assert!(
        (q(&r1) / q(&r0) - 1.0).abs() > 1e-3,
        "roll-slip steady Q_y {} vs {}",
        q(&r1),
        q(&r0)
    );

    // corrugate (time_domain.md §8): the wear of the passes uses the grid, and the run's
    // fingerprint (the deck) holds it
    let dir = tmp("corr");
    let c = [
        "corrugate.passes=100",
        "corrugate.update_every=100",
        "corrugate.run_in_m=0.1",
        "corrugate.section_length_m=0.1",
    ];
    let go = |extra: &[&str], out: &std::path::Path| -> String {
        let mut sets = c.to_vec();
        sets.extend_from_slice(extra);
        let o = out.to_string_lossy().to_string();
        ok(&strs(&with(
            &sets,
            &["corrugate", "--model", "fastsim", "--out", &o],
        )));
        std::fs::read_to_string(out.join("growth.csv")).unwrap_or_default()
    };
    let g0 = go(&[], &dir.join("a"));
    let g1 = go(&["simulate.fastsim_nx=20"], &dir.join("b"));
    assert!(
        !g0.is_empty() && g0 != g1,
        "corrugate growth with nx = 20 differs"
    );
    // the directory of the 50 × 50 run is refused for the 20 × 50 deck (another fingerprint)
    let o = dir.join("a").to_string_lossy().to_string();
    let mut sets = c.to_vec();
    sets.push("simulate.fastsim_nx=20");
    let r = run(&strs(&with(
        &sets,
        &["corrugate", "--model", "fastsim", "--out", &o],
    )));
    assert!(
        !r.status.success(),
        "resuming another grid's run is refused"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

fn column(csv: &str, name: &str) -> Vec<f64> {
    let mut lines = csv.lines();
    let head: Vec<&str> = lines.next().unwrap_or("").split(',').collect();
    let Some(i) = head.iter().position(|h| *h == name) else {
        return Vec::new();
    };
    lines
        .map(|l| {
            l.split(',')
                .nth(i)
                .and_then(|x| x.parse().ok())
                .unwrap_or(f64::NAN)
        })
        .collect()
}

#[test]
fn fused_linearised_is_one_evaluation_and_agrees_with_the_chord_iteration() {
    // time_domain.md §4.1 "Single evaluation" with the state shift (§3.5 i): one law
    // evaluation per step (the chord iteration ≈ 2 on this pass), forces within the
    // documented deviation (broadband pass: ≤ 4.2e-6 P0); tolerance 1e-4 P0 on every
    // recorded step of P, Q_x, Q_y and M_z / 10 mm (measured here: Q_y 6.4e-8 P0).
    let dir = tmp("lin");
    let (a, b) = (dir.join("chord.csv"), dir.join("lin.csv"));
    let (sa, sb) = (
        a.to_string_lossy().to_string(),
        b.to_string_lossy().to_string(),
    );
    let mut t0: Vec<&str> = SIM.to_vec();
    t0.extend(["--csv", &sa]);
    let chord = json(&t0);
    let mut t1: Vec<&str> = SIM.to_vec();
    t1.extend(["--csv", &sb]);
    let lin = json(&strs(&with(
        &[
            "simulate.fastsim_form=fused",
            "simulate.fastsim_iteration=linearised",
        ],
        &t1,
    )));
    let it = |v: &serde_json::Value| v["summary"]["mean_iterations"].as_f64().unwrap_or(f64::NAN);
    assert!(
        it(&chord) > 1.5,
        "chord: {} evaluations per step",
        it(&chord)
    );
    assert!(it(&lin) < 1.1, "single evaluation: {} per step", it(&lin));
    let p0 = json(&["deck", "--json"])["contact"]["load_n"]
        .as_f64()
        .unwrap_or(50e3);
    let (ca, cb) = (
        std::fs::read_to_string(&a).expect("chord csv"),
        std::fs::read_to_string(&b).expect("lin csv"),
    );
    for (k, scale) in [("p_n", 1.0), ("qx_n", 1.0), ("qy_n", 1.0), ("mz_nm", 0.01)] {
        let (x, y) = (column(&ca, k), column(&cb, k));
        assert!(
            x.len() == 500 && x.len() == y.len(),
            "{k}: {} rows",
            x.len()
        );
        let m = x
            .iter()
            .zip(&y)
            .map(|(u, v)| (u - v).abs() / scale)
            .fold(0.0_f64, f64::max);
        assert!(
            m <= 1e-4 * p0,
            "{k}: max deviation {m} > 1e-4 P0 = {}",
            1e-4 * p0
        );
        assert!(
            x != y,
            "{k}: the single evaluation ran (not the same numbers)"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}
