//! Cost-map scenes (`kind = "costmap"`, the 2-D teaching scenes): the shipped ones load with a
//! valid start and goal, `plan` solves them and writes a valid path JSON, and each poses the
//! problem it claims (T-RRT's paths do less mechanical work than RRT's over 20 seeds); the
//! obstacles and the height field hold what they are hand-computed to hold; `check`,
//! `inspect`, `bench` and `view` treat cost maps as documented; junk values for the keys never
//! panic the loader.

use crate::common;

use common::{describe, flycrane, manifest_dir, text};
use flycrane::kinds::CostMapProblem;
use flycrane::kinds::{SceneFile, load_any_file, load_any_str};
use flycrane::planner::{Algorithm, Space, Unobserved};
use flycrane::planning::{self, Job};
use flycrane::scene::CostMapScene;
use flycrane::scene::load::DiskAssets;
use proptest::prelude::*;
use serde_json::Value;
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::Output;

fn assert_no_panic(out: &Output) {
    let all = text(&out.stdout) + &text(&out.stderr);
    assert!(!all.contains("panicked"), "{}", describe(out));
}

/// Every cost-map scene in `scenes/`, by file name relative to the crate's root.
fn shipped() -> Vec<(String, CostMapScene)> {
    let mut out = Vec::new();
    for entry in std::fs::read_dir(manifest_dir().join("scenes")).expect("scenes/ is readable") {
        let path = entry.expect("a directory entry").path();
        if path.extension().and_then(|e| e.to_str()) != Some("toml") {
            continue;
        }
        if let SceneFile::CostMap(scene) = load_any_file(&path).expect("the shipped scene loads") {
            let name = format!(
                "scenes/{}",
                path.file_name().expect("a name").to_string_lossy()
            );
            out.push((name, scene));
        }
    }
    out.sort_by(|a, b| a.0.cmp(&b.0));
    out
}

/// A cost-map scene written to a temporary folder (kept alive by the returned guard).
fn write_scene(body: &str) -> (tempfile::TempDir, PathBuf) {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let path = dir.path().join("scene.toml");
    std::fs::write(&path, body).expect("the scene is written");
    (dir, path)
}

fn load(path: &Path) -> CostMapScene {
    match load_any_file(path) {
        Ok(SceneFile::CostMap(s)) => s,
        Ok(other) => panic!("{} loaded as a {} scene", path.display(), other.keyword()),
        Err(e) => panic!("{e}"),
    }
}

#[test]
fn the_demos_are_shipped_and_every_one_has_a_valid_start_and_goal() {
    let scenes = shipped();
    let names: Vec<&str> = scenes.iter().map(|(f, _)| f.as_str()).collect();
    for demo in ["scenes/ridges.toml", "scenes/narrow_valley.toml"] {
        assert!(names.contains(&demo), "{demo} missing from {names:?}");
    }
    for (file, scene) in &scenes {
        for (which, p) in [("start", scene.start), ("goal", scene.goal)] {
            let r = scene.map.inspect(&p);
            assert!(r.valid, "{file}: {which} invalid: {:?}", r.violations);
            assert_eq!(r.cost, scene.map.cost(&p), "{file}: {which}");
        }
        assert!(!scene.description.is_empty(), "{file}");
        // δ and the resolution follow the map's size where the scene sets none.
        let s = scene.settings();
        let diagonal =
            (scene.map.max[0] - scene.map.min[0]).hypot(scene.map.max[1] - scene.map.min[1]);
        if scene.planner.get("step").is_none() {
            assert!(
                (s.params.step * 40.0 / diagonal - 1.0).abs() < 0.01,
                "{file}"
            );
        }
        assert!(s.params.edge_resolution < s.params.step, "{file}");
    }
}

#[test]
fn the_flycrane_loader_names_a_cost_map_as_such() {
    let err = flycrane::scene::load_file(&manifest_dir().join("scenes/ridges.toml"))
        .expect_err("a cost map is not a FlyCrane scene");
    assert_eq!(err.key.as_deref(), Some("kind"));
    assert!(err.message.contains("cost-map"), "{err}");
    assert!(err.location.is_some_and(|(line, _)| line > 1), "{err}");
}

