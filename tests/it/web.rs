//! The browser viewer in headless Chromium (docs/web.md): `web/dist/` as
//! `scripts/build-web.sh` builds it, served on 127.0.0.1 and driven through chromedriver by
//! `tests/web/drive.py`, which records what the page reports; the checks are here. Skipped
//! where the site is not built or Chromium is missing, unless `FLYCRANE_REQUIRE_WEB=1`
//! (CI). `FLYCRANE_WEB_DIST` names another site folder.

use flycrane::kinds;
use flycrane::scene::load::DiskAssets;
use flycrane::web::{open_demo, query};
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// One browser at a time: two would share the machine's cores with each other's
/// software rasteriser.
static BROWSER: Mutex<()> = Mutex::new(());

/// The built site, or why there is none (a failure where it is required).
fn dist() -> Option<PathBuf> {
    let dir = std::env::var_os("FLYCRANE_WEB_DIST")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from("web/dist"));
    let tools = ["chromium", "chromedriver"].iter().all(|t| {
        Command::new("which")
            .arg(t)
            .output()
            .is_ok_and(|o| o.status.success())
    });
    if dir.join("flycrane_bg.wasm").is_file() && tools {
        return Some(dir);
    }
    crate::common::skip_unless_required(
        "FLYCRANE_REQUIRE_WEB",
        &format!(
            "no web build in {} or no chromium/chromedriver",
            dir.display()
        ),
        "chromium chromium-driver, and run scripts/build-web.sh",
    );
    None
}

/// What `drive.py` recorded of the page in `mode` at `query` (and the folder it wrote).
fn drive(dist: &Path, mode: &str, query: &str, extra: &[&str]) -> (Value, tempfile::TempDir) {
    let out = tempfile::tempdir().unwrap();
    let run = Command::new("python3")
        .arg("tests/web/drive.py")
        .arg("--dist")
        .arg(dist)
        .arg("--out")
        .arg(out.path())
        .args(["--mode", mode, "--query", query])
        .args(extra)
        .output()
        .expect("python3 runs");
    let text = std::fs::read_to_string(out.path().join("result.json")).unwrap_or_default();
    let result: Value = serde_json::from_str(&text).unwrap_or(Value::Null);
    assert!(
        run.status.success() && result["harness_ok"] == true,
        "drive.py failed: {}\n{}\n{result:#}",
        run.status,
        String::from_utf8_lossy(&run.stderr)
    );
    assert_eq!(
        result["errors"],
        serde_json::json!([]),
        "errors reached the page's console"
    );
    (result, out)
}

/// How many colours the picture at `png` has (a blank one has one).
fn colours(png: &Path) -> usize {
    let picture = image::open(png).unwrap_or_else(|e| panic!("{}: {e}", png.display()));
    let mut colours: Vec<[u8; 4]> = picture.to_rgba8().pixels().map(|p| p.0).collect();
    colours.sort_unstable();
    colours.dedup();
    colours.len()
}

/// The summary of the desktop viewer on the demo `q` names, run until every planner stopped.
fn desktop_summary(q: &str) -> Value {
    let demo = query::parse(q).expect("the address");
    let mut viewer = open_demo(&demo).expect("the demo opens");
    viewer.run();
    let started = Instant::now();
    loop {
        viewer.update();
        let summary = viewer.open().summary();
        let runs = summary["runs"].as_array().cloned().unwrap_or_default();
        if runs.iter().all(|r| !r["finished"].is_null()) {
            return summary;
        }
        assert!(started.elapsed() < Duration::from_secs(120), "{summary}");
        std::thread::sleep(Duration::from_millis(2));
    }
}

#[test]
fn the_page_grows_the_desktop_s_trees_for_the_same_seeds() {
    let Some(dist) = dist() else { return };
    let _one = BROWSER.lock().unwrap_or_else(|e| e.into_inner());
    for q in [
        "?scene=ridges&planner=rrtstar&seed=3&max_expansions=3000",
        "?scene=narrow_valley&planner=trrt&seed=2",
        "?scene=ridges&planner=trrt&seed=5&compare=1",
        "?scene=rescue&planner=trrt&seed=1",
    ] {
        // A FlyCrane tree's coordinates come out of sin, cos, atan2 and acos, which the
        // browser takes from Rust's libm and the desktop from the C library: here the same
        // nodes and expansions, but not the same bits (the fingerprint differs; docs/web.md).
        let keys: &[&str] = if q.contains("rescue") {
            &["planner", "nodes", "expansions", "finished"]
        } else {
            &["planner", "nodes", "expansions", "fingerprint", "finished"]
        };
        let (page, _out) = drive(&dist, "determinism", q, &[]);
        assert_eq!(page["all_finished"], true, "{q}: {page:#}");
        let (page, desktop) = (&page["final"], desktop_summary(q));
        let runs = |s: &Value| s["runs"].as_array().cloned().unwrap_or_default();
        assert_eq!(runs(page).len(), runs(&desktop).len(), "{q}");
        for (p, d) in runs(page).iter().zip(runs(&desktop)) {
            for &key in keys {
                assert_eq!(p[key], d[key], "{q}: {key} differs\npage {p}\ndesktop {d}");
            }
        }
        println!(
            "{q}: page's first frame {} ms after load, {} nodes",
            page["first_frame_ms"],
            runs(page)[0]["nodes"]
        );
    }
}

