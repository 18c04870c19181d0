//! `wheelrail sweep` survives being killed halfway: the finished chunks stay, a re-run
//! with the same arguments skips them, and the merged result is byte-identical to an
//! uninterrupted run. Also shards and merge, through the real binary.

use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

fn args(out: &Path) -> Vec<String> {
    [
        "sweep",
        "--vary",
        "contact.conformity=20:100:60",
        "--model",
        "high-spin",
        "--freq",
        "20:2500:1500",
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

fn chunks(dir: &Path) -> usize {
    std::fs::read_dir(dir.join("chunks"))
        .map(|d| {
            d.filter_map(|e| e.ok())
                .filter(|e| e.file_name().to_string_lossy().ends_with(".csv"))
                .count()
        })
        .unwrap_or(0)
}

#[test]
fn killed_sweep_resumes_without_losing_work() {
    let base = std::env::temp_dir().join(format!("wheelrail-sweep-kill-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&base);
    let (killed, clean) = (base.join("killed"), base.join("clean"));
    let total = 30; // 60 cases, 2 per chunk

    let mut child = Command::new(env!("CARGO_BIN_EXE_wheelrail"))
        .args(args(&killed))
        .stderr(Stdio::null())
        .spawn()
        .expect("start sweep");
    let t0 = Instant::now();
    while chunks(&killed) < 3 && t0.elapsed() < Duration::from_secs(120) {
        std::thread::sleep(Duration::from_millis(2));
    }
    child.kill().expect("kill");
    let _ = child.wait();
    let done = chunks(&killed);
    assert!(
        done >= 3,
        "some chunks were written before the kill ({done})"
    );
    assert!(
        done < total,
        "the sweep was killed halfway, not after finishing ({done}/{total})"
    );
    assert!(!killed.join("sweep.csv").exists());

    let out = Command::new(env!("CARGO_BIN_EXE_wheelrail"))
        .args(args(&killed))
        .output()
        .expect("resume");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let summary: serde_json::Value = serde_json::from_slice(
        String::from_utf8_lossy(&out.stderr)
            .lines()
            .last()
            .unwrap_or("{}")
            .as_bytes(),
    )
    .expect("summary JSON on stderr");
    let skipped = summary["chunks_skipped"].as_u64().unwrap_or(0) as usize;
    assert!(
        skipped + 1 >= done,
        "finished chunks were skipped: {skipped} of {done}"
    );
    assert_eq!(summary["chunks"].as_u64(), Some(total as u64));

    let out = Command::new(env!("CARGO_BIN_EXE_wheelrail"))
        .args(args(&clean))
        .output()
        .expect("clean");
    assert!(out.status.success());
    let a = std::fs::read(killed.join("sweep.csv")).expect("merged after resume");
    let b = std::fs::read(clean.join("sweep.csv")).expect("merged clean");
    assert!(a == b, "resumed result equals an uninterrupted run");
    let _ = std::fs::remove_dir_all(&base);
}

#[test]
fn shards_merge_to_the_single_run() {
    let base = std::env::temp_dir().join(format!("wheelrail-sweep-shard-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&base);
    let common = [
        "sweep",
        "--vary",
        "contact.friction=0.2,0.4",
        "--vary",
        "support.pad=soft,hard",
        "--model",
        "low-spin",
        "--freq",
        "50:2000:20",
        "--chunk-size",
        "1",
        "--quiet",
        "--out",
    ];
    let one = base.join("one");
    let sh = base.join("sharded");
    let run = |extra: &[&str], dir: &Path| {
        let out = Command::new(env!("CARGO_BIN_EXE_wheelrail"))
            .args(common)
            .arg(dir)
            .args(extra)
            .output()
            .expect("run");
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
    };
    run(&[], &one);
    run(&["--shard", "0/2"], &sh);
    run(&["--shard", "1/2"], &sh);
    let out = Command::new(env!("CARGO_BIN_EXE_wheelrail"))
        .args(["sweep", "merge"])
        .arg(&sh)
        .output()
        .expect("merge");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let a = std::fs::read(one.join("sweep.csv")).expect("single");
    let b = std::fs::read(sh.join("sweep.csv")).expect("merged");
    assert!(a == b);
    let text = String::from_utf8_lossy(&a);
    assert!(text.starts_with(
        "case,contact.friction,support.pad,frequency_hz,quantity,re,im,magnitude,phase_deg\n"
    ));
    let _ = std::fs::remove_dir_all(&base);
}

#[test]
fn bad_vary_is_refused_with_the_key() {
    let out = Command::new(env!("CARGO_BIN_EXE_wheelrail"))
        .args([
            "sweep",
            "--vary",
            "contact.conformity=0.5:2:3",
            "--out",
            "/nonexistent-never-created",
        ])
        .output()
        .expect("run");
    assert_eq!(out.status.code(), Some(2));
    let e = String::from_utf8_lossy(&out.stderr);
    assert!(e.contains("contact.conformity"), "{e}");
    assert!(!Path::new("/nonexistent-never-created").exists());
}

#[test]
fn unknown_quantity_is_refused() {
    let out = Command::new(env!("CARGO_BIN_EXE_wheelrail"))
        .args([
            "sweep",
            "--vary",
            "contact.friction=0.2,0.4",
            "--quantity",
            "w_ww",
            "--out",
            "/nonexistent-q",
        ])
        .output()
        .expect("run");
    assert_eq!(out.status.code(), Some(2));
    let e = String::from_utf8_lossy(&out.stderr);
    assert!(e.contains("--quantity w_ww") && e.contains("w_w"), "{e}");
    assert!(!Path::new("/nonexistent-q").exists());
}
