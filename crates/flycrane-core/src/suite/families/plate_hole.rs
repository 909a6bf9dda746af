//! `plate_hole`: Puzzle-like (`scenes/puzzle.toml`): a level bar, 1.3 m x 0.12 m x 0.12 m,
//! hangs 1.2 m under the platform and must be lowered through a rectangular hole in a 6 cm
//! plate (four boxes, turned together to the hole's heading). The platform stays above the
//! plate; the bar starts above it and ends under it. The size shrinks the hole from
//! 1.8 m x 0.7 m (the bar drops through once turned to it) to the Puzzle's 1.2 m x 0.4 m
//! (shorter than the bar: it must be tilted more than about 8.5° to thread through).

use super::Family;
use super::common::{EndRanges, box_at, draw_end, point_in, quadrotor_crane};
use crate::suite::draw::{at_size, deg, mm, uniform};
use crate::suite::spec::{
    BodySpec, BoundsSpec, EndOrder, FlyCraneSpec, GeneratedScene, SceneBody, ShapeSpec,
};
use rand_chacha::ChaCha8Rng;

/// The family's numbers; `[loosest, tightest]` pairs follow the size, others are drawn from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlateHoleParams {
    /// The hole's length, m.
    pub length: [f64; 2],
    /// Its width, m.
    pub width: [f64; 2],
    /// The plate's mid-plane height, m (drawn).
    pub plate_z: [f64; 2],
    /// The plate's half-thickness, m.
    pub half_thickness: f64,
    /// The plate's half-side, m (it reaches far past the bounds).
    pub half_side: f64,
    /// The hole's centre's offset from the bounds' centre, m (drawn, ±, each axis).
    pub offset: f64,
    /// The bar's half-extents, m.
    pub bar: [f64; 3],
    /// How far under P the bar's centre hangs, m.
    pub drop: f64,
    /// The bounds' half-width round the hole, m.
    pub half_box: f64,
    /// The bounds' z above the plate: lowest and highest, m.
    pub z: [f64; 2],
    /// The start's height above the plate, m (drawn).
    pub start_z: [f64; 2],
    /// The goal's height above the plate, m (drawn).
    pub goal_z: [f64; 2],
    /// The goal's distance from the hole's centre, m (drawn, ±, each axis).
    pub goal_offset: f64,
    /// The ends' orientation and robots' angles.
    pub ends: EndRanges,
}

/// The table `flycrane suite` uses.
pub const DEFAULT: PlateHoleParams = PlateHoleParams {
    length: [1.8, 1.2],
    width: [0.7, 0.4],
    plate_z: [1.8, 2.2],
    half_thickness: 0.03,
    half_side: 4.0,
    offset: 0.3,
    bar: [0.65, 0.06, 0.06],
    drop: 1.2,
    half_box: 1.2,
    z: [0.33, 2.23],
    start_z: [1.7, 2.1],
    goal_z: [0.5, 0.6],
    goal_offset: 0.2,
    ends: EndRanges::cruising(0.0, [50.0, 60.0]),
};

/// The family, with its table.
pub struct PlateHole(pub PlateHoleParams);

impl Family for PlateHole {
    fn name(&self) -> &'static str {
        "plate_hole"
    }

    fn summary(&self) -> &'static str {
        "a bar hung under the platform, lowered through a hole in a plate (Puzzle-like)"
    }

    fn size_meaning(&self) -> &'static str {
        "the hole from 1.8 m x 0.7 m (0) to 1.2 m x 0.4 m (1, the Puzzle's) for a 1.3 m bar"
    }

    fn generate(&self, size: f64, rng: &mut ChaCha8Rng) -> GeneratedScene {
        let p = &self.0;
        let (l, w) = (mm(at_size(p.length, size)), mm(at_size(p.width, size)));
        let plate = mm(uniform(rng, p.plate_z));
        let o = p.offset;
        let centre = [mm(uniform(rng, [-o, o])), mm(uniform(rng, [-o, o]))];
        let heading = deg(uniform(rng, [-90.0, 90.0]));
        let obstacles = plate_with_hole(p, [l, w], centre, plate, heading);
        let b = p.half_box;
        let bounds = BoundsSpec {
            position_min: [-b, -b, mm(plate + p.z[0])],
            position_max: [b, b, mm(plate + p.z[1])],
            tilt_max_deg: 30.0,
            alpha_deg: [30.0, 80.0],
        };
        let m = b - 0.4;
        let s = point_in(rng, [[-m, m], [-m, m], p.start_z.map(|z| plate + z)]);
        let g = p.goal_offset;
        let goal_at = [
            [centre[0] - g, centre[0] + g],
            [centre[1] - g, centre[1] + g],
            p.goal_z.map(|z| plate + z),
        ];
        let g = point_in(rng, goal_at);
        let (start, goal) = (draw_end(rng, s, &p.ends), draw_end(rng, g, &p.ends));
        GeneratedScene {
            what: format!(
                "a {l:.2} m x {w:.2} m hole heading {heading:.0} deg in a plate at {plate:.2} m"
            ),
            body: SceneBody::FlyCrane(FlyCraneSpec {
                crane: quadrotor_crane(-0.3),
                bounds,
                start,
                goal,
                load: Some(BodySpec {
                    comment: "a level bar hung under the platform".into(),
                    shape: ShapeSpec::Box(p.bar),
                    translation: [0.0, 0.0, -p.drop],
                    rotation_deg: [0.0; 3],
                }),
                obstacles,
            }),
            order: EndOrder::AsDrawn,
        }
    }
}

/// The plate at height `z` with a `[length, width]` hole centred at `centre`, the hole's
/// length along `heading` (deg from x): four boxes round the hole, turned together.
fn plate_with_hole(
    p: &PlateHoleParams,
    [l, w]: [f64; 2],
    centre: [f64; 2],
    z: f64,
    heading: f64,
) -> Vec<BodySpec> {
    let s = p.half_side;
    let t = p.half_thickness;
    let (hl, hw) = (l / 2.0, w / 2.0);
    // (comment, centre in the hole's frame, half-extents)
    let parts = [
        (
            "the plate, beyond one end of the hole",
            [-(s + hl) / 2.0, 0.0],
            [(s - hl) / 2.0, s],
        ),
        (
            "beyond its other end",
            [(s + hl) / 2.0, 0.0],
            [(s - hl) / 2.0, s],
        ),
        (
            "beside one side",
            [0.0, -(s + hw) / 2.0],
            [hl, (s - hw) / 2.0],
        ),
        (
            "beside the other",
            [0.0, (s + hw) / 2.0],
            [hl, (s - hw) / 2.0],
        ),
    ];
    let (sin, cos) = heading.to_radians().sin_cos();
    parts
        .iter()
        .map(|(comment, [u, v], [hu, hv])| {
            let x = centre[0] + cos * u - sin * v;
            let y = centre[1] + sin * u + cos * v;
            box_at(comment, [*hu, *hv, t], [x, y, z], heading)
        })
        .collect()
}
