//! Each table of a FlyCrane scene file → its validated value: `[flycrane]` → the crane,
//! `[bounds]`, `[start]` and `[goal]` → configurations inside them, `[planner]` checked
//! against the parameter table, `[load]` and `[[obstacles]]` → bodies (OBJ meshes read
//! through the scene's assets). Each failure names its key.

use super::assets::AssetSource;
use super::bounds::Bounds;
use super::context::Ctx;
use super::error::SceneError;
use super::mesh::TriangleMesh;
use super::raw::{OneOrMany, RawBounds, RawConfig, RawCrane, RawPlanner, RawShape};
use super::{Body, PlannerSettings, Shape, euler_xyz_deg};
use crate::model::{
    Configuration, CostKind, Crane, CraneError, CraneParams, Mat6, Vec3, WrenchEllipsoid,
};
use crate::planner::parameters::{Kind, all, known_names, parameter};
use std::sync::Arc;

/// `[flycrane]` → the crane, the platform's side and the robots' and cables' radii.
pub(super) fn crane(
    ctx: &Ctx,
    c: &RawCrane,
    cost_kind: CostKind,
) -> Result<(Crane, Option<f64>, f64, f64), SceneError> {
    let (attachments, platform_side) = match (&c.platform_side, &c.attachments) {
        (Some(_), Some(_)) => {
            return Err(ctx.err(
                "flycrane.attachments",
                "give either platform_side (octahedral) or attachments (generic), not both",
            ));
        }
        (None, None) => {
            return Err(ctx.err(
                "flycrane",
                "missing platform_side (octahedral) or attachments (six points, generic)",
            ));
        }
        (Some(side), None) => {
            let side = ctx.positive("flycrane.platform_side", *side)?;
            (CraneParams::octahedral_attachments(side), Some(side))
        }
        (None, Some(points)) => {
            if points.len() != 6 {
                return Err(ctx.err(
                    "flycrane.attachments",
                    format!("needs exactly 6 points [x, y, z], got {}", points.len()),
                ));
            }
            let mut out = [Vec3::zeros(); 6];
            for (i, p) in points.iter().enumerate() {
                out[i] = Vec3::from(ctx.array::<3>(&format!("flycrane.attachments[{i}]"), p)?);
            }
            (out, None)
        }
    };
    let cable_lengths = match (&c.cable_length, &c.cable_lengths) {
        (Some(_), Some(_)) => {
            return Err(ctx.err(
                "flycrane.cable_lengths",
                "give either cable_length or cable_lengths, not both",
            ));
        }
        (None, None) => return Err(ctx.err("flycrane", "missing cable_length (or cable_lengths)")),
        (Some(l), None) => [ctx.finite("flycrane.cable_length", *l)?; 6],
        (None, Some(list)) => ctx.array::<6>("flycrane.cable_lengths", list)?,
    };
    let wrench = match (&c.wrench_semi_axes, &c.wrench_ellipsoid) {
        (Some(_), Some(_)) => {
            return Err(ctx.err(
                "flycrane.wrench_ellipsoid",
                "give either wrench_semi_axes or wrench_ellipsoid, not both",
            ));
        }
        (None, None) => {
            return Err(ctx.err(
                "flycrane",
                "missing wrench_semi_axes (6 numbers) or wrench_ellipsoid (6x6 matrix)",
            ));
        }
        (Some(axes), None) => {
            let key = "flycrane.wrench_semi_axes";
            WrenchEllipsoid::from_semi_axes(ctx.array::<6>(key, axes)?)
                .map_err(|e| ctx.err(key, e.to_string()))?
        }
        (None, Some(rows)) => {
            let key = "flycrane.wrench_ellipsoid";
            if rows.len() != 6 {
                return Err(ctx.err(
                    key,
                    format!("needs 6 rows of 6 numbers, got {} rows", rows.len()),
                ));
            }
            let mut m = Mat6::zeros();
            for (r, row) in rows.iter().enumerate() {
                let row = ctx.array::<6>(&format!("{key}[{r}]"), row)?;
                for (col, v) in row.iter().enumerate() {
                    m[(r, col)] = *v;
                }
            }
            WrenchEllipsoid::from_matrix(m).map_err(|e| ctx.err(key, e.to_string()))?
        }
    };
    let load_mass = *ctx.required("flycrane.load_mass", c.load_mass.as_ref())?;
    let load_com = match &c.load_com {
        Some(v) => Vec3::from(ctx.array::<3>("flycrane.load_com", v)?),
        None => Vec3::zeros(),
    };
    let params = CraneParams {
        attachments,
        cable_lengths,
        tension_min: ctx.one_or_many::<6>("flycrane.tension_min", c.tension_min.as_ref())?,
        tension_max: ctx.one_or_many::<6>("flycrane.tension_max", c.tension_max.as_ref())?,
        load_mass: ctx.finite("flycrane.load_mass", load_mass)?,
        load_com,
        robot_mass: ctx.one_or_many::<3>("flycrane.robot_mass", c.robot_mass.as_ref())?,
        max_thrust: ctx.one_or_many::<3>("flycrane.max_thrust", c.max_thrust.as_ref())?,
        gravity: ctx.finite("flycrane.gravity", c.gravity.unwrap_or(9.81))?,
        wrench,
        cost_kind,
    };
    let crane = Crane::new(params).map_err(|e| crane_error(ctx, c, &e))?;
    let robot_radius = ctx.positive("flycrane.robot_radius", c.robot_radius.unwrap_or(0.25))?;
    let cable_radius = ctx.positive("flycrane.cable_radius", c.cable_radius.unwrap_or(0.005))?;
    Ok((crane, platform_side, robot_radius, cable_radius))
}

