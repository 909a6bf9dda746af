//! The FlyCrane kind of scene (`kind = "flycrane"`, or no `kind`): [`FlyCraneProblem`] as a
//! [`Problem`] — the paper's 9-D configuration space (model + collision world + bounds),
//! `inspect`'s statics report, waypoints with robot positions and angles in degrees, Fig. 6's
//! tension and force ranges — and as a [`Kind`], loading through [`crate::scene::load_str`].
//! What it looks like (frames of the crane, the obstacles and the tree; its side-panel
//! fields) is the program's `views::flycrane`.

use super::{Kind, KindError};
use crate::model::Configuration;
use crate::planner::parameters::Settings;
use crate::problem::{
    Evaluation, Margin, Problem, Quantity, StateError, Verdict, exact_numbers, parse_numbers,
};
use crate::ranges::{RangeLimits, Ranges, ranges};
use crate::scene::load::AssetSource;
use crate::scene::{Scene, SceneError};
use crate::spaces::FlyCraneSpace;
use crate::validity::Inspection;
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// The command line's names of a configuration's nine numbers (angles in degrees).
const SYNTAX: &str = "x,y,z,phi,theta,sigma,a16,a23,a45";

/// What [`Problem::evaluate`] writes for a FlyCrane configuration.
const QUANTITIES: &[Quantity] = &[
    Quantity {
        name: "tensions",
        width: 6,
        unit: "N",
        doc: "cable tensions f0 under the static load (Eq. 3), cables 1 to 6; NaN where J is singular",
    },
    Quantity {
        name: "thrusts",
        width: 3,
        unit: "N",
        doc: "each robot's highest required thrust m_ij over the wrench ellipsoid (Eq. 7); NaN where J is singular",
    },
];

/// A FlyCrane scene: the scene and its space.
pub struct FlyCraneProblem {
    scene: Scene,
    space: Arc<FlyCraneSpace>,
    fingerprint: String,
}

/// One waypoint of a FlyCrane path JSON (docs/design.md §Interface).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Waypoint {
    /// Platform reference point, m.
    pub position: [f64; 3],
    /// φ, θ, σ, degrees.
    pub tilt_torsion_deg: [f64; 3],
    /// α16, α23, α45, degrees.
    pub alpha_deg: [f64; 3],
    /// c(q) (null where invalid, which a returned path never is).
    #[serde(default)]
    pub cost: Option<f64>,
    /// Robot positions, m (not needed to read a path back).
    #[serde(default)]
    pub robots: [[f64; 3]; 3],
}

impl FlyCraneProblem {
    /// `scene`'s space (its collision world built once).
    pub fn new(scene: Scene) -> Self {
        Self {
            space: Arc::new(FlyCraneSpace::new(&scene)),
            fingerprint: crate::scene::fingerprint::scene(&scene),
            scene,
        }
    }

    /// The scene.
    pub fn scene(&self) -> &Scene {
        &self.scene
    }

    /// Statics, tension and thrust ranges, cost and violations at `q` (what `inspect` prints).
    pub fn inspection(&self, q: &Configuration) -> Inspection {
        self.space.validator().inspect(q)
    }

    /// The cost's factors at `r`: the tightest cable's and the tightest robot's margins.
    fn margins(&self, r: &Inspection) -> Vec<Margin> {
        let p = self.scene.crane.params();
        let (Some(low), Some(high), Some(thrust)) = (r.tension_min, r.tension_max, r.thrust_max)
        else {
            return Vec::new();
        };
        let cable = (0..6)
            .map(|k| {
                let below = Margin {
                    what: "cable",
                    index: k + 1,
                    quantity: "lowest tension",
                    value: low[k],
                    limit_key: "tension_min",
                    limit: p.tension_min[k],
                    margin: low[k] - p.tension_min[k],
                    unit: "N",
                };
                let above = Margin {
                    quantity: "highest tension",
                    value: high[k],
                    limit_key: "tension_max",
                    limit: p.tension_max[k],
                    margin: p.tension_max[k] - high[k],
                    ..below.clone()
                };
                if below.margin <= above.margin {
                    below
                } else {
                    above
                }
            })
            .min_by(|a, b| a.margin.total_cmp(&b.margin));
        let robot = (0..3)
            .map(|j| Margin {
                what: "robot",
                index: j + 1,
                quantity: "thrust",
                value: thrust[j],
                limit_key: "max_thrust",
                limit: p.max_thrust[j],
                margin: p.max_thrust[j] - thrust[j],
                unit: "N",
            })
            .min_by(|a, b| a.margin.total_cmp(&b.margin));
        cable.into_iter().chain(robot).collect()
    }
}

