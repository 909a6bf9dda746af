//! The benchmark's pictures. Fig. 6: for one scene, the tension range (top) and the force range (bottom)
//! along the paths, each planner's envelope over its runs as a pair of lines, the limits
//! dashed; and the convergence figure of the anytime planners. Drawn by `plotters` into memory with a font embedded in the binary (so text renders
//! on a machine with no system fonts), encoded as PNG. No file I/O here.

use super::{Entry, PROFILE_STEPS, RangeLimits, Record, envelope};
use plotters::prelude::*;
use plotters::style::FontStyle;
use std::sync::Once;

/// Registers the embedded font under the family name the plots use.
pub(super) fn font() -> &'static str {
    static REGISTER: Once = Once::new();
    REGISTER.call_once(|| {
        // The bytes are a valid TrueType font; a failure would only leave text undrawn.
        let _ = plotters::style::register_font(
            "flycrane-sans",
            FontStyle::Normal,
            epaint_default_fonts::UBUNTU_LIGHT,
        );
    });
    "flycrane-sans"
}

/// One colour per planner, in entry order.
pub(super) const COLOURS: [RGBColor; 6] = [
    RGBColor(214, 39, 40),
    RGBColor(31, 119, 180),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(23, 190, 207),
];

/// The Fig. 6 picture of scene `s` as PNG bytes, `width` × `height` pixels.
pub fn fig6_png(
    (name, limits): (&str, RangeLimits),
    s: usize,
    entries: &[Entry],
    records: &[Record],
    size: (u32, u32),
) -> Result<Vec<u8>, PlotError> {
    png(size, |rgb| {
        draw((name, limits), s, entries, records, size, rgb)
    })
}

/// Points of the convergence figure's time axis.
const CONVERGENCE_POINTS: usize = 80;

/// The convergence figure of scene `s` as PNG bytes: the median best path cost over the
/// runs against time (log axis, from 1 ms to the time limit), one line per planner, drawn
/// where at least half the runs have a path.
pub fn convergence_png(
    name: &str,
    s: usize,
    entries: &[Entry],
    records: &[Record],
    size: (u32, u32),
) -> Result<Vec<u8>, PlotError> {
    png(size, |rgb| {
        draw_convergence(name, s, entries, records, size, rgb)
    })
}

/// A picture of `size` pixels, drawn by `draw` into a white RGB buffer, as PNG bytes.
pub(super) fn png(
    (width, height): (u32, u32),
    draw: impl FnOnce(&mut [u8]) -> Result<(), Box<dyn std::error::Error>>,
) -> Result<Vec<u8>, PlotError> {
    let mut rgb = vec![255u8; width as usize * height as usize * 3];
    draw(&mut rgb).map_err(|e| PlotError(e.to_string()))?;
    encode(width, height, rgb)
}

/// RGB bytes as PNG.
fn encode(width: u32, height: u32, rgb: Vec<u8>) -> Result<Vec<u8>, PlotError> {
    let mut png = Vec::new();
    image::RgbImage::from_raw(width, height, rgb)
        .ok_or_else(|| PlotError("the plot buffer has the wrong size".into()))?
        .write_to(&mut std::io::Cursor::new(&mut png), image::ImageFormat::Png)
        .map_err(|e| PlotError(e.to_string()))?;
    Ok(png)
}

fn draw_convergence(
    name: &str,
    s: usize,
    entries: &[Entry],
    records: &[Record],
    size: (u32, u32),
    rgb: &mut [u8],
) -> Result<(), Box<dyn std::error::Error>> {
    let family = font();
    let mine = || records.iter().filter(|r| r.scene == s);
    let end = mine()
        .map(|r| r.time_s.max(r.progress.last().map_or(0.0, |i| i.time_s)))
        .fold(1e-2, f64::max);
    let start = 1e-3f64.min(end / 10.0);
    let times: Vec<f64> = (0..CONVERGENCE_POINTS)
        .map(|k| start * (end / start).powf(k as f64 / (CONVERGENCE_POINTS - 1) as f64))
        .collect();
    let lines: Vec<Vec<f64>> = (0..entries.len())
        .map(|e| super::anytime::convergence(records, s, e, &times))
        .collect();
    let finite = lines
        .iter()
        .flatten()
        .copied()
        .filter(|c| c.is_finite() && *c > 0.0);
    let (lo, hi) = finite.fold((f64::INFINITY, 0.0f64), |(l, h), c| (l.min(c), h.max(c)));
    let (lo, hi) = if lo.is_finite() {
        (lo / 1.2, hi * 1.2)
    } else {
        (1e-3, 1.0)
    };
    let root = BitMapBackend::with_buffer(rgb, size).into_drawing_area();
    root.fill(&WHITE)?;
    let title = format!("{name}: median best path cost against time");
    let root = root.titled(&title, (family, 22))?;
    let mut chart = ChartBuilder::on(&root)
        .margin(14)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d((start..end).log_scale(), (lo..hi).log_scale())?;
    chart
        .configure_mesh()
        .x_desc("time (s)")
        .y_desc("best cost: MW + w x length")
        .x_label_formatter(&|t| format!("{t}"))
        .y_label_formatter(&|c| format!("{c:.1e}"))
        .label_style((family, 14))
        .axis_desc_style((family, 15))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()?;
    for (e, line) in lines.iter().enumerate() {
        let colour = COLOURS[e % COLOURS.len()];
        let points: Vec<(f64, f64)> = times
            .iter()
            .zip(line)
            .filter(|(_, c)| c.is_finite())
            .map(|(&t, &c)| (t, c))
            .collect();
        if points.is_empty() {
            continue;
        }
        chart
            .draw_series(LineSeries::new(points, colour.stroke_width(2)))?
            .label(entries[e].label())
            .legend(swatch(colour));
    }
    draw_legend(&mut chart, family)?;
    root.present()?;
    Ok(())
}

