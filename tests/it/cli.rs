//! The command line as users and scripts see it (docs/design.md §Interface): help, `inspect`'s JSON,
//! `--config` parsing, `check`, exit codes, and no panics.

use crate::common;

use common::{describe, flycrane, manifest_dir, run, text};
use serde_json::Value;
use std::collections::BTreeSet;
use std::io::Write;
use std::process::Output;

fn assert_no_panic(out: &Output) {
    assert!(
        !text(&out.stderr).contains("panicked") && !text(&out.stdout).contains("panicked"),
        "panicked: {}",
        describe(out)
    );
    assert_ne!(out.status.code(), Some(101), "panicked: {}", describe(out));
}

fn assert_code(out: &Output, code: i32) {
    assert_no_panic(out);
    assert_eq!(out.status.code(), Some(code), "{}", describe(out));
}

/// Runs `inspect` with the arguments and parses its stdout as one JSON object.
fn inspect_json(args: &[&str]) -> serde_json::Map<String, Value> {
    let mut all = vec!["inspect"];
    all.extend_from_slice(args);
    let out = run(&all);
    assert_code(&out, 0);
    match serde_json::from_slice::<Value>(&out.stdout) {
        Ok(Value::Object(map)) => map,
        other => panic!("not a JSON object: {other:?}\n{}", describe(&out)),
    }
}

/// The subcommand names listed under `Commands:` in a clap help text.
fn listed_subcommands(help: &str) -> Vec<String> {
    help.lines()
        .skip_while(|l| !l.trim_start().starts_with("Commands:"))
        .skip(1)
        .take_while(|l| l.starts_with("  "))
        .filter_map(|l| l.split_whitespace().next())
        .map(str::to_string)
        .collect()
}

const REPORT_KEYS: [&str; 10] = [
    "robots",
    "tensions",
    "tension_lowest",
    "tension_highest",
    "thrust_highest",
    "feasible",
    "collision_free",
    "valid",
    "cost",
    "violations",
];

#[test]
fn help_lists_every_subcommand_and_each_subcommand_has_help() {
    let out = run(&["--help"]);
    assert_code(&out, 0);
    let help = text(&out.stdout);
    for word in ["inspect", "check", "--help", "--version"] {
        assert!(
            help.contains(word),
            "`--help` does not mention {word}:\n{help}"
        );
    }
    let subs = listed_subcommands(&help);
    for needed in ["inspect", "check"] {
        assert!(
            subs.iter().any(|s| s == needed),
            "`{needed}` not under Commands: {subs:?}"
        );
    }
    for sub in subs.iter().filter(|s| *s != "help") {
        let out = run(&[sub, "--help"]);
        assert_code(&out, 0);
        assert!(
            text(&out.stdout).contains("Usage"),
            "`{sub} --help`:\n{}",
            describe(&out)
        );
    }
}

#[test]
fn inspect_help_mentions_every_flag() {
    let out = run(&["inspect", "--help"]);
    assert_code(&out, 0);
    let help = text(&out.stdout);
    for word in ["--config", "--goal", "--compact", "--help", "SCENE"] {
        assert!(
            help.contains(word),
            "`inspect --help` does not mention {word}:\n{help}"
        );
    }
    // The JSON keys are documented in the long help.
    for key in REPORT_KEYS {
        assert!(
            help.contains(key),
            "`inspect --help` does not mention {key}"
        );
    }
}

#[test]
fn check_help_mentions_scene() {
    let out = run(&["check", "--help"]);
    assert_code(&out, 0);
    assert!(text(&out.stdout).contains("SCENE"), "{}", describe(&out));
}

#[test]
fn version_exits_0() {
    let out = run(&["--version"]);
    assert_code(&out, 0);
    assert!(text(&out.stdout).contains(env!("CARGO_PKG_VERSION")));
}

