//! `wheelrail sweep --freq F1,F2,...` (issue 11 §3): a sweep over an explicit list of
//! frequencies equals the single `response` runs at those frequencies, resumes after a
//! kill to identical bytes, refuses bad lists with exit 2 naming the value; and a grid
//! sweep written by the binary before lists existed still resumes with its fingerprint.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_wheelrail"))
}

fn run(args: &[&str]) -> Output {
    bin().args(args).output().expect("run wheelrail")
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("wheelrail-freqlist-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

/// The summary JSON a sweep prints last on standard error.
fn summary(out: &Output) -> serde_json::Value {
    let err = String::from_utf8_lossy(&out.stderr);
    serde_json::from_str(err.lines().last().unwrap_or("{}")).expect("summary JSON")
}

/// (case, frequency bits, quantity) → (re, im) of a sweep CSV.
type Rows = BTreeMap<(usize, u64, String), (f64, f64)>;

fn rows(csv: &Path) -> Rows {
    let text = std::fs::read_to_string(csv).expect("sweep.csv");
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().expect("header").split(',').collect();
    let col = |n: &str| header.iter().position(|h| *h == n).expect(n);
    let (ci, fi, qi, ri, ii) = (
        col("case"),
        col("frequency_hz"),
        col("quantity"),
        col("re"),
        col("im"),
    );
    let mut out = Rows::new();
    for l in lines {
        let f: Vec<&str> = l.split(',').collect();
        let num = |i: usize| f[i].parse::<f64>().expect("number");
        let key = (
            f[ci].parse().expect("case"),
            num(fi).to_bits(),
            f[qi].to_string(),
        );
        assert!(
            out.insert(key, (num(ri), num(ii))).is_none(),
            "one row per key: {l}"
        );
    }
    out
}

#[test]
fn list_sweep_equals_single_response_runs() {
    // Tolerance: 1e-10 of |z| per value, the tolerance of issue 11's list-vs-grid test
    // (a single-frequency run starts the track's roots cold, a list may warm-start them);
    // measured: equal to the last bit.
    let out = tmp("equal");
    let freqs: [f64; 3] = [100.0, 500.0, 1650.0];
    let o = run(&[
        "sweep",
        "--vary",
        "contact.conformity=20,40",
        "--model",
        "high-spin",
        "--freq",
        "100,500,1650",
        "--quiet",
        "--threads",
        "1",
        "--out",
        out.to_str().expect("utf8"),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let manifest: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("sweep.json")).expect("manifest"))
            .expect("json");
    assert_eq!(
        manifest["plan"]["frequency"],
        serde_json::json!({"list_hz": [100.0, 500.0, 1650.0]})
    );
    assert_eq!(manifest["frequencies"], 3);
    let got = rows(&out.join("sweep.csv"));
    let mut compared = 0;
    let mut worst: f64 = 0.0;
    for (case, k) in ["20", "40"].iter().enumerate() {
        for f in freqs {
            let o = run(&[
                "--set",
                &format!("contact.conformity={k}"),
                "response",
                "--model",
                "high-spin",
                "--freq",
                &f.to_string(),
                "--json",
            ]);
            assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
            let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("json");
            let resp = v["response"].as_object().expect("response");
            for (q, arr) in resp {
                let z = &arr[0];
                let (re, im) = (z[0].as_f64().expect("re"), z[1].as_f64().expect("im"));
                let (sre, sim) = got
                    .get(&(case, f.to_bits(), q.clone()))
                    .unwrap_or_else(|| panic!("sweep row case {case} {f} Hz {q}"));
                let scale = re.hypot(im).max(f64::MIN_POSITIVE);
                let d = (sre - re).hypot(sim - im) / scale;
                worst = worst.max(d);
                assert!(
                    d <= 1e-10,
                    "case {case} {f} Hz {q}: {sre}+{sim}i vs {re}+{im}i"
                );
                compared += 1;
            }
        }
    }
    assert_eq!(compared, got.len(), "every sweep row compared");
    assert!(compared >= 2 * 3 * 10, "{compared}");
    eprintln!("list sweep vs single runs: {compared} values, worst relative difference {worst:e}");
    let _ = std::fs::remove_dir_all(&out);
}

fn kill_args(out: &Path, list: &str) -> Vec<String> {
    [
        "sweep",
        "--vary",
        "contact.conformity=20:100:40",
        "--model",
        "high-spin",
        "--freq",
        list,
        "--quantity",
        "w_w",
        "--chunk-size",
        "2",
        "--threads",
        "1",
        "--quiet",
        "--out",
    ]
    .iter()
    .map(|s| s.to_string())
    .chain([out.display().to_string()])
    .collect()
}

fn n_chunks(dir: &Path) -> usize {
    std::fs::read_dir(dir.join("chunks"))
        .map(|d| {
            d.filter_map(|e| e.ok())
                .filter(|e| e.file_name().to_string_lossy().ends_with(".csv"))
                .count()
        })
        .unwrap_or(0)
}

#[test]
fn killed_list_sweep_resumes_to_identical_bytes() {
    // 600 frequencies that are no grid (a log grid with every third point nudged), 40
    // cases in 20 chunks: killed after 3 chunks, resumed, and compared with a clean run
    let list: Vec<String> = (0..600)
        .map(|i| {
            let f = 20.0 * (2500.0f64 / 20.0).powf(i as f64 / 599.0);
            (if i % 3 == 1 { f * 1.001 } else { f }).to_string()
        })
        .collect();
    let list = list.join(",");
    let base = tmp("kill");
    let (killed, clean) = (base.join("killed"), base.join("clean"));
    let mut child = bin()
        .args(kill_args(&killed, &list))
        .stderr(Stdio::null())
        .spawn()
        .expect("start");
    let t0 = Instant::now();
    while n_chunks(&killed) < 3 && t0.elapsed() < Duration::from_secs(120) {
        std::thread::sleep(Duration::from_millis(2));
    }
    child.kill().expect("kill");
    let _ = child.wait();
    let done = n_chunks(&killed);
    assert!((3..20).contains(&done), "killed halfway ({done}/20)");
    assert!(!killed.join("sweep.csv").exists());
    let manifest = std::fs::read(killed.join("sweep.json")).expect("manifest");

    let o = bin()
        .args(kill_args(&killed, &list))
        .output()
        .expect("resume");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let s = summary(&o);
    assert!(
        s["chunks_skipped"].as_u64().unwrap_or(0) as usize + 1 >= done,
        "finished chunks kept: {s}"
    );
    assert_eq!(
        std::fs::read(killed.join("sweep.json")).expect("m"),
        manifest
    );
    let o = bin()
        .args(kill_args(&clean, &list))
        .output()
        .expect("clean");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let a = std::fs::read(killed.join("sweep.csv")).expect("resumed");
    let b = std::fs::read(clean.join("sweep.csv")).expect("clean");
    assert!(a == b, "resumed list sweep equals an uninterrupted run");
    assert_eq!(rows(&clean.join("sweep.csv")).len(), 40 * 600);
    let _ = std::fs::remove_dir_all(&base);
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).expect("mkdir");
    for e in std::fs::read_dir(from).expect("read fixture") {
        let e = e.expect("entry");
        let p = e.path();
        if p.is_dir() {
            copy_dir(&p, &to.join(e.file_name()));
        } else {
            std::fs::copy(&p, to.join(e.file_name())).expect("copy");
        }
    }
}

#[test]
fn grid_sweep_written_before_lists_resumes_with_its_fingerprint() {
    // tests/fixtures/grid_sweep_before_lists/ holds a grid sweep written with exactly these
    // arguments: first by the binary before lists existed (i11b at f1b36db; same chunks and
    // merged bytes), regenerated after the time-domain keys, the `[roughness]` keys and the
    // section-FE keys (issue 14), `roughness.periodic` and the four `simulate.fastsim_*` keys
    // joined the deck (the base deck, so the fingerprint, changed
    // for a reason that is not the frequency axis; the chunk values moved by ≤ 1e-13
    // relative when the condensed 3 × 3 solve became explicit, coupling.md §2.8). That a grid
    // axis is written and fingerprinted as before lists is pinned independently by
    // wheelrail-io's `grid_axis_is_written_and_fingerprinted_as_before_lists`. Regenerate
    // the fixture when a deck key is added or a default changes.
    let fixture =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/grid_sweep_before_lists");
    let dir = tmp("old-grid");
    copy_dir(&fixture, &dir);
    let manifest = std::fs::read(dir.join("sweep.json")).expect("manifest");
    let csv = std::fs::read(dir.join("sweep.csv")).expect("csv");
    std::fs::remove_file(dir.join("sweep.csv")).expect("rm merged");
    let o = run(&[
        "sweep",
        "--vary",
        "contact.conformity=20,40",
        "--freq",
        "100:1000:3",
        "--quantity",
        "w_w,p_n",
        "--chunk-size",
        "1",
        "--out",
        dir.to_str().expect("utf8"),
        "--quiet",
        "--threads",
        "1",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let s = summary(&o);
    assert_eq!(s["chunks_skipped"], 2, "{s}");
    assert_eq!(s["cases_solved"], 0, "{s}");
    assert_eq!(std::fs::read(dir.join("sweep.json")).expect("m"), manifest);
    let v: serde_json::Value = serde_json::from_slice(&manifest).expect("json");
    assert_eq!(v["fingerprint"], "fnv1a64:15abdfea9683f732");
    assert_eq!(std::fs::read(dir.join("sweep.csv")).expect("merged"), csv);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_lists_exit_2_naming_the_value_and_write_nothing() {
    let cases: [(&str, &str); 9] = [
        ("100,abc,500", "`abc` is not a number"),
        ("100,,500", "an empty entry"),
        ("100,", "an empty entry"),
        ("100,-5", "-5 Hz is not a finite frequency > 0"),
        ("0", "0 Hz is not a finite frequency > 0"),
        ("100,2e12", "2e12 Hz is not a finite frequency > 0 and ≤ 1e12 Hz"),
        ("inf", "inf Hz is not a finite frequency"),
        (
            "500,100",
            "frequency 2 = 100 Hz is not above frequency 1 = 500 Hz",
        ),
        (
            "100,500,500",
            "frequency 3 = 500 Hz is not above frequency 2 = 500 Hz: a sweep's frequency list must be strictly increasing, without duplicates",
        ),
    ];
    let out = tmp("bad");
    for (list, want) in cases {
        let o = run(&[
            "sweep",
            "--vary",
            "contact.conformity=20,40",
            "--freq",
            list,
            "--quiet",
            "--out",
            out.to_str().expect("utf8"),
        ]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "--freq {list}: {err}");
        assert!(
            err.contains(&format!("--freq {list}")),
            "names the argument: {err}"
        );
        assert!(err.contains(want), "--freq {list}: {err}");
        assert!(!out.exists(), "--freq {list}: nothing written");
    }
    // a list with --freq-linear
    let o = run(&[
        "sweep",
        "--vary",
        "contact.conformity=20,40",
        "--freq",
        "100,500",
        "--freq-linear",
        "--out",
        out.to_str().expect("utf8"),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        String::from_utf8_lossy(&o.stderr).contains("--freq-linear applies to a START:STOP:N grid")
    );
    assert!(!out.exists());
    // single runs take a list in the order given, but the bound of every grid holds
    let o = run(&["receptance", "--freq", "100,2e12", "--json"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr)
        .contains("2e12 Hz is not a finite frequency > 0 and ≤ 1e12 Hz"));
    let o = run(&["receptance", "--freq", "500,100", "--json"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

#[test]
fn help_says_where_a_list_applies() {
    let help = |cmd: &str| String::from_utf8_lossy(&run(&[cmd, "--help"]).stdout).to_string();
    for cmd in ["sweep", "receptance", "response", "wear-modes"] {
        assert!(
            help(cmd).contains("F1,F2,..."),
            "{cmd} --help names the list form"
        );
    }
    assert!(
        help("sweep").contains("strictly increasing"),
        "sweep --help states the rule for a list"
    );
    assert!(help("stability").contains("not chosen frequencies"));
    assert!(help("reproduce").contains("not a `--freq` list"));
}