/// Points a model error at the key (and list item) that caused it.
fn crane_error(ctx: &Ctx, c: &RawCrane, e: &CraneError) -> SceneError {
    let listed = |v: &Option<OneOrMany>| matches!(v, Some(OneOrMany::Many(l)) if l.len() > 1);
    let key = match e.field {
        "cable_length" | "cable_geometry" if c.cable_lengths.is_some() => {
            match (e.field, e.index) {
                ("cable_length", Some(i)) => format!("flycrane.cable_lengths[{}]", i - 1),
                _ => "flycrane.cable_lengths".to_string(),
            }
        }
        "cable_length" | "cable_geometry" => "flycrane.cable_length".to_string(),
        "attachments" => match e.index {
            Some(i) if c.attachments.is_some() => format!("flycrane.attachments[{}]", i - 1),
            _ => "flycrane.platform_side".to_string(),
        },
        field => {
            let raw = match field {
                "tension_min" => &c.tension_min,
                "tension_max" => &c.tension_max,
                "robot_mass" => &c.robot_mass,
                "max_thrust" => &c.max_thrust,
                _ => &None,
            };
            match e.index {
                Some(i) if listed(raw) => format!("flycrane.{field}[{}]", i - 1),
                _ => format!("flycrane.{field}"),
            }
        }
    };
    ctx.err(&key, e.message.clone())
}

fn angle_range(
    ctx: &Ctx,
    key: &str,
    v: Option<&Vec<f64>>,
    default: [f64; 2],
) -> Result<[f64; 2], SceneError> {
    let [lo, hi] = match v {
        Some(v) => ctx.array::<2>(key, v)?,
        None => default,
    };
    if lo > hi {
        return Err(ctx.err(key, format!("minimum {lo}° exceeds maximum {hi}°")));
    }
    Ok([lo.to_radians(), hi.to_radians()])
}

pub(super) fn bounds(ctx: &Ctx, b: &RawBounds) -> Result<Bounds, SceneError> {
    let min = ctx.array::<3>(
        "bounds.position_min",
        ctx.required("bounds.position_min", b.position_min.as_ref())?,
    )?;
    let max = ctx.array::<3>(
        "bounds.position_max",
        ctx.required("bounds.position_max", b.position_max.as_ref())?,
    )?;
    for k in 0..3 {
        if min[k] > max[k] {
            return Err(ctx.err(
                &format!("bounds.position_max[{k}]"),
                format!(
                    "position_max {} is below position_min {} on axis {}",
                    max[k],
                    min[k],
                    ["x", "y", "z"][k]
                ),
            ));
        }
    }
    let tilt_max = ctx.finite("bounds.tilt_max_deg", b.tilt_max_deg.unwrap_or(90.0))?;
    if !(0.0..=180.0).contains(&tilt_max) {
        return Err(ctx.err(
            "bounds.tilt_max_deg",
            format!("must be within [0, 180], got {tilt_max}"),
        ));
    }
    Ok(Bounds {
        position_min: Vec3::from(min),
        position_max: Vec3::from(max),
        tilt_max: tilt_max.to_radians(),
        azimuth: angle_range(
            ctx,
            "bounds.azimuth_deg",
            b.azimuth_deg.as_ref(),
            [-180.0, 180.0],
        )?,
        torsion: angle_range(
            ctx,
            "bounds.torsion_deg",
            b.torsion_deg.as_ref(),
            [-180.0, 180.0],
        )?,
        alpha: angle_range(ctx, "bounds.alpha_deg", b.alpha_deg.as_ref(), [0.0, 180.0])?,
    })
}

pub(super) fn config(
    ctx: &Ctx,
    table: &str,
    c: Option<&RawConfig>,
    bounds: &Bounds,
) -> Result<Configuration, SceneError> {
    let c = c.ok_or_else(|| ctx.err(table, format!("missing table [{table}]")))?;
    let key = |k: &str| format!("{table}.{k}");
    let get = |k: &str, v: Option<&Vec<f64>>| -> Result<[f64; 3], SceneError> {
        ctx.array::<3>(&key(k), ctx.required(&key(k), v)?)
    };
    let q = Configuration::from_degrees(
        get("position", c.position.as_ref())?,
        get("tilt_torsion_deg", c.tilt_torsion_deg.as_ref())?,
        get("alpha_deg", c.alpha_deg.as_ref())?,
    );
    if let Some(first) = bounds.violations(&q).first() {
        let k = if first.starts_with("position") {
            "position"
        } else if first.starts_with("alpha") {
            "alpha_deg"
        } else {
            "tilt_torsion_deg"
        };
        return Err(ctx.err(&key(k), format!("{table} is outside [bounds]: {first}")));
    }
    Ok(q)
}

