//! The viewer's egui side: the side panel (planner choice, run / pause / step / reset, the
//! parameter sliders generated from the one parameter table, the live statistics, the
//! screenshot button), the 3-D viewport (the renderer's picture shown as an image, with the
//! camera's mouse controls) and the keyboard shortcuts. It changes the [`ViewerState`] and
//! returns what only the window can do (a screenshot, quitting); it draws nothing itself.

use super::state::ViewerState;
use crate::planner::Algorithm;
use crate::planner::parameters::{Kind, Parameter, parameter};
use egui::{Color32, RichText};

/// The parameters the side panel has sliders for, in order (names in the parameter table).
pub const SLIDERS: &[&str] = &[
    "temperature_rate",
    "refinement_ratio",
    "step",
    "initial_temperature",
    "goal_bias",
    "max_cost",
];

/// Width of the side panel, points.
pub const PANEL_WIDTH: f32 = 300.0;

/// What the UI asks of the window this frame.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Actions {
    /// Write a screenshot of the window.
    pub screenshot: bool,
    /// Close the window.
    pub quit: bool,
}

impl Actions {
    fn merge(&mut self, other: Actions) {
        self.screenshot |= other.screenshot;
        self.quit |= other.quit;
    }
}

/// The UI's own state: what is shown, not what is planned.
#[derive(Clone, Debug)]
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
    /// The whole window: the side panel on the left, the 3-D view (`viewport`, the egui
    /// texture of the renderer's picture, once there is one) in the rest. Returns the
    /// actions and the 3-D view's size in points.
    pub fn show(
        &mut self,
        ui: &mut egui::Ui,
        state: &mut ViewerState,
        viewport: Option<egui::TextureId>,
    ) -> (Actions, egui::Vec2) {
        let mut actions = self.shortcuts(ui.ctx(), state);
        egui::Panel::left("controls")
            .resizable(false)
            .exact_size(PANEL_WIDTH)
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| {
                    actions.merge(self.controls_ui(ui, state));
                });
            });
        let mut size = egui::Vec2::ZERO;
        egui::CentralPanel::default()
            .frame(egui::Frame::NONE)
            .show(ui, |ui| {
                size = self.viewport_ui(ui, state, viewport);
            });
        (actions, size)
    }

    /// Keyboard shortcuts (when no text field has the keyboard): space run/pause, S step,
    /// R reset, F fit, F12 screenshot, Escape quit.
    pub fn shortcuts(&mut self, ctx: &egui::Context, state: &mut ViewerState) -> Actions {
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
            self.reset(state);
        }
        if pressed(egui::Key::F) {
            state.fit_camera(self.aspect);
        }
        actions.screenshot = pressed(egui::Key::F12);
        actions.quit = pressed(egui::Key::Escape);
        actions
    }

    fn reset(&mut self, state: &mut ViewerState) {
        if let Err(e) = state.reset() {
            state.notice = Some(e.to_string());
        }
    }

    /// The side panel's contents.
    pub fn controls_ui(&mut self, ui: &mut egui::Ui, state: &mut ViewerState) -> Actions {
        let mut actions = Actions::default();
        ui.heading(state.scene().name.as_str());
        ui.label(RichText::new(state.scene().source.as_str()).small());
        self.scene_ui(ui, state);
        ui.separator();

        ui.horizontal(|ui| {
            ui.label("planner");
            let mut algorithm = state.algorithm();
            ui.selectable_value(&mut algorithm, Algorithm::Rrt, "RRT");
            ui.selectable_value(&mut algorithm, Algorithm::Trrt, "T-RRT");
            if algorithm != state.algorithm() {
                state.set_algorithm(algorithm);
                self.reset(state);
                state.notice = None;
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
                self.reset(state);
            }
        });
        ui.separator();

        ui.label(RichText::new("Parameters").strong());
        for name in SLIDERS {
            if let Some(p) = parameter(name) {
                parameter_ui(ui, state, p);
            }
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
            ui.label(RichText::new(notice).color(Color32::from_rgb(240, 190, 80)));
        }
        ui.separator();

        stats_ui(ui, state);
        ui.separator();
        if state.playback().is_some() {
            playback_ui(ui, state);
            ui.separator();
        }
        egui::CollapsingHeader::new("Plots")
            .default_open(true)
            .show(ui, |ui| plots_ui(ui, state));

        ui.horizontal(|ui| {
            if ui.button("Screenshot").on_hover_text("F12").clicked() {
                actions.screenshot = true;
            }
            ui.checkbox(&mut self.legend, "legend");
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

    /// Opening a scene: one of `scenes/`, or a file named in the field; an error is shown
    /// and the scene kept.
    fn scene_ui(&mut self, ui: &mut egui::Ui, state: &mut ViewerState) {
        let mut open = None;
        if !self.scene_files.is_empty() {
            egui::ComboBox::from_label("scenes/")
                .selected_text("open a scene")
                .show_ui(ui, |ui| {
                    for f in &self.scene_files {
                        if ui.selectable_label(false, f.as_str()).clicked() {
                            open = Some(f.clone());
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
                open = Some(self.scene_path.clone());
            }
        });
        if let Some(path) = open {
            match state.open_scene(std::path::Path::new(path.trim())) {
                Ok(()) => {
                    self.scene_error = None;
                    state.fit_camera(self.aspect);
                }
                Err(e) => self.scene_error = Some(e),
            }
        }
        if let Some(e) = &self.scene_error {
            ui.label(
                RichText::new(e)
                    .color(Color32::from_rgb(230, 70, 60))
                    .small(),
            );
        }
    }

    /// The 3-D view: the renderer's picture filling the space left, the camera's mouse
    /// controls (left drag orbits, right or middle drag pans, the wheel zooms). Returns its
    /// size in points.
    pub fn viewport_ui(
        &mut self,
        ui: &mut egui::Ui,
        state: &mut ViewerState,
        viewport: Option<egui::TextureId>,
    ) -> egui::Vec2 {
        let rect = ui.available_rect_before_wrap();
        let response = ui.allocate_rect(rect, egui::Sense::click_and_drag());
        if rect.height() > 0.0 {
            self.aspect = rect.width() / rect.height();
        }
        if let Some(texture) = viewport {
            let uv = egui::Rect::from_min_max(egui::pos2(0.0, 0.0), egui::pos2(1.0, 1.0));
            ui.painter().image(texture, rect, uv, Color32::WHITE);
        }
        let delta = response.drag_delta();
        let height = rect.height().max(1.0);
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
        rect.size()
    }
}

/// One parameter's slider, its range and scale from the parameter table; a change goes to
/// the state (live on the running planner, or at the next reset).
fn parameter_ui(ui: &mut egui::Ui, state: &mut ViewerState, p: &Parameter) {
    let Some(mut value) = state.settings().get(p.name) else {
        return;
    };
    let (low, high) = p.slider;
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
        if !p.unit.is_empty() && p.unit != "cost" {
            slider = slider.suffix(format!(" {}", p.unit));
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

fn stats_ui(ui: &mut egui::Ui, state: &ViewerState) {
    let s = state.stats();
    let status = match state.outcome_text() {
        Some(t) => t,
        None if s.running => "running".into(),
        None => "paused".into(),
    };
    ui.label(RichText::new(status).strong());
    egui::Grid::new("stats").num_columns(2).show(ui, |ui| {
        let mut row = |name: &str, value: String| {
            ui.label(name);
            ui.label(RichText::new(value).monospace());
            ui.end_row();
        };
        row("N nodes", s.nodes.to_string());
        row("X expansions", s.expansions.to_string());
        let temps: Vec<String> = s.temperatures.iter().map(|t| format!("{t:.2e}")).collect();
        row("temperature", temps.join(" / "));
        row(
            "cost range",
            s.cost_bounds
                .map_or("-".into(), |(lo, hi)| format!("{lo:.2e} .. {hi:.2e}")),
        );
        row(
            "uphill acc/rej",
            format!("{} / {}", s.uphill_accepted, s.uphill_rejected),
        );
        row("elapsed", format!("{:.2} s", s.elapsed_s));
        row("expansions/s", format!("{:.0}", s.expansions_per_s));
        if let Some(raw) = state.raw_path() {
            let smoothed = state
                .smoothed_path()
                .map_or("smoothing…".into(), |p| format!("{} smoothed", p.len()));
            row("path", format!("{} raw, {smoothed}", raw.len()));
        }
    });
}

/// The path's playback: a slider and a play button move the crane along the path; at the
/// shown configuration, the six tension ranges against [f_min, f_max], the three thrusts
/// against their maxima, and the cost.
fn playback_ui(ui: &mut egui::Ui, state: &mut ViewerState) {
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
    let q = state.shown_configuration();
    let report = state.inspect(&q);
    let params = state.scene().crane.params();
    let red = Color32::from_rgb(230, 70, 60);
    let green = Color32::from_rgb(90, 190, 110);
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
                    if inside { green } else { red },
                );
            }
        }
        _ => {
            ui.label(RichText::new("statically infeasible here").color(red));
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
                if *t <= h { green } else { red },
            );
        }
    }
    let cost = report
        .cost
        .map_or("infeasible".into(), |c| format!("{c:.4e}"));
    ui.label(format!("cost {cost}"));
    if !report.valid {
        for v in &report.violations {
            ui.label(RichText::new(v).color(red).small());
        }
    }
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

/// The temperature against the iterations; after a solution, the cost along the path and
/// the tension and force ranges along it (the paper's Fig. 6 for this one path), with the
/// playback's place marked.
fn plots_ui(ui: &mut egui::Ui, state: &ViewerState) {
    let temperature: Vec<[f64; 2]> = state
        .temperature_history()
        .iter()
        .filter(|p| p[1] > 0.0)
        .map(|p| [p[0], p[1].log10()])
        .collect();
    ui.label(RichText::new("temperature against expansions X").small());
    small_plot("temperature", "log10 T").show(ui, |plot| {
        plot.line(egui_plot::Line::new("T (start tree)", temperature));
    });
    let Some(playback) = state.playback() else {
        return;
    };
    let here = playback.fraction;
    let series = |f: &dyn Fn(&super::state::ProfilePoint) -> Option<f64>| -> Vec<[f64; 2]> {
        playback
            .profile
            .iter()
            .filter_map(|p| f(p).map(|v| [p.fraction, v]))
            .collect()
    };
    ui.label(RichText::new("cost along the path (fraction of its length)").small());
    let cost = series(&|p| p.cost.filter(|c| *c > 0.0).map(f64::log10));
    small_plot("path cost", "log10 c").show(ui, |plot| {
        plot.line(egui_plot::Line::new("cost", cost));
        plot.vline(egui_plot::VLine::new("shown", here));
    });
    ui.label(RichText::new("tension and force ranges along the path (N)").small());
    let tension_low = series(&|p| p.ranges.map(|r| r.tension_low));
    let tension_high = series(&|p| p.ranges.map(|r| r.tension_high));
    let force_low = series(&|p| p.ranges.map(|r| r.force_low));
    let force_high = series(&|p| p.ranges.map(|r| r.force_high));
    small_plot("path ranges", "N").show(ui, |plot| {
        let blue = Color32::from_rgb(90, 150, 240);
        let orange = Color32::from_rgb(240, 150, 60);
        plot.line(egui_plot::Line::new("tension min", tension_low).color(blue));
        plot.line(egui_plot::Line::new("tension max", tension_high).color(blue));
        plot.line(egui_plot::Line::new("force min", force_low).color(orange));
        plot.line(egui_plot::Line::new("force max", force_high).color(orange));
        plot.vline(egui_plot::VLine::new("shown", here));
    });
}
