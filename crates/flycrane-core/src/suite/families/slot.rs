//! `slot`: a vertical slot in a wall too tall to fly over and too wide to go round, as
//! `scenes/slot.toml` (whose slot is 2.2 m): two boxes in the plane y = 0, the slot between
//! them from the ground up. The size narrows the slot from 3.0 m to 2.0 m; below about 2.7 m
//! the cruising crane (robots 3 m apart) no longer fits and must draw its robots in.

use super::Family;
use super::common::EndRanges;
use super::route::{Route, wall_with_opening};
use crate::suite::draw::{at_size, mm, uniform};
use crate::suite::spec::GeneratedScene;
use rand_chacha::ChaCha8Rng;

/// The family's numbers; `[loosest, tightest]` pairs follow the size, others are drawn from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SlotParams {
    /// The slot's width, m.
    pub width: [f64; 2],
    /// Its centre's offset along the wall, m (drawn, ±).
    pub offset: f64,
    /// The wall's thickness, m (drawn).
    pub thickness: [f64; 2],
    /// The wall's height, m.
    pub wall_height: f64,
    /// The bounds and the ends.
    pub route: Route,
}

/// The table `flycrane suite` uses.
pub const DEFAULT: SlotParams = SlotParams {
    width: [3.0, 2.0],
    offset: 0.6,
    thickness: [0.2, 0.4],
    wall_height: 8.0,
    route: Route {
        half_box: [3.0, 4.5],
        z: [1.0, 5.0],
        end_distance: [3.0, 4.0],
        end_z: [1.5, 4.0],
        ends: EndRanges::cruising(5.0, [50.0, 62.0]),
    },
};

/// The family, with its table.
pub struct Slot(pub SlotParams);

impl Family for Slot {
    fn name(&self) -> &'static str {
        "slot"
    }

    fn summary(&self) -> &'static str {
        "a vertical slot in a wall too tall to fly over (cf. scenes/slot.toml)"
    }

    fn size_meaning(&self) -> &'static str {
        "the slot from 3.0 m (0) to 2.0 m (1) wide"
    }

    fn generate(&self, size: f64, rng: &mut ChaCha8Rng) -> GeneratedScene {
        let p = &self.0;
        let w = mm(at_size(p.width, size));
        let xc = mm(uniform(rng, [-p.offset, p.offset]));
        let t = mm(uniform(rng, p.thickness));
        let hx = p.route.half_box[0];
        let obstacles = wall_with_opening(
            [xc - w / 2.0, xc + w / 2.0],
            [0.0, p.wall_height],
            t,
            [-hx - 3.5, hx + 3.5],
            p.wall_height,
            ("the wall", "the slot"),
        );
        let what = format!("a {w:.2} m slot in a {t:.2} m wall");
        p.route.crossing(rng, what, obstacles)
    }
}
