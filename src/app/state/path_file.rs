//! A run's path as `plan`'s path JSON, and a saved path played back: the viewer and `plan`
//! speak the same file. Saving takes the path shown (smoothed when shown and ready) with the
//! run's numbers; loading puts a path in the first run for its playback, paused.

use super::ViewerState;
use crate::planner::Outcome;
use crate::planner::smoothing::Smoothing;
use crate::planning::{self, Job, PathFileError, PathReport, SceneCheck, SceneName};
use crate::problem::StateOf;
use crate::views::View;

impl<D: View> ViewerState<D> {
    /// Run `k`'s path as the path JSON `plan --out` writes, once it has one.
    pub fn path_report(&self, k: usize) -> Option<PathReport<D::Waypoint>> {
        let run = self.runs.get(k)?;
        let raw = run.raw_path()?.to_vec();
        let shown = run.path_shown(self.show_smoothed)?.to_vec();
        let mut job = Job::new(*self.side_settings(k), run.algorithm(), self.seed);
        if run.smoothed_path().is_none() || !self.show_smoothed {
            job.smoothing = Smoothing::None;
        }
        let stats = run.stats();
        let result = planning::Run {
            outcome: run.finished().unwrap_or(Outcome::Solved),
            time_s: stats.elapsed_s,
            smoothing_time_s: 0.0,
            nodes: stats.nodes,
            expansions: stats.expansions,
            counters: run.status().map(|s| s.counters).unwrap_or_default(),
            temperature: stats.temperatures.first().copied().unwrap_or(f64::NAN),
            raw_path: Some(raw),
            path: Some(shown),
            metrics: run.metrics().copied(),
            best_cost: run.best_cost(),
            first_solution: None,
            raw_metrics: None,
            first_smoothed: None,
            progress: run.progress().to_vec(),
            race: None,
        };
        Some(PathReport::new(self.domain.problem(), &job, &result))
    }

    /// Shows `path` (at least two states) as the first run's path, for its playback; the
    /// run's planner keeps its tree, and a path it finds later replaces this one.
    pub fn load_path(&mut self, path: Vec<StateOf<D>>) {
        if path.len() < 2 || self.runs.is_empty() {
            return;
        }
        self.runs[0].load_path(path);
        self.refresh_playback(0);
    }

    /// How the scene the path JSON `text` records compares with this one's: an error where
    /// it was planned on another scene, unless `force` (`planning::check_scene`).
    pub fn check_path_scene(&self, text: &str, force: bool) -> Result<SceneCheck, PathFileError> {
        planning::check_scene(self.domain.problem(), text, force)
    }

    /// This scene's name and file, as a path JSON records them.
    pub fn scene_name(&self) -> SceneName {
        SceneName::of(self.domain.problem())
    }

    /// Plays back the path in a path JSON `text` (`plan --out`'s or the viewer's own). A path
    /// with an invalid waypoint (edited, or for another scene) is still played back, and the
    /// first such waypoint is named, with why, in the notice and the answer.
    pub fn load_path_json(&mut self, text: &str) -> Result<Option<String>, PathFileError> {
        let path = planning::read_path(self.domain.problem(), text)?;
        let invalid = path.iter().enumerate().find_map(|(k, s)| {
            let v = self.domain.verdict(s);
            (!v.valid).then(|| {
                format!(
                    "waypoint {} of {} is invalid for this scene: {}",
                    k + 1,
                    path.len(),
                    v.violations.join("; ")
                )
            })
        });
        self.load_path(path);
        if let Some(why) = &invalid {
            self.notice = Some(why.clone());
        }
        Ok(invalid)
    }
}
