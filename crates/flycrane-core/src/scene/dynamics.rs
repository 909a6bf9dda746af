//! `[dynamics]` → the scene's [`Dynamics`]: the inertia (`inertia`, three moments or a 3x3
//! matrix about the centre of mass in the platform frame, or `inertia_box`, a uniform box of
//! the load's mass), the robots' limits and κ, each checked and named; without them, the
//! defaults of [`crate::model::dynamics`] over the platform's and the load's bounding box.

use super::context::Ctx;
use super::error::SceneError;
use super::raw::{RawDynamics, RawInertia};
use super::{Body, Shape};
use crate::model::dynamics::DEFAULT_PLATFORM_THICKNESS;
use crate::model::{CraneParams, Dynamics, Mat3, Vec3};

/// `[dynamics]` (or its absence) for a crane of `params` carrying `load`.
pub(super) fn dynamics(
    ctx: &Ctx,
    raw: Option<&RawDynamics>,
    params: &CraneParams,
    load: Option<&Body>,
) -> Result<Dynamics, SceneError> {
    let mut out = Dynamics::default_for(params, extent(params, load));
    let Some(raw) = raw else {
        return Ok(out);
    };
    match (&raw.inertia, &raw.inertia_box) {
        (Some(_), Some(_)) => {
            return Err(ctx.err(
                "dynamics.inertia_box",
                "give either inertia (moments or a 3x3 matrix) or inertia_box, not both",
            ));
        }
        (Some(i), None) => out.inertia = inertia(ctx, i)?,
        (None, Some(size)) => {
            let size = ctx.array::<3>("dynamics.inertia_box", size)?;
            for (k, &v) in size.iter().enumerate() {
                if v < 0.0 {
                    let key = format!("dynamics.inertia_box[{k}]");
                    return Err(ctx.err(&key, format!("a side must not be negative, got {v}")));
                }
            }
            out.inertia = Dynamics::box_inertia(params.load_mass, size);
        }
        (None, None) => {}
    }
    if let Some(v) = raw.robot_max_speed {
        out.robot_max_speed = ctx.positive("dynamics.robot_max_speed", v)?;
    }
    if let Some(v) = raw.robot_max_acceleration {
        out.robot_max_acceleration = ctx.positive("dynamics.robot_max_acceleration", v)?;
    }
    if let Some(v) = raw.kappa {
        out.kappa = kappa(v).map_err(|e| ctx.err("dynamics.kappa", e.to_string()))?;
    }
    Ok(out)
}

/// κ checked: in (0, 1).
pub fn kappa(v: f64) -> Result<f64, KappaOutOfRange> {
    if v.is_finite() && v > 0.0 && v < 1.0 {
        Ok(v)
    } else {
        Err(KappaOutOfRange(v))
    }
}

/// A κ outside (0, 1).
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
#[error(
    "must lie strictly between 0 and 1 (the share of the wrench ellipsoid motion may use), got {0}"
)]
pub struct KappaOutOfRange(pub f64);

/// `inertia` → a symmetric positive-definite matrix.
fn inertia(ctx: &Ctx, raw: &RawInertia) -> Result<Mat3, SceneError> {
    let key = "dynamics.inertia";
    let m = match raw {
        RawInertia::Moments(v) => Mat3::from_diagonal(&Vec3::from(ctx.array::<3>(key, v)?)),
        RawInertia::Matrix(rows) => {
            if rows.len() != 3 {
                return Err(ctx.err(
                    key,
                    format!("needs 3 rows of 3 numbers, got {}", rows.len()),
                ));
            }
            let mut m = Mat3::zeros();
            for (r, row) in rows.iter().enumerate() {
                let row = ctx.array::<3>(&format!("{key}[{r}]"), row)?;
                for (c, v) in row.iter().enumerate() {
                    m[(r, c)] = *v;
                }
            }
            m
        }
    };
    if (m - m.transpose()).abs().max() > 1e-9 * m.abs().max() {
        return Err(ctx.err(key, "the inertia matrix is not symmetric"));
    }
    if m.cholesky().is_none() {
        return Err(ctx.err(
            key,
            "the inertia must be positive-definite (every principal moment positive)",
        ));
    }
    Ok(m)
}

/// The bounding box of the attachment points and the load in the platform frame, full
/// sides, m (at least the default platform thickness in each).
fn extent(params: &CraneParams, load: Option<&Body>) -> [f64; 3] {
    let mut points: Vec<Vec3> = params.attachments.to_vec();
    if let Some(body) = load {
        points.extend(
            corners(&body.shape)
                .into_iter()
                .map(|c| body.translation + body.rotation * c),
        );
    }
    let mut lo = Vec3::repeat(f64::INFINITY);
    let mut hi = Vec3::repeat(f64::NEG_INFINITY);
    for p in &points {
        lo = lo.inf(p);
        hi = hi.sup(p);
    }
    [0, 1, 2].map(|k| (hi[k] - lo[k]).max(DEFAULT_PLATFORM_THICKNESS))
}

/// The corners of a box around `shape`, in its own frame.
fn corners(shape: &Shape) -> Vec<Vec3> {
    let half = match shape {
        Shape::Box { half_extents } => *half_extents,
        Shape::Sphere { radius } => Vec3::repeat(*radius),
        Shape::Cylinder {
            radius,
            half_height,
        } => Vec3::new(*radius, *radius, *half_height),
        Shape::Capsule {
            radius,
            half_height,
        } => Vec3::new(*radius, *radius, half_height + radius),
        Shape::Mesh(mesh) => {
            return mesh
                .vertices
                .iter()
                .map(|v| Vec3::new(v[0] as f64, v[1] as f64, v[2] as f64))
                .collect();
        }
    };
    (0..8)
        .map(|k| {
            let sign = |bit: usize| if k >> bit & 1 == 1 { 1.0 } else { -1.0 };
            Vec3::new(sign(0) * half.x, sign(1) * half.y, sign(2) * half.z)
        })
        .collect()
}
