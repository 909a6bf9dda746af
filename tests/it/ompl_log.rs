//! `bench --ompl-log` read by OMPL's own tool: `ompl_benchmark_statistics.py` (the `ompl`
//! package from PyPI, in the virtual environment that `FLYCRANE_OMPL_VENV` names; `.ci/run`
//! makes it) turns the log into Planner Arena's SQLite database, and the database read back
//! holds every run with its values, and the anytime planner's best cost over time. Skipped
//! without the environment, unless `FLYCRANE_REQUIRE_OMPL=1`.

use crate::common::{describe, flycrane};
use std::path::PathBuf;

/// The virtual environment with OMPL, if there is one.
fn venv() -> Option<PathBuf> {
    let v = std::env::var_os("FLYCRANE_OMPL_VENV").map(PathBuf::from);
    match v {
        Some(p) if p.join("bin/python").exists() => Some(p),
        _ => {
            crate::common::skip_unless_required(
                "FLYCRANE_REQUIRE_OMPL",
                "FLYCRANE_OMPL_VENV names no virtual environment",
                "python3-venv, then `python3 -m venv DIR && DIR/bin/pip install ompl` \
                 and set FLYCRANE_OMPL_VENV=DIR",
            );
            None
        }
    }
}

/// The database's runs, planners and progress as JSON, read by Python's sqlite3.
const DUMP: &str = r#"
import json, sqlite3, sys
c = sqlite3.connect(sys.argv[1])
c.row_factory = sqlite3.Row
q = lambda s: [dict(r) for r in c.execute(s)]
print(json.dumps({
    "experiments": q("SELECT name, timelimit, runcount FROM experiments"),
    "planners": q("SELECT id, name, settings FROM plannerConfigs"),
    "runs": q("SELECT * FROM runs ORDER BY id"),
    "progress": q("SELECT * FROM progress ORDER BY runid, time"),
}))
"#;

#[test]
fn the_log_becomes_planner_arenas_database_with_every_run() {
    let Some(venv) = venv() else {
        return;
    };
    let tmp = tempfile::tempdir().unwrap();
    let (dir, log) = (tmp.path().join("b"), tmp.path().join("ridges.log"));
    let out = flycrane()
        .args([
            "bench",
            "scenes/ridges.toml",
            "--runs",
            "3",
            "--planners",
            "trrt,atrrt",
        ])
        .args(["--max-time", "0.3", "-q", "--out"])
        .arg(&dir)
        .arg("--ompl-log")
        .arg(&log)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", describe(&out));
    let db = tmp.path().join("bench.db");
    let script = std::process::Command::new(venv.join("bin/ompl_benchmark_statistics"))
        .arg("-d")
        .arg(&db)
        .arg(&log)
        .output()
        .expect("OMPL's statistics script runs");
    assert!(script.status.success(), "{}", describe(&script));
    let dump = std::process::Command::new(venv.join("bin/python"))
        .args(["-c", DUMP])
        .arg(&db)
        .output()
        .unwrap();
    assert!(dump.status.success(), "{}", describe(&dump));
    let v: serde_json::Value = serde_json::from_slice(&dump.stdout).unwrap();
    assert_eq!(v["experiments"][0]["name"], "Ridges");
    assert_eq!(v["experiments"][0]["runcount"], 3);
    assert_eq!(v["experiments"][0]["timelimit"], 0.3);
    let planners = v["planners"].as_array().unwrap();
    let names: Vec<&str> = planners
        .iter()
        .map(|p| p["name"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["flycrane_trrt", "flycrane_atrrt"]);
    assert!(
        planners[0]["settings"]
            .as_str()
            .unwrap()
            .contains("temperature_rate REAL = 0.1")
    );
    let csv = std::fs::read_to_string(dir.join("runs.csv")).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let runs = v["runs"].as_array().unwrap();
    assert_eq!(runs.len(), 6);
    for (run, line) in runs.iter().zip(csv.lines().skip(1)) {
        let f: Vec<&str> = line.split(',').collect();
        let num = |name: &str| f[col(name)].parse::<f64>().unwrap();
        assert_eq!(run["seed"].as_f64(), Some(num("seed")));
        assert_eq!(run["graph_states"].as_f64(), Some(num("nodes")));
        assert_eq!(run["expansions"].as_f64(), Some(num("expansions")));
        assert_eq!(run["time"].as_f64(), Some(num("time_s")));
        assert_eq!(
            run["mechanical_work"].as_f64(),
            Some(num("mechanical_work"))
        );
        assert_eq!(run["solution_length"].as_f64(), Some(num("length")));
        assert_eq!(run["best_cost"].as_f64(), Some(num("best_cost")));
        assert_eq!(run["solved"], 1);
        assert_eq!(run["status"], 6, "Exact solution");
    }
    let progress = v["progress"].as_array().unwrap();
    let atrrt: Vec<u64> = runs
        .iter()
        .filter(|r| r["plannerid"] == planners[1]["id"])
        .map(|r| r["id"].as_u64().unwrap())
        .collect();
    for id in atrrt {
        let costs: Vec<f64> = progress
            .iter()
            .filter(|p| p["runid"].as_u64() == Some(id))
            .map(|p| p["best_cost"].as_f64().unwrap())
            .collect();
        assert!(!costs.is_empty(), "run {id} has no progress");
        assert!(
            costs.windows(2).all(|w| w[1] <= w[0]),
            "the best cost rose: {costs:?}"
        );
        let best =
            runs.iter().find(|r| r["id"].as_u64() == Some(id)).unwrap()["best_cost"].as_f64();
        assert_eq!(costs.last().copied(), best);
    }
}
