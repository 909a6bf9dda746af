//! The viewer's egui side: the side panel (planner choice, compare mode, run / pause / step /
//! reset, the parameter sliders generated from the one parameter table, the start and goal
//! fields, the live statistics — side by side in compare mode —, the playback, the plots, the
//! screenshot button), the 3-D views (the renderer's pictures shown as images, one or two,
//! sharing the camera's mouse controls) and the keyboard shortcuts. It changes the
//! [`Viewer`] and returns what only the window can do (a screenshot, quitting); it draws
//! nothing itself. What differs between kinds of scene (the fields of a configuration, what
//! the playback shows about it) is [`ProblemUi`].

use super::slice_panel::SlicePanel;
use super::state::{End, ProfilePoint, ViewerState, algorithm_title};
use super::viewer::Viewer;
use crate::model::Configuration;
use crate::planner::Algorithm;
use crate::planner::parameters::{Kind, PARAMETERS, Parameter};
use crate::problem::{CostMapProblem, FlyCraneProblem, Problem, StateOf};
use egui::{Color32, RichText};

/// Width of the side panel, points.
pub const PANEL_WIDTH: f32 = 300.0;

const RED: Color32 = Color32::from_rgb(230, 70, 60);
const GREEN: Color32 = Color32::from_rgb(90, 190, 110);
const AMBER: Color32 = Color32::from_rgb(240, 190, 80);

/// What the UI asks of the window this frame.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Actions {
    /// Write a screenshot of the window.
    pub screenshot: bool,
    /// Close the window.
    pub quit: bool,
}

impl Actions {
    pub(super) fn merge(&mut self, other: Actions) {
        self.screenshot |= other.screenshot;
        self.quit |= other.quit;
    }
}

/// What differs in the side panel between kinds of scene.
pub trait ProblemUi: Problem + Sized {
    /// Numeric fields for a configuration (`id` keeps their widgets apart); true when one
    /// changed.
    fn state_fields(ui: &mut egui::Ui, id: &str, s: &mut StateOf<Self>) -> bool;

    /// What the playback shows about the configuration run `k` is drawn at (the FlyCrane's
    /// tension and thrust bars), after its cost.
    fn shown_details(ui: &mut egui::Ui, state: &ViewerState<Self>, k: usize);

    /// Sections only this kind of scene has (the FlyCrane's cost slices), after the playback.
    fn extra_ui(_ui: &mut egui::Ui, _slice: &mut SlicePanel, _state: &ViewerState<Self>) {}
}

/// The UI's own state: what is shown, not what is planned.
pub struct ViewerUi {
    /// Draw the colour legends over the 3-D view.
    pub legend: bool,
    /// Frames per second of the window (the window measures it).
    pub frames_per_s: f64,
    /// The last screenshot written, or why it failed.
    pub screenshot_note: Option<String>,
    /// The 3-D view's aspect ratio last frame (for the camera's fit).
    aspect: f32,
    /// The scene file typed or picked, to open.
    pub scene_path: String,
    /// The scene files offered (`scenes/*.toml` under the working folder).
    pub scene_files: Vec<String>,
    /// Why the last scene could not be opened.
    pub scene_error: Option<String>,
    /// The FlyCrane's cost-slice panel.
    pub slice: SlicePanel,
    /// While a planner runs, draw fewer frames so that drawing takes at most a sixth of the
    /// time (the window paces itself; on a GPU it changes nothing visible).
    pub planner_first: bool,
}

impl Default for ViewerUi {
    fn default() -> Self {
        Self {
            legend: true,
            frames_per_s: 0.0,
            screenshot_note: None,
            aspect: 16.0 / 10.0,
            scene_path: String::new(),
            scene_files: scene_files(std::path::Path::new("scenes")),
            scene_error: None,
            slice: SlicePanel::default(),
            planner_first: true,
        }
    }
}

/// The `.toml` files in `folder`, sorted (none where it cannot be read).
pub fn scene_files(folder: &std::path::Path) -> Vec<String> {
    let mut files: Vec<String> = std::fs::read_dir(folder)
        .into_iter()
        .flatten()
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .map(|p| p.to_string_lossy().into_owned())
        .collect();
    files.sort();
    files
}

