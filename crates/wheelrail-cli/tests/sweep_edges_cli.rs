//! The rough edges of `wheelrail sweep`, through the real binary (issue 16 items 4, 12, 13
//! and "Also"). Before the fixes: `sweep merge` printed a raw struct; merging another
//! sweep's shard suggested `--force`, which merge does not have; an edited fingerprint
//! read "N of N chunks missing"; `sweep merge /nonexistent` and an empty directory exited
//! 1; `--threads 100000` started 100000 threads; a sweep of 10¹² cases was accepted
//! without a word.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::{Duration, Instant};

const BIN: &str = env!("CARGO_BIN_EXE_wheelrail");

struct TempDir(PathBuf);

impl TempDir {
    fn new(name: &str) -> TempDir {
        let p = std::env::temp_dir().join(format!(
            "wheelrail-sweep-edges-{}-{name}",
            std::process::id()
        ));
        let _ = std::fs::remove_dir_all(&p);
        std::fs::create_dir_all(&p).expect("temp dir");
        TempDir(p)
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

fn run(args: &[&str]) -> Output {
    Command::new(BIN)
        .args(args)
        .output()
        .expect("run wheelrail")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn s(p: &Path) -> &str {
    p.to_str().expect("utf-8 path")
}

/// A small sweep (4 cases, 1 chunk) of `model` into `dir`.
fn small_sweep(dir: &Path, model: &str, grid: &str, extra: &[&str]) -> Output {
    let mut args = vec![
        "sweep",
        "--vary",
        grid,
        "--model",
        model,
        "--freq",
        "20:2500:5",
        "--quantity",
        "w_w",
        "--quiet",
        "--out",
        s(dir),
    ];
    args.extend_from_slice(extra);
    run(&args)
}

#[test]
fn merge_prints_a_sentence_and_refuses_what_is_not_a_sweep() {
    let t = TempDir::new("merge");
    let a = t.0.join("a");
    let o = small_sweep(&a, "high-spin", "contact.conformity=20:80:4", &[]);
    assert!(o.status.success(), "{}", stderr(&o));
    let o = run(&["sweep", "merge", s(&a)]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(
        stderr(&o).trim_end(),
        format!(
            "merged 4 cases (1 chunk, 20 rows) from {} into {}",
            a.display(),
            a.join("sweep.csv").display()
        )
    );
    // not a sweep directory: bad input, exit 2
    let empty = t.0.join("empty");
    std::fs::create_dir_all(&empty).expect("dir");
    for (dir, why) in [
        (t.0.join("nonexistent"), "no such directory"),
        (empty, "it has no sweep.json"),
    ] {
        let o = run(&["sweep", "merge", s(&dir)]);
        assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
        assert!(
            stderr(&o).starts_with(&format!(
                "error: {}: not a sweep directory: {why}",
                dir.display()
            )),
            "{}",
            stderr(&o)
        );
    }
    // another sweep's shard: what differs, and no --force (merge has none)
    let b = t.0.join("b");
    let o = small_sweep(&b, "low-spin", "contact.conformity=20:80:4", &[]);
    assert!(o.status.success(), "{}", stderr(&o));
    let o = run(&["sweep", "merge", s(&a), "--with", s(&b)]);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(
        e.contains("it differs in model (`low-spin`, not `high-spin`)"),
        "{e}"
    );
    assert!(!e.contains("--force"), "{e}");
}

#[test]
fn edited_fingerprint_is_named_and_force_recovers_without_recomputing() {
    let t = TempDir::new("edited");
    let a = t.0.join("a");
    let o = small_sweep(&a, "high-spin", "contact.conformity=20:80:4", &[]);
    assert!(o.status.success(), "{}", stderr(&o));
    let before = std::fs::read(a.join("sweep.csv")).expect("merged");
    let mpath = a.join("sweep.json");
    let text = std::fs::read_to_string(&mpath).expect("manifest");
    let mut v: serde_json::Value = serde_json::from_str(&text).expect("json");
    v["fingerprint"] = "fnv1a64:00000000deadbeef".into();
    std::fs::write(&mpath, serde_json::to_string_pretty(&v).expect("json")).expect("write");
    let o = run(&["sweep", "merge", s(&a)]);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(
        e.contains("the manifest was edited or damaged: its fingerprint was edited"),
        "{e}"
    );
    assert!(!e.contains("missing"), "{e}");
    let o = small_sweep(&a, "high-spin", "contact.conformity=20:80:4", &["--force"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let summary: serde_json::Value =
        serde_json::from_str(stderr(&o).lines().last().expect("summary line"))
            .expect("summary JSON");
    assert_eq!(summary["cases_solved"], 0, "the chunks were kept");
    assert_eq!(std::fs::read(a.join("sweep.csv")).expect("merged"), before);
}

#[test]
fn threads_are_capped_with_a_warning() {
    let t = TempDir::new("threads");
    let t0 = Instant::now();
    let o = small_sweep(
        &t.0.join("a"),
        "high-spin",
        "contact.conformity=20,30",
        &["--threads", "100000"],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(
        e.lines()
            .any(|l| l.starts_with("warning: --threads 100000 is more than 8 per core: using ")),
        "{e}"
    );
    assert!(t0.elapsed() < Duration::from_secs(30), "{:?}", t0.elapsed());
}

#[test]
fn huge_sweeps_state_their_size_and_are_refused_without_yes() {
    let t = TempDir::new("huge");
    let o = run(&[
        "sweep",
        "--vary",
        "contact.conformity=20:80:4",
        "--freq",
        "20:2500:5",
        "--out",
        s(&t.0.join("small")),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stderr(&o)
            .starts_with("sweep: 4 cases × 5 frequencies = 20 solves, in 1 chunk of 16 cases\n"),
        "the size is stated first: {}",
        stderr(&o)
    );
    let out = t.0.join("a");
    let o = run(&[
        "sweep",
        "--vary",
        "contact.conformity=2:100:10000",
        "--vary",
        "contact.friction=0.1:0.5:10000",
        "--vary",
        "contact.load_n=1e4:1e5:10000",
        "--out",
        s(&out),
    ]);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(
        e.starts_with("error: the sweep has 1000000000000 cases × 500 frequencies"),
        "{e}"
    );
    let o = run(&[
        "sweep",
        "--vary",
        "contact.conformity=2:100:2000",
        "--vary",
        "contact.friction=0.1:0.5:1000",
        "--out",
        s(&out),
    ]);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(
        e.contains("2000000 cases") && e.contains("only with --yes"),
        "{e}"
    );
    assert!(!out.exists(), "nothing written");
}
