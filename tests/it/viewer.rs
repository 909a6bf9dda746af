//! The desktop viewer as a user meets it: its egui controls driven through `egui_kittest`
//! with no window (the sliders reach the running planner; run, pause, step and reset drive
//! the worker), the refusal without a display, and the real window under Xvfb through the
//! binary (`view --frames N --screenshot OUT.png`), whose picture must show the side panel and
//! the scene. The Xvfb tests are skipped where `xvfb-run` or a graphics adapter is missing,
//! unless `FLYCRANE_REQUIRE_XVFB=1` or `FLYCRANE_REQUIRE_GPU=1` (CI sets both).

use crate::common;

use common::flycrane;
use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use flycrane::app::{FlyCranePanels, Viewer, ViewerState, ViewerUi};
use flycrane::kinds::{CostMapProblem, FlyCraneProblem};
use flycrane::planner::Algorithm;
use flycrane::scene::builtin;
use flycrane::views::Drawn;
use std::time::{Duration, Instant};

type App = (ViewerUi, Viewer);

fn app() -> App {
    let scene = builtin::rescue().expect("the built-in scene loads");
    let state = ViewerState::new(scene, Algorithm::Trrt, 1).expect("its start and goal are valid");
    (ViewerUi::default(), Viewer::new(state))
}

/// The FlyCrane state of the viewer (every test here opens FlyCrane scenes).
fn fc(viewer: &Viewer) -> &ViewerState<FlyCraneProblem> {
    viewer.state::<FlyCraneProblem>().expect("a FlyCrane scene")
}

fn fc_mut(viewer: &mut Viewer) -> &mut ViewerState<FlyCraneProblem> {
    viewer
        .state_mut::<FlyCraneProblem>()
        .expect("a FlyCrane scene")
}

fn into_fc(app: App) -> ViewerState<FlyCraneProblem> {
    app.1
        .into_state::<FlyCraneProblem>()
        .expect("a FlyCrane scene")
}

fn harness(app: App) -> Harness<'static, App> {
    let mut h = Harness::builder()
        .with_size(egui::vec2(320.0, 1100.0))
        .build_ui_state(
            |ui, (view, state): &mut App| {
                view.controls_ui(ui, state);
            },
            app,
        );
    h.run();
    h
}

/// Takes the worker's reports until `done` holds (20 s at most).
fn wait_for(
    state: &mut ViewerState<FlyCraneProblem>,
    what: &str,
    done: impl Fn(&ViewerState<FlyCraneProblem>) -> bool,
) {
    let start = Instant::now();
    loop {
        state.update();
        if done(state) {
            return;
        }
        assert!(
            start.elapsed() < Duration::from_secs(20),
            "waited 20 s for {what}"
        );
        std::thread::sleep(Duration::from_millis(5));
    }
}

fn expansions(state: &ViewerState<FlyCraneProblem>) -> u64 {
    state.status().map_or(0, |s| s.expansions)
}

fn nodes(state: &ViewerState<FlyCraneProblem>) -> usize {
    state.status().map_or(0, |s| s.nodes)
}

#[test]
fn moving_the_t_rate_slider_changes_the_running_planners_parameter() {
    // The Puzzle scene, which keeps the planner busy for seconds (Rescue is solved in
    // milliseconds, and a finished planner takes no more steps).
    let scene = flycrane::scene::load_file(&common::manifest_dir().join("scenes/puzzle.toml"))
        .expect("scenes/puzzle.toml loads");
    let state = ViewerState::new(scene, Algorithm::Trrt, 1).expect("valid start and goal");
    let mut h = harness((ViewerUi::default(), Viewer::new(state)));
    fc_mut(&mut h.state_mut().1).run();
    wait_for(fc_mut(&mut h.state_mut().1), "the planner to run", |s| {
        expansions(s) > 0 && s.is_running()
    });
    h.get_by_role_and_label(Role::Slider, "T_rate temperature rate")
        .set_value_accesskit(3.5);
    h.run();
    h.get_by_role_and_label(Role::Slider, "ρ refinement ratio")
        .set_value_accesskit(0.4);
    h.run();
    let mut state = into_fc(h.into_state());
    assert_eq!(state.settings().params.temperature_rate, 3.5);
    assert!(state.finished().is_none(), "still searching");
    // The worker applies commands in order: a step after the change sees it.
    let before = expansions(&state);
    state.step(1);
    wait_for(&mut state, "the step", |s| expansions(s) > before);
    let planner = state
        .into_planner()
        .expect("the worker hands its planner back");
    assert_eq!(planner.params().temperature_rate, 3.5);
    assert_eq!(planner.params().refinement_ratio, 0.4);
}

