//! The sweep engine: grid parsing, case order, determinism, interruption and resume,
//! crash recovery, shards, merge and fingerprints. The solver is synthetic:
//! quantity `y` = conformity · frequency (+ i · frequency), quantity `z` = 1 + i.

use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};

use wheelrail_io::sweep::{
    self, chunk_path, chunk_status, merge, merge_dir, run, ChunkStatus, FrequencyAxis, Grid,
    Manifest, Row, RunOptions, Shard, SweepError, SweepPlan, Vary,
};
use wheelrail_io::Deck;

use crate::util::{axis, opts, plan_2d, read, synthetic, TempDir};

/// Run the whole plan uninterrupted in a fresh dir and return the merged CSV.
fn reference_csv(plan: &SweepPlan, threads: usize) -> String {
    let dir = TempDir::new("reference");
    run(plan, &Deck::new(), dir.path(), &opts(threads), |c| {
        Ok(synthetic(plan, c))
    })
    .expect("run");
    merge_dir(dir.path()).expect("merge");
    read(&dir.path().join(sweep::MERGED_CSV))
}

// ---------------------------------------------------------------------------------------
// Grid parsing

#[test]
fn linear_grid() {
    let v = Vary::parse("contact.conformity=20:100:81").expect("parse");
    assert_eq!(v.key, "contact.conformity");
    assert_eq!(v.len(), 81);
    assert_eq!(v.values[0], "20.0");
    assert_eq!(v.values[1], "21.0");
    assert_eq!(v.values[80], "100.0");
    assert_eq!(
        v.grid,
        Grid::Linear {
            start: 20.0,
            stop: 100.0,
            points: 81
        }
    );
    let w = Vary::parse("contact.friction=lin:0.1:0.5:5").expect("lin: prefix");
    assert_eq!(w.values, ["0.1", "0.2", "0.3", "0.4", "0.5"]);
    let one = Vary::parse("contact.friction=0.3:0.5:1").expect("N = 1");
    assert_eq!(one.values, ["0.3"]);
    let neg = Vary::parse("contact.creepage_lateral=-0.001:0.001:3").expect("negative");
    assert_eq!(neg.values, ["-0.001", "0.0", "0.001"]);
}

#[test]
fn log_grid() {
    let v = Vary::parse("contact.load_n=log:1e3:1e5:3").expect("parse");
    assert_eq!(v.values, ["1000.0", "10000.0", "100000.0"]);
    assert!(matches!(v.grid, Grid::Log { points: 3, .. }));
    let e = Vary::parse("contact.creepage_lateral=log:-0.01:0.01:3").unwrap_err();
    assert!(e.message.contains("log spacing needs START > 0"), "{e}");
}

#[test]
fn list_grid() {
    let v = Vary::parse("contact.conformity=20,51, 100").expect("numbers");
    assert_eq!(v.values, ["20.0", "51.0", "100.0"]);
    assert_eq!(v.grid, Grid::List);
    let p = Vary::parse("support.pad=soft,hard").expect("names");
    assert_eq!(p.values, ["soft", "hard"]);
    let q = Vary::parse("support.pad=\"hard\"").expect("quoted name");
    assert_eq!(q.values, ["hard"]);
    let single = Vary::parse("contact.friction=0.25").expect("one value");
    assert_eq!(single.values, ["0.25"]);
    let built = Vary::list("support.pad", &["hard"]).expect("list constructor");
    assert_eq!(built.values, ["hard"]);
    let lin = Vary::linear("contact.friction", 0.2, 0.4, 3).expect("linear constructor");
    assert_eq!(lin.values, ["0.2", "0.3", "0.4"]);
    let log = Vary::log("contact.load_n", 1e4, 1e6, 5).expect("log constructor");
    assert_eq!(log.values[2], "100000.0");
}

