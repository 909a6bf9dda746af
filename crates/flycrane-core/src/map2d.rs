//! A 2-D cost map: a rectangle of the plane whose cost is a smooth landscape, a base level plus
//! Gaussian hills (positive heights) and valleys (negative ones), plus an optional greyscale
//! height field stretched over the rectangle, with disc and polygon obstacles. Cost is kept
//! ≥ `floor` so that it stays positive, as T-RRT's transition test expects (Section IV,
//! Algorithm 2). It is the teaching space of the `kind = "costmap"` scenes and the planner's
//! own test space; it knows nothing of scene files.

use crate::planner::Space;
use rand::RngExt;
use rand_chacha::ChaCha8Rng;
use serde::Serialize;
use std::sync::Arc;

/// A Gaussian bump `height · exp(−|x − centre|² / (2 σ²))`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hill {
    /// Centre.
    pub centre: [f64; 2],
    /// Height (negative for a valley).
    pub height: f64,
    /// Width σ.
    pub sigma: f64,
}

/// A simple polygon obstacle (no self-intersections; either winding).
#[derive(Clone, Debug, PartialEq)]
pub struct Polygon {
    /// Vertices in order; the last joins the first.
    pub points: Vec<[f64; 2]>,
}

impl Polygon {
    /// True when `p` lies strictly inside (even–odd rule; points on an edge may go either way).
    pub fn contains(&self, p: &[f64; 2]) -> bool {
        let n = self.points.len();
        let mut inside = false;
        for i in 0..n {
            let a = self.points[i];
            let b = self.points[(i + 1) % n];
            if (a[1] > p[1]) != (b[1] > p[1]) {
                let x = a[0] + (p[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0]);
                if p[0] < x {
                    inside = !inside;
                }
            }
        }
        inside
    }

    /// Twice the signed area (positive for a counter-clockwise polygon).
    pub fn doubled_area(&self) -> f64 {
        let n = self.points.len();
        (0..n)
            .map(|i| {
                let (a, b) = (self.points[i], self.points[(i + 1) % n]);
                a[0] * b[1] - b[0] * a[1]
            })
            .sum()
    }

    /// The first pair of edges (by their first vertex's index) that cross or touch without
    /// being neighbours, if any: a polygon without one is simple.
    pub fn self_intersection(&self) -> Option<(usize, usize)> {
        let n = self.points.len();
        let edge = |i: usize| (self.points[i], self.points[(i + 1) % n]);
        for i in 0..n {
            for j in i + 1..n {
                let neighbours = j == i + 1 || (i == 0 && j == n - 1);
                if !neighbours && segments_meet(edge(i), edge(j)) {
                    return Some((i, j));
                }
            }
        }
        None
    }
}

/// True when the closed segments `a` and `b` share a point.
fn segments_meet(a: ([f64; 2], [f64; 2]), b: ([f64; 2], [f64; 2])) -> bool {
    let orient = |p: [f64; 2], q: [f64; 2], r: [f64; 2]| {
        let v = (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]);
        if v > 0.0 {
            1
        } else if v < 0.0 {
            -1
        } else {
            0
        }
    };
    let on = |p: [f64; 2], q: [f64; 2], r: [f64; 2]| {
        r[0] >= p[0].min(q[0])
            && r[0] <= p[0].max(q[0])
            && r[1] >= p[1].min(q[1])
            && r[1] <= p[1].max(q[1])
    };
    let (o1, o2) = (orient(a.0, a.1, b.0), orient(a.0, a.1, b.1));
    let (o3, o4) = (orient(b.0, b.1, a.0), orient(b.0, b.1, a.1));
    if o1 != o2 && o3 != o4 {
        return true;
    }
    (o1 == 0 && on(a.0, a.1, b.0))
        || (o2 == 0 && on(a.0, a.1, b.1))
        || (o3 == 0 && on(b.0, b.1, a.0))
        || (o4 == 0 && on(b.0, b.1, a.1))
}

