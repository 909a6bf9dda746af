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
    /// The folder it would go into does not exist.
    #[error("argument {flag}: cannot write {}: the folder {} does not exist", path.display(), folder.display())]
    NoFolder {
        /// The argument that named it.
        flag: &'static str,
        /// The path.
        path: PathBuf,
        /// The missing folder.
        folder: PathBuf,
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
        out.folder_exists()?;
        temporary(folder(path)).map_err(|e| out.error(e))?;
        Ok(out)
    }

    /// An error where the path's folder does not exist.
    fn folder_exists(&self) -> Result<(), OutputError> {
        let dir = folder(&self.path);
        if dir.is_dir() {
            return Ok(());
        }
        Err(OutputError::NoFolder {
            flag: self.flag,
            path: self.path.clone(),
            folder: dir.to_path_buf(),
        })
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
        self.folder_exists()?;
        let mut tmp = temporary(folder(&self.path)).map_err(|e| self.error(e))?;
        tmp.write_all(bytes).map_err(|e| self.error(e))?;
        tmp.as_file().sync_all().map_err(|e| self.error(e))?;
        tmp.persist(&self.path)
            .map_err(|e| self.error(plain(e.error)))?;
        Ok(())
    }
}

/// A temporary file in `dir` that becomes a file as readable as one made by `File::create`
/// (0666 less the user's umask; a temporary file is private to its owner until then): what a file written whole is
/// written to before it is renamed into place (`persist`). Its errors do not name the
/// temporary file, which the user never asked for.
pub fn temporary(dir: &Path) -> std::io::Result<tempfile::NamedTempFile> {
    let mut builder = tempfile::Builder::new();
    builder.prefix(".flycrane-");
    #[cfg(unix)]
    // 0666 less the umask, as `open(2)` applies it: what `File::create` would give.
    builder.permissions(std::os::unix::fs::PermissionsExt::from_mode(0o666));
    builder.tempfile_in(dir).map_err(plain)
}

/// `e` without the temporary file's path that `tempfile` adds to its errors.
fn plain(e: std::io::Error) -> std::io::Error {
    std::io::Error::from(e.kind())
}

/// Writes `bytes` to `path` whole (see [`Output::write`]).
pub fn write_whole(path: &Path, flag: &'static str, bytes: &[u8]) -> Result<(), OutputError> {
    Output {
        path: path.to_path_buf(),
        flag,
    }
    .write(bytes)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_missing_folder_is_named_and_the_temporary_file_is_not() {
        let dir = tempfile::tempdir().expect("a temporary folder");
        let path = dir.path().join("nodir").join("p.json");
        let e = Output::check(&path, "--out").expect_err("no such folder");
        let text = e.to_string();
        assert!(
            text.contains("the folder") && text.contains("does not exist"),
            "{text}"
        );
        assert!(!text.contains(".flycrane-"), "{text}");
        let e = write_whole(&path, "--out", b"{}").expect_err("no such folder");
        assert!(matches!(e, OutputError::NoFolder { .. }), "{e}");
    }

    #[cfg(unix)]
    #[test]
    fn a_file_written_whole_has_the_mode_the_umask_gives() {
        use std::os::unix::fs::PermissionsExt;
        let dir = tempfile::tempdir().expect("a temporary folder");
        let path = dir.path().join("p.json");
        write_whole(&path, "--out", b"{}").expect("written");
        let mode = |p: &Path| std::fs::metadata(p).expect("the file").permissions().mode() & 0o777;
        let plain = dir.path().join("plain");
        std::fs::File::create(&plain).expect("a plain file");
        assert_eq!(mode(&path), mode(&plain), "as File::create makes it");
    }
}
