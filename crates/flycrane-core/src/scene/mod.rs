//! Scene files (TOML, docs/scenes.md) → a validated [`Scene`] (FlyCrane) or
//! [`CostMapScene`].
//!
//! It owns parsing (`raw`), validation with errors naming file, line, column and key
//! ([`load`], `error`, `locate`), the configuration bounds (`bounds`), OBJ meshes
//! (`mesh`), the 2-D cost-map scenes (`kind = "costmap"`, `costmap`; from a grid in
//! memory, [`costmap_grid`]) and the scenes built
//! into the binary ([`builtin`]). Which loader a file goes to, by its `kind`, is decided
//! above this module, in the registry of kinds (`kinds`: `load_any_file`, `SceneFile`);
//! [`load`] gives it the file's text and its `kind` key. Files are read only here;
//! everything downstream receives plain data. This module imports neither `kinds` nor `app`.

pub mod assets;
pub(crate) mod bounds;
pub mod builtin;
pub(crate) mod context;
pub(crate) mod costmap;
pub mod costmap_grid;
pub mod dynamics;
pub(crate) mod error;
pub mod fingerprint;
pub mod load;
pub(crate) mod locate;
pub(crate) mod mesh;
pub(crate) mod raw;
pub(crate) mod tables;
pub(crate) mod units;

pub use bounds::Bounds;
pub use costmap::CostMapScene;
pub use error::SceneError;
pub use load::{load_file, load_str};
pub use mesh::TriangleMesh;

use crate::model::{Configuration, Crane, Dynamics, Mat3, Vec3};
use crate::planner::parameters::Settings;
use std::sync::Arc;

/// A loaded, validated scene.
#[derive(Clone, Debug)]
pub struct Scene {
    /// `name`, or the file's stem.
    pub name: String,
    /// `description` (one line; may be empty).
    pub description: String,
    /// Where it came from, as the user named it.
    pub source: String,
    /// The FlyCrane.
    pub crane: Crane,
    /// `robot_radius`: each robot's collision sphere, m.
    pub robot_radius: f64,
    /// `cable_radius`: each cable's collision capsule, m.
    pub cable_radius: f64,
    /// The octahedral platform's side, where the scene gave `platform_side`.
    pub platform_side: Option<f64>,
    /// `[bounds]`.
    pub bounds: Bounds,
    /// `[start]`.
    pub start: Configuration,
    /// `[goal]`.
    pub goal: Configuration,
    /// `[planner]`: the scene's planner defaults.
    pub planner: PlannerSettings,
    /// `[load]`: the carried object, in the platform frame.
    pub load: Option<Body>,
    /// `[[obstacles]]`, in the world frame, in file order.
    pub obstacles: Vec<Body>,
    /// `[dynamics]`: inertia, robot limits and κ, for flying a path.
    pub dynamics: Dynamics,
    /// What loaded but looks wrong (a value in radians in a key in degrees), to print.
    pub warnings: Vec<SceneError>,
}

/// The `[planner]` keys a scene sets, by their names in [`crate::planner::parameters`], each
/// checked against the table's range; the others keep the table's defaults.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PlannerSettings {
    /// (name, value), in the table's order.
    pub values: Vec<(&'static str, f64)>,
}

impl PlannerSettings {
    /// The table's defaults with this scene's values applied.
    pub fn settings(&self) -> Settings {
        let mut s = Settings::default();
        for &(name, v) in &self.values {
            // Checked when the scene was loaded.
            let _ = s.set(name, v);
        }
        s
    }

    /// The value the scene sets for `name`, if any.
    pub fn get(&self, name: &str) -> Option<f64> {
        self.values
            .iter()
            .find(|(n, _)| *n == name)
            .map(|&(_, v)| v)
    }
}

/// A rigid body: a shape placed by a translation and a rotation.
#[derive(Clone, Debug)]
pub struct Body {
    /// The geometry, in the body's own frame.
    pub shape: Shape,
    /// Translation, m.
    pub translation: Vec3,
    /// Rotation from `rotation_deg` (XYZ Euler: `R = Rx Ry Rz`).
    pub rotation: Mat3,
}

/// A body's geometry. Cylinders and capsules have their axis along Z.
#[derive(Clone, Debug)]
pub enum Shape {
    /// `half_extents`, m.
    Box {
        /// Half side lengths along X, Y, Z.
        half_extents: Vec3,
    },
    /// `radius`, m.
    Sphere {
        /// Radius.
        radius: f64,
    },
    /// Axis Z.
    Cylinder {
        /// Radius.
        radius: f64,
        /// Half length along Z.
        half_height: f64,
    },
    /// Axis Z: the segment from −half_height to +half_height, swept by a ball of `radius`.
    Capsule {
        /// Radius.
        radius: f64,
        /// Half length of the inner segment along Z.
        half_height: f64,
    },
    /// A triangle mesh from an OBJ file (already scaled).
    Mesh(Arc<TriangleMesh>),
}

impl Shape {
    /// The scene-file spelling of the shape.
    pub fn kind(&self) -> &'static str {
        match self {
            Shape::Box { .. } => "box",
            Shape::Sphere { .. } => "sphere",
            Shape::Cylinder { .. } => "cylinder",
            Shape::Capsule { .. } => "capsule",
            Shape::Mesh(_) => "mesh",
        }
    }
}

/// XYZ Euler angles in degrees to a rotation: `R = Rx(a) · Ry(b) · Rz(c)`.
pub fn euler_xyz_deg(deg: [f64; 3]) -> Mat3 {
    let [a, b, c] = deg.map(f64::to_radians);
    nalgebra::Rotation3::from_axis_angle(&Vec3::x_axis(), a).into_inner()
        * nalgebra::Rotation3::from_axis_angle(&Vec3::y_axis(), b).into_inner()
        * nalgebra::Rotation3::from_axis_angle(&Vec3::z_axis(), c).into_inner()
}
