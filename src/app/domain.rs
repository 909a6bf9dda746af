//! What the viewer must know of a kind of scene to plan on it and draw it: its planning space,
//! start and goal, its `[planner]` settings, where a node of the tree is drawn, the frame of a
//! moment and what a configuration's profile holds. [`FlyCraneDomain`] is the FlyCrane scene
//! (the 9-D space of the paper), [`CostMapDomain`] a 2-D teaching cost map; the viewer's state ([`super::state::ViewerState`]) is generic
//! over it, so that the teaching cost maps run through the same worker, stats, compare mode
//! and plots.

use super::costmap_frame::{CostMapContent, CostMapFrameBuilder, CostMapFrameError, StepMarkers};
use super::frame_builder::{FrameBuilder, FrameContent, TreeSegments};
use crate::bench::{Ranges, ranges};
use crate::model::Configuration;
use crate::planner::Space;
use crate::planner::parameters::Settings;
use crate::render::{Camera, FrameDesc};
use crate::scene::Scene;
use crate::scene::costmap::CostMapScene;
use crate::spaces::{CostMap, FlyCraneSpace};
use crate::validity::Inspection;
use glam::Vec3;
use std::sync::Arc;

/// A planning state of domain `D`.
pub type StateOf<D> = <<D as Domain>::Space as Space>::State;

/// What one frame of a domain shows, beyond the scene itself.
#[derive(Clone, Debug)]
pub struct Moment<'a, St> {
    /// The camera.
    pub camera: Camera,
    /// The configuration drawn solid (the playback's place, or the start).
    pub shown: Option<St>,
    /// The start and goal drawn, each with whether it is valid (an invalid one is drawn red).
    pub ends: [(&'a St, bool); 2],
    /// The tree.
    pub tree: Option<&'a TreeSegments>,
    /// The solution path.
    pub path: Option<&'a [St]>,
    /// The overlay's lines under the scene's name; `None`: no overlay.
    pub status: Option<Vec<String>>,
    /// The picture's height in pixels.
    pub height_px: u32,
    /// The last expansion's points, in step-by-step mode (drawn where the domain can).
    pub step: Option<StepPoints<St>>,
}

/// The points of one expansion (Algorithm 1): the sample, its nearest node and the new node
/// (`None` where none was made).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepPoints<St> {
    /// q_rand.
    pub q_rand: St,
    /// q_near.
    pub q_near: St,
    /// q_new.
    pub q_new: Option<St>,
}

/// A kind of scene the viewer plans on.
pub trait Domain: Send + Sync + 'static {
    /// The planning space (shared by the worker, the smoothing thread and the UI).
    type Space: Space + 'static;

    /// The scene's name.
    fn name(&self) -> &str;

    /// Where the scene came from (file or built-in name).
    fn source(&self) -> &str;

    /// The planning space.
    fn space(&self) -> &Arc<Self::Space>;

    /// The scene's start and goal.
    fn ends(&self) -> [StateOf<Self>; 2];

    /// The scene's `[planner]` settings.
    fn settings(&self) -> Settings;

    /// Where a tree node in state `s` is drawn (world).
    fn node_point(&self, s: &StateOf<Self>) -> [f32; 3];

    /// The box the default camera fits (world).
    fn view_box(&self) -> (Vec3, Vec3);

    /// The default camera for a picture of `aspect` (width / height).
    fn camera(&self, aspect: f32) -> Camera;

    /// The frame of `moment`.
    fn frame<'a>(&'a self, moment: &Moment<'a, StateOf<Self>>) -> FrameDesc<'a>;

    /// The cost the plots and the playback show at `s` (the FlyCrane's c(q) of its statics,
    /// collisions aside, as the paper's Fig. 6); `None` where it has none.
    fn cost(&self, s: &StateOf<Self>) -> Option<f64>;

    /// The tension and force ranges at `s`, where the domain has them (the FlyCrane's).
    fn ranges(&self, s: &StateOf<Self>) -> Option<Ranges>;

    /// The constraints `s` violates, in words (empty where it is valid).
    fn violations(&self, s: &StateOf<Self>) -> Vec<String>;

    /// The unit of the space's distance, as the sliders show it (δ, the edge resolution):
    /// metres for the FlyCrane, none for a cost map (its own units).
    fn length_unit(&self) -> &'static str {
        "m"
    }
}

/// A FlyCrane scene for the viewer: the scene, its space and its frame builder.
pub struct FlyCraneDomain {
    scene: Scene,
    space: Arc<FlyCraneSpace>,
    builder: FrameBuilder,
}

impl FlyCraneDomain {
    /// `scene`'s space and geometry, made once.
    pub fn new(scene: Scene) -> Self {
        Self {
            space: Arc::new(FlyCraneSpace::new(&scene)),
            builder: FrameBuilder::new(&scene),
            scene,
        }
    }

