//! A 2-D cost map → a [`FrameDesc`]: the landscape drawn as a coloured height field (z the
//! cost, colour the tree's colormap on a log scale of the map's cost range, obstacles dark
//! grey walls), with the planner's tree and path lying on it, start and goal markers, the
//! step markers of one expansion (`q_rand`, `q_near`, `q_new`) and the overlay's legends. The
//! landscape is sampled once, through [`CostMap::height`] and [`Space::cost`] only, so any
//! kind of obstacle shows; each frame only adds what the planner drew.
//!
//! Contour lines at evenly spaced log costs help read the relief.
//!
//! The tree's colours use the landscape's scale ([`CostMapFrameBuilder::cost_scale`]), so
//! one colour means one cost on the ground and on the tree.

use super::frame_builder::{
    BACKGROUND, GOAL_GHOST, INVALID_GHOST, PATH, START_GHOST, TreeSegments,
};
use crate::planner::{Space, Tree};
use crate::render::colormap::{self, LogScale, srgb8};
use crate::render::frame::{ColorBar, Srgba8};
use crate::render::height_field::{HeightField, HeightFieldError};
use crate::render::{Camera, FrameDesc, Geometry, LineBatch, LineSegment, MeshInstance, Overlay};
use crate::render::{TreeLines, TreeOutline, primitives};
use crate::spaces::CostMap;
use glam::Vec3;
use std::sync::Arc;

/// Grid cells along the map's longer side by default.
pub const DEFAULT_CELLS: usize = 192;
/// The landscape's relief (lowest to highest cost) as a fraction of the map's longer side.
pub const RELIEF_FRACTION: f32 = 0.22;
/// Obstacle walls' height above the landscape, a fraction of the longer side.
const WALL_FRACTION: f32 = 0.045;
/// The skirt's base below the lowest cost, a fraction of the longer side.
const BASE_FRACTION: f32 = 0.035;
/// Lifts above the surface, fractions of the longer side: tree, path, markers.
const TREE_LIFT: f32 = 0.004;
const PATH_LIFT: f32 = 0.007;
const MARKER_LIFT: f32 = 0.03;
/// Contour lines: how many levels between the lowest and highest cost (log-spaced), and
/// their lift above the surface (a fraction of the longer side).
const CONTOUR_LEVELS: usize = 9;
const CONTOUR_LIFT: f32 = 0.002;
/// Start and goal spheres' radius, a fraction of the longer side.
const ENDPOINT_RADIUS: f32 = 0.016;

/// Obstacles (cells where the map has no cost).
pub const OBSTACLE: [u8; 3] = [68, 68, 72];
/// The random sample of an expansion step.
pub const Q_RAND: [u8; 3] = [235, 45, 45];
/// The tree's node nearest to it.
pub const Q_NEAR: [u8; 3] = [250, 250, 250];
/// The node the step added.
pub const Q_NEW: [u8; 3] = [0, 215, 255];
const SKIRT: [u8; 3] = [128, 118, 104];
const OUTLINE: [u8; 3] = [20, 20, 20];
const CONTOUR: [u8; 3] = [10, 10, 10];
const CONTOUR_ALPHA: f32 = 0.3;
const CONTOUR_WIDTH_PX: f32 = 1.0;
const TREE_OUTLINE: [u8; 3] = [16, 16, 20];

/// Widths in pixels at a 720-pixel-tall picture; [`CostMapFrameBuilder::frame`] scales them.
const TREE_WIDTH_PX: f32 = 2.0;
/// The dark band on each side of the tree's lines (their colours are the ground's).
const TREE_OUTLINE_PX: f32 = 0.75;
const PATH_WIDTH_PX: f32 = 5.0;
const PATH_OUTLINE_WIDTH_PX: f32 = 8.5;
const MARKER_PX: f32 = 13.0;
const MARKER_OUTLINE_PX: f32 = 4.0;
const STEP_LINE_WIDTH_PX: f32 = 1.5;
const PIN_WIDTH_PX: f32 = 2.0;

