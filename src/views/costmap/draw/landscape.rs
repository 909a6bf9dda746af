//! The landscape: the cost map sampled on a grid into a coloured height field (z the cost,
//! colour on a log scale of the map's costs, obstacle cells raised into walls), its meshes, and
//! contour lines at evenly spaced log costs by marching squares.

use super::{
    BASE_FRACTION, CONTOUR, CONTOUR_ALPHA, CONTOUR_LEVELS, CONTOUR_LIFT, CONTOUR_WIDTH_PX,
    CostMapFrameBuilder, CostMapFrameError, DEFAULT_CELLS, ENDPOINT_RADIUS, RELIEF_FRACTION,
    WALL_FRACTION,
};
use crate::planner::Space;
use crate::render::colormap::{LogScale, srgb8};
use crate::render::height_field::HeightField;
use crate::render::{LineSegment, primitives};
use crate::spaces::CostMap;
use glam::Vec3;
use std::sync::Arc;

impl CostMapFrameBuilder {
    /// The landscape of `map` on a grid of [`DEFAULT_CELLS`] along its longer side, titled
    /// `title` in the overlay.
    pub fn new(map: &CostMap, title: impl Into<String>) -> Result<Self, CostMapFrameError> {
        Self::with_cells(map, title, DEFAULT_CELLS)
    }

    /// The landscape of `map` on a grid of `cells` (2 to 1024) along its longer side.
    pub fn with_cells(
        map: &CostMap,
        title: impl Into<String>,
        cells: usize,
    ) -> Result<Self, CostMapFrameError> {
        let (min, max) = (map.min, map.max);
        let finite = min.iter().chain(&max).all(|v| v.is_finite());
        if !finite || min[0] >= max[0] || min[1] >= max[1] {
            return Err(CostMapFrameError::Bounds { min, max });
        }
        if !(2..=1024).contains(&cells) {
            return Err(CostMapFrameError::Cells(cells));
        }
        let size = [max[0] - min[0], max[1] - min[1]];
        let longer = size[0].max(size[1]);
        let counts: [usize; 2] =
            std::array::from_fn(|k| ((cells as f64 * size[k] / longer).round() as usize).max(2));
        let at = |i: usize, j: usize| {
            [
                min[0] + size[0] * i as f64 / counts[0] as f64,
                min[1] + size[1] * j as f64 / counts[1] as f64,
            ]
        };
        let centre = |i: usize, j: usize| {
            [
                min[0] + size[0] * (i as f64 + 0.5) / counts[0] as f64,
                min[1] + size[1] * (j as f64 + 0.5) / counts[1] as f64,
            ]
        };
        let mut vertex_heights = Vec::with_capacity((counts[0] + 1) * (counts[1] + 1));
        let mut costs = Vec::new();
        for j in 0..=counts[1] {
            for i in 0..=counts[0] {
                let p = at(i, j);
                vertex_heights.push(map.height(&p));
                costs.extend(map.cost(&p));
            }
        }
        let mut raised = Vec::with_capacity(counts[0] * counts[1]);
        for j in 0..counts[1] {
            for i in 0..counts[0] {
                let c = map.cost(&centre(i, j));
                raised.push(c.is_none());
                costs.extend(c);
            }
        }
        let scale = LogScale::spanning(costs).ok_or(CostMapFrameError::NoCost)?;
        let (low, high) = scale.bounds();
        let side = longer as f32;
        let relief = RELIEF_FRACTION * side;
        let z_of = |cost: f64| -> f32 {
            let t = if high > low {
                ((cost - low) / (high - low)).clamp(0.0, 1.0)
            } else {
                0.5
            };
            if t.is_finite() {
                t as f32 * relief
            } else {
                0.0
            }
        };
        let heights: Vec<f32> = vertex_heights.iter().map(|&c| z_of(c)).collect();
        let colors = vertex_heights.iter().map(|&c| scale.color(c)).collect();
        let has_obstacles = raised.iter().any(|&r| r);
        let rect = |p: [f64; 2]| p.map(|v| v as f32);
        let field = HeightField::new(rect(min), rect(max), counts, heights, colors, raised)?;
        let wall = WALL_FRACTION * side;
        let base = -BASE_FRACTION * side;
        let meshes = field.meshes(wall, base);
        let step = (size[0] / counts[0] as f64).min(size[1] / counts[1] as f64) as f32;
        let ln_heights: Vec<f64> = vertex_heights
            .iter()
            .map(|&c| if c > 0.0 { c.ln() } else { f64::NAN })
            .collect();
        let levels: Vec<f64> = (1..=CONTOUR_LEVELS)
            .map(|k| {
                let t = k as f64 / (CONTOUR_LEVELS + 1) as f64;
                scale.ln_low + t * (scale.ln_high - scale.ln_low)
            })
            .collect();
        let contours = contour_segments(&field, &ln_heights, &levels, CONTOUR_LIFT * side);
        Ok(Self {
            title: title.into(),
            field,
            scale,
            surface: Arc::new(meshes.surface),
            walls: Arc::new(meshes.walls),
            skirt: Arc::new(meshes.skirt),
            endpoint: Arc::new(primitives::sphere(ENDPOINT_RADIUS * side)),
            contours,
            has_obstacles,
            side,
            step,
            view_box: (
                Vec3::new(min[0] as f32, min[1] as f32, base),
                Vec3::new(max[0] as f32, max[1] as f32, relief + wall),
            ),
        })
    }
}

/// Marching squares over the lowered cells of `field`: the segments where the vertex values
/// `values` (one per vertex, NaN for none) cross each of `levels`, on the surface, `lift`
/// above it.
fn contour_segments(
    field: &HeightField,
    values: &[f64],
    levels: &[f64],
    lift: f32,
) -> Vec<LineSegment> {
    let [nx, ny] = field.cells();
    let color = srgb8(CONTOUR, CONTOUR_ALPHA);
    let mut out = Vec::new();
    for j in 0..ny {
        for i in 0..nx {
            if field.is_raised(i, j) {
                continue;
            }
            let corners = [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)];
            let value = |(i, j): (usize, usize)| values[j * (nx + 1) + i];
            for &level in levels {
                let mut crossings = Vec::with_capacity(4);
                for k in 0..4 {
                    let (a, b) = (corners[k], corners[(k + 1) % 4]);
                    let (va, vb) = (value(a) - level, value(b) - level);
                    if va * vb < 0.0 {
                        let t = (va / (va - vb)) as f32;
                        let pa = field.vertex_position(a.0, a.1);
                        let pb = field.vertex_position(b.0, b.1);
                        crossings.push(pa.lerp(pb, t) + Vec3::Z * lift);
                    }
                }
                for pair in crossings.chunks_exact(2) {
                    out.push(LineSegment::new(pair[0], pair[1], color, CONTOUR_WIDTH_PX));
                }
            }
        }
    }
    out
}
