//! Sweeps: files.

use std::ops::Range;
use std::path::{Path, PathBuf};

use super::*;

pub(super) fn write_file_atomic(path: &Path, bytes: &[u8]) -> Result<(), SweepError> {
    Ok(crate::write::write_atomic(path, bytes)?)
}

/// The sweep fingerprint in the completion line of the chunk file at `path` (`sweep=…`),
/// read from the file's last bytes; `None` without a readable completion line.
pub(super) fn chunk_fingerprint(path: &Path) -> Option<String> {
    use std::io::{Read, Seek, SeekFrom};
    let mut f = std::fs::File::open(path).ok()?;
    let len = f.metadata().ok()?.len();
    let tail = len.min(1024);
    f.seek(SeekFrom::Start(len - tail)).ok()?;
    let mut buf = Vec::new();
    f.read_to_end(&mut buf).ok()?;
    let text = String::from_utf8_lossy(&buf);
    let line = text.trim_end().rsplit('\n').next()?;
    if !line.starts_with(FOOTER_TAG) {
        return None;
    }
    line.split(' ')
        .find_map(|w| w.strip_prefix("sweep="))
        .map(str::to_string)
}

/// The chunk files (by the chunk-name rule) in `DIR/chunks`, ascending by name.
pub(super) fn chunk_files(dir: &Path) -> Vec<PathBuf> {
    let Ok(entries) = std::fs::read_dir(dir.join(CHUNKS_DIR)) else {
        return Vec::new();
    };
    let mut v: Vec<PathBuf> = entries
        .flatten()
        .filter(|e| is_chunk_file_name(&e.file_name().to_string_lossy()))
        .map(|e| e.path())
        .collect();
    v.sort();
    v
}

/// Path of chunk `c` in a sweep directory.
pub fn chunk_path(dir: &Path, c: usize) -> PathBuf {
    dir.join(CHUNKS_DIR).join(format!("chunk-{c:06}.csv"))
}

pub(super) fn is_chunk_file_name(name: &str) -> bool {
    name.strip_prefix("chunk-")
        .and_then(|r| r.strip_suffix(".csv"))
        .is_some_and(|d| !d.is_empty() && d.bytes().all(|b| b.is_ascii_digit()))
}

/// The footer line (with newline) of chunk `c` whose bytes before the footer are `body`.
pub(super) fn chunk_footer(
    c: usize,
    cases: &Range<usize>,
    rows: usize,
    body: &[u8],
    fp: &str,
) -> String {
    format!(
        "{FOOTER_TAG} chunk={c} cases={}..{} rows={rows} fnv1a64={:016x} sweep={fp}\n",
        cases.start,
        cases.end,
        fnv1a64(body)
    )
}

/// Check a chunk file's text; on success return its data lines (after the header).
pub(super) fn check_chunk<'a>(
    text: &'a str,
    c: usize,
    plan: &SweepPlan,
    fingerprint: &str,
) -> Result<&'a str, String> {
    let Some(body) = text.strip_suffix('\n') else {
        return Err("truncated (no final line break)".into());
    };
    let (body, footer) = match body.rfind('\n') {
        Some(i) => (&text[..=i], &body[i + 1..]),
        None => return Err("truncated (no completion line)".into()),
    };
    if !footer.starts_with(FOOTER_TAG) {
        return Err("incomplete (no completion line)".into());
    }
    let header = plan.csv_header();
    let Some(data) = body.strip_prefix(header.as_str()) else {
        return Err("its header is not this sweep's".into());
    };
    let rows = data.lines().count();
    let expected = chunk_footer(c, &plan.chunk_cases(c), rows, body.as_bytes(), fingerprint);
    if expected.trim_end() != footer {
        return Err(format!(
            "its completion line `{footer}` does not match its contents (expected `{}`)",
            expected.trim_end()
        ));
    }
    Ok(data)
}

/// State of one chunk file.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ChunkStatus {
    /// Present and complete (see the module documentation for the rule).
    Complete,
    /// No file.
    Missing,
    /// A file that is not a complete chunk of this sweep, and why.
    Invalid(String),
}

/// The state of chunk `c` of `plan` (with `fingerprint`) in `dir`.
pub fn chunk_status(dir: &Path, plan: &SweepPlan, fingerprint: &str, c: usize) -> ChunkStatus {
    let path = chunk_path(dir, c);
    match std::fs::read(&path) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => ChunkStatus::Missing,
        Err(e) => ChunkStatus::Invalid(format!("unreadable: {e}")),
        Ok(bytes) => match std::str::from_utf8(&bytes) {
            Err(_) => ChunkStatus::Invalid("not UTF-8 text".into()),
            Ok(text) => match check_chunk(text, c, plan, fingerprint) {
                Ok(_) => ChunkStatus::Complete,
                Err(why) => ChunkStatus::Invalid(why),
            },
        },
    }
}
