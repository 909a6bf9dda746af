//! The renderer as a user sees it: headless pictures through the real binary compared with
//! golden images, pixels where the camera says things are, the tree's buffer growing by
//! appending, and `view`'s refusals. Needs a Vulkan or GL adapter: on a machine without a GPU,
//! Mesa's lavapipe (`apt-get install mesa-vulkan-drivers libvulkan1`).
//!
//! Goldens live in `tests/golden/`; `UPDATE_GOLDEN=1 cargo test --test it render` rewrites them
//! (on the software rasterizer CI uses). A mismatch writes the actual picture and a
//! difference image under `target/render-tests/` and names them.

use crate::common;

use common::{flycrane, manifest_dir};
use flycrane::model::Configuration;
use flycrane::render::colormap::margin_srgb;
use flycrane::render::lines::TreeBuffer;
use flycrane::render::palette::{GOAL_GHOST, PATH, START_GHOST};
use flycrane::render::{Camera, Headless, TreeLines, TreeSegment};
use flycrane::scene::{self, Scene};
use flycrane::views::TreeSegments;
use flycrane::views::flycrane::{FrameBuilder, FrameContent};
use glam::Vec3;
use image::{Rgba, RgbaImage};
use std::path::PathBuf;
use std::process::Output;
use std::time::{Duration, Instant};

/// Every tolerance of the image comparisons, in one place.
mod tolerance {
    /// A pixel differs when a channel differs by more than this (0..255).
    pub const PIXEL_CHANNEL: u8 = 40;
    /// At most this fraction of the pixels may differ.
    pub const DIFFERING_FRACTION: f64 = 0.005;
    /// The mean absolute channel difference may be at most this (0..255).
    pub const MEAN_CHANNEL: f64 = 1.5;
    /// A colour "is" an expected one when every channel is within this.
    pub const SAME_COLOR: i32 = 45;
}

