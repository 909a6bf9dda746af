//! `suite.json`: what a generated suite holds. One entry per problem: its family, the
//! family's size (how tight its passage is, 0 loosest to 1 tightest), its index in the
//! family, the seed that made it and its scene file, relative to the suite's folder.

use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// The manifest's file name inside a suite's folder.
pub const MANIFEST_FILE: &str = "suite.json";

/// The version this code writes and reads.
pub const MANIFEST_VERSION: u32 = 1;

/// A suite: its problems, in the order they were generated.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Manifest {
    /// `MANIFEST_VERSION`.
    pub version: u32,
    /// The suite's seed: every problem's seed is derived from it.
    pub seed: u64,
    /// The problems.
    pub problems: Vec<SuiteProblem>,
}

/// One generated problem.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SuiteProblem {
    /// The family's name, e.g. `window` or `open_generic`.
    pub family: String,
    /// How tight the family's passage is, 0 (loosest) to 1 (tightest).
    pub size: f64,
    /// The problem's index in its family, from 0.
    pub index: usize,
    /// The seed its generator was given.
    pub seed: u64,
    /// Its scene file, relative to the suite's folder.
    pub file: PathBuf,
}

/// A manifest that cannot be read.
#[derive(Debug, thiserror::Error)]
pub enum ManifestError {
    /// The file could not be read.
    #[error("{path}: {source}")]
    Read {
        /// The manifest's path.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// The file is not a suite manifest.
    #[error("{path}: not a suite manifest: {source}")]
    Json {
        /// The manifest's path.
        path: PathBuf,
        /// Why.
        source: serde_json::Error,
    },
    /// A version this code does not read.
    #[error(
        "{path}: suite manifest version {found}; this flycrane reads version {MANIFEST_VERSION}"
    )]
    Version {
        /// The manifest's path.
        path: PathBuf,
        /// The version found.
        found: u32,
    },
}

impl Manifest {
    /// The manifest in the suite folder `dir` (`dir/suite.json`).
    pub fn read(dir: &Path) -> Result<Self, ManifestError> {
        let path = dir.join(MANIFEST_FILE);
        let text = std::fs::read_to_string(&path).map_err(|source| ManifestError::Read {
            path: path.clone(),
            source,
        })?;
        Self::parse(&text, &path)
    }

    /// The manifest in `text`, read from `path` (named in errors).
    pub fn parse(text: &str, path: &Path) -> Result<Self, ManifestError> {
        let manifest: Manifest =
            serde_json::from_str(text).map_err(|source| ManifestError::Json {
                path: path.to_path_buf(),
                source,
            })?;
        if manifest.version != MANIFEST_VERSION {
            return Err(ManifestError::Version {
                path: path.to_path_buf(),
                found: manifest.version,
            });
        }
        Ok(manifest)
    }

    /// The manifest as the JSON `suite.json` holds.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_default() + "\n"
    }

    /// The families, in the order their first problems appear.
    pub fn families(&self) -> Vec<&str> {
        let mut names: Vec<&str> = Vec::new();
        for p in &self.problems {
            if !names.contains(&p.family.as_str()) {
                names.push(&p.family);
            }
        }
        names
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_manifest_reads_back_and_lists_its_families_in_order() {
        let problem = |family: &str, index| SuiteProblem {
            family: family.into(),
            size: 0.5,
            index,
            seed: 7 + index as u64,
            file: PathBuf::from(format!("{family}/{family}-{index:03}.toml")),
        };
        let m = Manifest {
            version: MANIFEST_VERSION,
            seed: 1,
            problems: vec![
                problem("window", 0),
                problem("open", 0),
                problem("window", 1),
            ],
        };
        let back = Manifest::parse(&m.to_json(), Path::new("suite.json")).unwrap();
        assert_eq!(back, m);
        assert_eq!(back.families(), ["window", "open"]);
    }

    #[test]
    fn another_version_is_refused_by_name() {
        let text = r#"{"version": 9, "seed": 1, "problems": []}"#;
        let e = Manifest::parse(text, Path::new("x/suite.json")).unwrap_err();
        assert!(e.to_string().contains("x/suite.json") && e.to_string().contains("version 9"));
    }
}