#[test]
fn inspect_builtin_prints_exactly_the_documented_keys() {
    let map = inspect_json(&[]);
    let keys: BTreeSet<&str> = map.keys().map(String::as_str).collect();
    let want: BTreeSet<&str> = REPORT_KEYS.into_iter().collect();
    assert_eq!(keys, want);

    let robots = map["robots"].as_array().expect("robots is a list");
    assert_eq!(robots.len(), 3);
    for r in robots {
        let r = r.as_array().expect("a robot is a list");
        assert_eq!(r.len(), 3);
        assert!(r.iter().all(|v| v.as_f64().is_some_and(f64::is_finite)));
    }
    for (key, n) in [
        ("tensions", 6),
        ("tension_lowest", 6),
        ("tension_highest", 6),
        ("thrust_highest", 3),
    ] {
        let list = map[key]
            .as_array()
            .unwrap_or_else(|| panic!("{key} is a list"));
        assert_eq!(list.len(), n, "{key}");
        assert!(list.iter().all(|v| v.as_f64().is_some()), "{key}");
    }
    for key in ["feasible", "collision_free", "valid"] {
        assert!(map[key].is_boolean(), "{key} is a boolean");
    }
    assert!(map["violations"].is_array());
    // The built-in scene's start is valid: a positive cost, no violations.
    assert_eq!(map["valid"], Value::Bool(true), "{map:?}");
    assert!(map["cost"].as_f64().is_some_and(|c| c > 0.0), "{map:?}");
    assert_eq!(map["violations"].as_array().map(Vec::len), Some(0));
}

#[test]
fn inspect_compact_is_one_line_and_goal_is_inspected() {
    let out = run(&["inspect", "--compact"]);
    assert_code(&out, 0);
    assert_eq!(text(&out.stdout).trim_end().lines().count(), 1);
    let goal = inspect_json(&["--goal"]);
    let start = inspect_json(&[]);
    assert_ne!(goal["robots"], start["robots"]);
}

#[test]
fn config_with_8_numbers_is_refused() {
    let out = run(&["inspect", "--config", "0,-5,1,0,0,90,55,55"]);
    assert_code(&out, 2);
    assert!(text(&out.stderr).contains("--config"), "{}", describe(&out));
    assert!(text(&out.stdout).is_empty(), "{}", describe(&out));
}

/// `inspect --config BAD` exits 2 with a message naming `--config`.
fn assert_config_refused(bad: &str) {
    let out = run(&["inspect", "--config", bad]);
    assert_code(&out, 2);
    assert!(
        text(&out.stderr).contains("--config"),
        "--config {bad:?}: {}",
        describe(&out)
    );
}

#[test]
fn config_with_10_numbers_is_refused() {
    assert_config_refused("0,-5,1,0,0,90,55,55,55,55");
}

#[test]
fn config_with_a_non_number_is_refused() {
    for bad in [
        "0,-5,1,0,0,ninety,55,55,55",
        "0,-5,1,0,0,,55,55,55",
        "0;-5;1;0;0;90;55;55;55",
        "",
    ] {
        assert_config_refused(bad);
    }
}

#[test]
fn config_with_nan_or_infinity_is_refused() {
    for bad in [
        "0,-5,1,0,0,90,55,55,nan",
        "NaN,-5,1,0,0,90,55,55,55",
        "0,-5,inf,0,0,90,55,55,55",
        "0,-5,1,0,0,-infinity,55,55,55",
        "0,-5,1e999,0,0,90,55,55,55",
    ] {
        assert_config_refused(bad);
    }
}

#[test]
fn config_missing_its_value_is_refused() {
    let out = run(&["inspect", "--config"]);
    assert_code(&out, 2);
    assert!(text(&out.stderr).contains("--config"), "{}", describe(&out));
}

#[test]
fn config_with_negative_numbers_is_accepted() {
    for args in [
        ["--config", "-1,0,2,0,0,0,60,60,60"],
        ["--config", "-1,-2,2,-10,5,-30,60,60,60"],
        ["--config=-1,0,2,0,0,0,60,60,60", "--compact"],
    ] {
        let map = inspect_json(&args);
        assert_eq!(map.len(), REPORT_KEYS.len(), "{args:?}: {map:?}");
    }
    // Spaces around the numbers are allowed.
    let map = inspect_json(&["--config", "-1, 0, 2, 0, 0, 0, 60, 60, 60"]);
    assert!(map.contains_key("valid"));
}

#[test]
fn config_and_goal_conflict() {
    let out = run(&["inspect", "--goal", "--config", "0,-5,1,0,0,90,55,55,55"]);
    assert_code(&out, 2);
}

#[test]
fn config_outside_the_bounds_is_invalid_with_a_position_violation() {
    // The Rescue scene's position_max z is 8 m.
    let map = inspect_json(&["--config", "0,0,20,0,0,0,55,55,55"]);
    assert_eq!(map["valid"], Value::Bool(false), "{map:?}");
    let violations: Vec<&str> = map["violations"]
        .as_array()
        .expect("violations is a list")
        .iter()
        .map(|v| v.as_str().expect("a violation is a string"))
        .collect();
    assert!(
        violations.iter().any(|v| v.contains("position")),
        "{violations:?}"
    );
}

