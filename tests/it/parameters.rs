//! The parameter table drives every place a parameter appears: each row, set to a value that
//! is not its default, must come through a scene's `[planner]` table, `--set`, its own
//! `--NAME` flag and the viewer's slider (where it has one), and read back the same from
//! the path JSON, runs.csv and the viewer's settings. Nothing here names a parameter, so a
//! new row is tested the moment it is added.

use crate::common::{flycrane, manifest_dir};
use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT, Queryable};
use flycrane::app::{Viewer, ViewerState, ViewerUi};
use flycrane::kinds::FlyCraneProblem;
use flycrane::planner::Algorithm;
use flycrane::planner::parameters::{Kind, PARAMETERS, Parameter};
use serde_json::Value;
use std::path::Path;

/// `x` to two significant digits.
fn nice(x: f64) -> f64 {
    let scale = 10f64.powi(1 - x.abs().log10().floor() as i32);
    (x * scale).round() / scale
}

/// A valid value of `p` that is not its default (within its slider, where it has one).
fn other_value(p: &Parameter) -> f64 {
    let v = match (p.kind, p.slider) {
        (Kind::Switch, _) => 1.0 - p.default,
        (_, Some((lo, hi))) if p.log_scale => nice((lo * hi).sqrt()),
        (_, Some((lo, hi))) => nice(lo + 0.3 * (hi - lo)),
        (Kind::Count, None) if p.default.is_infinite() => 500.0,
        (_, None) if p.default == 0.0 => 0.5f64.min(p.max / 2.0),
        (_, None) => nice(p.default * 0.8),
    };
    let v = if p.kind == Kind::Count { v.round() } else { v };
    assert!(p.check(v).is_ok() && v != p.default, "{}: {v}", p.name);
    v
}

/// `v` as a TOML value of `p`.
fn toml_value(p: &Parameter, v: f64) -> String {
    match p.kind {
        Kind::Switch => (v != 0.0).to_string(),
        _ => format!("{v:?}"),
    }
}

/// Plans on `scene` with `args` and returns the path JSON's `parameters`. Every run but the
/// one that tests `max_expansions` itself stops after one expansion (no path is needed).
fn planned_parameters(p: &Parameter, scene: &Path, args: &[String], dir: &Path) -> Value {
    let out = dir.join("path.json");
    let mut cmd = flycrane();
    cmd.arg("plan")
        .arg(scene)
        .args(args)
        .arg("--quiet")
        .arg("--out")
        .arg(&out);
    if p.name != "max_expansions" {
        cmd.args(["--max-expansions", "1"]);
    }
    let result = cmd.output().expect("flycrane runs");
    assert!(
        matches!(result.status.code(), Some(0 | 1)),
        "{}: {}",
        p.name,
        String::from_utf8_lossy(&result.stderr)
    );
    let text = std::fs::read_to_string(&out).expect("the path JSON");
    let json: Value = serde_json::from_str(&text).expect("JSON");
    json["parameters"].clone()
}

#[test]
fn every_parameter_round_trips_through_scene_flags_and_json() {
    let open = std::fs::read_to_string(manifest_dir().join("scenes/open.toml")).expect("open");
    assert!(
        !open.contains("[planner]"),
        "the test appends its own table"
    );
    let dir = tempfile::tempdir().expect("a temporary folder");
    for p in PARAMETERS {
        let v = other_value(p);
        let want = p.json(v);
        let scene = dir.path().join("scene.toml");
        let text = format!("{open}\n[planner]\n{} = {}\n", p.name, toml_value(p, v));
        std::fs::write(&scene, text).expect("write the scene");
        let through = [
            ("the scene", vec![]),
            ("--set", vec!["--set".into(), format!("{}={v}", p.name)]),
            ("its flag", vec![format!("--{}", p.flag()), format!("{v}")]),
        ];
        for (how, args) in through {
            let path = if how == "the scene" {
                scene.clone()
            } else {
                manifest_dir().join("scenes/open.toml")
            };
            let got = planned_parameters(p, &path, &args, dir.path());
            assert_eq!(got[p.name], want, "{} through {how}", p.name);
            for other in PARAMETERS.iter().filter(|o| o.name != p.name) {
                if other.name != "max_expansions" {
                    assert_eq!(
                        got[other.name],
                        other.json(other.default),
                        "{how} moved {}",
                        other.name
                    );
                }
            }
        }
    }
}

