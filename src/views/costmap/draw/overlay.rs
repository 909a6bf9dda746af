//! The overlay: the title, the planner's status lines and the cost range, the colour bar of
//! the log cost scale, and a swatch for each thing drawn.

use super::{CostMapContent, CostMapFrameBuilder, OBSTACLE, Q_NEAR, Q_NEW, Q_RAND};
use crate::render::Overlay;
use crate::render::colormap;
use crate::render::frame::{ColorBar, Srgba8};
use crate::render::palette::{GOAL_GHOST, PATH, START_GHOST};

impl CostMapFrameBuilder {
    pub(super) fn overlay(&self, status: &[String], content: &CostMapContent<'_>) -> Overlay {
        let opaque = |c: [u8; 3]| -> Srgba8 { [c[0], c[1], c[2], 255] };
        let steps = 32;
        let (lo, hi) = self.scale.bounds();
        let mut lines = status.to_vec();
        lines.push(format!("cost range {lo:.3e} .. {hi:.3e}"));
        let mut swatches = Vec::new();
        if content.path.is_some() {
            swatches.push(("path".to_string(), opaque(PATH)));
        }
        if content.start.is_some() {
            swatches.push(("start".to_string(), opaque(START_GHOST)));
        }
        if content.goal.is_some() {
            swatches.push(("goal".to_string(), opaque(GOAL_GHOST)));
        }
        if self.has_obstacles {
            swatches.push(("obstacle".to_string(), opaque(OBSTACLE)));
        }
        if let Some(step) = &content.step {
            swatches.push(("q_rand".to_string(), opaque(Q_RAND)));
            swatches.push(("q_near".to_string(), opaque(Q_NEAR)));
            if step.q_new.is_some() {
                swatches.push(("q_new".to_string(), opaque(Q_NEW)));
            }
        }
        Overlay {
            title: self.title.clone(),
            gauges: None,
            lines,
            color_bars: vec![ColorBar {
                title: "landscape and tree: cost (log scale)".into(),
                gradient: (0..steps)
                    .map(|k| {
                        let [r, g, b] = colormap::viridis(k as f32 / (steps - 1) as f32);
                        opaque([r, g, b].map(|x| (x * 255.0).round() as u8))
                    })
                    .collect(),
                low_label: format!("{lo:.2e}"),
                high_label: format!("{hi:.2e}"),
            }],
            swatches,
        }
    }
}
