//! Scene, crane, tree and path → a [`FrameDesc`]: the only place that knows both what a
//! FlyCrane is and how the renderer wants it. It owns the geometry made from a scene (built
//! once: obstacles, the load, the platform, the quadrotors, the ground and its grid), the
//! colours that carry meaning (cables by tension margin; the ghosts and the path are
//! [`crate::render::palette`]'s) and the overlay's legends. The tree comes as
//! [`TreeSegments`].

use crate::model::{Configuration, Crane, CraneState, Mat3, Vec3 as MVec3};
use crate::render::colormap::{
    self, INFEASIBLE_GREY, LogScale, margin_srgb, srgb8, tension_margin, tension_margin_color,
};
use crate::render::frame::{ColorBar, Gauge, Gauges, Rgba, Srgba8};
use crate::render::palette::{
    BACKGROUND, GHOST_ALPHA, GOAL_GHOST, INVALID_GHOST, PATH, START_GHOST,
};
use crate::render::primitives;
use crate::render::{
    Camera, FrameDesc, Geometry, LineBatch, LineSegment, MeshInstance, Overlay, TreeLines,
};
use crate::scene::{Body, Scene, Shape};
use crate::views::TreeSegments;
use glam::{Mat4, Quat, Vec3};
use std::sync::Arc;

/// The path's dark outline.
const PATH_OUTLINE: [u8; 3] = [25, 25, 25];
const OBSTACLE: [u8; 3] = [178, 170, 160];
const GROUND: [u8; 3] = [222, 224, 214];
const GRID: [u8; 3] = [160, 164, 156];
const PLATFORM: [u8; 3] = [70, 82, 100];
const LOAD: [u8; 3] = [196, 136, 70];
const ROBOT_BODY: [u8; 3] = [45, 45, 52];
const ROTORS: [u8; 3] = [105, 110, 125];

/// Widths in pixels at a 720-pixel-tall picture; [`FrameBuilder::frame`] scales them.
const CABLE_WIDTH_PX: f32 = 3.0;
const GHOST_CABLE_WIDTH_PX: f32 = 1.5;
const TREE_WIDTH_PX: f32 = 1.5;
const PATH_WIDTH_PX: f32 = 5.0;
const PATH_OUTLINE_WIDTH_PX: f32 = 8.5;
const GRID_WIDTH_PX: f32 = 1.0;
/// The world axes x, y, z (red, green, blue), 1 m long from the origin, on the ground.
const AXES: [[u8; 3]; 3] = [[215, 50, 40], [40, 160, 60], [40, 90, 220]];
const AXIS_WIDTH_PX: f32 = 3.0;
/// The grid's spacing and the axes' length, m (the overlay says so).
const GRID_SPACING_M: f32 = 1.0;

fn v3(v: &MVec3) -> Vec3 {
    Vec3::new(v.x as f32, v.y as f32, v.z as f32)
}

fn m4(rotation: &Mat3, translation: &MVec3) -> Mat4 {
    let r = glam::Mat3::from_cols(
        v3(&rotation.column(0).into_owned()),
        v3(&rotation.column(1).into_owned()),
        v3(&rotation.column(2).into_owned()),
    );
    Mat4::from_cols(
        r.x_axis.extend(0.0),
        r.y_axis.extend(0.0),
        r.z_axis.extend(0.0),
        v3(translation).extend(1.0),
    )
}

/// The geometry of a scene body's shape, in the body's frame.
pub fn shape_geometry(shape: &Shape) -> Geometry {
    match shape {
        Shape::Box { half_extents } => primitives::cuboid(v3(half_extents)),
        Shape::Sphere { radius } => primitives::sphere(*radius as f32),
        Shape::Cylinder {
            radius,
            half_height,
        } => primitives::cylinder(*radius as f32, *half_height as f32),
        Shape::Capsule {
            radius,
            half_height,
        } => primitives::capsule(*radius as f32, *half_height as f32),
        Shape::Mesh(mesh) => primitives::triangle_soup(&mesh.vertices, &mesh.triangles),
    }
}

fn body_mesh(body: &Body) -> (Arc<Geometry>, Mat4) {
    (
        Arc::new(shape_geometry(&body.shape)),
        m4(&body.rotation, &body.translation),
    )
}

