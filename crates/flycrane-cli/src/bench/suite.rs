//! Where a benchmark's scenes come from: the scene files given (or the built-in scene), or,
//! with `--suite DIR`, the problems the suite's manifest (`DIR/suite.json`) lists, each with
//! its family and named by its file (`window-003`), so that its rows, figures and OMPL
//! experiment are told apart from its family's other problems.

use crate::BenchArgs;
use anyhow::{Result, bail};
use flycrane_core::suite::{MANIFEST_FILE, Manifest};
use std::path::{Path, PathBuf};

/// One scene of a benchmark, before it is read.
pub struct Source {
    /// Its file (`None`: the built-in scene).
    pub path: Option<PathBuf>,
    /// Its family, for a suite's problem.
    pub family: Option<String>,
    /// The name the reports give it, for a suite's problem; else the scene's own.
    pub name: Option<String>,
}

/// The scenes `args` name: `--suite`'s problems, the scene files, or the built-in scene.
pub fn sources(args: &BenchArgs) -> Result<Vec<Source>> {
    if let Some(dir) = &args.suite {
        return problems(dir);
    }
    if args.scenes.is_empty() {
        return Ok(vec![Source {
            path: None,
            family: None,
            name: None,
        }]);
    }
    Ok(args
        .scenes
        .iter()
        .map(|p| Source {
            path: Some(p.clone()),
            family: None,
            name: None,
        })
        .collect())
}

/// The problems of the suite in `dir`, each file checked to be there.
fn problems(dir: &Path) -> Result<Vec<Source>> {
    let manifest = Manifest::read(dir)?;
    let listed = dir.join(MANIFEST_FILE);
    if manifest.problems.is_empty() {
        bail!("{}: the suite lists no problems", listed.display());
    }
    let mut out = Vec::new();
    for (k, p) in manifest.problems.iter().enumerate() {
        let file = dir.join(&p.file);
        if !file.is_file() {
            bail!(
                "{}: problem {} ({} {}) is {}, which is missing",
                listed.display(),
                k + 1,
                p.family,
                p.index,
                file.display()
            );
        }
        let name = file.file_stem().map_or_else(
            || p.file.display().to_string(),
            |s| s.to_string_lossy().into_owned(),
        );
        out.push(Source {
            path: Some(file),
            family: Some(p.family.clone()),
            name: Some(name),
        });
    }
    Ok(out)
}
