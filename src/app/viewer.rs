//! The viewer over any kind of scene: a [`ViewerState`] of the FlyCrane or of a 2-D cost map
//! (the teaching demos), and the one place
//! that opens a scene file of whatever kind and swaps the state for it. The window and the UI
//! hold a [`Viewer`]; everything below it is generic over the [`super::domain::Domain`].

use super::domain::{CostMapDomain, FlyCraneDomain};
use super::state::{ViewerError, ViewerState};
use crate::planner::Algorithm;
use crate::render::FrameDesc;
use crate::scene::costmap::CostMapScene;
use crate::scene::{Scene, SceneFile};
use std::path::Path;

/// The viewer's state, for the kind of scene open. (One lives per window, so the size of the
/// FlyCrane's variant costs nothing worth a box.)
#[allow(clippy::large_enum_variant)]
pub enum Viewer {
    /// A FlyCrane scene (the paper's 9-D problem).
    FlyCrane(ViewerState<FlyCraneDomain>),
    /// A 2-D cost map (`kind = "costmap"`).
    CostMap(ViewerState<CostMapDomain>),
}

/// Calls `$body` with `$s` bound to the state, whatever the kind of scene.
macro_rules! each {
    ($viewer:expr, $s:ident => $body:expr) => {
        match $viewer {
            Viewer::FlyCrane($s) => $body,
            Viewer::CostMap($s) => $body,
        }
    };
}

impl Viewer {
    /// The viewer on the FlyCrane `scene`, paused.
    pub fn flycrane(scene: Scene, algorithm: Algorithm, seed: u64) -> Result<Self, ViewerError> {
        ViewerState::new(scene, algorithm, seed).map(Viewer::FlyCrane)
    }

    /// The viewer on the cost map `scene`, paused.
    pub fn costmap(scene: CostMapScene, algorithm: Algorithm, seed: u64) -> Result<Self, String> {
        let domain = CostMapDomain::new(scene).map_err(|e| e.to_string())?;
        ViewerState::with_domain(domain, algorithm, seed)
            .map(Viewer::CostMap)
            .map_err(|e| e.to_string())
    }

    /// The viewer on a scene of either kind, paused.
    pub fn for_scene(scene: SceneFile, algorithm: Algorithm, seed: u64) -> Result<Self, String> {
        match scene {
            SceneFile::FlyCrane(s) => Self::flycrane(s, algorithm, seed).map_err(|e| e.to_string()),
            SceneFile::CostMap(s) => Self::costmap(s, algorithm, seed),
        }
    }

    /// The cost-map state, when a cost map is open.
    pub fn as_costmap(&self) -> Option<&ViewerState<CostMapDomain>> {
        match self {
            Viewer::CostMap(s) => Some(s),
            Viewer::FlyCrane(_) => None,
        }
    }

    /// The cost-map state, mutably.
    pub fn as_costmap_mut(&mut self) -> Option<&mut ViewerState<CostMapDomain>> {
        match self {
            Viewer::CostMap(s) => Some(s),
            Viewer::FlyCrane(_) => None,
        }
    }

    /// The FlyCrane state, when a FlyCrane scene is open.
    pub fn as_flycrane(&self) -> Option<&ViewerState<FlyCraneDomain>> {
        match self {
            Viewer::FlyCrane(s) => Some(s),
            Viewer::CostMap(_) => None,
        }
    }

    /// The FlyCrane state, mutably.
    pub fn as_flycrane_mut(&mut self) -> Option<&mut ViewerState<FlyCraneDomain>> {
        match self {
            Viewer::FlyCrane(s) => Some(s),
            Viewer::CostMap(_) => None,
        }
    }

    /// The FlyCrane state, taken out, when a FlyCrane scene is open.
    pub fn into_flycrane(self) -> Option<ViewerState<FlyCraneDomain>> {
        match self {
            Viewer::FlyCrane(s) => Some(s),
            Viewer::CostMap(_) => None,
        }
    }

    /// Replaces the scene by the one in `path`, with new planners (the algorithm, seed,
    /// compare mode and camera kept, the new scene's `[planner]` settings), paused. On any
    /// error (unreadable or invalid file, an invalid start or goal) nothing changes and the
    /// message says why.
    pub fn open_scene(&mut self, path: &Path) -> Result<(), String> {
        let (algorithm, seed, compare, camera) = each!(self, s => (
            s.algorithm(),
            s.seed(),
            s.is_comparing(),
            s.camera,
        ));
        let scene = crate::scene::load_any_file(path).map_err(|e| e.to_string())?;
        let mut next = Viewer::for_scene(scene, algorithm, seed)?;
        each!(&mut next, s => {
            s.set_compare(compare).map_err(|e| e.to_string())?;
            s.camera = camera;
        });
        *self = next;
        Ok(())
    }

    /// Switches compare mode (see [`ViewerState::set_compare`]).
    pub fn set_compare(&mut self, compare: bool) -> Result<(), String> {
        each!(self, s => s.set_compare(compare).map_err(|e| e.to_string()))
    }

    /// Takes the planners' reports (see [`ViewerState::update`]).
    pub fn update(&mut self) -> usize {
        each!(self, s => s.update())
    }

    /// Advances the playbacks.
    pub fn advance_playback(&mut self, dt_s: f64) {
        each!(self, s => s.advance_playback(dt_s))
    }

    /// Expand continuously.
    pub fn run(&mut self) {
        each!(self, s => s.run())
    }

    /// Whether a planner is expanding or a playback moving (the window redraws at once).
    pub fn is_busy(&self) -> bool {
        each!(self, s => s.is_running() || s.is_playing())
    }

    /// Whether a planner is expanding.
    pub fn is_planning(&self) -> bool {
        each!(self, s => s.is_running())
    }

    /// The first run's expansions (X) and expanding time in seconds.
    pub fn expansions_and_time(&self) -> (u64, f64) {
        each!(self, s => {
            let st = s.stats();
            (st.expansions, st.elapsed_s)
        })
    }

    /// Fits the camera to the scene at `aspect`.
    pub fn fit_camera(&mut self, aspect: f32) {
        each!(self, s => s.fit_camera(aspect))
    }

    /// The number of views (runs): one, two in compare mode.
    pub fn views(&self) -> usize {
        each!(self, s => s.runs().len())
    }

    /// Run `k`'s frame (see [`ViewerState::frame_of`]).
    pub fn frame_of(&self, k: usize, height_px: u32, legend: bool) -> FrameDesc<'_> {
        each!(self, s => s.frame_of(k, height_px, legend))
    }

    /// Nodes in the first run's trees.
    pub fn nodes(&self) -> usize {
        each!(self, s => s.stats().nodes)
    }
}
