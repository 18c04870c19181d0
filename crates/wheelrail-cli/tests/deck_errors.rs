//! Bad input gets a specific error naming the key, the value, the allowed range and the
//! file line; exit code 2; never a panic. These run the real binary.

use std::path::PathBuf;
use std::process::{Command, Output};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_wheelrail"))
}

fn tmpdir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("wheelrail-cli-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).expect("temp dir");
    d
}

fn run_deck(name: &str, text: &str, extra: &[&str]) -> (Output, String) {
    let dir = tmpdir(name);
    let path = dir.join("deck.toml");
    std::fs::write(&path, text).expect("write deck");
    let out = bin()
        .arg("--deck")
        .arg(&path)
        .args(extra)
        .arg("deck")
        .output()
        .expect("run wheelrail");
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    (out, err)
}

fn assert_refused(out: &Output, err: &str, needles: &[&str]) {
    assert_eq!(out.status.code(), Some(2), "exit code; stderr:\n{err}");
    assert!(out.stdout.is_empty(), "nothing printed on stdout on error");
    assert!(!err.contains("panicked"), "no panic:\n{err}");
    for n in needles {
        assert!(err.contains(n), "stderr lacks `{n}`:\n{err}");
    }
}

#[test]
fn unknown_key_names_it_and_the_line() {
    let (o, e) = run_deck("unknown", "[contact]\nconformity = 51\nlod_n = 5\n", &[]);
    assert_refused(
        &o,
        &e,
        &[
            "unknown key `contact.lod_n`",
            "deck.toml:3:1",
            "did you mean `contact.load_n`",
        ],
    );
}

#[test]
fn unknown_table_is_refused() {
    let (o, e) = run_deck("table", "[contakt]\nconformity = 51\n", &[]);
    assert_refused(&o, &e, &["unknown table `contakt`", "deck.toml:1:2"]);
}

#[test]
fn wrong_type_names_expected_type() {
    let (o, e) = run_deck("type", "[contact]\nload_n = \"heavy\"\n", &[]);
    assert_refused(
        &o,
        &e,
        &[
            "`contact.load_n` expects a number",
            "string",
            "\"heavy\"",
            "deck.toml:2:10",
        ],
    );
}

#[test]
fn conformity_must_exceed_one() {
    let (o, e) = run_deck("k", "[contact]\nconformity = 1.0\n", &[]);
    assert_refused(
        &o,
        &e,
        &[
            "`contact.conformity` = 1.0 is out of range",
            "> 1",
            "deck.toml:2:14",
        ],
    );
}

#[test]
fn friction_must_be_positive() {
    let (o, e) = run_deck("mu", "[contact]\nfriction = 0\n", &[]);
    assert_refused(
        &o,
        &e,
        &[
            "`contact.friction` = 0 is out of range",
            "≥ 0.001",
            "deck.toml:2:12",
        ],
    );
}

#[test]
fn load_must_be_positive() {
    let (o, e) = run_deck("load", "[contact]\nload_n = -50e3\n", &[]);
    assert_refused(
        &o,
        &e,
        &[
            "`contact.load_n` = -50e3 is out of range",
            "≥ 1 N",
            "deck.toml:2:10",
        ],
    );
}

#[test]
fn speed_must_be_positive() {
    let (o, e) = run_deck("speed", "[contact]\nspeed_m_s = 0.0\n", &[]);
    assert_refused(
        &o,
        &e,
        &[
            "`contact.speed_m_s` = 0.0 is out of range",
            "≥ 0.001 m/s",
            "deck.toml:2",
        ],
    );
}

#[test]
fn negative_stiffness_is_refused() {
    let (o, e) = run_deck(
        "stiff",
        "[support.soft]\npad_vertical_stiffness_n_per_m2 = -5e7\n",
        &[],
    );
    assert_refused(
        &o,
        &e,
        &[
            "`support.soft.pad_vertical_stiffness_n_per_m2` = -5e7 is out of range",
            "≥ 500000 N/m^2",
            "deck.toml:2",
        ],
    );
}

#[test]
fn negative_mass_is_refused() {
    let (o, e) = run_deck("mass", "[support]\nsleeper_mass_kg_per_m = -75\n", &[]);
    assert_refused(
        &o,
        &e,
        &[
            "`support.sleeper_mass_kg_per_m` = -75 is out of range",
            "≥ 0 kg/m",
            "deck.toml:2",
        ],
    );
}

