//! Whether a generated scene file is a valid problem, judged by the library as `flycrane
//! check` judges it: the text loads (through [`kinds::load_any_str`], every kind), without a
//! single warning, and its start and goal are valid (statically feasible, inside the
//! bounds, collision-free; for a cost map, inside the map and outside every obstacle).

use crate::kinds::{self, Kind, Visit};
use crate::scene::load::DiskAssets;
use std::path::PathBuf;

/// The costs of a valid problem's start and goal, or why it is not one (in words).
pub fn check_text(text: &str, file: &str) -> Result<[f64; 2], String> {
    // Generated scenes name no files: the folder is never read.
    let assets = DiskAssets {
        dir: PathBuf::new(),
    };
    let scene = kinds::load_any_str(text, file, None, &assets).map_err(|e| e.to_string())?;
    if let Some(w) = scene.warnings().first() {
        return Err(format!("a warning: {w}"));
    }
    kinds::dispatch(scene, Ends).map_err(|e| e.to_string())?
}

/// The ends' verdicts.
struct Ends;

impl Visit for Ends {
    type Output = Result<[f64; 2], String>;

    fn visit<K: Kind>(self, problem: K) -> Self::Output {
        let ends = problem.ends();
        let mut costs = [0.0; 2];
        for (k, label) in ["start", "goal"].iter().enumerate() {
            let v = problem.verdict(&ends[k]);
            if !v.valid {
                return Err(format!(
                    "the {label} is invalid: {}",
                    v.violations.join("; ")
                ));
            }
            costs[k] = v.cost.unwrap_or(f64::NAN);
        }
        Ok(costs)
    }
}
