//! The manifest checked as a whole, merges of the wrong directories, and the size limits
//! of a sweep (issue 16 items 4, 12, 13 and "Also"). Each test edits a manifest as a user
//! might and checks that the edit is detected, that the message says what differs, and
//! that a re-run with `force` recovers without recomputing the chunks.

use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};

use crate::util::{opts, plan_2d, read, synthetic, TempDir};
use wheelrail_io::sweep::{
    self, merge, merge_dir, run, thread_count, Manifest, RunOptions, SweepError, SweepPlan, Vary,
    MAX_CASES, MAX_CASES_UNCONFIRMED, MAX_THREADS_PER_CORE,
};
use wheelrail_io::Deck;

/// A finished sweep of [`plan_2d`] in a fresh directory, and its merged CSV.
fn finished() -> (TempDir, SweepPlan, String) {
    let plan = plan_2d();
    let dir = TempDir::new("manifest");
    run(&plan, &Deck::new(), dir.path(), &opts(2), |c| {
        Ok(synthetic(&plan, c))
    })
    .expect("run");
    merge_dir(dir.path()).expect("merge");
    let csv = read(&dir.path().join(sweep::MERGED_CSV));
    (dir, plan, csv)
}

/// Edit the manifest of `dir` as JSON.
fn edit(dir: &Path, f: impl FnOnce(&mut serde_json::Value)) {
    let p = dir.join(sweep::MANIFEST_FILE);
    let mut v: serde_json::Value = serde_json::from_str(&read(&p)).expect("json");
    f(&mut v);
    std::fs::write(&p, serde_json::to_string_pretty(&v).expect("text")).expect("write");
}

/// The error of merging `dir`, which must be an edited manifest (exit 2).
fn edited(dir: &Path) -> String {
    let e = merge_dir(dir).unwrap_err();
    assert!(matches!(e, SweepError::ManifestEdited { .. }), "{e}");
    assert_eq!(e.exit_code(), 2);
    let msg = e.to_string();
    assert!(msg.contains("--force"), "says how to recover: {msg}");
    msg
}

/// A forced re-run recovers the directory without solving a case, and the merge gives
/// the same bytes as before the edit.
fn recovers(dir: &Path, plan: &SweepPlan, csv: &str) {
    let calls = AtomicUsize::new(0);
    let o = RunOptions {
        force: true,
        ..opts(2)
    };
    let s = run(plan, &Deck::new(), dir, &o, |c| {
        calls.fetch_add(1, Ordering::SeqCst);
        Ok(synthetic(plan, c))
    })
    .expect("forced re-run");
    assert_eq!(calls.load(Ordering::SeqCst), 0, "no chunk recomputed");
    assert_eq!(s.chunks_skipped, s.chunks);
    merge_dir(dir).expect("merge");
    assert_eq!(read(&dir.join(sweep::MERGED_CSV)), csv);
}

#[test]
fn manifest_records_its_checksum_and_reads_back() {
    let (dir, plan, _) = finished();
    let m = Manifest::read(dir.path()).expect("read").expect("present");
    assert!(m
        .checksum
        .as_deref()
        .is_some_and(|c| c.starts_with("fnv1a64:") && c.len() == 24));
    assert_eq!(m.plan, plan);
}

#[test]
fn edited_fingerprint_is_named_and_recoverable() {
    let (dir, plan, csv) = finished();
    edit(dir.path(), |v| {
        v["fingerprint"] = "fnv1a64:0123456789abcdef".into();
    });
    let msg = edited(dir.path());
    assert!(msg.contains("its fingerprint was edited"), "{msg}");
    assert!(msg.contains("0123456789abcdef"), "{msg}");
    assert!(
        !msg.contains("missing"),
        "not reported as missing chunks: {msg}"
    );
    // a run without force refuses too (it would otherwise recompute everything)
    let e = run(&plan, &Deck::new(), dir.path(), &opts(1), |c| {
        Ok(synthetic(&plan, c))
    })
    .unwrap_err();
    assert!(matches!(e, SweepError::ManifestEdited { .. }), "{e}");
    recovers(dir.path(), &plan, &csv);
}

