//! Output files, written so that an interrupted run never leaves a half-written file under
//! the final name, and so that no special file is ever replaced (issue 16 items 3, 6, 14).
//!
//! # What a target may be
//!
//! [`AtomicFile::create`] looks at the target first ([`Target`]):
//!
//! - **a new path, or an existing writable regular file**: written *atomically*: the data
//!   go to a temporary file in the same directory, which is flushed to disk and then
//!   renamed over the target by [`AtomicFile::commit`]. A replaced file keeps its
//!   permission bits.
//! - **a symbolic link**: followed (up to 40 links); what it points to is written by these
//!   rules, so the link stays a link and a link to `/dev/null` discards the output.
//! - **an existing FIFO or character device** (a named pipe, `/dev/null`, `/dev/stdout`, a
//!   terminal): written *directly*, as the shell's `> target` would. It is never replaced
//!   and never renamed over, and no temporary file is made (a device is not a file that
//!   could be half written).
//! - **refused**, with a message naming the path: a directory, a read-only regular file
//!   (wheelrail does not replace a file its owner protected, even when run as root), a
//!   block device (writing a table onto a disk is never meant), a socket.
//!
//! Every failure is a [`FileError`] naming the operation and the path: "cannot create
//! directory `out/a`: `out` exists and is not a directory", "cannot write `r.csv`: No
//! space left on device", "cannot rename the temporary file onto `r.csv`: …".
//!
//! # Temporary files
//!
//! The temporary file of a target `DIR/NAME` is `DIR/.NAME.tmp-HOST-PID-NANOS-COUNTER`:
//! `HOST` is 8 hex digits identifying the machine and its process-id namespace, `PID` the
//! writer's process id, `NANOS` the time (hex nanoseconds), `COUNTER` a per-process count,
//! so concurrent writers of one target (two shards on two hosts of a shared file system,
//! two threads) never share a temporary file. A writer that is killed leaves its
//! temporary file behind; the next write into the same directory removes those of
//! writers that are certainly dead (see [`stale`]).

use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

pub mod stale;
mod target;

pub use target::{create_dir_all, resolve_links, Target};

static TMP_COUNTER: AtomicU64 = AtomicU64::new(0);

/// A failed file operation: what was being done, on which path, and why. Converted into
/// [`crate::Error::File`] (exit 1) and the sweep engine's [`crate::sweep::SweepError::Io`].
#[derive(Debug, thiserror::Error)]
#[error("cannot {op} `{}`: {source}", path.display())]
pub struct FileError {
    /// What was being done: "write", "create directory", "rename the temporary file onto", …
    pub op: &'static str,
    /// The path (the target as given, or the directory or temporary file concerned).
    pub path: PathBuf,
    /// The cause.
    #[source]
    pub source: std::io::Error,
}

impl FileError {
    /// A closure mapping an I/O error of `op` on `path` into a [`FileError`].
    pub fn of(op: &'static str, path: impl Into<PathBuf>) -> impl FnOnce(std::io::Error) -> Self {
        let path = path.into();
        move |source| FileError { op, path, source }
    }
}

impl From<FileError> for crate::Error {
    fn from(e: FileError) -> Self {
        crate::Error::File {
            op: e.op,
            path: e.path,
            source: e.source,
        }
    }
}

/// How an [`AtomicFile`] writes its target.
enum Mode {
    /// To this temporary file, renamed onto `dest` at commit.
    Atomic { tmp: PathBuf, dest: PathBuf },
    /// Straight into the (special) file.
    Direct,
}

/// An output file (see the [module documentation](self) for what a target may be): a
/// regular file is written under a temporary name in the target's directory, flushed to
/// disk and renamed into place by [`AtomicFile::commit`] (dropped without a commit, it
/// removes its temporary file); a FIFO or a character device is written directly. Rows
/// can be streamed into it ([`std::io::Write`]); map the errors of those writes with
/// [`AtomicFile::write_error`].
pub struct AtomicFile {
    path: PathBuf,
    mode: Mode,
    file: Option<std::io::BufWriter<std::fs::File>>,
    done: bool,
}

