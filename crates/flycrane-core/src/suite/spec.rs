//! What a generator draws: a scene as plain data ([`FlyCraneSpec`] or [`CostMapSpec`]),
//! every number already rounded to what its file will hold, so that the file written from it
//! (`super::emit`) loads back to exactly these values. Nothing here draws or writes.

/// A drawn scene of either kind, with what the generator says of it.
#[derive(Clone, Debug, PartialEq)]
pub struct GeneratedScene {
    /// One line on this problem's geometry (`a 2.40 m x 3.10 m window`): the description's end.
    pub what: String,
    /// The scene.
    pub body: SceneBody,
    /// Which end should cost more (FlyCrane problems), settled once both ends are valid.
    pub order: EndOrder,
}

/// A drawn scene: a FlyCrane scene or a 2-D cost map.
// Made once per problem and written at once: boxing would only cost a dereference.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Debug, PartialEq)]
pub enum SceneBody {
    /// `kind = "flycrane"`.
    FlyCrane(FlyCraneSpec),
    /// `kind = "costmap"`.
    CostMap(CostMapSpec),
}

impl SceneBody {
    /// The same scene from its goal to its start.
    pub fn swap_ends(&mut self) {
        match self {
            SceneBody::FlyCrane(s) => std::mem::swap(&mut s.start, &mut s.goal),
            SceneBody::CostMap(s) => std::mem::swap(&mut s.start, &mut s.goal),
        }
    }
}

/// Which end of a problem should cost more.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EndOrder {
    /// As drawn.
    AsDrawn,
    /// The start costs more than the goal (swapped if drawn the other way).
    StartCostlier,
    /// The goal costs more than the start.
    GoalCostlier,
}

/// A FlyCrane scene (docs/scenes.md § FlyCrane scenes).
#[derive(Clone, Debug, PartialEq)]
pub struct FlyCraneSpec {
    /// The crane.
    pub crane: CraneSpec,
    /// `[bounds]`.
    pub bounds: BoundsSpec,
    /// `[start]`.
    pub start: EndSpec,
    /// `[goal]`.
    pub goal: EndSpec,
    /// `[load]`, in the platform frame.
    pub load: Option<BodySpec>,
    /// `[[obstacles]]`, in the world frame.
    pub obstacles: Vec<BodySpec>,
}

/// The platform's attachment points.
#[derive(Clone, Debug, PartialEq)]
pub enum Platform {
    /// `platform_side`: the octahedral crane.
    Side(f64),
    /// `attachments`: six points in the platform frame.
    Attachments([[f64; 3]; 6]),
}

/// The wrench uncertainty ellipsoid.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Debug, PartialEq)]
pub enum Wrench {
    /// `wrench_semi_axes`.
    SemiAxes([f64; 6]),
    /// `wrench_ellipsoid`: a full symmetric positive-definite matrix.
    Matrix([[f64; 6]; 6]),
}

/// `[flycrane]`: per-cable and per-robot values are written as one value where all agree.
#[derive(Clone, Debug, PartialEq)]
pub struct CraneSpec {
    /// `platform_side` or `attachments`.
    pub platform: Platform,
    /// `l_1 … l_6`, m.
    pub cable_lengths: [f64; 6],
    /// `f_min`, N.
    pub tension_min: [f64; 6],
    /// `f_max`, N.
    pub tension_max: [f64; 6],
    /// kg, platform and load.
    pub load_mass: f64,
    /// m, platform frame.
    pub load_com: [f64; 3],
    /// kg, each robot.
    pub robot_mass: [f64; 3],
    /// N, each robot's `h_ij`.
    pub max_thrust: [f64; 3],
    /// The ellipsoid.
    pub wrench: Wrench,
    /// m.
    pub robot_radius: f64,
}

/// `[bounds]`; azimuth and torsion keep their full default ranges.
#[derive(Clone, Debug, PartialEq)]
pub struct BoundsSpec {
    /// m.
    pub position_min: [f64; 3],
    /// m.
    pub position_max: [f64; 3],
    /// deg.
    pub tilt_max_deg: f64,
    /// deg, `[lo, hi]`.
    pub alpha_deg: [f64; 2],
}

/// `[start]` or `[goal]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EndSpec {
    /// m.
    pub position: [f64; 3],
    /// `[φ, θ, σ]`, deg.
    pub tilt_torsion_deg: [f64; 3],
    /// `[α16, α23, α45]`, deg.
    pub alpha_deg: [f64; 3],
}

/// A body: the load or an obstacle.
#[derive(Clone, Debug, PartialEq)]
pub struct BodySpec {
    /// A comment on its line in the file (`the wall, west of the window`); may be empty.
    pub comment: String,
    /// Its shape.
    pub shape: ShapeSpec,
    /// m.
    pub translation: [f64; 3],
    /// XYZ Euler angles, deg (written only where not zero).
    pub rotation_deg: [f64; 3],
}

/// A body's shape (cylinders stand on their Z axis).
#[derive(Clone, Debug, PartialEq)]
pub enum ShapeSpec {
    /// `half_extents`, m.
    Box([f64; 3]),
    /// `radius`, `half_height`, m.
    Cylinder {
        /// m.
        radius: f64,
        /// m.
        half_height: f64,
    },
}

/// A 2-D cost map (docs/scenes.md § Cost-map scenes).
#[derive(Clone, Debug, PartialEq)]
pub struct CostMapSpec {
    /// `bounds.x`, `bounds.y`.
    pub bounds: [[f64; 2]; 2],
    /// `cost.base`.
    pub base: f64,
    /// `cost.floor`.
    pub floor: f64,
    /// `[[cost.hills]]`, a valley's dips among them (height < 0).
    pub hills: Vec<HillSpec>,
    /// Disc obstacles: centre and radius.
    pub discs: Vec<([f64; 2], f64)>,
    /// `start.position`.
    pub start: [f64; 2],
    /// `goal.position`.
    pub goal: [f64; 2],
    /// `planner.temperature_rate`, where set.
    pub temperature_rate: Option<f64>,
}

/// A Gaussian hill (height < 0: a dip).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HillSpec {
    /// `[x, y]`.
    pub centre: [f64; 2],
    /// Its height.
    pub height: f64,
    /// Its width.
    pub sigma: f64,
}
