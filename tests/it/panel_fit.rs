//! The side panel fits its width at the window sizes people use (1400x860, 1280x720), in
//! each mode: one planner with its path played back, compare mode with both paths, and
//! step-by-step mode on a cost map with its explanation shown.
//! Measured on the laid-out widgets (`egui_kittest`): no label of the panel runs past its
//! right edge, where it would be cut off.

use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::{By, NodeT, Queryable};
use flycrane::app::ui::PANEL_WIDTH;
use flycrane::app::{Viewer, ViewerState, ViewerUi};
use flycrane::planner::Algorithm;
use flycrane::scene::builtin;
use std::time::{Duration, Instant};

/// The viewer on Rescue, its runs finished and smoothed (both, with `compare`).
fn solved(compare: bool) -> Viewer {
    let scene = builtin::rescue().expect("the built-in scene loads");
    let mut state = ViewerState::new(scene, Algorithm::Trrt, 1).expect("valid ends");
    if compare {
        state.set_compare(true).expect("compare mode");
    }
    state.run();
    let started = Instant::now();
    while !state.runs().iter().all(|r| r.smoothed_path().is_some()) || state.playback().is_none() {
        state.update();
        assert!(
            started.elapsed() < Duration::from_secs(30),
            "no paths in 30 s"
        );
        std::thread::sleep(Duration::from_millis(5));
    }
    Viewer::new(state)
}

/// The viewer on the ridges cost map in step-by-step mode, two steps taken and explained.
fn stepping() -> Viewer {
    let path = crate::common::manifest_dir().join("scenes/ridges.toml");
    let scene = flycrane::kinds::load_any_file(&path).expect("scenes/ridges.toml loads");
    let mut viewer = Viewer::for_scene(scene, Algorithm::Trrt, 1).expect("valid ends");
    let state = viewer
        .state_mut::<flycrane::kinds::CostMapProblem>()
        .expect("a cost map");
    state.set_tracing(true);
    state.step(2);
    let started = Instant::now();
    while state.runs()[0].trace().is_none_or(|t| t.iteration != 2) {
        state.update();
        assert!(
            started.elapsed() < Duration::from_secs(30),
            "no trace in 30 s"
        );
        std::thread::sleep(Duration::from_millis(5));
    }
    viewer
}

/// The widgets of the panel that run past its right edge, with what they are and their right
/// edge; where a graphics adapter is, the window is pictured into `target/panel-fit/NAME.png`
/// to look at.
fn cut_off(
    viewer: Viewer,
    (width, height): (f32, f32),
    name: &str,
    open: &[&str],
) -> Vec<(String, f32)> {
    let mut h = Harness::builder()
        .with_size(egui::vec2(width, height))
        .build_ui_state(
            |ui, (view, viewer): &mut (ViewerUi, Viewer)| {
                view.show(ui, viewer, &[]);
            },
            (ViewerUi::default(), viewer),
        );
    h.run();
    h.run();
    // Each label clicked in turn (one starting `~` only scrolled to, so that what opened
    // above it comes into view).
    for label in open {
        let (name, click) = label
            .strip_prefix('~')
            .map_or((*label, true), |name| (name, false));
        h.get_by_label(name).scroll_to_me();
        h.run();
        if click {
            h.get_by_label(name).click_accesskit();
            h.run();
        }
    }
    if crate::common::gpu_or_skip().is_some() {
        let dir = crate::common::manifest_dir().join("target/panel-fit");
        std::fs::create_dir_all(&dir).expect("target/panel-fit can be made");
        let picture = h.render().expect("the window pictured");
        picture
            .save(dir.join(format!("{name}.png")))
            .expect("the picture written");
    }
    // Every widget with a place: labels, buttons, sliders, checkboxes (not the window's
    // own node nor the panels, which span it).
    let placed: Vec<(String, f64, f64)> = h
        .query_all(By::new().predicate(|n| !matches!(n.role(), Role::Window | Role::ScrollBar)))
        .filter_map(|n| {
            let a = n.accesskit_node();
            let b = a.bounding_box()?;
            let text = a.label().or(a.value()).unwrap_or_default();
            Some((format!("{:?} {text} at {b:?}", a.role()), b.x0, b.x1))
        })
        .filter(|(_, x0, x1)| x1 - x0 < 0.9 * f64::from(width))
        .collect();
    assert!(
        placed.len() > 30,
        "the panel has its widgets: {}",
        placed.len()
    );
    let edge = f64::from(PANEL_WIDTH);
    placed
        .into_iter()
        .filter(|(_, x0, x1)| *x0 < edge && *x1 > edge + 0.5)
        .map(|(what, _, x1)| (what, x1 as f32))
        .collect()
}

/// How a mode's viewer is made.
type Setup = fn() -> Viewer;

#[test]
fn the_panel_fits_at_1400_by_860_and_1280_by_720_in_every_mode() {
    let modes: [(&str, Setup, &[&str]); 4] = [
        ("one", || solved(false), &[]),
        ("compare", || solved(true), &[]),
        ("step", stepping, &[]),
        // The flight section open on a scheduled flight.
        (
            "flight",
            || solved(false),
            &[
                "Flight",
                "~Cost slice",
                "Schedule the flight",
                "~Cost slice",
            ],
        ),
    ];
    for (mode, viewer, open) in modes {
        for size in [(1400.0, 860.0), (1280.0, 720.0)] {
            let name = format!("{}x{}_{mode}", size.0, size.1);
            let over = cut_off(viewer(), size, &name, open);
            assert!(
                over.is_empty(),
                "at {size:?} ({mode}), past the panel's {PANEL_WIDTH} points: {over:?}"
            );
        }
    }
}
