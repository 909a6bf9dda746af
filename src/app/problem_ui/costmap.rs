//! A cost map's side panel: a point's two drag fields, and the point shown with what it
//! violates.

use crate::app::panels::RED;
use crate::app::{ProblemUi, ViewerState};
use crate::kinds::costmap::CostMapProblem;
use crate::problem::Problem;
use egui::RichText;

impl ProblemUi for CostMapProblem {
    type Extra = ();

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
