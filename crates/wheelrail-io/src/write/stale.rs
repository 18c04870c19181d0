//! Temporary files of writers that died (issue 16 item 14).
//!
//! A writer killed before its commit leaves `DIR/.NAME.tmp-HOST-PID-NANOS-COUNTER` behind
//! (up to the size of the whole output). The first write of a process into a directory
//! ([`remove_in`], called by [`super::AtomicFile::create`]) removes every temporary file
//! there, of any target, that is *certainly* stale:
//!
//! - `HOST` is this machine's tag (its host name and process-id namespace, hashed) and no
//!   process `PID` is running here (`/proc/PID` does not exist); or
//! - the name has the older form `.NAME.tmp-PID-NANOS-COUNTER` (no host tag: written by
//!   wheelrail before this rule), no process `PID` runs here and the file was last
//!   modified more than [`UNTAGGED_MIN_AGE`] ago (a writer on another host of a shared
//!   file system would be modifying it).
//!
//! Temporaries of other hosts and of live process ids are left alone: on a shared file
//! system they may belong to a shard that is still running (a reused process id keeps a
//! stale file until that process ends; that errs on the safe side). The rule needs
//! `/proc` (Linux); elsewhere nothing is removed. Each directory is scanned once per
//! process, so a sweep writing thousands of chunks scans its chunk directory once.

use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::time::Duration;

use crate::sweep::fnv1a64;

/// Minimum age of an untagged (older-format) temporary file before it is removed.
pub const UNTAGGED_MIN_AGE: Duration = Duration::from_secs(3600);

/// Directories already scanned by this process.
static SCANNED: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

/// This machine's tag: 8 hex digits of the FNV-1a hash of the host name and the
/// process-id namespace (Linux), so that process ids are compared only where they mean
/// the same process. `None` when they cannot be read.
pub fn host_tag() -> Option<String> {
    let host = std::fs::read_to_string("/proc/sys/kernel/hostname").ok()?;
    let ns = std::fs::read_link("/proc/self/ns/pid")
        .map(|p| p.to_string_lossy().into_owned())
        .unwrap_or_default();
    let h = fnv1a64(format!("{}\n{ns}", host.trim()).as_bytes());
    Some(format!("{:08x}", h as u32))
}

/// The temporary name of a target file called `name`, with a per-process `counter`.
pub fn temporary_name(name: &str, counter: u64) -> String {
    let nanos = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.as_nanos())
        .unwrap_or(0);
    let host = host_tag().unwrap_or_else(|| "00000000".into());
    format!(
        ".{name}.tmp-{host}-{}-{nanos:x}-{counter}",
        std::process::id()
    )
}

/// The parts of a temporary file name: (host tag if any, process id).
pub fn parse_temporary_name(file_name: &str) -> Option<(Option<&str>, u32)> {
    let rest = file_name.strip_prefix('.')?;
    let i = rest.rfind(".tmp-")?;
    let fields: Vec<&str> = rest[i + 5..].split('-').collect();
    let hex = |s: &str| !s.is_empty() && s.bytes().all(|b| b.is_ascii_hexdigit());
    let dec = |s: &str| !s.is_empty() && s.bytes().all(|b| b.is_ascii_digit());
    match fields.as_slice() {
        [h, pid, nanos, n] if h.len() == 8 && hex(h) && dec(pid) && hex(nanos) && dec(n) => {
            Some((Some(h), pid.parse().ok()?))
        }
        [pid, nanos, n] if dec(pid) && hex(nanos) && dec(n) => Some((None, pid.parse().ok()?)),
        _ => None,
    }
}

/// Whether a process `pid` runs on this machine (`None`: cannot tell).
fn running(pid: u32) -> Option<bool> {
    if !Path::new("/proc/self").exists() {
        return None;
    }
    Some(Path::new("/proc").join(pid.to_string()).exists())
}

/// Whether the temporary file `path` (named `file_name`) is certainly stale (module
/// documentation).
pub fn is_stale(path: &Path, file_name: &str, host: &str) -> bool {
    let Some((tag, pid)) = parse_temporary_name(file_name) else {
        return false;
    };
    if pid == std::process::id() || running(pid) != Some(false) {
        return false;
    }
    match tag {
        Some(t) => t == host,
        None => std::fs::symlink_metadata(path)
            .and_then(|m| m.modified())
            .ok()
            .and_then(|t| t.elapsed().ok())
            .is_some_and(|age| age > UNTAGGED_MIN_AGE),
    }
}

/// Remove the stale temporary files in `dir` (module documentation), once per process
/// and directory; returns the paths removed. Failures are ignored (a file another
/// process removed first, a read-only directory): the cleanup is a courtesy, never a
/// reason for a write to fail.
pub fn remove_in(dir: &Path) -> Vec<PathBuf> {
    {
        let Ok(mut seen) = SCANNED.lock() else {
            return Vec::new();
        };
        if seen.iter().any(|d| d == dir) {
            return Vec::new();
        }
        seen.push(dir.to_path_buf());
    }
    remove_now(dir)
}

/// [`remove_in`] without the once-per-process rule.
pub fn remove_now(dir: &Path) -> Vec<PathBuf> {
    let Some(host) = host_tag() else {
        return Vec::new();
    };
    let Ok(entries) = std::fs::read_dir(dir) else {
        return Vec::new();
    };
    let mut removed = Vec::new();
    for e in entries.flatten() {
        let name = e.file_name();
        let name = name.to_string_lossy();
        if !name.starts_with('.') || !name.contains(".tmp-") {
            continue;
        }
        let p = e.path();
        let is_file = e.file_type().map(|t| t.is_file()).unwrap_or(false);
        if is_file && is_stale(&p, &name, &host) && std::fs::remove_file(&p).is_ok() {
            removed.push(p);
        }
    }
    removed
}
