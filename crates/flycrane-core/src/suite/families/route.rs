//! What the families with an obstacle across the route share (`window`, `slot`, `forest`,
//! `rubble`, `low_ceiling`): the route runs along +y through the obstacle at y = 0, from a
//! start drawn south of it to a goal drawn north of it, with the shipped crane and its crate;
//! [`Route`] is that part of their tables. Also the wall with an opening that `window`,
//! `slot` and `low_ceiling` are built from.

use super::common::{EndRanges, box_between, crate_load, draw_end, point_in, quadrotor_crane};
use crate::suite::spec::{
    BodySpec, BoundsSpec, EndOrder, EndSpec, FlyCraneSpec, GeneratedScene, SceneBody,
};
use rand_chacha::ChaCha8Rng;

/// The route's part of a family's table.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Route {
    /// The bounds: x half-width, y half-depth, m (centred on the origin).
    pub half_box: [f64; 2],
    /// The bounds' lowest and highest z, m.
    pub z: [f64; 2],
    /// How far the ends stand from y = 0, m (drawn).
    pub end_distance: [f64; 2],
    /// The ends' heights, m (drawn).
    pub end_z: [f64; 2],
    /// The ends' orientation and robots' angles.
    pub ends: EndRanges,
}

impl Route {
    /// The problem of carrying the crate past `obstacles` (`what` in words): the bounds,
    /// then the start and goal drawn from `rng`.
    pub fn crossing(
        &self,
        rng: &mut ChaCha8Rng,
        what: String,
        obstacles: Vec<BodySpec>,
    ) -> GeneratedScene {
        let [hx, hy] = self.half_box;
        let bounds = BoundsSpec {
            position_min: [-hx, -hy, self.z[0]],
            position_max: [hx, hy, self.z[1]],
            tilt_max_deg: 30.0,
            alpha_deg: [30.0, 80.0],
        };
        let (start, goal) = self.draw_ends(rng);
        GeneratedScene {
            what,
            body: SceneBody::FlyCrane(FlyCraneSpec {
                crane: quadrotor_crane(-0.2),
                bounds,
                start,
                goal,
                load: Some(crate_load()),
                obstacles,
            }),
            order: EndOrder::AsDrawn,
        }
    }

    /// A start south and a goal north of y = 0, anywhere in x within the bounds (less 1 m).
    fn draw_ends(&self, rng: &mut ChaCha8Rng) -> (EndSpec, EndSpec) {
        let [hx, hy] = self.half_box;
        let far = self.end_distance.map(|d| d.min(hy));
        let x = [-(hx - 1.0).max(0.0), (hx - 1.0).max(0.0)];
        let s = point_in(rng, [x, [-far[1], -far[0]], self.end_z]);
        let g = point_in(rng, [x, far, self.end_z]);
        (draw_end(rng, s, &self.ends), draw_end(rng, g, &self.ends))
    }
}

/// A wall in the plane y = 0, `t` thick, across `[west, east]` and from the ground to `top`,
/// with an opening over `[x0, x1]` and `[z0, z1]` (no box where the opening reaches the
/// ground or the top). `names`: the wall's and the opening's names in the comments (`the
/// wall`, `the window`).
pub fn wall_with_opening(
    [x0, x1]: [f64; 2],
    [z0, z1]: [f64; 2],
    t: f64,
    [west, east]: [f64; 2],
    top: f64,
    (wall, opening): (&str, &str),
) -> Vec<BodySpec> {
    let y = [-t / 2.0, t / 2.0];
    let mut out = vec![
        box_between(
            &format!("{wall}, west of {opening}"),
            [west, y[0], 0.0],
            [x0, y[1], top],
        ),
        box_between(
            &format!("{wall}, east of {opening}"),
            [x1, y[0], 0.0],
            [east, y[1], top],
        ),
    ];
    if z0 > 0.0 {
        out.push(box_between(
            &format!("under {opening}"),
            [x0, y[0], 0.0],
            [x1, y[1], z0],
        ));
    }
    if z1 < top {
        out.push(box_between(
            &format!("over {opening}"),
            [x0, y[0], z1],
            [x1, y[1], top],
        ));
    }
    out
}