/// A greyscale height field stretched over the map's rectangle and sampled bilinearly.
///
/// Pixel centres sit on a grid from corner to corner of the rectangle: column `i` of `width`
/// at `x = min_x + i / (width − 1) · (max_x − min_x)`, row `j` of `height` (row 0 the top of
/// the picture) at `y = max_y − j / (height − 1) · (max_y − min_y)`, so the picture looks as
/// the map does with y up. A value is the pixel's grey level in [0, 1] (black 0, white 1)
/// times `scale`. Outside the rectangle the nearest edge's value holds.
#[derive(Clone, Debug, PartialEq)]
pub struct HeightField {
    /// Pixels per row.
    pub width: usize,
    /// Rows.
    pub height: usize,
    /// Grey levels in [0, 1], row by row from the top.
    pub levels: Arc<[f64]>,
    /// Cost of white.
    pub scale: f64,
}

impl HeightField {
    /// The field's value at `p` on a map spanning `min`..`max`.
    pub fn sample(&self, min: &[f64; 2], max: &[f64; 2], p: &[f64; 2]) -> f64 {
        if self.width == 0 || self.height == 0 || self.levels.len() < self.width * self.height {
            return 0.0;
        }
        // Continuous pixel coordinates: u along columns, v along rows (down the picture).
        let frac = |t: f64, lo: f64, hi: f64| {
            if hi > lo {
                ((t - lo) / (hi - lo)).clamp(0.0, 1.0)
            } else {
                0.0
            }
        };
        let u = frac(p[0], min[0], max[0]) * (self.width - 1) as f64;
        let v = (1.0 - frac(p[1], min[1], max[1])) * (self.height - 1) as f64;
        let (i0, j0) = (u.floor() as usize, v.floor() as usize);
        let (i1, j1) = ((i0 + 1).min(self.width - 1), (j0 + 1).min(self.height - 1));
        let (fu, fv) = (u - i0 as f64, v - j0 as f64);
        let at = |i: usize, j: usize| self.levels[j * self.width + i];
        let top = at(i0, j0) * (1.0 - fu) + at(i1, j0) * fu;
        let bottom = at(i0, j1) * (1.0 - fu) + at(i1, j1) * fu;
        self.scale * (top * (1.0 - fv) + bottom * fv)
    }
}

/// The cost-map space.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct CostMap {
    /// Lowest corner.
    pub min: [f64; 2],
    /// Highest corner.
    pub max: [f64; 2],
    /// Cost where there are no hills.
    pub base: f64,
    /// The landscape.
    pub hills: Vec<Hill>,
    /// Disc obstacles: centre and radius.
    pub discs: Vec<([f64; 2], f64)>,
    /// Lowest cost anywhere.
    pub floor: f64,
    /// Polygon obstacles.
    pub polygons: Vec<Polygon>,
    /// A height field added to the landscape.
    pub heightfield: Option<HeightField>,
}

/// What `flycrane inspect` prints for a point of a cost map.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CostMapInspection {
    /// The cost, or `null` where the point is invalid.
    pub cost: Option<f64>,
    /// Inside the bounds and outside every obstacle.
    pub valid: bool,
    /// Every failed constraint, named: bounds, then discs, then polygons.
    pub violations: Vec<String>,
}

impl CostMap {
    /// The landscape's cost at `p` (base, hills and height field, at least `floor`), ignoring
    /// bounds and obstacles.
    pub fn height(&self, p: &[f64; 2]) -> f64 {
        let mut c = self.base;
        for h in &self.hills {
            let d2 = (p[0] - h.centre[0]).powi(2) + (p[1] - h.centre[1]).powi(2);
            c += h.height * (-d2 / (2.0 * h.sigma * h.sigma)).exp();
        }
        if let Some(f) = &self.heightfield {
            c += f.sample(&self.min, &self.max, p);
        }
        c.max(self.floor)
    }

    /// True when `p` lies inside the rectangle (edges included).
    pub fn in_bounds(&self, p: &[f64; 2]) -> bool {
        (0..2).all(|k| p[k] >= self.min[k] && p[k] <= self.max[k])
    }

