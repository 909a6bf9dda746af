//! `rubble`: Rescue-like, the route runs under a bridge's deck (a slab on two piers, across
//! the whole bounds) over a street strewn with rubble: boxes of random size, height and
//! heading, never closer than the size's spacing, under the deck and round it. Under the
//! deck the crane must fly low enough for its robots to clear the slab and high enough or
//! between the heaps for its load. The size lowers the deck (4.6 m to 3.4 m above the
//! street) and makes the rubble taller (up to 0.9 m to 1.5 m) and denser. Even at its
//! tightest a way over every heap stays open: with the robots leaning out (α = 30°, their
//! tops 1.2 m above P) P fits between 2.0 m (the crate's bottom 0.5 m over the tallest
//! heap) and 2.2 m.

use super::Family;
use super::common::{EndRanges, box_at, box_between};
use super::route::Route;
use crate::suite::draw::{at_size, mm, spread_points, uniform};
use crate::suite::spec::{BodySpec, GeneratedScene};
use rand_chacha::ChaCha8Rng;

/// The family's numbers; `[loosest, tightest]` pairs follow the size, others are drawn from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RubbleParams {
    /// The deck's underside above the street, m.
    pub deck_height: [f64; 2],
    /// The deck's width along the route, m (drawn).
    pub deck_width: [f64; 2],
    /// The deck's thickness, m.
    pub deck_thickness: f64,
    /// The tallest heap, m (each heap's height is drawn from 0.4 m up to this).
    pub heap_top: [f64; 2],
    /// A heap's half-extents along the street, m (drawn).
    pub heap_half: [f64; 2],
    /// The least distance between two heaps' centres, m.
    pub spacing: [f64; 2],
    /// Uniform draws of a heap's place.
    pub tries: usize,
    /// How far below the deck's underside the highest P lies, m, so that nothing flies
    /// over the deck.
    pub headroom: f64,
    /// The bounds and the ends; the bounds' highest z is the deck's underside less
    /// `headroom`.
    pub route: Route,
}

/// The table `flycrane suite` uses.
pub const DEFAULT: RubbleParams = RubbleParams {
    deck_height: [4.6, 3.4],
    deck_width: [3.0, 4.0],
    deck_thickness: 0.4,
    heap_top: [0.9, 1.5],
    heap_half: [0.25, 0.6],
    spacing: [3.4, 2.4],
    tries: 400,
    headroom: 0.3,
    route: Route {
        half_box: [3.5, 6.0],
        z: [1.0, 4.3],
        end_distance: [5.0, 5.6],
        end_z: [1.5, 3.0],
        ends: EndRanges::cruising(5.0, [50.0, 60.0]),
    },
};

/// The family, with its table.
pub struct Rubble(pub RubbleParams);

impl Family for Rubble {
    fn name(&self) -> &'static str {
        "rubble"
    }

    fn summary(&self) -> &'static str {
        "rubble heaps under a bridge's deck (Rescue-like): under the slab and between the heaps"
    }

    fn size_meaning(&self) -> &'static str {
        "the deck from 4.6 m (0) to 3.4 m (1) above the street; heaps up to 0.9 m to 1.5 m tall, 3.4 m to 2.4 m apart"
    }

    fn generate(&self, size: f64, rng: &mut ChaCha8Rng) -> GeneratedScene {
        let p = &self.0;
        let hx = p.route.half_box[0];
        let under = mm(at_size(p.deck_height, size));
        let half_w = mm(uniform(rng, p.deck_width) / 2.0);
        let span = [-hx - 3.0, hx + 3.0];
        let mut obstacles = bridge(span, half_w, under, p.deck_thickness);
        let area = [[-hx - 1.0, hx + 1.0], [-half_w - 1.0, half_w + 1.0]];
        let spacing = at_size(p.spacing, size);
        let top = at_size(p.heap_top, size);
        for (k, c) in spread_points(rng, area, spacing, usize::MAX, p.tries)
            .into_iter()
            .enumerate()
        {
            let half = [uniform(rng, p.heap_half), uniform(rng, p.heap_half), 0.0];
            let h = uniform(rng, [0.4, top]);
            let yaw = uniform(rng, [-90.0, 90.0]);
            let comment = format!("rubble heap {}", k + 1);
            obstacles.push(box_at(
                &comment,
                [half[0], half[1], h / 2.0],
                [c[0], c[1], h / 2.0],
                yaw,
            ));
        }
        let heaps = obstacles.len() - 3;
        let what = format!(
            "a deck {under:.2} m up, {:.2} m wide, over {heaps} heaps up to {top:.2} m",
            2.0 * half_w
        );
        let route = Route {
            z: [p.route.z[0], mm(under - p.headroom)],
            ..p.route
        };
        route.crossing(rng, what, obstacles)
    }
}

/// A deck over `[-half_w, half_w]` along the route and `span` across it, its underside at
/// `under`, on a pier at each end.
fn bridge([west, east]: [f64; 2], half_w: f64, under: f64, thickness: f64) -> Vec<BodySpec> {
    let y = [-half_w, half_w];
    vec![
        box_between(
            "the bridge's deck",
            [west, y[0], under],
            [east, y[1], under + thickness],
        ),
        box_between(
            "its west pier",
            [west - 1.0, y[0], 0.0],
            [west, y[1], under],
        ),
        box_between(
            "its east pier",
            [east, y[0], 0.0],
            [east + 1.0, y[1], under],
        ),
    ]
}
