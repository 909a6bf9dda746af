//! Behaviour pinned bit for bit: `plan` on every shipped scene (and the built-in one), seeds
//! 1-2, both planners, must give the path JSON that `tests/fixtures/paths/` holds, made by the
//! binary before the redesign (`tests/fixtures/paths/make.sh`). Only wall times may differ,
//! and keys added since (the optimal planners' `first_solution`, `progress`, `best_cost`,
//! their parameters and counters): every value the fixture holds must be there, unchanged.

use crate::common::{flycrane, manifest_dir};
use serde_json::Value;
use std::path::Path;

/// Whether `new` holds every key of `old` with the same value (objects may gain keys).
fn holds(new: &Value, old: &Value) -> bool {
    match (new, old) {
        (Value::Object(n), Value::Object(o)) => {
            o.iter().all(|(k, v)| n.get(k).is_some_and(|m| holds(m, v)))
        }
        (Value::Array(n), Value::Array(o)) => {
            n.len() == o.len() && n.iter().zip(o).all(|(a, b)| holds(a, b))
        }
        _ => new == old,
    }
}

/// The JSON without what a clock measures.
fn without_times(mut v: Value) -> Value {
    if let Some(stats) = v.get_mut("stats").and_then(Value::as_object_mut) {
        stats.remove("time_s");
        stats.remove("smoothing_time_s");
    }
    if let Some(first) = v.get_mut("first_solution").and_then(Value::as_object_mut) {
        first.remove("time_s");
    }
    if let Some(progress) = v.get_mut("progress").and_then(Value::as_array_mut) {
        for p in progress.iter_mut().filter_map(Value::as_object_mut) {
            p.remove("time_s");
        }
    }
    v
}

fn read_json(path: &Path) -> Value {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

#[test]
fn every_shipped_scene_plans_the_pinned_path() {
    let dir = manifest_dir().join("tests/fixtures/paths");
    let tmp = tempfile::tempdir().expect("a temporary folder");
    let mut fixtures: Vec<_> = std::fs::read_dir(&dir)
        .expect("the pinned paths")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "json"))
        .collect();
    fixtures.sort();
    assert_eq!(fixtures.len(), 28, "7 scenes x 2 planners x 2 seeds");
    let mut differ = Vec::new();
    for fixture in &fixtures {
        let stem = fixture
            .file_stem()
            .and_then(|s| s.to_str())
            .unwrap_or_default();
        let mut parts = stem.rsplitn(3, '_');
        let (seed, planner, scene) = (parts.next(), parts.next(), parts.next());
        let (Some(seed), Some(planner), Some(scene)) = (seed, planner, scene) else {
            panic!("{stem}: not SCENE_PLANNER_SEED");
        };
        let out = tmp.path().join(format!("{stem}.json"));
        let mut cmd = flycrane();
        cmd.arg("plan");
        if scene != "builtin" {
            cmd.arg(format!("scenes/{scene}.toml"));
        }
        cmd.args(["--planner", planner, "--seed", seed, "--quiet", "--out"])
            .arg(&out);
        let status = cmd.output().expect("flycrane runs").status;
        assert!(status.success(), "{stem}: plan exited {status}");
        if !holds(
            &without_times(read_json(&out)),
            &without_times(read_json(fixture)),
        ) {
            differ.push(stem.to_string());
        }
    }
    assert!(
        differ.is_empty(),
        "paths differ from the pinned ones: {differ:?}"
    );
}