/// A planner's line in the legend.
pub(super) fn swatch(colour: RGBColor) -> impl Fn((i32, i32)) -> PathElement<(i32, i32)> {
    move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], colour.stroke_width(2))
}

/// The legend of `chart`'s labelled series, top right.
pub(super) fn draw_legend<'a, DB: DrawingBackend + 'a, CT: CoordTranslate>(
    chart: &mut ChartContext<'a, DB, CT>,
    family: &str,
) -> Result<(), Box<dyn std::error::Error>>
where
    DB::ErrorType: 'static,
{
    draw_legend_at(chart, family, SeriesLabelPosition::UpperRight)
}

/// The legend of `chart`'s labelled series, at `position`.
pub(super) fn draw_legend_at<'a, DB: DrawingBackend + 'a, CT: CoordTranslate>(
    chart: &mut ChartContext<'a, DB, CT>,
    family: &str,
    position: SeriesLabelPosition,
) -> Result<(), Box<dyn std::error::Error>>
where
    DB::ErrorType: 'static,
{
    chart
        .configure_series_labels()
        .position(position)
        .label_font((family, 14))
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()?;
    Ok(())
}

/// Why Fig. 6 cannot be drawn (plotters' or the PNG encoder's message).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct PlotError(pub String);

fn draw(
    (name, limits): (&str, RangeLimits),
    s: usize,
    entries: &[Entry],
    records: &[Record],
    size: (u32, u32),
    rgb: &mut [u8],
) -> Result<(), Box<dyn std::error::Error>> {
    let family = font();
    let root = BitMapBackend::with_buffer(rgb, size).into_drawing_area();
    root.fill(&WHITE)?;
    let title = format!("{name}: tension and force ranges along the paths (Fig. 6)");
    let root = root.titled(&title, (family, 22))?;
    let panels = root.split_evenly((2, 1));
    let (f_min, f_max, h) = (limits.tension_min, limits.tension_max, limits.thrust_max);
    let envelopes: Vec<_> = (0..entries.len())
        .map(|e| envelope(records, s, e))
        .collect();
    for (panel, (label, series, limits)) in panels.iter().zip([
        ("cable tension (N)", [0usize, 1], vec![f_min, f_max]),
        ("robot force (N)", [2, 3], vec![h]),
    ]) {
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for env in &envelopes {
            for step in env {
                lo = lo.min(step[series[0]].0);
                hi = hi.max(step[series[1]].1);
            }
        }
        for &l in &limits {
            lo = lo.min(l);
            hi = hi.max(l);
        }
        if !lo.is_finite() || !hi.is_finite() {
            (lo, hi) = (0.0, 1.0);
        }
        let pad = 0.05 * (hi - lo).max(1e-9);
        let mut chart = ChartBuilder::on(panel)
            .margin(12)
            .x_label_area_size(36)
            .y_label_area_size(56)
            .build_cartesian_2d(0f64..(PROFILE_STEPS - 1) as f64, (lo - pad)..(hi + pad))?;
        chart
            .configure_mesh()
            .x_desc("path step")
            .y_desc(label)
            .label_style((family, 14))
            .axis_desc_style((family, 15))
            .light_line_style(RGBColor(235, 235, 235))
            .draw()?;
        for &l in &limits {
            let dashes = (0..PROFILE_STEPS / 2).map(|k| {
                let x = (2 * k) as f64;
                PathElement::new(vec![(x, l), (x + 1.0, l)], BLACK.stroke_width(1))
            });
            chart.draw_series(dashes)?;
        }
        for (e, env) in envelopes.iter().enumerate() {
            if env.is_empty() {
                continue;
            }
            let colour = COLOURS[e % COLOURS.len()];
            let low = env
                .iter()
                .enumerate()
                .map(|(k, v)| (k as f64, v[series[0]].0));
            let high = env
                .iter()
                .enumerate()
                .map(|(k, v)| (k as f64, v[series[1]].1));
            chart
                .draw_series(LineSeries::new(low, colour.stroke_width(2)))?
                .label(entries[e].label())
                .legend(swatch(colour));
            chart.draw_series(LineSeries::new(high, colour.stroke_width(2)))?;
        }
        draw_legend(&mut chart, family)?;
    }
    root.present()?;
    Ok(())
}