#[test]
fn every_parameter_has_a_runs_csv_column() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let p = PARAMETERS
        .iter()
        .find(|p| p.kind == Kind::Real && p.live)
        .expect("a real row");
    let v = other_value(p);
    let out = flycrane()
        .args([
            "bench",
            "scenes/open.toml",
            "--runs",
            "1",
            "--planners",
            "rrt",
            "--quiet",
        ])
        .args(["--set", &format!("{}={v}", p.name), "--out"])
        .arg(dir.path())
        .output()
        .expect("flycrane runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let csv = std::fs::read_to_string(dir.path().join("runs.csv")).expect("runs.csv");
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().expect("a header").split(',').collect();
    let row: Vec<&str> = lines.next().expect("a row").split(',').collect();
    for q in PARAMETERS {
        let k = header
            .iter()
            .position(|h| *h == q.csv_column())
            .unwrap_or_else(|| panic!("no {} column", q.name));
        let want = q.format(if q.name == p.name { v } else { q.default });
        assert_eq!(row[k], want, "{}", q.name);
    }
}

#[test]
fn every_slider_sets_its_parameter() {
    for p in PARAMETERS.iter().filter(|p| p.slider.is_some()) {
        let scene = flycrane::scene::builtin::rescue().expect("the built-in scene");
        // A planner that reads the row: the viewer shows no slider for one that does not.
        let planner = Algorithm::ALL
            .into_iter()
            .find(|&a| p.is_read_by(a))
            .expect("a planner reads every row");
        let state = ViewerState::new(scene, planner, 1).expect("valid ends");
        let mut h = Harness::builder()
            .with_size(egui::vec2(320.0, 1400.0))
            .build_ui_state(
                |ui, (view, viewer): &mut (ViewerUi, Viewer)| {
                    view.controls_ui(ui, viewer);
                },
                (ViewerUi::default(), Viewer::new(state)),
            );
        h.run();
        if p.default.is_infinite() {
            // Unlimited shows no slider: untick its ∞ first.
            h.get_by_role_and_label(Role::CheckBox, "∞").click();
            h.run();
        }
        let v = other_value(p);
        // The symbol and the name in words (docs/usage.md §The viewer).
        let label = format!(
            "{} {}{}",
            p.symbol,
            p.name.replace('_', " "),
            if p.live { "" } else { " (at reset)" }
        );
        h.get_by_role_and_label(Role::Slider, &label)
            .set_value_accesskit(v);
        h.run();
        let viewer = h.into_state().1;
        let state = viewer.state::<FlyCraneProblem>().expect("a FlyCrane scene");
        assert_eq!(state.settings().get(p.name), Some(v), "{}", p.name);
    }
}

/// The sliders' labels the side panel shows for `state`.
fn slider_labels(state: ViewerState<FlyCraneProblem>) -> Vec<String> {
    let mut h = Harness::builder()
        .with_size(egui::vec2(320.0, 1400.0))
        .build_ui_state(
            |ui, (view, viewer): &mut (ViewerUi, Viewer)| {
                view.controls_ui(ui, viewer);
            },
            (ViewerUi::default(), Viewer::new(state)),
        );
    h.run();
    h.query_all_by_role(Role::Slider)
        .filter_map(|n| n.accesskit_node().label())
        .collect()
}

