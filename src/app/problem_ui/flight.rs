//! The FlyCrane's "Flight" section: the shown path scheduled as `flycrane fly` schedules it
//! (docs/design.md §Flight), its duration against a constant speed, a time cursor that plays
//! the flight in real time (or faster), the crane drawn where the flight has it, the binding
//! constraint there, and the tensions and thrusts against time with their limits.

use crate::app::ViewerState;
use crate::app::panels::plots::small_plot;
use crate::flight::{Sample, Schedule};
use crate::kinds::flycrane::FlyCraneProblem;
use crate::model::Configuration;
use crate::validity::Validator;
use egui::RichText;

/// The speeds the panel offers, flight seconds per second.
const SPEEDS: [f64; 4] = [1.0, 2.0, 4.0, 8.0];

/// Samples per second in the plots.
const PLOT_RATE: f64 = 20.0;

/// A scheduled flight and its place.
struct Flown {
    /// The path it was scheduled from (a new path drops it).
    path: Vec<Configuration>,
    schedule: Schedule,
    samples: Vec<Sample>,
}

/// The section's state, kept between frames.
#[derive(Default)]
pub struct FlightPanel {
    flown: Option<Flown>,
    /// Why the last schedule failed.
    error: Option<String>,
    /// The time shown, s.
    pub t: f64,
    /// Moving on its own.
    pub playing: bool,
    /// Flight seconds per second.
    pub speed: f64,
}

impl FlightPanel {
    /// The section, under its header.
    pub fn ui(&mut self, ui: &mut egui::Ui, state: &mut ViewerState<FlyCraneProblem>) {
        if self.speed == 0.0 {
            self.speed = 1.0;
        }
        if let Some(flown) = &self.flown
            && state.path() != Some(flown.path.as_slice())
        {
            // The path changed (a new run, the raw path shown): the flight no longer applies.
            self.flown = None;
            self.playing = false;
            state.set_shown_override(None);
        }
        let Some(path) = state.path() else {
            ui.label(RichText::new("plan a path first").small().weak());
            return;
        };
        if self.flown.is_none() {
            if ui
                .button("Schedule the flight")
                .on_hover_text(
                    "as fast as the wrench ellipsoid's κ share and the robots' limits allow",
                )
                .clicked()
            {
                let path = path.to_vec();
                self.schedule(state, path);
            }
            if let Some(why) = &self.error {
                ui.label(RichText::new(why).small().color(crate::app::panels::RED));
            }
            return;
        }
        self.controls_ui(ui, state);
    }

    /// Schedules `path` in `state`'s scene.
    fn schedule(&mut self, state: &mut ViewerState<FlyCraneProblem>, path: Vec<Configuration>) {
        let scene = state.scene();
        let validator = Validator::new(scene);
        match Schedule::new(scene, &validator, &path, scene.dynamics.kappa) {
            Ok(schedule) => {
                let samples = schedule.samples(scene, PLOT_RATE);
                self.t = 0.0;
                self.playing = false;
                self.error = None;
                state.set_shown_override(Some(schedule.configuration_at(0.0)));
                self.flown = Some(Flown {
                    path,
                    schedule,
                    samples,
                });
            }
            Err(e) => self.error = Some(format!("no flight: {e}")),
        }
    }

    /// The duration, the cursor, play and speed, the binding constraint and the plots.
    fn controls_ui(&mut self, ui: &mut egui::Ui, state: &mut ViewerState<FlyCraneProblem>) {
        let Some((duration, constant, kappa)) = self.flown.as_ref().map(|f| {
            let s = &f.schedule;
            (s.duration(), s.constant_speed.duration(), s.kappa)
        }) else {
            return;
        };
        let ratio = constant / duration;
        ui.label(
            RichText::new(format!(
                "{duration:.2} s (κ {kappa}); a constant speed under the same limits takes \
                 {ratio:.2}x"
            ))
            .small(),
        );
        if self.playing {
            let dt = ui.ctx().input(|i| f64::from(i.stable_dt)).min(0.1);
            self.t += dt * self.speed;
            if self.t >= duration {
                (self.t, self.playing) = (duration, false);
            }
            ui.ctx().request_repaint();
        }
        let label = ui.label(RichText::new("t flight time (s)").small());
        ui.horizontal(|ui| {
            if ui
                .button(if self.playing { "Stop" } else { "Fly" })
                .clicked()
            {
                if self.t >= duration {
                    self.t = 0.0;
                }
                self.playing = !self.playing;
            }
            ui.add(egui::Slider::new(&mut self.t, 0.0..=duration).max_decimals(2))
                .labelled_by(label.id);
        });
        ui.horizontal(|ui| {
            ui.label(RichText::new("speed").small());
            for s in SPEEDS {
                ui.selectable_value(&mut self.speed, s, format!("{s}x"));
            }
        });
        let Some(flown) = &self.flown else {
            return;
        };
        let sample = flown.schedule.sample(state.scene(), self.t);
        ui.label(
            RichText::new(format!(
                "binding: {} at {:.0}% of its limit",
                sample.binding.0.name(),
                100.0 * sample.binding.1
            ))
            .small(),
        );
        state.set_shown_override(Some(sample.q));
        self.plots_ui(ui, state);
    }

    /// Tensions and thrusts against time, limits and the cursor.
    fn plots_ui(&self, ui: &mut egui::Ui, state: &ViewerState<FlyCraneProblem>) {
        let Some(flown) = &self.flown else {
            return;
        };
        let p = state.scene().crane.params();
        let plot = |id: &str, y: &str| small_plot(id, y).x_axis_label("t (s)");
        let t = self.t;
        plot("flight tensions", "tension (N)").show(ui, |plot| {
            for i in 0..6 {
                let points: Vec<[f64; 2]> =
                    flown.samples.iter().map(|s| [s.t, s.tensions[i]]).collect();
                plot.line(egui_plot::Line::new(format!("cable {}", i + 1), points));
            }
            plot.hline(egui_plot::HLine::new("tension_min", p.tension_min[0]));
            plot.hline(egui_plot::HLine::new("tension_max", p.tension_max[0]));
            plot.vline(egui_plot::VLine::new("t", t));
        });
        plot("flight thrusts", "thrust (N)").show(ui, |plot| {
            for k in 0..3 {
                let points: Vec<[f64; 2]> =
                    flown.samples.iter().map(|s| [s.t, s.thrusts[k]]).collect();
                plot.line(egui_plot::Line::new(format!("robot {}", k + 1), points));
            }
            plot.hline(egui_plot::HLine::new("max_thrust", p.max_thrust[0]));
            plot.vline(egui_plot::VLine::new("t", t));
        });
    }
}
