//! What `--render` pictures show (docs/usage.md §Pictures): the camera flags, obstacles made
//! see-through where they would hide the start, the goal or the path, and an anytime
//! planner that stops by itself once its picture has something to show.

use crate::common::{self, flycrane, manifest_dir};
use flycrane::render::Camera;
use flycrane::scene;
use flycrane::views::flycrane::{FrameBuilder, FrameContent};
use glam::Vec3;
use std::time::Instant;

fn render(args: &[&str]) -> std::process::Output {
    let runtime = tempfile::tempdir().expect("a temporary folder");
    flycrane()
        .args(args)
        .env("XDG_RUNTIME_DIR", runtime.path())
        .output()
        .expect("flycrane runs")
}

fn slot() -> scene::Scene {
    scene::load_file(&manifest_dir().join("scenes/slot.toml")).expect("scenes/slot.toml")
}

#[test]
fn named_views_and_an_eye_give_other_pictures() {
    if common::gpu_or_skip().is_none() {
        return;
    }
    let dir = tempfile::tempdir().expect("a folder");
    let mut pictures = Vec::new();
    for (name, extra) in [
        ("auto", vec![]),
        ("top", vec!["--view", "top"]),
        ("eye", vec!["--look-from", "0,-14,6", "--look-at", "0,0,1"]),
    ] {
        let out = dir.path().join(format!("{name}.png"));
        let path = out.to_string_lossy().into_owned();
        let mut args = vec![
            "view", "--render", &path, "--width", "240", "--height", "160",
        ];
        args.extend(["--iterations", "300"]);
        args.extend(extra);
        let r = render(&args);
        assert_eq!(
            r.status.code(),
            Some(0),
            "{name}: {}",
            String::from_utf8_lossy(&r.stderr)
        );
        pictures.push(image::open(&out).expect("a picture").to_rgba8());
    }
    assert_ne!(pictures[0], pictures[1], "--view top changes the picture");
    assert_ne!(pictures[0], pictures[2], "--look-from changes the picture");
}

#[test]
fn a_bad_point_is_refused_with_exit_2_naming_the_flag() {
    let r = render(&["view", "--render", "x.png", "--look-from", "1,2"]);
    assert_eq!(r.status.code(), Some(2));
    let err = String::from_utf8_lossy(&r.stderr);
    assert!(
        err.contains("--look-from") && err.contains("X,Y,Z"),
        "{err}"
    );
    assert!(!std::path::Path::new("x.png").exists());
}

#[test]
fn a_wall_between_the_eye_and_the_goal_is_made_see_through_and_no_other() {
    let scene = slot();
    let builder = FrameBuilder::new(&scene);
    let goal = scene.goal.position;
    let focus = [[goal.x as f32, goal.y as f32, goal.z as f32]];
    let frame_from = |eye: Vec3| {
        let camera = Camera::looking(eye, Vec3::from(focus[0]), 0.7);
        let mut frame = builder.frame(&FrameContent {
            ends: None,
            camera,
            crane_at: None,
            tree: None,
            path: None,
            status: None,
            height_px: 200,
            gauges: false,
        });
        builder.reveal(&mut frame, &focus);
        frame
    };
    let see_through = |f: &flycrane::render::FrameDesc<'_>| {
        f.meshes
            .iter()
            .filter(|m| m.color[3] < 1.0 && m.color[3] > 0.2)
            .count()
    };
    // South-west, beyond the walls (at y = 0): the west wall stands between the eye and
    // the goal (y = 3); from the north nothing does.
    let behind = frame_from(Vec3::new(-20.0, -30.0, 3.0));
    let solid = frame_from(Vec3::new(0.0, 30.0, 10.0));
    let ghosts = see_through(&solid);
    assert!(
        see_through(&behind) > ghosts,
        "a wall is see-through from behind it"
    );
}

#[test]
fn an_anytime_planner_stops_once_its_picture_has_a_path() {
    if common::gpu_or_skip().is_none() {
        return;
    }
    let dir = tempfile::tempdir().expect("a folder");
    let out = dir.path().join("atrrt.png");
    let path = out.to_string_lossy().into_owned();
    let scene = manifest_dir().join("scenes/ridges.toml");
    let scene = scene.to_string_lossy().into_owned();
    let started = Instant::now();
    let r = render(&[
        "view",
        &scene,
        "--planner",
        "atrrt",
        "--render",
        &path,
        "--width",
        "200",
        "--height",
        "120",
    ]);
    let took = started.elapsed().as_secs_f64();
    let err = String::from_utf8_lossy(&r.stderr);
    assert_eq!(r.status.code(), Some(0), "{err}");
    // The scene's limit is 60 s; the first path comes in milliseconds.
    assert!(took < 30.0, "stopped after {took:.1} s: {err}");
    assert!(err.contains("best path"), "{err}");
}

#[test]
fn the_overlay_is_full_minimal_or_none() {
    if common::gpu_or_skip().is_none() {
        return;
    }
    let dir = tempfile::tempdir().expect("a folder");
    let picture = |overlay: &str| {
        let out = dir.path().join(format!("{overlay}.png"));
        let path = out.to_string_lossy().into_owned();
        let r = render(&[
            "view",
            "--render",
            &path,
            "--width",
            "480",
            "--height",
            "270",
            "--iterations",
            "300",
            "--overlay",
            overlay,
        ]);
        assert_eq!(
            r.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&r.stderr)
        );
        image::open(&out).expect("a picture").to_rgba8()
    };
    let (full, minimal, none) = (picture("full"), picture("minimal"), picture("none"));
    // The overlay's panel: the colour just inside its top-left corner in the full picture.
    let panel = *full.get_pixel(20, 20);
    let count = |p: &image::RgbaImage| p.pixels().filter(|&&q| q == panel).count();
    let (f, m, n) = (count(&full), count(&minimal), count(&none));
    assert!(
        f > m && m > n,
        "panel pixels: full {f}, minimal {m}, none {n}"
    );
    assert!(n * 20 < f, "no panel without an overlay: {n} of {f}");
    assert_ne!(none, minimal);
    // Beyond the panel, the same picture.
    let (w, h) = full.dimensions();
    let corner = |p: &image::RgbaImage| *p.get_pixel(w - 5, h - 5);
    assert_eq!(corner(&full), corner(&none));
}
