//! Bad scene files (docs/scenes.md, docs/design.md §Interface): every file in `tests/fixtures/bad/*.toml` must make
//! `flycrane check FILE` and `flycrane inspect FILE` exit 2, without a panic, with a message
//! that names the file, a `:LINE:COL` location and the key or text the fixture expects.
//!
//! Each fixture opens with comment lines the harness reads:
//!
//! - `# expect: TEXT` (one or more): stderr must contain TEXT.
//! - `# line: N` (optional): the location right after the file name must be on line N.
//! - `# known-bug: WHY` (optional): the loader is known to miss the location, line or expected
//!   text on this fixture. Those misses are then reported, not failed; but the exit code, the
//!   file name and the absence of a panic are still required, and a fixture marked
//!   `known-bug` that passes every check fails the test, so the marker is removed once the
//!   loader is fixed.
//!
//! New fixtures are picked up from the directory; mesh files they name sit beside them.

use crate::common;

use common::{flycrane, manifest_dir};
use std::path::{Path, PathBuf};

const FIXTURE_DIR: &str = "tests/fixtures/bad";

/// The valid scene each fixture modifies in one place (the fixtures are copies of it).
const BASE_SCENE: &str = r#"kind = "flycrane"
name = "Bad scene"
description = "A small valid scene that each fixture breaks in one place"

[flycrane]
platform_side = 1.4
cable_length = 2.0
tension_min = 0.5
tension_max = 10.0
load_mass = 1.2
load_com = [0.0, 0.0, -0.3]
robot_mass = 1.145
max_thrust = 20.06
gravity = 9.81
wrench_semi_axes = [1.0, 1.0, 1.0, 0.1, 0.1, 0.1]
robot_radius = 0.25
cable_radius = 0.005

[cost]
kind = "normalized"

[bounds]
position_min = [-6.0, -7.0, 0.7]
position_max = [6.0, 4.0, 8.0]
tilt_max_deg = 30.0
azimuth_deg = [-180.0, 180.0]
torsion_deg = [-180.0, 180.0]
alpha_deg = [30.0, 80.0]

[start]
position = [0.0, -5.0, 1.0]
tilt_torsion_deg = [0.0, 0.0, 90.0]
alpha_deg = [55.0, 55.0, 55.0]

[goal]
position = [0.0, 0.0, 5.9]
tilt_torsion_deg = [0.0, 0.0, 0.0]
alpha_deg = [55.0, 55.0, 55.0]

[planner]
step = 0.3
edge_resolution = 0.05
goal_bias = 0.05
max_time_s = 60.0

[load]
shape = "box"
half_extents = [0.6, 0.3, 0.05]
translation = [0.0, 0.0, -0.6]

[[obstacles]]
shape = "box"
half_extents = [1.7, 2.5, 2.5]
translation = [-3.0, 0.0, 2.5]

[[obstacles]]
shape = "sphere"
radius = 0.5
translation = [3.5, -5.0, 0.0]

[[obstacles]]
shape = "cylinder"
radius = 0.08
half_height = 2.0
translation = [-3.0, -3.2, 2.0]
"#;