#[test]
fn grid_errors_name_the_key_and_value() {
    let unknown = Vary::parse("contact.conformty=20:100:3").unwrap_err();
    assert!(unknown.message.contains("contact.conformty"), "{unknown}");
    assert_eq!(
        unknown.help.as_deref(),
        Some("did you mean `contact.conformity`?")
    );

    let zero = Vary::parse("contact.conformity=20:100:0").unwrap_err();
    assert!(zero.message.contains("N must be at least 1"), "{zero}");
    let frac = Vary::parse("contact.conformity=20:100:2.5").unwrap_err();
    assert!(
        frac.message.contains("`2.5` is not a whole number"),
        "{frac}"
    );
    let inf = Vary::parse("contact.conformity=20:inf:3").unwrap_err();
    assert!(inf.message.contains("STOP `inf` is not finite"), "{inf}");
    let nan = Vary::parse("contact.conformity=nan:20:3").unwrap_err();
    assert!(nan.message.contains("START `nan` is not finite"), "{nan}");
    let junk = Vary::parse("contact.conformity=a:20:3").unwrap_err();
    assert!(junk.message.contains("START `a` is not a number"), "{junk}");
    let parts = Vary::parse("contact.conformity=20:30").unwrap_err();
    assert!(parts.message.contains("START:STOP:N"), "{parts}");

    // Out of range (conformity must be > 1): refused at parse time, naming key and value.
    let range = Vary::parse("contact.conformity=0.5:50:3").unwrap_err();
    assert!(range.message.contains("contact.conformity"), "{range}");
    assert!(range.message.contains("0.5"), "{range}");
    assert!(range.message.contains("out of range"), "{range}");
    let list = Vary::parse("contact.friction=0.3,5").unwrap_err();
    assert!(list.message.contains("value `5` refused"), "{list}");

    let choice = Vary::parse("support.pad=soft,medium").unwrap_err();
    assert!(
        choice.message.contains("\"medium\" is not allowed"),
        "{choice}"
    );
    let choice_grid = Vary::parse("support.pad=1:2:3").unwrap_err();
    assert!(
        choice_grid.message.contains("is a choice key"),
        "{choice_grid}"
    );
    let empty = Vary::parse("contact.friction=0.3,,0.4").unwrap_err();
    assert!(empty.message.contains("empty value"), "{empty}");
    let no_eq = Vary::parse("contact.friction").unwrap_err();
    assert!(no_eq.message.contains("expected KEY=VALUES"), "{no_eq}");
    let freq = Vary::parse("frequency.points=10,20").unwrap_err();
    assert!(freq.message.contains("cannot be varied"), "{freq}");
}

#[test]
fn plan_errors() {
    let conf = || Vary::parse("contact.conformity=20,30").expect("vary");
    let twice = SweepPlan::new("m", vec![], vec![conf(), conf()], axis(), 2).unwrap_err();
    assert!(twice.to_string().contains("varied twice"), "{twice}");
    let chunk = SweepPlan::new("m", vec![], vec![conf()], axis(), 0).unwrap_err();
    assert!(chunk.to_string().contains("chunk size"), "{chunk}");
    let bad_set =
        SweepPlan::new("m", vec!["contact.load_n=-1".into()], vec![], axis(), 2).unwrap_err();
    assert!(bad_set.to_string().contains("contact.load_n"), "{bad_set}");
    let mut ax = axis();
    if let FrequencyAxis::Grid { stop_hz, .. } = &mut ax {
        *stop_hz = 5.0;
    }
    let freq = SweepPlan::new("m", vec![], vec![], ax, 2).unwrap_err();
    assert!(freq.to_string().contains("greater than start"), "{freq}");
}

// ---------------------------------------------------------------------------------------
// Cases

#[test]
fn two_d_cases_are_row_major() {
    let plan = plan_2d();
    assert_eq!(plan.n_cases(), 12);
    assert_eq!(plan.n_chunks(), 4);
    let cases = plan.cases();
    assert_eq!(cases.len(), 12);
    let pairs: Vec<(String, String)> = cases
        .iter()
        .map(|c| (c.values[0].1.clone(), c.values[1].1.clone()))
        .collect();
    let expect: Vec<(String, String)> = ["20.0", "30.0", "40.0", "50.0"]
        .iter()
        .flat_map(|k| {
            ["soft", "hard", "soft"]
                .iter()
                .map(move |p| (k.to_string(), p.to_string()))
        })
        .collect();
    assert_eq!(pairs, expect);
    for (i, c) in cases.iter().enumerate() {
        assert_eq!(c.index, i);
        assert_eq!(plan.case(i).as_ref(), Some(c));
        assert_eq!(c.values[0].0, "contact.conformity");
        assert_eq!(c.values[1].0, "support.pad");
    }
    assert_eq!(plan.case(12), None);
    assert_eq!(plan.chunk_cases(0), 0..3);
    assert_eq!(plan.chunk_cases(3), 9..12);
    assert_eq!(plan.chunk_of(7), 2);
    assert_eq!(
        cases[4].describe(),
        "contact.conformity=30.0, support.pad=hard"
    );
}

#[test]
fn uneven_last_chunk_and_no_varied_key() {
    let mut plan = plan_2d();
    plan.chunk_size = 5;
    assert_eq!(plan.n_chunks(), 3);
    assert_eq!(plan.chunk_cases(2), 10..12);
    let single = SweepPlan::new("m", vec![], vec![], axis(), 4).expect("plan");
    assert_eq!(single.n_cases(), 1);
    assert_eq!(single.cases()[0].values, vec![]);
    assert_eq!(single.cases()[0].describe(), "no varied keys");
}