/// `check`'s line for margin `m`.
fn factor(m: &Margin) -> String {
    let side = if m.limit_key == "max_thrust" {
        "below"
    } else {
        "from"
    };
    format!(
        "tightest {}: {} {}, {} {:.3} N, {:.3} N {side} {} {:.3} N",
        m.what, m.what, m.index, m.quantity, m.value, m.margin, m.limit_key, m.limit
    )
}

impl Problem for FlyCraneProblem {
    type Space = FlyCraneSpace;
    type Report = Inspection;
    type Waypoint = Waypoint;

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
        vec![format!(
            "{} obstacle(s), load: {}, cost: {}",
            self.scene.obstacles.len(),
            self.scene.load.as_ref().map_or("none", |b| b.shape.kind()),
            self.cost_kind()
        )]
    }

    fn cost_kind(&self) -> &'static str {
        self.scene.crane.params().cost_kind.name()
    }

    fn cost_meaning(&self) -> &'static str {
        self.scene.crane.params().cost_kind.meaning()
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

    fn state_syntax(&self) -> &'static str {
        SYNTAX
    }

    fn parse_state(&self, text: &str) -> Result<Configuration, StateError> {
        let v = parse_numbers::<9>(text, SYNTAX)?;
        Ok(Configuration::from_degrees_slice(&v))
    }

    fn state_numbers(&self, q: &Configuration) -> Vec<f64> {
        let t = &q.tilt_torsion;
        [q.position.x, q.position.y, q.position.z]
            .into_iter()
            .chain([t.phi, t.theta, t.sigma].map(f64::to_degrees))
            .chain(q.alpha_deg())
            .collect()
    }

    fn state_from_numbers(&self, v: &[f64]) -> Result<Configuration, StateError> {
        Ok(Configuration::from_degrees_slice(&exact_numbers::<9>(
            v, SYNTAX,
        )?))
    }

    fn quantities(&self) -> &'static [Quantity] {
        QUANTITIES
    }

    fn evaluate(&self, q: &Configuration, values: &mut [f64]) -> Evaluation {
        let (tensions, thrusts) = values.split_at_mut(6);
        let (valid, cost, collides) =
            self.space
                .validator()
                .numbers(q, tensions, &mut thrusts[..3]);
        Evaluation {
            valid,
            cost,
            collides,
        }
    }

    fn inspect(&self, q: &Configuration) -> Inspection {
        self.inspection(q)
    }

    fn verdict(&self, q: &Configuration) -> Verdict {
        let r = self.inspection(q);
        let margins = self.margins(&r);
        Verdict {
            valid: r.valid,
            cost: r.cost,
            factors: margins.iter().map(factor).collect(),
            margins,
            violations: r.violations,
        }
    }

    fn waypoint(&self, q: &Configuration) -> Waypoint {
        let r = self.inspection(q);
        let deg = |v: [f64; 3]| v.map(f64::to_degrees);
        Waypoint {
            position: [q.position.x, q.position.y, q.position.z],
            tilt_torsion_deg: deg([
                q.tilt_torsion.phi,
                q.tilt_torsion.theta,
                q.tilt_torsion.sigma,
            ]),
            alpha_deg: deg(q.alpha),
            cost: r.cost,
            robots: r.robots,
        }
    }

    fn state_of(&self, w: &Waypoint) -> Configuration {
        Configuration::from_degrees(w.position, w.tilt_torsion_deg, w.alpha_deg)
    }

    fn cost(&self, q: &Configuration) -> Option<f64> {
        self.inspection(q).cost
    }

    fn ranges(&self, q: &Configuration) -> Option<Ranges> {
        ranges(&self.inspection(q))
    }

    fn range_limits(&self) -> Option<RangeLimits> {
        let p = self.scene.crane.params();
        let fold = |v: &[f64], f: fn(f64, f64) -> f64, init| v.iter().copied().fold(init, f);
        Some(RangeLimits {
            tension_min: fold(&p.tension_min, f64::min, f64::INFINITY),
            tension_max: fold(&p.tension_max, f64::max, f64::NEG_INFINITY),
            thrust_max: fold(&p.max_thrust, f64::max, f64::NEG_INFINITY),
        })
    }

    fn violations(&self, q: &Configuration) -> Vec<String> {
        self.inspection(q).violations
    }
}

impl Kind for FlyCraneProblem {
    const KEYWORD: &'static str = "flycrane";
    type Scene = Scene;

    fn load(
        text: &str,
        file: &str,
        default_name: Option<&str>,
        assets: &dyn AssetSource,
    ) -> Result<Scene, SceneError> {
        crate::scene::load_str(text, file, default_name, assets)
    }

    fn scene_name(scene: &Scene) -> &str {
        &scene.name
    }

    fn scene_source(scene: &Scene) -> &str {
        &scene.source
    }

    fn scene_warnings(scene: &Scene) -> &[SceneError] {
        &scene.warnings
    }

    fn from_scene(scene: Scene) -> Result<Self, KindError> {
        Ok(Self::new(scene))
    }
}