#[test]
fn edited_chunk_size_is_named_and_recoverable() {
    let (dir, plan, csv) = finished();
    edit(dir.path(), |v| v["chunk_size"] = 5.into());
    let msg = edited(dir.path());
    assert!(
        msg.contains("`chunk_size` is 5, but its plan gives 3"),
        "{msg}"
    );
    recovers(dir.path(), &plan, &csv);
    // the plan's own chunk size edited too (consistently): the plan no longer matches
    // the fingerprint its chunks carry
    edit(dir.path(), |v| {
        v["chunk_size"] = 4.into();
        v["plan"]["chunk_size"] = 4.into();
        v["chunks"] = 3.into();
    });
    let msg = edited(dir.path());
    assert!(
        msg.contains("its plan or base deck was edited after 4 chunks were written"),
        "{msg}"
    );
    recovers(dir.path(), &plan, &csv);
}

#[test]
fn edited_cases_and_values_are_detected() {
    let (dir, plan, csv) = finished();
    edit(dir.path(), |v| v["cases"] = 13.into());
    let msg = edited(dir.path());
    assert!(
        msg.contains("`cases` is 13, but its plan gives 12"),
        "{msg}"
    );
    recovers(dir.path(), &plan, &csv);

    edit(dir.path(), |v| {
        v["plan"]["varies"][0]["values"][1] = "31.0".into();
    });
    let msg = edited(dir.path());
    assert!(msg.contains("its plan or base deck was edited"), "{msg}");
    recovers(dir.path(), &plan, &csv);

    edit(dir.path(), |v| {
        v["base_deck"]["contact"]["load_n"] = 1.0.into();
    });
    assert!(edited(dir.path()).contains("plan or base deck was edited"));
    recovers(dir.path(), &plan, &csv);
}

#[test]
fn edited_version_fails_the_checksum() {
    let (dir, plan, csv) = finished();
    edit(dir.path(), |v| v["version"] = "9.9.9".into());
    let msg = edited(dir.path());
    assert!(msg.contains("checksum"), "{msg}");
    recovers(dir.path(), &plan, &csv);
}

#[test]
fn manifest_without_checksum_is_still_read() {
    let (dir, _, _) = finished();
    edit(dir.path(), |v| {
        v.as_object_mut().map(|m| m.remove("checksum"));
    });
    merge_dir(dir.path()).expect("older manifests (no checksum) merge");
}

#[test]
fn merging_another_sweep_says_what_differs_and_suggests_no_force() {
    let (a, plan, _) = finished();
    let b = TempDir::new("other");
    let mut other = plan.clone();
    other.varies[0] = Vary::parse("contact.conformity=60,70").expect("vary");
    run(&other, &Deck::new(), b.path(), &opts(2), |c| {
        Ok(synthetic(&other, c))
    })
    .expect("other");
    let e = merge(&[a.path(), b.path()], &a.path().join("x.csv")).unwrap_err();
    assert!(matches!(e, SweepError::MergeMismatch { .. }), "{e}");
    assert_eq!(e.exit_code(), 2);
    let msg = e.to_string();
    assert!(!msg.contains("--force"), "merge has no --force: {msg}");
    assert!(
        msg.contains("values of `contact.conformity` (2: 60.0 … 70.0, not 4: 20.0 … 50.0)"),
        "{msg}"
    );
    assert!(
        msg.contains("a merge joins the shards of one sweep only"),
        "{msg}"
    );
}

#[test]
fn run_into_another_sweep_says_what_differs() {
    let (a, plan, _) = finished();
    let mut deck = Deck::new();
    deck.apply_set("contact.load_n=80000").expect("set");
    let e = run(&plan, &deck, a.path(), &opts(1), |c| {
        Ok(synthetic(&plan, c))
    })
    .unwrap_err();
    assert!(matches!(e, SweepError::Mismatch { .. }), "{e}");
    let msg = e.to_string();
    assert!(
        msg.contains("base deck `contact.load_n` (50000.0, not 80000.0)"),
        "{msg}"
    );
    assert!(msg.contains("use another directory or --force"), "{msg}");
}