/// Reads a path JSON's waypoints, checking each one's shape and cost against the map.
fn checked_waypoints(file: &str, scene: &CostMapScene, json: &Value) -> Vec<[f64; 2]> {
    let waypoints = json["waypoints"].as_array().expect("waypoints");
    waypoints
        .iter()
        .map(|w| {
            let keys: BTreeSet<&str> = w
                .as_object()
                .expect("a waypoint object")
                .keys()
                .map(String::as_str)
                .collect();
            assert_eq!(keys, BTreeSet::from(["position", "cost"]), "{file}");
            let p = w["position"].as_array().expect("a position");
            assert_eq!(p.len(), 2, "{file}");
            let p = [p[0].as_f64().expect("x"), p[1].as_f64().expect("y")];
            let cost = w["cost"].as_f64().expect("a cost: waypoints are valid");
            let expected = scene.map.cost(&p).expect("a valid waypoint");
            assert!(
                (cost - expected).abs() <= 1e-9 * expected.abs().max(1.0),
                "{file}"
            );
            p
        })
        .collect()
}

#[test]
fn plan_solves_every_shipped_cost_map_and_writes_a_valid_path_json() {
    for (file, scene) in shipped() {
        for planner in ["rrt", "trrt"] {
            let dir = tempfile::tempdir().expect("a temporary folder");
            let out_path = dir.path().join("path.json");
            let out = flycrane()
                .args(["plan", &file, "--planner", planner, "--seed", "4", "--out"])
                .arg(&out_path)
                .output()
                .expect("flycrane runs");
            assert_no_panic(&out);
            assert_eq!(
                out.status.code(),
                Some(0),
                "{file} {planner}: {}",
                describe(&out)
            );
            let json: Value = serde_json::from_str(
                &std::fs::read_to_string(&out_path).expect("the path JSON is written"),
            )
            .expect("valid JSON");
            for key in [
                "scene",
                "planner",
                "seed",
                "solved",
                "outcome",
                "stats",
                "parameters",
                "waypoints",
            ] {
                assert!(json.get(key).is_some(), "{file}: no `{key}`");
            }
            assert_eq!(json["scene"], scene.name.as_str());
            assert_eq!(json["planner"], planner);
            assert_eq!(json["seed"], 4);
            assert_eq!(json["solved"], true);
            let stats = &json["stats"];
            for key in [
                "time_s",
                "nodes",
                "expansions",
                "avg_cost",
                "max_cost",
                "mechanical_work",
                "integral_cost",
                "length",
            ] {
                assert!(stats[key].as_f64().is_some(), "{file}: stats.{key}");
            }
            assert_eq!(stats["smoothing"], "length");
            let resolution = json["parameters"]["edge_resolution"]
                .as_f64()
                .expect("edge_resolution");
            assert_eq!(resolution, scene.settings().params.edge_resolution);
            let path = checked_waypoints(&file, &scene, &json);
            assert!(path.len() >= 2, "{file}");
            assert_eq!(path[0], scene.start, "{file}");
            assert_eq!(path[path.len() - 1], scene.goal, "{file}");
            for w in path.windows(2) {
                assert!(
                    scene.map.edge_valid(&w[0], &w[1], resolution),
                    "{file}: an invalid edge {w:?}"
                );
            }
            let summary = text(&out.stdout);
            assert!(
                summary.contains(&scene.name) && summary.contains("MW"),
                "{summary}"
            );
        }
    }
}