#[test]
fn run_pause_step_and_reset_drive_the_worker() {
    let mut h = harness(app());
    let roots = fc(&h.state().1).nodes_drawn();
    assert_eq!(roots, 2, "two trees, each with its root");

    h.get_by_label("Step").click();
    h.run();
    wait_for(fc_mut(&mut h.state_mut().1), "one expansion", |s| {
        expansions(s) == 1
    });
    std::thread::sleep(Duration::from_millis(100));
    let state = fc_mut(&mut h.state_mut().1);
    state.update();
    assert_eq!(expansions(state), 1, "Step makes exactly one expansion");
    assert_eq!(state.nodes_drawn(), nodes(state), "every node drawn");
    assert!(
        nodes(state) <= roots + 2,
        "one expansion adds a node or two"
    );
    let after_one = nodes(state);

    h.get_by_label("Step ×100").click();
    h.run();
    wait_for(fc_mut(&mut h.state_mut().1), "100 more", |s| {
        expansions(s) == 101 || s.finished().is_some()
    });
    std::thread::sleep(Duration::from_millis(100));
    let state = fc_mut(&mut h.state_mut().1);
    state.update();
    assert!(expansions(state) <= 101, "no more than asked for");
    assert!(!state.is_running(), "paused after the steps");
    assert!(nodes(state) > after_one);
    assert_eq!(state.nodes_drawn(), nodes(state));
    assert_eq!(
        state.tree().segments().len(),
        nodes(state) - roots,
        "one segment per non-root node"
    );

    h.get_by_label("Run").click();
    h.run();
    wait_for(fc_mut(&mut h.state_mut().1), "running", |s| {
        expansions(s) > 300 || s.finished().is_some()
    });
    h.run();
    if fc(&h.state().1).finished().is_none() {
        h.get_by_label("Pause").click();
        h.run();
        wait_for(fc_mut(&mut h.state_mut().1), "the pause", |s| {
            !s.is_running()
        });
        let paused_at = expansions(fc(&h.state().1));
        std::thread::sleep(Duration::from_millis(150));
        fc_mut(&mut h.state_mut().1).update();
        assert_eq!(
            expansions(fc(&h.state().1)),
            paused_at,
            "no expansion while paused"
        );
    }
    let stats = fc(&h.state().1).stats();
    assert!(stats.expansions_per_s > 0.0 && stats.elapsed_s > 0.0);

    h.get_by_label("Reset").click();
    h.run();
    let state = fc(&h.state().1);
    assert_eq!(state.nodes_drawn(), roots);
    assert!(state.tree().segments().is_empty());
    assert!(state.status().is_none() && state.path().is_none());
}

#[test]
fn choosing_rrt_resets_onto_a_new_planner() {
    let mut h = harness(app());
    h.get_by_label("Step ×100").click();
    h.run();
    wait_for(fc_mut(&mut h.state_mut().1), "100 expansions", |s| {
        expansions(s) == 100 || s.finished().is_some()
    });
    h.get_by_label("RRT").click();
    h.run();
    let state = into_fc(h.into_state());
    assert_eq!(state.algorithm(), Algorithm::Rrt);
    assert_eq!(state.nodes_drawn(), 2);
    let planner = state.into_planner().expect("the planner");
    assert_eq!(planner.expansions(), 0);
}

#[test]
fn a_solution_is_drawn_and_played_back() {
    let mut state = into_fc(app());
    state.run();
    wait_for(&mut state, "a path", |s| s.finished().is_some());
    assert!(
        state.path().is_some_and(|p| p.len() >= 2),
        "Rescue is solved"
    );
    wait_for(&mut state, "the smoothed path", |s| {
        s.smoothed_path().is_some()
    });
    let (raw, smoothed) = (
        state.raw_path().expect("raw").to_vec(),
        state.smoothed_path().expect("smoothed").to_vec(),
    );
    assert!(smoothed.len() <= raw.len());
    assert_eq!(
        state.path(),
        Some(&smoothed[..]),
        "the smoothed path is shown"
    );
    state.set_show_smoothed(false);
    assert_eq!(state.path(), Some(&raw[..]));
    state.set_show_smoothed(true);
    let profile = &state.playback().expect("a playback").profile;
    assert_eq!(profile.len(), flycrane::app::state::PROFILE_STEPS);
    assert!(
        profile
            .iter()
            .all(|p| p.cost.is_some() && p.ranges.is_some()),
        "a valid path is feasible all along"
    );
    assert!(!state.temperature_history().is_empty());
    let mut h = harness((ViewerUi::default(), Viewer::new(state)));
    h.get_by_label("Plots");
    h.get_by_role_and_label(Role::Slider, "along the path")
        .set_value_accesskit(0.0);
    h.run();
    let start = fc(&h.state().1).scene().start;
    let shown = fc(&h.state().1).shown_configuration();
    assert!(
        (shown.position - start.position).norm() < 1e-9,
        "at the path's start"
    );
    h.get_by_label("Play").click();
    h.run();
    let state = fc_mut(&mut h.state_mut().1);
    state.advance_playback(1.0);
    let p = state.playback().expect("a playback");
    assert!(
        (p.fraction - 1.0 / flycrane::app::state::PLAYBACK_S).abs() < 1e-9 && p.playing,
        "after 1 s of playing: fraction {}, playing {}",
        p.fraction,
        p.playing
    );
    state.advance_playback(100.0);
    let p = state.playback().expect("a playback");
    assert!(p.fraction == 1.0 && !p.playing, "stops at the end");
    let goal = state.scene().goal;
    assert!((state.shown_configuration().position - goal.position).norm() < 1e-6);
    // The bars are there for every cable and robot.
    for name in ["cable 1", "cable 6", "robot 3"] {
        h.get_by_label(name);
    }
    // Beneath the path the tree is faint and thin; the panel's "tree" row changes that.
    let full = |h: &Harness<'static, App>| {
        let frame = fc(&h.state().1).frame(600, true);
        (
            frame.tree.alpha,
            frame.tree.width_px,
            frame.tree.segments.len(),
        )
    };
    let (alpha, faint_width, segments) = full(&h);
    assert!(alpha < 1.0 && segments > 0, "faint beneath the path");
    h.get_by_label("full").click_accesskit();
    h.run();
    let (alpha, width, _) = full(&h);
    assert!(alpha == 1.0 && width > faint_width, "full when asked");
    h.get_by_label("hidden").click_accesskit();
    h.run();
    assert_eq!(full(&h).2, 0, "hidden when asked");
}