#[test]
fn inspect_of_the_rescue_file_agrees_with_the_builtin() {
    let from_file = inspect_json(&["scenes/rescue.toml"]);
    let builtin = inspect_json(&[]);
    assert_eq!(from_file, builtin);
}

#[test]
fn check_builtin_exits_0() {
    let out = run(&["check"]);
    assert_code(&out, 0);
    let stdout = text(&out.stdout);
    assert!(stdout.contains("start: valid"), "{stdout}");
    assert!(stdout.contains("goal: valid"), "{stdout}");
}

#[test]
fn check_rescue_file_exits_0() {
    let out = run(&["check", "scenes/rescue.toml"]);
    assert_code(&out, 0);
    let abs = manifest_dir().join("scenes/rescue.toml");
    let out = flycrane()
        .arg("check")
        .arg(&abs)
        .current_dir(std::env::temp_dir())
        .output()
        .expect("flycrane runs");
    assert_code(&out, 0);
}

#[test]
fn check_missing_file_exits_2_naming_it() {
    for sub in ["check", "inspect"] {
        let out = run(&[sub, "/nonexistent.toml"]);
        assert_code(&out, 2);
        assert!(
            text(&out.stderr).contains("/nonexistent.toml"),
            "{}",
            describe(&out)
        );
        assert!(text(&out.stdout).is_empty(), "{}", describe(&out));
    }
}

#[test]
fn check_a_directory_exits_2() {
    let out = run(&["check", "scenes"]);
    assert_code(&out, 2);
    assert!(text(&out.stderr).contains("scenes"), "{}", describe(&out));
}

#[test]
fn check_a_file_that_is_not_utf8_exits_2() {
    let mut f = tempfile::NamedTempFile::with_suffix(".toml").expect("a temporary file");
    f.write_all(b"name = \"\xff\xfe\"\n[flycrane]\n")
        .expect("write");
    let path = f.path().to_str().expect("a UTF-8 path").to_string();
    let out = run(&["check", &path]);
    assert_code(&out, 2);
    assert!(text(&out.stderr).contains(&path), "{}", describe(&out));
}

/// scenes/rescue.toml with its meshes pointing at the real assets (so it can live in a
/// temporary folder) and one substitution.
fn rescue_variant(old: &str, new: &str) -> String {
    let text = std::fs::read_to_string(manifest_dir().join("scenes/rescue.toml"))
        .expect("scenes/rescue.toml reads");
    assert!(text.contains(old), "rescue.toml has no `{old}`");
    let assets = manifest_dir().join("assets");
    let assets = assets.to_str().expect("a UTF-8 path");
    text.replace(old, new)
        .replace("\"../assets/", &format!("\"{assets}/"))
}

fn temp_scene(text: &str) -> tempfile::NamedTempFile {
    let mut f = tempfile::NamedTempFile::with_suffix(".toml").expect("a temporary file");
    f.write_all(text.as_bytes()).expect("write the scene");
    f
}

#[test]
fn rescue_variant_in_a_temp_folder_is_valid() {
    let f = temp_scene(&rescue_variant("max_thrust = 20.06", "max_thrust = 20.06"));
    let out = flycrane()
        .arg("check")
        .arg(f.path())
        .output()
        .expect("flycrane runs");
    assert_code(&out, 0);
}

#[test]
fn check_statically_infeasible_start_exits_2_naming_the_constraint() {
    let f = temp_scene(&rescue_variant("max_thrust = 20.06", "max_thrust = 0.01"));
    let out = flycrane()
        .arg("check")
        .arg(f.path())
        .output()
        .expect("flycrane runs");
    assert_code(&out, 2);
    let all = format!("{}{}", text(&out.stdout), text(&out.stderr));
    assert!(all.contains("start: INVALID"), "{}", describe(&out));
    assert!(all.contains("max_thrust"), "{}", describe(&out));
    assert!(all.contains("thrust"), "{}", describe(&out));

    // inspect reports the same configuration as infeasible, with a null cost.
    let path = f.path().to_str().expect("a UTF-8 path");
    let map = inspect_json(&[path]);
    assert_eq!(map["feasible"], Value::Bool(false), "{map:?}");
    assert_eq!(map["valid"], Value::Bool(false), "{map:?}");
    assert_eq!(map["cost"], Value::Null, "{map:?}");
    let violations = map["violations"].as_array().expect("a list");
    assert!(
        violations
            .iter()
            .any(|v| v.as_str().is_some_and(|s| s.contains("thrust"))),
        "{violations:?}"
    );
}

