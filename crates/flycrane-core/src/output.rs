//! Output files written whole or not at all. A path is checked before the work that fills it
//! (so a bad `--out` fails at once) without creating anything; the file is then written to a
//! temporary file beside it and renamed into place. A failed or interrupted command leaves
//! no partial or empty file, and never replaces a good file with a bad one.

use std::io::Write;
use std::path::{Path, PathBuf};

/// An output file that cannot be written.
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    /// The path names a folder.
    #[error("argument {flag}: {} is a directory", path.display())]
    Folder {
        /// The argument that named it.
        flag: &'static str,
        /// The path.
        path: PathBuf,
    },
    /// The folder does not take the file, or writing failed.
    #[error("argument {flag}: cannot write {}: {error}", path.display())]
    Write {
        /// The argument that named it.
        flag: &'static str,
        /// The path.
        path: PathBuf,
        /// Why.
        error: std::io::Error,
    },
}

/// A file to be written later, its path checked now.
#[derive(Clone, Debug)]
pub struct Output {
    path: PathBuf,
    flag: &'static str,
}

/// The folder a file at `path` lands in.
fn folder(path: &Path) -> &Path {
    match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    }
}

impl Output {
    /// Checks that `path` (named by argument `flag`) can be written: not a folder, in a folder
    /// that takes a new file. Nothing is left behind.
    pub fn check(path: &Path, flag: &'static str) -> Result<Self, OutputError> {
        let out = Self {
            path: path.to_path_buf(),
            flag,
        };
        if path.is_dir() {
            return Err(OutputError::Folder {
                flag,
                path: out.path,
            });
        }
        temporary(folder(path)).map_err(|e| out.error(e))?;
        Ok(out)
    }

    fn error(&self, error: std::io::Error) -> OutputError {
        OutputError::Write {
            flag: self.flag,
            path: self.path.clone(),
            error,
        }
    }

    /// The path.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Writes `bytes` whole: to a temporary file beside the path, then renamed into place.
    pub fn write(&self, bytes: &[u8]) -> Result<(), OutputError> {
        let mut tmp = temporary(folder(&self.path)).map_err(|e| self.error(e))?;
        tmp.write_all(bytes).map_err(|e| self.error(e))?;
        tmp.as_file().sync_all().map_err(|e| self.error(e))?;
        tmp.persist(&self.path).map_err(|e| self.error(e.error))?;
        Ok(())
    }
}

/// A temporary file in `dir` that becomes a file as readable as one made by `File::create`
/// (a temporary file is private to its owner until then).
fn temporary(dir: &Path) -> std::io::Result<tempfile::NamedTempFile> {
    let mut builder = tempfile::Builder::new();
    builder.prefix(".flycrane-");
    #[cfg(unix)]
    builder.permissions(std::os::unix::fs::PermissionsExt::from_mode(0o644));
    builder.tempfile_in(dir)
}

/// Writes `bytes` to `path` whole (see [`Output::write`]).
pub fn write_whole(path: &Path, flag: &'static str, bytes: &[u8]) -> Result<(), OutputError> {
    Output {
        path: path.to_path_buf(),
        flag,
    }
    .write(bytes)
}
