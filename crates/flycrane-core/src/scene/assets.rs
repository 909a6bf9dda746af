//! Where the files a scene names (meshes, height-field pictures) come from: the disk beside
//! the scene file, or the binary for the built-in scenes.

use std::path::{Path, PathBuf};

/// A file a scene names that cannot be read.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("cannot read {path}: {why}")]
pub struct AssetError {
    /// Where it was looked for.
    pub path: String,
    /// Why not.
    pub why: String,
}

/// Where a scene's mesh files come from: the disk beside the scene file, or the binary.
pub trait AssetSource {
    /// The text of the file at `relative` (as written in the scene), or why it cannot be read.
    fn read(&self, relative: &str) -> Result<String, AssetError>;

    /// The bytes of the file at `relative` (a picture), or why it cannot be read. By default
    /// the text [`AssetSource::read`] gives.
    fn read_bytes(&self, relative: &str) -> Result<Vec<u8>, AssetError> {
        self.read(relative).map(String::into_bytes)
    }
}

/// Files on disk, relative to the scene file's folder.
pub struct DiskAssets {
    /// The scene file's folder.
    pub dir: PathBuf,
}

impl AssetSource for DiskAssets {
    fn read(&self, relative: &str) -> Result<String, AssetError> {
        let path = self.dir.join(relative);
        std::fs::read_to_string(&path).map_err(|e| asset_error(&path, e))
    }

    fn read_bytes(&self, relative: &str) -> Result<Vec<u8>, AssetError> {
        let path = self.dir.join(relative);
        std::fs::read(&path).map_err(|e| asset_error(&path, e))
    }
}

/// `e` reading `path` as an [`AssetError`].
fn asset_error(path: &Path, e: std::io::Error) -> AssetError {
    AssetError {
        path: path.display().to_string(),
        why: e.to_string(),
    }
}