/// Means over seeds 1..=20 of the (length-smoothed) paths' MW and maxC, and the expansions
/// refinement control refused, for `algorithm` on `scene`.
fn means(scene: &CostMapScene, algorithm: Algorithm) -> (f64, f64, u64) {
    let (mut mw, mut max_cost, mut refused) = (0.0, 0.0, 0);
    let problem = CostMapProblem::new(scene.clone());
    for seed in 1..=20 {
        let job = Job::for_problem(&problem, algorithm, seed);
        let run = planning::run(&problem, &job, &mut Unobserved).expect("the planner starts");
        let m = run
            .metrics
            .unwrap_or_else(|| panic!("{}: {algorithm:?} seed {seed} found no path", scene.name));
        mw += m.mechanical_work / 20.0;
        max_cost += m.max_cost / 20.0;
        refused += run.counters.get("refinement_rejected").unwrap_or(0);
    }
    (mw, max_cost, refused)
}

#[test]
fn on_every_demo_trrt_does_less_mechanical_work_than_rrt() {
    for (file, scene) in shipped() {
        let (rrt_mw, rrt_max, _) = means(&scene, Algorithm::Rrt);
        let (trrt_mw, trrt_max, _) = means(&scene, Algorithm::Trrt);
        assert!(
            trrt_mw < rrt_mw,
            "{file}: mean MW over 20 seeds: T-RRT {trrt_mw}, RRT {rrt_mw}"
        );
        // The ridge RRT crosses, the plateau it climbs: T-RRT's highest point is lower.
        assert!(
            trrt_max < rrt_max,
            "{file}: mean maxC: T-RRT {trrt_max}, RRT {rrt_max}"
        );
    }
}

#[test]
fn in_the_narrow_valley_trrt_stays_below_the_plateau_and_refinement_control_acts() {
    let scene = load(&manifest_dir().join("scenes/narrow_valley.toml"));
    let (_, trrt_max, refused) = means(&scene, Algorithm::Trrt);
    assert!(
        trrt_max < scene.map.base,
        "T-RRT's paths climb to {trrt_max}, the plateau is at {}",
        scene.map.base
    );
    assert!(refused > 0, "refinement control never refused an expansion");
}

/// A map with a concave (L-shaped) polygon listed clockwise, the same one counter-clockwise
/// shifted right, and a disc; no hills.
const SHAPES: &str = r#"kind = "costmap"
description = "shapes"
[bounds]
x = [0.0, 20.0]
y = [0.0, 10.0]
[cost]
base = 2.0
[[obstacles]]
shape = "polygon"
points = [[1, 1], [1, 4], [2, 4], [2, 2], [4, 2], [4, 1]]
[[obstacles]]
shape = "polygon"
points = [[11.0, 1.0], [14.0, 1.0], [14.0, 2.0], [12.0, 2.0], [12.0, 4.0], [11.0, 4.0]]
[[obstacles]]
shape = "disc"
centre = [7.0, 7.0]
radius = 1.0
[start]
position = [0.5, 9.5]
[goal]
position = [19.5, 9.5]
"#;

#[test]
fn polygons_of_either_winding_and_discs_block_what_they_cover() {
    let (_dir, path) = write_scene(SHAPES);
    let scene = load(&path);
    assert_eq!(
        scene.name, "scene",
        "the file's stem names an unnamed scene"
    );
    let m = &scene.map;
    assert_eq!((m.polygons.len(), m.discs.len()), (2, 1));
    for dx in [0.0, 10.0] {
        let at = |x: f64, y: f64| [x + dx, y];
        // Both arms of the L, its notch, and points beyond each side.
        for p in [at(1.5, 3.0), at(3.0, 1.5), at(1.5, 1.5), at(3.9, 1.1)] {
            assert_eq!(m.cost(&p), None, "{p:?} is inside the L");
        }
        for p in [
            at(3.0, 3.0),
            at(2.5, 2.5),
            at(0.5, 2.0),
            at(4.5, 1.5),
            at(1.5, 4.5),
        ] {
            assert_eq!(m.cost(&p), Some(2.0), "{p:?} is outside the L");
        }
    }
    assert_eq!(m.cost(&[7.9, 7.0]), None);
    assert_eq!(m.cost(&[7.7, 7.7]), None, "0.99 from the centre");
    assert_eq!(m.cost(&[7.72, 7.72]), Some(2.0), "1.018 from the centre");
    assert_eq!(m.cost(&[20.1, 5.0]), None, "out of bounds");
    let r = m.inspect(&[1.5, 3.0]);
    assert!(
        !r.valid && r.cost.is_none() && r.violations.len() == 1,
        "{r:?}"
    );
    assert!(r.violations[0].contains("polygon"), "{r:?}");
    let r = m.inspect(&[21.0, 7.5]);
    assert!(r.violations.iter().any(|v| v.contains("x 21")), "{r:?}");
}

