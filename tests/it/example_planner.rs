//! Planners from outside the library, each written only against `flycrane-core`'s public API
//! and handed to the program's entry point, run through the tools: `examples/rrt_connect.rs`
//! (RRT-Connect, two trees) through `plan` and its path JSON, `bench` with its tables,
//! runs.csv and OMPL's log, `--list-parameters`, and a headless `--render` in compare mode;
//! `examples/prm.rs` (PRM\*, a roadmap with two parameters of its own) through the same, its
//! parameters taken by `--NAME`, `--set`, the scene's `[planner]` table and `--sweep`, a note
//! for what it does not read, and its graph drawn. `cargo test` builds the examples; this
//! runs the ones it built.

use crate::common::{describe, flycrane, gpu_or_skip, manifest_dir, text};
use std::path::PathBuf;
use std::process::Command;

/// Example `name`'s binary, built beside the tests (`target/debug/examples/NAME`).
fn example(name: &str) -> Command {
    let exe = std::env::current_exe().expect("the test binary's path");
    let dir = exe
        .parent()
        .and_then(|deps| deps.parent())
        .expect("target/debug");
    let path: PathBuf = dir.join("examples").join(name);
    assert!(path.exists(), "{} is built by cargo test", path.display());
    let mut cmd = Command::new(path);
    cmd.current_dir(manifest_dir());
    cmd
}

/// The RRT-Connect example.
fn rrt_connect() -> Command {
    example("rrt_connect")
}

/// The PRM* example.
fn prm() -> Command {
    example("prm")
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

/// The path JSON at `path`.
fn path_json(path: &std::path::Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).expect("the path JSON")).expect("JSON")
}

#[test]
fn the_roadmap_planner_takes_its_own_parameters_from_every_source() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let json = dir.path().join("p.json");
    // Its flag and --set.
    let out = prm()
        .args(["plan", "scenes/ridges.toml", "--planner", "prm"])
        .args(["--prm-radius", "4", "--set", "prm_k_factor=2", "--out"])
        .arg(&json)
        .output()
        .expect("the example runs");
    assert!(out.status.success(), "{}", describe(&out));
    let v = path_json(&json);
    assert_eq!(v["planner"], "prm", "{v}");
    assert!(v["solved"].as_bool().unwrap_or(false), "{v}");
    assert_eq!(v["parameters"]["prm_radius"], 4.0, "{v}");
    assert_eq!(v["parameters"]["prm_k_factor"], 2.0, "{v}");
    let summary = text(&out.stdout);
    assert!(summary.contains("r_prm 4, k_prm 2"), "{summary}");
    // The scene's [planner] table.
    let scene = dir.path().join("ridges.toml");
    let ridges = std::fs::read_to_string(manifest_dir().join("scenes/ridges.toml"))
        .expect("the shipped scene");
    let own = ridges.replace("[planner]\n", "[planner]\nprm_radius = 3.0\n");
    assert_ne!(own, ridges, "the scene has a [planner] table");
    std::fs::write(&scene, own).expect("a scene file");
    let out = prm()
        .arg("plan")
        .arg(&scene)
        .args(["--planner", "prm", "--out"])
        .arg(&json)
        .output()
        .expect("the example runs");
    assert!(out.status.success(), "{}", describe(&out));
    assert_eq!(path_json(&json)["parameters"]["prm_radius"], 3.0);
    // Out of its range: refused, named.
    let out = prm()
        .args(["plan", "--planner", "prm", "--prm-radius", "-1"])
        .output()
        .expect("the example runs");
    assert_eq!(out.status.code(), Some(2), "{}", describe(&out));
    assert!(text(&out.stderr).contains("prm_radius") || text(&out.stderr).contains("prm-radius"));
    // The program without the planner does not know its parameters.
    let out = flycrane()
        .args(["plan", "--set", "prm_radius=1"])
        .output()
        .expect("flycrane runs");
    assert_eq!(out.status.code(), Some(2), "{}", describe(&out));
    assert!(
        text(&out.stderr).contains("prm_radius"),
        "{}",
        describe(&out)
    );
}

#[test]
fn the_roadmap_planner_lists_what_it_reads_and_notes_what_it_does_not() {
    let out = prm()
        .args(["plan", "--list-parameters", "--planner", "prm"])
        .output()
        .expect("the example runs");
    assert!(out.status.success(), "{}", describe(&out));
    let listed = text(&out.stdout);
    let names: Vec<&str> = listed
        .lines()
        .skip(2)
        .filter_map(|l| l.split_whitespace().next())
        .collect();
    for name in [
        "prm_radius",
        "prm_k_factor",
        "edge_resolution",
        "max_time_s",
    ] {
        assert!(names.contains(&name), "{name}: {listed}");
    }
    for name in ["step", "goal_bias", "temperature_rate", "guide_share"] {
        assert!(!names.contains(&name), "{name}: {listed}");
    }
    // Every planner's list: its rows are read by prm alone.
    let out = prm()
        .args(["plan", "--list-parameters"])
        .output()
        .expect("the example runs");
    let row = text(&out.stdout)
        .lines()
        .find(|l| l.starts_with("prm_radius "))
        .map(str::to_string)
        .unwrap_or_default();
    assert!(row.contains(" prm "), "{row}");
    // A parameter it does not read: one note, and the run goes on.
    let out = prm()
        .args(["plan", "--planner", "prm", "--set", "step=0.2", "-q"])
        .output()
        .expect("the example runs");
    assert!(out.status.success(), "{}", describe(&out));
    let notes = text(&out.stderr);
    assert!(notes.contains("prm does not read `step`"), "{notes}");
    // And T-RRT, in the same program, does not read prm's.
    let out = prm()
        .args(["plan", "scenes/ridges.toml", "--prm-radius", "2", "-q"])
        .output()
        .expect("the example runs");
    assert!(out.status.success(), "{}", describe(&out));
    assert!(
        text(&out.stderr).contains("trrt does not read `prm_radius`"),
        "{}",
        describe(&out)
    );
}

