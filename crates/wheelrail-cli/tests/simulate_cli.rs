//! `wheelrail simulate` (issue 13), run as the real binary: the harmonic of the time domain
//! equals `wheelrail response` on the causal deck (review D1), the history CSV, bad input.

use std::process::Command;

use crate::common::{json, run};

fn tmp(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("wheelrail-sim-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).expect("dir");
    d
}

/// The small ripple (1 % of the reference) on the causal deck.
const SMALL: &[&str] = &[
    "--set",
    "support.damping=causal",
    "--set",
    "ripple.displacement_m=5e-8",
    "--set",
    "ripple.rotation_rad=3.3e-6",
];

fn pair(v: &serde_json::Value) -> (f64, f64) {
    (
        v[0].as_f64().unwrap_or(f64::NAN),
        v[1].as_f64().unwrap_or(f64::NAN),
    )
}

#[test]
fn harmonic_equals_response_on_the_causal_deck() {
    // time_domain.md §2.3, §6: λ = 50 mm at 27.8 m/s is 556 Hz; the time domain (full slip)
    // against `response --model high-spin` at 556 Hz, both on support.damping = causal:
    // within 1 % and 1° for every key of the contract (measured ≤ 0.04 %, 0.04°).
    let mut a = SMALL.to_vec();
    a.extend(["simulate", "--model", "full-slip", "--json"]);
    let s = json(&a);
    let mut b = SMALL.to_vec();
    b.extend([
        "response",
        "--model",
        "high-spin",
        "--freq",
        "556:600:2",
        "--json",
    ]);
    let r = json(&b);
    let f = s["harmonic"]["freq_hz"].as_f64().unwrap_or(0.0);
    assert!((f - 556.0).abs() < 1e-9, "{f}");
    assert_eq!(r["frequency_hz"][0].as_f64(), Some(556.0));
    for k in ["p_n", "qx_n", "qy_n", "r_theta_m", "w_w"] {
        let (tr, ti) = pair(&s["harmonic"][k]);
        let (fr, fi) = pair(&r["response"][k][0]);
        let amp = (tr.hypot(ti) / fr.hypot(fi) - 1.0).abs();
        let mut dph = (ti.atan2(tr) - fi.atan2(fr)).to_degrees();
        dph = (dph + 180.0).rem_euclid(360.0) - 180.0;
        assert!(
            amp < 0.01 && dph.abs() < 1.0,
            "{k}: amplitude {amp}, phase {dph}°"
        );
    }
    assert_eq!(s["units"]["p_n"], "N");
    assert!(
        s["energy_j"]["imbalance"].as_f64().unwrap_or(1.0).abs()
            < 1e-3 * s["energy_j"]["drive"].as_f64().unwrap_or(0.0).abs()
    );
}

#[test]
fn history_csv_has_every_recorded_step_with_units() {
    let d = tmp("csv");
    let p = d.join("h.csv");
    let ps = p.to_string_lossy().to_string();
    let out = run(&[
        "--set",
        "simulate.record_every=10",
        "simulate",
        "--duration-s",
        "0.02",
        "--csv",
        &ps,
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&p).expect("csv");
    let mut lines = text.lines();
    let head = lines.next().unwrap_or("");
    assert!(
        head.starts_with("time_s,x_m,p_n,qx_n,qy_n,mz_nm,"),
        "{head}"
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| {
            l.split(',')
                .map(|x| x.parse().unwrap_or(f64::NAN))
                .collect()
        })
        .collect();
    // 0.02 s of 9.992 µs steps (the 50 mm period in 180 whole steps) = 2002 steps: every
    // 10th and the last
    assert_eq!(rows.len(), 2002 / 10 + 1, "rows");
    let last = rows.last().map_or(0.0, |r| r[0]);
    assert!(
        (last - 2002.0 * 0.05 / 27.8 / 180.0).abs() < 1e-12,
        "{last}"
    );
    assert!(rows
        .iter()
        .all(|r| r.len() == head.split(',').count() && r.iter().all(|x| x.is_finite())));
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn bad_input_exits_2_naming_the_key_and_writes_nothing() {
    let d = tmp("bad");
    let p = d.join("h.csv");
    let ps = p.to_string_lossy().to_string();
    for (args, key) in [
        (vec!["--set", "simulate.step_s=2e-5"], "step_s"),
        (vec!["--set", "ripple.wavelength_m=0.01"], "wavelength_m"),
        (
            vec!["--set", "ripple.wavelength_m=-1"],
            "ripple.wavelength_m",
        ),
        // shorter than one ripple period λ/V = 1.8 ms: no whole period for the harmonic
        // (time_domain.md §6); it used to exit 1 with a non-finite harmonic
        (
            vec!["--set", "simulate.duration_s=0.001"],
            "simulate.duration_s",
        ),
    ] {
        let mut a = args.clone();
        a.extend(["simulate", "--csv", &ps]);
        let out = run(&a);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(key), "{args:?}: {err}");
        assert!(!p.exists(), "{args:?} wrote the CSV");
    }
    let out = run(&["simulate", "--duration-s", "-1"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--duration-s"));
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn roll_slip_mode_reports_the_rate() {
    // time_domain.md §7, §10.1: the reference deck with constant μ decays: the Q_y envelope
    // falls from 141 N to ≈ 0.15 N (1e-3 of its peak) within 0.3 s; the JSON carries the
    // rate, the verdict and the envelope.
    let v = json(&["simulate", "--roll-slip", "--json"]);
    let r = &v["roll_slip"];
    let q = r["final_over_peak"].as_f64().unwrap_or(f64::NAN);
    assert!(q < 1e-2, "final/peak = {q}");
    assert!(r["growth_rate_per_s"].is_number());
    assert_eq!(r["grows"], false);
    assert_eq!(r["friction_law"], "constant");
    assert!(r["envelope"]["qy_rms_n"].as_array().map_or(0, |a| a.len()) >= 4);
    // the falling law is taken from the deck
    let v = json(&[
        "--set",
        "simulate.friction_law=falling",
        "simulate",
        "--roll-slip",
        "--json",
        "--duration-s",
        "0.1",
    ]);
    assert_eq!(v["roll_slip"]["friction_law"], "falling");
}

/// A profile file of the deck's ripple (Δ = 5 µm, ψ = 0.327 mrad, λ = 50 mm) sampled every
/// `dx` m over [0, len] (time_domain.md §5.1).
fn ripple_profile(dx: f64, len: f64) -> String {
    let mut s = String::from("x_m,displacement_m,rotation_rad\n");
    let n = (len / dx).ceil() as usize;
    for i in 0..=n {
        let x = i as f64 * dx;
        let c = (2.0 * std::f64::consts::PI * x / 0.05).cos();
        s.push_str(&format!("{x:e},{:e},{:e}\n", 5e-6 * c, 0.327e-3 * c));
    }
    s
}

#[test]
fn a_profile_file_equals_the_ripple_it_samples() {
    // time_domain.md §5.1: the reference ripple written as a profile (1 mm samples, linear
    // interpolation: amplitude error (π Δx/λ)²/6 ≈ 7e-4) through a deck whose
    // `roughness.file` is relative to the deck, faded in over the ripple's 5 periods
    // (0.25 m): the P range equals the analytic ripple's within 20 N (4e-4 of P0 = 50 kN;
    // measured 7.4 N at the minimum, 1.4 N at the maximum).
    let d = tmp("profile");
    std::fs::write(d.join("p.csv"), ripple_profile(1e-3, 1.5)).expect("profile");
    let deck = d.join("deck.toml");
    std::fs::write(
        &deck,
        "[roughness]\nkind = \"profile\"\nfile = \"p.csv\"\nfade_in_m = 0.25\n",
    )
    .expect("deck");
    let ds = deck.to_string_lossy().to_string();
    let a = json(&["--deck", &ds, "simulate", "--duration-s", "0.05", "--json"]);
    let b = json(&["simulate", "--duration-s", "0.05", "--json"]);
    assert_eq!(a["input"]["roughness"]["kind"], "profile");
    assert!(a["harmonic"].is_null());
    for k in ["p_min_n", "p_max_n"] {
        let (x, y) = (
            a["summary"][k].as_f64().unwrap_or(f64::NAN),
            b["summary"][k].as_f64().unwrap_or(f64::NAN),
        );
        assert!((x - y).abs() < 20.0, "{k}: profile {x} vs ripple {y}");
    }
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn bad_roughness_files_exit_2_naming_file_line_column_and_rule() {
    let d = tmp("badfile");
    let p = d.join("p.csv");
    let ps = p.to_string_lossy().to_string();
    let h = d.join("h.csv");
    let hs = h.to_string_lossy().to_string();
    let good = ripple_profile(1e-3, 1.5);
    // line 4 (3rd sample) gets a NaN in its second column
    let mut lines: Vec<String> = good.lines().map(String::from).collect();
    lines[3] = "0.002,NaN,0".into();
    let nan = lines.join("\n");
    let mut lines: Vec<String> = good.lines().map(String::from).collect();
    lines.swap(5, 6);
    let swapped = lines.join("\n");
    let cases: Vec<(String, &str)> = vec![
        (nan, "p.csv:4:7: `NaN` is not finite"),
        (swapped, "p.csv:7:1: x_m = "),
        (ripple_profile(1e-3, 0.5), "shorter than the run"),
        (ripple_profile(5e-3, 1.5), "coarser than the contact allows"),
        (
            "x_m,displacement_m,rotation_rad\n0,0,0\n".into(),
            "at least 4",
        ),
        ("x,d,r\n".into(), "p.csv:1:1: header"),
    ];
    for (text, want) in cases {
        std::fs::write(&p, text).expect("write");
        let out = run(&[
            "--set",
            "roughness.kind=profile",
            "--set",
            &format!("roughness.file={ps}"),
            "simulate",
            "--duration-s",
            "0.05",
            "--csv",
            &hs,
        ]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{want}: {err}");
        assert!(err.contains(want), "expected `{want}` in: {err}");
        assert!(!h.exists() && !d.join("h.csv.partial").exists());
    }
    // a profile kind without a file
    let out = run(&["--set", "roughness.kind=profile", "simulate"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("roughness.file"));
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn a_spectrum_is_deterministic_for_a_seed() {
    let d = tmp("spectrum");
    let p = d.join("s.csv");
    std::fs::write(
        &p,
        "wavelength_m,level_db_re_1um\n0.0315,-10\n0.04,-8\n0.05,-6\n0.063,-4\n0.08,-2\n0.1,0\n",
    )
    .expect("spectrum");
    let ps = format!("roughness.file={}", p.to_string_lossy());
    let go = |seed: &str| {
        json(&[
            "--set",
            "roughness.kind=spectrum",
            "--set",
            &ps,
            "--set",
            seed,
            "simulate",
            "--duration-s",
            "0.03",
            "--json",
        ])
    };
    let (a, b, c) = (
        go("roughness.seed=1"),
        go("roughness.seed=1"),
        go("roughness.seed=2"),
    );
    assert_eq!(a["summary"], b["summary"]);
    assert_ne!(a["summary"], c["summary"]);
    assert_eq!(a["input"]["roughness"]["kind"], "spectrum");
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn a_killed_run_keeps_its_finished_chunks() {
    // time_domain.md §10.1: the history goes to FILE.partial, flushed at every chunk of
    // 20 000 steps; killed after the first chunk, the part file holds whole rows (each
    // with every column, time increasing) and FILE does not exist.
    use std::time::{Duration, Instant};
    let d = tmp("kill");
    let h = d.join("h.csv");
    let part = d.join("h.csv.partial");
    let hs = h.to_string_lossy().to_string();
    let mut child = Command::new(env!("CARGO_BIN_EXE_wheelrail"))
        .args(["simulate", "--duration-s", "5", "--csv", &hs])
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .expect("spawn");
    let t0 = Instant::now();
    let rows = |p: &std::path::Path| {
        std::fs::read_to_string(p).map_or(0, |t| t.lines().count().saturating_sub(1))
    };
    while rows(&part) < 20_000 && t0.elapsed() < Duration::from_secs(120) {
        std::thread::sleep(Duration::from_millis(50));
    }
    let _ = child.kill();
    let _ = child.wait();
    assert!(!h.exists(), "a killed run wrote the final CSV");
    let text = std::fs::read_to_string(&part).expect("part file");
    let mut lines = text.lines();
    let n = lines.next().map_or(0, |l| l.split(',').count());
    let t: Vec<f64> = lines
        .map(|l| {
            let v: Vec<f64> = l
                .split(',')
                .map(|x| x.parse().unwrap_or(f64::NAN))
                .collect();
            assert_eq!(v.len(), n, "a cut row: {l}");
            assert!(v.iter().all(|x| x.is_finite()), "{l}");
            v[0]
        })
        .collect();
    assert!(t.len() >= 20_000 && t.len() < 500_000, "{} rows", t.len());
    assert!(t.windows(2).all(|w| w[1] > w[0]));
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn plot_writes_the_history_figure_as_svg_or_png() {
    // time_domain.md §10.1: six panels (P, Q, creepages, spin, slip fraction, contact
    // position), SVG unless the name ends in .png
    let d = tmp("plot");
    for (name, magic) in [("h.svg", &b"<svg"[..]), ("h.png", &b"\x89PNG"[..])] {
        let p = d.join(name);
        let ps = p.to_string_lossy().to_string();
        let out = run(&["simulate", "--duration-s", "0.01", "--plot", &ps]);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let b = std::fs::read(&p).expect("figure");
        let at = b.windows(magic.len()).position(|w| w == magic);
        assert!(
            at.is_some_and(|i| i < 200),
            "{name} is not the expected format"
        );
        if name.ends_with("svg") {
            let t = String::from_utf8_lossy(&b);
            for panel in [
                "(a) normal force P",
                "(e) slip fraction",
                "(f) contact position",
            ] {
                assert!(t.contains(panel), "{panel}");
            }
        }
    }
    let _ = std::fs::remove_dir_all(&d);
}