/// What one frame shows beyond the scene itself.
#[derive(Clone, Debug)]
pub struct FrameContent<'a> {
    /// The camera.
    pub camera: Camera,
    /// The FlyCrane drawn solid (with its cables coloured by tension margin).
    pub crane_at: Option<Configuration>,
    /// The start and goal ghosts, each with whether it is valid (an invalid one is drawn
    /// red); `None`: the scene's own start and goal.
    pub ends: Option<[(Configuration, bool); 2]>,
    /// The tree.
    pub tree: Option<&'a TreeSegments>,
    /// The solution path, drawn thick.
    pub path: Option<&'a [Configuration]>,
    /// The overlay's text under the scene's name (planner, N, X, …); `None`: no overlay.
    pub status: Option<Vec<String>>,
    /// The picture's height in pixels (line widths scale with it).
    pub height_px: u32,
    /// The overlay shows `crane_at`'s cable tension ranges as gauges.
    pub gauges: bool,
}

/// Builds frames of one scene.
pub struct FrameBuilder {
    name: String,
    crane: Crane,
    start: Configuration,
    goal: Configuration,
    obstacles: Vec<(Arc<Geometry>, Mat4)>,
    load: Option<(Arc<Geometry>, Mat4)>,
    platform: Arc<Geometry>,
    robot_body: Arc<Geometry>,
    rotors: Arc<Geometry>,
    ground: (Arc<Geometry>, Mat4),
    grid: Vec<LineSegment>,
    /// Where the world axes start (the grid's first corner).
    axes_at: Vec3,
    view_box: (Vec3, Vec3),
    /// How far the robots reach above the platform (the longest cable and a robot), m.
    reach: f32,
    /// Each obstacle's box (world), in `obstacles`' order.
    obstacle_boxes: Vec<(Vec3, Vec3)>,
}

impl FrameBuilder {
    /// The scene's geometry, made once.
    pub fn new(scene: &Scene) -> Self {
        let params = scene.crane.params();
        let distinct = scene.crane.distinct_attachments();
        let polygon: Vec<[f32; 2]> = distinct
            .iter()
            .map(|&i| {
                let b = v3(&params.attachments[i]);
                [b.x, b.y]
            })
            .collect();
        let platform = Arc::new(primitives::prism(&polygon, 0.04));
        let (robot_body, rotors) = primitives::quadrotor(scene.robot_radius as f32);
        let obstacles: Vec<_> = scene.obstacles.iter().map(body_mesh).collect();
        let load = scene.load.as_ref().map(body_mesh);

        let lo = v3(&scene.bounds.position_min);
        let hi = v3(&scene.bounds.position_max);
        let reach = params.cable_lengths.iter().fold(0.0f64, |m, &l| m.max(l)) as f32;
        // The box the camera fits: where platforms may go, the robots above, the ground.
        let mut view_min = Vec3::new(lo.x, lo.y, 0.0f32.min(lo.z));
        let mut view_max = hi + Vec3::Z * (reach + scene.robot_radius as f32);
        let (clip_lo, clip_hi) = (lo - Vec3::splat(2.0), hi + Vec3::splat(2.0));
        for (g, m) in &obstacles {
            for p in &g.positions {
                let w = m.transform_point3(Vec3::from(*p)).clamp(clip_lo, clip_hi);
                view_min = view_min.min(w);
                view_max = view_max.max(w);
            }
        }
        let margin = 2.0;
        let (gmin, gmax) = (
            [view_min.x - margin, view_min.y - margin],
            [view_max.x + margin, view_max.y + margin],
        );
        let ground = primitives::rectangle(gmin, gmax);
        let mut grid = primitives::grid(
            [gmin[0].ceil(), gmin[1].ceil()],
            [gmax[0].floor(), gmax[1].floor()],
            GRID_SPACING_M,
            0.0,
            srgb8(GRID, 1.0),
            GRID_WIDTH_PX,
        );
        let axes_at = Vec3::new(gmin[0].ceil(), gmin[1].ceil(), 0.0);
        let obstacle_boxes = obstacles
            .iter()
            .map(|(g, m)| {
                let world = g
                    .positions
                    .iter()
                    .map(|p| m.transform_point3(Vec3::from(*p)));
                world.fold((Vec3::INFINITY, Vec3::NEG_INFINITY), |(lo, hi), w| {
                    (lo.min(w), hi.max(w))
                })
            })
            .collect();
        grid.extend(world_axes(axes_at));
        Self {
            name: scene.name.clone(),
            crane: scene.crane.clone(),
            start: scene.start,
            goal: scene.goal,
            obstacles,
            load,
            platform,
            robot_body: Arc::new(robot_body),
            rotors: Arc::new(rotors),
            ground: (Arc::new(ground), Mat4::from_translation(Vec3::Z * -0.01)),
            grid,
            axes_at,
            view_box: (view_min, view_max),
            reach: reach + scene.robot_radius as f32,
            obstacle_boxes,
        }
    }

