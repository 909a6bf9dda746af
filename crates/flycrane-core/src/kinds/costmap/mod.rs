//! The 2-D cost-map kind of scene (`kind = "costmap"`, the teaching demos):
//! [`CostMapProblem`] as a [`Problem`] — the map is the planning space, a state is a point
//! `x,y` in the map's own units; it has no tensions or forces, so no Fig. 6 — and as a
//! [`Kind`], loading through `crate::scene::costmap`. Its landscape, drawn as a coloured
//! height field, and its side-panel fields are the program's `views::costmap`.

use super::{Kind, KindError};
use crate::planner::Space;
use crate::planner::parameters::Settings;
use crate::problem::{Evaluation, Problem, StateError, Verdict, exact_numbers, parse_numbers};
use crate::ranges::{RangeLimits, Ranges};
use crate::scene::SceneError;
use crate::scene::costmap::{CostMapScene, load_costmap_str};
use crate::scene::load::AssetSource;
use crate::spaces::CostMap;
use crate::spaces::costmap::CostMapInspection;
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// The command line's names of a point's two numbers.
const SYNTAX: &str = "x,y";

/// A 2-D cost-map scene: the scene and its map as the planning space.
pub struct CostMapProblem {
    scene: CostMapScene,
    space: Arc<CostMap>,
    fingerprint: String,
}

/// One waypoint of a cost-map path JSON.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct CostMapWaypoint {
    /// The point, in the map's units.
    pub position: [f64; 2],
    /// Its cost (null where invalid, which a returned path never is).
    #[serde(default)]
    pub cost: Option<f64>,
}

impl CostMapProblem {
    /// `scene`'s problem: its map is the space.
    pub fn new(scene: CostMapScene) -> Self {
        Self {
            space: Arc::new(scene.map.clone()),
            fingerprint: crate::scene::fingerprint::cost_map(&scene.map),
            scene,
        }
    }

    /// The scene.
    pub fn scene(&self) -> &CostMapScene {
        &self.scene
    }
}

impl Problem for CostMapProblem {
    type Space = CostMap;
    type Report = CostMapInspection;
    type Waypoint = CostMapWaypoint;

    fn name(&self) -> &str {
        &self.scene.name
    }

    fn source(&self) -> &str {
        &self.scene.source
    }

    fn fingerprint(&self) -> &str {
        &self.fingerprint
    }

    fn description(&self) -> &str {
        &self.scene.description
    }

    fn summary(&self) -> Vec<String> {
        let m = &self.scene.map;
        vec![format!(
            "bounds x [{}, {}], y [{}, {}]; {} hill(s), height field: {}; {} disc(s), {} polygon(s)",
            m.min[0],
            m.max[0],
            m.min[1],
            m.max[1],
            m.hills.len(),
            m.heightfield
                .as_ref()
                .map_or("none".to_string(), |f| format!(
                    "{}x{} pixels, scale {}",
                    f.width, f.height, f.scale
                )),
            m.discs.len(),
            m.polygons.len()
        )]
    }

    fn kind_note(&self) -> Option<&'static str> {
        Some("cost map")
    }

    fn cost_kind(&self) -> &'static str {
        "the map's"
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

    fn state_syntax(&self) -> &'static str {
        SYNTAX
    }

    fn parse_state(&self, text: &str) -> Result<[f64; 2], StateError> {
        parse_numbers::<2>(text, SYNTAX)
    }

    fn state_numbers(&self, p: &[f64; 2]) -> Vec<f64> {
        p.to_vec()
    }

    fn state_from_numbers(&self, v: &[f64]) -> Result<[f64; 2], StateError> {
        exact_numbers::<2>(v, SYNTAX)
    }

    fn evaluate(&self, p: &[f64; 2], _: &mut [f64]) -> Evaluation {
        let m = &self.space;
        let collides = m.blocked(p);
        let valid = m.in_bounds(p) && !collides;
        Evaluation {
            valid,
            cost: valid.then(|| m.height(p)),
            collides,
        }
    }

    fn inspect(&self, p: &[f64; 2]) -> CostMapInspection {
        self.space.inspect(p)
    }

    fn verdict(&self, p: &[f64; 2]) -> Verdict {
        let r = self.space.inspect(p);
        Verdict {
            valid: r.valid,
            cost: r.cost,
            violations: r.violations,
            factors: Vec::new(),
            margins: Vec::new(),
        }
    }

    fn waypoint(&self, p: &[f64; 2]) -> CostMapWaypoint {
        CostMapWaypoint {
            position: *p,
            cost: self.space.cost(p),
        }
    }

    fn state_of(&self, w: &CostMapWaypoint) -> [f64; 2] {
        w.position
    }

    fn cost(&self, p: &[f64; 2]) -> Option<f64> {
        self.space.cost(p)
    }

    fn ranges(&self, _: &[f64; 2]) -> Option<Ranges> {
        None
    }

    fn range_limits(&self) -> Option<RangeLimits> {
        None
    }

    fn violations(&self, p: &[f64; 2]) -> Vec<String> {
        self.space.violations(p)
    }

    fn length_unit(&self) -> &'static str {
        ""
    }
}

impl Kind for CostMapProblem {
    const KEYWORD: &'static str = "costmap";
    type Scene = CostMapScene;

    fn load(
        text: &str,
        file: &str,
        default_name: Option<&str>,
        assets: &dyn AssetSource,
    ) -> Result<CostMapScene, SceneError> {
        load_costmap_str(text, file, default_name, assets)
    }

    fn scene_name(scene: &CostMapScene) -> &str {
        &scene.name
    }

    fn scene_source(scene: &CostMapScene) -> &str {
        &scene.source
    }

    fn from_scene(scene: CostMapScene) -> Result<Self, KindError> {
        Ok(Self::new(scene))
    }
}