impl ViewerUi {
    /// The whole window: the side panel on the left, the 3-D views (`viewports`, the egui
    /// textures of the renderer's pictures, once there are) side by side in the rest.
    /// Returns the actions and the size in points of each 3-D view.
    pub fn show(
        &mut self,
        ui: &mut egui::Ui,
        viewer: &mut Viewer,
        viewports: &[egui::TextureId],
    ) -> (Actions, egui::Vec2) {
        let mut actions = Actions::default();
        egui::Panel::left("controls")
            .resizable(false)
            .exact_size(PANEL_WIDTH)
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| {
                    actions.merge(self.controls_ui(ui, viewer));
                });
            });
        let mut size = egui::Vec2::ZERO;
        egui::CentralPanel::default()
            .frame(egui::Frame::NONE)
            .show(ui, |ui| {
                size = viewer.open_mut().viewport_ui(self, ui, viewports);
            });
        (actions, size)
    }

    /// The side panel's contents (and the keyboard shortcuts); opens the scene asked for.
    pub fn controls_ui(&mut self, ui: &mut egui::Ui, viewer: &mut Viewer) -> Actions {
        let mut open = None;
        let actions = viewer.open_mut().controls_ui(self, ui, &mut open);
        if let Some(path) = open {
            match viewer.open_scene(std::path::Path::new(path.trim())) {
                Ok(()) => {
                    self.scene_error = None;
                    viewer.fit_camera(self.aspect);
                }
                Err(e) => self.scene_error = Some(e.to_string()),
            }
        }
        actions
    }

    /// Keyboard shortcuts (when no text field has the keyboard): space run/pause, S step,
    /// R reset, F fit, F12 screenshot, Escape quit.
    pub(super) fn shortcuts<D: ProblemUi>(
        &mut self,
        ctx: &egui::Context,
        state: &mut ViewerState<D>,
    ) -> Actions {
        let mut actions = Actions::default();
        if ctx.egui_wants_keyboard_input() {
            return actions;
        }
        let pressed = |key| ctx.input(|i| i.key_pressed(key));
        if pressed(egui::Key::Space) {
            state.toggle_run();
        }
        if pressed(egui::Key::S) {
            state.step(1);
        }
        if pressed(egui::Key::R) {
            reset(state);
        }
        if pressed(egui::Key::F) {
            state.fit_camera(self.aspect);
        }
        actions.screenshot = pressed(egui::Key::F12);
        actions.quit = pressed(egui::Key::Escape);
        actions
    }

    pub(super) fn panel_ui<D: ProblemUi>(
        &mut self,
        ui: &mut egui::Ui,
        state: &mut ViewerState<D>,
        open: &mut Option<String>,
    ) -> Actions {
        let mut actions = Actions::default();
        ui.heading(state.domain().name());
        ui.label(RichText::new(state.domain().source()).small());
        self.scene_ui(ui, open);
        ui.separator();

        ui.horizontal(|ui| {
            ui.label("planner");
            let comparing = state.is_comparing();
            let mut algorithm = state.algorithm();
            ui.add_enabled_ui(!comparing, |ui| {
                ui.selectable_value(&mut algorithm, Algorithm::Rrt, "RRT");
                ui.selectable_value(&mut algorithm, Algorithm::Trrt, "T-RRT");
            });
            if algorithm != state.algorithm() {
                state.set_algorithm(algorithm);
                reset(state);
                state.notice = None;
            }
            let mut compare = comparing;
            if ui
                .checkbox(&mut compare, "compare")
                .on_hover_text("RRT and T-RRT side by side: same scene, start, goal and seed")
                .changed()
                && let Err(e) = state.set_compare(compare)
            {
                state.notice = Some(e.to_string());
            }
        });
        ui.horizontal(|ui| {
            let running = state.is_running();
            if ui
                .button(if running { "Pause" } else { "Run" })
                .on_hover_text("space")
                .clicked()
            {
                state.toggle_run();
            }
            if ui
                .button("Step")
                .on_hover_text("S: one expansion")
                .clicked()
            {
                state.step(1);
            }
            if ui.button("Step ×100").clicked() {
                state.step(100);
            }
            if ui.button("Reset").on_hover_text("R").clicked() {
                reset(state);
            }
        });
        let mut tracing = state.is_tracing();
        if ui
            .checkbox(&mut tracing, "step by step: explain each expansion")
            .on_hover_text(
                "Step shows q_rand, q_near and q_new and the transition test's verdict with \
                 the temperature before and after (Algorithms 1-3, line by line)",
            )
            .changed()
        {
            state.set_tracing(tracing);
        }
        if state.is_tracing() {
            step_captions_ui(ui, state);
        }
        ui.separator();

        ui.label(RichText::new("Parameters").strong());
        for p in PARAMETERS.iter().filter(|p| p.slider.is_some()) {
            parameter_ui(ui, state, p);
        }
        ui.horizontal(|ui| {
            let mut seed = state.seed();
            let label = ui.label("seed");
            if ui
                .add(egui::DragValue::new(&mut seed).speed(1.0))
                .labelled_by(label.id)
                .on_hover_text("the planner's random numbers: applies at the next reset")
                .changed()
            {
                state.set_seed(seed);
            }
        });
        if let Some(notice) = &state.notice {
            ui.label(RichText::new(notice).color(AMBER));
        }
        egui::CollapsingHeader::new("Start and goal")
            .default_open(false)
            .show(ui, |ui| ends_ui(ui, state));
        ui.separator();

        stats_ui(ui, state);
        ui.separator();
        if state.playback().is_some() {
            playback_ui(ui, state);
            ui.separator();
        }
        D::extra_ui(ui, &mut self.slice, state);
        egui::CollapsingHeader::new("Plots")
            .default_open(true)
            .show(ui, |ui| plots_ui(ui, state));

        ui.horizontal(|ui| {
            if ui.button("Screenshot").on_hover_text("F12").clicked() {
                actions.screenshot = true;
            }
            ui.checkbox(&mut self.legend, "legend");
            ui.checkbox(&mut self.planner_first, "planner first")
                .on_hover_text(
                    "while planning, fewer frames: drawing takes at most a sixth of the time \
                 (matters on software rendering)",
                );
            if ui.button("Fit").on_hover_text("F").clicked() {
                state.fit_camera(self.aspect);
            }
        });
        if let Some(note) = &self.screenshot_note {
            ui.label(RichText::new(note).small());
        }
        ui.label(RichText::new(format!("{:.1} frames/s", self.frames_per_s)).small());
        ui.label(
            RichText::new(
                "left drag orbit · right/middle drag pan · wheel zoom · F fit\n\
                 space run/pause · S step · R reset · F12 screenshot · Esc quit",
            )
            .small()
            .weak(),
        );
        actions
    }

    /// Opening a scene: one of `scenes/`, or a file named in the field; the error of the last
    /// attempt is shown (the scene is kept).
    fn scene_ui(&mut self, ui: &mut egui::Ui, open: &mut Option<String>) {
        if !self.scene_files.is_empty() {
            egui::ComboBox::from_label("scenes/")
                .selected_text("open a scene")
                .show_ui(ui, |ui| {
                    for f in &self.scene_files {
                        if ui.selectable_label(false, f.as_str()).clicked() {
                            *open = Some(f.clone());
                        }
                    }
                });
        }
        ui.horizontal(|ui| {
            let label = ui.label("file");
            let field = ui
                .add(
                    egui::TextEdit::singleline(&mut self.scene_path)
                        .hint_text("scene file (TOML)")
                        .desired_width(180.0),
                )
                .labelled_by(label.id);
            let enter = field.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter));
            if ui.button("Open").clicked() || enter {
                *open = Some(self.scene_path.clone());
            }
        });
        if let Some(e) = &self.scene_error {
            ui.label(RichText::new(e).color(RED).small());
        }
    }

    /// The 3-D views side by side (one per run), each the renderer's picture, sharing the
    /// camera's mouse controls (left drag orbits, right or middle drag pans, the wheel
    /// zooms). Returns the size in points of each.
    pub(super) fn viewport_ui<D: Problem>(
        &mut self,
        ui: &mut egui::Ui,
        state: &mut ViewerState<D>,
        viewports: &[egui::TextureId],
    ) -> egui::Vec2 {
        let rect = ui.available_rect_before_wrap();
        let n = state.runs().len().max(1);
        let gap = if n > 1 { 4.0 } else { 0.0 };
        let width = ((rect.width() - gap * (n - 1) as f32) / n as f32).max(1.0);
        let size = egui::vec2(width, rect.height());
        if rect.height() > 0.0 {
            self.aspect = width / rect.height();
        }
        for k in 0..n {
            let min = rect.min + egui::vec2(k as f32 * (width + gap), 0.0);
            let view = egui::Rect::from_min_size(min, size);
            let response = ui.interact(
                view,
                ui.scope_id().with(("view", k)),
                egui::Sense::click_and_drag(),
            );
            if let Some(texture) = viewports.get(k) {
                let uv = egui::Rect::from_min_max(egui::pos2(0.0, 0.0), egui::pos2(1.0, 1.0));
                ui.painter().image(*texture, view, uv, Color32::WHITE);
            }
            let delta = response.drag_delta();
            let height = view.height().max(1.0);
            if response.dragged_by(egui::PointerButton::Primary) {
                state.camera.orbit(-delta.x * 0.008, delta.y * 0.008);
            } else if response.dragged_by(egui::PointerButton::Secondary)
                || response.dragged_by(egui::PointerButton::Middle)
            {
                state.camera.pan(-delta.x / height, delta.y / height);
            }
            if response.hovered() {
                let scroll = ui.input(|i| i.smooth_scroll_delta.y);
                if scroll != 0.0 {
                    state.camera.zoom((-scroll * 0.002).exp());
                }
            }
        }
        ui.allocate_rect(rect, egui::Sense::hover());
        size
    }
}

