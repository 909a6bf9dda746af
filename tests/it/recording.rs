//! `view --record`: films through the real binary, decoded frame by frame. A 2-second film
//! at 8 fps has 16 frames, the first and last differ, the last shows the path; the same seed
//! makes the same film; `--compare --camera orbit` films two planners; bad paths, unknown
//! extensions and an MP4 without ffmpeg exit 2 before any planning; with ffmpeg (CI installs
//! it), an MP4 is written. Needs a graphics adapter (Mesa's lavapipe without a GPU): skipped
//! without one, unless `FLYCRANE_REQUIRE_GPU=1`.

use crate::common::{describe, run, skip_unless_required, text};
use flycrane::render::palette::PATH;
use image::AnimationDecoder;
use image::codecs::gif::GifDecoder;
use std::path::Path;

/// The film's frames, each composed whole.
fn frames(path: &Path) -> Vec<image::RgbaImage> {
    let file = std::io::BufReader::new(std::fs::File::open(path).expect("the film exists"));
    let decoder = GifDecoder::new(file).expect("a GIF");
    decoder
        .into_frames()
        .collect_frames()
        .expect("every frame decodes")
        .into_iter()
        .map(|f| f.into_buffer())
        .collect()
}

/// Pixels within a GIF palette's error of the path's colour.
fn path_pixels(img: &image::RgbaImage) -> usize {
    img.pixels()
        .filter(|p| (0..3).all(|c| (i32::from(p[c]) - i32::from(PATH[c])).abs() <= 40))
        .count()
}

/// `flycrane view SCENE --record OUT` with `flags`, which must succeed.
fn record(scene: &str, out: &Path, flags: &[&str]) -> std::process::Output {
    let o = crate::common::flycrane()
        .args(["view", scene, "--record"])
        .arg(out)
        .args(flags)
        .output()
        .expect("flycrane runs");
    assert!(o.status.success(), "{}", describe(&o));
    o
}

#[test]
fn a_film_grows_the_tree_then_plays_the_path_and_is_the_same_for_the_same_seed() {
    if crate::common::gpu_or_skip().is_none() {
        return;
    }
    let tmp = tempfile::tempdir().unwrap();
    let (a, b) = (tmp.path().join("a.gif"), tmp.path().join("b.gif"));
    for out in [&a, &b] {
        let o = record(
            "scenes/ridges.toml",
            out,
            &["--fps", "8", "--duration", "2"],
        );
        assert!(text(&o.stderr).contains("16 frames"), "{}", describe(&o));
    }
    let f = frames(&a);
    assert_eq!(f.len(), 16);
    assert_eq!(f[0].dimensions(), (640, 360));
    assert_ne!(f[0], f[15], "nothing moved");
    assert!(path_pixels(&f[0]) < 20, "a path before any planning");
    assert!(path_pixels(&f[15]) > 200, "the last frame shows no path");
    assert_eq!(
        std::fs::read(&a).unwrap(),
        std::fs::read(&b).unwrap(),
        "the same seed made another film"
    );
    // As readable as the PNG and JSON files the program writes.
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        let mode = std::fs::metadata(&a).unwrap().permissions().mode();
        assert_eq!(mode & 0o777, 0o644, "the GIF's mode");
    }
}

#[test]
fn two_planners_film_side_by_side_with_the_camera_orbiting() {
    if crate::common::gpu_or_skip().is_none() {
        return;
    }
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("c.gif");
    let flags = [
        "--compare",
        "--camera",
        "orbit",
        "--fps",
        "4",
        "--duration",
        "1.5",
    ];
    let size = ["--width", "480", "--height", "200"];
    let o = record(
        "scenes/narrow_valley.toml",
        &out,
        &[&flags[..], &size].concat(),
    );
    let f = frames(&out);
    assert_eq!(f.len(), 6);
    assert_eq!(f[0].dimensions(), (480, 200));
    assert!(text(&o.stderr).contains("rrt solved") && text(&o.stderr).contains("trrt solved"));
}

#[test]
fn bad_films_are_refused_before_any_planning() {
    let tmp = tempfile::tempdir().unwrap();
    let empty = tmp.path().join("no-programs");
    std::fs::create_dir(&empty).unwrap();
    let mp4 = tmp.path().join("f.mp4");
    let cases: [(&[&str], &str); 5] = [
        (&["view", "--record", "film.avi"], ".gif or .mp4"),
        (&["view", "--record", "no/such/folder/f.gif"], "--record"),
        (
            &["view", "--record", "f.gif", "--render", "x.png"],
            "--render",
        ),
        (
            &["view", "--record", "f.gif", "--duration", "0"],
            "--duration",
        ),
        (&["view", "--record", "f.gif", "--fps", "0"], "--fps"),
    ];
    for (args, needle) in cases {
        let o = run(args);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", describe(&o));
        let e = text(&o.stderr);
        assert!(e.contains(needle), "{args:?}: {e}");
        assert!(!e.contains("adapter:"), "{args:?} planned first: {e}");
    }
    // An MP4 where ffmpeg is not on PATH names the package.
    let o = crate::common::flycrane()
        .env("PATH", &empty)
        .args(["view", "--record"])
        .arg(&mp4)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2), "{}", describe(&o));
    assert!(
        text(&o.stderr).contains("apt-get install ffmpeg"),
        "{}",
        describe(&o)
    );
    assert!(!mp4.exists());
}

#[test]
fn an_mp4_is_written_through_ffmpeg_where_it_is_installed() {
    let present = std::process::Command::new("ffmpeg")
        .arg("-version")
        .output()
        .is_ok_and(|o| o.status.success());
    if !present {
        skip_unless_required("FLYCRANE_REQUIRE_FFMPEG", "ffmpeg does not run", "ffmpeg");
        return;
    }
    if crate::common::gpu_or_skip().is_none() {
        return;
    }
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("f.mp4");
    record(
        "scenes/ridges.toml",
        &out,
        &["--fps", "6", "--duration", "1"],
    );
    let bytes = std::fs::read(&out).expect("the MP4");
    assert_eq!(&bytes[4..8], b"ftyp", "not an MP4");
    let probe = std::process::Command::new("ffprobe")
        .args(["-v", "error", "-count_frames", "-select_streams", "v:0"])
        .args(["-show_entries", "stream=nb_read_frames", "-of", "csv=p=0"])
        .arg(&out)
        .output();
    if let Ok(p) = probe
        && p.status.success()
    {
        assert_eq!(text(&p.stdout).trim(), "6");
    }
}
