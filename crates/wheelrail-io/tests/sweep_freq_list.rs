//! The sweep's frequency axis as an explicit list (issue 11 §3, `--freq 100,500,1650`):
//! written into the manifest and fingerprinted, read back exactly, resumed; and a grid
//! axis written as it was before lists existed, so that the manifests of existing grid
//! sweeps still load and resume with unchanged fingerprints.

use std::sync::atomic::{AtomicUsize, Ordering};

use crate::util::{opts, plan_2d, read, synthetic, TempDir};
use wheelrail_io::sweep::{
    self, fingerprint_of, merge_dir, run, FrequencyAxis, Manifest, SweepError, SweepPlan, Vary,
};
use wheelrail_io::Deck;

fn list_plan(list_hz: Vec<f64>) -> SweepPlan {
    SweepPlan::new(
        "synthetic",
        vec!["contact.friction=0.3".into()],
        vec![
            Vary::parse("contact.conformity=20:50:4").expect("conformity"),
            Vary::parse("support.pad=soft,hard,soft").expect("pad"),
        ],
        FrequencyAxis::list(list_hz).expect("list axis"),
        3,
    )
    .expect("plan")
}

/// The plan of [`plan_2d`] as JSON in the form written before frequency lists existed,
/// built by hand (not by this crate's serialiser): the axis is the struct
/// `{start_hz, stop_hz, points, spacing}`.
fn old_plan_json() -> serde_json::Value {
    // the varied keys are serialised by code this change did not touch; the axis is
    // written out literally
    let varies: Vec<serde_json::Value> = plan_2d()
        .varies
        .iter()
        .map(|w| serde_json::to_value(w).expect("vary"))
        .collect();
    serde_json::json!({
        "model": "synthetic",
        "base_sets": ["contact.friction=0.3"],
        "varies": varies,
        "frequency": {"start_hz": 10.0, "stop_hz": 1000.0, "points": 5, "spacing": "log"},
        "chunk_size": 3,
    })
}

#[test]
fn grid_axis_is_written_and_fingerprinted_as_before_lists() {
    // the fingerprint of a grid plan is that of its old JSON form, so every grid sweep
    // written before lists existed keeps its fingerprint (and resumes)
    let plan = plan_2d();
    let base = Deck::new();
    let json = serde_json::to_value(&plan).expect("plan json");
    assert_eq!(
        json["frequency"],
        serde_json::json!({"start_hz": 10.0, "stop_hz": 1000.0, "points": 5, "spacing": "log"})
    );
    assert_eq!(
        plan.fingerprint(&base).expect("fp"),
        fingerprint_of(&old_plan_json(), &base.to_json())
    );
    // and the old JSON reads back as the same plan
    let back: SweepPlan = serde_json::from_value(old_plan_json()).expect("old plan reads");
    assert_eq!(back, plan);
}

#[test]
fn old_grid_manifest_without_list_support_resumes() {
    // A grid sweep's manifest in the old form (its `frequency` the four-field object, its
    // fingerprint computed from the hand-built old plan JSON, no checksum as in the
    // oldest manifests): the run resumes it without solving a case, and the merged
    // bytes are those of a fresh run.
    let plan = plan_2d();
    let base = Deck::new();
    let fresh = TempDir::new("list-fresh");
    run(&plan, &base, fresh.path(), &opts(2), |c| {
        Ok(synthetic(&plan, c))
    })
    .expect("run");
    merge_dir(fresh.path()).expect("merge");
    let csv = read(&fresh.path().join(sweep::MERGED_CSV));

    let dir = TempDir::new("list-old");
    std::fs::create_dir_all(dir.path().join(sweep::CHUNKS_DIR)).expect("mkdir");
    for c in 0..plan.n_chunks() {
        let name = format!("chunk-{c:06}.csv");
        std::fs::copy(
            fresh.path().join(sweep::CHUNKS_DIR).join(&name),
            dir.path().join(sweep::CHUNKS_DIR).join(&name),
        )
        .expect("copy chunk");
    }
    let old_fp = fingerprint_of(&old_plan_json(), &base.to_json());
    let manifest = serde_json::json!({
        "format": sweep::FORMAT,
        "program": "wheelrail",
        "version": "0.1.0",
        "fingerprint": old_fp,
        "model": "synthetic",
        "varied_keys": ["contact.conformity", "support.pad"],
        "cases": 12,
        "chunks": 4,
        "chunk_size": 3,
        "frequencies": 5,
        "columns": plan.columns(),
        "plan": old_plan_json(),
        "base_deck": base.to_json(),
    });
    std::fs::write(
        dir.path().join(sweep::MANIFEST_FILE),
        serde_json::to_string_pretty(&manifest).expect("text"),
    )
    .expect("write manifest");
    let m = Manifest::read(dir.path()).expect("reads").expect("present");
    assert_eq!(m.fingerprint, old_fp);
    assert_eq!(m.plan, plan);
    let calls = AtomicUsize::new(0);
    let s = run(&plan, &base, dir.path(), &opts(2), |c| {
        calls.fetch_add(1, Ordering::SeqCst);
        Ok(synthetic(&plan, c))
    })
    .expect("resume");
    assert_eq!(calls.load(Ordering::SeqCst), 0, "no case solved again");
    assert_eq!(s.chunks_skipped, 4);
    merge_dir(dir.path()).expect("merge");
    assert_eq!(read(&dir.path().join(sweep::MERGED_CSV)), csv);
}

