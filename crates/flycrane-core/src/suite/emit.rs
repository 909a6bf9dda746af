//! A drawn scene ([`SceneBody`]) → the text of its scene file: a comment header, then exactly
//! the keys docs/scenes.md documents, each number written as the shortest decimal that reads
//! back to the same `f64` (the generators round before they store). No I/O.

use super::spec::{
    BodySpec, BoundsSpec, CostMapSpec, CraneSpec, EndSpec, FlyCraneSpec, Platform, SceneBody,
    ShapeSpec, Wrench,
};
use std::fmt::Write;

/// The scene file of `body`, named `name` and described by `description`, under the comment
/// lines `header` (each written after `# `).
pub fn scene_text(header: &[String], name: &str, description: &str, body: &SceneBody) -> String {
    let mut out = String::new();
    for line in header {
        out.push_str(format!("# {line}").trim_end());
        out.push('\n');
    }
    let kind = match body {
        SceneBody::FlyCrane(_) => "flycrane",
        SceneBody::CostMap(_) => "costmap",
    };
    line(&mut out, format!("kind = {}", quoted(kind)));
    line(&mut out, format!("name = {}", quoted(name)));
    line(&mut out, format!("description = {}", quoted(description)));
    match body {
        SceneBody::FlyCrane(s) => flycrane(&mut out, s),
        SceneBody::CostMap(s) => costmap(&mut out, s),
    }
    out
}

/// `v` as the shortest decimal that reads back to it (never `-0.0`).
pub fn num(v: f64) -> String {
    let v = if v == 0.0 { 0.0 } else { v };
    format!("{v:?}")
}

/// `[a, b, …]`.
fn list(values: &[f64]) -> String {
    let items: Vec<String> = values.iter().map(|&v| num(v)).collect();
    format!("[{}]", items.join(", "))
}

/// A TOML basic string.
fn quoted(s: &str) -> String {
    toml::Value::String(s.to_string()).to_string()
}

fn line(out: &mut String, text: String) {
    out.push_str(&text);
    out.push('\n');
}

/// `key = v` where all of `values` agree, else `list_key = [values]`.
fn one_or_each(out: &mut String, key: &str, list_key: &str, values: &[f64]) {
    if values.iter().all(|&v| v == values[0]) {
        line(out, format!("{key} = {}", num(values[0])));
    } else {
        line(out, format!("{list_key} = {}", list(values)));
    }
}

fn flycrane(out: &mut String, s: &FlyCraneSpec) {
    crane(out, &s.crane);
    line(out, "\n[cost]\nkind = \"normalized\"".into());
    bounds(out, &s.bounds);
    end(out, "start", &s.start);
    end(out, "goal", &s.goal);
    if let Some(load) = &s.load {
        body(out, "[load]", load);
    }
    for o in &s.obstacles {
        body(out, "[[obstacles]]", o);
    }
}

fn crane(out: &mut String, c: &CraneSpec) {
    line(out, "\n[flycrane]".into());
    match &c.platform {
        Platform::Side(side) => line(out, format!("platform_side = {}", num(*side))),
        Platform::Attachments(points) => {
            line(out, "attachments = [".into());
            for p in points {
                line(out, format!("  {},", list(p)));
            }
            line(out, "]".into());
        }
    }
    one_or_each(out, "cable_length", "cable_lengths", &c.cable_lengths);
    one_or_each(out, "tension_min", "tension_min", &c.tension_min);
    one_or_each(out, "tension_max", "tension_max", &c.tension_max);
    line(out, format!("load_mass = {}", num(c.load_mass)));
    line(out, format!("load_com = {}", list(&c.load_com)));
    one_or_each(out, "robot_mass", "robot_mass", &c.robot_mass);
    one_or_each(out, "max_thrust", "max_thrust", &c.max_thrust);
    line(out, "gravity = 9.81".into());
    match &c.wrench {
        Wrench::SemiAxes(a) => line(out, format!("wrench_semi_axes = {}", list(a))),
        Wrench::Matrix(m) => {
            line(out, "wrench_ellipsoid = [".into());
            for row in m {
                line(out, format!("  {},", list(row)));
            }
            line(out, "]".into());
        }
    }
    line(out, format!("robot_radius = {}", num(c.robot_radius)));
}