#[test]
fn the_flight_section_schedules_the_path_and_plays_it_in_time() {
    let mut state = into_fc(app());
    state.run();
    wait_for(&mut state, "the smoothed path", |s| {
        s.smoothed_path().is_some()
    });
    let mut h = harness((ViewerUi::default(), Viewer::new(state)));
    h.get_by_label("Flight").click_accesskit();
    h.run();
    h.get_by_label("Schedule the flight").click_accesskit();
    h.run();
    let panel = |h: &Harness<'static, App>| {
        let p = h
            .state()
            .0
            .extra::<FlyCranePanels>()
            .expect("the FlyCrane's sections");
        (p.flight.t, p.flight.playing)
    };
    assert_eq!(panel(&h), (0.0, false));
    let start = fc(&h.state().1).scene().start;
    let shown = fc(&h.state().1).shown_configuration();
    assert!(
        (shown.position - start.position).norm() < 1e-9,
        "at the flight's start"
    );
    h.get_by_label("Fly").click_accesskit();
    for _ in 0..5 {
        h.step();
    }
    let (t, playing) = panel(&h);
    assert!(playing && t > 0.0, "the flight plays: t {t}");
    // The crane is drawn where the flight has it, off the start.
    let moved = fc(&h.state().1).shown_configuration();
    assert!((moved.position - start.position).norm() > 0.0);
    h.get_by_role_and_label(Role::Slider, "t flight time (s)")
        .set_value_accesskit(1e6);
    h.run();
    h.get_by_label_contains("binding: ");
    let goal = fc(&h.state().1).scene().goal;
    let end = fc(&h.state().1).shown_configuration();
    assert!(
        (end.position - goal.position).norm() < 1e-6,
        "at the flight's end"
    );
}

#[test]
fn the_tree_is_drawn_full_until_a_path_exists() {
    let mut state = into_fc(app());
    state.step(20);
    wait_for(&mut state, "a few nodes", |s| nodes(s) > 2);
    let frame = state.frame(600, true);
    assert_eq!(frame.tree.alpha, 1.0, "no path yet: the tree in full");
    assert!(!frame.tree.segments.is_empty());
}

#[test]
fn a_parameter_fixed_at_creation_waits_for_the_reset() {
    let mut h = harness(app());
    h.get_by_role_and_label(Role::Slider, "T_init initial temperature (at reset)")
        .set_value_accesskit(1e-3);
    h.run();
    let mut state = into_fc(h.into_state());
    assert!(state.notice.as_deref().is_some_and(|n| n.contains("reset")));
    state.reset().expect("a new planner");
    let planner = state.into_planner().expect("the planner");
    let t_init = planner.params().initial_temperature;
    assert!((t_init - 1e-3).abs() < 1e-12, "{t_init}");
}

#[test]
fn a_bad_scene_file_shows_its_error_and_keeps_the_scene() {
    let mut h = harness(app());
    let bad = common::manifest_dir().join("tests/fixtures/bad/bounds_position_min_above_max.toml");
    h.get_by_role_and_label(Role::TextInput, "file").focus();
    h.run();
    h.get_by_role_and_label(Role::TextInput, "file")
        .type_text(&bad.to_string_lossy());
    h.run();
    h.get_by_label("Open").click();
    h.run();
    assert_eq!(fc(&h.state().1).scene().name, "Rescue", "the scene is kept");
    let error = h.state().0.scene.error.clone().expect("an error is shown");
    assert!(
        error.contains("bounds_position_min_above_max.toml"),
        "{error}"
    );
    h.get_by_label_contains("bounds_position_min_above_max.toml");
    // The planner still works on the scene kept.
    h.get_by_label("Step").click();
    h.run();
    wait_for(fc_mut(&mut h.state_mut().1), "a step", |s| {
        expansions(s) == 1
    });

    let good = common::manifest_dir().join("scenes/slot.toml");
    h.state_mut().0.scene.path = good.to_string_lossy().into_owned();
    h.run();
    h.get_by_label("Open").click();
    h.run();
    let (view, state) = h.state();
    let state = fc(state);
    assert!(view.scene.error.is_none());
    assert!(
        state.scene().source.ends_with("slot.toml"),
        "{}",
        state.scene().source
    );
    assert_eq!(expansions(state), 0, "a new planner");
}

