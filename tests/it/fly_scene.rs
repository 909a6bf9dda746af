//! A path belongs to its scene (issue 42): the path JSON records the scene's name, file and
//! fingerprint; `fly` and the viewer's `--path` refuse a path planned on another scene (exit 2,
//! naming both) unless `--force`; `fly PATH.json` alone takes the scene the path names; a path
//! JSON from before the keys is taken with a note. (Beside `flight.rs`, which is near its
//! length.)

use crate::common::{describe, manifest_dir, run, text};
use flycrane::app::ViewerState;
use flycrane::kinds::FlyCraneProblem;
use flycrane::planner::Algorithm;
use flycrane::planning::{PathFileError, SceneCheck};
use flycrane::problem::Problem;
use std::path::Path;

/// `plan SCENE --seed 1 --out DIR/NAME` (the built-in scene without one): the path JSON's
/// file and text.
fn plan(scene: Option<&str>, dir: &Path, name: &str) -> (String, String) {
    let out = dir.join(name).display().to_string();
    let mut args = vec!["plan"];
    args.extend(scene);
    args.extend(["--seed", "1", "--quiet", "--out", &out]);
    let r = run(&args);
    assert_eq!(r.status.code(), Some(0), "{}", describe(&r));
    let json = std::fs::read_to_string(&out).expect("the path JSON");
    (out, json)
}

fn fingerprint(dir: &Path, name: &str, toml: &str) -> String {
    let file = dir.join(name);
    std::fs::write(&file, toml).expect("a scene file");
    let scene = flycrane::scene::load_file(&file).expect("the scene loads");
    FlyCraneProblem::new(scene).fingerprint().to_string()
}

#[test]
fn the_path_json_records_its_scene() {
    let tmp = tempfile::tempdir().expect("a temporary folder");
    let (_, json) = plan(Some("scenes/slot.toml"), tmp.path(), "slot.json");
    let v: serde_json::Value = serde_json::from_str(&json).expect("JSON");
    let scene = flycrane::scene::load_file(&manifest_dir().join("scenes/slot.toml"))
        .expect("a shipped scene");
    assert_eq!(v["scene"], "Slot");
    assert_eq!(v["scene_file"], "scenes/slot.toml");
    assert_eq!(
        v["scene_hash"].as_str(),
        Some(FlyCraneProblem::new(scene).fingerprint())
    );
    let (_, json) = plan(None, tmp.path(), "builtin.json");
    let v: serde_json::Value = serde_json::from_str(&json).expect("JSON");
    assert_eq!(v["scene_file"], serde_json::Value::Null, "built in: null");
    assert!(
        v["scene_hash"]
            .as_str()
            .is_some_and(|h| h.starts_with("fnv1a64:"))
    );
}

#[test]
fn fly_refuses_a_path_from_another_scene_unless_forced() {
    let tmp = tempfile::tempdir().expect("a temporary folder");
    let (path, _) = plan(Some("scenes/slot.toml"), tmp.path(), "slot.json");
    let r = run(&["fly", "scenes/rescue.toml", &path]);
    assert_eq!(r.status.code(), Some(2), "{}", describe(&r));
    let err = text(&r.stderr);
    for named in [
        "\"Slot\" (scenes/slot.toml)",
        "\"Rescue\" (scenes/rescue.toml)",
        "--force",
    ] {
        assert!(err.contains(named), "{named} in {err}");
    }
    assert!(
        !err.contains("edge-resolution"),
        "refused before the schedule: {err}"
    );
    let r = run(&["fly", "scenes/rescue.toml", &path, "--force"]);
    assert_eq!(r.status.code(), Some(0), "{}", describe(&r));
    assert!(
        text(&r.stderr).contains("used anyway (--force)"),
        "{}",
        describe(&r)
    );
    assert!(
        text(&r.stdout).starts_with("flight of "),
        "{}",
        describe(&r)
    );
    // Its own scene, named or not: no word on the scene.
    for args in [vec!["fly", "scenes/slot.toml", &path], vec!["fly", &path]] {
        let r = run(&args);
        assert_eq!(r.status.code(), Some(0), "{args:?}: {}", describe(&r));
        let err = text(&r.stderr);
        assert!(
            !err.contains("scene_hash") && !err.contains("--force"),
            "{err}"
        );
        assert!(
            text(&r.stdout).starts_with("flight of "),
            "{}",
            describe(&r)
        );
    }
}

#[test]
fn fly_path_alone_takes_the_scene_it_names() {
    let tmp = tempfile::tempdir().expect("a temporary folder");
    let (builtin, _) = plan(None, tmp.path(), "builtin.json");
    let r = run(&["fly", &builtin]);
    assert_eq!(
        r.status.code(),
        Some(0),
        "the built-in Rescue: {}",
        describe(&r)
    );
    // A scene file that is gone: exit 2, naming it.
    let scene = tmp.path().join("moved.toml");
    let slot = std::fs::read_to_string(manifest_dir().join("scenes/slot.toml")).expect("slot");
    std::fs::write(&scene, slot).expect("a copy");
    let scene = scene.display().to_string();
    let (path, _) = plan(Some(&scene), tmp.path(), "moved.json");
    std::fs::remove_file(&scene).expect("removed");
    let r = run(&["fly", &path]);
    assert_eq!(r.status.code(), Some(2), "{}", describe(&r));
    assert!(text(&r.stderr).contains(&scene), "{}", describe(&r));
    // Named on the command line, the scene is found all the same.
    let r = run(&["fly", "scenes/slot.toml", &path]);
    assert_eq!(r.status.code(), Some(0), "{}", describe(&r));
}