#[test]
fn list_axis_round_trips_and_is_fingerprinted() {
    // values that are not short decimals: the manifest keeps them exactly (shortest
    // round-trip decimals, read back bit for bit)
    let list = vec![0.1 + 0.2, 500.0, 1650.0, 1234.5678e3 / 7.0];
    let mut sorted = list.clone();
    sorted.sort_by(f64::total_cmp);
    let plan = list_plan(sorted.clone());
    let json = serde_json::to_value(&plan).expect("json");
    assert_eq!(
        json["frequency"],
        serde_json::json!({ "list_hz": sorted.clone() })
    );
    let back = SweepPlan::from_json(&plan.to_json()).expect("reads back");
    assert_eq!(back, plan);
    let got = back.frequencies_hz();
    assert_eq!(got.len(), 4);
    for (a, b) in got.iter().zip(&sorted) {
        assert_eq!(a.to_bits(), b.to_bits());
    }
    // a list is another sweep than the grid of the same frequencies, and than another list
    let base = Deck::new();
    let fp = plan.fingerprint(&base).expect("fp");
    let mut other = sorted.clone();
    other[1] = 501.0;
    assert_ne!(fp, list_plan(other).fingerprint(&base).expect("fp"));
    assert_eq!(
        plan.describe_size(),
        "12 cases × 4 frequencies = 48 solves, in 4 chunks of 3 cases"
    );
}

#[test]
fn killed_list_sweep_resumes_to_identical_bytes() {
    let plan = list_plan(vec![100.0, 500.0, 1650.0]);
    let base = Deck::new();
    let full = TempDir::new("list-full");
    run(&plan, &base, full.path(), &opts(2), |c| {
        Ok(synthetic(&plan, c))
    })
    .expect("run");
    merge_dir(full.path()).expect("merge");
    let csv = read(&full.path().join(sweep::MERGED_CSV));
    assert!(csv.contains(",1.65e3,"), "list frequencies in the rows");

    // "killed": chunks 1 and 3 never finished (one missing, one truncated mid-row)
    let dir = TempDir::new("list-killed");
    run(&plan, &base, dir.path(), &opts(2), |c| {
        Ok(synthetic(&plan, c))
    })
    .expect("run");
    let chunks = dir.path().join(sweep::CHUNKS_DIR);
    std::fs::remove_file(chunks.join("chunk-000001.csv")).expect("rm");
    let c3 = chunks.join("chunk-000003.csv");
    let text = read(&c3);
    std::fs::write(&c3, &text[..text.len() / 2]).expect("truncate");
    let manifest_before = read(&dir.path().join(sweep::MANIFEST_FILE));
    assert!(manifest_before.contains("\"list_hz\""), "{manifest_before}");

    let solved = AtomicUsize::new(0);
    let s = run(&plan, &base, dir.path(), &opts(2), |c| {
        solved.fetch_add(1, Ordering::SeqCst);
        Ok(synthetic(&plan, c))
    })
    .expect("resume");
    assert_eq!(s.chunks_skipped, 2);
    assert_eq!(solved.load(Ordering::SeqCst), 6, "chunks 1 and 3 only");
    merge_dir(dir.path()).expect("merge");
    assert_eq!(read(&dir.path().join(sweep::MERGED_CSV)), csv);
    assert_eq!(
        read(&dir.path().join(sweep::MANIFEST_FILE)),
        manifest_before
    );
}

#[test]
fn bad_lists_are_refused_with_the_value() {
    let bad = |list: Vec<f64>| match FrequencyAxis::list(list) {
        Err(e @ SweepError::Invalid(_)) => {
            assert_eq!(e.exit_code(), 2);
            e.to_string()
        }
        other => panic!("expected an invalid axis, got {other:?}"),
    };
    assert!(bad(vec![]).contains("empty"));
    let m = bad(vec![100.0, 0.0]);
    assert!(m.contains("frequency 2 = 0") && m.contains("> 0 Hz"), "{m}");
    let m = bad(vec![100.0, 2e12]);
    assert!(
        m.contains("frequency 2 = 2e12") && m.contains("≤ 1e12 Hz"),
        "{m}"
    );
    let m = bad(vec![f64::NAN]);
    assert!(m.contains("frequency 1 =") && m.contains("finite"), "{m}");
    let m = bad(vec![500.0, 100.0]);
    assert!(
        m.contains("frequency 2 = 100 Hz is not above frequency 1 = 500 Hz")
            && m.contains("strictly increasing"),
        "{m}"
    );
    let m = bad(vec![100.0, 500.0, 500.0]);
    assert!(
        m.contains("frequency 3 = 500 Hz is not above frequency 2 = 500 Hz"),
        "{m}"
    );
    // a manifest whose axis is neither form, or both, says so
    let mut j = serde_json::to_value(list_plan(vec![100.0])).expect("json");
    j["frequency"]["points"] = 3.into();
    let e = SweepPlan::from_json(&j.to_string())
        .unwrap_err()
        .to_string();
    assert!(e.contains("both `list_hz` and grid fields"), "{e}");
    j["frequency"] = serde_json::json!({"start_hz": 10.0, "points": 3});
    let e = SweepPlan::from_json(&j.to_string())
        .unwrap_err()
        .to_string();
    assert!(e.contains("lacks stop_hz, spacing"), "{e}");
    // and a list read from JSON is checked like one given on the command line
    j["frequency"] = serde_json::json!({"list_hz": [200.0, 100.0]});
    let e = SweepPlan::from_json(&j.to_string())
        .unwrap_err()
        .to_string();
    assert!(e.contains("strictly increasing"), "{e}");
}