#[test]
fn case_deck_applies_base_sets_then_values() {
    let plan = plan_2d();
    let mut base = Deck::new();
    base.apply_preset("paper-1997").expect("preset");
    let (deck, model) = plan.case_deck(&base, 4).expect("case 4");
    assert!((model.operating.conformity - 30.0).abs() < 1e-12);
    assert!((model.operating.friction - 0.3).abs() < 1e-12);
    assert_eq!(model.support.pad, wheelrail::params::PadKind::Hard);
    assert!((model.operating.hertz_compliance_factor - 2.0).abs() < 1e-12);
    assert_eq!(
        deck.value("support.pad"),
        Some(wheelrail_io::spec::Value::Str("hard".into()))
    );
    let e = plan.case_deck(&base, 99).unwrap_err();
    assert!(e.message.contains("case 99 does not exist"), "{e}");
    assert_eq!(
        plan.case_sets(4),
        Some(vec![
            "contact.friction=0.3".to_string(),
            "contact.conformity=30.0".to_string(),
            "support.pad=\"hard\"".to_string(),
        ])
    );
}

#[test]
fn plan_json_round_trip_and_self_contained_plans() {
    let plan = plan_2d();
    let back = SweepPlan::from_json(&plan.to_json()).expect("reload");
    assert_eq!(back, plan);
    let base = Deck::new();
    assert_eq!(
        back.fingerprint(&base).expect("fp"),
        plan.fingerprint(&base).expect("fp")
    );
    assert!(SweepPlan::from_json("{\"model\": 3}").is_err());

    // A plan carrying the whole resolved deck reproduces the case decks on Deck::new().
    let mut file_deck = Deck::new();
    file_deck
        .apply_set("contact.load_n=80000")
        .expect("set load");
    let mut contained = plan.clone();
    let mut sets = sweep::resolved_sets(&file_deck);
    sets.extend(plan.base_sets.clone());
    contained.base_sets = sets;
    let contained = SweepPlan::from_json(&contained.to_json()).expect("reload");
    for i in 0..plan.n_cases() {
        let (_, a) = plan.case_deck(&file_deck, i).expect("a");
        let (_, b) = contained.case_deck(&Deck::new(), i).expect("b");
        assert_eq!(a, b, "case {i}");
    }
}

#[test]
fn fingerprint_depends_on_plan_and_base_deck() {
    let plan = plan_2d();
    let base = Deck::new();
    let fp = plan.fingerprint(&base).expect("fp");
    assert!(fp.starts_with("fnv1a64:") && fp.len() == 8 + 16, "{fp}");
    let mut other = plan.clone();
    other.varies[0] = Vary::parse("contact.conformity=20:50:5").expect("vary");
    assert_ne!(other.fingerprint(&base).expect("fp"), fp);
    let mut deck2 = Deck::new();
    deck2.apply_set("contact.load_n=80000").expect("set");
    assert_ne!(plan.fingerprint(&deck2).expect("fp"), fp);
    assert_eq!(plan.fingerprint(&Deck::new()).expect("fp"), fp);
}

// ---------------------------------------------------------------------------------------
// Shards

#[test]
fn shard_parsing() {
    let s: Shard = "1/3".parse().expect("1/3");
    assert_eq!(s, Shard { index: 1, count: 3 });
    assert_eq!(s.to_string(), "1/3");
    assert!(s.contains(4) && !s.contains(3));
    for (bad, why) in [
        ("3/3", "K must be from 0 to 2"),
        ("0/0", "at least 1"),
        ("a/2", "K is not a whole number"),
        ("1/x", "N is not a whole number"),
        ("2", "no `/`"),
        ("-1/2", "K is not a whole number"),
    ] {
        let e = bad.parse::<Shard>().unwrap_err().to_string();
        assert!(e.contains(why), "{bad}: {e}");
        assert!(e.contains(bad), "{bad}: {e}");
    }
    let plan = plan_2d();
    assert_eq!(plan.chunks_for(Some(Shard { index: 1, count: 2 })), [1, 3]);
    assert_eq!(plan.chunks_for(None), [0, 1, 2, 3]);
}

// ---------------------------------------------------------------------------------------
// Running, output format, determinism