#[test]
fn compare_mode_runs_rrt_beside_t_rrt_on_the_same_seed() {
    let mut h = harness(app());
    h.get_by_label("compare").click();
    h.run();
    {
        let state = fc(&h.state().1);
        assert!(state.is_comparing());
        let algorithms: Vec<&str> = state.runs().iter().map(|r| r.algorithm().name()).collect();
        assert_eq!(algorithms, ["rrt", "trrt"]);
        assert_ne!(
            state.runs()[0].tree().lines(1.0).id,
            state.runs()[1].tree().lines(1.0).id,
            "each view's tree has its own buffer id"
        );
    }
    // One Step drives both planners.
    h.get_by_label("Step").click();
    h.run();
    wait_for(fc_mut(&mut h.state_mut().1), "a step of each", |s| {
        s.runs()
            .iter()
            .all(|r| r.status().is_some_and(|st| st.expansions == 1))
    });
    fc_mut(&mut h.state_mut().1).run();
    wait_for(
        fc_mut(&mut h.state_mut().1),
        "both paths and metrics",
        |s| s.runs().iter().all(|r| r.metrics().is_some()),
    );
    h.run();
    // The stats, a table per run under its planner, with the paths' costs.
    assert!(
        h.get_all_by_label("RRT").count() >= 2,
        "a table's heading and the planner choice"
    );
    assert!(h.get_all_by_label("T-RRT").count() >= 2);
    assert_eq!(h.get_all_by_label("MW").count(), 2, "each run's MW");
    let state = fc(&h.state().1);
    let work: Vec<f64> = state
        .runs()
        .iter()
        .map(|r| r.metrics().expect("metrics").mechanical_work)
        .collect();
    assert!(work.iter().all(|w| w.is_finite() && *w > 0.0), "{work:?}");
    // One colour scale over both trees, spanning each tree's own costs.
    let (a, b) = (state.runs()[0].tree(), state.runs()[1].tree());
    assert_eq!(a.scale(), b.scale());
    let shared = a.scale().expect("a scale");
    for t in [a, b] {
        let own = t.own_scale().expect("its own");
        assert!(shared.ln_low <= own.ln_low && shared.ln_high >= own.ln_high);
    }
    // Two frames, one per run, each drawing its own path.
    for k in 0..2 {
        let frame = state.frame_of(k, 400, true);
        assert_eq!(frame.tree.id, state.runs()[k].tree().lines(1.0).id);
        assert!(frame.lines.iter().any(|b| b.label == "path"));
    }
    // Back to one planner.
    let state = fc_mut(&mut h.state_mut().1);
    state.set_compare(false).expect("valid ends");
    assert_eq!(state.runs().len(), 1);
    assert_eq!(state.runs()[0].algorithm(), Algorithm::Trrt);
}

#[test]
fn editing_the_start_shows_its_violations_turns_the_ghost_red_and_applies_at_reset() {
    use flycrane::app::End;
    use flycrane::render::palette::INVALID_GHOST;
    let mut h = harness(app());
    h.get_by_label("Start and goal").click();
    h.run();
    assert_eq!(h.get_all_by_label("valid").count(), 2, "both ends valid");
    // The start moved into the ground: invalid, said in red, drawn red.
    let state = fc_mut(&mut h.state_mut().1);
    let mut q = state.scene().start;
    q.position.z = -1.0;
    state.set_end(End::Start, q);
    assert!(!state.end_violations(End::Start).is_empty());
    let violation = state.end_violations(End::Start)[0].clone();
    h.run();
    h.get_by_label(&violation);
    assert_eq!(
        h.get_all_by_label("valid").count(),
        1,
        "the goal stays valid"
    );
    let red =
        flycrane::render::colormap::srgb8(INVALID_GHOST, flycrane::render::palette::GHOST_ALPHA);
    let frame = fc(&h.state().1).frame(300, false);
    assert!(
        frame.meshes.iter().any(|m| m.color == red),
        "the start's ghost is red"
    );
    // A reset refuses the invalid start and keeps the planner.
    h.get_by_label("Reset").click();
    h.run();
    let notice = fc(&h.state().1).notice.clone().unwrap_or_default();
    assert!(notice.contains("start"), "{notice}");
    // Back to the scene's start, then to a configuration along the solution.
    h.get_all_by_label("scene's")
        .next()
        .expect("the start's button")
        .click();
    h.run();
    assert!(fc(&h.state().1).end_violations(End::Start).is_empty());
    fc_mut(&mut h.state_mut().1).run();
    wait_for(fc_mut(&mut h.state_mut().1), "a path", |s| {
        s.playback().is_some()
    });
    h.run();
    fc_mut(&mut h.state_mut().1).set_playback(0.5);
    h.get_all_by_label("use playback configuration")
        .next()
        .expect("the start's button")
        .click();
    h.run();
    let state = fc_mut(&mut h.state_mut().1);
    let shown = state.shown_configuration();
    assert_eq!(state.end(End::Start).position, shown.position);
    assert!(
        state.end_violations(End::Start).is_empty(),
        "a path's point is valid"
    );
    state.reset().expect("a valid start");
    let planner = into_fc(h.into_state()).into_planner().expect("the planner");
    let root = &planner.trees()[0].nodes()[0].state;
    assert!(
        (root.position - shown.position).norm() < 1e-12,
        "planned from it"
    );
}

#[test]
fn view_without_a_display_exits_2_and_suggests_render() {
    for args in [&["view"][..], &["view", "scenes/open.toml"][..], &[][..]] {
        let out = flycrane()
            .args(args)
            .env_remove("DISPLAY")
            .env_remove("WAYLAND_DISPLAY")
            .output()
            .expect("flycrane runs");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
        assert!(
            stderr.contains("no display")
                && stderr.contains("DISPLAY")
                && stderr.contains("--render OUT.png"),
            "{args:?}: {stderr}"
        );
        assert!(!stderr.contains("panicked"), "{stderr}");
    }
}

#[test]
fn screenshot_needs_frames() {
    let out = flycrane()
        .args(["view", "--screenshot", "x.png"])
        .output()
        .expect("flycrane runs");
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--frames"));
}

fn has_xvfb() -> bool {
    std::process::Command::new("sh")
        .args(["-c", "command -v xvfb-run"])
        .output()
        .is_ok_and(|o| o.status.success())
}

/// Whether a window test must be skipped: `xvfb-run` is missing or there is no graphics
/// adapter (failures instead where `FLYCRANE_REQUIRE_XVFB=1` or `FLYCRANE_REQUIRE_GPU=1`).
fn skipped_without_a_window() -> bool {
    if !has_xvfb() {
        common::skip_unless_required(
            "FLYCRANE_REQUIRE_XVFB",
            "xvfb-run is not installed",
            "xvfb xauth",
        );
        return true;
    }
    common::gpu_or_skip().is_none()
}