/// Why a cost map cannot be drawn.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CostMapFrameError {
    /// The map's rectangle is empty or not finite.
    #[error("the cost map's bounds {min:?}..{max:?} are empty or not finite")]
    Bounds {
        /// Lowest corner.
        min: [f64; 2],
        /// Highest corner.
        max: [f64; 2],
    },
    /// The grid is too coarse or too fine.
    #[error("{0} cells along the longer side: it must be between 2 and 1024")]
    Cells(usize),
    /// No sample of the grid has a cost.
    #[error("every sample of the cost map is an obstacle or has no positive cost")]
    NoCost,
    /// The height field was refused.
    #[error(transparent)]
    HeightField(#[from] HeightFieldError),
}

/// One expansion step of the planner, for the step-by-step teaching mode.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepMarkers {
    /// The random sample.
    pub q_rand: [f64; 2],
    /// The tree's nearest node to it.
    pub q_near: [f64; 2],
    /// The node added towards it, if the step added one.
    pub q_new: Option<[f64; 2]>,
}

/// What one cost-map frame shows beyond the landscape.
#[derive(Clone, Debug)]
pub struct CostMapContent<'a> {
    /// The camera.
    pub camera: Camera,
    /// The tree (placed with [`CostMapFrameBuilder::extend_tree`] or
    /// [`CostMapFrameBuilder::tree_point`]).
    pub tree: Option<&'a TreeSegments>,
    /// The solution path, drawn thick along the surface.
    pub path: Option<&'a [[f64; 2]]>,
    /// The start point's marker.
    pub start: Option<[f64; 2]>,
    /// The goal point's marker.
    pub goal: Option<[f64; 2]>,
    /// Whether the start and the goal are valid (an invalid one is drawn red: being edited).
    pub ends_valid: [bool; 2],
    /// One expansion step's points.
    pub step: Option<StepMarkers>,
    /// The overlay's text under the title (planner, N, X, …); `None`: no overlay.
    pub status: Option<Vec<String>>,
    /// The picture's height in pixels (line widths scale with it).
    pub height_px: u32,
}