/// Runs `check` and `inspect` on a Rescue variant and returns (check's stdout, inspect's JSON).
fn check_and_inspect(scene: &str) -> (String, serde_json::Map<String, Value>) {
    let f = temp_scene(scene);
    let path = f.path().to_str().expect("a UTF-8 path").to_string();
    let out = run(&["check", &path]);
    assert_no_panic(&out);
    (text(&out.stdout), inspect_json(&[&path]))
}

/// A valid configuration has a finite, positive cost (docs/design.md §Cost), whatever the scale of
/// the parameters.
fn assert_valid_means_positive_cost(stdout: &str, map: &serde_json::Map<String, Value>) {
    if map["valid"] == Value::Bool(true) {
        let cost = map["cost"].as_f64();
        assert!(
            cost.is_some_and(|c| c.is_finite() && c > 0.0),
            "valid with cost {cost:?}; check printed:\n{stdout}"
        );
    }
    assert!(!stdout.contains("cost NaN"), "{stdout}");
    assert!(!stdout.contains("cost 0.000000e0"), "{stdout}");
}

#[test]
fn huge_tension_max_keeps_a_valid_start_with_a_positive_cost() {
    let (stdout, map) =
        check_and_inspect(&rescue_variant("tension_max = 10.0", "tension_max = 1e60"));
    assert_valid_means_positive_cost(&stdout, &map);
}

#[test]
fn huge_max_thrust_keeps_a_positive_paper_cost() {
    let scene = rescue_variant("max_thrust = 20.06", "max_thrust = 1e200")
        .replace("kind = \"normalized\"", "kind = \"paper\"");
    let (stdout, map) = check_and_inspect(&scene);
    assert_valid_means_positive_cost(&stdout, &map);
}

#[test]
fn no_arguments_does_not_panic_and_shows_usage() {
    let out = run(&[]);
    assert_no_panic(&out);
    assert!(
        matches!(out.status.code(), Some(0 | 2)),
        "{}",
        describe(&out)
    );
    let all = format!("{}{}", text(&out.stdout), text(&out.stderr));
    assert!(all.contains("Usage"), "{}", describe(&out));
}

#[test]
fn unknown_subcommand_and_flag_exit_2() {
    for args in [
        &["frobnicate"][..],
        &["inspect", "--frobnicate"][..],
        &["check", "a.toml", "b.toml"][..],
    ] {
        let out = run(args);
        assert_code(&out, 2);
    }
}

// ---- plan ----

/// Runs `plan` with `--out` into a temporary file; returns the output and the parsed JSON.
fn plan_json(args: &[&str]) -> (Output, Value) {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let out_path = dir.path().join("path.json");
    let out_arg = out_path.to_string_lossy().into_owned();
    let mut all = vec!["plan"];
    all.extend_from_slice(args);
    all.extend_from_slice(&["--out", &out_arg]);
    let out = run(&all);
    assert_no_panic(&out);
    let json = std::fs::read_to_string(&out_path)
        .ok()
        .and_then(|t| serde_json::from_str(&t).ok())
        .unwrap_or_else(|| panic!("no path JSON written\n{}", describe(&out)));
    (out, json)
}

fn keys(v: &Value) -> BTreeSet<String> {
    v.as_object()
        .map(|m| m.keys().cloned().collect())
        .unwrap_or_default()
}

fn numbers<const N: usize>(v: &Value) -> [f64; N] {
    let a = v.as_array().expect("an array");
    assert_eq!(a.len(), N);
    std::array::from_fn(|k| a[k].as_f64().expect("a number"))
}

