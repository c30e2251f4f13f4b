//! A command's output files, written safely (docs/design.md §17.5). [`Outputs`] checks every
//! output path before any work: it must name a file (not a directory) in an existing, writable
//! directory, carry an extension its writer knows when the writer chooses the format by it, and
//! be neither one of the command's inputs nor another of its outputs — compared by canonical
//! path and, for existing files, by (device, inode), so another spelling or a hard link of an
//! input counts as the input. [`write_atomic`] and [`replace_with`] write into a temporary file
//! in the destination's directory, sync it and rename it over the destination: a failure leaves
//! the old file (or none), never a truncated one, and the temporary file is removed.
//!
//! Entry points: [`Outputs`], [`write_atomic`], [`replace_with`].

use octoslam::{Error, Result};
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

/// Identity of an existing file: canonical path and, on Unix, (device, inode).
#[derive(Debug, Clone, PartialEq, Eq)]
struct FileId {
    canonical: PathBuf,
    dev_ino: Option<(u64, u64)>,
}

fn dev_ino(meta: &std::fs::Metadata) -> Option<(u64, u64)> {
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        Some((meta.dev(), meta.ino()))
    }
    #[cfg(not(unix))]
    {
        let _ = meta;
        None
    }
}

/// The identity `path` has or will have once written: the canonical path of the file or, for a
/// file not yet there, of its directory joined with its name.
fn identity(path: &Path) -> Result<FileId> {
    if let Ok(meta) = std::fs::metadata(path) {
        let canonical = path.canonicalize().map_err(|e| io_error(path, e))?;
        return Ok(FileId {
            canonical,
            dev_ino: dev_ino(&meta),
        });
    }
    let name = path
        .file_name()
        .ok_or_else(|| Error::invalid(format!("{}: not a file name", path.display())))?;
    let dir = parent_dir(path);
    let canonical = dir
        .canonicalize()
        .map_err(|e| io_error(&dir, e))?
        .join(name);
    Ok(FileId {
        canonical,
        dev_ino: None,
    })
}

fn same_file(a: &FileId, b: &FileId) -> bool {
    a.canonical == b.canonical || (a.dev_ino.is_some() && a.dev_ino == b.dev_ino)
}

/// The directory a file path lies in (`.` for a bare name).
fn parent_dir(path: &Path) -> PathBuf {
    match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

/// An I/O error naming `path`.
pub(crate) fn io_error(path: &Path, e: std::io::Error) -> Error {
    Error::Io(std::io::Error::new(
        e.kind(),
        format!("{}: {e}", path.display()),
    ))
}

/// The inputs and the outputs of one command, checked against each other.
#[derive(Debug, Default)]
pub struct Outputs {
    inputs: Vec<(PathBuf, FileId)>,
    outputs: Vec<(PathBuf, FileId)>,
}

impl Outputs {
    /// The command's inputs; those that do not exist are left to their reader to report.
    pub fn new<P: AsRef<Path>>(inputs: &[P]) -> Self {
        let inputs = inputs
            .iter()
            .filter_map(|p| {
                let p = p.as_ref();
                std::fs::metadata(p).ok()?;
                identity(p).ok().map(|id| (p.to_path_buf(), id))
            })
            .collect();
        Outputs {
            inputs,
            outputs: Vec::new(),
        }
    }

    /// Checks one output path; `extensions` (lowercase, without the dot) are the ones its
    /// writer knows, empty = any.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] for an unknown extension, a directory, an input or a repeated
    /// output; [`Error::Io`] when the directory is missing or not writable.
    pub fn add(&mut self, path: &Path, extensions: &[&str]) -> Result<()> {
        check_extension(path, extensions)?;
        if path.is_dir() {
            return Err(Error::invalid(format!(
                "{}: is a directory",
                path.display()
            )));
        }
        check_writable_dir(&parent_dir(path))?;
        let id = identity(path)?;
        if let Some((input, _)) = self.inputs.iter().find(|(_, i)| same_file(i, &id)) {
            return Err(Error::invalid(format!(
                "output {} is the input {}: refusing to write over an input",
                path.display(),
                input.display()
            )));
        }
        if let Some((other, _)) = self.outputs.iter().find(|(_, o)| same_file(o, &id)) {
            return Err(Error::invalid(format!(
                "output {} is also output {}",
                path.display(),
                other.display()
            )));
        }
        self.outputs.push((path.to_path_buf(), id));
        Ok(())
    }
}

fn check_extension(path: &Path, extensions: &[&str]) -> Result<()> {
    if extensions.is_empty() {
        return Ok(());
    }
    let ext = path
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase());
    if ext.as_deref().is_some_and(|e| extensions.contains(&e)) {
        return Ok(());
    }
    let known: Vec<String> = extensions.iter().map(|e| format!(".{e}")).collect();
    Err(Error::invalid(format!(
        "{}: unknown extension (expected {})",
        path.display(),
        known.join(" or ")
    )))
}

/// Proves `dir` writable by creating (and removing) a file in it.
fn check_writable_dir(dir: &Path) -> Result<()> {
    if !dir.is_dir() {
        let e = std::io::Error::new(std::io::ErrorKind::NotFound, "no such directory");
        return Err(io_error(dir, e));
    }
    let probe = temp_path(&dir.join("probe"));
    File::create_new(&probe).map_err(|e| io_error(dir, e))?;
    let _ = std::fs::remove_file(&probe);
    Ok(())
}

/// `DIR/.NAME.PID-N.tmp.EXT`: unique, hidden, in the destination's directory, and with the
/// destination's extension (for writers that choose the format by it).
fn temp_path(path: &Path) -> PathBuf {
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    let n = COUNTER.fetch_add(1, Ordering::Relaxed);
    let name = path.file_name().unwrap_or_default().to_string_lossy();
    let ext = path
        .extension()
        .map(|e| format!(".{}", e.to_string_lossy()))
        .unwrap_or_default();
    let tmp = format!(".{name}.{}-{n}.tmp{ext}", std::process::id());
    parent_dir(path).join(tmp)
}

/// Calls `write` with a temporary path in `path`'s directory, then renames that file to `path`;
/// on any error the temporary file is removed and `path` is untouched.
///
/// # Errors
/// What `write` returns; [`Error::Io`] (naming `path`) when the rename fails.
pub fn replace_with(path: &Path, write: impl FnOnce(&Path) -> Result<()>) -> Result<()> {
    let tmp = temp_path(path);
    let result = write(&tmp).and_then(|()| {
        File::open(&tmp)
            .and_then(|f| f.sync_all())
            .and_then(|()| std::fs::rename(&tmp, path))
            .map_err(|e| io_error(path, e))
    });
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result
}

/// Writes `path` atomically through a buffered writer handed to `write`.
///
/// # Errors
/// What `write` returns; [`Error::Io`] (naming `path`) when the file cannot be created,
/// flushed or renamed.
pub fn write_atomic(
    path: &Path,
    write: impl FnOnce(&mut BufWriter<File>) -> Result<()>,
) -> Result<()> {
    replace_with(path, |tmp| {
        let file = File::create_new(tmp).map_err(|e| io_error(path, e))?;
        let mut out = BufWriter::new(file);
        write(&mut out)?;
        out.flush().map_err(|e| io_error(path, e))
    })
}

#[cfg(test)]
#[path = "output_tests.rs"]
mod tests;