fn reset<D: Problem>(state: &mut ViewerState<D>) {
    if let Err(e) = state.reset() {
        state.notice = Some(e.to_string());
    }
}

/// The start and the goal: numeric fields, whether each is valid (or what it violates, in
/// red; its ghost turns red too), and buttons to put it at the shown configuration or back
/// where the scene has it. Edits apply at the next reset.
fn ends_ui<D: ProblemUi>(ui: &mut egui::Ui, state: &mut ViewerState<D>) {
    for end in [End::Start, End::Goal] {
        ui.label(RichText::new(end.name()).strong());
        let mut s = state.end(end).clone();
        if D::state_fields(ui, end.name(), &mut s) {
            state.set_end(end, s);
        }
        let violations = state.end_violations(end);
        if violations.is_empty() {
            ui.label(RichText::new("valid").color(GREEN).small());
        } else {
            for v in violations {
                ui.label(RichText::new(v).color(RED).small());
            }
        }
        ui.horizontal(|ui| {
            let shown = state.playback().is_some();
            if ui
                .add_enabled(shown, egui::Button::new("use playback configuration"))
                .on_hover_text("the configuration the path's playback shows now")
                .clicked()
            {
                let q = state.shown_configuration();
                state.set_end(end, q);
            }
            if ui.button("scene's").clicked() {
                state.restore_end(end);
            }
        });
    }
    ui.label(
        RichText::new("edits apply at the next reset (R)")
            .small()
            .weak(),
    );
}

