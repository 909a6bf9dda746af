//! A planner from outside the library, `examples/rrt_connect.rs` (RRT-Connect, written only
//! against `flycrane-core`'s public API and handed to the program's entry point), runs
//! through the tools: `plan` and its path JSON, `bench` with its tables, runs.csv and OMPL's
//! log, `--list-parameters`, and a headless `--render` in compare mode. `cargo test` builds the
//! examples; this runs the one it built.

use crate::common::{describe, flycrane, gpu_or_skip, manifest_dir, text};
use std::path::PathBuf;
use std::process::Command;

/// The example's binary, built beside the tests (`target/debug/examples/rrt_connect`).
fn rrt_connect() -> Command {
    let exe = std::env::current_exe().expect("the test binary's path");
    let dir = exe
        .parent()
        .and_then(|deps| deps.parent())
        .expect("target/debug");
    let path: PathBuf = dir.join("examples").join("rrt_connect");
    assert!(path.exists(), "{} is built by cargo test", path.display());
    let mut cmd = Command::new(path);
    cmd.current_dir(manifest_dir());
    cmd
}

#[test]
fn the_example_planner_plans_and_writes_the_path_json() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let json = dir.path().join("p.json");
    let out = rrt_connect()
        .args([
            "plan",
            "scenes/ridges.toml",
            "--planner",
            "rrtconnect",
            "--out",
        ])
        .arg(&json)
        .output()
        .expect("the example runs");
    assert!(out.status.success(), "{}", describe(&out));
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).expect("the path JSON"))
            .expect("JSON");
    assert_eq!(v["planner"], "rrtconnect", "{v}");
    assert!(v["solved"].as_bool().unwrap_or(false), "{v}");
    assert!(v["waypoints"].as_array().is_some_and(|w| w.len() >= 2));
    // Its parameters: the rows every planner reads, no temperature.
    let out = rrt_connect()
        .args(["plan", "--list-parameters", "--planner", "rrtconnect"])
        .output()
        .expect("the example runs");
    let listed = text(&out.stdout);
    assert!(
        listed.contains("step") && !listed.contains("temperature"),
        "{listed}"
    );
    // The program without it does not know it, and says which planners there are.
    let out = flycrane()
        .args(["plan", "--planner", "rrtconnect"])
        .output()
        .expect("flycrane runs");
    assert_eq!(out.status.code(), Some(2), "{}", describe(&out));
    assert!(text(&out.stderr).contains("trrt"), "{}", describe(&out));
}

#[test]
fn the_example_planner_is_benchmarked_beside_trrt() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let bench = dir.path().join("bench");
    let log = dir.path().join("ompl.log");
    let out = rrt_connect()
        .args([
            "bench",
            "scenes/ridges.toml",
            "--planners",
            "rrtconnect,trrt",
            "--runs",
            "2",
            "--threads",
            "2",
            "--out",
        ])
        .arg(&bench)
        .arg("--ompl-log")
        .arg(&log)
        .output()
        .expect("the example runs");
    assert!(out.status.success(), "{}", describe(&out));
    let table = std::fs::read_to_string(bench.join("table.md")).expect("table.md");
    assert!(table.contains("| Ridges | rrtconnect | 2/2 |"), "{table}");
    let csv = std::fs::read_to_string(bench.join("runs.csv")).expect("runs.csv");
    assert_eq!(
        csv.lines().filter(|l| l.contains("rrtconnect")).count(),
        2,
        "{csv}"
    );
    let ompl = std::fs::read_to_string(&log).expect("OMPL's log");
    assert!(ompl.contains("rrtconnect"), "{ompl}");
    // Resumed by the same program, the folder's planner is known again.
    let out = rrt_connect()
        .args([
            "bench",
            "scenes/ridges.toml",
            "--planners",
            "rrtconnect,trrt",
        ])
        .args(["--runs", "2", "--resume", "--out"])
        .arg(&bench)
        .output()
        .expect("the example runs");
    assert!(out.status.success(), "{}", describe(&out));
}

#[test]
fn the_example_planner_is_drawn_beside_trrt() {
    if gpu_or_skip().is_none() {
        return;
    }
    let dir = tempfile::tempdir().expect("a temporary folder");
    let png = dir.path().join("compare.png");
    let out = rrt_connect()
        .args([
            "view",
            "scenes/ridges.toml",
            "--compare",
            "--planner",
            "rrtconnect",
        ])
        .args([
            "--versus", "trrt", "--width", "640", "--height", "360", "--render",
        ])
        .arg(&png)
        .output()
        .expect("the example runs");
    assert!(out.status.success(), "{}", describe(&out));
    let said = format!("{}{}", text(&out.stdout), text(&out.stderr));
    assert!(said.contains("rrtconnect: solved"), "{said}");
    let picture = image::open(&png).expect("a PNG").to_rgb8();
    assert_eq!(picture.dimensions(), (1280, 360), "two views side by side");
}
