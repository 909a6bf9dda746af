//! `low_ceiling`: a building across the route, too tall to fly over and too wide to go
//! round, with a low room through it, open at both ends: a slab overhead over a stretch of
//! the route, between two walls. The robots fly above the platform (1.8 m above P at
//! cruising angles, 2.1 m drawn in), so under the ceiling the platform must fly low and the
//! robots lean out (α small, the crane wide) — while the walls, at the tight end, refuse a
//! crane spread too wide: only a band of α, and torsions that turn the crane's narrow side
//! to the walls, pass. The size lowers the ceiling from 3.4 m to 2.6 m, narrows the room
//! from 5.0 m to 3.6 m and lengthens it from 3 m to 5 m.

use super::Family;
use super::common::EndRanges;
use super::route::{Route, wall_with_opening};
use crate::suite::draw::{at_size, mm, uniform};
use crate::suite::spec::GeneratedScene;
use rand_chacha::ChaCha8Rng;

/// The family's numbers; `[loosest, tightest]` pairs follow the size, others are drawn from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LowCeilingParams {
    /// The ceiling's underside above the floor, m.
    pub ceiling: [f64; 2],
    /// The room's width between its walls, m.
    pub width: [f64; 2],
    /// The room's length along the route, m.
    pub length: [f64; 2],
    /// The room's centre's offset across the route, m (drawn, ±).
    pub offset: f64,
    /// How far above the bounds' top the building reaches, m.
    pub roof_above: f64,
    /// The bounds and the ends.
    pub route: Route,
}

/// The table `flycrane suite` uses.
pub const DEFAULT: LowCeilingParams = LowCeilingParams {
    ceiling: [3.4, 2.6],
    width: [5.0, 3.6],
    length: [3.0, 5.0],
    offset: 0.5,
    roof_above: 3.5,
    route: Route {
        half_box: [3.5, 6.0],
        z: [0.7, 4.5],
        end_distance: [5.0, 5.6],
        end_z: [1.5, 3.0],
        ends: EndRanges::cruising(5.0, [50.0, 60.0]),
    },
};

/// The family, with its table.
pub struct LowCeiling(pub LowCeilingParams);

impl Family for LowCeiling {
    fn name(&self) -> &'static str {
        "low_ceiling"
    }

    fn summary(&self) -> &'static str {
        "a low room through a building across the route: platform low, robots leaning out, walls close"
    }

    fn size_meaning(&self) -> &'static str {
        "the ceiling from 3.4 m (0) to 2.6 m (1) up, the room from 5.0 m to 3.6 m wide and 3 m to 5 m long"
    }

    fn generate(&self, size: f64, rng: &mut ChaCha8Rng) -> GeneratedScene {
        let p = &self.0;
        let ceiling = mm(at_size(p.ceiling, size));
        let width = mm(at_size(p.width, size));
        let length = mm(at_size(p.length, size));
        let xc = mm(uniform(rng, [-p.offset, p.offset]));
        let hx = p.route.half_box[0];
        let obstacles = wall_with_opening(
            [xc - width / 2.0, xc + width / 2.0],
            [0.0, ceiling],
            length,
            [-hx - 3.0, hx + 3.0],
            p.route.z[1] + p.roof_above,
            ("the building", "the room"),
        );
        let what = format!(
            "a room {length:.2} m long and {width:.2} m wide, its ceiling {ceiling:.2} m up"
        );
        p.route.crossing(rng, what, obstacles)
    }
}