#[test]
fn non_finite_is_refused() {
    let (o, e) = run_deck("nan", "[contact]\nload_n = nan\n", &[]);
    assert_refused(
        &o,
        &e,
        &["`contact.load_n` = nan is not finite", "deck.toml:2:10"],
    );
    let (o, e) = run_deck("inf", "[wheel]\nradius_m = inf\n", &[]);
    assert_refused(&o, &e, &["`wheel.radius_m` = inf is not finite"]);
}

#[test]
fn frequency_range_must_increase() {
    let (o, e) = run_deck("freq", "[frequency]\nstart_hz = 3000\nstop_hz = 20\n", &[]);
    assert_refused(
        &o,
        &e,
        &[
            "frequency.stop_hz = 20 must be greater than frequency.start_hz = 3000",
            "deck.toml:3",
        ],
    );
}

#[test]
fn bad_choice_lists_allowed() {
    let (o, e) = run_deck("pad", "[support]\npad = \"medium\"\n", &[]);
    assert_refused(
        &o,
        &e,
        &[
            "`support.pad` = \"medium\" is not allowed",
            "\"soft\", \"hard\"",
            "deck.toml:2:7",
        ],
    );
}

#[test]
fn invalid_toml_points_at_the_error() {
    let (o, e) = run_deck("syntax", "[contact]\nload_n = = 5\n", &[]);
    assert_refused(&o, &e, &["invalid TOML", "deck.toml:2"]);
}

#[test]
fn set_override_errors_name_the_argument() {
    let (o, e) = run_deck("set", "", &["--set", "contact.conformity=0.5"]);
    assert_refused(
        &o,
        &e,
        &[
            "`contact.conformity` = 0.5 is out of range",
            "--set contact.conformity=0.5",
        ],
    );
    let (o, e) = run_deck("set2", "", &["--set", "contact.conformity"]);
    assert_refused(&o, &e, &["--set expects KEY=VALUE"]);
    let (o, e) = run_deck("set3", "", &["--set", "contact.load_n=heavy"]);
    assert_refused(&o, &e, &["`contact.load_n` expects a number", "\"heavy\""]);
}

#[test]
fn unknown_preset_is_refused() {
    let (o, e) = run_deck("preset", "", &["--preset", "paper-1998"]);
    assert_refused(&o, &e, &["unknown preset `paper-1998`", "`paper-1997`"]);
}

#[test]
fn missing_file_is_reported() {
    let out = bin()
        .args(["--deck", "/nonexistent/deck.toml", "deck"])
        .output()
        .expect("run");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        err.contains("cannot read deck file `/nonexistent/deck.toml`"),
        "{err}"
    );
}

#[test]
fn resolved_deck_reads_back_unchanged() {
    let out = bin()
        .args([
            "--preset",
            "paper-1997",
            "--set",
            "contact.conformity=21",
            "deck",
        ])
        .output()
        .expect("run");
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout).into_owned();
    let (o2, e2) = run_deck("roundtrip", &text, &[]);
    assert!(o2.status.success(), "{e2}");
    assert_eq!(String::from_utf8_lossy(&o2.stdout), text);
}