#[test]
fn the_page_answers_step_run_the_t_rate_slider_and_a_dropped_scene() {
    let Some(dist) = dist() else { return };
    let _one = BROWSER.lock().unwrap_or_else(|e| e.into_inner());
    let bad = "tests/fixtures/bad/costmap_hill_sigma_zero.toml";
    let q = "?scene=ridges&planner=trrtstar&seed=3&max_time_s=300&planner_first=0";
    let (r, out) = drive(&dist, "interactive", q, &["--open-scene", bad]);
    assert_eq!(r["grew"], true, "the tree never grew: {r:#}");
    let statuses = r["statuses"].as_array().cloned().unwrap_or_default();
    let in_phase = |phase: &str| -> Vec<Value> {
        statuses
            .iter()
            .filter(|s| s["phase"] == phase)
            .map(|s| s["status"]["runs"][0].clone())
            .collect()
    };
    // Step pauses after one more expansion: the counts then stand still.
    assert_eq!(r["step_clicked"], true);
    let paused = in_phase("paused");
    assert!(
        !paused.is_empty() && paused.iter().all(|s| s["running"] == false),
        "{paused:?}"
    );
    assert!(
        paused.windows(2).all(|w| w[0]["nodes"] == w[1]["nodes"]),
        "{paused:?}"
    );
    // Run: N rises again.
    assert_eq!(r["run_clicked"], true);
    let run = in_phase("run");
    let n = |s: &Value| s["nodes"].as_u64().unwrap_or(0);
    assert!(
        run.len() >= 2 && n(&run[run.len() - 1]) > n(&run[0]),
        "N did not rise after Run: {run:?}"
    );
    assert!(n(&run[0]) >= n(&paused[paused.len() - 1]));
    // The slider moved T_rate.
    assert_eq!(r["slider_dragged"], true);
    let rate = |p: &Value| p["temperature_rate"].as_f64();
    let (before, after) = (
        rate(&r["phases"]["slider_before"]),
        rate(&r["phases"]["slider_after"]),
    );
    assert!(
        before.is_some() && after.is_some() && before != after,
        "{before:?} {after:?}"
    );
    // A malformed scene file handed over by the page: the desktop's message, the scene kept.
    let text = std::fs::read_to_string(bad).unwrap();
    let name = Path::new(bad).file_name().unwrap().to_str().unwrap();
    let assets = DiskAssets {
        dir: Default::default(),
    };
    let stem = name.trim_end_matches(".toml");
    let Err(expected) = kinds::load_any_str(&text, name, Some(stem), &assets) else {
        panic!("the fixture {bad} loads");
    };
    let expected = expected.to_string();
    let opened = &r["opened"]["status"];
    assert_eq!(
        opened["error"].as_str(),
        Some(expected.as_str()),
        "{opened}"
    );
    assert_eq!(opened["scene"], "Ridges");
    // The picture: the canvas drew a scene, not one colour, through WebGL2 (this browser
    // has no WebGPU without --enable-unsafe-webgpu).
    let colours = colours(&out.path().join("screenshot.png"));
    assert!(colours > 200, "{colours} colours");
    let adapter = r["final"]["adapter"].as_str().unwrap_or_default();
    assert!(adapter.contains(", Gl"), "not WebGL2: {adapter}");
    println!(
        "frames/s while planning {}, first frame {} ms after load",
        r["fps_while_planning"], r["load_to_first_frame_ms"]
    );
}

#[test]
fn the_page_computes_a_flycrane_cost_slice_between_frames() {
    let Some(dist) = dist() else { return };
    let _one = BROWSER.lock().unwrap_or_else(|e| e.into_inner());
    let (r, _out) = drive(&dist, "slice", "?scene=rescue&run=0", &[]);
    assert_eq!(r["slice_clicked"], true, "no Cost slice section: {r:#}");
    let label = r["slice_label"].as_str().unwrap_or_default();
    assert!(
        label.starts_with("256 × 256 cells, "),
        "no slice shown: {r:#}"
    );
    assert_eq!(r["final"]["scene"], "Rescue");
    println!("{label}, shown {} s after the click", r["slice_wait_s"]);
}

#[test]
fn the_page_draws_through_webgpu_and_downloads_a_screenshot_and_its_path() {
    let Some(dist) = dist() else { return };
    let _one = BROWSER.lock().unwrap_or_else(|e| e.into_inner());
    let q = "?scene=ridges&planner=trrt&seed=3";
    let (r, out) = drive(&dist, "downloads", q, &["--webgpu"]);
    let status = &r["final"];
    let adapter = status["adapter"].as_str().unwrap_or_default();
    assert!(adapter.contains("BrowserWebGpu"), "not WebGPU: {adapter}");
    // The screenshot went the browser's way: read back from WebGPU after the frame, then
    // downloaded as a PNG of the page's canvas.
    let shot = &r["screenshot_download"];
    let file = shot["file"]
        .as_str()
        .unwrap_or_else(|| panic!("no screenshot: {r:#}"));
    let colours = colours(&out.path().join("downloads").join(file));
    assert!(colours > 200, "{colours} colours");
    // The path: the desktop's path file, as a download.
    let path = out.path().join("downloads/path.json");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|_| panic!("no path.json: {r:#}"));
    let report: Value = serde_json::from_str(&text).expect("the path file is JSON");
    assert_eq!(report["seed"], 3);
    assert_eq!(report["solved"], true, "{report}");
    assert!(report["waypoints"].as_array().is_some_and(|w| w.len() >= 2));
    // Each noted in the side panel.
    let notes = r["notes"].as_array().cloned().unwrap_or_default();
    assert!(
        shot["noted"] == true && r["path_download"]["noted"] == true,
        "{notes:?}"
    );
    println!("{adapter}: {notes:?}");
}