    /// The box a picture of the platform at `points` frames: the points, the robots above
    /// them and the ground below, with a margin of half the robots' reach around.
    pub fn focus_box(&self, points: &[[f32; 3]]) -> (Vec3, Vec3) {
        let Some((lo, hi)) = crate::views::framing::bounds(points) else {
            return self.view_box;
        };
        let side = Vec3::new(self.reach * 0.5, self.reach * 0.5, 0.0);
        (
            (lo - side).with_z(0.0f32.min(lo.z)),
            hi + side + Vec3::Z * self.reach,
        )
    }

    /// Makes see-through each obstacle that stands between `frame`'s eye and one of the
    /// platform positions `points` (or the robots above them), unless the point lies inside
    /// it: a test on the obstacle's box, so a concave one may be see-through where it would
    /// only nearly hide them. The obstacles are the meshes after the ground, as
    /// [`Self::frame`] lays them out.
    pub fn reveal(&self, frame: &mut FrameDesc<'_>, points: &[[f32; 3]]) {
        let eye = frame.camera.eye();
        let targets: Vec<Vec3> = points
            .iter()
            .flat_map(|p| {
                let p = Vec3::from(*p);
                [p, p + Vec3::Z * self.reach * 0.8]
            })
            .collect();
        for (k, &(lo, hi)) in self.obstacle_boxes.iter().enumerate() {
            let hides = targets
                .iter()
                .any(|&t| !inside(t, lo, hi) && segment_meets_box(eye, t, lo, hi));
            if let (true, Some(mesh)) = (hides, frame.meshes.get_mut(k + 1)) {
                mesh.color[3] = SEE_THROUGH_ALPHA;
            }
        }
    }

    /// The box the default camera fits (world, m).
    pub fn view_box(&self) -> (Vec3, Vec3) {
        self.view_box
    }

    /// The default camera for a picture of `aspect` (width / height).
    pub fn camera(&self, aspect: f32) -> Camera {
        Camera::fit(self.view_box.0, self.view_box.1, aspect)
    }

    /// The platform frame at `q` (platform → world).
    pub fn platform_frame(&self, q: &Configuration) -> Mat4 {
        m4(&q.rotation(), &q.position)
    }

    /// The world position of the platform's centre P and of each robot at `q`.
    pub fn points(&self, q: &Configuration) -> (Vec3, [Vec3; 3]) {
        let s = CraneState::new(&self.crane, q);
        (v3(&s.position), s.robots.map(|r| v3(&r)))
    }

    /// The cables' ends at `q`: (platform attachment, robot), world.
    pub fn cables(&self, q: &Configuration) -> [(Vec3, Vec3); 6] {
        let s = CraneState::new(&self.crane, q);
        std::array::from_fn(|i| (v3(&s.attachments[i]), v3(&s.cable_top(i))))
    }

    /// Each cable's tension margin in 0..=1 at `q` (0: at a limit), or `None` where the
    /// configuration is statically infeasible (singular, a tension or a thrust out of range).
    pub fn cable_margins(&self, q: &Configuration) -> Option<[f32; 6]> {
        let eval = self.crane.evaluate(q);
        if !eval.is_feasible(&self.crane) {
            return None;
        }
        let s = eval.statics.ok()?;
        let p = self.crane.params();
        Some(std::array::from_fn(|i| {
            tension_margin(
                s.tension_min[i],
                s.tension_max[i],
                p.tension_min[i],
                p.tension_max[i],
            )
        }))
    }

    /// The six cables' tension ranges `[t_min, t_max]` at `q` (Eq. 4–6) on the axis
    /// `[lowest f_min, highest f_max]`, each coloured by its margin; `None` where `q` is
    /// statically infeasible.
    pub fn tension_gauges(&self, q: &Configuration) -> Option<Gauges> {
        let margins = self.cable_margins(q)?;
        let s = self.crane.evaluate(q).statics.ok()?;
        let p = self.crane.params();
        let lo = p.tension_min.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = p
            .tension_max
            .iter()
            .copied()
            .fold(f64::NEG_INFINITY, f64::max);
        let at = |t: f64| ((t - lo) / (hi - lo).max(1e-12)) as f32;
        Some(Gauges {
            title: format!("cables: tension range in [{lo}, {hi}] N"),
            bars: (0..6)
                .map(|i| Gauge {
                    label: format!("cable {}", i + 1),
                    low: at(s.tension_min[i]),
                    high: at(s.tension_max[i]),
                    color: {
                        let [r, g, b] = margin_srgb(margins[i]);
                        [r, g, b, 255]
                    },
                    value: format!("{:.2}-{:.2}", s.tension_min[i], s.tension_max[i]),
                })
                .collect(),
        })
    }