/// Every `*.toml` in the fixture folder, sorted, as paths relative to the manifest folder.
fn fixtures() -> Vec<PathBuf> {
    let dir = manifest_dir().join(FIXTURE_DIR);
    let mut out: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("cannot list {}: {e}", dir.display()))
        .map(|entry| entry.expect("a directory entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .map(|p| Path::new(FIXTURE_DIR).join(p.file_name().expect("a file name")))
        .collect();
    out.sort();
    out
}

/// The directives in a fixture's leading comment lines.
#[derive(Debug, Default)]
struct Directives {
    expects: Vec<String>,
    line: Option<usize>,
    known_bug: Option<String>,
}

fn directives(text: &str) -> Result<Directives, String> {
    let mut d = Directives::default();
    for line in text.lines().take_while(|l| l.starts_with('#')) {
        if let Some(e) = line.strip_prefix("# expect:") {
            let e = e.trim();
            if e.is_empty() {
                return Err("an empty `# expect:`".into());
            }
            d.expects.push(e.to_string());
        } else if let Some(n) = line.strip_prefix("# line:") {
            let n: usize = n
                .trim()
                .parse()
                .map_err(|_| format!("`{line}` is not a line number"))?;
            d.line = Some(n);
        } else if let Some(why) = line.strip_prefix("# known-bug:") {
            d.known_bug = Some(why.trim().to_string());
        }
    }
    if !text.starts_with("# expect:") {
        return Err("the first line must be `# expect: <substring>`".into());
    }
    Ok(d)
}

/// The `LINE:COL` right after the first `FILE:` in `stderr` that is followed by one.
fn location_after(stderr: &str, file: &str) -> Option<(usize, usize)> {
    let needle = format!("{file}:");
    let mut rest = stderr;
    while let Some(at) = rest.find(&needle) {
        rest = &rest[at + needle.len()..];
        let mut parts = rest.splitn(3, ':');
        let line = parts.next().and_then(|s| s.parse().ok());
        let col = parts
            .next()
            .and_then(|s| s.parse().ok())
            .filter(|_| parts.next().is_some());
        if let (Some(line), Some(col)) = (line, col) {
            return Some((line, col));
        }
    }
    None
}

/// Outcome of one subcommand on one fixture: hard failures (never excused) and soft ones
/// (excused by `# known-bug:`).
#[derive(Default)]
struct Outcome {
    hard: Vec<String>,
    soft: Vec<String>,
}

fn run_one(sub: &str, file: &str, text: &str, d: &Directives) -> Outcome {
    let mut o = Outcome::default();
    let out = flycrane()
        .args([sub, file])
        .output()
        .expect("flycrane runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    let stdout = String::from_utf8_lossy(&out.stdout);
    let show = format!("stderr: {:?}", stderr.trim_end());
    if out.status.code() != Some(2) {
        o.hard.push(format!(
            "exit status {:?}, not 2; {show}",
            out.status.code()
        ));
    }
    if stderr.contains("panicked") || stdout.contains("panicked") {
        o.hard.push(format!("panicked; {show}"));
    }
    if !stdout.trim().is_empty() {
        o.hard.push(format!("printed on stdout: {stdout:?}"));
    }
    if !stderr.contains(file) {
        o.hard.push(format!("stderr does not name {file}; {show}"));
    }
    let lines = text.lines().count();
    match location_after(&stderr, file) {
        None => o
            .soft
            .push(format!("no `{file}:LINE:COL` location; {show}")),
        Some((line, col)) => {
            if line == 0 || col == 0 || line > lines + 1 {
                o.soft.push(format!(
                    "location {line}:{col} is not in a file of {lines} lines; {show}"
                ));
            }
            if let Some(want) = d.line
                && want != line
            {
                o.soft.push(format!(
                    "location on line {line}, expected line {want}; {show}"
                ));
            }
        }
    }
    for e in &d.expects {
        if !stderr.contains(e.as_str()) {
            o.soft.push(format!("stderr lacks `{e}`; {show}"));
        }
    }
    o
}

#[test]
fn there_are_at_least_14_fixtures() {
    let n = fixtures().len();
    assert!(n >= 14, "only {n} fixtures in {FIXTURE_DIR}");
}

#[test]
fn every_fixture_declares_what_it_expects() {
    for f in fixtures() {
        let text = std::fs::read_to_string(manifest_dir().join(&f)).expect("fixture reads");
        let d = directives(&text).unwrap_or_else(|e| panic!("{}: {e}", f.display()));
        assert!(!d.expects.is_empty(), "{}: no `# expect:`", f.display());
    }
}

#[test]
fn the_base_scene_of_the_fixtures_is_valid() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let path = dir.path().join("base.toml");
    std::fs::write(&path, BASE_SCENE).expect("write the base scene");
    let out = flycrane()
        .arg("check")
        .arg(&path)
        .output()
        .expect("flycrane runs");
    assert_eq!(
        out.status.code(),
        Some(0),
        "stdout: {}\nstderr: {}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn every_bad_scene_exits_2_naming_file_line_and_key() {
    let mut failures = Vec::new();
    let mut known = Vec::new();
    for f in fixtures() {
        let file = f.to_str().expect("a UTF-8 path");
        let text = std::fs::read_to_string(manifest_dir().join(&f)).expect("fixture reads");
        let d = match directives(&text) {
            Ok(d) => d,
            Err(e) => {
                failures.push(format!("{file}: {e}"));
                continue;
            }
        };
        let mut soft = Vec::new();
        for sub in ["check", "inspect"] {
            let o = run_one(sub, file, &text, &d);
            failures.extend(o.hard.into_iter().map(|m| format!("{file} ({sub}): {m}")));
            soft.extend(o.soft.into_iter().map(|m| format!("{file} ({sub}): {m}")));
        }
        match &d.known_bug {
            None => failures.extend(soft),
            Some(why) if soft.is_empty() => failures.push(format!(
                "{file}: marked `# known-bug: {why}` but passes every check; remove the marker"
            )),
            Some(why) => known.push(format!(
                "{file}: known bug: {why}\n    {}",
                soft.join("\n    ")
            )),
        }
    }
    for k in &known {
        eprintln!("{k}");
    }
    assert!(
        failures.is_empty(),
        "{} failure(s):\n{}",
        failures.len(),
        failures.join("\n")
    );
}

#[test]
fn location_parsing() {
    let e = "error: a/b.toml:12:7: key `x`: bad";
    assert_eq!(location_after(e, "a/b.toml"), Some((12, 7)));
    assert_eq!(location_after("error: a/b.toml: key `x`", "a/b.toml"), None);
    assert_eq!(location_after("error: a/b.toml:12: bad", "a/b.toml"), None);
}