pub(super) fn planner(ctx: &Ctx, p: Option<&RawPlanner>) -> Result<PlannerSettings, SceneError> {
    let Some(p) = p else {
        return Ok(PlannerSettings::default());
    };
    if let Some(unknown) = p.keys().find(|k| parameter(k).is_none()) {
        return Err(ctx.err(
            &format!("planner.{unknown}"),
            format!("unknown planner parameter (known: {})", known_names()),
        ));
    }
    let mut values = Vec::new();
    for spec in all() {
        let Some(value) = p.get(spec.name) else {
            continue;
        };
        let key = format!("planner.{}", spec.name);
        let v = match (spec.kind, value) {
            (Kind::Switch, toml::Value::Boolean(b)) => f64::from(u8::from(*b)),
            (Kind::Switch, _) => return Err(ctx.err(&key, "must be true or false")),
            (_, toml::Value::Float(f)) => *f,
            (_, toml::Value::Integer(i)) => *i as f64,
            (_, other) => {
                return Err(ctx.err(
                    &key,
                    format!("must be a number, got a {}", other.type_str()),
                ));
            }
        };
        let v = spec.check(v).map_err(|m| ctx.err(&key, m.to_string()))?;
        values.push((spec.name, v));
    }
    Ok(PlannerSettings { values })
}

pub(super) fn body(
    ctx: &Ctx,
    at: &str,
    s: &RawShape,
    assets: &dyn AssetSource,
) -> Result<Body, SceneError> {
    let key = |k: &str| format!("{at}.{k}");
    let kind = ctx.required(&key("shape"), s.shape.as_ref())?;
    let needs: &[&str] = match kind.as_str() {
        "box" => &["half_extents"],
        "sphere" => &["radius"],
        "cylinder" | "capsule" => &["radius", "half_height"],
        "mesh" => &["file"],
        other => {
            return Err(ctx.err(
                &key("shape"),
                format!(
                    "unknown shape \"{other}\": expected box, sphere, cylinder, capsule or mesh"
                ),
            ));
        }
    };
    let present = [
        ("half_extents", s.half_extents.is_some()),
        ("radius", s.radius.is_some()),
        ("half_height", s.half_height.is_some()),
        ("file", s.file.is_some()),
        ("scale", s.scale.is_some()),
    ];
    for (name, is_set) in present {
        let used = needs.contains(&name) || (name == "scale" && kind == "mesh");
        if is_set && !used {
            return Err(ctx.err(&key(name), format!("is not a key of shape \"{kind}\"")));
        }
        if !is_set && needs.contains(&name) {
            return Err(ctx.err(at, format!("shape \"{kind}\" needs the key `{name}`")));
        }
    }
    let radius = || ctx.positive(&key("radius"), s.radius.unwrap_or(f64::NAN));
    let half_height = || ctx.positive(&key("half_height"), s.half_height.unwrap_or(f64::NAN));
    let shape = match kind.as_str() {
        "box" => {
            let he = ctx.array::<3>(
                &key("half_extents"),
                s.half_extents.as_deref().unwrap_or(&[]),
            )?;
            for (k, v) in he.iter().enumerate() {
                ctx.positive(&format!("{at}.half_extents[{k}]"), *v)?;
            }
            Shape::Box {
                half_extents: Vec3::from(he),
            }
        }
        "sphere" => Shape::Sphere { radius: radius()? },
        "cylinder" => Shape::Cylinder {
            radius: radius()?,
            half_height: half_height()?,
        },
        "capsule" => Shape::Capsule {
            radius: radius()?,
            half_height: half_height()?,
        },
        _ => {
            let file = s.file.as_deref().unwrap_or_default();
            let scale = ctx.positive(&key("scale"), s.scale.unwrap_or(1.0))?;
            let text = assets
                .read(file)
                .map_err(|why| ctx.err(&key("file"), format!("mesh file \"{file}\": {why}")))?;
            let mesh = TriangleMesh::from_obj(&text, scale)
                .map_err(|why| ctx.err(&key("file"), format!("mesh file \"{file}\": {why}")))?;
            Shape::Mesh(Arc::new(mesh))
        }
    };
    let translation = match &s.translation {
        Some(v) => Vec3::from(ctx.array::<3>(&key("translation"), v)?),
        None => Vec3::zeros(),
    };
    let rotation = match &s.rotation_deg {
        Some(v) => euler_xyz_deg(ctx.array::<3>(&key("rotation_deg"), v)?),
        None => euler_xyz_deg([0.0; 3]),
    };
    Ok(Body {
        shape,
        translation,
        rotation,
    })
}