    /// The scene.
    pub fn scene(&self) -> &Scene {
        &self.scene
    }

    /// Statics, tension and thrust ranges, cost and violations at `q` (what `inspect` prints).
    pub fn inspect(&self, q: &Configuration) -> Inspection {
        self.space.validator().inspect(q)
    }
}

impl Domain for FlyCraneDomain {
    type Space = FlyCraneSpace;

    fn name(&self) -> &str {
        &self.scene.name
    }

    fn source(&self) -> &str {
        &self.scene.source
    }

    fn space(&self) -> &Arc<FlyCraneSpace> {
        &self.space
    }

    fn ends(&self) -> [Configuration; 2] {
        [self.scene.start, self.scene.goal]
    }

    fn settings(&self) -> Settings {
        self.scene.planner.settings()
    }

    fn node_point(&self, q: &Configuration) -> [f32; 3] {
        [
            q.position.x as f32,
            q.position.y as f32,
            q.position.z as f32,
        ]
    }

    fn view_box(&self) -> (Vec3, Vec3) {
        self.builder.view_box()
    }

    fn camera(&self, aspect: f32) -> Camera {
        self.builder.camera(aspect)
    }

    fn frame<'a>(&'a self, m: &Moment<'a, Configuration>) -> FrameDesc<'a> {
        self.builder.frame(&FrameContent {
            camera: m.camera,
            crane_at: m.shown,
            ends: Some([(*m.ends[0].0, m.ends[0].1), (*m.ends[1].0, m.ends[1].1)]),
            tree: m.tree,
            path: m.path,
            status: m.status.clone(),
            height_px: m.height_px,
        })
    }

    fn cost(&self, q: &Configuration) -> Option<f64> {
        self.inspect(q).cost
    }

    fn ranges(&self, q: &Configuration) -> Option<Ranges> {
        ranges(&self.inspect(q))
    }

    fn violations(&self, q: &Configuration) -> Vec<String> {
        self.inspect(q).violations
    }
}

/// A 2-D cost-map scene for the viewer (the teaching demos): the scene, its map as the
/// planning space and its landscape.
pub struct CostMapDomain {
    scene: CostMapScene,
    space: Arc<CostMap>,
    builder: CostMapFrameBuilder,
}

impl CostMapDomain {
    /// `scene`'s landscape, made once.
    pub fn new(scene: CostMapScene) -> Result<Self, CostMapFrameError> {
        Ok(Self {
            builder: CostMapFrameBuilder::new(&scene.map, scene.name.clone())?,
            space: Arc::new(scene.map.clone()),
            scene,
        })
    }

    /// The scene.
    pub fn scene(&self) -> &CostMapScene {
        &self.scene
    }

    /// The landscape's frame builder.
    pub fn builder(&self) -> &CostMapFrameBuilder {
        &self.builder
    }
}

impl Domain for CostMapDomain {
    type Space = CostMap;

    fn name(&self) -> &str {
        &self.scene.name
    }

    fn source(&self) -> &str {
        &self.scene.source
    }

    fn space(&self) -> &Arc<CostMap> {
        &self.space
    }

    fn ends(&self) -> [[f64; 2]; 2] {
        [self.scene.start, self.scene.goal]
    }

    fn settings(&self) -> Settings {
        self.scene.settings()
    }

    fn node_point(&self, p: &[f64; 2]) -> [f32; 3] {
        self.builder.tree_point(p)
    }

    fn view_box(&self) -> (Vec3, Vec3) {
        self.builder.view_box()
    }

    fn camera(&self, aspect: f32) -> Camera {
        self.builder.camera(aspect)
    }

    fn frame<'a>(&'a self, m: &Moment<'a, [f64; 2]>) -> FrameDesc<'a> {
        self.builder.frame(&CostMapContent {
            camera: m.camera,
            tree: m.tree,
            path: m.path,
            start: Some(*m.ends[0].0),
            goal: Some(*m.ends[1].0),
            ends_valid: [m.ends[0].1, m.ends[1].1],
            step: m.step.map(|s| StepMarkers {
                q_rand: s.q_rand,
                q_near: s.q_near,
                q_new: s.q_new,
            }),
            status: m.status.clone(),
            height_px: m.height_px,
        })
    }

    fn cost(&self, p: &[f64; 2]) -> Option<f64> {
        self.space.cost(p)
    }

    fn ranges(&self, _: &[f64; 2]) -> Option<Ranges> {
        None
    }

    fn violations(&self, p: &[f64; 2]) -> Vec<String> {
        self.space.violations(p)
    }

    fn length_unit(&self) -> &'static str {
        ""
    }
}