/// Builds frames of one cost map.
pub struct CostMapFrameBuilder {
    title: String,
    field: HeightField,
    scale: LogScale,
    surface: Arc<Geometry>,
    walls: Arc<Geometry>,
    skirt: Arc<Geometry>,
    endpoint: Arc<Geometry>,
    contours: Vec<LineSegment>,
    has_obstacles: bool,
    side: f32,
    step: f32,
    view_box: (Vec3, Vec3),
}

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

    /// The log scale of the map's costs that colours the landscape and the tree.
    pub fn cost_scale(&self) -> LogScale {
        self.scale
    }

    /// Whether some cell is an obstacle.
    pub fn has_obstacles(&self) -> bool {
        self.has_obstacles
    }

    /// The box the default camera fits (world).
    pub fn view_box(&self) -> (Vec3, Vec3) {
        self.view_box
    }

    /// The default camera for a picture of `aspect` (width / height): the map from above,
    /// obliquely, from beyond its low-y edge (low y nearest the eye, high y at the top of the
    /// picture).
    pub fn camera(&self, aspect: f32) -> Camera {
        let mut camera = Camera {
            yaw: (-72.0f32).to_radians(),
            pitch: 44.0f32.to_radians(),
            ..Camera::default()
        };
        camera.fit_box(self.view_box.0, self.view_box.1, aspect);
        camera
    }

    /// The point of the landscape's surface over `p` (world).
    pub fn surface_point(&self, p: &[f64; 2]) -> Vec3 {
        let (x, y) = (p[0] as f32, p[1] as f32);
        Vec3::new(x, y, self.field.height_at(x, y))
    }

    fn lifted(&self, p: &[f64; 2], lift: f32) -> Vec3 {
        self.surface_point(p) + Vec3::Z * (lift * self.side)
    }

    /// Where a tree node at `p` is drawn: just above the surface. What the viewer passes to
    /// [`TreeSegments::push_edge`].
    pub fn tree_point(&self, p: &[f64; 2]) -> [f32; 3] {
        self.lifted(p, TREE_LIFT).to_array()
    }

    /// Where a step marker over `p` is drawn (its centre, world): on a pin a little above
    /// the surface, so that it stands above the tree.
    pub fn marker_point(&self, p: &[f64; 2]) -> Vec3 {
        self.lifted(p, MARKER_LIFT)
    }

    /// Appends the nodes of `trees` not seen before, placed on the surface.
    pub fn extend_tree(&self, segments: &mut TreeSegments, trees: &[Tree<[f64; 2]>]) {
        segments.extend_from_placed(trees, |p| self.tree_point(p));
    }

    /// The straight line `a → b` of the plane, laid on the surface `lift` above it in pieces
    /// no longer than a grid cell.
    fn on_surface(&self, a: &[f64; 2], b: &[f64; 2], lift: f32) -> Vec<Vec3> {
        let length = ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2)).sqrt() as f32;
        let pieces = ((length / self.step).ceil() as usize).clamp(1, 4096);
        (0..=pieces)
            .map(|k| {
                let t = k as f64 / pieces as f64;
                let p = [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t];
                self.lifted(&p, lift)
            })
            .collect()
    }

    fn polyline(points: &[Vec3], color: [u8; 3], width_px: f32) -> Vec<LineSegment> {
        points
            .windows(2)
            .map(|w| LineSegment::new(w[0], w[1], srgb8(color, 1.0), width_px))
            .collect()
    }

    /// The frame.
    pub fn frame<'a>(&self, content: &CostMapContent<'a>) -> FrameDesc<'a> {
        let px = (content.height_px as f32 / 720.0).clamp(0.6, 3.0);
        let mut meshes = vec![
            MeshInstance {
                geometry: Arc::clone(&self.surface),
                world_from_model: glam::Mat4::IDENTITY,
                color: [1.0; 4],
            },
            MeshInstance {
                geometry: Arc::clone(&self.skirt),
                world_from_model: glam::Mat4::IDENTITY,
                color: srgb8(SKIRT, 1.0),
            },
        ];
        if self.has_obstacles {
            meshes.push(MeshInstance {
                geometry: Arc::clone(&self.walls),
                world_from_model: glam::Mat4::IDENTITY,
                color: srgb8(OBSTACLE, 1.0),
            });
        }
        let ends = [(content.start, START_GHOST), (content.goal, GOAL_GHOST)];
        for ((p, color), valid) in ends.into_iter().zip(content.ends_valid) {
            let color = if valid { color } else { INVALID_GHOST };
            if let Some(p) = p {
                let centre = self.lifted(&p, ENDPOINT_RADIUS);
                meshes.push(MeshInstance {
                    geometry: Arc::clone(&self.endpoint),
                    world_from_model: glam::Mat4::from_translation(centre),
                    color: srgb8(color, 1.0),
                });
            }
        }
        let mut lines = vec![LineBatch {
            label: "contours",
            segments: self
                .contours
                .iter()
                .map(|s| {
                    let mut s = *s;
                    s.a.width_px *= px;
                    s.b.width_px *= px;
                    s
                })
                .collect(),
            writes_depth: false,
        }];
        if let Some(path) = content.path {
            let points: Vec<Vec3> = path
                .windows(2)
                .flat_map(|w| {
                    let mut piece = self.on_surface(&w[0], &w[1], PATH_LIFT);
                    piece.pop();
                    piece
                })
                .chain(path.last().map(|p| self.lifted(p, PATH_LIFT)))
                .collect();
            lines.push(LineBatch {
                label: "path outline",
                segments: Self::polyline(&points, OUTLINE, PATH_OUTLINE_WIDTH_PX * px),
                writes_depth: false,
            });
            lines.push(LineBatch {
                label: "path",
                segments: Self::polyline(&points, PATH, PATH_WIDTH_PX * px),
                writes_depth: true,
            });
        }
        if let Some(step) = &content.step {
            let towards = self.on_surface(&step.q_near, &step.q_rand, PATH_LIFT);
            lines.push(LineBatch {
                label: "q_near to q_rand",
                segments: Self::polyline(&towards, Q_RAND, STEP_LINE_WIDTH_PX * px),
                writes_depth: false,
            });
            let marked = [
                Some((step.q_rand, Q_RAND)),
                Some((step.q_near, Q_NEAR)),
                step.q_new.map(|q| (q, Q_NEW)),
            ];
            let size = MARKER_PX * px;
            let dot = |p: &[f64; 2], color: [u8; 3], width: f32| {
                let at = self.marker_point(p);
                LineSegment::new(at, at, srgb8(color, 1.0), width)
            };
            lines.push(LineBatch {
                label: "step marker pins",
                segments: marked
                    .iter()
                    .flatten()
                    .map(|(p, c)| {
                        let foot = self.lifted(p, TREE_LIFT);
                        LineSegment::new(
                            foot,
                            self.marker_point(p),
                            srgb8(*c, 1.0),
                            PIN_WIDTH_PX * px,
                        )
                    })
                    .collect(),
                writes_depth: true,
            });
            lines.push(LineBatch {
                label: "step marker outlines",
                segments: marked
                    .iter()
                    .flatten()
                    .map(|(p, _)| dot(p, OUTLINE, size + MARKER_OUTLINE_PX * px))
                    .collect(),
                writes_depth: false,
            });
            lines.push(LineBatch {
                label: "step markers",
                segments: marked
                    .iter()
                    .flatten()
                    .map(|(p, c)| dot(p, *c, size))
                    .collect(),
                writes_depth: true,
            });
        }
        let tree = content.tree.map_or(TreeLines::EMPTY, |t| {
            let mut lines = t.lines(TREE_WIDTH_PX * px);
            lines.value_range = (self.scale.ln_low as f32, self.scale.ln_high as f32);
            lines
        });
        let overlay = content
            .status
            .as_ref()
            .map(|status| self.overlay(status, content));
        FrameDesc {
            camera: content.camera,
            background: srgb8(BACKGROUND, 1.0),
            // From the right and a little behind the eye: the flanks facing left darken.
            light_towards: Vec3::new(0.75, -0.3, 0.6),
            meshes,
            tree,
            tree_outline: content.tree.map(|_| TreeOutline {
                color: srgb8(TREE_OUTLINE, 1.0),
                width_px: (TREE_WIDTH_PX + 2.0 * TREE_OUTLINE_PX) * px,
            }),
            lines,
            overlay,
        }
    }

    fn overlay(&self, status: &[String], content: &CostMapContent<'_>) -> Overlay {
        let opaque = |c: [u8; 3]| -> Srgba8 { [c[0], c[1], c[2], 255] };
        let steps = 32;
        let (lo, hi) = self.scale.bounds();
        let mut lines = status.to_vec();
        lines.push(format!("cost range {lo:.3e} .. {hi:.3e}"));
        let mut swatches = Vec::new();
        if content.path.is_some() {
            swatches.push(("path".to_string(), opaque(PATH)));
        }
        if content.start.is_some() {
            swatches.push(("start".to_string(), opaque(START_GHOST)));
        }
        if content.goal.is_some() {
            swatches.push(("goal".to_string(), opaque(GOAL_GHOST)));
        }
        if self.has_obstacles {
            swatches.push(("obstacle".to_string(), opaque(OBSTACLE)));
        }
        if let Some(step) = &content.step {
            swatches.push(("q_rand".to_string(), opaque(Q_RAND)));
            swatches.push(("q_near".to_string(), opaque(Q_NEAR)));
            if step.q_new.is_some() {
                swatches.push(("q_new".to_string(), opaque(Q_NEW)));
            }
        }
        Overlay {
            title: self.title.clone(),
            lines,
            color_bars: vec![ColorBar {
                title: "landscape and tree: cost (log scale)".into(),
                gradient: (0..steps)
                    .map(|k| {
                        let [r, g, b] = colormap::viridis(k as f32 / (steps - 1) as f32);
                        opaque([r, g, b].map(|x| (x * 255.0).round() as u8))
                    })
                    .collect(),
                low_label: format!("{lo:.2e}"),
                high_label: format!("{hi:.2e}"),
            }],
            swatches,
        }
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spaces::Hill;

    fn map() -> CostMap {
        CostMap {
            min: [0.0, 0.0],
            max: [20.0, 10.0],
            base: 2.0,
            hills: vec![Hill {
                centre: [10.0, 5.0],
                height: 8.0,
                sigma: 2.0,
            }],
            discs: vec![([4.0, 4.0], 1.0)],
            floor: 0.1,
            ..CostMap::default()
        }
    }

    #[test]
    fn the_grid_follows_the_longer_side_and_the_relief_the_cost() {
        let b = CostMapFrameBuilder::with_cells(&map(), "m", 40).expect("a map");
        assert_eq!(b.field.cells(), [40, 20]);
        assert!(b.has_obstacles());
        let (lo, hi) = b.cost_scale().bounds();
        assert!(
            (lo - 2.0).abs() < 1e-3 && hi > 9.5 && hi <= 10.0 + 1e-9,
            "{lo} {hi}"
        );
        let top = b.surface_point(&[10.0, 5.0]).z;
        let plain = b.surface_point(&[18.0, 1.0]).z;
        assert!((top - RELIEF_FRACTION * 20.0).abs() < 0.05, "{top}");
        assert!(plain.abs() < 0.01, "{plain}");
        assert!(b.tree_point(&[18.0, 1.0])[2] > plain);
        let (vmin, vmax) = b.view_box();
        assert!(vmin.z < 0.0 && vmax.z > top);
    }

    #[test]
    fn bad_maps_are_refused() {
        let mut m = map();
        m.max = [0.0, 10.0];
        assert!(matches!(
            CostMapFrameBuilder::new(&m, "m"),
            Err(CostMapFrameError::Bounds { .. })
        ));
        assert!(matches!(
            CostMapFrameBuilder::with_cells(&map(), "m", 1),
            Err(CostMapFrameError::Cells(1))
        ));
        let mut blocked = map();
        blocked.discs = vec![([10.0, 5.0], 100.0)];
        assert!(matches!(
            CostMapFrameBuilder::with_cells(&blocked, "m", 8),
            Err(CostMapFrameError::NoCost)
        ));
    }

    #[test]
    fn the_tree_uses_the_landscape_scale_and_the_legend_names_the_markers() {
        let b = CostMapFrameBuilder::with_cells(&map(), "valleys", 16).expect("a map");
        let mut tree = TreeSegments::new(3);
        tree.push_edge(
            (b.tree_point(&[1.0, 1.0]), 2.5),
            (b.tree_point(&[2.0, 1.0]), 3.0),
        );
        let content = CostMapContent {
            ends_valid: [true, true],
            camera: b.camera(1.5),
            tree: Some(&tree),
            path: Some(&[[1.0, 1.0], [19.0, 9.0]]),
            start: Some([1.0, 1.0]),
            goal: Some([19.0, 9.0]),
            step: Some(StepMarkers {
                q_rand: [15.0, 2.0],
                q_near: [2.0, 1.0],
                q_new: None,
            }),
            status: Some(vec!["planner trrt".into()]),
            height_px: 720,
        };
        let f = b.frame(&content);
        let s = b.cost_scale();
        assert_eq!(f.tree.value_range, (s.ln_low as f32, s.ln_high as f32));
        assert_ne!(f.tree.value_range, tree.lines(1.0).value_range);
        let overlay = f.overlay.expect("an overlay");
        assert_eq!(overlay.title, "valleys");
        let names: Vec<&str> = overlay.swatches.iter().map(|(n, _)| n.as_str()).collect();
        assert_eq!(
            names,
            ["path", "start", "goal", "obstacle", "q_rand", "q_near"]
        );
        // The path lies on the surface: every point above the ground under it.
        let path = f.lines.iter().find(|l| l.label == "path").expect("a path");
        assert!(path.segments.len() >= 15, "cut into cell-sized pieces");
        for s in &path.segments {
            let [x, y, z] = s.a.position;
            assert!(z > b.field.height_at(x, y));
        }
        let markers = f.lines.iter().find(|l| l.label == "step markers");
        assert_eq!(markers.map(|l| l.segments.len()), Some(2));
    }
}
