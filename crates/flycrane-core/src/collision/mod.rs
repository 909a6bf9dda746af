//! The static collision world of a scene and the per-configuration collision queries
//! (parry3d, f32).
//!
//! Checked at one configuration (docs/design.md §Collision): robots (spheres of `robot_radius`), cables
//! (capsules of `cable_radius` from robot to attachment point), the platform (a prism of
//! [`PLATFORM_THICKNESS`] over its attachment points) and the load against the obstacles;
//! robots against each other; cables against the load. A cable ends on the platform, so its
//! last [`CABLE_END_CLEARANCE`] is left out of the cable-load test: a load that touches an
//! attachment point would otherwise always collide. Mesh obstacles are surfaces: a body wholly
//! inside a closed mesh without touching a triangle is not seen.
//!
//! The obstacles sit in a BVH built once; a query allocates nothing. This module knows
//! crane geometry (positions from the model) and shapes (from the scene), not statics or
//! planning.

use crate::model::{CraneState, Mat3, ROBOT_CABLES, Vec3};
use crate::scene::{Body, Scene, Shape as SceneShape};
use parry3d::bounding_volume::Aabb;
use parry3d::math::{Pose, Rot3, Vector};
use parry3d::partitioning::{Bvh, BvhBuildStrategy};
use parry3d::query::intersection_test;
use parry3d::shape::{Ball, Capsule, Cuboid, Cylinder, Shape, SharedShape, TriMesh};
use std::fmt;
use std::ops::ControlFlow;

/// Thickness of the platform's collision prism, m.
pub const PLATFORM_THICKNESS: f64 = 0.02;
/// Length of each cable's platform end left out of the cable-load test, m.
pub const CABLE_END_CLEARANCE: f64 = 0.02;

/// One collision found at a configuration. Indices are 1-based (cables, robots, obstacles in
/// file order), as users count them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Contact {
    /// A robot touches an obstacle.
    RobotObstacle {
        /// 1-based robot.
        robot: usize,
        /// 1-based obstacle.
        obstacle: usize,
    },
    /// A cable touches an obstacle.
    CableObstacle {
        /// 1-based cable.
        cable: usize,
        /// 1-based obstacle.
        obstacle: usize,
    },
    /// The platform touches an obstacle.
    PlatformObstacle {
        /// 1-based obstacle.
        obstacle: usize,
    },
    /// The load touches an obstacle.
    LoadObstacle {
        /// 1-based obstacle.
        obstacle: usize,
    },
    /// Two robots touch.
    Robots {
        /// 1-based robot.
        a: usize,
        /// 1-based robot.
        b: usize,
    },
    /// A cable passes through the load.
    CableLoad {
        /// 1-based cable.
        cable: usize,
    },
}

impl fmt::Display for Contact {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Contact::RobotObstacle { robot, obstacle } => {
                write!(f, "robot {robot} collides with obstacle {obstacle}")
            }
            Contact::CableObstacle { cable, obstacle } => {
                write!(f, "cable {cable} collides with obstacle {obstacle}")
            }
            Contact::PlatformObstacle { obstacle } => {
                write!(f, "platform collides with obstacle {obstacle}")
            }
            Contact::LoadObstacle { obstacle } => {
                write!(f, "load collides with obstacle {obstacle}")
            }
            Contact::Robots { a, b } => write!(f, "robots {a} and {b} collide"),
            Contact::CableLoad { cable } => write!(f, "cable {cable} collides with the load"),
        }
    }
}

struct Obstacle {
    shape: SharedShape,
    pose: Pose,
}

/// The static world of one scene and the crane's own collision bodies.
pub struct CollisionWorld {
    obstacles: Vec<Obstacle>,
    bvh: Bvh,
    /// The load's shape and its pose in the platform frame.
    load: Option<(SharedShape, Pose)>,
    /// The highest point of the load above the platform plane (platform-frame Z of its
    /// bounding box's top), plus the cable radius: a cable whose two ends are both higher
    /// cannot touch it.
    load_top: f64,
    /// The platform-frame Z of each attachment point.
    attachment_heights: [f64; 6],
    /// The platform prism, in the platform frame.
    platform: Option<SharedShape>,
    robot: Ball,
    robot_radius: f64,
    cable_radius: f32,
}

impl fmt::Debug for CollisionWorld {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("CollisionWorld")
            .field("obstacles", &self.obstacles.len())
            .field("load", &self.load.is_some())
            .finish()
    }
}