/// The last expansion of each run in words (step-by-step mode), and where its points are
/// drawn.
fn step_captions_ui<D: Problem>(ui: &mut egui::Ui, state: &ViewerState<D>) {
    let runs = state.runs();
    for run in runs {
        if runs.len() > 1 {
            ui.label(
                RichText::new(algorithm_title(run.algorithm()))
                    .strong()
                    .small(),
            );
        }
        match run.trace() {
            Some(trace) => {
                ui.label(RichText::new(trace.caption()).monospace().small());
            }
            None => {
                ui.label(
                    RichText::new("press Step (S): one expansion at a time")
                        .small()
                        .weak(),
                );
            }
        }
    }
}

impl ProblemUi for FlyCraneProblem {
    fn extra_ui(ui: &mut egui::Ui, slice: &mut SlicePanel, state: &ViewerState<Self>) {
        egui::CollapsingHeader::new("Cost slice")
            .default_open(false)
            .show(ui, |ui| {
                ui.label(
                    RichText::new(
                        "c(q) over two coordinates, the other seven at the shown configuration",
                    )
                    .small()
                    .weak(),
                );
                slice.ui(ui, state.space(), &state.shown_configuration());
            });
    }

    fn state_fields(ui: &mut egui::Ui, id: &str, q: &mut Configuration) -> bool {
        let mut changed = false;
        let mut row = |ui: &mut egui::Ui, name: &str, unit: &str, values: [&mut f64; 3], speed| {
            ui.horizontal(|ui| {
                ui.label(RichText::new(name).small().monospace());
                for v in values {
                    changed |= ui
                        .add(
                            egui::DragValue::new(v)
                                .speed(speed)
                                .max_decimals(3)
                                .suffix(unit),
                        )
                        .changed();
                }
            });
        };
        ui.push_id(id, |ui| {
            let mut p = [q.position.x, q.position.y, q.position.z];
            let [x, y, z] = &mut p;
            row(ui, "x y z  ", " m", [x, y, z], 0.01);
            q.position = crate::model::Vec3::new(p[0], p[1], p[2]);
            let mut tt = [
                q.tilt_torsion.phi.to_degrees(),
                q.tilt_torsion.theta.to_degrees(),
                q.tilt_torsion.sigma.to_degrees(),
            ];
            let [a, b, c] = &mut tt;
            row(ui, "φ θ σ  ", "°", [a, b, c], 0.2);
            q.tilt_torsion.phi = tt[0].to_radians();
            q.tilt_torsion.theta = tt[1].to_radians();
            q.tilt_torsion.sigma = tt[2].to_radians();
            let mut alpha = q.alpha.map(f64::to_degrees);
            let [a, b, c] = &mut alpha;
            row(ui, "α16 α23 α45", "°", [a, b, c], 0.2);
            q.alpha = alpha.map(f64::to_radians);
        });
        changed
    }