/// Issue 16 item 11: `contact.location_rad = 0.95` (inside its range |α| < 1) was refused by
/// every command, blaming `two_point.offset_b_m`. The joint constraint |ρ sin α + BC| < 0.9ρ
/// belongs to the two-point geometry (contact.md §5): the single-point models compute, the
/// two-point ones refuse it naming the key the user set and the α range the offsets allow.
#[test]
fn location_is_checked_where_the_two_point_geometry_is_used() {
    let run = |args: &[&str]| {
        let out = bin().args(args).output().expect("run wheelrail");
        let err = String::from_utf8_lossy(&out.stderr).into_owned();
        (out, err)
    };
    let set = ["--set", "contact.location_rad=0.95"];
    for cmd in [
        &["contact", "--json"][..],
        &[
            "response",
            "--model",
            "low-spin",
            "--freq",
            "20:2500:3",
            "--json",
        ],
        &["creep", "--model", "high-spin", "--json"],
        &["stability", "--model", "low-spin", "--json"],
    ] {
        let (o, e) = run(&[&set[..], cmd].concat());
        assert_eq!(o.status.code(), Some(0), "{cmd:?}: {e}");
    }
    for cmd in [
        &["response", "--model", "two-point", "--freq", "20:2500:3"][..],
        &["creep", "--model", "two-point"],
        &["wear-modes", "--freq", "20:2500:3"],
        &["stability"],
    ] {
        let (o, e) = run(&[&set[..], cmd].concat());
        assert_refused(
            &o,
            &e,
            &[
                "`contact.location_rad` = 0.95 rad puts two-point contact B at y =",
                "off the rail profile",
                "< contact.location_rad < 0.94936 rad",
                "--> command line: --set contact.location_rad=0.95",
            ],
        );
        assert!(
            !e.contains("`two_point.offset_b_m` ="),
            "{cmd:?}: wrong key blamed: {e}"
        );
    }
    // an offset set by the user is blamed, pointing at the deck file line
    let (o, e) = run_deck("offset", "[two_point]\noffset_b_m = 0.25\n", &[]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "deck alone does not use the two-point model: {e}"
    );
    let dir = tmpdir("offset");
    let out = bin()
        .arg("--deck")
        .arg(dir.join("deck.toml"))
        .args(["creep", "--model", "two-point"])
        .output()
        .expect("run");
    let e = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_refused(
        &out,
        &e,
        &[
            "`two_point.offset_b_m` = 0.25 m puts two-point contact B",
            "deck.toml:2:14",
        ],
    );
}

/// Issue 16 item 9: a 5 MB value gave 15 MB of error output and a 200 KB line was echoed
/// whole. Echoed values are cut after 60 characters with an ellipsis and their length
/// (`deck::ECHO_LIMIT_CHARS`), deck lines to a 100-character window around the error
/// (`deck::LINE_LIMIT_CHARS`), and numbers in messages are never printed with hundreds of
/// digits. Every message below stays under 1 KB.
#[test]
fn huge_values_are_echoed_clipped() {
    let short = |o: &Output, e: &str, code: i32| {
        assert_eq!(o.status.code(), Some(code), "{}", &e[..e.len().min(500)]);
        assert!(
            e.len() < 1024,
            "{} bytes of stderr: {}",
            e.len(),
            &e[..e.len().min(500)]
        );
        assert!(!e.contains("panicked"));
    };
    // a 5 MB string where a number is expected
    let big = "a".repeat(5_000_000);
    let (o, e) = run_deck(
        "bigvalue",
        &format!("[contact]\nconformity = \"{big}\"\n"),
        &[],
    );
    short(&o, &e, 2);
    assert!(
        e.contains("expects a number") && e.contains("… (5000002 characters)"),
        "{e}"
    );
    // a 200 KB line with an error at its start
    let text = format!("[contact]\nload_n = -5 # {}\n", "c".repeat(200_000));
    let (o, e) = run_deck("bigline", &text, &[]);
    short(&o, &e, 2);
    assert!(
        e.contains("deck.toml:2:10") && e.contains("load_n = -5 # ccc") && e.contains('…'),
        "{e}"
    );
    // a 100 KB value and a 100 KB key on the command line (argv allows 128 KiB each)
    for arg in [
        format!("contact.conformity={}", "x".repeat(100_000)),
        format!("contact.{}=1", "k".repeat(100_000)),
        format!("contact.transient={}", "y".repeat(100_000)),
    ] {
        let out = bin().args(["--set", &arg, "deck"]).output().expect("run");
        let e = String::from_utf8_lossy(&out.stderr).into_owned();
        short(&out, &e, 2);
        assert!(e.contains("characters)"), "{e}");
    }
    // a huge number reaching a relation check and the core
    for (set, cmd) in [
        ("two_point.offset_b_m=1e300", "wear-modes"),
        ("wheel.radius_m=1e-300", "contact"),
    ] {
        let out = bin().args(["--set", set, cmd]).output().expect("run");
        let e = String::from_utf8_lossy(&out.stderr).into_owned();
        assert!(e.len() < 1024 && !e.contains("000000000000"), "{e}");
    }
}

