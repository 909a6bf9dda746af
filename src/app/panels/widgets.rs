//! Small widgets the panels share: a range drawn against its limits.

use egui::{Color32, RichText};

/// A bar of the span `limits`, with `range` drawn in `color` over it (clipped to the bar,
/// which is widened by a tenth on each side so that a range past a limit shows).
pub fn range_bar(
    ui: &mut egui::Ui,
    name: &str,
    limits: (f64, f64),
    range: (f64, f64),
    color: Color32,
) {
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