    fn shown_details(ui: &mut egui::Ui, state: &ViewerState<Self>, k: usize) {
        let q = state.shown_of(k);
        let report = state.inspect(&q);
        let params = state.scene().crane.params();
        match (report.tension_min, report.tension_max) {
            (Some(low), Some(high)) => {
                ui.label(RichText::new("tension ranges (N) in [f_min, f_max]").small());
                for i in 0..6 {
                    let (f_min, f_max) = (params.tension_min[i], params.tension_max[i]);
                    let inside = low[i] >= f_min && high[i] <= f_max;
                    range_bar(
                        ui,
                        &format!("cable {}", i + 1),
                        (f_min, f_max),
                        (low[i], high[i]),
                        if inside { GREEN } else { RED },
                    );
                }
            }
            _ => {
                ui.label(RichText::new("statically infeasible here").color(RED));
            }
        }
        if let Some(thrust) = report.thrust_max {
            ui.label(RichText::new("largest thrust (N) against the robot's maximum").small());
            for (j, t) in thrust.iter().enumerate() {
                let h = params.max_thrust[j];
                range_bar(
                    ui,
                    &format!("robot {}", j + 1),
                    (0.0, h),
                    (0.0, *t),
                    if *t <= h { GREEN } else { RED },
                );
            }
        }
        if !report.valid {
            for v in &report.violations {
                ui.label(RichText::new(v).color(RED).small());
            }
        }
    }
}

impl ProblemUi for CostMapProblem {
    fn state_fields(ui: &mut egui::Ui, id: &str, p: &mut [f64; 2]) -> bool {
        let mut changed = false;
        ui.push_id(id, |ui| {
            ui.horizontal(|ui| {
                ui.label(RichText::new("x y").small().monospace());
                for v in p.iter_mut() {
                    changed |= ui
                        .add(egui::DragValue::new(v).speed(0.02).max_decimals(3))
                        .changed();
                }
            });
        });
        changed
    }

    fn shown_details(ui: &mut egui::Ui, state: &ViewerState<Self>, k: usize) {
        let p = state.shown_of(k);
        ui.label(RichText::new(format!("at x {:.3}, y {:.3}", p[0], p[1])).small());
        for v in state.domain().violations(&p) {
            ui.label(RichText::new(v).color(RED).small());
        }
    }
}