    /// True when `p` lies inside an obstacle.
    pub fn blocked(&self, p: &[f64; 2]) -> bool {
        self.discs
            .iter()
            .any(|(c, r)| (p[0] - c[0]).powi(2) + (p[1] - c[1]).powi(2) < r * r)
            || self.polygons.iter().any(|poly| poly.contains(p))
    }

    /// Every reason `p` is invalid, in words (empty when valid): bounds, then obstacles.
    pub fn violations(&self, p: &[f64; 2]) -> Vec<String> {
        let mut out = self.bounds_violations(p);
        out.extend(self.obstacle_violations(p));
        out
    }

    /// How `p` lies outside the bounds, per axis, in words (empty inside them).
    pub fn bounds_violations(&self, p: &[f64; 2]) -> Vec<String> {
        let mut out = Vec::new();
        for (k, axis) in ["x", "y"].iter().enumerate() {
            if p[k].is_nan() {
                out.push(format!("{axis} is not a number"));
            } else if p[k] < self.min[k] {
                out.push(format!(
                    "{axis} {} is below the bounds' {}",
                    p[k], self.min[k]
                ));
            } else if p[k] > self.max[k] {
                out.push(format!(
                    "{axis} {} is above the bounds' {}",
                    p[k], self.max[k]
                ));
            }
        }
        out
    }

    /// The obstacles `p` lies inside, in words: discs, then polygons.
    pub fn obstacle_violations(&self, p: &[f64; 2]) -> Vec<String> {
        let mut out = Vec::new();
        for (c, r) in &self.discs {
            if (p[0] - c[0]).powi(2) + (p[1] - c[1]).powi(2) < r * r {
                out.push(format!(
                    "inside the disc obstacle at [{}, {}] of radius {r}",
                    c[0], c[1]
                ));
            }
        }
        for poly in &self.polygons {
            if poly.contains(p) {
                let first = poly.points.first().copied().unwrap_or_default();
                out.push(format!(
                    "inside the polygon obstacle of {} points from [{}, {}]",
                    poly.points.len(),
                    first[0],
                    first[1]
                ));
            }
        }
        out
    }

    /// The full report on `p`.
    pub fn inspect(&self, p: &[f64; 2]) -> CostMapInspection {
        let violations = self.violations(p);
        let valid = violations.is_empty();
        CostMapInspection {
            cost: valid.then(|| self.height(p)),
            valid,
            violations,
        }
    }
}

impl Space for CostMap {
    type State = [f64; 2];

    fn sample(&self, rng: &mut ChaCha8Rng) -> [f64; 2] {
        [
            rng.random_range(self.min[0]..=self.max[0]),
            rng.random_range(self.min[1]..=self.max[1]),
        ]
    }

    fn distance(&self, a: &[f64; 2], b: &[f64; 2]) -> f64 {
        ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt()
    }

    fn interpolate(&self, a: &[f64; 2], b: &[f64; 2], t: f64) -> [f64; 2] {
        [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t]
    }

    fn cost(&self, p: &[f64; 2]) -> Option<f64> {
        (self.in_bounds(p) && !self.blocked(p)).then(|| self.height(p))
    }

    /// Each coordinate moved by `N(0, sigma²)`.
    fn sample_near(&self, s: &[f64; 2], sigma: f64, rng: &mut ChaCha8Rng) -> [f64; 2] {
        s.map(|x| x + sigma * crate::planner::gaussian(rng))
    }

    /// Inside a disc or polygon (outside the bounds is no obstacle).
    fn obstructed(&self, p: &[f64; 2]) -> bool {
        self.blocked(p)
    }

    fn embedding_dim(&self) -> usize {
        2
    }

    fn embed(&self, s: &[f64; 2], out: &mut [f64]) {
        out.copy_from_slice(s);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn crossing_edges_are_found_and_neighbours_are_not() {
        let square = Polygon {
            points: vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]],
        };
        assert_eq!(square.self_intersection(), None);
        let bowtie = Polygon {
            points: vec![[0.0, 0.0], [1.0, 1.0], [1.0, 0.0], [0.0, 1.0]],
        };
        assert_eq!(bowtie.self_intersection(), Some((0, 2)));
        assert!(square.doubled_area() > 0.0);
    }
}
