//! The scene file as written: serde structs mirroring docs/scenes.md key for key. Unknown keys
//! are refused here (`deny_unknown_fields`); values are checked in `load`.

use serde::Deserialize;
use serde::de::{self, Deserializer, SeqAccess, Visitor};
use std::fmt;

/// A number, or a list of numbers (`tension_min = 0.5` or `tension_min = [0.5, ...]`).
#[derive(Clone, Debug, PartialEq)]
pub enum OneOrMany {
    /// One value for every cable or robot.
    One(f64),
    /// One value each.
    Many(Vec<f64>),
}

impl<'de> Deserialize<'de> for OneOrMany {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = OneOrMany;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a number or a list of numbers")
            }
            fn visit_f64<E: de::Error>(self, v: f64) -> Result<OneOrMany, E> {
                Ok(OneOrMany::One(v))
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> Result<OneOrMany, E> {
                Ok(OneOrMany::One(v as f64))
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> Result<OneOrMany, E> {
                Ok(OneOrMany::One(v as f64))
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<OneOrMany, A::Error> {
                let mut out = Vec::new();
                while let Some(v) = seq.next_element::<f64>()? {
                    out.push(v);
                }
                Ok(OneOrMany::Many(out))
            }
        }
        d.deserialize_any(V)
    }
}

/// The whole file.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawScene {
    // Read before, by `load::kind_keyword`; here so that `deny_unknown_fields` accepts it.
    #[allow(dead_code)]
    pub kind: Option<String>,
    pub name: Option<String>,
    pub description: Option<String>,
    pub flycrane: Option<RawCrane>,
    pub cost: Option<RawCost>,
    pub bounds: Option<RawBounds>,
    pub start: Option<RawConfig>,
    pub goal: Option<RawConfig>,
    pub planner: Option<RawPlanner>,
    pub load: Option<RawShape>,
    pub obstacles: Option<Vec<RawShape>>,
    pub dynamics: Option<RawDynamics>,
}

/// `[dynamics]`: what flying a path needs (`flycrane fly`).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawDynamics {
    pub inertia: Option<RawInertia>,
    pub inertia_box: Option<Vec<f64>>,
    pub robot_max_speed: Option<f64>,
    pub robot_max_acceleration: Option<f64>,
    pub kappa: Option<f64>,
}

/// `inertia`: three principal moments, or a 3x3 matrix.
#[derive(Debug, Deserialize)]
#[serde(untagged)]
pub enum RawInertia {
    /// `[Ixx, Iyy, Izz]`.
    Moments(Vec<f64>),
    /// Three rows of three.
    Matrix(Vec<Vec<f64>>),
}

/// `[flycrane]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawCrane {
    pub platform_side: Option<f64>,
    pub attachments: Option<Vec<Vec<f64>>>,
    pub cable_length: Option<f64>,
    pub cable_lengths: Option<Vec<f64>>,
    pub tension_min: Option<OneOrMany>,
    pub tension_max: Option<OneOrMany>,
    pub load_mass: Option<f64>,
    pub load_com: Option<Vec<f64>>,
    pub robot_mass: Option<OneOrMany>,
    pub max_thrust: Option<OneOrMany>,
    pub gravity: Option<f64>,
    pub wrench_semi_axes: Option<Vec<f64>>,
    pub wrench_ellipsoid: Option<Vec<Vec<f64>>>,
    pub robot_radius: Option<f64>,
    pub cable_radius: Option<f64>,
}

/// `[cost]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawCost {
    pub kind: Option<String>,
}

/// `[bounds]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawBounds {
    pub position_min: Option<Vec<f64>>,
    pub position_max: Option<Vec<f64>>,
    pub tilt_max_deg: Option<f64>,
    pub azimuth_deg: Option<Vec<f64>>,
    pub torsion_deg: Option<Vec<f64>>,
    pub alpha_deg: Option<Vec<f64>>,
}

/// `[start]` and `[goal]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawConfig {
    pub position: Option<Vec<f64>>,
    pub tilt_torsion_deg: Option<Vec<f64>>,
    pub alpha_deg: Option<Vec<f64>>,
}

/// `[planner]`: this scene's defaults, keyed by the parameter table's names (checked
/// against the table in [`super::load`], so a new parameter needs no field here).
pub type RawPlanner = toml::Table;

/// `[load]` and each `[[obstacles]]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawShape {
    pub shape: Option<String>,
    pub half_extents: Option<Vec<f64>>,
    pub radius: Option<f64>,
    pub half_height: Option<f64>,
    pub file: Option<String>,
    pub scale: Option<f64>,
    pub translation: Option<Vec<f64>>,
    pub rotation_deg: Option<Vec<f64>>,
}

/// A `kind = "costmap"` file (the 2-D teaching scenes; keys in `scene::costmap`).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawCostMapScene {
    pub kind: Option<String>,
    pub name: Option<String>,
    pub description: Option<String>,
    pub bounds: Option<RawMapBounds>,
    pub cost: Option<RawMapCost>,
    pub obstacles: Option<Vec<RawMapObstacle>>,
    pub start: Option<RawMapPoint>,
    pub goal: Option<RawMapPoint>,
    pub planner: Option<RawPlanner>,
}

/// A cost map's `[bounds]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawMapBounds {
    pub x: Option<Vec<f64>>,
    pub y: Option<Vec<f64>>,
}

/// A cost map's `[cost]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawMapCost {
    pub base: Option<f64>,
    pub floor: Option<f64>,
    pub hills: Option<Vec<RawHill>>,
    pub heightfield: Option<RawHeightField>,
}

/// One `[[cost.hills]]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawHill {
    pub centre: Option<Vec<f64>>,
    pub height: Option<f64>,
    pub sigma: Option<f64>,
}

/// `[cost.heightfield]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawHeightField {
    pub image: Option<String>,
    pub scale: Option<f64>,
}

/// One cost-map `[[obstacles]]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawMapObstacle {
    pub shape: Option<String>,
    pub centre: Option<Vec<f64>>,
    pub radius: Option<f64>,
    pub points: Option<Vec<Vec<f64>>>,
}

/// A cost map's `[start]` and `[goal]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawMapPoint {
    pub position: Option<Vec<f64>>,
}

/// Only the `kind` of a file, read before the rest to pick its loader.
#[derive(Debug, Deserialize)]
pub struct RawKind {
    pub kind: Option<String>,
}
