//! `open_octahedral`: open space and the shipped octahedral crane. Start and goal are drawn
//! across a box, each with its own orientation and robots' angles; the size sets how far
//! apart they are, how much the platform turns and tilts, and how far the robots' angles
//! stray from cruising.

use super::Family;
use super::common::{EndRanges, draw_end, point_in, quadrotor_crane};
use crate::suite::draw::{at_size, deg, uniform};
use crate::suite::spec::{BoundsSpec, EndOrder, EndSpec, FlyCraneSpec, GeneratedScene, SceneBody};
use rand_chacha::ChaCha8Rng;

/// The family's numbers; `[loosest, tightest]` pairs follow the size.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OpenParams {
    /// The box P stays in: lowest corner, m.
    pub position_min: [f64; 3],
    /// Highest corner, m.
    pub position_max: [f64; 3],
    /// Start to goal, m.
    pub distance: [f64; 2],
    /// The ends' largest tilt, deg.
    pub tilt: [f64; 2],
    /// Largest difference of torsion between the ends, deg.
    pub turn: [f64; 2],
    /// How far each α strays from `cruise_alpha`, deg.
    pub alpha_spread: [f64; 2],
    /// The robots' cruising angle, deg.
    pub cruise_alpha: f64,
}

/// The table `flycrane suite` uses.
pub const DEFAULT: OpenParams = OpenParams {
    position_min: [-3.5, -3.5, 0.8],
    position_max: [3.5, 3.5, 4.0],
    distance: [2.0, 5.5],
    tilt: [4.0, 15.0],
    turn: [20.0, 120.0],
    alpha_spread: [4.0, 16.0],
    cruise_alpha: 55.0,
};

/// The family, with its table.
pub struct OpenOctahedral(pub OpenParams);

impl Family for OpenOctahedral {
    fn name(&self) -> &'static str {
        "open_octahedral"
    }

    fn summary(&self) -> &'static str {
        "open space, the shipped octahedral crane; start and goal drawn across a box"
    }

    fn size_meaning(&self) -> &'static str {
        "distance 2.0 to 5.5 m, turn up to 20 to 120 deg, tilt up to 4 to 15 deg, alpha 55 +- 4 to 16 deg"
    }

    fn generate(&self, size: f64, rng: &mut ChaCha8Rng) -> GeneratedScene {
        let p = &self.0;
        let bounds = BoundsSpec {
            position_min: p.position_min,
            position_max: p.position_max,
            tilt_max_deg: 30.0,
            alpha_deg: [30.0, 80.0],
        };
        let (start, goal) = open_ends(rng, p, &bounds, size);
        let spec = FlyCraneSpec {
            crane: quadrotor_crane(0.0),
            bounds,
            start,
            goal,
            load: None,
            obstacles: Vec::new(),
        };
        GeneratedScene {
            what: move_words(&start, &goal),
            body: SceneBody::FlyCrane(spec),
            order: EndOrder::AsDrawn,
        }
    }
}

/// Two ends `distance` apart inside `bounds` (a horizontal heading, some climb), each drawn
/// about cruising, the goal turned from the start by up to the size's turn.
pub fn open_ends(
    rng: &mut ChaCha8Rng,
    p: &OpenParams,
    bounds: &BoundsSpec,
    size: f64,
) -> (EndSpec, EndSpec) {
    let d = at_size(p.distance, size);
    let heading = uniform(rng, [-180.0f64, 180.0]).to_radians();
    let climb = uniform(rng, [-0.3, 0.3]);
    let dir = [heading.cos(), heading.sin(), climb];
    let norm = dir.iter().map(|v| v * v).sum::<f64>().sqrt();
    let half = [0, 1, 2].map(|k| dir[k] / norm * d / 2.0);
    let room = [0, 1, 2].map(|k| {
        let lo = bounds.position_min[k] + half[k].abs();
        let hi = bounds.position_max[k] - half[k].abs();
        if lo <= hi {
            [lo, hi]
        } else {
            [0.5 * (lo + hi); 2]
        }
    });
    let mid = point_in(rng, room);
    let clamp =
        |v: [f64; 3]| [0, 1, 2].map(|k| v[k].clamp(bounds.position_min[k], bounds.position_max[k]));
    let spread = at_size(p.alpha_spread, size);
    let ranges = EndRanges::cruising(
        at_size(p.tilt, size),
        [p.cruise_alpha - spread, p.cruise_alpha + spread],
    );
    let start = draw_end(rng, clamp([0, 1, 2].map(|k| mid[k] - half[k])), &ranges);
    let mut goal = draw_end(rng, clamp([0, 1, 2].map(|k| mid[k] + half[k])), &ranges);
    let turn = at_size(p.turn, size);
    let sigma = start.tilt_torsion_deg[2] + uniform(rng, [-turn, turn]);
    goal.tilt_torsion_deg[2] = deg((sigma + 180.0).rem_euclid(360.0) - 180.0);
    (start, goal)
}

/// `3.2 m apart, turned 40 deg`.
pub fn move_words(start: &EndSpec, goal: &EndSpec) -> String {
    let d: f64 = (0..3)
        .map(|k| (goal.position[k] - start.position[k]).powi(2))
        .sum::<f64>()
        .sqrt();
    let turn =
        (goal.tilt_torsion_deg[2] - start.tilt_torsion_deg[2] + 180.0).rem_euclid(360.0) - 180.0;
    format!("ends {d:.2} m apart, turned {:.0} deg", turn.abs())
}