/// One parameter's slider, its range and scale from the parameter table; a change goes to
/// the state (live on the running planners, or at the next reset).
fn parameter_ui<D: Problem>(ui: &mut egui::Ui, state: &mut ViewerState<D>, p: &Parameter) {
    let Some(mut value) = state.settings().get(p.name) else {
        return;
    };
    let Some((low, high)) = p.slider else {
        return;
    };
    let when = if p.live { "" } else { " (at reset)" };
    let help = format!("{}: {}; allowed {}", p.name, p.help, p.range_text());
    ui.horizontal(|ui| {
        let mut unlimited = value.is_infinite();
        if p.infinite {
            if ui
                .checkbox(&mut unlimited, "∞")
                .on_hover_text("no limit")
                .changed()
            {
                let v = if unlimited { f64::INFINITY } else { high };
                if let Err(e) = state.set_parameter(p.name, v) {
                    state.notice = Some(format!("{}: {e}", p.symbol));
                }
                return;
            }
            if unlimited {
                ui.label(format!("{}{when}", p.symbol)).on_hover_text(&help);
                return;
            }
        }
        let mut slider = egui::Slider::new(&mut value, low..=high)
            .logarithmic(p.log_scale)
            .text(format!("{}{when}", p.symbol));
        let unit = if p.unit == "m" {
            state.domain().length_unit()
        } else {
            p.unit
        };
        if !unit.is_empty() && unit != "cost" {
            slider = slider.suffix(format!(" {unit}"));
        }
        if p.kind == Kind::Count {
            slider = slider.integer();
        }
        if p.log_scale {
            slider = slider.custom_formatter(|v, _| format!("{v:.2e}"));
        }
        if ui.add(slider).on_hover_text(&help).changed()
            && let Err(e) = state.set_parameter(p.name, value)
        {
            state.notice = Some(format!("{}: {e}", p.symbol));
        }
    });
}

/// The live statistics of each run (side by side in compare mode) and, once found, its
/// path's costs.
fn stats_ui<D: Problem>(ui: &mut egui::Ui, state: &ViewerState<D>) {
    let runs = state.runs();
    let stats: Vec<_> = runs.iter().map(|r| r.stats()).collect();
    let status: Vec<String> = runs
        .iter()
        .zip(&stats)
        .map(|(r, s)| match (r.finished(), r.outcome_text()) {
            (Some(crate::planner::Outcome::Solved), _) => "solved".into(),
            // Why it stopped is written out under the table, where it can wrap.
            (Some(_), _) => "stopped".into(),
            (None, _) if s.running => "running".into(),
            (None, _) => "paused".into(),
        })
        .collect();
    // Unsolved runs that stopped: the limit that stopped each, in full.
    let stopped: Vec<String> = runs
        .iter()
        .filter(|r| !matches!(r.finished(), None | Some(crate::planner::Outcome::Solved)))
        .filter_map(|r| {
            let why = r.outcome_text()?;
            Some(if runs.len() > 1 {
                format!("{}: {why}", algorithm_title(r.algorithm()))
            } else {
                why
            })
        })
        .collect();
    egui::Grid::new("stats")
        .num_columns(runs.len() + 1)
        .show(ui, |ui| {
            let compact = runs.len() > 1;
            let mut row = |name: &str, values: Vec<String>, strong: bool| {
                ui.label(name);
                for v in values {
                    let text = RichText::new(v).monospace();
                    let text = if compact { text.small() } else { text };
                    ui.label(if strong { text.strong() } else { text });
                }
                ui.end_row();
            };
            if runs.len() > 1 {
                row(
                    "",
                    runs.iter()
                        .map(|r| algorithm_title(r.algorithm()).to_string())
                        .collect(),
                    true,
                );
            }
            row("", status, true);
            let each = |f: &dyn Fn(&super::state::Stats) -> String| -> Vec<String> {
                stats.iter().map(f).collect()
            };
            row("N nodes", each(&|s| s.nodes.to_string()), false);
            row("X expansions", each(&|s| s.expansions.to_string()), false);
            row(
                "temperature",
                each(&|s| {
                    let t: Vec<String> =
                        s.temperatures.iter().map(|t| format!("{t:.2e}")).collect();
                    t.join(" / ")
                }),
                false,
            );
            row(
                "cost range",
                each(&|s| {
                    s.cost_bounds
                        .map_or("-".into(), |(lo, hi)| format!("{lo:.2e} .. {hi:.2e}"))
                }),
                false,
            );
            row(
                "uphill acc/rej",
                each(&|s| format!("{} / {}", s.uphill_accepted, s.uphill_rejected)),
                false,
            );
            row("elapsed", each(&|s| format!("{:.2} s", s.elapsed_s)), false);
            row(
                "expansions/s",
                each(&|s| format!("{:.0}", s.expansions_per_s)),
                false,
            );
            if runs.iter().any(|r| r.raw_path().is_some()) {
                row(
                    "path",
                    runs.iter()
                        .map(|r| match (r.raw_path(), r.smoothed_path()) {
                            (None, _) => "-".into(),
                            (Some(raw), None) => format!("{} raw, smoothing…", raw.len()),
                            (Some(raw), Some(s)) => {
                                format!("{} raw, {} smoothed", raw.len(), s.len())
                            }
                        })
                        .collect(),
                    false,
                );
                let metric = |f: &dyn Fn(&crate::planner::metrics::PathMetrics) -> f64| {
                    runs.iter()
                        .map(|r| r.metrics().map_or("-".into(), |m| format!("{:.3e}", f(m))))
                        .collect::<Vec<_>>()
                };
                row("avgC", metric(&|m| m.avg_cost), false);
                row("maxC", metric(&|m| m.max_cost), false);
                row("MW", metric(&|m| m.mechanical_work), false);
                row("IC", metric(&|m| m.integral_cost), false);
                row("length", metric(&|m| m.length), false);
            }
        });
    for why in stopped {
        ui.label(RichText::new(why).small());
    }
}