    /// The colour each cable is drawn in at `q` (linear).
    pub fn cable_colors(&self, q: &Configuration) -> [Rgba; 6] {
        let margins = self.cable_margins(q);
        std::array::from_fn(|i| tension_margin_color(margins.map(|m| m[i])))
    }

    /// Adds a FlyCrane at `q`: platform, load and robots; all in `tint` when given
    /// (a ghost), else in their own colours.
    fn add_crane(&self, meshes: &mut Vec<MeshInstance>, q: &Configuration, tint: Option<Rgba>) {
        let frame = self.platform_frame(q);
        let color = |own: [u8; 3]| tint.unwrap_or_else(|| srgb8(own, 1.0));
        meshes.push(MeshInstance {
            geometry: Arc::clone(&self.platform),
            world_from_model: frame,
            color: color(PLATFORM),
        });
        if let Some((g, m)) = &self.load {
            meshes.push(MeshInstance {
                geometry: Arc::clone(g),
                world_from_model: frame * *m,
                color: color(LOAD),
            });
        }
        let (_, robots) = self.points(q);
        let r = q.rotation();
        let yaw = (r[(1, 0)] as f32).atan2(r[(0, 0)] as f32);
        for robot in robots {
            let m = Mat4::from_rotation_translation(Quat::from_rotation_z(yaw), robot);
            meshes.push(MeshInstance {
                geometry: Arc::clone(&self.robot_body),
                world_from_model: m,
                color: color(ROBOT_BODY),
            });
            meshes.push(MeshInstance {
                geometry: Arc::clone(&self.rotors),
                world_from_model: m,
                color: color(ROTORS),
            });
        }
    }

