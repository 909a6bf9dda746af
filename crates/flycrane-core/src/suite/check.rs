//! Whether a generated scene file is a valid problem, judged by the library as `flycrane
//! check` judges it: the text loads (through [`kinds::load_any_str`], every kind), without a
//! single warning, and its start and goal are valid (statically feasible, inside the
//! bounds, collision-free; for a cost map, inside the map and outside every obstacle).

use crate::kinds::{self, Kind, KindError, Visit};
use crate::scene::SceneError;
use crate::scene::load::DiskAssets;
use std::path::PathBuf;

/// Why a generated text is no valid problem.
#[derive(Debug, thiserror::Error)]
pub enum CheckError {
    /// It does not load.
    #[error(transparent)]
    Load(#[from] SceneError),
    /// It loads with a warning.
    #[error("a warning: {0}")]
    Warning(SceneError),
    /// It loads but is no problem.
    #[error(transparent)]
    Kind(#[from] KindError),
    /// Its start or goal is invalid.
    #[error("the {end} is invalid: {}", reasons.join("; "))]
    End {
        /// `start` or `goal`.
        end: &'static str,
        /// What it violates.
        reasons: Vec<String>,
    },
}

/// The costs of a valid problem's start and goal, or why it is not one.
pub fn check_text(text: &str, file: &str) -> Result<[f64; 2], CheckError> {
    // Generated scenes name no files: the folder is never read.
    let assets = DiskAssets {
        dir: PathBuf::new(),
    };
    let scene = kinds::load_any_str(text, file, None, &assets)?;
    if let Some(w) = scene.warnings().first() {
        return Err(CheckError::Warning(w.clone()));
    }
    kinds::dispatch(scene, Ends)?
}

/// The ends' verdicts.
struct Ends;

impl Visit for Ends {
    type Output = Result<[f64; 2], CheckError>;

    fn visit<K: Kind>(self, problem: K) -> Self::Output {
        let ends = problem.ends();
        let mut costs = [0.0; 2];
        for (k, label) in ["start", "goal"].into_iter().enumerate() {
            let v = problem.verdict(&ends[k]);
            if !v.valid {
                return Err(CheckError::End {
                    end: label,
                    reasons: v.violations,
                });
            }
            costs[k] = v.cost.unwrap_or(f64::NAN);
        }
        Ok(costs)
    }
}