/// The line the window prints on closing, out of its standard error.
fn exit_line(stderr: &str) -> &str {
    stderr
        .lines()
        .find(|l| l.starts_with("window closed after"))
        .unwrap_or_else(|| panic!("no exit line in {stderr}"))
}

/// Asserts that both median frame times in the exit `line` are a number of milliseconds or
/// "not measured" (never a bare "-").
fn assert_medians_in_words(line: &str) {
    let (_, medians) = line
        .split_once("median frame ")
        .unwrap_or_else(|| panic!("no median frame in {line}"));
    let medians = medians.split("; ").next().unwrap_or(medians);
    let (planning, stopped) = medians
        .split_once(", ")
        .unwrap_or_else(|| panic!("two medians in {line}"));
    for (median, when) in [
        (planning, " while planning"),
        (stopped, " with the planner stopped"),
    ] {
        let value = median
            .strip_suffix(when)
            .unwrap_or_else(|| panic!("{when:?} after the median in {line}"));
        let ms = value
            .strip_suffix(" ms")
            .is_some_and(|v| v.parse::<f64>().is_ok());
        assert!(ms || value == "not measured", "median {value:?}: {line}");
    }
}

/// Runs `flycrane ARGS` under Xvfb on a `screen`-sized display; asserts exit 0 and returns
/// its standard error.
fn window(screen: &str, args: &[&str]) -> String {
    let runtime = tempfile::tempdir().expect("a runtime folder");
    let out = std::process::Command::new("xvfb-run")
        .args(["-a", "-s", &format!("-screen 0 {screen}x24")])
        .arg(assert_cmd::cargo::cargo_bin("flycrane"))
        .args(args)
        .env("XDG_RUNTIME_DIR", runtime.path())
        .current_dir(common::manifest_dir())
        .output()
        .expect("xvfb-run runs");
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(out.status.code(), Some(0), "{stderr}");
    stderr
}

#[test]
fn the_window_runs_under_xvfb_and_its_screenshot_shows_the_panel_and_the_scene() {
    if skipped_without_a_window() {
        return;
    }
    let dir = tempfile::tempdir().expect("a temporary folder");
    let shot = dir.path().join("smoke.png");
    let shot_arg = shot.to_string_lossy();
    let stderr = window(
        "1280x800",
        &["view", "--frames", "40", "--screenshot", &shot_arg],
    );
    assert!(stderr.contains("window closed after 40 frames"), "{stderr}");
    // The tree reached the GPU by appending (one write per frame at most), every node drawn
    // (Rescue is solved within the 40 frames: the numbers are final).
    let number_before = |word: &str| -> u64 {
        let at = stderr
            .find(word)
            .unwrap_or_else(|| panic!("{word} in {stderr}"));
        let digits: String = stderr[..at]
            .trim_end()
            .chars()
            .rev()
            .take_while(char::is_ascii_digit)
            .collect::<Vec<_>>()
            .into_iter()
            .rev()
            .collect();
        digits
            .parse()
            .unwrap_or_else(|_| panic!("a number before {word}: {stderr}"))
    };
    let (nodes, segments, writes) = (
        number_before(" nodes,"),
        number_before(" segments in"),
        number_before(" writes,"),
    );
    assert_eq!(
        segments + 2,
        nodes,
        "one segment per node but the two roots: {stderr}"
    );
    assert!(
        (1..=40).contains(&writes),
        "appended, not re-uploaded: {stderr}"
    );
    let image = image::open(&shot)
        .expect("the screenshot is a PNG")
        .to_rgba8();
    assert_eq!(image.dimensions(), (1280, 720), "the window's size");
    let (w, h) = image.dimensions();
    let panel_px = (flycrane::app::ui::PANEL_WIDTH as u32).min(w / 2);
    // The side panel: egui's dark theme, with text on it.
    let region = |x0: u32, x1: u32| -> Vec<[u8; 3]> {
        (0..h)
            .flat_map(|y| (x0..x1).map(move |x| (x, y)))
            .map(|(x, y)| {
                let p = image.get_pixel(x, y).0;
                [p[0], p[1], p[2]]
            })
            .collect()
    };
    let luma = |p: &[u8; 3]| (p[0] as u32 * 3 + p[1] as u32 * 6 + p[2] as u32) / 10;
    let panel = region(0, panel_px - 10);
    let dark = panel.iter().filter(|p| luma(p) < 60).count() as f64 / panel.len() as f64;
    let bright = panel.iter().filter(|p| luma(p) > 150).count();
    assert!(dark > 0.7, "the side panel is dark: {dark}");
    assert!(
        bright > 200,
        "the side panel has text: {bright} bright pixels"
    );
    // The 3-D view: mostly sky, with the scene in it.
    let view = region(panel_px + 10, w);
    let sky = [206u8, 219, 235];
    let near = |p: &[u8; 3], c: [u8; 3]| p.iter().zip(c).all(|(a, b)| a.abs_diff(b) <= 12);
    let sky_share = view.iter().filter(|p| near(p, sky)).count() as f64 / view.len() as f64;
    assert!(
        (0.2..0.95).contains(&sky_share),
        "the 3-D view shows the sky and the scene: sky {sky_share}"
    );
    let orange = view
        .iter()
        .filter(|p| p[0] > 150 && p[2] < 90 && p[1] < 200)
        .count();
    eprintln!("sky {sky_share:.2}, dark panel {dark:.2}, orange-ish {orange}");
}