/// Every waypoint of a returned path is valid through `inspect`'s code path, its reported cost
/// and robots are the model's, and every edge is valid at the edge resolution.
fn assert_path_valid(scene_file: Option<&str>, json: &Value) {
    use flycrane::model::Configuration;
    use flycrane::planner::Space;
    use flycrane::spaces::FlyCraneSpace;
    use flycrane::validity::Validator;
    let scene = match scene_file {
        Some(f) => flycrane::scene::load_file(&manifest_dir().join(f)).expect("the scene loads"),
        None => flycrane::scene::builtin::rescue().expect("the built-in scene loads"),
    };
    let validator = Validator::new(&scene);
    let space = FlyCraneSpace::new(&scene);
    let resolution = json["parameters"]["edge_resolution"]
        .as_f64()
        .expect("resolution");
    let waypoints: Vec<Configuration> = json["waypoints"]
        .as_array()
        .expect("waypoints")
        .iter()
        .map(|w| {
            let q = Configuration::from_degrees(
                numbers(&w["position"]),
                numbers(&w["tilt_torsion_deg"]),
                numbers(&w["alpha_deg"]),
            );
            let r = validator.inspect(&q);
            assert!(r.valid, "an invalid waypoint: {:?}", r.violations);
            let cost = w["cost"].as_f64().expect("a cost");
            assert!((cost / r.cost.expect("a cost") - 1.0).abs() < 1e-9);
            for (k, model) in r.robots.iter().enumerate() {
                let reported = numbers::<3>(&w["robots"][k]);
                assert!(
                    reported
                        .iter()
                        .zip(model)
                        .all(|(a, b)| (a - b).abs() < 1e-9)
                );
            }
            q
        })
        .collect();
    assert!(waypoints.len() >= 2);
    assert!(
        space.distance(&waypoints[0], &scene.start) < 1e-9,
        "starts at the start"
    );
    assert!(
        space.distance(&waypoints[waypoints.len() - 1], &scene.goal) < 1e-9,
        "ends at the goal"
    );
    for w in waypoints.windows(2) {
        assert!(
            space.edge_valid(&w[0], &w[1], resolution),
            "an invalid edge"
        );
    }
}

#[test]
fn plan_writes_the_documented_path_json_and_a_valid_path() {
    for planner in ["trrt", "rrt"] {
        let (out, json) = plan_json(&["scenes/open.toml", "--planner", planner, "--seed", "3"]);
        assert_code(&out, 0);
        for k in ["scene", "planner", "seed", "solved", "stats", "waypoints"] {
            assert!(keys(&json).contains(k), "{k} missing");
        }
        for k in [
            "time_s",
            "nodes",
            "expansions",
            "avg_cost",
            "max_cost",
            "mechanical_work",
            "integral_cost",
            "length",
            "smoothing",
        ] {
            assert!(keys(&json["stats"]).contains(k), "stats.{k} missing");
        }
        for w in json["waypoints"].as_array().expect("waypoints") {
            assert_eq!(
                keys(w),
                [
                    "alpha_deg",
                    "cost",
                    "position",
                    "robots",
                    "tilt_torsion_deg"
                ]
                .map(String::from)
                .into(),
            );
        }
        assert_eq!(json["planner"], planner);
        assert_eq!(json["seed"], 3);
        assert_eq!(json["solved"], true);
        assert_eq!(json["stats"]["smoothing"], "length");
        let summary = text(&out.stdout);
        assert!(
            summary.contains("MW") && summary.contains("avgC"),
            "{summary}"
        );
        assert_path_valid(Some("scenes/open.toml"), &json);
    }
}

#[test]
fn plan_on_the_builtin_scene_returns_a_valid_unsmoothed_path() {
    // (The paper's one-tree T-RRT rarely reaches a FlyCrane goal within a minute; see README.)
    for (planner, trees) in [("trrt", "2"), ("rrt", "2"), ("rrt", "1")] {
        let args = [
            "--planner",
            planner,
            "--smooth",
            "none",
            "--trees",
            trees,
            "--seed",
            "2",
        ];
        let (out, json) = plan_json(&args);
        assert_code(&out, 0);
        assert_eq!(json["stats"]["smoothing"], "none");
        assert_eq!(
            json["waypoints"].as_array().map(Vec::len),
            json["stats"]["raw_waypoints"].as_u64().map(|n| n as usize)
        );
        assert_path_valid(None, &json);
    }
}

#[test]
fn plan_is_deterministic_for_a_seed() {
    let (_, a) = plan_json(&["scenes/open.toml", "--seed", "11", "--smooth", "cost"]);
    let (_, b) = plan_json(&["scenes/open.toml", "--seed", "11", "--smooth", "cost"]);
    assert_eq!(a["waypoints"], b["waypoints"]);
    assert_eq!(a["stats"]["expansions"], b["stats"]["expansions"]);
}

#[test]
fn plan_exits_1_when_the_goal_is_walled_off() {
    let (out, json) = plan_json(&[
        "tests/fixtures/walled_off.toml",
        "--max-time",
        "1.5",
        "--quiet",
    ]);
    assert_code(&out, 1);
    let err = text(&out.stderr);
    assert!(
        err.contains("no path found in") && err.contains("nodes") && err.contains("expansions"),
        "{err}"
    );
    assert_eq!(json["solved"], false);
    assert_eq!(json["waypoints"].as_array().map(Vec::len), Some(0));
    let t = json["stats"]["time_s"].as_f64().expect("time_s");
    assert!(
        (1.5..3.0).contains(&t),
        "the time limit was not kept: {t} s"
    );
    // An expansion limit stops it too.
    let (out, json) = plan_json(&["tests/fixtures/walled_off.toml", "--max-expansions", "300"]);
    assert_code(&out, 1);
    assert_eq!(json["stats"]["expansions"], 300);
}

