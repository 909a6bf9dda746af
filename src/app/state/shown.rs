//! What the viewer shows of its runs: the first run's tree, status, path and statistics (the
//! only run outside compare mode), each run's path (smoothed or raw) with its playback and
//! the configuration shown along it, the camera's fit, and each run's frame for the renderer.
//! The viewer's state ([`super`]) owns the runs; this is its reading side, with the
//! playback's controls.

use super::{PlannerRun, Playback, Stats, ViewerState, algorithm_title};
use crate::planner::Outcome;
use crate::planner::worker::Status;
use crate::problem::StateOf;
use crate::render::FrameDesc;
use crate::views::View;
use crate::views::{Moment, StepPoints, TreeSegments};

impl<D: View> ViewerState<D> {
    /// Run `k`'s playback of the path it shows, keeping the shared place along the paths.
    pub(super) fn refresh_playback(&mut self, k: usize) {
        let place = self
            .runs
            .iter()
            .find_map(PlannerRun::playback)
            .map_or((0.5, false), |p| (p.fraction, p.playing));
        let resolution = self.side_settings(k).params.edge_resolution;
        self.runs[k].show_path(&self.domain, resolution, self.show_smoothed, place);
    }

    /// Whether the smoothed paths (once there are) are shown instead of the raw ones.
    pub fn shows_smoothed(&self) -> bool {
        self.show_smoothed
    }

    /// Shows the smoothed paths (when ready) or the raw ones.
    pub fn set_show_smoothed(&mut self, smoothed: bool) {
        if self.show_smoothed != smoothed {
            self.show_smoothed = smoothed;
            for k in 0..self.runs.len() {
                self.refresh_playback(k);
            }
        }
    }

    /// The first run (the only one outside compare mode).
    fn primary(&self) -> &PlannerRun<D> {
        &self.runs[0]
    }

    /// The first run's raw path.
    pub fn raw_path(&self) -> Option<&[StateOf<D>]> {
        self.primary().raw_path()
    }

    /// The first run's smoothed path, once its thread is done.
    pub fn smoothed_path(&self) -> Option<&[StateOf<D>]> {
        self.primary().smoothed_path()
    }

    /// The first run's nodes received so far.
    pub fn nodes_drawn(&self) -> usize {
        self.primary().nodes_drawn()
    }

    /// The first run's drawn tree.
    pub fn tree(&self) -> &TreeSegments {
        self.primary().tree()
    }

    /// The first run's latest status.
    pub fn status(&self) -> Option<&Status> {
        self.primary().status()
    }

    /// How the first run's search ended, once it has.
    pub fn finished(&self) -> Option<Outcome> {
        self.primary().finished()
    }

    /// The first run's outcome in words.
    pub fn outcome_text(&self) -> Option<String> {
        self.primary().outcome_text()
    }

    /// The first run's path shown: smoothed once ready (unless the raw one is asked for),
    /// else raw.
    pub fn path(&self) -> Option<&[StateOf<D>]> {
        self.primary().path_shown(self.show_smoothed)
    }

    /// Run `k`'s path shown.
    pub fn path_of(&self, k: usize) -> Option<&[StateOf<D>]> {
        self.runs.get(k)?.path_shown(self.show_smoothed)
    }

    /// The first run's playback.
    pub fn playback(&self) -> Option<&Playback> {
        self.primary().playback()
    }

    /// Moves every shown configuration to `fraction` (0..=1) of its path's length.
    pub fn set_playback(&mut self, fraction: f64) {
        for p in self.runs.iter_mut().filter_map(PlannerRun::playback_mut) {
            p.seek(fraction);
        }
    }

    /// Plays (from the start when at the end) or pauses the playbacks.
    pub fn toggle_playback(&mut self) {
        for p in self.runs.iter_mut().filter_map(PlannerRun::playback_mut) {
            p.toggle();
        }
    }

    /// Advances playing playbacks by `dt_s` seconds (each stops at its path's end).
    pub fn advance_playback(&mut self, dt_s: f64) {
        for p in self.runs.iter_mut().filter_map(PlannerRun::playback_mut) {
            p.advance(dt_s);
        }
    }

    /// Whether a playback is moving.
    pub fn is_playing(&self) -> bool {
        self.runs
            .iter()
            .any(|r| r.playback().is_some_and(|p| p.playing))
    }

    /// The configuration the first run's crane is drawn at: the playback's place on its
    /// path, else the start.
    pub fn shown_configuration(&self) -> StateOf<D> {
        self.shown_of(0)
    }

    /// Draws the first run's crane at `q` instead of its playback's place (`None`: the
    /// playback's again).
    pub fn set_shown_override(&mut self, q: Option<StateOf<D>>) {
        self.shown_override = q;
    }

    /// Run `k`'s shown configuration (the first run's override, where one is set).
    pub fn shown_of(&self, k: usize) -> StateOf<D> {
        if let (0, Some(q)) = (k, &self.shown_override) {
            return q.clone();
        }
        self.runs
            .get(k)
            .and_then(|r| r.shown(&self.domain, self.show_smoothed))
            .unwrap_or_else(|| self.ends[0].clone())
    }

    /// The first run's temperature history.
    pub fn temperature_history(&self) -> &[[f64; 2]] {
        self.primary().temperature_history()
    }

    /// The first run's live statistics.
    pub fn stats(&self) -> Stats {
        self.primary().stats()
    }

    /// Fits the camera to the scene at `aspect` (width / height).
    pub fn fit_camera(&mut self, aspect: f32) {
        let (min, max) = self.domain.view_box();
        self.camera.fit_box(min, max, aspect);
    }

    /// The first run's frame at `height_px` pixels tall (see [`Self::frame_of`]).
    pub fn frame(&self, height_px: u32, legend: bool) -> FrameDesc<'_> {
        self.frame_of(0, height_px, legend)
    }

    /// Run `k`'s frame at `height_px` pixels tall: the scene, its tree (as
    /// [`Self::tree_style`] says), its path and the crane at its shown configuration, the start
    /// and goal being planned between (red where invalid), with the overlay's legends when
    /// `legend`.
    pub fn frame_of(&self, k: usize, height_px: u32, legend: bool) -> FrameDesc<'_> {
        let k = k.min(self.runs.len() - 1);
        let run = &self.runs[k];
        let status = legend.then(|| {
            if self.compare {
                vec![format!(
                    "{} · seed {}",
                    algorithm_title(run.algorithm()),
                    self.seed
                )]
            } else {
                Vec::new()
            }
        });
        let path = run.path_shown(self.show_smoothed);
        let mut frame = self.domain.frame(&Moment {
            camera: self.camera,
            shown: Some(self.shown_of(k)),
            ends: [
                (&self.ends[0], self.end_violations[0].is_empty()),
                (&self.ends[1], self.end_violations[1].is_empty()),
            ],
            tree: Some(run.tree()),
            path,
            status,
            height_px,
            step: run.trace().map(|t| StepPoints {
                q_rand: t.q_rand.clone(),
                q_near: t.extension.q_near.clone(),
                q_new: t.extension.q_new.clone(),
            }),
            gauges: false,
        });
        let has_path = path.is_some_and(|p| !p.is_empty());
        self.tree_style.apply(&mut frame, has_path);
        frame
    }
}