/// `view` on the walled-off fixture with `extra` flags, its planners stopped at 300
/// expansions, for 12 frames of an 800 × 560 window under Xvfb; its standard error.
fn walled_off_300(extra: &[&str]) -> String {
    let mut args = vec![
        "view",
        "tests/fixtures/walled_off.toml",
        "--iterations",
        "300",
        "--frames",
        "12",
        "--width",
        "800",
        "--height",
        "560",
    ];
    args.extend_from_slice(extra);
    window("1024x700", &args)
}

/// `--iterations` stops the window's planner at that many expansions (how the README times
/// frames with a 50,000-node tree), and the exit line gives the median frame times.
#[test]
fn the_window_stops_its_planner_at_iterations_and_reports_frame_times() {
    if skipped_without_a_window() {
        return;
    }
    let stderr = walled_off_300(&[]);
    assert!(stderr.contains("X 300 expansions"), "{stderr}");
    assert!(
        stderr.contains(" ms with the planner stopped"),
        "frames were drawn after the limit: {stderr}"
    );
    assert_medians_in_words(exit_line(&stderr));
    // With the planner stopped and the camera still, frames reuse the tree's layer.
    let reused = exit_line(&stderr)
        .split("reused ")
        .nth(1)
        .and_then(|r| r.split(',').next())
        .and_then(|n| n.parse::<u64>().ok());
    assert!(
        reused.is_some_and(|n| n > 0),
        "the layer was never reused: {stderr}"
    );
}

/// `--camera orbit` turns the window's camera every frame: each frame then draws the tree's
/// layer whole (the smoke test of the scripted orbit that times a moving camera).
#[test]
fn a_scripted_orbit_moves_the_camera_every_frame() {
    if skipped_without_a_window() {
        return;
    }
    let stderr = walled_off_300(&["--camera", "orbit"]);
    let line = exit_line(&stderr);
    let whole = line
        .split("drawn whole ")
        .nth(1)
        .and_then(|r| r.split(' ').next())
        .and_then(|n| n.parse::<u64>().ok())
        .unwrap_or(0);
    let frames = line
        .split("after ")
        .nth(1)
        .and_then(|r| r.split(' ').next())
        .and_then(|n| n.parse::<u64>().ok())
        .unwrap_or(u64::MAX);
    assert!(
        whole + 1 >= frames,
        "the camera did not move every frame: {line}"
    );
}

/// With `--compare` the exit line gives each run's N, X and expanding time, RRT's and
/// T-RRT's, and a median frame time with no frames is "not measured", never "-".
#[test]
fn the_windows_exit_line_in_compare_mode_names_both_runs_numbers() {
    if skipped_without_a_window() {
        return;
    }
    let stderr = walled_off_300(&["--compare"]);
    let line = exit_line(&stderr);
    for run in ["; RRT: N ", "; T-RRT: N "] {
        assert!(line.contains(run), "{run:?} in {line}");
    }
    // Both planners stop at the limit of 300 expansions: each run's X is its own.
    assert_eq!(
        line.matches(" nodes, X 300 expansions in ").count(),
        2,
        "{line}"
    );
    assert!(line.contains("RRT's tree buffer"), "{line}");
    assert_medians_in_words(line);
}

#[test]
fn step_by_step_mode_captions_each_expansion_and_marks_its_points_on_a_cost_map() {
    let scene =
        match flycrane::kinds::load_any_file(&common::manifest_dir().join("scenes/ridges.toml"))
            .expect("scenes/ridges.toml loads")
        {
            flycrane::kinds::SceneFile::CostMap(s) => s,
            _ => panic!("ridges is a cost map"),
        };
    let viewer = Viewer::for_scene(
        flycrane::kinds::SceneFile::CostMap(scene),
        Algorithm::Trrt,
        1,
    )
    .expect("valid ends");
    let mut h = harness((ViewerUi::default(), viewer));
    h.get_by_label("step by step: explain each expansion")
        .click();
    h.run();
    h.get_by_label_contains("press Step");
    for step in 1..=3u64 {
        h.get_by_label("Step").click();
        h.run();
        let state = h
            .state_mut()
            .1
            .state_mut::<CostMapProblem>()
            .expect("a cost map");
        let start = Instant::now();
        loop {
            state.update();
            if state.runs()[0].trace().is_some_and(|t| t.iteration == step) {
                break;
            }
            assert!(
                start.elapsed() < Duration::from_secs(20),
                "no trace of step {step}"
            );
            std::thread::sleep(Duration::from_millis(5));
        }
        h.run();
    }
    let state = h.state().1.state::<CostMapProblem>().expect("a cost map");
    let trace = state.runs()[0].trace().expect("the last step's trace");
    let caption = trace.caption();
    assert!(caption.contains("Alg. 1"), "{caption}");
    h.get_by_label(&caption);
    // The step's points are drawn and named in the legend.
    let frame = state.frame(400, true);
    let legend = frame.overlay.as_ref().expect("an overlay");
    assert!(
        legend.swatches.iter().any(|(name, _)| name == "q_rand"),
        "{:?}",
        legend.swatches.iter().map(|s| &s.0).collect::<Vec<_>>()
    );
    // Off again: nothing recorded, no captions.
    h.get_by_label("step by step: explain each expansion")
        .click();
    h.run();
    assert!(
        h.state()
            .1
            .state::<CostMapProblem>()
            .expect("a cost map")
            .runs()[0]
            .trace()
            .is_none()
    );
}