/// Issue 16 item 10: a value of the wrong shape is named as such, and no "did you mean"
/// equals the key itself or points at the wrong key. Before: `friction = {a=1}` gave
/// "unknown table `contact.friction` … did you mean `contact.friction`?", `[support] soft
/// = 5` suggested `support.pad`, `[[contact]]` gave "unknown key `contact`".
#[test]
fn wrong_shapes_are_named_and_hints_are_right() {
    let cases: [(&str, &str, &[&str]); 5] = [
        (
            "shape1",
            "[contact]\nfriction = {a=1}\n",
            &[
                "`contact.friction` expects a number",
                "found a table",
                "deck.toml:2:12",
            ],
        ),
        (
            "shape2",
            "[contact.friction]\na = 1\n",
            &["`contact.friction` expects a number", "found a table"],
        ),
        (
            "shape3",
            "[support]\nsoft = 5\n",
            &[
                "`support.soft` expects a table, found an integer 5",
                "deck.toml:2:1",
            ],
        ),
        (
            "shape4",
            "[[contact]]\nconformity = 51\n",
            &[
                "`contact` expects a table, found an array of tables",
                "write the table as [contact]",
            ],
        ),
        (
            "shape5",
            "[support.sof]\npad_vertical_stiffness_n_per_m2 = 5\n",
            &[
                "unknown table `support.sof`",
                "did you mean `[support.soft]`?",
            ],
        ),
    ];
    for (name, text, needles) in cases {
        let (o, e) = run_deck(name, text, &[]);
        assert_refused(&o, &e, needles);
        assert!(!e.contains("unknown key `contact`"), "{name}: {e}");
        assert!(
            !e.contains("support.pad"),
            "{name}: wrong key suggested: {e}"
        );
        assert!(
            !e.contains("did you mean `contact.friction`"),
            "{name}: {e}"
        );
    }
    // the same on the command line
    let out = bin()
        .args(["--set", "support.soft=5", "deck"])
        .output()
        .expect("run");
    let e = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_refused(
        &out,
        &e,
        &[
            "`support.soft` is a table, not a key",
            "pad_vertical_stiffness_n_per_m2",
        ],
    );
}

/// Issue 16 "Also": `frequency.points = 1` was accepted in a deck while `--freq` needs
/// N ≥ 2; both now need a grid of at least two frequencies (one frequency: `creep
/// --freq-hz`), and the deck's stop must exceed its start whatever the count.
#[test]
fn deck_grid_and_freq_argument_agree() {
    let (o, e) = run_deck("points1", "[frequency]\npoints = 1\n", &[]);
    assert_refused(
        &o,
        &e,
        &[
            "`frequency.points` = 1 is out of range",
            "an integer from 2 to 10000000",
            "deck.toml:2:10",
        ],
    );
    let out = bin()
        .args(["receptance", "--freq", "20:2500:1"])
        .output()
        .expect("run");
    let e = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_refused(&out, &e, &["N must be from 2 to 10000000"]);
    let (o, e) = run_deck(
        "points2",
        "[frequency]\npoints = 2\nstart_hz = 100.0\nstop_hz = 50.0\n",
        &[],
    );
    assert_refused(
        &o,
        &e,
        &["frequency.stop_hz = 50 must be greater than frequency.start_hz = 100"],
    );
}

/// Issue 16 "Also": valid values that look like a unit slip (speed > 150 m/s, modulus
/// < 1e9 Pa, load < 100 N) get a one-line warning on stderr, never in the JSON; the
/// reference deck gets none.
#[test]
fn unit_slips_are_warned_on_stderr_only() {
    let out = bin()
        .args([
            "--set",
            "contact.speed_m_s=180",
            "--set",
            "material.youngs_modulus_pa=207",
            "--set",
            "contact.load_n=50",
            "contact",
            "--json",
        ])
        .output()
        .expect("run");
    assert_eq!(out.status.code(), Some(0));
    let e = String::from_utf8_lossy(&out.stderr).into_owned();
    let lines: Vec<&str> = e.lines().collect();
    assert_eq!(lines.len(), 3, "{e}");
    assert!(
        lines[0].starts_with("warning: `contact.speed_m_s` = 180 m/s (648 km/h)"),
        "{e}"
    );
    assert!(
        lines[1].starts_with("warning: `material.youngs_modulus_pa` = 207 Pa"),
        "{e}"
    );
    assert!(
        lines[2].starts_with("warning: `contact.load_n` = 50 N"),
        "{e}"
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("stdout is pure JSON");
    assert!(!v.to_string().contains("warning"));
    // at the thresholds, and for the reference deck: no warning
    let out = bin()
        .args([
            "--set",
            "contact.speed_m_s=150",
            "--set",
            "contact.load_n=100",
            "contact",
        ])
        .output()
        .expect("run");
    assert!(
        out.status.success() && out.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}