/// Where failing tests leave their pictures.
fn output_dir() -> PathBuf {
    let dir = manifest_dir().join("target/render-tests");
    std::fs::create_dir_all(&dir).expect("target/render-tests can be made");
    dir
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

fn describe(out: &Output) -> String {
    format!(
        "exit {:?}\n--- stdout\n{}\n--- stderr\n{}",
        out.status.code(),
        text(&out.stdout),
        text(&out.stderr)
    )
}

/// Runs the binary with a private XDG_RUNTIME_DIR (lavapipe warns without one).
fn run(args: &[&str]) -> Output {
    let runtime = tempfile::tempdir().expect("a temporary folder");
    flycrane()
        .args(args)
        .env("XDG_RUNTIME_DIR", runtime.path())
        .output()
        .expect("flycrane runs")
}

/// Compares `actual` with `tests/golden/{name}.png` within [`tolerance`]; with
/// `UPDATE_GOLDEN=1`, writes it there instead.
fn assert_matches_golden(name: &str, actual: &RgbaImage) {
    let golden_path = manifest_dir()
        .join("tests/golden")
        .join(format!("{name}.png"));
    if std::env::var_os("UPDATE_GOLDEN").is_some_and(|v| v == "1") {
        actual
            .save(&golden_path)
            .expect("the golden can be written");
        eprintln!("wrote {}", golden_path.display());
        return;
    }
    let actual_path = output_dir().join(format!("{name}.actual.png"));
    let diff_path = output_dir().join(format!("{name}.diff.png"));
    let golden = match image::open(&golden_path) {
        Ok(g) => g.to_rgba8(),
        Err(e) => {
            actual
                .save(&actual_path)
                .expect("the actual picture can be written");
            panic!(
                "no golden {} ({e}); the actual picture is {}; make goldens with \
                 UPDATE_GOLDEN=1 cargo test --test it render",
                golden_path.display(),
                actual_path.display()
            );
        }
    };
    assert_eq!(
        golden.dimensions(),
        actual.dimensions(),
        "{name}: size differs from the golden"
    );
    let mut diff = RgbaImage::new(actual.width(), actual.height());
    let (mut differing, mut total) = (0usize, 0u64);
    for (x, y, a) in actual.enumerate_pixels() {
        let g = golden.get_pixel(x, y);
        let d: [u8; 3] = std::array::from_fn(|c| a[c].abs_diff(g[c]));
        total += d.iter().map(|&v| u64::from(v)).sum::<u64>();
        let worst = d.into_iter().max().unwrap_or(0);
        if worst > tolerance::PIXEL_CHANNEL {
            differing += 1;
        }
        let v = worst.saturating_mul(4);
        diff.put_pixel(x, y, Rgba([v, v / 4, v / 4, 255]));
    }
    let pixels = (actual.width() * actual.height()) as f64;
    let fraction = differing as f64 / pixels;
    let mean = total as f64 / (pixels * 3.0);
    if fraction > tolerance::DIFFERING_FRACTION || mean > tolerance::MEAN_CHANNEL {
        actual
            .save(&actual_path)
            .expect("the actual picture can be written");
        diff.save(&diff_path)
            .expect("the difference can be written");
        panic!(
            "{name}: {:.3}% of pixels differ (limit {:.3}%), mean channel difference {mean:.2} \
             (limit {}); actual {} , difference {}, golden {}",
            fraction * 100.0,
            tolerance::DIFFERING_FRACTION * 100.0,
            tolerance::MEAN_CHANNEL,
            actual_path.display(),
            diff_path.display(),
            golden_path.display()
        );
    }
}

fn is_uniform(img: &RgbaImage) -> bool {
    let first = img.get_pixel(0, 0);
    img.pixels().all(|p| p == first)
}

// ---- through the binary ----

#[test]
fn builtin_scene_renders_headless_at_the_requested_size_and_matches_its_golden() {
    if common::gpu_or_skip().is_none() {
        return;
    }
    let out_path = output_dir().join("builtin_320x200.png");
    let _ = std::fs::remove_file(&out_path);
    let path = out_path.to_string_lossy().into_owned();
    let out = run(&[
        "view",
        "--render",
        &path,
        "--width",
        "320",
        "--height",
        "200",
        "--seed",
        "1",
        "--iterations",
        "500",
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", describe(&out));
    let stderr = text(&out.stderr);
    assert!(
        stderr.contains("adapter: "),
        "the adapter is logged: {stderr}"
    );
    let img = image::open(&out_path)
        .unwrap_or_else(|e| panic!("{} is a picture: {e}", out_path.display()))
        .to_rgba8();
    assert_eq!(img.dimensions(), (320, 200));
    assert!(!is_uniform(&img), "the picture is blank");
    assert_matches_golden("builtin_320x200", &img);
}

#[test]
fn view_is_the_default_subcommand_and_a_scene_may_come_first() {
    if common::gpu_or_skip().is_none() {
        return;
    }
    let out_path = output_dir().join("default_subcommand.png");
    let _ = std::fs::remove_file(&out_path);
    let path = out_path.to_string_lossy().into_owned();
    let out = run(&[
        "scenes/open.toml",
        "--render",
        &path,
        "--width",
        "64",
        "--height",
        "48",
        "--iterations",
        "50",
        "--planner",
        "rrt",
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", describe(&out));
    let img = image::open(&out_path).expect("a PNG").to_rgba8();
    assert_eq!(img.dimensions(), (64, 48));
}

#[test]
fn a_render_to_another_format_than_png_is_refused_naming_it() {
    if common::gpu_or_skip().is_none() {
        return;
    }
    let dir = tempfile::tempdir().expect("a temporary folder");
    for name in ["x.jpg", "x"] {
        let path = dir.path().join(name);
        let out = run(&[
            "view",
            "--render",
            &path.to_string_lossy(),
            "--iterations",
            "10",
        ]);
        assert_eq!(out.status.code(), Some(2), "{}", describe(&out));
        let stderr = text(&out.stderr);
        assert!(stderr.contains("writes PNG pictures"), "{stderr}");
        assert!(!path.exists(), "{name} was written");
    }
    assert!(
        text(
            &run(&[
                "view",
                "--render",
                &dir.path().join("y.jpg").to_string_lossy()
            ])
            .stderr
        )
        .contains("the extension .jpg")
    );
}

#[test]
fn view_refuses_an_unknown_planner_with_exit_2() {
    let out = run(&["view", "--render", "x.png", "--planner", "astar"]);
    assert_eq!(out.status.code(), Some(2), "{}", describe(&out));
    let stderr = text(&out.stderr);
    assert!(
        stderr.contains("astar") && stderr.contains("trrt") && stderr.contains("--planner"),
        "{stderr}"
    );
}

#[test]
fn an_unwritable_render_path_exits_2_before_planning() {
    let started = Instant::now();
    let out = run(&[
        "view",
        "scenes/slot.toml",
        "--render",
        "no-such-folder/deeper/out.png",
    ]);
    assert_eq!(out.status.code(), Some(2), "{}", describe(&out));
    let stderr = text(&out.stderr);
    assert!(
        stderr.contains("--render") && stderr.contains("no-such-folder/deeper/out.png"),
        "{stderr}"
    );
    // Before the adapter is even asked for, and long before a plan of the slot would end.
    assert!(!stderr.contains("adapter:"), "{stderr}");
    assert!(started.elapsed() < Duration::from_secs(20));
    let dir = tempfile::tempdir().expect("a temporary folder");
    let out = run(&["view", "--render", &dir.path().to_string_lossy()]);
    assert_eq!(out.status.code(), Some(2), "{}", describe(&out));
    assert!(text(&out.stderr).contains("is a directory"));
}

/// With no adapter to be had (here: a backend that is not compiled in on Linux), `view`
/// exits 2 naming the packages to install, and leaves no file behind.
#[cfg(target_os = "linux")]
#[test]
fn no_adapter_exits_2_naming_the_package_and_writes_nothing() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let out_path = dir.path().join("none.png");
    let runtime = tempfile::tempdir().expect("a temporary folder");
    let out = flycrane()
        .args([
            "view",
            "--render",
            &out_path.to_string_lossy(),
            "--iterations",
            "5",
        ])
        .env("XDG_RUNTIME_DIR", runtime.path())
        .env("WGPU_BACKEND", "metal")
        .output()
        .expect("flycrane runs");
    assert_eq!(out.status.code(), Some(2), "{}", describe(&out));
    let stderr = text(&out.stderr);
    assert!(
        stderr.contains("no graphics adapter") && stderr.contains("mesa-vulkan-drivers"),
        "{stderr}"
    );
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert!(!out_path.exists(), "no picture, not even an empty file");
}

#[test]
fn help_lists_view() {
    let out = run(&["--help"]);
    assert_eq!(out.status.code(), Some(0));
    assert!(text(&out.stdout).contains("view"));
    let out = run(&["view", "--help"]);
    assert_eq!(out.status.code(), Some(0));
    for flag in [
        "--render",
        "--width",
        "--height",
        "--planner",
        "--seed",
        "--iterations",
    ] {
        assert!(text(&out.stdout).contains(flag), "{flag}");
    }
}

// ---- pixels where the camera says things are ----

fn rescue() -> Scene {
    scene::builtin::rescue().expect("the built-in scene loads")
}

fn close_to(p: Rgba<u8>, c: [u8; 3]) -> bool {
    (0..3).all(|k| (i32::from(p[k]) - i32::from(c[k])).abs() <= tolerance::SAME_COLOR)
}

/// How much the pixel leans towards `c`'s hue: its channels minus their mean, against `c`'s.
fn hue_agreement(p: Rgba<u8>, c: [u8; 3]) -> f32 {
    let centred = |v: [f32; 3]| {
        let m = (v[0] + v[1] + v[2]) / 3.0;
        v.map(|x| x - m)
    };
    let a = centred([p[0], p[1], p[2]].map(f32::from));
    let b = centred(c.map(f32::from));
    let dot: f32 = (0..3).map(|k| a[k] * b[k]).sum();
    let norm = |v: [f32; 3]| v.iter().map(|x| x * x).sum::<f32>().sqrt();
    dot / (norm(a) * norm(b)).max(1e-6)
}

fn pixel_at(img: &RgbaImage, at: [f32; 2]) -> Rgba<u8> {
    let x = (at[0].floor() as u32).min(img.width() - 1);
    let y = (at[1].floor() as u32).min(img.height() - 1);
    *img.get_pixel(x, y)
}

#[test]
fn the_ghosts_are_drawn_where_the_camera_projects_start_and_goal() {
    let Some(mut headless) = common::gpu_or_skip() else {
        return;
    };
    // Without its buildings, which hide the goal from the default camera.
    let mut scene = rescue();
    scene.obstacles.clear();
    let builder = FrameBuilder::new(&scene);
    let (w, h) = (480, 300);
    let camera = builder.camera(w as f32 / h as f32);
    let frame = builder.frame(&FrameContent {
        ends: None,
        camera,
        crane_at: None,
        tree: None,
        path: None,
        status: None,
        height_px: h,
        gauges: false,
    });
    let img = headless.render(&frame, w, h).expect("a picture");
    for (q, tint, other) in [
        (&scene.goal, GOAL_GHOST, START_GHOST),
        (&scene.start, START_GHOST, GOAL_GHOST),
    ] {
        let (p, _) = builder.points(q);
        let at = camera.project(p, w, h).expect("in front of the camera");
        let px = pixel_at(&img, at);
        assert!(
            hue_agreement(px, tint) > 0.8 && hue_agreement(px, other) < 0.5,
            "at {at:?}: {px:?} is not the ghost colour {tint:?}"
        );
    }
    // Somewhere that no ghost covers is not tinted: the sky above everything.
    let sky = pixel_at(&img, [w as f32 - 5.0, 5.0]);
    assert!(hue_agreement(sky, GOAL_GHOST) < 0.5, "{sky:?}");
}

/// A configuration of the rescue crane with one cable at its tension limit: along a line
/// from the (feasible) start out of the feasible set, bisected to its edge, for lines that
/// end on a tension limit rather than a thrust limit. Returns it and the cable's index.
fn cable_at_its_limit(builder: &FrameBuilder, scene: &Scene) -> (Configuration, usize) {
    let mut base = scene.start;
    base.position.z += 1.5;
    let mut tried = Vec::new();
    for k in 0..24 {
        let mut far = base;
        match k % 3 {
            0 => far.alpha = [89.0f64.to_radians(); 3],
            1 => far.alpha = [10.0f64.to_radians(); 3],
            _ => {}
        }
        let tilt_deg = 15.0 * (k / 3) as f64;
        far.tilt_torsion = flycrane::model::TiltTorsion::new(
            (45.0 * k as f64).to_radians(),
            tilt_deg.to_radians(),
            base.tilt_torsion.sigma,
        );
        let at = |t: f64| {
            let mut q = base;
            q.alpha = std::array::from_fn(|i| base.alpha[i] + (far.alpha[i] - base.alpha[i]) * t);
            q.tilt_torsion = flycrane::model::TiltTorsion::new(
                far.tilt_torsion.phi,
                far.tilt_torsion.theta * t,
                base.tilt_torsion.sigma,
            );
            q
        };
        if builder.cable_margins(&at(1.0)).is_some() {
            continue;
        }
        let (mut lo, mut hi) = (0.0, 1.0);
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if builder.cable_margins(&at(mid)).is_some() {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let q = at(lo);
        let Some(margins) = builder.cable_margins(&q) else {
            continue;
        };
        let (i, m) = margins
            .iter()
            .copied()
            .enumerate()
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .unwrap_or((0, 1.0));
        tried.push(m);
        if m < 1e-4 {
            return (q, i);
        }
    }
    panic!("no line out of the feasible set ended on a tension limit: least margins {tried:?}");
}

#[test]
fn a_cable_at_its_tension_limit_is_drawn_red() {
    let Some(mut headless) = common::gpu_or_skip() else {
        return;
    };
    let scene = rescue();
    let builder = FrameBuilder::new(&scene);
    let (q, cable) = cable_at_its_limit(&builder, &scene);
    let margins = builder.cable_margins(&q).expect("feasible");
    assert!(margins[cable] < 1e-4, "{margins:?}");
    let red = margin_srgb(0.0);
    assert_eq!(margin_srgb(margins[cable]), red);

    // Look at the crane from close by, so its cables are long on the screen.
    let (w, h) = (640, 400);
    let (p, robots) = builder.points(&q);
    let (lo, hi) = robots
        .iter()
        .fold((p, p), |(lo, hi), r| (lo.min(*r), hi.max(*r)));
    let mut camera = Camera::default();
    camera.fit_box(
        lo - Vec3::splat(0.3),
        hi + Vec3::splat(0.3),
        w as f32 / h as f32,
    );
    let frame = builder.frame(&FrameContent {
        ends: None,
        camera,
        crane_at: Some(q),
        tree: None,
        path: None,
        status: None,
        height_px: h,
        gauges: false,
    });
    let img = headless.render(&frame, w, h).expect("a picture");
    let cables = builder.cables(&q);
    let along = |i: usize| -> Vec<Rgba<u8>> {
        let (a, b) = cables[i];
        (3..=7)
            .filter_map(|k| camera.project(a.lerp(b, k as f32 / 10.0), w, h))
            .map(|at| pixel_at(&img, at))
            .collect()
    };
    let on_cable = along(cable);
    let red_samples = on_cable.iter().filter(|p| close_to(**p, red)).count();
    assert!(
        red_samples * 2 > on_cable.len(),
        "cable {cable} at its limit: {on_cable:?} are not red {red:?}"
    );
    for (i, m) in margins.iter().enumerate() {
        if *m > 0.3 {
            let reds = along(i).iter().filter(|p| close_to(**p, red)).count();
            assert_eq!(reds, 0, "cable {i} (margin {m}) is drawn red");
        }
    }
}

#[test]
fn the_path_is_drawn_thick_in_its_colour() {
    let Some(mut headless) = common::gpu_or_skip() else {
        return;
    };
    let scene = rescue();
    let builder = FrameBuilder::new(&scene);
    let (w, h) = (480, 300);
    let camera = builder.camera(w as f32 / h as f32);
    let mut a = scene.start;
    a.position = nalgebra::Vector3::new(-5.0, -6.0, 7.0);
    let mut b = a;
    b.position = nalgebra::Vector3::new(5.0, -6.0, 7.0);
    let path = [a, b];
    let frame = builder.frame(&FrameContent {
        ends: None,
        camera,
        crane_at: None,
        tree: None,
        path: Some(&path),
        status: None,
        height_px: h,
        gauges: false,
    });
    let img = headless.render(&frame, w, h).expect("a picture");
    let mid = camera
        .project(Vec3::new(0.0, -6.0, 7.0), w, h)
        .expect("in front");
    assert!(
        close_to(pixel_at(&img, mid), PATH),
        "{:?}",
        pixel_at(&img, mid)
    );
    // Thick: the path's colour a pixel above and below the centre line too.
    for dy in [-1.0, 1.0] {
        let px = pixel_at(&img, [mid[0], mid[1] + dy]);
        assert!(close_to(px, PATH), "{dy}: {px:?}");
    }
}

// ---- the tree's buffer ----

fn segments(n: usize, offset: usize) -> Vec<TreeSegment> {
    (0..n)
        .map(|k| {
            let x = (k + offset) as f32 * 0.01;
            TreeSegment {
                a: [x, 0.0, 1.0],
                a_value: x,
                b: [x, 0.1, 1.1],
                b_value: x,
            }
        })
        .collect()
}

#[test]
fn appending_1000_nodes_is_one_buffer_write_and_capacity_doubles() {
    let Some(Headless { gpu, .. }) = common::gpu_or_skip() else {
        return;
    };
    let mut buffer = TreeBuffer::new(&gpu.device, 256);
    buffer.append(&gpu.device, &gpu.queue, &segments(1000, 0));
    assert_eq!(buffer.writes(), 1);
    assert_eq!(buffer.len(), 1000);
    assert_eq!(buffer.capacity(), 1024, "256 doubled twice");
    assert_eq!(buffer.grows(), 1, "one new buffer, however many doublings");
    buffer.append(&gpu.device, &gpu.queue, &segments(1000, 1000));
    assert_eq!(
        (buffer.writes(), buffer.len(), buffer.capacity()),
        (2, 2000, 2048)
    );
    buffer.append(&gpu.device, &gpu.queue, &segments(40, 2000));
    assert_eq!(
        (buffer.writes(), buffer.capacity(), buffer.grows()),
        (3, 2048, 2)
    );
    buffer.append(&gpu.device, &gpu.queue, &[]);
    assert_eq!(buffer.writes(), 3, "nothing to append, nothing written");
    assert_eq!(TreeBuffer::grown_capacity(1024, 1025), 2048);
    assert_eq!(TreeBuffer::grown_capacity(1024, 1024), 1024);
    assert!(gpu.take_error().is_none());
}

#[test]
fn each_frame_uploads_only_the_new_part_of_the_tree() {
    let Some(mut h) = common::gpu_or_skip() else {
        return;
    };
    let scene = rescue();
    let builder = FrameBuilder::new(&scene);
    let camera = builder.camera(1.5);
    let all = segments(3000, 0);
    let mut writes = Vec::new();
    for (id, n) in [(7, 1000), (7, 2000), (7, 2000), (7, 3000), (8, 500)] {
        let frame = tree_frame(&builder, camera, (id, &all[..n], &[]), 1.0);
        h.render(&frame, 90, 60).expect("a picture");
        let b = h.renderer.tree_buffer();
        writes.push((b.writes(), b.len()));
    }
    assert_eq!(
        writes,
        [(1, 1000), (2, 2000), (2, 2000), (3, 3000), (4, 500)],
        "one write per frame that adds nodes, none for a frame that adds none; a new tree starts over"
    );
}

/// A frame of the Rescue scene with nothing but the tree `segments` (as [`TreeLines`]).
fn tree_frame<'a>(
    builder: &'a FrameBuilder,
    camera: Camera,
    (id, segments, rewritten): (u64, &'a [TreeSegment], &'a [u32]),
    width_px: f32,
) -> flycrane::render::FrameDesc<'a> {
    let mut frame = builder.frame(&FrameContent {
        ends: None,
        camera,
        crane_at: None,
        tree: None,
        path: None,
        status: None,
        height_px: 60,
        gauges: false,
    });
    frame.tree = TreeLines {
        id,
        segments,
        rewritten,
        value_range: (0.0, 30.0),
        width_px,
        alpha: 1.0,
    };
    frame
}

#[test]
fn rewired_segments_are_rewritten_in_place_one_write_per_run() {
    let Some(mut h) = common::gpu_or_skip() else {
        return;
    };
    let scene = rescue();
    let builder = FrameBuilder::new(&scene);
    let camera = builder.camera(1.5);
    let mut all = segments(2000, 0);
    let before = h
        .render(&tree_frame(&builder, camera, (7, &all, &[]), 2.0), 160, 120)
        .expect("a picture");
    assert_eq!(h.renderer.tree_buffer().writes(), 1);
    // Rewire: nodes 5-7 (one run of segments), 100 and 1999 move to parents far away.
    let moved = [5u32, 6, 7, 100, 1999, 6];
    for &i in &moved {
        let s = &mut all[i as usize];
        s.a = [s.a[0] + 3.0, s.a[1] - 2.0, s.a[2] + 1.5];
        s.a_value = 25.0;
    }
    let in_place = h
        .render(
            &tree_frame(&builder, camera, (7, &all, &moved), 2.0),
            160,
            120,
        )
        .expect("a picture");
    let b = h.renderer.tree_buffer();
    assert_eq!(
        (b.writes(), b.len()),
        (4, 2000),
        "three runs rewritten, nothing re-uploaded"
    );
    let again = h
        .render(
            &tree_frame(&builder, camera, (7, &all, &moved), 2.0),
            160,
            120,
        )
        .expect("a picture");
    assert_eq!(
        h.renderer.tree_buffer().writes(),
        4,
        "a rewrite is applied once"
    );
    let fresh = h
        .render(&tree_frame(&builder, camera, (9, &all, &[]), 2.0), 160, 120)
        .expect("a picture");
    assert_eq!(
        h.renderer.tree_buffer().writes(),
        5,
        "another tree: one upload"
    );
    assert!(
        in_place == fresh && again == fresh,
        "the rewritten buffer draws what a fresh one does"
    );
    assert!(in_place != before, "the rewired edges moved on screen");
}

#[test]
fn tree_segments_grow_with_the_planner_trees() {
    use flycrane::planner::{TreePlanner, Unobserved};
    let scene = rescue();
    let job = flycrane::planning::Job::new(
        scene.planner.settings(),
        flycrane::planner::Algorithm::Trrt,
        3,
    );
    let space = flycrane::spaces::FlyCraneSpace::new(&scene);
    let mut planner = TreePlanner::new(
        space,
        scene.start,
        scene.goal,
        (flycrane::planner::Algorithm::Trrt, job.settings.params),
        3,
    )
    .expect("valid");
    let mut tree = TreeSegments::new(1);
    let mut limits = job.settings.limits();
    limits.max_expansions = Some(100);
    planner.run(&limits, &mut Unobserved);
    tree.extend_from(planner.trees());
    let first = tree.segments().len();
    let before = tree.segments().to_vec();
    assert_eq!(
        first,
        planner.nodes() - planner.trees().len(),
        "one edge per non-root node"
    );
    limits.max_expansions = Some(300);
    planner.run(&limits, &mut Unobserved);
    tree.extend_from(planner.trees());
    assert_eq!(
        tree.segments().len(),
        planner.nodes() - planner.trees().len()
    );
    assert_eq!(
        &tree.segments()[..first],
        &before[..],
        "earlier segments never change"
    );
    let (lo, hi) = tree.scale().expect("costs").bounds();
    let (plo, phi) = planner.cost_bounds();
    assert!((lo / plo - 1.0).abs() < 1e-9 && (hi / phi - 1.0).abs() < 1e-9);
}

#[test]
fn the_scene_shows_world_axes_and_says_the_grids_scale() {
    let scene = rescue();
    let builder = FrameBuilder::new(&scene);
    let camera = builder.camera(1.6);
    let frame = builder.frame(&FrameContent {
        ends: None,
        camera,
        crane_at: None,
        tree: None,
        path: None,
        status: Some(vec![]),
        height_px: 400,
        gauges: false,
    });
    let grid = frame
        .lines
        .iter()
        .find(|b| b.label == "grid")
        .expect("the grid's lines");
    let upright: Vec<_> = grid
        .segments
        .iter()
        .filter(|s| (s.a.position[2] - s.b.position[2]).abs() > 0.5)
        .collect();
    assert_eq!(upright.len(), 1, "one z axis, the grid lies flat");
    let z = upright[0];
    let length = (Vec3::from(z.b.position) - Vec3::from(z.a.position)).length();
    assert!((length - 1.0).abs() < 1e-6, "1 m long, not {length}");
    let overlay = frame.overlay.expect("an overlay");
    assert!(
        overlay
            .lines
            .iter()
            .any(|l| l.starts_with("grid 1 m; axes x y z")),
        "{:?}",
        overlay.lines
    );
}
