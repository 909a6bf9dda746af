//! The FlyCrane's side panel: a configuration's nine drag fields (position in metres, angles
//! in degrees), the six tension ranges and three thrusts at the shown configuration, the
//! cost-slice section and the flight section ([`super::flight`]).

use crate::app::panels::slices::SlicePanel;
use crate::app::panels::widgets::range_bar;
use crate::app::panels::{GREEN, RED};
use crate::app::state::ViewerError;
use crate::app::{ProblemUi, ViewerState};
use crate::kinds::flycrane::FlyCraneProblem;
use crate::model::Configuration;
use crate::planners::PlannerId;
use crate::scene::Scene;
use crate::validity::Inspection;
use crate::views::Drawn;
use egui::RichText;

impl ViewerState<FlyCraneProblem> {
    /// The viewer on the FlyCrane `scene` with `algorithm` and `seed`, the scene's `[planner]`
    /// settings, the planner paused.
    pub fn new(
        scene: Scene,
        algorithm: impl Into<PlannerId>,
        seed: u64,
    ) -> Result<Self, ViewerError> {
        Self::with_domain(Drawn::new(FlyCraneProblem::new(scene))?, algorithm, seed)
    }

    /// The scene.
    pub fn scene(&self) -> &Scene {
        self.domain().scene()
    }

    /// Statics, tension and thrust ranges, cost and violations at `q` (what `inspect` prints).
    pub fn inspect(&self, q: &Configuration) -> Inspection {
        self.domain().inspection(q)
    }
}

/// The sections only a FlyCrane scene has, kept between frames.
#[derive(Default)]
pub struct FlyCranePanels {
    /// The cost slice.
    pub slice: SlicePanel,
    /// The flight.
    pub flight: super::flight::FlightPanel,
}

impl ProblemUi for FlyCraneProblem {
    type Extra = FlyCranePanels;

    fn extra_ui(ui: &mut egui::Ui, panels: &mut FlyCranePanels, state: &mut ViewerState<Self>) {
        egui::CollapsingHeader::new("Flight")
            .default_open(false)
            .show(ui, |ui| panels.flight.ui(ui, state));
        let slice = &mut panels.slice;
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