#[test]
fn output_format() {
    let plan = plan_2d();
    let dir = TempDir::new("format");
    let s = run(&plan, &Deck::new(), dir.path(), &opts(2), |c| {
        Ok(synthetic(&plan, c))
    })
    .expect("run");
    assert_eq!(s.cases, 12);
    assert_eq!(s.chunks_written, 4);
    assert_eq!(s.cases_solved, 12);
    let m = merge_dir(dir.path()).expect("merge");
    assert_eq!(m.rows, 12 * 5 * 2);
    assert_eq!(m.chunks, 4);
    let csv = read(&dir.path().join("sweep.csv"));
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(
        lines[0],
        "case,contact.conformity,support.pad,frequency_hz,quantity,re,im,magnitude,phase_deg"
    );
    assert_eq!(lines.len(), 1 + 120);
    // Case 0, first frequency (10 Hz): y = 20·10 + i·10.
    let f: Vec<&str> = lines[1].split(',').collect();
    assert_eq!(&f[..3], ["0", "20.0", "soft"]);
    assert_eq!(f[4], "y");
    let num = |s: &str| s.parse::<f64>().expect("number");
    assert!((num(f[3]) - 10.0).abs() < 1e-12);
    let f0 = plan.frequencies_hz()[0];
    assert_eq!(f[3], format!("{f0:e}"), "full precision");
    assert!((num(f[5]) - 200.0).abs() < 1e-11);
    assert!((num(f[6]) - 10.0).abs() < 1e-12);
    assert!((num(f[7]) - 200f64.hypot(10.0)).abs() < 1e-9);
    assert!((num(f[8]) - 10f64.atan2(200.0).to_degrees()).abs() < 1e-9);
    let z: Vec<&str> = lines[2].split(',').collect();
    assert_eq!(z[4], "z");
    assert!((num(z[8]) - 45.0).abs() < 1e-12);
    // Last line: case 11.
    assert!(lines[120].starts_with("11,50.0,soft,"), "{}", lines[120]);
    assert!(lines[120].contains(",z,1e0,1e0,"), "{}", lines[120]);
    assert!(
        !csv.contains('#'),
        "the merged file has no completion lines"
    );

    // The manifest.
    let man = Manifest::read(dir.path()).expect("read").expect("present");
    assert_eq!(man.format, sweep::FORMAT);
    assert_eq!(man.version, env!("CARGO_PKG_VERSION"));
    assert_eq!(man.cases, 12);
    assert_eq!(man.chunks, 4);
    assert_eq!(man.chunk_size, 3);
    assert_eq!(man.frequencies, 5);
    assert_eq!(man.varied_keys, ["contact.conformity", "support.pad"]);
    assert_eq!(man.plan, plan);
    assert_eq!(man.fingerprint, plan.fingerprint(&Deck::new()).expect("fp"));
    assert_eq!(man.base_deck, Deck::new().to_json());
    // Chunk files end with the completion line.
    let chunk = read(&chunk_path(dir.path(), 2));
    let last = chunk.lines().last().unwrap_or("");
    assert!(
        last.starts_with("#wheelrail-sweep-chunk chunk=2 cases=6..9 rows=30 fnv1a64="),
        "{last}"
    );
    assert!(
        last.ends_with(&format!("sweep={}", man.fingerprint)),
        "{last}"
    );
}

#[test]
fn threads_one_and_two_give_identical_bytes() {
    let plan = plan_2d();
    let one = reference_csv(&plan, 1);
    // Perturb the timing: later cases finish first.
    let dir = TempDir::new("det");
    run(&plan, &Deck::new(), dir.path(), &opts(2), |c| {
        std::thread::sleep(std::time::Duration::from_millis(
            ((12 - c.index) % 4) as u64,
        ));
        Ok(synthetic(&plan, c))
    })
    .expect("run");
    merge_dir(dir.path()).expect("merge");
    let two = read(&dir.path().join("sweep.csv"));
    assert_eq!(one, two);
    assert_eq!(one, reference_csv(&plan, 3));
}

#[test]
fn invalid_case_is_refused_before_any_solve() {
    // Offsets A = -10 mm; varying B to -50 mm breaks "B > A" in case 1 only.
    let plan = SweepPlan::new(
        "synthetic",
        vec![],
        vec![Vary::parse("two_point.offset_b_m=0.02,-0.05").expect("vary")],
        axis(),
        1,
    )
    .expect("plan");
    let dir = TempDir::new("invalid");
    let calls = AtomicUsize::new(0);
    let e = run(&plan, &Deck::new(), dir.path(), &opts(2), |c| {
        calls.fetch_add(1, Ordering::SeqCst);
        Ok(synthetic(&plan, c))
    })
    .unwrap_err();
    let msg = e.to_string();
    assert!(msg.contains("case 1 (two_point.offset_b_m=-0.05)"), "{msg}");
    assert!(
        msg.contains("must be greater than two_point.offset_a_m"),
        "{msg}"
    );
    assert_eq!(calls.load(Ordering::SeqCst), 0);
    assert!(!dir.path().join("sweep.json").exists());
}

#[test]
fn zero_threads_refused() {
    let plan = plan_2d();
    let dir = TempDir::new("threads");
    let e = run(&plan, &Deck::new(), dir.path(), &opts(0), |c| {
        Ok(synthetic(&plan, c))
    })
    .unwrap_err();
    assert!(e.to_string().contains("--threads 0"), "{e}");
}

// ---------------------------------------------------------------------------------------
// Interruption and resume

