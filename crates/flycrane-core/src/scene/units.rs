//! Values that look like radians in keys that are in degrees. A `_deg` value within 0.002 of
//! a multiple of π/12 (0.2618, 0.5236, 0.785, 1.571, 3.1416, … up to 2π) that is not a whole
//! number of degrees, or a bound in degrees (`bounds.tilt_max_deg`, the `bounds.torsion_deg`
//! and `bounds.alpha_deg` ranges) that spans less than 2°, is almost surely a value in
//! radians. Such a scene still loads; each suspicious value is one warning naming its file,
//! line and key, for the command line to print.

use super::error::SceneError;
use super::load::Ctx;
use std::f64::consts::PI;

/// How close to a multiple of π/12 a value must be to look like radians.
const TOLERANCE: f64 = 0.002;

/// The bounds that span less than this many degrees look like radians.
const NARROWEST_BOUND_DEG: f64 = 2.0;

/// The message every warning ends with.
const LOOKS_LIKE_RADIANS: &str = "looks like radians; this key is in degrees";

/// Whether `v` (degrees) is near a nonzero multiple of π/12 within ±2π but not a whole number.
fn radian_like(v: f64) -> bool {
    let step = PI / 12.0;
    let k = (v / step).round();
    v.is_finite()
        && k != 0.0
        && k.abs() <= 24.0
        && (v - k * step).abs() <= TOLERANCE
        && v.fract() != 0.0
}

/// The warnings of one scene text: each `_deg` value anywhere, and the degree bounds.
pub(super) fn warnings(ctx: &Ctx, table: &toml::Table) -> Vec<SceneError> {
    let mut out = Vec::new();
    walk_table(ctx, "", table, &mut out);
    if let Some(bounds) = table.get("bounds").and_then(toml::Value::as_table) {
        narrow_bounds(ctx, bounds, &mut out);
    }
    once_per_key(out)
}

/// One note per key: where a key drew two (a bound in radians is both radian-like and
/// narrow), the later, which says what the value allows.
fn once_per_key(mut notes: Vec<SceneError>) -> Vec<SceneError> {
    let mut seen = std::collections::HashSet::new();
    notes.reverse();
    notes.retain(|n| n.key.as_ref().is_none_or(|k| seen.insert(k.clone())));
    notes.reverse();
    notes
}

/// Every number under a key of `t` ending in `_deg`, at any depth.
fn walk_table(ctx: &Ctx, path: &str, t: &toml::Table, out: &mut Vec<SceneError>) {
    for (k, val) in t {
        let p = if path.is_empty() {
            k.clone()
        } else {
            format!("{path}.{k}")
        };
        if k.ends_with("_deg") {
            degrees(ctx, &p, val, out);
        } else {
            walk(ctx, &p, val, out);
        }
    }
}

/// [`walk_table`] through a value: into tables and arrays.
fn walk(ctx: &Ctx, path: &str, v: &toml::Value, out: &mut Vec<SceneError>) {
    match v {
        toml::Value::Table(t) => walk_table(ctx, path, t, out),
        toml::Value::Array(a) => {
            for (i, val) in a.iter().enumerate() {
                walk(ctx, &format!("{path}[{i}]"), val, out);
            }
        }
        _ => {}
    }
}

/// A value in degrees (a number or an array of numbers) checked number by number.
fn degrees(ctx: &Ctx, path: &str, v: &toml::Value, out: &mut Vec<SceneError>) {
    let numbers: Vec<(String, f64)> = match v {
        toml::Value::Float(f) => vec![(path.to_string(), *f)],
        toml::Value::Array(a) => a
            .iter()
            .enumerate()
            .filter_map(|(i, x)| x.as_float().map(|f| (format!("{path}[{i}]"), f)))
            .collect(),
        _ => Vec::new(),
    };
    for (key, f) in numbers {
        if radian_like(f) {
            out.push(ctx.err(&key, format!("{f} {LOOKS_LIKE_RADIANS}")));
        }
    }
}

/// `tilt_max_deg` and the `torsion_deg` and `alpha_deg` ranges narrower than 2°.
fn narrow_bounds(ctx: &Ctx, bounds: &toml::Table, out: &mut Vec<SceneError>) {
    let number = |v: &toml::Value| v.as_float().or_else(|| v.as_integer().map(|i| i as f64));
    if let Some(t) = bounds.get("tilt_max_deg").and_then(number)
        && t.abs() < NARROWEST_BOUND_DEG
    {
        out.push(ctx.err(
            "bounds.tilt_max_deg",
            format!("{t} allows less than {NARROWEST_BOUND_DEG}° of tilt: {LOOKS_LIKE_RADIANS}"),
        ));
    }
    for key in ["torsion_deg", "alpha_deg"] {
        let Some(range) = bounds.get(key).and_then(toml::Value::as_array) else {
            continue;
        };
        if let [Some(lo), Some(hi)] = [range.first(), range.get(1)].map(|v| v.and_then(number))
            && (hi - lo).abs() < NARROWEST_BOUND_DEG
        {
            out.push(ctx.err(
                &format!("bounds.{key}"),
                format!(
                    "[{lo}, {hi}] spans less than {NARROWEST_BOUND_DEG}°: {LOOKS_LIKE_RADIANS}"
                ),
            ));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::{once_per_key, radian_like};
    use crate::scene::SceneError;

    #[test]
    fn a_key_gets_one_note_the_more_telling() {
        let note = |key: &str, message: &str| SceneError {
            file: "s.toml".into(),
            location: None,
            key: Some(key.into()),
            message: message.into(),
        };
        let notes = once_per_key(vec![
            note("bounds.tilt_max_deg", "looks like radians"),
            note("start.alpha_deg[0]", "looks like radians"),
            note(
                "bounds.tilt_max_deg",
                "allows less than 2°: looks like radians",
            ),
        ]);
        let kept: Vec<&str> = notes.iter().map(|n| n.message.as_str()).collect();
        assert_eq!(
            kept,
            [
                "looks like radians",
                "allows less than 2°: looks like radians"
            ]
        );
    }

    #[test]
    // Rounded values of π/4, π/2, π… as a user types them are the point of the test.
    #[allow(clippy::approx_constant)]
    fn radians_are_caught_and_degrees_pass() {
        for r in [0.785, 0.7854, 1.571, 1.5708, 3.1416, -0.5236, 6.2832] {
            assert!(radian_like(r), "{r}");
        }
        for d in [0.0, 1.0, 15.0, 45.0, 90.0, 0.5, 2.5, 37.5, 100.0] {
            assert!(!radian_like(d), "{d}");
        }
    }
}