/// The paths' playback: a slider and a play button move the shown configurations along the
/// paths; at each, its cost and what the domain shows of it (the FlyCrane's six tension
/// ranges against [f_min, f_max] and three thrusts against their maxima).
fn playback_ui<D: ProblemUi>(ui: &mut egui::Ui, state: &mut ViewerState<D>) {
    let Some(playback) = state.playback() else {
        return;
    };
    let (mut fraction, playing) = (playback.fraction, playback.playing);
    ui.label(RichText::new("Path playback").strong());
    ui.horizontal(|ui| {
        if ui.button(if playing { "Stop" } else { "Play" }).clicked() {
            state.toggle_playback();
        }
        if ui
            .add(egui::Slider::new(&mut fraction, 0.0..=1.0).text("along the path"))
            .changed()
        {
            state.set_playback(fraction);
        }
    });
    let mut smoothed = state.shows_smoothed();
    if ui
        .checkbox(&mut smoothed, "smoothed (shortcuts by length)")
        .changed()
    {
        state.set_show_smoothed(smoothed);
    }
    for k in 0..state.runs().len() {
        if state.runs()[k].playback().is_none() {
            continue;
        }
        if state.runs().len() > 1 {
            ui.label(RichText::new(algorithm_title(state.runs()[k].algorithm())).strong());
        }
        let q = state.shown_of(k);
        let cost = state
            .domain()
            .cost(&q)
            .map_or("invalid".into(), |c| format!("{c:.4e}"));
        ui.label(format!("cost {cost}"));
        D::shown_details(ui, state, k);
    }
}