fn v32(v: &Vec3) -> Vector {
    Vector::new(v.x as f32, v.y as f32, v.z as f32)
}

fn rot32(m: &Mat3) -> Rot3 {
    let q = nalgebra::UnitQuaternion::from_rotation_matrix(
        &nalgebra::Rotation3::from_matrix_unchecked(*m),
    );
    Rot3::from_xyzw(q.i as f32, q.j as f32, q.k as f32, q.w as f32).normalize()
}

fn pose32(translation: &Vec3, rotation: &Mat3) -> Pose {
    Pose::from_parts(v32(translation), rot32(rotation))
}

/// A scene body as a parry shape and its pose (in the frame the body is given in).
fn body_shape(body: &Body) -> SharedShape {
    match &body.shape {
        SceneShape::Box { half_extents } => SharedShape::new(Cuboid::new(v32(half_extents))),
        SceneShape::Sphere { radius } => SharedShape::new(Ball::new(*radius as f32)),
        SceneShape::Cylinder {
            radius,
            half_height,
        } => SharedShape::new(Cylinder::new(*half_height as f32, *radius as f32)),
        SceneShape::Capsule {
            radius,
            half_height,
        } => SharedShape::new(Capsule::new_z(*half_height as f32, *radius as f32)),
        SceneShape::Mesh(mesh) => {
            let vertices = mesh
                .vertices
                .iter()
                .map(|p| Vector::new(p[0], p[1], p[2]))
                .collect();
            match TriMesh::new(vertices, mesh.triangles.clone()) {
                Ok(t) => SharedShape::new(t),
                // The scene loader already refused meshes without triangles; a mesh parry still
                // cannot index degenerates to its bounding box rather than vanishing.
                Err(_) => {
                    let aabb = Aabb::from_points(
                        mesh.vertices.iter().map(|p| Vector::new(p[0], p[1], p[2])),
                    );
                    SharedShape::new(Cuboid::new(aabb.half_extents()))
                }
            }
        }
    }
}

/// True when the shapes intersect. Pairs parry cannot test count as touching: the world
/// never reports a false "free".
fn touches(pose1: &Pose, shape1: &dyn Shape, pose2: &Pose, shape2: &dyn Shape) -> bool {
    intersection_test(pose1, shape1, pose2, shape2).map_or(true, |r| r.intersecting)
}

/// The body's pose; parry's cylinder stands on Y, ours on Z, so it is turned by Rx(90°).
fn body_pose(body: &Body) -> Pose {
    let pose = pose32(&body.translation, &body.rotation);
    match body.shape {
        SceneShape::Cylinder { .. } => {
            pose * Pose::from_rotation(Rot3::from_rotation_x(std::f32::consts::FRAC_PI_2))
        }
        _ => pose,
    }
}

impl CollisionWorld {
    /// Builds the world of `scene`: its obstacles in a BVH, its load and platform bodies.
    pub fn from_scene(scene: &Scene) -> Self {
        Self::new(
            &scene.crane.params().attachments,
            scene.load.as_ref(),
            &scene.obstacles,
            scene.robot_radius,
            scene.cable_radius,
        )
    }

    /// Builds a world from its parts: attachment points `b'_i` (platform frame), the load
    /// (platform frame), the obstacles (world frame) and the radii.
    pub fn new(
        attachments: &[Vec3; 6],
        load: Option<&Body>,
        obstacles: &[Body],
        robot_radius: f64,
        cable_radius: f64,
    ) -> Self {
        let obstacles: Vec<Obstacle> = obstacles
            .iter()
            .map(|b| Obstacle {
                shape: body_shape(b),
                pose: body_pose(b),
            })
            .collect();
        let aabbs: Vec<Aabb> = obstacles
            .iter()
            .map(|o| o.shape.compute_aabb(&o.pose))
            .collect();
        let bvh = Bvh::from_leaves(BvhBuildStrategy::default(), &aabbs);
        let half = (PLATFORM_THICKNESS / 2.0) as f32;
        let prism: Vec<Vector> = attachments
            .iter()
            .flat_map(|b| {
                let p = v32(b);
                [
                    p + Vector::new(0.0, 0.0, half),
                    p - Vector::new(0.0, 0.0, half),
                ]
            })
            .collect();
        let load = load.map(|b| (body_shape(b), body_pose(b)));
        let load_top = load.as_ref().map_or(f64::NEG_INFINITY, |(shape, pose)| {
            f64::from(shape.compute_aabb(pose).maxs.z)
        }) + cable_radius;
        Self {
            obstacles,
            bvh,
            load,
            load_top,
            attachment_heights: attachments.map(|b| b.z),
            platform: SharedShape::convex_hull(&prism),
            robot: Ball::new(robot_radius as f32),
            robot_radius,
            cable_radius: cable_radius as f32,
        }
    }