/// A 3 × 2 greyscale picture: top row 0, 255, 51; bottom row 102, 204, 255.
fn write_picture(dir: &Path, name: &str) {
    let picture =
        image::GrayImage::from_raw(3, 2, vec![0, 255, 51, 102, 204, 255]).expect("six pixels");
    picture
        .save(dir.join(name))
        .expect("the picture is written");
}

#[test]
fn the_height_field_is_stretched_over_the_bounds_and_sampled_bilinearly() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    std::fs::create_dir(dir.path().join("scenes")).expect("a scenes folder");
    std::fs::create_dir(dir.path().join("assets")).expect("an assets folder");
    write_picture(&dir.path().join("assets"), "field.png");
    let path = dir.path().join("scenes/field.toml");
    std::fs::write(
        &path,
        r#"kind = "costmap"
name = "Field"
[bounds]
x = [0.0, 4.0]
y = [0.0, 2.0]
[cost]
base = 1.0
[cost.heightfield]
image = "../assets/field.png"
scale = 5.0
[start]
position = [0.0, 2.0]
[goal]
position = [4.0, 0.0]
"#,
    )
    .expect("the scene is written");
    let scene = load(&path);
    let f = scene.map.heightfield.as_ref().expect("a height field");
    assert_eq!((f.width, f.height, f.scale), (3, 2, 5.0));
    // Columns at x = 0, 2, 4; the top row at y = 2, the bottom row at y = 0; grey / 255 · 5.
    let cases = [
        ([0.0, 2.0], 1.0),                                        // black
        ([2.0, 2.0], 6.0),                                        // white
        ([4.0, 2.0], 1.0 + 5.0 * 0.2),                            // 51
        ([0.0, 0.0], 1.0 + 5.0 * 0.4),                            // 102
        ([4.0, 0.0], 6.0),                                        // white
        ([1.0, 2.0], 1.0 + 5.0 * 0.5),                            // between black and white
        ([1.0, 1.0], 1.0 + 5.0 * 0.25 * (0.0 + 1.0 + 0.4 + 0.8)), // the middle of four
        ([3.0, 0.5], 1.0 + 5.0 * (0.25 * 0.6 + 0.75 * 0.9)),      // a quarter up, halfway across
    ];
    for (p, expected) in cases {
        let got = scene.map.cost(&p).expect("inside the bounds");
        assert!((got - expected).abs() < 1e-9, "{p:?}: {got} ≠ {expected}");
        assert_eq!(scene.map.height(&p), got);
    }
    // Beyond the bounds the field holds its edge's value, but the point is invalid.
    assert!((scene.map.height(&[-1.0, 3.0]) - 1.0).abs() < 1e-9);
    assert_eq!(scene.map.cost(&[-1.0, 3.0]), None);
}

#[test]
fn check_and_plan_refuse_a_start_inside_an_obstacle() {
    let body = SHAPES.replace("position = [0.5, 9.5]", "position = [7.2, 7.0]");
    let (_dir, path) = write_scene(&body);
    let out = flycrane().arg("check").arg(&path).output().expect("runs");
    assert_no_panic(&out);
    assert_eq!(out.status.code(), Some(2), "{}", describe(&out));
    let stdout = text(&out.stdout);
    assert!(stdout.contains("start: INVALID"), "{stdout}");
    assert!(stdout.contains("inside the disc obstacle"), "{stdout}");
    assert!(stdout.contains("goal: valid"), "{stdout}");
    let out = flycrane().arg("plan").arg(&path).output().expect("runs");
    assert_no_panic(&out);
    assert_eq!(out.status.code(), Some(2), "{}", describe(&out));
    assert!(
        text(&out.stderr).contains("start configuration is invalid"),
        "{}",
        describe(&out)
    );
}