#[test]
fn plan_refuses_bad_arguments_with_exit_2() {
    let cases: &[(&[&str], &str)] = &[
        (&["plan", "--planner", "prm"], "--planner"),
        (&["plan", "--planner", "trtt"], "did you mean `trrt`?"),
        (&["bench", "--planners", "rrt,trtt"], "did you mean `trrt`?"),
        (&["plan", "--smooth", "spline"], "--smooth"),
        (&["plan", "--set", "step"], "--set"),
        (&["plan", "--set", "nope=1"], "unknown planner parameter"),
        (&["plan", "--set", "step=-1"], "step"),
        (&["plan", "--set", "goal_bias=abc"], "not a number"),
        (&["plan", "--trees", "3"], "--trees"),
        (&["plan", "--max-time", "-1"], "--max-time"),
        (&["plan", "--max-time", "nan"], "--max-time"),
        (&["plan", "--out", "/nonexistent/dir/path.json"], "--out"),
        (&["plan", "no/such/scene.toml"], "no/such/scene.toml"),
    ];
    assert_refused(cases);
}

#[test]
fn a_planner_is_named_by_its_name_or_its_label_in_any_case() {
    for name in ["RRT", "T-RRT", "TRRT", "rrt*"] {
        let out = run(&["plan", "scenes/ridges.toml", "--planner", name, "--quiet"]);
        assert_code(&out, 0);
    }
}

/// Each command exits 2 with its needle in the message.
fn assert_refused(cases: &[(&[&str], &str)]) {
    for (args, needle) in cases {
        let out = run(args);
        assert_code(&out, 2);
        assert!(
            text(&out.stderr).contains(needle),
            "{args:?}: {}",
            describe(&out)
        );
    }
}

#[test]
fn plan_with_an_invalid_start_exits_2_and_says_so() {
    let scene =
        std::fs::read_to_string(manifest_dir().join("scenes/open.toml")).expect("open.toml");
    let bad = scene.replacen(
        "position = [0.0, 0.0, 1.5]",
        "position = [0.0, 0.0, 0.2]",
        1,
    );
    assert_ne!(scene, bad);
    let f = temp_scene(&bad);
    let out = run(&["plan", &f.path().to_string_lossy()]);
    assert_code(&out, 2);
    assert!(text(&out.stderr).contains("start"), "{}", describe(&out));
}

#[test]
fn plan_lists_every_parameter_of_the_table() {
    let out = run(&["plan", "--list-parameters"]);
    assert_code(&out, 0);
    let listing = text(&out.stdout);
    for p in flycrane::planner::parameters::PARAMETERS {
        assert!(listing.contains(p.name), "{} missing", p.name);
    }
}

#[test]
fn a_scene_planner_table_sets_the_defaults_and_set_overrides_them() {
    let scene =
        std::fs::read_to_string(manifest_dir().join("scenes/open.toml")).expect("open.toml");
    let f = temp_scene(&format!(
        "{scene}\n[planner]\nstep = 0.25\ngoal_bias = 0.2\nbidirectional = false\n"
    ));
    let path = f.path().to_string_lossy().into_owned();
    // One tree on the open scene may take long to connect: what is checked is which
    // parameters ran, so a run without a path (exit 1, its JSON still written) will do.
    let (out, json) = plan_json(&[&path, "--set", "goal_bias=0.1", "--max-time", "2"]);
    assert_no_panic(&out);
    assert!(
        matches!(out.status.code(), Some(0 | 1)),
        "{}",
        describe(&out)
    );
    assert_eq!(json["parameters"]["step"], 0.25);
    assert_eq!(json["parameters"]["goal_bias"], 0.1);
    assert_eq!(json["parameters"]["bidirectional"], false);
    assert_eq!(json["planner"], "trrt-1tree");
}

// ---- bench ----

/// The columns of runs.csv that do not depend on timing.
fn untimed(csv: &str) -> Vec<String> {
    // The columns a clock decides: times, and the best cost at a time.
    let header: Vec<&str> = csv.lines().next().unwrap_or_default().split(',').collect();
    let timed = |k: usize| {
        header
            .get(k)
            .is_some_and(|h| h.ends_with("time_s") || h.starts_with("best_cost_at_"))
    };
    csv.lines()
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            let kept: Vec<&str> = (0..f.len()).filter(|&k| !timed(k)).map(|k| f[k]).collect();
            kept.join(",")
        })
        .collect()
}