#[test]
fn the_cost_slice_panel_shows_the_shown_configuration() {
    let mut h = harness(app());
    h.get_by_label("Cost slice").click();
    h.run();
    let state = fc(&h.state().1);
    let q = state.shown_configuration();
    let start = Instant::now();
    loop {
        h.run();
        let ui = &h.state().0;
        if ui
            .extra::<FlyCranePanels>()
            .and_then(|p| p.slice.slice())
            .is_some()
        {
            break;
        }
        assert!(start.elapsed() < Duration::from_secs(20), "no slice");
        std::thread::sleep(Duration::from_millis(10));
    }
    let slice = h
        .state()
        .0
        .extra::<FlyCranePanels>()
        .and_then(|p| p.slice.slice())
        .expect("a slice");
    assert!(slice.feasible_fraction() > 0.0);
    let centre = slice.centre_cell().expect("q inside the slice's ranges");
    assert_eq!(slice.configuration(centre.0, centre.1).position, q.position);
}

#[test]
fn opening_a_cost_map_from_a_flycrane_scene_switches_the_viewer_and_keeps_compare_mode() {
    let mut h = harness(app());
    h.get_by_label("compare").click();
    h.run();
    let ridges = common::manifest_dir().join("scenes/ridges.toml");
    h.state_mut().0.scene.path = ridges.to_string_lossy().into_owned();
    h.run();
    h.get_by_label("Open").click();
    h.run();
    assert!(
        h.state().0.scene.error.is_none(),
        "{:?}",
        h.state().0.scene.error
    );
    let state = h
        .state()
        .1
        .state::<CostMapProblem>()
        .expect("now a cost map");
    assert_eq!(state.domain().scene().name, "Ridges");
    assert!(state.is_comparing(), "compare mode kept");
    assert_eq!(state.runs().len(), 2);
    // And back to a FlyCrane scene.
    let slot = common::manifest_dir().join("scenes/slot.toml");
    h.state_mut().0.scene.path = slot.to_string_lossy().into_owned();
    h.run();
    h.get_by_label("Open").click();
    h.run();
    assert!(fc(&h.state().1).scene().source.ends_with("slot.toml"));
}

/// A run stopped by a limit says "stopped" in the table and which limit under it, in full
/// (a long line in the table's column was cut off at the panel's edge).
#[test]
fn a_run_stopped_by_a_limit_names_the_limit_under_the_table() {
    let scene =
        flycrane::scene::load_file(&common::manifest_dir().join("tests/fixtures/walled_off.toml"))
            .expect("the walled-off fixture loads");
    let mut state = ViewerState::new(scene, Algorithm::Trrt, 1).expect("valid ends");
    state
        .set_parameter("max_expansions", 200.0)
        .expect("a valid limit");
    state.reset().expect("valid ends");
    state.run();
    wait_for(&mut state, "the limit", |s| s.finished().is_some());
    let mut h = harness((ViewerUi::default(), Viewer::new(state)));
    h.run();
    h.get_by_label("stopped");
    h.get_by_label_contains("stopped by the limit of 200 expansions");
}

#[test]
fn at_1400_by_860_the_side_panel_scrolls_to_its_last_plot_and_cable() {
    let mut state = into_fc(app());
    state.run();
    wait_for(&mut state, "the smoothed path", |s| {
        s.smoothed_path().is_some() && s.playback().is_some()
    });
    let (width, height) = (1400.0, 860.0);
    let mut h = Harness::builder()
        .with_size(egui::vec2(width, height))
        .build_ui_state(
            |ui, (view, viewer): &mut App| {
                view.show(ui, viewer, &[]);
            },
            (ViewerUi::default(), Viewer::new(state)),
        );
    h.run();
    let last = "tension and force ranges along the path (N)";
    assert!(
        h.get_by_label(last).rect().top() > height,
        "the panel is taller than the window (else there is nothing to test)"
    );
    for label in ["cable 6", last] {
        h.get_by_label(label).scroll_to_me();
        h.run();
        let r = h.get_by_label(label).rect();
        assert!(
            r.top() >= 0.0 && r.bottom() <= height,
            "{label} is out of reach at {r:?}"
        );
    }
}

#[test]
fn compare_mode_writes_its_stats_as_large_as_one_run_does() {
    let height_of_paused = |compare: bool| {
        let (ui, viewer) = app();
        let mut h = harness((ui, viewer));
        if compare {
            fc_mut(&mut h.state_mut().1)
                .set_compare(true)
                .expect("compare mode");
            h.run();
        }
        let heights: Vec<f32> = h
            .get_all_by_label("paused")
            .map(|n| n.rect().height())
            .collect();
        assert_eq!(heights.len(), if compare { 2 } else { 1 });
        heights[0]
    };
    let (one, two) = (height_of_paused(false), height_of_paused(true));
    assert!(
        two >= one,
        "compare mode's stats are smaller: {two} < {one}"
    );
}

