//! `window`: a wall across the route (the plane y = 0) with a rectangular window, built from
//! four boxes; the wall reaches past the bounds on both sides and above them, so the only
//! way from the start (south) to the goal (north) is through the window. The size shrinks
//! the window from 3.0 m x 3.4 m to 2.0 m x 2.8 m: at its tightest the crane must draw its
//! robots in (α about 75° or more) and hold its height within a few decimetres.

use super::Family;
use super::common::EndRanges;
use super::route::{Route, wall_with_opening};
use crate::suite::draw::{at_size, mm, uniform};
use crate::suite::spec::GeneratedScene;
use rand_chacha::ChaCha8Rng;

/// The family's numbers; `[loosest, tightest]` pairs follow the size, others are drawn from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WindowParams {
    /// The window's width, m.
    pub width: [f64; 2],
    /// Its height, m.
    pub height: [f64; 2],
    /// Its sill's height above the ground, m (drawn).
    pub sill: [f64; 2],
    /// Its centre's offset along the wall, m (drawn, ±).
    pub offset: f64,
    /// The wall's thickness, m (drawn).
    pub thickness: [f64; 2],
    /// How far above the bounds' top the wall reaches, m.
    pub wall_above: f64,
    /// The bounds and the ends.
    pub route: Route,
}

/// The table `flycrane suite` uses.
pub const DEFAULT: WindowParams = WindowParams {
    width: [3.0, 2.0],
    height: [3.4, 2.8],
    sill: [0.9, 1.5],
    offset: 0.8,
    thickness: [0.2, 0.4],
    wall_above: 3.5,
    route: Route {
        half_box: [3.0, 4.5],
        z: [1.0, 5.5],
        end_distance: [3.0, 4.0],
        end_z: [1.5, 3.5],
        ends: EndRanges::cruising(5.0, [50.0, 60.0]),
    },
};

/// The family, with its table.
pub struct Window(pub WindowParams);

impl Family for Window {
    fn name(&self) -> &'static str {
        "window"
    }

    fn summary(&self) -> &'static str {
        "a wall with a rectangular window; start on one side, goal on the other"
    }

    fn size_meaning(&self) -> &'static str {
        "the window from 3.0 m x 3.4 m (0) to 2.0 m x 2.8 m (1)"
    }

    fn generate(&self, size: f64, rng: &mut ChaCha8Rng) -> GeneratedScene {
        let p = &self.0;
        let (w, h) = (mm(at_size(p.width, size)), mm(at_size(p.height, size)));
        let sill = mm(uniform(rng, p.sill));
        let xc = mm(uniform(rng, [-p.offset, p.offset]));
        let t = mm(uniform(rng, p.thickness));
        let hx = p.route.half_box[0];
        let obstacles = wall_with_opening(
            [xc - w / 2.0, xc + w / 2.0],
            [sill, sill + h],
            t,
            [-hx - 3.0, hx + 3.0],
            p.route.z[1] + p.wall_above,
            ("the wall", "the window"),
        );
        let what = format!("a {w:.2} m x {h:.2} m window, its sill at {sill:.2} m");
        p.route.crossing(rng, what, obstacles)
    }
}
