//! The suite's folder, the one place the suite writes: `DIR/suite.json` (the
//! [`Manifest`]), `DIR/<family>/<family>-<index:03>.toml` per problem and, after a check
//! by planning, `DIR/verify.json`. A folder that holds anything is refused unless forced;
//! forced, the suite's own files from before (`verify.json`, problem files of a family) are
//! removed first, so that the folder holds one suite.

use super::SuiteError;
use super::families::names;
use super::generate::GeneratedProblem;
use super::manifest::{MANIFEST_FILE, MANIFEST_VERSION, Manifest};
use super::verify::{VERIFY_FILE, VerifyReport};
use std::path::Path;

/// Writes `problems` and their manifest (suite seed `seed`) into `dir`, created if missing;
/// refused where `dir` holds anything, unless `force`.
pub fn write_suite(
    dir: &Path,
    seed: u64,
    problems: &[GeneratedProblem],
    force: bool,
) -> Result<Manifest, SuiteError> {
    prepare(dir, force)?;
    for p in problems {
        let path = dir.join(&p.entry.file);
        if let Some(parent) = path.parent() {
            std::fs::create_dir_all(parent).map_err(|e| io(parent, e))?;
        }
        std::fs::write(&path, &p.text).map_err(|e| io(&path, e))?;
    }
    let manifest = Manifest {
        version: MANIFEST_VERSION,
        seed,
        problems: problems.iter().map(|p| p.entry.clone()).collect(),
    };
    let path = dir.join(MANIFEST_FILE);
    std::fs::write(&path, manifest.to_json()).map_err(|e| io(&path, e))?;
    Ok(manifest)
}

/// Writes `report` as `dir/verify.json`.
pub fn write_verify(dir: &Path, report: &VerifyReport) -> Result<(), SuiteError> {
    let path = dir.join(VERIFY_FILE);
    let text = serde_json::to_string_pretty(report).unwrap_or_default() + "\n";
    std::fs::write(&path, text).map_err(|e| io(&path, e))
}

/// Makes `dir` ready: created where missing; refused where not empty, unless `force`, which
/// removes the files an earlier suite wrote there.
fn prepare(dir: &Path, force: bool) -> Result<(), SuiteError> {
    if dir.exists() && !dir.is_dir() {
        return Err(SuiteError::NotAFolder {
            dir: dir.to_path_buf(),
        });
    }
    if dir.is_dir() {
        let mut entries = std::fs::read_dir(dir).map_err(|e| io(dir, e))?;
        if entries.next().is_some() {
            if !force {
                return Err(SuiteError::NotEmpty {
                    dir: dir.to_path_buf(),
                });
            }
            remove_old_suite(dir)?;
        }
    }
    std::fs::create_dir_all(dir).map_err(|e| io(dir, e))
}

/// Removes `verify.json`, `suite.json` and every `<family>/<family>-NNN.toml` in `dir`.
fn remove_old_suite(dir: &Path) -> Result<(), SuiteError> {
    for file in [VERIFY_FILE, MANIFEST_FILE] {
        let path = dir.join(file);
        if path.is_file() {
            std::fs::remove_file(&path).map_err(|e| io(&path, e))?;
        }
    }
    for family in names() {
        let folder = dir.join(family);
        let Ok(entries) = std::fs::read_dir(&folder) else {
            continue;
        };
        for entry in entries.flatten() {
            let name = entry.file_name().to_string_lossy().into_owned();
            if is_problem_file(family, &name) {
                let path = entry.path();
                std::fs::remove_file(&path).map_err(|e| io(&path, e))?;
            }
        }
    }
    Ok(())
}

/// Whether `name` is a problem file of `family` (`window-003.toml`).
fn is_problem_file(family: &str, name: &str) -> bool {
    name.strip_prefix(family)
        .and_then(|rest| rest.strip_prefix('-'))
        .and_then(|rest| rest.strip_suffix(".toml"))
        .is_some_and(|n| !n.is_empty() && n.bytes().all(|b| b.is_ascii_digit()))
}

fn io(path: &Path, source: std::io::Error) -> SuiteError {
    SuiteError::Io {
        path: path.to_path_buf(),
        source,
    }
}

#[cfg(test)]
mod tests {
    use super::is_problem_file;

    #[test]
    fn problem_files_are_told_by_name() {
        assert!(is_problem_file("window", "window-003.toml"));
        assert!(is_problem_file("window", "window-1234.toml"));
        assert!(!is_problem_file("window", "window-003.toml.bak"));
        assert!(!is_problem_file("window", "window-.toml"));
        assert!(!is_problem_file("window", "notes.toml"));
    }
}