#[test]
fn failure_keeps_finished_chunks_and_rerun_skips_them() {
    let plan = plan_2d();
    let reference = reference_csv(&plan, 2);
    let dir = TempDir::new("interrupt");
    let base = Deck::new();

    // One thread: cases run in order; case 7 fails → chunks 0 and 1 (cases 0-5) done.
    let e = run(&plan, &base, dir.path(), &opts(1), |c| {
        if c.index == 7 {
            Err("synthetic failure".into())
        } else {
            Ok(synthetic(&plan, c))
        }
    })
    .unwrap_err();
    match &e {
        SweepError::Solve {
            case,
            values,
            source,
        } => {
            assert_eq!(*case, 7);
            assert_eq!(values, "contact.conformity=40.0, support.pad=hard");
            assert_eq!(source.to_string(), "synthetic failure");
        }
        other => panic!("wrong error {other:?}"),
    }
    assert!(
        e.to_string().contains("case 7 (contact.conformity=40.0"),
        "{e}"
    );
    let fp = plan.fingerprint(&base).expect("fp");
    let st: Vec<ChunkStatus> = (0..4)
        .map(|c| chunk_status(dir.path(), &plan, &fp, c))
        .collect();
    assert_eq!(
        st,
        [
            ChunkStatus::Complete,
            ChunkStatus::Complete,
            ChunkStatus::Missing,
            ChunkStatus::Missing
        ]
    );
    let kept = [0, 1].map(|c| read(&chunk_path(dir.path(), c)));
    // Merging now names the missing chunks.
    let m = merge_dir(dir.path()).unwrap_err();
    assert!(
        matches!(&m, SweepError::Missing { chunks, total: 4, .. } if chunks == &[2, 3]),
        "{m}"
    );
    assert!(m.to_string().contains("2 of 4 chunks missing"), "{m}");
    assert!(m.to_string().contains(": 2-3;"), "{m}");

    // Re-run with a working solver: only the 6 cases of chunks 2 and 3 are solved.
    let calls = AtomicUsize::new(0);
    let s = run(&plan, &base, dir.path(), &opts(2), |c| {
        calls.fetch_add(1, Ordering::SeqCst);
        assert!(c.index >= 6, "case {} was finished", c.index);
        Ok(synthetic(&plan, c))
    })
    .expect("rerun");
    assert_eq!(calls.load(Ordering::SeqCst), 6);
    assert_eq!(s.chunks_skipped, 2);
    assert_eq!(s.chunks_written, 2);
    assert_eq!(s.chunks_replaced, 0);
    assert_eq!(s.cases_solved, 6);
    // Finished chunks were not rewritten.
    assert_eq!(kept, [0, 1].map(|c| read(&chunk_path(dir.path(), c))));
    merge_dir(dir.path()).expect("merge");
    assert_eq!(read(&dir.path().join("sweep.csv")), reference);

    // A third run has nothing to do.
    let s = run(&plan, &base, dir.path(), &opts(2), |_| {
        Err("must not be called".into())
    })
    .expect("third run");
    assert_eq!((s.chunks_skipped, s.cases_solved), (4, 0));
}

#[test]
fn parallel_failure_stops_and_leaves_intact_chunks() {
    let plan = plan_2d();
    let dir = TempDir::new("parfail");
    let base = Deck::new();
    let e = run(&plan, &base, dir.path(), &opts(2), |c| {
        if c.index >= 9 {
            Err(format!("no convergence at case {}", c.index).into())
        } else {
            Ok(synthetic(&plan, c))
        }
    })
    .unwrap_err();
    assert!(
        matches!(e, SweepError::Solve { case, .. } if case >= 9),
        "{e}"
    );
    let fp = plan.fingerprint(&base).expect("fp");
    for c in 0..4 {
        let st = chunk_status(dir.path(), &plan, &fp, c);
        assert!(
            matches!(st, ChunkStatus::Complete | ChunkStatus::Missing),
            "chunk {c}: {st:?}"
        );
    }
    assert_eq!(
        chunk_status(dir.path(), &plan, &fp, 3),
        ChunkStatus::Missing
    );
}

#[test]
fn panic_in_solver_is_an_error() {
    let plan = plan_2d();
    let dir = TempDir::new("panic");
    let e = run(&plan, &Deck::new(), dir.path(), &opts(2), |c| {
        if c.index == 4 {
            panic!("boom at 4");
        }
        Ok(synthetic(&plan, c))
    })
    .unwrap_err();
    let msg = e.to_string();
    assert!(msg.contains("case 4"), "{msg}");
    assert!(msg.contains("panicked: boom at 4"), "{msg}");
}

#[test]
fn row_for_the_wrong_case_is_an_error() {
    let plan = plan_2d();
    let dir = TempDir::new("wrongcase");
    let e = run(&plan, &Deck::new(), dir.path(), &opts(1), |c| {
        Ok(vec![Row::new(c.index + 1, 10.0, "y", 1.0, 0.0)])
    })
    .unwrap_err();
    assert!(
        e.to_string()
            .contains("returned a row for case 1 while solving case 0"),
        "{e}"
    );
}