#[test]
fn check_passes_the_shipped_demos() {
    for (file, scene) in shipped() {
        let out = flycrane().args(["check", &file]).output().expect("runs");
        assert_eq!(out.status.code(), Some(0), "{}", describe(&out));
        let stdout = text(&out.stdout);
        assert!(
            stdout.contains(&scene.name) && stdout.contains("cost map"),
            "{stdout}"
        );
        assert!(
            stdout.contains("start: valid") && stdout.contains("goal: valid"),
            "{stdout}"
        );
    }
}

#[test]
fn inspect_prints_cost_validity_and_violations_of_a_point() {
    let scene = load(&manifest_dir().join("scenes/ridges.toml"));
    let mid = [
        0.5 * (scene.map.min[0] + scene.map.max[0]),
        0.5 * (scene.map.min[1] + scene.map.max[1]),
    ];
    let beyond = [scene.map.max[0] + 1.0, mid[1]];
    for p in [scene.start, mid, beyond] {
        let config = format!("{},{}", p[0], p[1]);
        let out = flycrane()
            .args([
                "inspect",
                "scenes/ridges.toml",
                "--compact",
                "--config",
                &config,
            ])
            .output()
            .expect("runs");
        assert_eq!(out.status.code(), Some(0), "{}", describe(&out));
        let json: Value = serde_json::from_str(&text(&out.stdout)).expect("JSON");
        let keys: BTreeSet<&str> = json
            .as_object()
            .expect("an object")
            .keys()
            .map(String::as_str)
            .collect();
        assert_eq!(keys, BTreeSet::from(["cost", "valid", "violations"]));
        let expected = scene.map.cost(&p);
        assert_eq!(json["valid"], expected.is_some(), "{p:?}");
        assert_eq!(json["cost"].as_f64(), expected, "{p:?}");
        assert_eq!(
            json["violations"].as_array().expect("a list").is_empty(),
            expected.is_some()
        );
    }
    // Without --config, the start.
    let out = flycrane()
        .args(["inspect", "scenes/ridges.toml", "--compact"])
        .output()
        .expect("runs");
    let json: Value = serde_json::from_str(&text(&out.stdout)).expect("JSON");
    assert_eq!(json["cost"].as_f64(), scene.map.cost(&scene.start));
    // A FlyCrane configuration is a clear argument error.
    let out = flycrane()
        .args([
            "inspect",
            "scenes/ridges.toml",
            "--config",
            "0,0,1,0,0,0,60,60,60",
        ])
        .output()
        .expect("runs");
    assert_no_panic(&out);
    assert_eq!(out.status.code(), Some(2));
    assert!(text(&out.stderr).contains("x,y"), "{}", describe(&out));
}