/// The temperature against the iterations; after a solution, the cost along the path and
/// the tension and force ranges along it (the paper's Fig. 6 for this one path, where the
/// domain has ranges), with the playback's place marked. In compare mode, one line per run.
fn plots_ui<D: Problem>(ui: &mut egui::Ui, state: &ViewerState<D>) {
    let runs = state.runs();
    let label = |k: usize, what: &str| {
        if runs.len() > 1 {
            format!("{what} {}", algorithm_title(runs[k].algorithm()))
        } else {
            what.to_string()
        }
    };
    ui.label(RichText::new("temperature against expansions X").small());
    small_plot("temperature", "log10 T").show(ui, |plot| {
        for (k, run) in runs.iter().enumerate() {
            let points: Vec<[f64; 2]> = run
                .temperature_history()
                .iter()
                .filter(|p| p[1] > 0.0)
                .map(|p| [p[0], p[1].log10()])
                .collect();
            plot.line(egui_plot::Line::new(label(k, "T (start tree)"), points));
        }
    });
    let Some(here) = state.playback().map(|p| p.fraction) else {
        return;
    };
    let series = |k: usize, f: &dyn Fn(&ProfilePoint) -> Option<f64>| -> Vec<[f64; 2]> {
        runs[k]
            .playback()
            .map(|p| {
                p.profile
                    .iter()
                    .filter_map(|p| f(p).map(|v| [p.fraction, v]))
                    .collect()
            })
            .unwrap_or_default()
    };
    ui.label(RichText::new("cost along the path (fraction of its length)").small());
    small_plot("path cost", "log10 c").show(ui, |plot| {
        for k in 0..runs.len() {
            let cost = series(k, &|p| p.cost.filter(|c| *c > 0.0).map(f64::log10));
            plot.line(egui_plot::Line::new(label(k, "cost"), cost));
        }
        plot.vline(egui_plot::VLine::new("shown", here));
    });
    let has_ranges = runs
        .iter()
        .filter_map(|r| r.playback())
        .any(|p| p.profile.iter().any(|p| p.ranges.is_some()));
    if !has_ranges {
        return;
    }
    ui.label(RichText::new("tension and force ranges along the path (N)").small());
    small_plot("path ranges", "N").show(ui, |plot| {
        let blue = Color32::from_rgb(90, 150, 240);
        let orange = Color32::from_rgb(240, 150, 60);
        for k in 0..runs.len() {
            let (blue, orange) = if k == 0 {
                (blue, orange)
            } else {
                (blue.gamma_multiply(0.55), orange.gamma_multiply(0.55))
            };
            let lines = [
                (
                    "tension min",
                    blue,
                    series(k, &|p| p.ranges.map(|r| r.tension_low)),
                ),
                (
                    "tension max",
                    blue,
                    series(k, &|p| p.ranges.map(|r| r.tension_high)),
                ),
                (
                    "force min",
                    orange,
                    series(k, &|p| p.ranges.map(|r| r.force_low)),
                ),
                (
                    "force max",
                    orange,
                    series(k, &|p| p.ranges.map(|r| r.force_high)),
                ),
            ];
            for (name, color, points) in lines {
                plot.line(egui_plot::Line::new(label(k, name), points).color(color));
            }
        }
        plot.vline(egui_plot::VLine::new("shown", here));
    });
}

/// A bar of the span `limits`, with `range` drawn in `color` over it (clipped to the bar,
/// which is widened by a tenth on each side so that a range past a limit shows).
fn range_bar(ui: &mut egui::Ui, name: &str, limits: (f64, f64), range: (f64, f64), color: Color32) {
    ui.horizontal(|ui| {
        ui.label(RichText::new(name).small().monospace());
        let (rect, response) =
            ui.allocate_exact_size(egui::vec2(170.0, 10.0), egui::Sense::hover());
        let span = (limits.1 - limits.0).max(1e-12);
        let (lo, hi) = (limits.0 - 0.1 * span, limits.1 + 0.1 * span);
        let x = |v: f64| {
            let t = ((v - lo) / (hi - lo)).clamp(0.0, 1.0) as f32;
            rect.left() + t * rect.width()
        };
        let painter = ui.painter();
        painter.rect_filled(rect, 2.0, Color32::from_gray(50));
        let inner = egui::Rect::from_x_y_ranges(x(limits.0)..=x(limits.1), rect.y_range());
        painter.rect_filled(inner, 0.0, Color32::from_gray(85));
        let bar = egui::Rect::from_x_y_ranges(
            x(range.0)..=x(range.1).max(x(range.0) + 1.0),
            rect.shrink(2.0).y_range(),
        );
        painter.rect_filled(bar, 1.0, color);
        response.on_hover_text(format!(
            "{:.2} .. {:.2} in [{:.2}, {:.2}]",
            range.0, range.1, limits.0, limits.1
        ));
        ui.label(RichText::new(format!("{:.1}..{:.1}", range.0, range.1)).small());
    });
}

/// A small plot in the side panel: no dragging or zooming (the panel scrolls).
fn small_plot(id: &str, y_label: &str) -> egui_plot::Plot<'static> {
    egui_plot::Plot::new(id.to_string())
        .height(110.0)
        .allow_drag(false)
        .allow_zoom(false)
        .allow_scroll(false)
        .y_axis_label(y_label.to_string())
        .legend(egui_plot::Legend::default())
}