#[test]
fn crash_mid_write_is_recomputed() {
    let plan = plan_2d();
    let reference = reference_csv(&plan, 1);
    let dir = TempDir::new("crash");
    let base = Deck::new();
    run(&plan, &base, dir.path(), &opts(2), |c| {
        Ok(synthetic(&plan, c))
    })
    .expect("run");

    // Chunk 1 truncated (no completion line), chunk 2 gone with a stray temp file left
    // by a killed writer, chunk 3 edited after the fact (hash mismatch).
    let p1 = chunk_path(dir.path(), 1);
    let t1 = read(&p1);
    std::fs::write(&p1, &t1[..t1.len() / 2]).expect("truncate");
    let p2 = chunk_path(dir.path(), 2);
    let stray = p2.with_file_name(".chunk-000002.csv.tmp-4242-0-0");
    std::fs::write(&stray, &read(&p2)[..40]).expect("stray");
    std::fs::remove_file(&p2).expect("remove");
    let p3 = chunk_path(dir.path(), 3);
    let t3 = read(&p3).replacen(",y,", ",Y,", 1);
    std::fs::write(&p3, t3).expect("edit");
    let fp = plan.fingerprint(&base).expect("fp");
    assert!(matches!(
        chunk_status(dir.path(), &plan, &fp, 1),
        ChunkStatus::Invalid(_)
    ));
    assert!(matches!(
        chunk_status(dir.path(), &plan, &fp, 3),
        ChunkStatus::Invalid(_)
    ));

    let calls = AtomicUsize::new(0);
    let s = run(&plan, &base, dir.path(), &opts(2), |c| {
        calls.fetch_add(1, Ordering::SeqCst);
        Ok(synthetic(&plan, c))
    })
    .expect("rerun");
    assert_eq!(calls.load(Ordering::SeqCst), 9, "chunks 1, 2, 3");
    assert_eq!(
        (s.chunks_skipped, s.chunks_replaced, s.chunks_written),
        (1, 2, 3)
    );
    merge_dir(dir.path()).expect("merge");
    assert_eq!(read(&dir.path().join("sweep.csv")), reference);
    assert!(stray.exists(), "stray temp files are left alone");
}

#[test]
fn chunk_of_another_sweep_is_recomputed() {
    // A chunk file copied in from a different sweep (same header, other fingerprint).
    let plan = plan_2d();
    let base = Deck::new();
    let dir_a = TempDir::new("foreign-a");
    let dir_b = TempDir::new("foreign-b");
    let mut other = base.clone();
    other.apply_set("contact.load_n=80000").expect("set");
    run(&plan, &other, dir_b.path(), &opts(2), |c| {
        Ok(synthetic(&plan, c))
    })
    .expect("b");
    run(&plan, &base, dir_a.path(), &opts(2), |c| {
        Ok(synthetic(&plan, c))
    })
    .expect("a");
    std::fs::copy(chunk_path(dir_b.path(), 0), chunk_path(dir_a.path(), 0)).expect("copy");
    let s = run(&plan, &base, dir_a.path(), &opts(2), |c| {
        Ok(synthetic(&plan, c))
    })
    .expect("rerun");
    assert_eq!((s.chunks_replaced, s.cases_solved), (1, 3));
}

// ---------------------------------------------------------------------------------------
// Shards and merge

#[test]
fn shards_into_one_dir_merge_to_the_single_run() {
    let plan = plan_2d();
    let reference = reference_csv(&plan, 2);
    let dir = TempDir::new("shards");
    let base = Deck::new();
    let mut solved = Vec::new();
    for k in 0..2 {
        let seen = std::sync::Mutex::new(Vec::new());
        let o = RunOptions {
            shard: Some(Shard::new(k, 2).expect("shard")),
            ..opts(1)
        };
        let s = run(&plan, &base, dir.path(), &o, |c| {
            if let Ok(mut v) = seen.lock() {
                v.push(c.index);
            }
            Ok(synthetic(&plan, c))
        })
        .expect("shard run");
        assert_eq!(s.chunks_in_shard, 2);
        assert_eq!(s.chunks_written, 2);
        if k == 0 {
            // Only shard 0 has run: chunks 1 and 3 are missing.
            let e = merge_dir(dir.path()).unwrap_err();
            assert!(
                matches!(&e, SweepError::Missing { chunks, .. } if chunks == &[1, 3]),
                "{e}"
            );
        }
        let mut v = seen.into_inner().unwrap_or_default();
        v.sort_unstable();
        solved.push(v);
    }
    assert_eq!(solved[0], [0, 1, 2, 6, 7, 8]);
    assert_eq!(solved[1], [3, 4, 5, 9, 10, 11]);
    merge_dir(dir.path()).expect("merge");
    assert_eq!(read(&dir.path().join("sweep.csv")), reference);
}

