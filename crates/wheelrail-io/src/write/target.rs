//! What an output path is, decided before anything is written (module documentation of
//! [`crate::write`]).

use std::io::ErrorKind;
use std::path::{Path, PathBuf};

use super::FileError;

/// Most symbolic links followed for one target (as Linux's `ELOOP` limit).
const MAX_LINKS: usize = 40;

/// How a target is written.
#[derive(Debug)]
pub enum Target {
    /// A new path or an existing writable regular file, written atomically at `dest`
    /// (the target with its symbolic links followed).
    Regular {
        /// Where the file goes (symbolic links followed).
        dest: PathBuf,
        /// The permissions of the file being replaced, if any.
        permissions: Option<std::fs::Permissions>,
    },
    /// An existing FIFO or character device, written directly.
    Special(PathBuf),
}

fn refused(path: &Path, kind: ErrorKind, why: &str) -> FileError {
    FileError {
        op: "write",
        path: path.to_path_buf(),
        source: std::io::Error::new(kind, why.to_string()),
    }
}

impl Target {
    /// Classify `path` (symbolic links followed): a regular file (new or existing and
    /// writable), a FIFO or character device, or an error naming the path for a
    /// directory, a read-only file, a block device or a socket.
    pub fn of(path: &Path) -> Result<Target, FileError> {
        let dest = resolve_links(path)?;
        let meta = match std::fs::metadata(&dest) {
            Err(e) if e.kind() == ErrorKind::NotFound => {
                return Ok(Target::Regular {
                    dest,
                    permissions: None,
                })
            }
            // e.g. a parent that is a file: `afile/x.csv` (ENOTDIR); reported by the
            // directory creation, which names the culprit
            Err(e) if e.kind() == ErrorKind::NotADirectory => {
                return Ok(Target::Regular {
                    dest,
                    permissions: None,
                })
            }
            Err(e) => return Err(FileError::of("inspect", path)(e)),
            Ok(m) => m,
        };
        let ft = meta.file_type();
        if ft.is_dir() {
            return Err(refused(
                path,
                ErrorKind::IsADirectory,
                "it is a directory; give the name of a file (e.g. DIR/out.csv)",
            ));
        }
        if ft.is_file() {
            if meta.permissions().readonly() {
                return Err(refused(
                    path,
                    ErrorKind::PermissionDenied,
                    "the file is read-only; wheelrail does not replace a protected file (make it writable or remove it)",
                ));
            }
            return Ok(Target::Regular {
                dest,
                permissions: Some(meta.permissions()),
            });
        }
        #[cfg(unix)]
        {
            use std::os::unix::fs::FileTypeExt;
            if ft.is_fifo() || ft.is_char_device() {
                return Ok(Target::Special(dest));
            }
            if ft.is_block_device() {
                return Err(refused(
                    path,
                    ErrorKind::InvalidInput,
                    "it is a block device; wheelrail writes regular files, FIFOs and character devices only",
                ));
            }
            if ft.is_socket() {
                return Err(refused(
                    path,
                    ErrorKind::InvalidInput,
                    "it is a socket; wheelrail writes regular files, FIFOs and character devices only",
                ));
            }
        }
        Err(refused(
            path,
            ErrorKind::InvalidInput,
            "it is not a regular file; wheelrail writes regular files, FIFOs and character devices only",
        ))
    }
}

/// `path` with its symbolic links followed (the last component, repeatedly; a relative
/// link is taken from the link's directory). A path that is not a link, or does not
/// exist, is returned as it is.
pub fn resolve_links(path: &Path) -> Result<PathBuf, FileError> {
    let mut p = path.to_path_buf();
    for _ in 0..MAX_LINKS {
        match std::fs::symlink_metadata(&p) {
            Ok(m) if m.file_type().is_symlink() => {
                let t = std::fs::read_link(&p).map_err(FileError::of("read the link", &p))?;
                p = if t.is_absolute() {
                    t
                } else {
                    p.parent().unwrap_or(Path::new("")).join(t)
                };
            }
            _ => return Ok(p),
        }
    }
    Err(FileError {
        op: "follow the links of",
        path: path.to_path_buf(),
        source: std::io::Error::other(format!("more than {MAX_LINKS} levels of symbolic links")),
    })
}

/// Create a directory and its parents; an error names the directory and, when a part of
/// the path exists but is not a directory, that part: `cannot create directory
/// `afile/x`: `afile` exists and is not a directory`.
pub fn create_dir_all(dir: &Path) -> Result<(), FileError> {
    let Err(e) = std::fs::create_dir_all(dir) else {
        return Ok(());
    };
    // the nearest existing ancestor (the directory itself included)
    for a in dir.ancestors().filter(|a| !a.as_os_str().is_empty()) {
        if let Ok(m) = std::fs::metadata(a) {
            if !m.is_dir() {
                return Err(FileError {
                    op: "create directory",
                    path: dir.to_path_buf(),
                    source: std::io::Error::new(
                        ErrorKind::NotADirectory,
                        format!("`{}` exists and is not a directory", a.display()),
                    ),
                });
            }
            break;
        }
    }
    Err(FileError::of("create directory", dir)(e))
}