#[test]
fn bench_mixes_cost_maps_and_flycrane_scenes_with_fig6_for_flycrane_only() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let out = flycrane()
        .args([
            "bench",
            "scenes/ridges.toml",
            "scenes/open.toml",
            "--runs",
            "2",
            "--threads",
            "1",
            "--quiet",
            "--out",
        ])
        .arg(dir.path())
        .output()
        .expect("runs");
    assert_no_panic(&out);
    assert_eq!(out.status.code(), Some(0), "{}", describe(&out));
    let open =
        flycrane::scene::load_file(&manifest_dir().join("scenes/open.toml")).expect("open loads");
    let ridges = load(&manifest_dir().join("scenes/ridges.toml"));
    let table = text(&out.stdout);
    for name in [&ridges.name, &open.name] {
        for planner in ["rrt", "trrt"] {
            let row = format!("| {name} | {planner} | 2/2 |");
            assert!(table.contains(&row), "no `{row}` in\n{table}");
        }
    }
    let runs = std::fs::read_to_string(dir.path().join("runs.csv")).expect("runs.csv");
    assert_eq!(runs.lines().count(), 1 + 2 * 2 * 2, "{runs}");
    let fig6 = std::fs::read_to_string(dir.path().join("fig6.csv")).expect("fig6.csv");
    assert!(fig6.contains(&open.name) && !fig6.contains(&ridges.name));
    let pictures: Vec<String> = std::fs::read_dir(dir.path())
        .expect("the folder lists")
        .map(|e| {
            e.expect("an entry")
                .file_name()
                .to_string_lossy()
                .into_owned()
        })
        .filter(|n| n.ends_with(".png"))
        .collect();
    let fig6 = pictures.iter().filter(|n| n.starts_with("fig6_")).count();
    assert_eq!(fig6, 1, "one Fig. 6 picture, for open: {pictures:?}");
    let convergence = pictures.iter().filter(|n| n.starts_with("convergence_"));
    assert_eq!(
        convergence.count(),
        2,
        "a convergence figure per scene: {pictures:?}"
    );
}

#[test]
fn cost_maps_render_headless_alone_and_rrt_beside_t_rrt() {
    if crate::common::gpu_or_skip().is_none() {
        return;
    }
    let dir = tempfile::tempdir().expect("a temporary folder");
    for scene in ["scenes/ridges.toml", "scenes/narrow_valley.toml"] {
        for compare in [false, true] {
            let png = dir.path().join("out.png");
            let mut cmd = flycrane();
            cmd.args([
                "view", scene, "--width", "240", "--height", "160", "--render",
            ])
            .arg(&png);
            if compare {
                cmd.arg("--compare");
            }
            let out = cmd.output().expect("runs");
            assert_no_panic(&out);
            assert_eq!(out.status.code(), Some(0), "{}", describe(&out));
            let image = image::open(&png).expect("a PNG").to_rgba8();
            let width = if compare { 480 } else { 240 };
            assert_eq!((image.width(), image.height()), (width, 160), "{scene}");
            // A landscape, not a blank: many distinct colours in each half.
            for half in 0..(width / 240) {
                let mut colours = std::collections::HashSet::new();
                for y in 0..160 {
                    for x in half * 240..(half + 1) * 240 {
                        colours.insert(image.get_pixel(x, y).0);
                    }
                }
                assert!(
                    colours.len() > 200,
                    "{scene} half {half}: {}",
                    colours.len()
                );
            }
            let stderr = text(&out.stderr);
            if compare {
                assert!(
                    stderr.contains("rrt:") && stderr.contains("trrt:"),
                    "{stderr}"
                );
            }
        }
    }
}

/// A TOML value that is rarely what a key wants.
fn junk() -> impl Strategy<Value = String> {
    let number = prop_oneof![
        any::<f64>().prop_map(|v| {
            if v.is_nan() {
                "nan".to_string()
            } else if v.is_infinite() {
                (if v > 0.0 { "inf" } else { "-inf" }).to_string()
            } else {
                format!("{v:?}")
            }
        }),
        (-3i64..12).prop_map(|v| v.to_string()),
        (-3.0f64..12.0).prop_map(|v| format!("{v:?}")),
        Just("0.0".to_string()),
        Just("1e-300".to_string()),
        Just("1e300".to_string()),
    ];
    let number = number.boxed();
    prop_oneof![
        3 => number.clone(),
        1 => "[a-z]{0,6}".prop_map(|s| format!("\"{s}\"")),
        1 => Just("true".to_string()),
        1 => Just("{}".to_string()),
        1 => Just("{ a = 1 }".to_string()),
        3 => prop::collection::vec(number.clone(), 0..5).prop_map(|v| format!("[{}]", v.join(", "))),
        2 => prop::collection::vec(prop::collection::vec(number, 0..4), 0..6).prop_map(|v| {
            let inner: Vec<String> = v.iter().map(|p| format!("[{}]", p.join(", "))).collect();
            format!("[{}]", inner.join(", "))
        }),
    ]
}