fn bounds(out: &mut String, b: &BoundsSpec) {
    line(out, "\n[bounds]".into());
    line(out, format!("position_min = {}", list(&b.position_min)));
    line(out, format!("position_max = {}", list(&b.position_max)));
    line(out, format!("tilt_max_deg = {}", num(b.tilt_max_deg)));
    line(out, format!("alpha_deg = {}", list(&b.alpha_deg)));
}

fn end(out: &mut String, table: &str, e: &EndSpec) {
    line(out, format!("\n[{table}]"));
    line(out, format!("position = {}", list(&e.position)));
    line(
        out,
        format!("tilt_torsion_deg = {}", list(&e.tilt_torsion_deg)),
    );
    line(out, format!("alpha_deg = {}", list(&e.alpha_deg)));
}

fn body(out: &mut String, table: &str, b: &BodySpec) {
    let mut head = format!("\n{table}");
    if !b.comment.is_empty() {
        let _ = write!(head, "  # {}", b.comment);
    }
    line(out, head);
    match &b.shape {
        ShapeSpec::Box(h) => {
            line(out, "shape = \"box\"".into());
            line(out, format!("half_extents = {}", list(h)));
        }
        ShapeSpec::Cylinder {
            radius,
            half_height,
        } => {
            line(out, "shape = \"cylinder\"".into());
            line(out, format!("radius = {}", num(*radius)));
            line(out, format!("half_height = {}", num(*half_height)));
        }
    }
    line(out, format!("translation = {}", list(&b.translation)));
    if b.rotation_deg.iter().any(|&a| a != 0.0) {
        line(out, format!("rotation_deg = {}", list(&b.rotation_deg)));
    }
}

fn costmap(out: &mut String, s: &CostMapSpec) {
    line(out, "\n[bounds]".into());
    line(out, format!("x = {}", list(&s.bounds[0])));
    line(out, format!("y = {}", list(&s.bounds[1])));
    line(out, "\n[cost]".into());
    line(out, format!("base = {}", num(s.base)));
    line(out, format!("floor = {}", num(s.floor)));
    for h in &s.hills {
        let what = if h.height < 0.0 { "  # valley" } else { "" };
        line(out, format!("\n[[cost.hills]]{what}"));
        line(out, format!("centre = {}", list(&h.centre)));
        line(out, format!("height = {}", num(h.height)));
        line(out, format!("sigma = {}", num(h.sigma)));
    }
    for (centre, radius) in &s.discs {
        line(out, "\n[[obstacles]]".into());
        line(out, "shape = \"disc\"".into());
        line(out, format!("centre = {}", list(centre)));
        line(out, format!("radius = {}", num(*radius)));
    }
    line(out, format!("\n[start]\nposition = {}", list(&s.start)));
    line(out, format!("\n[goal]\nposition = {}", list(&s.goal)));
    if let Some(rate) = s.temperature_rate {
        line(
            out,
            format!("\n[planner]\ntemperature_rate = {}", num(rate)),
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_read_back_exactly_and_zero_has_no_sign() {
        for v in [0.0, -0.0, 2.0, 0.1, -3.25, 1e-6, 123.456, 0.3] {
            let back: f64 = num(v).parse().unwrap();
            assert_eq!(back, v, "{v}");
        }
        assert_eq!(num(-0.0), "0.0");
        assert_eq!(num(2.0), "2.0");
    }

    #[test]
    fn strings_are_quoted_for_toml() {
        for s in ["window-003", "a \"b\" c", "x = 1\n"] {
            let table: toml::Table = format!("k = {}", quoted(s)).parse().unwrap();
            assert_eq!(table["k"].as_str(), Some(s));
        }
    }
}