#[test]
fn bench_writes_table_runs_and_fig6_and_threads_do_not_change_results() {
    let mut outputs = Vec::new();
    for threads in ["1", "2"] {
        let dir = tempfile::tempdir().expect("a temporary directory");
        let d = dir.path().to_string_lossy().into_owned();
        let out = run(&[
            "bench",
            "scenes/open.toml",
            "--runs",
            "3",
            "--planners",
            "rrt,trrt",
            "--threads",
            threads,
            "--out",
            &d,
        ]);
        assert_code(&out, 0);
        let table = std::fs::read_to_string(dir.path().join("table.md")).expect("table.md");
        let table_one = table.split("\n\n").next().unwrap_or_default();
        assert_eq!(table_one.lines().count(), 4, "{table}");
        assert!(table.contains("Anytime") && table.contains("| Open | trrt | "));
        assert!(dir.path().join("convergence_open.png").is_file());
        assert!(table.contains("| Open | rrt | 3/3 |") && table.contains("| Open | trrt | 3/3 |"));
        assert!(text(&out.stdout).contains(&table));
        let runs = std::fs::read_to_string(dir.path().join("runs.csv")).expect("runs.csv");
        assert_eq!(runs.lines().count(), 7);
        assert!(runs.starts_with("scene,planner,seed,solved,time_s,"));
        let fig6 = std::fs::read_to_string(dir.path().join("fig6.csv")).expect("fig6.csv");
        assert_eq!(fig6.lines().count(), 1 + 2 * flycrane::bench::PROFILE_STEPS);
        // Every step's envelope is ordered, and tensions stay within the scene's limits.
        for line in fig6.lines().skip(1) {
            let v: Vec<f64> = line
                .split(',')
                .skip(3)
                .map(|x| x.parse().expect("a number"))
                .collect();
            assert_eq!(v.len(), 8);
            for pair in v.chunks(2) {
                assert!(pair[0] <= pair[1], "{line}");
            }
            assert!(
                v[0] > 0.5 && v[3] < 10.0,
                "outside [tension_min, tension_max]: {line}"
            );
        }
        let png = image::open(dir.path().join("fig6_open.png")).expect("fig6_open.png decodes");
        assert_eq!((png.width(), png.height()), (900, 700));
        let rgb = png.to_rgb8();
        let first = rgb.get_pixel(0, 0);
        let differing = rgb.pixels().filter(|p| *p != first).count();
        assert!(
            differing > 10_000,
            "the plot is nearly blank ({differing} pixels drawn)"
        );
        outputs.push(untimed(&runs));
    }
    assert_eq!(outputs[0], outputs[1], "results depend on the thread count");
}

#[test]
fn bench_refuses_bad_arguments_with_exit_2() {
    assert_refused(&[
        (&["bench", "--runs", "0"], "--runs"),
        (&["bench", "--planners", "rrt,prm"], "--planners"),
        (&["bench", "--threads", "0"], "--threads"),
        (&["bench", "no/such.toml"], "no/such.toml"),
        (&["bench", "--sweep", "no_such=1,2"], "no_such"),
        (&["bench", "--sweep", "goal_bias=0.1,2"], "--sweep"),
        (&["bench", "--sweep", "goal_bias"], "NAME=V1,V2"),
        (&["bench", "--shard", "0/4"], "--shard"),
        (&["bench", "--shard", "5/4"], "--shard"),
        (&["bench", "--shard", "two"], "--shard"),
        (&["bench", "--resume"], "--out"),
        (&["bench", "merge", "--out", "x"], "DIRS"),
        (
            &["bench", "merge", "no/such/dir", "--out", "x"],
            "no/such/dir",
        ),
        // A broken scene among good ones: refused before any run, naming file, line and key.
        (
            &[
                "bench",
                "scenes/open.toml",
                "tests/fixtures/bad/cable_geometry_cannot_close.toml",
            ],
            "cable_geometry_cannot_close.toml:11:16: key `flycrane.cable_length`",
        ),
    ]);
}

#[test]
fn plan_works_for_a_generic_crane_with_six_distinct_attachments() {
    for planner in ["trrt", "rrt"] {
        let scene = "tests/fixtures/open_generic.toml";
        let (out, json) = plan_json(&[scene, "--planner", planner, "--smooth", "none"]);
        assert_code(&out, 0);
        assert_path_valid(Some(scene), &json);
        // The goal costs more than the start: no path climbs less than the difference.
        let mw = json["stats"]["mechanical_work"].as_f64().expect("MW");
        let w = json["waypoints"].as_array().expect("waypoints");
        let climb =
            w[w.len() - 1]["cost"].as_f64().expect("cost") - w[0]["cost"].as_f64().expect("cost");
        assert!(
            mw >= climb * (1.0 - 1e-9),
            "MW {mw} below the climb {climb}"
        );
    }
}

