//! The 2-D overlay: an egui panel (title, lines of text, colour bars, swatches) laid out from
//! an [`Overlay`] and drawn by egui-wgpu into the same target as the 3-D picture, after it
//! (egui's pass has no depth buffer, so it simply paints over). It owns the egui context and
//! egui-wgpu's renderer; it knows nothing of what the text means.

use super::frame::{Overlay, Srgba8};
use egui::{Color32, Pos2, Rect, Vec2};

/// Draws overlays with egui.
pub struct OverlayRenderer {
    ctx: egui::Context,
    renderer: egui_wgpu::Renderer,
}

/// egui pixels per point for a target of `size` pixels: text scales with the picture's
/// height, and shrinks in a narrow one (a compare view, half a window wide) so that the panel
/// (about 280 points wide) keeps to about two fifths of the width, up to the largest
/// picture (8192 pixels: 11.7 pixels per point).
pub fn pixels_per_point(size: [u32; 2]) -> f32 {
    let [w, h] = size.map(|v| v as f32);
    (h / 600.0).min(w / 700.0).clamp(0.5, 14.0)
}

/// Records the painting of egui's `primitives` (their buffers already updated) by `renderer`
/// into `view`, in one render pass of `encoder` that first `load`s the target: cleared, or
/// kept to paint over. The viewer's window paints its whole UI this way.
pub fn paint_egui(
    renderer: &egui_wgpu::Renderer,
    encoder: &mut wgpu::CommandEncoder,
    view: &wgpu::TextureView,
    load: wgpu::LoadOp<wgpu::Color>,
    primitives: &[egui::ClippedPrimitive],
    screen: &egui_wgpu::ScreenDescriptor,
) {
    let mut pass = encoder
        .begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("egui"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations {
                    load,
                    store: wgpu::StoreOp::Store,
                },
            })],
            depth_stencil_attachment: None,
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        })
        .forget_lifetime();
    renderer.render(&mut pass, primitives, screen);
}

fn color(c: Srgba8) -> Color32 {
    Color32::from_rgba_unmultiplied(c[0], c[1], c[2], c[3])
}

fn overlay_ui(ui: &mut egui::Ui, overlay: &Overlay) {
    let frame = egui::Frame::new()
        .fill(Color32::from_black_alpha(170))
        .corner_radius(6.0)
        .inner_margin(8.0);
    frame.show(ui, |ui| {
        ui.set_max_width(260.0);
        let white = Color32::from_gray(235);
        ui.label(
            egui::RichText::new(&overlay.title)
                .heading()
                .color(white)
                .strong(),
        );
        for line in &overlay.lines {
            ui.label(egui::RichText::new(line).color(white).monospace());
        }
        for bar in &overlay.color_bars {
            ui.add_space(4.0);
            ui.label(egui::RichText::new(&bar.title).color(white));
            let (rect, _) = ui.allocate_exact_size(Vec2::new(220.0, 12.0), egui::Sense::hover());
            let n = bar.gradient.len().max(1);
            let step = rect.width() / n as f32;
            for (k, c) in bar.gradient.iter().enumerate() {
                let x0 = rect.left() + step * k as f32;
                let cell = Rect::from_min_max(
                    Pos2::new(x0, rect.top()),
                    Pos2::new(x0 + step + 0.5, rect.bottom()),
                );
                ui.painter().rect_filled(cell, 0.0, color(*c));
            }
            ui.horizontal(|ui| {
                ui.set_width(220.0);
                ui.label(egui::RichText::new(&bar.low_label).color(white).small());
                ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| {
                    ui.label(egui::RichText::new(&bar.high_label).color(white).small());
                });
            });
        }
        if let Some(g) = &overlay.gauges {
            gauges_ui(ui, g, white);
        }
        if !overlay.swatches.is_empty() {
            ui.add_space(4.0);
            ui.horizontal_wrapped(|ui| {
                for (name, c) in &overlay.swatches {
                    let (rect, _) =
                        ui.allocate_exact_size(Vec2::new(12.0, 12.0), egui::Sense::hover());
                    ui.painter().rect_filled(rect, 2.0, color(*c));
                    ui.label(egui::RichText::new(name).color(white).small());
                }
            });
        }
    });
}