#[test]
fn the_viewer_saves_its_path_as_plans_json_and_plays_a_saved_one_back() {
    let mut state = into_fc(app());
    state.run();
    wait_for(&mut state, "the smoothed path", |s| {
        s.smoothed_path().is_some() && s.playback().is_some()
    });
    let dir = tempfile::tempdir().expect("a folder");
    let file = dir.path().join("saved.json");
    let mut h = harness((ViewerUi::default(), Viewer::new(state)));
    h.state_mut().0.playback.file = file.to_string_lossy().into_owned();
    h.get_by_label("save path").click_accesskit();
    h.run();
    let note = h.state().0.playback.note.clone();
    assert_eq!(note, Some(format!("wrote {}", file.display())));
    let text = std::fs::read_to_string(&file).expect("the saved path");
    let json: serde_json::Value = serde_json::from_str(&text).expect("JSON");
    for key in [
        "scene",
        "planner",
        "seed",
        "solved",
        "stats",
        "parameters",
        "waypoints",
    ] {
        assert!(json.get(key).is_some(), "no {key} in {text}");
    }
    let shown = fc(&h.state().1).path().expect("a path").to_vec();
    assert_eq!(
        json["waypoints"].as_array().map(Vec::len),
        Some(shown.len())
    );

    let mut fresh = into_fc(app());
    assert!(fresh.playback().is_none());
    let invalid = fresh.load_path_json(&text).expect("a path JSON");
    assert_eq!(invalid, None, "the planner's own path is valid");
    let loaded = fresh.path().expect("the loaded path").to_vec();
    assert_eq!(loaded.len(), shown.len());
    for (a, b) in loaded.iter().zip(&shown) {
        assert!((a.position - b.position).norm() < 1e-12, "{a:?} vs {b:?}");
        for k in 0..3 {
            assert!((a.alpha[k] - b.alpha[k]).abs() < 1e-12);
        }
    }
    assert!(fresh.playback().is_some(), "the loaded path plays back");
    assert!(fresh.load_path_json("{\"waypoints\": []}").is_err());
    assert!(fresh.load_path_json("not json").is_err());
    // A waypoint moved below the ground: still played back, and named with why.
    let mut edited = json.clone();
    edited["waypoints"][1]["position"][2] = serde_json::json!(-5.0);
    let why = fresh
        .load_path_json(&edited.to_string())
        .expect("a path JSON")
        .expect("an invalid waypoint named");
    assert!(why.starts_with("waypoint 2 of "), "{why}");
    assert_eq!(fresh.notice.as_deref(), Some(why.as_str()));
    assert!(fresh.playback().is_some(), "played back all the same");
    // The playback panel names the file the path came from, until a run replaces it.
    fresh.set_path_file("slot-path.json");
    let mut h = harness((ViewerUi::default(), Viewer::new(fresh)));
    h.get_by_label("from slot-path.json");
    fc_mut(&mut h.state_mut().1).run();
    h.run();
    assert!(h.query_by_label("from slot-path.json").is_none());
}

#[test]
fn view_plays_back_a_path_from_plan_under_xvfb_and_refuses_a_bad_one() {
    if skipped_without_a_window() {
        return;
    }
    let dir = tempfile::tempdir().expect("a folder");
    let path = dir.path().join("open.json");
    let out = flycrane()
        .args(["plan", "scenes/open.toml", "--quiet", "--out"])
        .arg(&path)
        .output()
        .expect("plan runs");
    assert!(out.status.success());
    let p = path.to_string_lossy().into_owned();
    window(
        "800x600",
        &["view", "scenes/open.toml", "--path", &p, "--frames", "3"],
    );
    std::fs::write(&path, "{\"waypoints\": 3}").expect("write");
    let out = std::process::Command::new("xvfb-run")
        .args(["-a", "-s", "-screen 0 800x600x24"])
        .arg(assert_cmd::cargo::cargo_bin("flycrane"))
        .args(["view", "scenes/open.toml", "--path", &p, "--frames", "3"])
        .current_dir(common::manifest_dir())
        .output()
        .expect("xvfb-run runs");
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("argument --path"));
}

#[test]
fn rewired_edges_are_drawn_where_they_now_are_and_the_best_path_follows() {
    let path = common::manifest_dir().join("scenes/ridges.toml");
    let scene = match flycrane::kinds::load_any_file(&path).expect("scenes/ridges.toml loads") {
        flycrane::kinds::SceneFile::CostMap(s) => s,
        _ => panic!("ridges is a cost map"),
    };
    let problem = Drawn::new(CostMapProblem::new(scene.clone())).expect("drawable");
    let mut state = ViewerState::with_domain(problem, Algorithm::TrrtStar, 1).expect("valid");
    state.step(4000);
    let start = Instant::now();
    loop {
        state.update();
        let run = &state.runs()[0];
        if run
            .status()
            .is_some_and(|s| s.expansions == 4000 && !s.running)
        {
            break;
        }
        assert!(
            start.elapsed() < Duration::from_secs(30),
            "4000 steps in 30 s"
        );
    }
    state.update();
    let run = &state.runs()[0];
    assert!(run.rewires() > 100, "only {} rewires drawn", run.rewires());
    assert!(run.progress().len() > 1, "the best path never improved");
    let drawn = run.tree().segments().to_vec();
    let shown = run.raw_path().map(<[_]>::to_vec);
    let best = run.best_cost();
    let planner = state.into_planner().expect("the planner");
    let problem = Drawn::new(CostMapProblem::new(scene)).expect("drawable");
    let mut fresh = flycrane::views::TreeSegments::new(0);
    fresh.extend_from_placed(planner.trees(), |s| problem.node_point(s));
    // The window draws the two trees' edges in the order their nodes came, a fresh list
    // tree by tree: the same edges, in another order.
    let sorted = |segments: &[flycrane::render::TreeSegment]| {
        let mut keys: Vec<Vec<u32>> = segments
            .iter()
            .map(|s| {
                let (a, b) = (s.a.map(f32::to_bits), s.b.map(f32::to_bits));
                [&a[..], &b[..], &[s.a_value.to_bits(), s.b_value.to_bits()]].concat()
            })
            .collect();
        keys.sort();
        keys
    };
    assert_eq!(planner.trees().len(), 2, "T-RRT* grows two trees");
    assert_eq!(
        sorted(&drawn),
        sorted(fresh.segments()),
        "every edge drawn from its node's parent now"
    );
    assert_eq!(shown, planner.path(), "the path shown is the best path");
    assert_eq!(best, planner.best_cost());
}
