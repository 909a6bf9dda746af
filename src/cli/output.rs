//! Output files written whole or not at all. A path is checked before the work that fills it
//! (so a bad `--out` fails at once) without creating anything; the file is then written to a
//! temporary file beside it and renamed into place. A failed or interrupted command leaves
//! no partial or empty file, and never replaces a good file with a bad one.

use anyhow::{Context, Result, bail};
use std::io::Write;
use std::path::{Path, PathBuf};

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
    pub fn check(path: &Path, flag: &'static str) -> Result<Self> {
        if path.is_dir() {
            bail!("argument {flag}: {} is a directory", path.display());
        }
        tempfile::NamedTempFile::new_in(folder(path))
            .with_context(|| format!("argument {flag}: cannot write {}", path.display()))?;
        Ok(Self {
            path: path.to_path_buf(),
            flag,
        })
    }

    /// The path.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Writes `bytes` whole: to a temporary file beside the path, then renamed into place.
    pub fn write(&self, bytes: &[u8]) -> Result<()> {
        let fail = || {
            format!(
                "argument {}: cannot write {}",
                self.flag,
                self.path.display()
            )
        };
        let mut tmp = temporary(folder(&self.path)).with_context(fail)?;
        tmp.write_all(bytes).with_context(fail)?;
        tmp.as_file().sync_all().with_context(fail)?;
        tmp.persist(&self.path)
            .map_err(|e| e.error)
            .with_context(fail)?;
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
pub fn write_whole(path: &Path, flag: &'static str, bytes: &[u8]) -> Result<()> {
    Output {
        path: path.to_path_buf(),
        flag,
    }
    .write(bytes)
}
