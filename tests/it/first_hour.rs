//! What a new user trips over in the first hour, each kept fixed: the default cost, figures
//! with names, where output went and no debris, typos in subcommands, values in radians in
//! keys in degrees, one numbering of obstacles, `view`'s tuning flags, a quiet render.

use crate::common::{flycrane, manifest_dir, run, text};
use std::path::Path;

fn open_scene() -> String {
    std::fs::read_to_string(manifest_dir().join("scenes/open.toml")).expect("open.toml")
}

/// `scene` written as `name` in `dir`.
fn write_scene(dir: &Path, name: &str, scene: &str) -> String {
    let path = dir.join(name);
    std::fs::write(&path, scene).expect("write the scene");
    path.to_string_lossy().into_owned()
}

/// Open, with a box on the start's platform: it loads, but its start collides.
fn colliding_start() -> String {
    format!(
        "{}\n[[obstacles]]\nshape = \"box\"\nhalf_extents = [0.3, 0.3, 0.3]\ntranslation = [0.0, 0.0, 1.5]\n",
        open_scene()
    )
}

#[test]
fn a_scene_without_a_cost_table_gets_the_normalized_cost_and_says_so() {
    let dir = tempfile::tempdir().expect("a folder");
    let scene = open_scene();
    let start = scene.find("[cost]").expect("open.toml has [cost]");
    let end = start + scene[start..].find("\n[").expect("a table after [cost]") + 1;
    let without = format!("{}{}", &scene[..start], &scene[end..]);
    let path = write_scene(dir.path(), "nocost.toml", &without);
    let check = run(&["check", &path]);
    assert!(
        text(&check.stdout).contains("cost: normalized"),
        "{}",
        text(&check.stdout)
    );
    let plan = run(&["plan", &path]);
    assert!(
        text(&plan.stdout).contains("normalized cost"),
        "{}",
        text(&plan.stdout)
    );
    let paper = without.replacen("[bounds]", "[cost]\nkind = \"paper\"\n\n[bounds]", 1);
    let path = write_scene(dir.path(), "paper.toml", &paper);
    assert!(text(&run(&["check", &path]).stdout).contains("cost: paper"));
}

#[test]
fn plan_names_its_figures_and_check_gives_the_costs_factors() {
    let plan = text(&run(&["plan", "scenes/open.toml"]).stdout);
    for name in [
        "planning time",
        "nodes",
        "expansion attempts",
        "mechanical work",
        "integral",
    ] {
        assert!(plan.contains(name), "no legend for {name}: {plan}");
    }
    let check = text(&run(&["check", "scenes/open.toml"]).stdout);
    assert!(check.contains("tightest cable: cable"), "{check}");
    assert!(check.contains("tightest robot: robot"), "{check}");
}

#[test]
fn plan_says_where_its_json_went_and_a_failed_run_leaves_no_debris() {
    let dir = tempfile::tempdir().expect("a folder");
    let good = dir.path().join("good.json");
    let out = run(&["plan", "scenes/open.toml", "--out", &good.to_string_lossy()]);
    assert!(out.status.success());
    assert!(text(&out.stderr).contains(&format!("wrote {}", good.display())));
    let kept = std::fs::read(&good).expect("the path JSON");
    let bad = write_scene(dir.path(), "bad.toml", &colliding_start());
    for args in [vec!["plan", &bad, "--out"], vec!["view", &bad, "--render"]] {
        let fresh = dir.path().join("fresh.out");
        for target in [&good, &fresh] {
            let mut a = args.clone();
            let t = target.to_string_lossy().into_owned();
            a.push(&t);
            let out = run(&a);
            assert_eq!(out.status.code(), Some(2), "{a:?}");
            let err = text(&out.stderr);
            assert!(
                err.contains("start configuration is invalid")
                    && err.contains("obstacle 1")
                    && err.contains(&format!("`flycrane check {bad}` says more")),
                "{a:?} does not say why: {err}"
            );
        }
        assert!(!fresh.exists(), "{args:?} left a file behind");
        assert_eq!(std::fs::read(&good).expect("still there"), kept, "{args:?}");
    }
    let leftovers: Vec<_> = std::fs::read_dir(dir.path())
        .expect("the folder")
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with(".flycrane-"))
        .collect();
    assert!(leftovers.is_empty(), "temporary files left: {leftovers:?}");
}