    /// The frame.
    pub fn frame<'a>(&self, content: &FrameContent<'a>) -> FrameDesc<'a> {
        // Line widths follow the picture's height, up to the largest (8192 pixels).
        let scale = (content.height_px as f32 / 720.0).clamp(0.6, 12.0);
        let mut meshes = vec![MeshInstance {
            geometry: Arc::clone(&self.ground.0),
            world_from_model: self.ground.1,
            color: srgb8(GROUND, 1.0),
        }];
        for (g, m) in &self.obstacles {
            meshes.push(MeshInstance {
                geometry: Arc::clone(g),
                world_from_model: *m,
                color: srgb8(OBSTACLE, 1.0),
            });
        }
        let mut lines = vec![LineBatch {
            label: "grid",
            segments: self
                .grid
                .iter()
                .map(|s| {
                    let mut s = *s;
                    s.a.width_px *= scale;
                    s.b.width_px *= scale;
                    s
                })
                .collect(),
            writes_depth: true,
        }];
        if let Some(q) = &content.crane_at {
            self.add_crane(&mut meshes, q, None);
            let colors = self.cable_colors(q);
            lines.push(LineBatch {
                label: "cables",
                segments: self
                    .cables(q)
                    .iter()
                    .zip(colors)
                    .map(|(&(a, b), c)| LineSegment::new(a, b, c, CABLE_WIDTH_PX * scale))
                    .collect(),
                writes_depth: true,
            });
        }
        let ends = content
            .ends
            .unwrap_or([(self.start, true), (self.goal, true)]);
        for ((q, valid), tint) in ends.iter().zip([START_GHOST, GOAL_GHOST]) {
            let c = srgb8(if *valid { tint } else { INVALID_GHOST }, GHOST_ALPHA);
            self.add_crane(&mut meshes, q, Some(c));
            lines.push(LineBatch {
                label: "ghost cables",
                segments: self
                    .cables(q)
                    .iter()
                    .map(|&(a, b)| LineSegment::new(a, b, c, GHOST_CABLE_WIDTH_PX * scale))
                    .collect(),
                writes_depth: false,
            });
        }
        if let Some(path) = content.path {
            let points: Vec<Vec3> = path.iter().map(|q| v3(&q.position)).collect();
            for (label, color, width, writes_depth) in [
                ("path outline", PATH_OUTLINE, PATH_OUTLINE_WIDTH_PX, false),
                ("path", PATH, PATH_WIDTH_PX, true),
            ] {
                lines.push(LineBatch {
                    label,
                    segments: points
                        .windows(2)
                        .map(|w| LineSegment::new(w[0], w[1], srgb8(color, 1.0), width * scale))
                        .collect(),
                    writes_depth,
                });
            }
        }
        let tree = content
            .tree
            .map_or(TreeLines::EMPTY, |t| t.lines(TREE_WIDTH_PX * scale));
        let overlay = content.status.as_ref().map(|status| {
            let gauges = content
                .crane_at
                .filter(|_| content.gauges)
                .and_then(|q| self.tension_gauges(&q));
            Overlay {
                gauges,
                ..self.overlay(status, content.tree.and_then(|t| t.scale()))
            }
        });
        FrameDesc {
            camera: content.camera,
            background: srgb8(BACKGROUND, 1.0),
            light_towards: Vec3::new(-0.35, -0.55, 0.9),
            meshes,
            tree,
            tree_outline: None,
            lines,
            overlay,
        }
    }

    fn overlay(&self, status: &[String], costs: Option<LogScale>) -> Overlay {
        let opaque = |c: [u8; 3]| -> Srgba8 { [c[0], c[1], c[2], 255] };
        let steps = 32;
        let mut color_bars = Vec::new();
        let mut lines = status.to_vec();
        let [x, y] = [self.axes_at.x, self.axes_at.y];
        lines.push(format!(
            "grid {GRID_SPACING_M} m; axes x y z (red green blue) at ({x}, {y})"
        ));
        if let Some(scale) = costs {
            let (lo, hi) = scale.bounds();
            lines.push(format!("cost range {lo:.3e} .. {hi:.3e}"));
            color_bars.push(ColorBar {
                title: "tree: node cost (log scale)".into(),
                gradient: (0..steps)
                    .map(|k| {
                        let [r, g, b] = colormap::viridis(k as f32 / (steps - 1) as f32);
                        [r, g, b].map(|x| (x * 255.0).round() as u8)
                    })
                    .map(opaque)
                    .collect(),
                low_label: format!("{lo:.2e}"),
                high_label: format!("{hi:.2e}"),
            });
        }
        color_bars.push(ColorBar {
            title: "cables: tension margin".into(),
            gradient: (0..steps)
                .map(|k| opaque(margin_srgb(k as f32 / (steps - 1) as f32)))
                .collect(),
            low_label: "at a limit".into(),
            high_label: "mid-range".into(),
        });
        Overlay {
            title: self.name.clone(),
            lines,
            color_bars,
            gauges: None,
            swatches: vec![
                ("path".into(), opaque(PATH)),
                ("start".into(), opaque(START_GHOST)),
                ("goal".into(), opaque(GOAL_GHOST)),
                ("infeasible".into(), opaque(INFEASIBLE_GREY)),
            ],
        }
    }
}

/// The world axes from `at` (the grid's first corner, where the scene does not hide them),
/// [`GRID_SPACING_M`] long, a hair above the ground.
/// The opacity of an obstacle that would hide the start, the goal or the path in a picture.
const SEE_THROUGH_ALPHA: f32 = 0.3;

/// Whether `p` lies in the box `lo`..`hi`.
fn inside(p: Vec3, lo: Vec3, hi: Vec3) -> bool {
    p.cmpge(lo).all() && p.cmple(hi).all()
}

/// Whether the segment from `a` to `b` meets the box `lo`..`hi` (the slab test).
fn segment_meets_box(a: Vec3, b: Vec3, lo: Vec3, hi: Vec3) -> bool {
    let d = b - a;
    let (mut t0, mut t1) = (0.0f32, 1.0f32);
    for k in 0..3 {
        if d[k].abs() < 1e-9 {
            if a[k] < lo[k] || a[k] > hi[k] {
                return false;
            }
            continue;
        }
        let (mut near, mut far) = ((lo[k] - a[k]) / d[k], (hi[k] - a[k]) / d[k]);
        if near > far {
            std::mem::swap(&mut near, &mut far);
        }
        t0 = t0.max(near);
        t1 = t1.min(far);
        if t0 > t1 {
            return false;
        }
    }
    true
}

fn world_axes(at: Vec3) -> impl Iterator<Item = LineSegment> {
    let origin = at + Vec3::Z * 0.005;
    [Vec3::X, Vec3::Y, Vec3::Z]
        .into_iter()
        .zip(AXES)
        .map(move |(axis, color)| {
            LineSegment::new(
                origin,
                origin + axis * GRID_SPACING_M,
                srgb8(color, 1.0),
                AXIS_WIDTH_PX,
            )
        })
}
