//! Output files through the real binary (issue 16 items 3, 5, 6, 14): special files are
//! written in place and never replaced, every file error names the operation and the path,
//! a killed write's temporary file is removed by the next write, outputs held whole are
//! refused past their limit.
//!
//! Before the fixes: a FIFO or a character device given as `--csv` was replaced by a
//! regular file (exit 0); errors read "I/O error: … (os error N)" without the path, or
//! named the wrong cause (`/dev/full/x`: "File exists"); `reproduce --out afile` failed
//! after computing every figure; the temporary file of a killed write was never removed
//! and appeared only after the whole computation.
//!
//! No test touches `/dev/null` or `/dev/full` (the tests run as root in CI, where the old
//! behaviour would have replaced them): the devices are made with `mknod` in a temporary
//! directory (as root; elsewhere those checks are skipped and the FIFO checks remain).

use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

const BIN: &str = env!("CARGO_BIN_EXE_wheelrail");

struct TempDir(PathBuf);

impl TempDir {
    fn new(name: &str) -> TempDir {
        let p =
            std::env::temp_dir().join(format!("wheelrail-files-cli-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&p);
        std::fs::create_dir_all(&p).expect("temp dir");
        TempDir(p)
    }
    fn join(&self, p: &str) -> PathBuf {
        self.0.join(p)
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
        .stdin(Stdio::null())
        .output()
        .expect("run wheelrail")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn s(p: &Path) -> &str {
    p.to_str().expect("utf-8 path")
}

/// Whether this process runs as root (`mknod` of a character device needs it).
fn is_root() -> bool {
    use std::os::unix::fs::MetadataExt;
    std::fs::metadata("/proc/self").is_ok_and(|m| m.uid() == 0)
}

/// A character device `major:minor` at `path` (1:3 is the null device, 1:7 the full one).
fn mknod(path: &Path, major: u32, minor: u32) -> bool {
    Command::new("mknod")
        .arg(path)
        .arg("c")
        .arg(major.to_string())
        .arg(minor.to_string())
        .status()
        .is_ok_and(|s| s.success())
}

fn is_char_device(p: &Path) -> bool {
    use std::os::unix::fs::FileTypeExt;
    std::fs::symlink_metadata(p).is_ok_and(|m| m.file_type().is_char_device())
}

fn entries(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .expect("dir")
        .flatten()
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

/// `--csv FIFO`: written in place, read by the other end, still a FIFO, no temporary
/// file; the bytes are those of a regular-file run.
#[test]
fn csv_into_a_fifo_is_written_in_place() {
    use std::os::unix::fs::FileTypeExt;
    let d = TempDir::new("fifo");
    for cmd in ["receptance", "response"] {
        let fifo = d.join(&format!("{cmd}.fifo"));
        assert!(Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .expect("mkfifo")
            .success());
        let reader = {
            let fifo = fifo.clone();
            std::thread::spawn(move || {
                let mut v = Vec::new();
                std::fs::File::open(&fifo)
                    .expect("open the FIFO")
                    .read_to_end(&mut v)
                    .expect("read");
                v
            })
        };
        let o = run(&[cmd, "--freq", "20:2500:30", "--csv", s(&fifo)]);
        assert!(o.status.success(), "{}", stderr(&o));
        let through_fifo = reader.join().expect("reader");
        let file = d.join(&format!("{cmd}.csv"));
        let o = run(&[cmd, "--freq", "20:2500:30", "--csv", s(&file)]);
        assert!(o.status.success(), "{}", stderr(&o));
        assert_eq!(through_fifo, std::fs::read(&file).expect("read"));
        assert!(std::fs::symlink_metadata(&fifo)
            .expect("meta")
            .file_type()
            .is_fifo());
    }
    assert_eq!(
        entries(&d.0),
        vec![
            "receptance.csv",
            "receptance.fifo",
            "response.csv",
            "response.fifo"
        ]
    );
}

/// `--csv` onto a character device (a null device made here, and a symbolic link to it):
/// written in place, the device and the link stay what they were. A full device gives a
/// one-line error naming the path and the cause (the "full disk" case), exit 1.
#[test]
fn csv_onto_a_character_device_never_replaces_it() {
    if !is_root() {
        return; // mknod needs root; CI runs as root
    }
    let d = TempDir::new("chardev");
    let null = d.join("null");
    let full = d.join("full");
    assert!(mknod(&null, 1, 3) && mknod(&full, 1, 7), "mknod as root");
    let link = d.join("link.csv");
    std::os::unix::fs::symlink(&null, &link).expect("symlink");
    for target in [&null, &link] {
        let o = run(&["response", "--freq", "20:2500:20", "--csv", s(target)]);
        assert!(o.status.success(), "{}", stderr(&o));
        assert!(is_char_device(&null), "still a device");
    }
    assert!(std::fs::symlink_metadata(&link)
        .expect("meta")
        .file_type()
        .is_symlink());
    let o = run(&["receptance", "--freq", "20:2500:2000", "--csv", s(&full)]);
    assert_eq!(o.status.code(), Some(1));
    let e = stderr(&o);
    assert_eq!(
        e.trim_end(),
        format!(
            "error: cannot write `{}`: No space left on device (os error 28)",
            full.display()
        )
    );
    assert!(is_char_device(&full));
    assert_eq!(entries(&d.0), vec!["full", "link.csv", "null"]);
}

/// Every file error names the operation and the path, exit 1.
#[test]
fn file_errors_name_the_operation_and_the_path() {
    let d = TempDir::new("errors");
    let afile = d.join("afile");
    std::fs::write(&afile, "x").expect("write");
    let cases: Vec<(Vec<String>, String)> = vec![
        (
            vec!["receptance".into(), "--csv".into(), d.0.display().to_string()],
            format!(
                "error: cannot write `{}`: it is a directory; give the name of a file (e.g. DIR/out.csv)",
                d.0.display()
            ),
        ),
        (
            vec![
                "response".into(),
                "--csv".into(),
                afile.join("x.csv").display().to_string(),
            ],
            format!(
                "error: cannot create directory `{}`: `{}` exists and is not a directory",
                afile.display(),
                afile.display()
            ),
        ),
    ];
    for (args, want) in cases {
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let o = run(&args);
        assert_eq!(o.status.code(), Some(1), "{args:?}");
        assert_eq!(stderr(&o).trim_end(), want, "{args:?}");
    }
    // a read-only file is not replaced (even by root)
    let ro = d.join("ro.csv");
    std::fs::write(&ro, "precious").expect("write");
    let mut perm = std::fs::metadata(&ro).expect("meta").permissions();
    perm.set_readonly(true);
    std::fs::set_permissions(&ro, perm).expect("chmod");
    let o = run(&["receptance", "--freq", "20:2500:5", "--csv", s(&ro)]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).starts_with(&format!(
            "error: cannot write `{}`: the file is read-only",
            ro.display()
        )),
        "{}",
        stderr(&o)
    );
    assert_eq!(std::fs::read_to_string(&ro).expect("read"), "precious");
    // reproduce --out afile: refused before any figure is computed
    let t0 = Instant::now();
    let o = run(&["reproduce", "--out", s(&afile), "--no-checks"]);
    assert_eq!(o.status.code(), Some(1));
    assert_eq!(
        stderr(&o).trim_end(),
        format!(
            "error: cannot create directory `{}`: `{}` exists and is not a directory",
            afile.display(),
            afile.display()
        )
    );
    assert!(
        t0.elapsed() < Duration::from_secs(5),
        "refused at once ({:.1} s)",
        t0.elapsed().as_secs_f64()
    );
}

/// Item 14: a write killed halfway leaves its temporary file; the next write into the
/// same directory removes it (its process is dead), and the target is written.
#[test]
fn temporary_file_of_a_killed_write_is_removed_by_the_next_write() {
    let d = TempDir::new("killed");
    let target = d.join("big.csv");
    let mut child = Command::new(BIN)
        .args(["response", "--freq", "20:2500:400000", "--csv", s(&target)])
        .stderr(Stdio::null())
        .spawn()
        .expect("start");
    // the temporary file exists from the start of the write (streamed output)
    let t0 = Instant::now();
    let temp = loop {
        let t = entries(&d.0)
            .into_iter()
            .find(|n| n.starts_with(".big.csv.tmp-"));
        if let Some(t) = t {
            break Some(t);
        }
        if t0.elapsed() > Duration::from_secs(30) {
            break None;
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    child.kill().expect("kill");
    let _ = child.wait();
    let temp = temp.expect("a temporary file appears as soon as the write starts");
    assert_eq!(entries(&d.0), vec![temp.clone()], "left behind by the kill");
    let o = run(&["receptance", "--freq", "20:2500:3", "--csv", s(&target)]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(entries(&d.0), vec!["big.csv"], "stale temporary removed");
}

/// Outputs held whole are refused past their limit, before any work (exit 2), naming
/// the streamed alternative.
#[test]
fn outputs_held_whole_are_refused_past_their_limit() {
    for (args, what) in [
        (
            &["response", "--json", "--freq", "20:2500:100001"][..],
            "response --json holds its whole output in memory and takes at most 100000 frequencies, not 100001; write --csv FILE instead",
        ),
        (
            &["receptance", "--json", "--freq", "20:2500:1000001"],
            "receptance --json holds its whole output in memory and takes at most 1000000 frequencies",
        ),
        (
            &["wear-modes", "--freq", "20:2500:1000001"],
            "wear-modes holds its whole output in memory",
        ),
    ] {
        let t0 = Instant::now();
        let o = run(args);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        assert!(stderr(&o).contains(what), "{args:?}: {}", stderr(&o));
        assert!(t0.elapsed() < Duration::from_secs(5), "{args:?}");
    }
}