#[test]
fn the_roadmap_planner_is_swept_over_its_own_parameter() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let bench = dir.path().join("bench");
    let out = prm()
        .args(["bench", "scenes/ridges.toml", "--planners", "prm,trrt"])
        .args([
            "--sweep",
            "prm_k_factor=0.5,2",
            "--runs",
            "2",
            "--threads",
            "2",
        ])
        .arg("--out")
        .arg(&bench)
        .output()
        .expect("the example runs");
    assert!(out.status.success(), "{}", describe(&out));
    let csv = std::fs::read_to_string(bench.join("runs.csv")).expect("runs.csv");
    let header: Vec<&str> = csv.lines().next().unwrap_or_default().split(',').collect();
    let column = header
        .iter()
        .position(|c| *c == "param_prm_k_factor")
        .unwrap_or_else(|| panic!("a column for the planner's own parameter: {header:?}"));
    let planner = header
        .iter()
        .position(|c| *c == "planner")
        .expect("planner");
    let mut values: Vec<(String, String)> = csv
        .lines()
        .skip(1)
        .map(|l| {
            let cells: Vec<&str> = l.split(',').collect();
            (cells[planner].to_string(), cells[column].to_string())
        })
        .collect();
    values.sort();
    values.dedup();
    // prm runs at both values; T-RRT, which does not read it, once.
    assert_eq!(
        values.iter().filter(|(p, _)| p.starts_with("prm")).count(),
        2,
        "{values:?}"
    );
    assert_eq!(
        csv.lines().filter(|l| l.contains(",trrt,")).count(),
        2,
        "{csv}"
    );
}

#[test]
fn the_roadmap_is_drawn() {
    if gpu_or_skip().is_none() {
        return;
    }
    let dir = tempfile::tempdir().expect("a temporary folder");
    let picture = |tree: &str| {
        let png = dir.path().join(format!("{tree}.png"));
        let out = prm()
            .args([
                "view",
                "scenes/ridges.toml",
                "--planner",
                "prm",
                "--tree",
                tree,
            ])
            .args(["--width", "480", "--height", "270", "--render"])
            .arg(&png)
            .output()
            .expect("the example runs");
        assert!(out.status.success(), "{}", describe(&out));
        image::open(&png).expect("a PNG").to_rgb8()
    };
    let (full, hidden) = (picture("full"), picture("hidden"));
    let differ = full
        .pixels()
        .zip(hidden.pixels())
        .filter(|(a, b)| a != b)
        .count();
    // The roadmap's edges (about 150 of them) cover a few thousand pixels.
    assert!(
        differ > 1000,
        "{differ} pixels differ with the roadmap drawn"
    );
}

#[test]
fn the_roadmap_planner_counts_under_names_of_its_own_in_every_tool() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let json = dir.path().join("p.json");
    let out = prm()
        .args(["plan", "scenes/ridges.toml", "--planner", "prm", "--out"])
        .arg(&json)
        .output()
        .expect("the example runs");
    assert!(out.status.success(), "{}", describe(&out));
    // The path JSON: the shared counters, then the roadmap's own; none of T-RRT's.
    let v = path_json(&json);
    let counters = v["stats"]["counters"].as_object().expect("counters");
    let mut names: Vec<&str> = counters.keys().map(String::as_str).collect();
    names.sort_unstable();
    assert_eq!(
        names,
        ["added", "edges", "edges_refused", "expansions", "invalid"],
        "{v}"
    );
    let edges = counters["edges"].as_u64().unwrap_or(0);
    assert!(edges > 0, "{v}");
    // The summary names what it counted.
    let summary = text(&out.stdout);
    assert!(summary.contains(&format!("edges {edges}")), "{summary}");
    assert!(!summary.contains("downhill"), "{summary}");
    // runs.csv: one `counters` column, each planner's own names in it.
    let bench = dir.path().join("bench");
    let out = prm()
        .args([
            "bench",
            "scenes/ridges.toml",
            "--planners",
            "prm,trrt",
            "--runs",
            "1",
        ])
        .arg("--out")
        .arg(&bench)
        .output()
        .expect("the example runs");
    assert!(out.status.success(), "{}", describe(&out));
    let csv = std::fs::read_to_string(bench.join("runs.csv")).expect("runs.csv");
    let header: Vec<&str> = csv.lines().next().unwrap_or_default().split(',').collect();
    assert_eq!(header.last(), Some(&"counters"), "{header:?}");
    let row = |planner: &str| {
        csv.lines()
            .find(|l| l.contains(&format!(",{planner},")))
            .and_then(|l| l.rsplit(',').next())
            .unwrap_or_default()
            .to_string()
    };
    let (prm_row, trrt_row) = (row("prm"), row("trrt"));
    assert!(
        prm_row.starts_with("expansions=") && prm_row.contains(" edges="),
        "{prm_row}"
    );
    assert!(
        trrt_row.contains(" downhill=") && !trrt_row.contains("edges"),
        "{trrt_row}"
    );
}