#[test]
fn concurrent_shards_into_one_dir() {
    let plan = plan_2d();
    let reference = reference_csv(&plan, 1);
    let dir = TempDir::new("concurrent");
    let base = Deck::new();
    std::thread::scope(|s| {
        for k in 0..3 {
            let (plan, base, dir) = (&plan, &base, dir.path());
            s.spawn(move || {
                let o = RunOptions {
                    shard: Some(Shard { index: k, count: 3 }),
                    ..opts(1)
                };
                run(plan, base, dir, &o, |c| Ok(synthetic(plan, c))).expect("shard");
            });
        }
    });
    merge_dir(dir.path()).expect("merge");
    assert_eq!(read(&dir.path().join("sweep.csv")), reference);
}

#[test]
fn shards_into_separate_dirs_merge() {
    let plan = plan_2d();
    let reference = reference_csv(&plan, 2);
    let base = Deck::new();
    let dirs = [TempDir::new("sep0"), TempDir::new("sep1")];
    for (k, d) in dirs.iter().enumerate() {
        let o = RunOptions {
            shard: Some(Shard::new(k, 2).expect("shard")),
            ..opts(2)
        };
        run(&plan, &base, d.path(), &o, |c| Ok(synthetic(&plan, c))).expect("shard");
    }
    let out_dir = TempDir::new("sepout");
    let out = out_dir.path().join("all.csv");
    let paths: Vec<&Path> = dirs.iter().map(|d| d.path()).collect();
    let m = merge(&paths, &out).expect("merge");
    assert_eq!(m.chunks, 4);
    assert_eq!(read(&out), reference);
    // The manifest is written beside the merged file.
    let meta = Manifest::read_file(&out_dir.path().join("all.json")).expect("meta");
    assert_eq!(meta.plan, plan);
    // One directory alone is incomplete.
    let e = merge(&paths[..1], &out).unwrap_err();
    assert!(matches!(e, SweepError::Missing { .. }), "{e}");
    assert_eq!(
        read(&out),
        reference,
        "a failed merge leaves the old output"
    );
}

#[test]
fn merge_refuses_mixed_sweeps_and_plain_dirs() {
    let plan = plan_2d();
    let base = Deck::new();
    let a = TempDir::new("mixa");
    let b = TempDir::new("mixb");
    run(&plan, &base, a.path(), &opts(2), |c| {
        Ok(synthetic(&plan, c))
    })
    .expect("a");
    let mut other = plan.clone();
    other.chunk_size = 4;
    run(&other, &base, b.path(), &opts(2), |c| {
        Ok(synthetic(&other, c))
    })
    .expect("b");
    let e = merge(&[a.path(), b.path()], &a.path().join("x.csv")).unwrap_err();
    assert!(e.to_string().contains("holds a different sweep"), "{e}");
    let empty = TempDir::new("empty");
    let e = merge_dir(empty.path()).unwrap_err();
    assert!(e.to_string().contains("sweep.json"), "{e}");
    let none: [&Path; 0] = [];
    assert!(merge(&none, &a.path().join("x.csv")).is_err());
}

// ---------------------------------------------------------------------------------------
// Fingerprints

#[test]
fn different_sweep_in_dir_is_refused_unless_forced() {
    let plan = plan_2d();
    let base = Deck::new();
    let dir = TempDir::new("mismatch");
    run(&plan, &base, dir.path(), &opts(2), |c| {
        Ok(synthetic(&plan, c))
    })
    .expect("first");
    merge_dir(dir.path()).expect("merge");

    let mut other = plan.clone();
    other.varies[0] = Vary::parse("contact.conformity=60,70").expect("vary");
    let calls = AtomicUsize::new(0);
    let e = run(&other, &base, dir.path(), &opts(2), |c| {
        calls.fetch_add(1, Ordering::SeqCst);
        Ok(synthetic(&other, c))
    })
    .unwrap_err();
    assert!(matches!(e, SweepError::Mismatch { .. }), "{e}");
    assert!(
        e.to_string()
            .contains("holds a different sweep; use another directory or --force")
            || e.to_string().contains("use another directory or --force"),
        "{e}"
    );
    assert_eq!(calls.load(Ordering::SeqCst), 0);
    // The same plan on a different base deck is a different sweep too.
    let mut deck2 = Deck::new();
    deck2.apply_set("contact.load_n=80000").expect("set");
    assert!(matches!(
        run(&plan, &deck2, dir.path(), &opts(2), |c| Ok(synthetic(
            &plan, c
        ))),
        Err(SweepError::Mismatch { .. })
    ));

    // --force: old chunks and merged file are removed, the new sweep runs in full.
    let o = RunOptions {
        force: true,
        ..opts(2)
    };
    let s = run(&other, &base, dir.path(), &o, |c| Ok(synthetic(&other, c))).expect("forced");
    assert_eq!((s.cases, s.chunks, s.chunks_written), (6, 2, 2));
    assert!(!chunk_path(dir.path(), 2).exists(), "old chunk 2 removed");
    assert!(!dir.path().join("sweep.csv").exists(), "old merge removed");
    let m = Manifest::read(dir.path()).expect("read").expect("manifest");
    assert_eq!(m.plan, other);

    // --force on a directory that already holds this sweep resumes it (each task of a
    // job array may pass --force without deleting the others' chunks).
    let s =
        run(&other, &base, dir.path(), &o, |_| Err("not called".into())).expect("forced resume");
    assert_eq!((s.chunks_skipped, s.cases_solved), (2, 0));
}