#[test]
fn a_mistyped_subcommand_is_named_with_the_nearest_one() {
    let out = run(&["plna"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(text(&out.stderr).contains("unknown subcommand plna; did you mean plan?"));
    let out = run(&["render", "x.toml"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        text(&out.stderr).contains("--render"),
        "{}",
        text(&out.stderr)
    );
}

#[test]
fn values_that_look_like_radians_in_degree_keys_are_warned_about() {
    let dir = tempfile::tempdir().expect("a folder");
    let scene = open_scene().replacen(
        "tilt_torsion_deg = [45.0, 8.0, 30.0]",
        "tilt_torsion_deg = [45.0, 8.0, 0.785]",
        1,
    );
    let path = write_scene(dir.path(), "rad.toml", &scene);
    let out = run(&["check", &path]);
    assert!(out.status.success(), "a warning, not an error");
    let err = text(&out.stderr);
    assert!(
        err.contains("warning:") && err.contains("goal.tilt_torsion_deg[3]"),
        "{err}"
    );
    assert!(
        err.contains("looks like radians; this key is in degrees"),
        "{err}"
    );
    let narrow = open_scene().replacen("tilt_max_deg = 30.0", "tilt_max_deg = 0.52", 1);
    let path = write_scene(dir.path(), "narrow.toml", &narrow);
    let err = text(&run(&["check", &path]).stderr);
    assert!(
        err.contains("bounds.tilt_max_deg") && err.contains("looks like radians"),
        "{err}"
    );
    // A bound in radians is radian-like and narrow: one note says both.
    let radians = open_scene().replacen("tilt_max_deg = 30.0", "tilt_max_deg = 0.5236", 1);
    let path = write_scene(dir.path(), "radians.toml", &radians);
    let err = text(&run(&["check", &path]).stderr);
    assert_eq!(err.matches("bounds.tilt_max_deg").count(), 1, "{err}");
    assert!(err.contains("allows less than 2° of tilt"), "{err}");
    let clean = text(&run(&["check", "scenes/open.toml"]).stderr);
    assert!(!clean.contains("warning"), "{clean}");
}

#[test]
fn obstacles_are_counted_from_one_in_key_errors_as_in_collisions() {
    let dir = tempfile::tempdir().expect("a folder");
    let first_bad = format!(
        "{}\n[[obstacles]]\nshape = \"sphere\"\nradius = -1.0\ntranslation = [5.0, 5.0, 1.0]\n",
        open_scene()
    );
    let path = write_scene(dir.path(), "negative.toml", &first_bad);
    let err = text(&run(&["check", &path]).stderr);
    assert!(err.contains("obstacles[1].radius"), "{err}");
    let path = write_scene(dir.path(), "collides.toml", &colliding_start());
    let out = text(&run(&["check", &path]).stdout);
    assert!(out.contains("obstacle 1"), "{out}");
}

#[test]
fn view_takes_plans_tuning_flags() {
    if crate::common::gpu_or_skip().is_none() {
        return;
    }
    let dir = tempfile::tempdir().expect("a folder");
    let png = dir.path().join("tuned.png");
    let out = run(&[
        "view",
        "scenes/open.toml",
        "--render",
        &png.to_string_lossy(),
        "--width",
        "96",
        "--height",
        "64",
        "--paper",
        "--set",
        "step=0.2",
        "--goal-bias",
        "0.1",
        "--max-expansions",
        "300",
    ]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert!(png.exists());
    let out = run(&[
        "view",
        "scenes/open.toml",
        "--render",
        "x.png",
        "--set",
        "nope=1",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(text(&out.stderr).contains("unknown planner parameter"));
}

#[test]
fn a_clean_render_prints_no_error_even_without_a_runtime_folder() {
    if crate::common::gpu_or_skip().is_none() {
        return;
    }
    let dir = tempfile::tempdir().expect("a folder");
    let png = dir.path().join("quiet.png");
    let out = flycrane()
        .env_remove("XDG_RUNTIME_DIR")
        .args(["view", "scenes/open.toml", "--render"])
        .arg(&png)
        .args(["--width", "64", "--height", "64"])
        .output()
        .expect("flycrane runs");
    assert!(out.status.success(), "{}", text(&out.stderr));
    let err = text(&out.stderr).to_lowercase();
    assert!(!err.contains("error"), "a successful render printed: {err}");
}