    /// The number of obstacles.
    pub fn obstacle_count(&self) -> usize {
        self.obstacles.len()
    }

    /// True when nothing collides at `state`. Stops at the first contact; no allocation.
    pub fn is_free(&self, state: &CraneState) -> bool {
        self.visit(state, &mut |_| ControlFlow::Break(()))
            .is_continue()
    }

    /// Every contact at `state`.
    pub fn contacts(&self, state: &CraneState) -> Vec<Contact> {
        let mut out = Vec::new();
        let _ = self.visit(state, &mut |c| {
            out.push(c);
            ControlFlow::Continue(())
        });
        out
    }

    /// Calls `f` for each obstacle (1-based) that `shape` at `pose` touches.
    fn against_obstacles(
        &self,
        pose: &Pose,
        shape: &dyn Shape,
        f: &mut dyn FnMut(usize) -> ControlFlow<()>,
    ) -> ControlFlow<()> {
        if self.obstacles.is_empty() {
            return ControlFlow::Continue(());
        }
        let aabb = shape.compute_aabb(pose);
        for leaf in self.bvh.intersect_aabb(&aabb) {
            let o = &self.obstacles[leaf as usize];
            if touches(pose, shape, &o.pose, o.shape.as_ref()) {
                f(leaf as usize + 1)?;
            }
        }
        ControlFlow::Continue(())
    }

    fn visit(
        &self,
        state: &CraneState,
        f: &mut dyn FnMut(Contact) -> ControlFlow<()>,
    ) -> ControlFlow<()> {
        // Robots against each other: spheres.
        for a in 0..3 {
            for b in a + 1..3 {
                if (state.robots[a] - state.robots[b]).norm() < 2.0 * self.robot_radius {
                    f(Contact::Robots { a: a + 1, b: b + 1 })?;
                }
            }
        }
        let platform_pose = pose32(&state.position, &state.rotation);
        let load_pose = self.load.as_ref().map(|(_, local)| platform_pose * *local);
        // Robots against obstacles.
        for (k, robot) in state.robots.iter().enumerate() {
            let pose = Pose::from_translation(v32(robot));
            self.against_obstacles(&pose, &self.robot, &mut |o| {
                f(Contact::RobotObstacle {
                    robot: k + 1,
                    obstacle: o,
                })
            })?;
        }
        // Cables against obstacles and the load.
        let up = state.rotation.column(2).into_owned();
        let robot_height = state.robots.map(|a| up.dot(&(a - state.position)));
        for (k, &(i, j)) in ROBOT_CABLES.iter().enumerate() {
            for cable in [i, j] {
                let top = state.robots[k];
                let bottom = state.attachments[cable];
                let capsule = Capsule::new(v32(&top), v32(&bottom), self.cable_radius);
                self.against_obstacles(&Pose::IDENTITY, &capsule, &mut |o| {
                    f(Contact::CableObstacle {
                        cable: cable + 1,
                        obstacle: o,
                    })
                })?;
                // A cable wholly above the load's top cannot touch it (the usual case of a
                // load hung below the platform): skip the exact test.
                let above = self.attachment_heights[cable].min(robot_height[k]) > self.load_top;
                if let (Some((load, _)), Some(load_pose), false) = (&self.load, &load_pose, above) {
                    let end = bottom - state.cable_dirs[cable] * CABLE_END_CLEARANCE;
                    let short = Capsule::new(v32(&top), v32(&end), self.cable_radius);
                    if touches(&Pose::IDENTITY, &short, load_pose, load.as_ref()) {
                        f(Contact::CableLoad { cable: cable + 1 })?;
                    }
                }
            }
        }
        // Platform and load against obstacles.
        if let Some(platform) = &self.platform {
            self.against_obstacles(&platform_pose, platform.as_ref(), &mut |o| {
                f(Contact::PlatformObstacle { obstacle: o })
            })?;
        }
        if let (Some((load, _)), Some(load_pose)) = (&self.load, &load_pose) {
            self.against_obstacles(load_pose, load.as_ref(), &mut |o| {
                f(Contact::LoadObstacle { obstacle: o })
            })?;
        }
        ControlFlow::Continue(())
    }
}