impl AtomicFile {
    /// Start writing `path`: check what it is ([`Target::of`]); for a regular file, create
    /// its directory if needed, remove stale temporary files of dead writers there
    /// ([`stale::remove_in`]) and open a new temporary file.
    pub fn create(path: &Path) -> Result<AtomicFile, FileError> {
        let (mode, file) = match Target::of(path)? {
            Target::Special(dest) => {
                let f = std::fs::OpenOptions::new()
                    .write(true)
                    .open(&dest)
                    .map_err(FileError::of("open", path))?;
                (Mode::Direct, f)
            }
            Target::Regular { dest, permissions } => {
                let dir = match dest.parent() {
                    Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
                    _ => PathBuf::from("."),
                };
                create_dir_all(&dir)?;
                stale::remove_in(&dir);
                let name = dest
                    .file_name()
                    .map(|n| n.to_string_lossy().into_owned())
                    .unwrap_or_else(|| "out".into());
                let tmp = dir.join(stale::temporary_name(
                    &name,
                    TMP_COUNTER.fetch_add(1, Ordering::Relaxed),
                ));
                let f = std::fs::OpenOptions::new()
                    .write(true)
                    .create_new(true)
                    .open(&tmp)
                    .map_err(FileError::of("create the temporary file", &tmp))?;
                if let Some(p) = permissions {
                    // best effort: a replaced file keeps its mode bits
                    let _ = f.set_permissions(p);
                }
                (Mode::Atomic { tmp, dest }, f)
            }
        };
        Ok(AtomicFile {
            path: path.to_path_buf(),
            mode,
            file: Some(std::io::BufWriter::with_capacity(1 << 16, file)),
            done: false,
        })
    }

    /// The target, as given to [`AtomicFile::create`].
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The temporary file being written (`None` for a FIFO or device written directly).
    pub fn temporary_path(&self) -> Option<&Path> {
        match &self.mode {
            Mode::Atomic { tmp, .. } => Some(tmp),
            Mode::Direct => None,
        }
    }

    /// Map an error of a [`Write`] call on this file: `cannot write `TARGET`: …`.
    pub fn write_error(&self) -> impl FnOnce(std::io::Error) -> FileError + use<> {
        FileError::of("write", self.path.clone())
    }

    /// Write all of `bytes` (errors name the target).
    pub fn write_bytes(&mut self, bytes: &[u8]) -> Result<(), FileError> {
        let e = self.write_error();
        self.write_all(bytes).map_err(e)
    }

    /// Finish: for a regular file, flush to disk and rename over the target (the rename
    /// is made durable where the platform allows, best effort); for a special file, flush.
    pub fn commit(mut self) -> Result<(), FileError> {
        if let Some(w) = self.file.take() {
            let f = w
                .into_inner()
                .map_err(|e| FileError::of("write", &self.path)(e.into_error()))?;
            if let Mode::Atomic { tmp, dest } = &self.mode {
                f.sync_all()
                    .map_err(FileError::of("flush to disk", &self.path))?;
                drop(f);
                std::fs::rename(tmp, dest)
                    .map_err(FileError::of("rename the temporary file onto", &self.path))?;
                if let Some(d) = dest.parent() {
                    let d = if d.as_os_str().is_empty() {
                        Path::new(".")
                    } else {
                        d
                    };
                    if let Ok(dir) = std::fs::File::open(d) {
                        let _ = dir.sync_all();
                    }
                }
            }
        }
        self.done = true;
        Ok(())
    }
}

impl Write for AtomicFile {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        match self.file.as_mut() {
            Some(f) => f.write(buf),
            None => Ok(buf.len()),
        }
    }

    fn flush(&mut self) -> std::io::Result<()> {
        match self.file.as_mut() {
            Some(f) => f.flush(),
            None => Ok(()),
        }
    }
}

impl Drop for AtomicFile {
    fn drop(&mut self) {
        if !self.done {
            drop(self.file.take());
            if let Mode::Atomic { tmp, .. } = &self.mode {
                let _ = std::fs::remove_file(tmp);
            }
        }
    }
}

/// Write `bytes` to `path` ([`AtomicFile`]: atomically for a regular file, directly for a
/// FIFO or character device).
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), FileError> {
    let mut f = AtomicFile::create(path)?;
    f.write_bytes(bytes)?;
    f.commit()
}

/// A tidy CSV table: a header with units, then rows of numbers.
#[derive(Debug, Clone, Default)]
pub struct Table {
    /// Column names, each with its unit, e.g. `frequency_hz`, `h33_re_m_per_n`.
    pub columns: Vec<String>,
    /// Rows, each as long as `columns`.
    pub rows: Vec<Vec<f64>>,
}

impl Table {
    /// CSV text (comma separated, full-precision numbers).
    pub fn to_csv(&self) -> String {
        let mut out = self.header();
        for r in &self.rows {
            out.push_str(&Self::row(r));
        }
        out
    }

    /// The header line, with its newline.
    pub fn header(&self) -> String {
        let mut h = self.columns.join(",");
        h.push('\n');
        h
    }

    /// One data line (numbers in `{:e}` form, shortest round trip), with its newline: the
    /// lines of [`Table::to_csv`], for writers that stream rows.
    pub fn row(values: &[f64]) -> String {
        let mut line = values
            .iter()
            .map(|v| format!("{v:e}"))
            .collect::<Vec<_>>()
            .join(",");
        line.push('\n');
        line
    }
}

#[cfg(test)]
mod tests;