#[test]
fn the_viewer_shows_only_the_sliders_its_planners_read() {
    let scene = || flycrane::scene::builtin::rescue().expect("the built-in scene");
    for planner in Algorithm::ALL {
        let labels = slider_labels(ViewerState::new(scene(), planner, 1).expect("valid ends"));
        // (An unlimited row shows its ∞ box instead of a slider.)
        let sliders = PARAMETERS
            .iter()
            .filter(|p| p.slider.is_some() && p.default.is_finite());
        for p in sliders {
            let shown = labels.iter().any(|l| l.starts_with(p.symbol));
            assert_eq!(
                shown,
                p.is_read_by(planner),
                "{}: the {} slider (labels {labels:?})",
                planner.name(),
                p.name
            );
        }
    }
    // Compare mode: each side has its own controls, labelled with its planner: RRT's δ and
    // T-RRT's δ and T_rate, no T_rate for RRT.
    let mut state = ViewerState::new(scene(), Algorithm::Trrt, 1).expect("valid ends");
    state.set_compare(true).expect("compare mode");
    let labels = slider_labels(state);
    for want in [
        "δ step (RRT)",
        "δ step (T-RRT)",
        "T_rate temperature rate (T-RRT)",
    ] {
        assert!(labels.iter().any(|l| l == want), "{want} in {labels:?}");
    }
    assert!(
        !labels
            .iter()
            .any(|l| l.starts_with("T_rate temperature rate (RRT")),
        "{labels:?}"
    );
}

#[test]
fn in_compare_mode_a_side_s_slider_sets_that_side_only() {
    let scene = flycrane::scene::builtin::rescue().expect("the built-in scene");
    let mut state = ViewerState::new(scene, Algorithm::Trrt, 1).expect("valid ends");
    state.set_compare(true).expect("compare mode");
    let before = state.side_settings(1).get("step");
    let mut h = Harness::builder()
        .with_size(egui::vec2(320.0, 1600.0))
        .build_ui_state(
            |ui, (view, viewer): &mut (ViewerUi, Viewer)| {
                view.controls_ui(ui, viewer);
            },
            (ViewerUi::default(), Viewer::new(state)),
        );
    h.run();
    h.get_by_role_and_label(Role::Slider, "δ step (RRT)")
        .set_value_accesskit(0.5);
    h.run();
    let viewer = h.into_state().1;
    let state = viewer.state::<FlyCraneProblem>().expect("a FlyCrane scene");
    assert_eq!(
        state.side_settings(0).get("step"),
        Some(0.5),
        "the left side's δ"
    );
    assert_eq!(
        state.side_settings(1).get("step"),
        before,
        "the right side's δ unchanged"
    );
}

#[test]
fn list_parameters_for_a_planner_lists_only_the_rows_it_reads() {
    let listed = |args: &[&str]| -> Vec<String> {
        let out = flycrane()
            .args(["plan", "--list-parameters"])
            .args(args)
            .output()
            .expect("flycrane runs");
        assert!(out.status.success());
        String::from_utf8_lossy(&out.stdout)
            .lines()
            .filter_map(|l| l.split_whitespace().next().map(str::to_string))
            .collect()
    };
    let all = listed(&[]);
    for p in PARAMETERS {
        assert!(
            all.contains(&p.name.to_string()),
            "{} in the whole table",
            p.name
        );
    }
    for planner in Algorithm::ALL {
        let rows = listed(&["--planner", planner.name()]);
        for p in PARAMETERS {
            assert_eq!(
                rows.contains(&p.name.to_string()),
                p.is_read_by(planner),
                "--planner {}: {}",
                planner.name(),
                p.name
            );
        }
    }
    let rrt = listed(&["--planner", "rrt"]);
    assert!(
        !rrt.iter().any(|n| n.contains("temperature")),
        "no temperature row for RRT: {rrt:?}"
    );
}