#[test]
fn merge_of_no_sweep_directory_is_bad_input() {
    let missing = std::env::temp_dir().join("wheelrail-no-such-sweep-dir-h2");
    let e = merge_dir(&missing).unwrap_err();
    assert!(matches!(e, SweepError::NotASweep { .. }), "{e}");
    assert_eq!(e.exit_code(), 2);
    assert!(e.to_string().contains("no such directory"), "{e}");
    let empty = TempDir::new("empty");
    let e = merge_dir(empty.path()).unwrap_err();
    assert_eq!(e.exit_code(), 2);
    assert!(e.to_string().contains("it has no sweep.json"), "{e}");
    let file = empty.path().join("f");
    std::fs::write(&file, "x").expect("write");
    let e = merge_dir(&file).unwrap_err();
    assert!(e.to_string().contains("it is not a directory"), "{e}");
}

#[test]
fn merge_summary_reads_as_a_sentence() {
    let (dir, _, _) = finished();
    let s = merge_dir(dir.path()).expect("merge");
    let text = s.to_string();
    assert_eq!(
        text,
        format!(
            "merged 12 cases (4 chunks, 120 rows) from {} into {}",
            dir.path().display(),
            dir.path().join("sweep.csv").display()
        )
    );
}

#[test]
fn threads_are_capped_per_core() {
    let cores = std::thread::available_parallelism()
        .map(|n| n.get())
        .unwrap_or(1);
    let cap = cores * MAX_THREADS_PER_CORE;
    let t = thread_count(Some(100_000)).expect("capped");
    assert_eq!(t.threads, cap);
    let msg = t.capped.expect("a message");
    assert!(
        msg.contains("--threads 100000") && msg.contains(&format!("using {cap}")),
        "{msg}"
    );
    assert_eq!(thread_count(Some(cap)).expect("ok").capped, None);
    assert_eq!(thread_count(None).expect("ok").threads, cores);
    assert_eq!(thread_count(Some(0)).unwrap_err().exit_code(), 2);
}

#[test]
fn huge_sweeps_state_their_size_and_need_confirmation() {
    let axis = crate::util::axis();
    let big = SweepPlan::new(
        "synthetic",
        vec![],
        vec![
            Vary::parse("contact.conformity=2:100:10000").expect("vary"),
            Vary::parse("contact.friction=0.1:0.5:10000").expect("vary"),
            Vary::parse("contact.load_n=1e4:1e5:10000").expect("vary"),
        ],
        axis,
        16,
    )
    .expect("plan");
    let e = big.check_size(false).unwrap_err();
    assert_eq!(e.exit_code(), 2);
    let msg = e.to_string();
    assert!(msg.contains("1000000000000 cases × 5 frequencies"), "{msg}");
    assert!(
        msg.contains(&format!("more than {MAX_CASES} cases")),
        "{msg}"
    );
    assert!(
        big.check_size(true).is_err(),
        "past the hard limit even with --yes"
    );
    let mid = SweepPlan::new(
        "synthetic",
        vec![],
        vec![
            Vary::parse("contact.conformity=2:100:2000").expect("vary"),
            Vary::parse("contact.friction=0.1:0.5:1000").expect("vary"),
        ],
        crate::util::axis(),
        16,
    )
    .expect("plan");
    let e = mid.check_size(false).unwrap_err();
    assert!(e.to_string().contains("2000000 cases"), "{e}");
    assert!(e.to_string().contains("--yes"), "{e}");
    assert!(mid.n_cases() > MAX_CASES_UNCONFIRMED);
    mid.check_size(true).expect("confirmed");
    plan_2d().check_size(false).expect("small");
}