/// The cost-map keys the fuzzer replaces, with good values.
const KEYS: &[(&str, &str)] = &[
    ("bounds.x", "[0.0, 10.0]"),
    ("bounds.y", "[0.0, 10.0]"),
    ("cost.base", "1.0"),
    ("cost.floor", "0.05"),
    ("hill.centre", "[5.0, 5.0]"),
    ("hill.height", "-0.5"),
    ("hill.sigma", "1.0"),
    ("heightfield.image", "\"field.png\""),
    ("heightfield.scale", "2.0"),
    ("disc.shape", "\"disc\""),
    ("disc.centre", "[5.0, 8.0]"),
    ("disc.radius", "0.5"),
    ("polygon.shape", "\"polygon\""),
    ("polygon.points", "[[2.0, 2.0], [3.0, 2.0], [3.0, 3.0]]"),
    ("start.position", "[1.0, 1.0]"),
    ("goal.position", "[9.0, 9.0]"),
    ("planner.step", "0.3"),
    ("planner.edge_resolution", "0.05"),
];

fn fuzzed_scene(values: &[Option<String>], heightfield: bool) -> String {
    let v = |k: usize| values[k].clone().unwrap_or_else(|| KEYS[k].1.to_string());
    let field = if heightfield {
        format!("[cost.heightfield]\nimage = {}\nscale = {}\n", v(7), v(8))
    } else {
        String::new()
    };
    format!(
        "kind = \"costmap\"\n[bounds]\nx = {}\ny = {}\n[cost]\nbase = {}\nfloor = {}\n{field}\
         [[cost.hills]]\ncentre = {}\nheight = {}\nsigma = {}\n\
         [[obstacles]]\nshape = {}\ncentre = {}\nradius = {}\n\
         [[obstacles]]\nshape = {}\npoints = {}\n\
         [start]\nposition = {}\n[goal]\nposition = {}\n[planner]\nstep = {}\nedge_resolution = {}\n",
        v(0),
        v(1),
        v(2),
        v(3),
        v(4),
        v(5),
        v(6),
        v(9),
        v(10),
        v(11),
        v(12),
        v(13),
        v(14),
        v(15),
        v(16),
        v(17),
    )
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    #[test]
    fn junk_values_for_cost_map_keys_never_panic_the_loader(
        values in prop::collection::vec(prop::option::weighted(0.1, junk()), KEYS.len()),
        heightfield in any::<bool>(),
    ) {
        let dir = tempfile::tempdir().expect("a temporary folder");
        write_picture(dir.path(), "field.png");
        let text = fuzzed_scene(&values, heightfield);
        let assets = DiskAssets { dir: dir.path().to_path_buf() };
        match load_any_str(&text, "fuzz.toml", Some("fuzz"), &assets) {
            Ok(SceneFile::CostMap(scene)) => {
                let m = &scene.map;
                prop_assert!(m.floor > 0.0);
                prop_assert!(m.in_bounds(&scene.start) && m.in_bounds(&scene.goal));
                let s = scene.settings();
                prop_assert!(s.params.step > 0.0 && s.params.edge_resolution > 0.0);
                for p in [scene.start, scene.goal, m.min, m.max] {
                    if let Some(c) = m.cost(&p) {
                        prop_assert!(c >= m.floor, "{c}");
                    }
                    let _ = m.inspect(&p);
                }
            }
            Ok(other) => prop_assert!(false, "a cost map loaded as a {} scene", other.keyword()),
            Err(e) => {
                prop_assert_eq!(&e.file, "fuzz.toml");
                if let Some((line, col)) = e.location {
                    prop_assert!(line >= 1 && col >= 1 && line <= text.lines().count() + 1, "{}", e);
                }
            }
        }
    }
}