#[test]
fn a_path_json_from_before_the_keys_is_flown_with_a_note() {
    let path = "tests/fixtures/paths/rescue_trrt_1.json";
    let old = std::fs::read_to_string(manifest_dir().join(path)).expect("the fixture");
    assert!(
        !old.contains("scene_hash"),
        "the pinned paths predate the keys"
    );
    let r = run(&["fly", "scenes/rescue.toml", path]);
    assert_eq!(r.status.code(), Some(0), "{}", describe(&r));
    let notes: Vec<String> = text(&r.stderr)
        .lines()
        .filter(|l| l.contains("cannot be checked"))
        .map(str::to_string)
        .collect();
    assert_eq!(notes.len(), 1, "{}", describe(&r));
    assert!(
        notes[0].starts_with("note: ") && notes[0].contains(path),
        "{notes:?}"
    );
}

#[test]
fn the_hash_ignores_comments_and_layout_but_not_an_obstacle_moved() {
    let tmp = tempfile::tempdir().expect("a temporary folder");
    let slot = std::fs::read_to_string(manifest_dir().join("scenes/slot.toml")).expect("slot");
    let base = fingerprint(tmp.path(), "a.toml", &slot);
    let relaid: String = slot
        .lines()
        .map(|l| match l.split_once('#') {
            Some((code, _)) => format!("  {}   # another comment\n\n", code.trim_end()),
            None => format!("{}\n", l.replace(" = ", "=")),
        })
        .collect();
    let relaid = format!("# a new first line\n{relaid}");
    assert_ne!(relaid, slot);
    assert_eq!(fingerprint(tmp.path(), "b.toml", &relaid), base);
    let renamed = slot.replacen("name = \"Slot\"", "name = \"Elsewhere\"", 1);
    assert_ne!(renamed, slot);
    assert_eq!(
        fingerprint(tmp.path(), "c.toml", &renamed),
        base,
        "the name is no model"
    );
    let moved = slot.replacen(
        "translation = [3.6, 0.0, 4.0]",
        "translation = [3.61, 0.0, 4.0]",
        1,
    );
    assert_ne!(moved, slot);
    assert_ne!(fingerprint(tmp.path(), "d.toml", &moved), base);
}

#[test]
fn the_viewer_checks_a_path_against_its_scene() {
    let tmp = tempfile::tempdir().expect("a temporary folder");
    let (_, slot) = plan(Some("scenes/slot.toml"), tmp.path(), "slot.json");
    let (_, own) = plan(None, tmp.path(), "builtin.json");
    let scene = flycrane::scene::builtin::rescue().expect("the built-in scene");
    let state = ViewerState::new(scene, Algorithm::Trrt, 1).expect("a viewer");
    assert_eq!(
        state.check_path_scene(&own, false).ok(),
        Some(SceneCheck::Same)
    );
    let Err(PathFileError::OtherScene(other)) = state.check_path_scene(&slot, false) else {
        panic!("a path from the slot is refused on Rescue");
    };
    let why = other.to_string();
    assert!(
        why.contains("\"Slot\" (scenes/slot.toml)") && why.contains("\"Rescue\" (built in)"),
        "{why}"
    );
    assert!(matches!(
        state.check_path_scene(&slot, true),
        Ok(SceneCheck::Forced(_))
    ));
    let old =
        std::fs::read_to_string(manifest_dir().join("tests/fixtures/paths/builtin_rrt_1.json"))
            .expect("the fixture");
    assert_eq!(
        state.check_path_scene(&old, false).ok(),
        Some(SceneCheck::Unrecorded)
    );
}

#[test]
fn view_path_render_draws_the_file_s_path_on_the_scene_it_names() {
    if crate::common::gpu_or_skip().is_none() {
        return;
    }
    let dir = tempfile::tempdir().expect("a temporary folder");
    let (slot, json) = plan(Some("scenes/slot.toml"), dir.path(), "slot.json");
    let (other, _) = plan(None, dir.path(), "rescue.json");
    let waypoints = serde_json::from_str::<serde_json::Value>(&json).expect("JSON")["waypoints"]
        .as_array()
        .map_or(0, Vec::len);
    let picture = |scene: Option<&str>, path: &str, name: &str| {
        let png = dir.path().join(name).display().to_string();
        let mut args = vec!["view"];
        args.extend(scene);
        args.extend(["--path", path, "--width", "480", "--height", "270"]);
        args.extend(["--render", &png]);
        (run(&args), png)
    };
    // Without SCENE, the path's own scene; the file's waypoints as they are.
    let (r, a) = picture(None, &slot, "a.png");
    assert!(r.status.success(), "{}", describe(&r));
    let said = text(&r.stderr);
    assert!(
        said.contains(&format!("path of {waypoints} waypoints from {slot}")),
        "{said}"
    );
    // The same file draws the same picture; another path, another picture.
    let (r, b) = picture(Some("scenes/slot.toml"), &slot, "b.png");
    assert!(r.status.success(), "{}", describe(&r));
    let pixels = |png: &str| image::open(png).expect("a PNG").to_rgb8();
    assert_eq!(pixels(&a), pixels(&b), "one path, one picture");
    let (r, _) = picture(Some("scenes/slot.toml"), &other, "c.png");
    assert_eq!(
        r.status.code(),
        Some(2),
        "another scene's path: {}",
        describe(&r)
    );
    assert!(text(&r.stderr).contains("--force"), "{}", describe(&r));
    let (r, c) = picture(None, &other, "c.png");
    assert!(r.status.success(), "{}", describe(&r));
    assert_ne!(pixels(&a), pixels(&c));
}