/// The range bars: a title, then per bar its label, the axis with the range filled, and the
/// range in words.
fn gauges_ui(ui: &mut egui::Ui, gauges: &super::frame::Gauges, text: Color32) {
    ui.add_space(4.0);
    ui.label(egui::RichText::new(&gauges.title).color(text));
    for g in &gauges.bars {
        ui.horizontal(|ui| {
            ui.label(
                egui::RichText::new(&g.label)
                    .color(text)
                    .small()
                    .monospace(),
            );
            let (rect, _) = ui.allocate_exact_size(Vec2::new(110.0, 10.0), egui::Sense::hover());
            ui.painter().rect_filled(rect, 2.0, Color32::from_gray(70));
            let at = |f: f32| rect.left() + rect.width() * f.clamp(0.0, 1.0);
            let fill = Rect::from_min_max(
                Pos2::new(at(g.low), rect.top()),
                Pos2::new(at(g.high).max(at(g.low) + 1.5), rect.bottom()),
            );
            ui.painter().rect_filled(fill, 2.0, color(g.color));
            ui.label(
                egui::RichText::new(&g.value)
                    .color(text)
                    .small()
                    .monospace(),
            );
        });
    }
}

impl OverlayRenderer {
    /// An overlay renderer for targets of `format` (egui prefers a non-sRGB view).
    pub fn new(device: &wgpu::Device, format: wgpu::TextureFormat) -> Self {
        let ctx = egui::Context::default();
        ctx.set_visuals(egui::Visuals::dark());
        // One frame is all a picture gets: nothing may still be animating.
        ctx.all_styles_mut(|s| s.animation_time = 0.0);
        let options = egui_wgpu::RendererOptions {
            dithering: false,
            ..Default::default()
        };
        Self {
            ctx,
            renderer: egui_wgpu::Renderer::new(device, format, options),
        }
    }

    /// Lays out `overlay` for a `size` target and records its drawing into `encoder`, loading
    /// (not clearing) `view`.
    pub fn render(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        encoder: &mut wgpu::CommandEncoder,
        view: &wgpu::TextureView,
        size: [u32; 2],
        overlay: &Overlay,
    ) {
        let ppp = pixels_per_point(size);
        let make_input = || {
            let mut raw = egui::RawInput {
                screen_rect: Some(Rect::from_min_size(
                    Pos2::ZERO,
                    Vec2::new(size[0] as f32, size[1] as f32) / ppp,
                )),
                time: Some(0.0),
                ..Default::default()
            };
            raw.viewports
                .entry(egui::ViewportId::ROOT)
                .or_default()
                .native_pixels_per_point = Some(ppp);
            raw
        };
        // Two passes: egui sizes a new area invisibly in its first.
        let mut output = None;
        let mut delta = egui::TexturesDelta::default();
        for _ in 0..2 {
            let out = self.ctx.run_ui(make_input(), |ui| {
                egui::Area::new(egui::Id::unique("flycrane overlay"))
                    .fixed_pos(Pos2::new(8.0, 8.0))
                    .fade_in(false)
                    .show(ui.ctx(), |ui| overlay_ui(ui, overlay));
            });
            let mut out = out;
            delta.append(std::mem::take(&mut out.textures_delta));
            output = Some(out);
        }
        let Some(output) = output else {
            delta.clear();
            return;
        };
        let primitives = self.ctx.tessellate(output.shapes, output.pixels_per_point);
        let mut set: Vec<_> = delta.set.drain().collect();
        set.sort_by_key(|(id, _)| format!("{id:?}"));
        for (id, images) in &set {
            for image in images {
                self.renderer.update_texture(device, queue, *id, image);
            }
        }
        let screen = egui_wgpu::ScreenDescriptor {
            size_in_pixels: size,
            pixels_per_point: output.pixels_per_point,
        };
        let extra = self
            .renderer
            .update_buffers(device, queue, encoder, &primitives, &screen);
        if !extra.is_empty() {
            queue.submit(extra);
        }
        let load = wgpu::LoadOp::Load;
        paint_egui(&self.renderer, encoder, view, load, &primitives, &screen);
        for id in delta.free.drain() {
            self.renderer.free_texture(&id);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::pixels_per_point;

    #[test]
    fn text_follows_the_height_and_shrinks_in_a_narrow_view() {
        assert_eq!(pixels_per_point([1280, 720]), 1.2);
        // A compare view, half a 1400-pixel window: the panel keeps to two fifths of it.
        let half = pixels_per_point([550, 800]);
        assert!(half < pixels_per_point([1100, 800]));
        assert!(280.0 * half <= 0.41 * 550.0, "{half}");
        assert_eq!(pixels_per_point([100, 100]), 0.5);
        // At 8000 pixels the panel keeps its share of the picture, not a corner's.
        assert_eq!(pixels_per_point([8000, 8000]), 8000.0 / 700.0);
    }
}