#[test]
fn the_table_in_the_design_doc_is_the_code_s() {
    let text = std::fs::read_to_string(manifest_dir().join("docs/design.md")).expect("design.md");
    let rows: Vec<Vec<String>> = text
        .lines()
        .skip_while(|l| !l.starts_with("| name | symbol | default | range | unit | read by |"))
        .skip(2)
        .take_while(|l| l.starts_with("| `"))
        .map(|l| l.split('|').map(|c| c.trim().to_string()).collect())
        .collect();
    let names: Vec<&str> = rows.iter().map(|r| r[1].trim_matches('`')).collect();
    let table: Vec<&str> = PARAMETERS.iter().map(|p| p.name).collect();
    assert_eq!(
        names, table,
        "docs/design.md §Parameters lists the rows in order"
    );
    for (row, p) in rows.iter().zip(PARAMETERS) {
        let default = match row[3].trim_matches('*') {
            "∞" => f64::INFINITY,
            "true" => 1.0,
            "false" => 0.0,
            v => v
                .parse()
                .unwrap_or_else(|_| panic!("{}: default {v}", p.name)),
        };
        assert_eq!(default, p.default, "{}: the default", p.name);
        let readers: Vec<&str> = Algorithm::ALL
            .into_iter()
            .filter(|&a| p.is_read_by(a))
            .map(Algorithm::name)
            .collect();
        let want = if readers.len() == Algorithm::ALL.len() {
            "all".to_string()
        } else {
            readers.join(", ")
        };
        assert_eq!(row[6], want, "{}: read by", p.name);
    }
}

/// A planner of the tests' own, declaring two rows: RRT underneath (it reads neither; the
/// viewer's sliders are what is tested).
struct Declaring;

/// `Declaring`'s rows: one with a slider, one without.
static DECLARING_ROWS: [Parameter; 2] = [
    flycrane::planner::parameters::declared(
        "viewer_test_reach",
        "r_reach",
        2.0,
        (0.0, false),
        f64::MAX,
        "m",
        Some((0.5, 8.0)),
        "a declared row with a slider",
    ),
    flycrane::planner::parameters::declared(
        "viewer_test_hidden",
        "h_hidden",
        1.0,
        (0.0, false),
        f64::MAX,
        "",
        None,
        "a declared row without one",
    ),
];

impl flycrane::planners::PlannerDef for Declaring {
    fn info(&self) -> flycrane::planner::registration::PlannerInfo {
        flycrane::planner::registration::PlannerInfo {
            name: "viewer_test_declaring",
            label: "Declaring",
            doc: "RRT with two declared rows",
            anytime: false,
        }
    }

    fn parameters(&self) -> &'static [Parameter] {
        &DECLARING_ROWS
    }

    fn make<S: flycrane::planner::Space + 'static>(
        &self,
        space: S,
        start: S::State,
        goal: S::State,
        params: flycrane::planner::Params,
        seed: u64,
    ) -> Result<Box<dyn flycrane::planner::Planner<S>>, flycrane::planner::StartError> {
        flycrane::planner::registration::BuiltIn(Algorithm::Rrt)
            .make(space, start, goal, params, seed)
    }
}

static DECLARING: Declaring = Declaring;

#[test]
fn the_viewer_shows_a_slider_for_a_declared_row_of_its_planner() {
    let planner = flycrane::planners::find("viewer_test_declaring").unwrap_or_else(|| {
        flycrane::planners::register(&DECLARING).expect("a fresh name and fresh rows")
    });
    let scene = flycrane::scene::builtin::rescue().expect("the built-in scene");
    let labels = slider_labels(ViewerState::new(scene, planner, 1).expect("valid ends"));
    assert!(
        labels.iter().any(|l| l.starts_with("r_reach")),
        "the declared row's slider: {labels:?}"
    );
    assert!(
        !labels.iter().any(|l| l.starts_with("h_hidden")),
        "no slider declared, none shown: {labels:?}"
    );
    assert!(
        labels.iter().any(|l| l.starts_with("δ"))
            && !labels.iter().any(|l| l.starts_with("T_rate")),
        "the common rows, not T-RRT's: {labels:?}"
    );
    // T-RRT in the same program shows no slider for it.
    let scene = flycrane::scene::builtin::rescue().expect("the built-in scene");
    let labels = slider_labels(ViewerState::new(scene, Algorithm::Trrt, 1).expect("valid ends"));
    assert!(
        !labels.iter().any(|l| l.starts_with("r_reach")),
        "{labels:?}"
    );
}