#[test]
fn table_one_shows_a_dash_for_no_solved_run_and_no_swept_value_in_its_header() {
    let dir = tempfile::tempdir().expect("a folder");
    let out_dir = dir.path().join("b");
    let out = run(&[
        "bench",
        "tests/fixtures/walled_off.toml",
        "--planners",
        "trrt",
        "--runs",
        "1",
        "--max-expansions",
        "200",
        "--sweep",
        "temperature_rate=0.1,1",
        "--out",
        &out_dir.to_string_lossy(),
    ]);
    assert_code(&out, 0);
    let table = std::fs::read_to_string(out_dir.join("table.md")).expect("table.md");
    assert!(!table.contains("NaN"), "{table}");
    assert!(table.contains("| 0/1 | — |"), "{table}");
    let stdout = text(&out.stdout);
    let header = stdout
        .lines()
        .find(|l| l.starts_with("Table I"))
        .unwrap_or_default();
    assert!(header.contains("swept: temperature_rate"), "{stdout}");
    assert!(
        !header.contains("T_rate"),
        "the swept T_rate in the header: {header}"
    );
}

#[test]
fn a_flag_the_planner_does_not_read_gets_a_note_in_plan_and_bench() {
    let note = |planner: &str, sub: &[&str]| {
        let out = flycrane()
            .args(sub)
            .args([
                "--planner",
                planner,
                "--set",
                "temperature_rate=0.5",
                "--trees",
                "1",
            ])
            .args(["--max-expansions", "200", "-q"])
            .output()
            .expect("flycrane runs");
        assert_no_panic(&out);
        text(&out.stderr)
    };
    let rrt = note("rrt", &["plan"]);
    assert!(
        rrt.contains("note: --set temperature_rate=0.5: rrt does not read `temperature_rate`"),
        "{rrt}"
    );
    assert!(
        !rrt.contains("--trees 1: rrt"),
        "RRT reads the trees: {rrt}"
    );
    let rrtstar = note("rrtstar", &["plan"]);
    assert!(
        rrtstar.contains("note: --trees 1: rrtstar does not read `bidirectional`"),
        "{rrtstar}"
    );
    let trrt = note("trrt", &["plan"]);
    assert!(!trrt.contains("note:"), "T-RRT reads both: {trrt}");
    // bench: a note only where none of its planners reads the flag.
    let out = flycrane()
        .args(["bench", "--planners", "rrt,rrtstar", "--runs", "1", "--set"])
        .args(["temperature_rate=0.5", "--max-expansions", "200", "-q"])
        .output()
        .expect("flycrane runs");
    let stderr = text(&out.stderr);
    assert!(
        stderr.contains("rrt, rrtstar do not read `temperature_rate`"),
        "{}",
        describe(&out)
    );
}

#[test]
fn ctrl_c_during_an_anytime_plan_writes_the_best_path_so_far() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("best.json");
    let child = std::process::Command::new(assert_cmd::cargo::cargo_bin("flycrane"))
        .current_dir(manifest_dir())
        .args([
            "plan",
            "scenes/open.toml",
            "--planner",
            "rrtstar",
            "--max-time",
            "300",
            "-q",
            "--out",
        ])
        .arg(&out)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("flycrane starts");
    // Open's first RRT* path comes in about a hundred expansions (25 ms on a quiet machine,
    // so well within the 3 s on a loaded one); then the run only improves it.
    std::thread::sleep(std::time::Duration::from_secs(3));
    let sent = std::process::Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .expect("kill runs");
    assert!(sent.success());
    let done = child.wait_with_output().expect("flycrane ends");
    let stderr = text(&done.stderr);
    assert_eq!(done.status.code(), Some(130), "{stderr}");
    assert!(stderr.contains("interrupted after"), "{stderr}");
    assert!(stderr.contains("the best path so far is in"), "{stderr}");
    let json: Value =
        serde_json::from_str(&std::fs::read_to_string(&out).expect("the path JSON")).unwrap();
    assert_eq!(json["solved"], true, "{json}");
    assert_eq!(json["outcome"], "a stop request");
    assert!(json["waypoints"].as_array().is_some_and(|w| w.len() >= 2));
}
