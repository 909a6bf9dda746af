//! `forest`: a band of vertical columns (cylinders, too tall to fly over) across the route,
//! from one side of the bounds to the other and past them. Columns are a Poisson-disc
//! sample: no two closer than the size's spacing, drawn until the band is about full, so
//! every gap between two columns is at least the spacing less two radii, and a disc of half
//! that gap passes through the band along the columns' Voronoi graph. The size shrinks the
//! spacing from 3.8 m to 2.4 m (gaps of at least 2.1 m: the crane drawn in to α = 80°, robots
//! within 0.98 m of P, still passes anywhere; cruising, it needs about 2.7 m) and deepens the
//! band from 3 m to 6 m.

use super::Family;
use super::common::{EndRanges, column};
use super::route::Route;
use crate::suite::draw::{at_size, spread_points, uniform};
use crate::suite::spec::{BodySpec, GeneratedScene};
use rand_chacha::ChaCha8Rng;

/// The family's numbers; `[loosest, tightest]` pairs follow the size, others are drawn from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ForestParams {
    /// The least distance between two columns' axes, m.
    pub spacing: [f64; 2],
    /// The band's depth along the route, m.
    pub depth: [f64; 2],
    /// Each column's radius, m (drawn).
    pub radius: [f64; 2],
    /// The columns' height, m.
    pub height: f64,
    /// Uniform draws of a column's place (the band is full well before).
    pub tries: usize,
    /// The bounds and the ends.
    pub route: Route,
}

/// The table `flycrane suite` uses.
pub const DEFAULT: ForestParams = ForestParams {
    spacing: [3.8, 2.4],
    depth: [3.0, 6.0],
    radius: [0.1, 0.15],
    height: 9.0,
    tries: 600,
    route: Route {
        half_box: [4.0, 6.0],
        z: [1.0, 4.5],
        end_distance: [5.4, 5.8],
        end_z: [1.5, 3.5],
        ends: EndRanges::cruising(5.0, [50.0, 60.0]),
    },
};

/// The family, with its table.
pub struct Forest(pub ForestParams);

impl Family for Forest {
    fn name(&self) -> &'static str {
        "forest"
    }

    fn summary(&self) -> &'static str {
        "a band of tall columns across the route, placed at random but never too close"
    }

    fn size_meaning(&self) -> &'static str {
        "the least spacing of the columns from 3.8 m (0) to 2.4 m (1); the band from 3 m to 6 m deep"
    }

    fn generate(&self, size: f64, rng: &mut ChaCha8Rng) -> GeneratedScene {
        let p = &self.0;
        let hx = p.route.half_box[0];
        let spacing = at_size(p.spacing, size);
        let depth = at_size(p.depth, size);
        let band = [[-hx - 2.5, hx + 2.5], [-depth / 2.0, depth / 2.0]];
        let centres = spread_points(rng, band, spacing, usize::MAX, p.tries);
        let obstacles: Vec<BodySpec> = centres
            .iter()
            .enumerate()
            .map(|(k, &c)| {
                let comment = format!("column {}", k + 1);
                column(&comment, c, uniform(rng, p.radius), p.height)
            })
            .collect();
        let what = format!(
            "{} columns at least {spacing:.2} m apart in a {depth:.2} m band",
            centres.len()
        );
        p.route.crossing(rng, what, obstacles)
    }
}