#[test]
fn damaged_manifest_is_an_error() {
    let plan = plan_2d();
    let dir = TempDir::new("badmanifest");
    std::fs::write(dir.path().join("sweep.json"), "{ not json").expect("write");
    let e = run(&plan, &Deck::new(), dir.path(), &opts(1), |c| {
        Ok(synthetic(&plan, c))
    })
    .unwrap_err();
    assert!(
        e.to_string().contains("not a wheelrail sweep manifest"),
        "{e}"
    );
    let o = RunOptions {
        force: true,
        ..opts(1)
    };
    run(&plan, &Deck::new(), dir.path(), &o, |c| {
        Ok(synthetic(&plan, c))
    })
    .expect("force replaces a damaged manifest");
    merge_dir(dir.path()).expect("merge");
}

#[test]
fn bad_quantity_names_are_refused() {
    let plan = plan_2d();
    let dir = TempDir::new("quantity");
    let e = run(&plan, &Deck::new(), dir.path(), &opts(1), |c| {
        Ok(vec![Row::new(c.index, 10.0, "two\nlines", 1.0, 0.0)])
    })
    .unwrap_err();
    assert!(e.to_string().contains("quantity name"), "{e}");
}

#[test]
fn quantity_with_comma_is_quoted() {
    let plan = plan_2d();
    let dir = TempDir::new("comma");
    run(&plan, &Deck::new(), dir.path(), &opts(1), |c| {
        Ok(vec![Row::new(c.index, 10.0, "a,b", 1.0, 0.0)])
    })
    .expect("run");
    merge_dir(dir.path()).expect("merge");
    let csv = read(&dir.path().join("sweep.csv"));
    assert!(
        csv.lines().nth(1).unwrap_or("").contains(",\"a,b\","),
        "{csv}"
    );
    assert_eq!(csv.lines().count(), 13);
}

// ---------------------------------------------------------------------------------------
// Parquet (only with `--features parquet`)

#[cfg(feature = "parquet")]
#[test]
fn parquet_merge_reads_back() {
    use arrow_array::{Array, Float64Array, StringArray, UInt64Array};
    use parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder;

    let plan = plan_2d();
    let dir = TempDir::new("parquet");
    run(&plan, &Deck::new(), dir.path(), &opts(2), |c| {
        Ok(synthetic(&plan, c))
    })
    .expect("run");
    let out = dir.path().join("sweep.parquet");
    let m = sweep::merge_parquet(&[dir.path()], &out).expect("parquet");
    assert_eq!(m.rows, 120);
    let file = std::fs::File::open(&out).expect("open");
    let reader = ParquetRecordBatchReaderBuilder::try_new(file)
        .expect("reader")
        .build()
        .expect("build");
    let mut rows = 0;
    let mut first = None;
    for batch in reader {
        let batch = batch.expect("batch");
        let names: Vec<String> = batch
            .schema()
            .fields()
            .iter()
            .map(|f| f.name().clone())
            .collect();
        assert_eq!(names, plan.columns());
        if first.is_none() {
            let case = batch.column(0).as_any().downcast_ref::<UInt64Array>();
            let k = batch.column(1).as_any().downcast_ref::<Float64Array>();
            let pad = batch.column(2).as_any().downcast_ref::<StringArray>();
            let re = batch.column(5).as_any().downcast_ref::<Float64Array>();
            first = Some((
                case.map(|a| a.value(0)),
                k.map(|a| a.value(0)),
                pad.map(|a| a.value(0).to_string()),
                re.map(|a| a.value(0)),
            ));
        }
        rows += batch.num_rows();
        assert_eq!(batch.column(0).null_count(), 0);
    }
    assert_eq!(rows, 120);
    let (case, k, pad, re) = first.expect("one batch");
    assert_eq!(case, Some(0));
    assert!(k.is_some_and(|k| (k - 20.0).abs() < 1e-12));
    assert_eq!(pad.as_deref(), Some("soft"));
    assert!(re.is_some_and(|r| (r - 200.0).abs() < 1e-9));
    // The metadata file beside it.
    let meta = Manifest::read_file(&dir.path().join("sweep.json")).expect("manifest");
    assert_eq!(meta.plan, plan);
}
