//! Tests of the output files: atomic replacement, special files written in place, links
//! followed, refusals naming the path, stale temporaries removed (issue 16 items 3, 6, 14).

use super::*;
use std::sync::atomic::AtomicUsize;

/// A fresh directory under the system temp dir, removed on drop.
struct TempDir(PathBuf);

impl TempDir {
    fn new(name: &str) -> TempDir {
        static N: AtomicUsize = AtomicUsize::new(0);
        let p = std::env::temp_dir().join(format!(
            "wheelrail-write-{}-{name}-{}",
            std::process::id(),
            N.fetch_add(1, Ordering::SeqCst)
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

fn entries(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .expect("dir")
        .flatten()
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

#[test]
fn atomic_write_replaces_and_leaves_no_temp() {
    let d = TempDir::new("atomic");
    let p = d.0.join("a.txt");
    write_atomic(&p, b"one").expect("write");
    write_atomic(&p, b"two").expect("rewrite");
    assert_eq!(std::fs::read_to_string(&p).expect("read"), "two");
    assert_eq!(entries(&d.0), vec!["a.txt"]);
}

#[test]
fn dropped_without_commit_leaves_the_old_file_and_no_temp() {
    let d = TempDir::new("drop");
    let p = d.0.join("a.txt");
    write_atomic(&p, b"old").expect("write");
    let mut f = AtomicFile::create(&p).expect("create");
    f.write_bytes(b"half").expect("write");
    assert!(f.temporary_path().is_some_and(|t| t.exists()));
    drop(f);
    assert_eq!(std::fs::read_to_string(&p).expect("read"), "old");
    assert_eq!(entries(&d.0), vec!["a.txt"]);
}

#[cfg(unix)]
#[test]
fn replaced_file_keeps_its_permissions() {
    use std::os::unix::fs::PermissionsExt;
    let d = TempDir::new("perm");
    let p = d.0.join("a.txt");
    write_atomic(&p, b"one").expect("write");
    std::fs::set_permissions(&p, std::fs::Permissions::from_mode(0o640)).expect("chmod");
    write_atomic(&p, b"two").expect("rewrite");
    let mode = std::fs::metadata(&p).expect("meta").permissions().mode() & 0o777;
    assert_eq!(mode, 0o640);
}

#[test]
fn directory_target_is_refused_naming_it() {
    let d = TempDir::new("dir");
    let e = write_atomic(&d.0, b"x").unwrap_err();
    let msg = e.to_string();
    assert!(msg.starts_with("cannot write `"), "{msg}");
    assert!(msg.contains(&d.0.display().to_string()), "{msg}");
    assert!(msg.contains("it is a directory"), "{msg}");
    assert_eq!(e.source.kind(), std::io::ErrorKind::IsADirectory);
}

#[test]
fn read_only_file_is_refused_and_kept() {
    let d = TempDir::new("ro");
    let p = d.0.join("keep.csv");
    std::fs::write(&p, "precious").expect("write");
    let mut perm = std::fs::metadata(&p).expect("meta").permissions();
    perm.set_readonly(true);
    std::fs::set_permissions(&p, perm).expect("chmod");
    let e = write_atomic(&p, b"x").unwrap_err();
    assert!(e.to_string().contains("read-only"), "{e}");
    assert_eq!(std::fs::read_to_string(&p).expect("read"), "precious");
    assert_eq!(entries(&d.0), vec!["keep.csv"]);
}

#[test]
fn parent_that_is_a_file_is_named() {
    let d = TempDir::new("parent");
    let f = d.0.join("afile");
    std::fs::write(&f, "x").expect("write");
    let e = write_atomic(&f.join("sub").join("x.csv"), b"x").unwrap_err();
    let msg = e.to_string();
    assert!(msg.starts_with("cannot create directory `"), "{msg}");
    assert!(
        msg.contains(&format!("`{}` exists and is not a directory", f.display())),
        "{msg}"
    );
    let e = create_dir_all(&f).unwrap_err();
    assert!(
        e.to_string().contains("exists and is not a directory"),
        "{e}"
    );
}

#[cfg(unix)]
#[test]
fn link_to_a_file_stays_a_link() {
    let d = TempDir::new("link");
    let real = d.0.join("real.csv");
    std::fs::write(&real, "old").expect("write");
    let link = d.0.join("link.csv");
    std::os::unix::fs::symlink("real.csv", &link).expect("symlink");
    write_atomic(&link, b"new").expect("write through the link");
    assert!(std::fs::symlink_metadata(&link)
        .expect("meta")
        .file_type()
        .is_symlink());
    assert_eq!(std::fs::read_to_string(&real).expect("read"), "new");
    // a dangling link is written where it points
    let dangling = d.0.join("dangling.csv");
    std::os::unix::fs::symlink("made.csv", &dangling).expect("symlink");
    write_atomic(&dangling, b"made").expect("write");
    assert_eq!(
        std::fs::read_to_string(d.0.join("made.csv")).expect("read"),
        "made"
    );
    // a loop is an error naming the path
    let a = d.0.join("a");
    let b = d.0.join("b");
    std::os::unix::fs::symlink("b", &a).expect("symlink");
    std::os::unix::fs::symlink("a", &b).expect("symlink");
    let e = write_atomic(&a, b"x").unwrap_err();
    assert!(e.to_string().contains("symbolic links"), "{e}");
}

/// A FIFO is written in place: the reader gets the bytes, the FIFO stays a FIFO, and no
/// temporary file appears beside it.
#[cfg(unix)]
#[test]
fn fifo_is_written_directly() {
    use std::io::Read;
    use std::os::unix::fs::FileTypeExt;
    let d = TempDir::new("fifo");
    let fifo = d.0.join("pipe");
    let st = std::process::Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .expect("mkfifo");
    assert!(st.success());
    let reader = {
        let fifo = fifo.clone();
        std::thread::spawn(move || {
            let mut s = String::new();
            std::fs::File::open(&fifo)
                .expect("open for reading")
                .read_to_string(&mut s)
                .expect("read");
            s
        })
    };
    write_atomic(&fifo, b"through the pipe\n").expect("write to the FIFO");
    assert_eq!(reader.join().expect("reader"), "through the pipe\n");
    let ft = std::fs::symlink_metadata(&fifo).expect("meta").file_type();
    assert!(ft.is_fifo(), "still a FIFO");
    assert_eq!(entries(&d.0), vec!["pipe"]);
}

#[test]
fn temporary_names_parse_back() {
    let n = stale::temporary_name("r.csv", 7);
    assert!(n.starts_with(".r.csv.tmp-"), "{n}");
    let (host, pid) = stale::parse_temporary_name(&n).expect("parses");
    assert_eq!(pid, std::process::id());
    if let Some(h) = stale::host_tag() {
        assert_eq!(host, Some(h.as_str()));
    }
    assert_eq!(
        stale::parse_temporary_name(".r.csv.tmp-123-18a2b-0"),
        Some((None, 123))
    );
    assert_eq!(stale::parse_temporary_name(".r.csv"), None);
    assert_eq!(stale::parse_temporary_name("r.csv.tmp-1-2-3"), None);
    assert_eq!(stale::parse_temporary_name(".r.csv.tmp-x-2-3"), None);
}

/// A process id that is not running on this machine (Linux: no `/proc/PID`).
#[cfg(target_os = "linux")]
fn dead_pid() -> u32 {
    (4_000_000..4_190_000)
        .find(|p| !Path::new("/proc").join(p.to_string()).exists())
        .expect("a free process id")
}

/// Temporaries of dead writers on this machine are removed; those of live writers, of
/// other hosts and recent untagged ones stay (module `stale`).
#[cfg(target_os = "linux")]
#[test]
fn stale_temporaries_of_dead_writers_are_removed() {
    let Some(host) = stale::host_tag() else {
        panic!("/proc/sys/kernel/hostname unreadable on Linux");
    };
    let d = TempDir::new("stale");
    let dead = dead_pid();
    let names = [
        format!(".r.csv.tmp-{host}-{dead}-18a2b-0"), // dead, this host: removed
        format!(".r.csv.tmp-{host}-1-18a2b-0"),      // pid 1 runs: kept
        format!(".r.csv.tmp-0badf00d-{dead}-18a2b-0"), // another host: kept
        format!(".r.csv.tmp-{dead}-18a2b-0"),        // untagged, recent: kept
        format!(".q.csv.tmp-{dead}-18a2b-1"),        // untagged, old: removed
        "r.csv".to_string(),
    ];
    for n in &names {
        std::fs::write(d.0.join(n), "x").expect("write");
    }
    let old = std::time::SystemTime::now() - stale::UNTAGGED_MIN_AGE * 2;
    std::fs::File::options()
        .write(true)
        .open(d.0.join(&names[4]))
        .expect("open")
        .set_modified(old)
        .expect("set mtime");
    let removed = stale::remove_now(&d.0);
    assert_eq!(removed.len(), 2, "{removed:?}");
    let mut kept: Vec<String> = names
        .iter()
        .enumerate()
        .filter(|(i, _)| ![0, 4].contains(i))
        .map(|(_, n)| n.clone())
        .collect();
    kept.sort();
    assert_eq!(entries(&d.0), kept);
    // and a write of the target does it by itself (first write into the directory)
    std::fs::write(d.0.join(&names[0]), "x").expect("write");
    write_atomic(&d.0.join("r.csv"), b"new").expect("write");
    assert!(!d.0.join(&names[0]).exists());
}

#[test]
fn table_rows_are_the_lines_of_to_csv() {
    let t = Table {
        columns: vec!["a".into(), "b_m".into()],
        rows: vec![vec![1.0, 2.5e-7], vec![-3.0, 0.1]],
    };
    let streamed: String = t.header() + &t.rows.iter().map(|r| Table::row(r)).collect::<String>();
    assert_eq!(streamed, t.to_csv());
    assert_eq!(t.to_csv(), "a,b_m\n1e0,2.5e-7\n-3e0,1e-1\n");
}
