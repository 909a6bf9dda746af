//! The benchmark's pictures. Fig. 6: for one scene, the tension range (top) and the force range (bottom)
//! along the paths, each planner's envelope over its runs as a pair of lines, the limits
//! dashed; and the convergence figure of the anytime planners. Drawn by `plotters` into memory with a font embedded in the binary (so text renders
//! on a machine with no system fonts), encoded as PNG. No file I/O here.

use super::axes::{Axis, draw_legend_beside, draw_limit, draw_mesh, number, split_for_legend};
use flycrane_bench::{Entry, PROFILE_STEPS, RangeLimits, Record, envelope};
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

/// RGB bytes as PNG (8-bit RGB, by the `png` crate the core already reads cost maps with:
/// the `image` crate and its colour management are no part of the headless program).
fn encode(width: u32, height: u32, rgb: Vec<u8>) -> Result<Vec<u8>, PlotError> {
    if rgb.len() != width as usize * height as usize * 3 {
        return Err(PlotError("the plot buffer has the wrong size".into()));
    }
    let failed = |e: png::EncodingError| PlotError(e.to_string());
    let mut bytes = Vec::new();
    let mut encoder = png::Encoder::new(&mut bytes, width, height);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    let mut writer = encoder.write_header().map_err(failed)?;
    writer.write_image_data(&rgb).map_err(failed)?;
    writer.finish().map_err(failed)?;
    Ok(bytes)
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
    let over = |start: f64| -> (Vec<f64>, Vec<Vec<f64>>) {
        let times: Vec<f64> = (0..CONVERGENCE_POINTS)
            .map(|k| start * (end / start).powf(k as f64 / (CONVERGENCE_POINTS - 1) as f64))
            .collect();
        let lines = (0..entries.len())
            .map(|e| flycrane_bench::anytime::convergence(records, s, e, &times))
            .collect();
        (times, lines)
    };
    // The time axis starts where the first line does, not at an arbitrary millisecond.
    let (times, lines) = over(1e-3f64.min(end / 10.0));
    let first = (0..times.len())
        .find(|&k| lines.iter().any(|l: &Vec<f64>| l[k].is_finite()))
        .map_or(times[0], |k| times[k.saturating_sub(1)]);
    let (times, lines) = over(first.min(end / 1.5));
    let costs = lines
        .iter()
        .flatten()
        .copied()
        .filter(|c| c.is_finite() && *c > 0.0);
    let (lo, hi) = costs.fold((f64::INFINITY, 0.0f64), |(l, h), c| (l.min(c), h.max(c)));
    let (lo, hi) = if lo.is_finite() {
        (lo, hi)
    } else {
        (1e-3, 1.0)
    };
    let xs = Axis::logarithmic(times[0], end, 0.01);
    let ys = Axis::logarithmic(lo, hi, 0.08);
    let root = BitMapBackend::with_buffer(rgb, size).into_drawing_area();
    root.fill(&WHITE)?;
    let title = format!("{name}: median best path cost against time");
    let root = root.titled(&title, (family, 22))?;
    let legend = entry_legend(entries);
    let (plot, key) = split_for_legend(&root, &legend, size.0);
    let mut chart = ChartBuilder::on(&plot)
        .margin(14)
        .x_label_area_size(40)
        .y_label_area_size(64)
        .build_cartesian_2d(xs.coord(), ys.coord())?;
    draw_mesh(
        &mut chart,
        (&xs, "time (s)"),
        (&ys, "median best cost: MW + w x length"),
        family,
        (14, 15),
    )?;
    for (line, (_, colour)) in lines.iter().zip(&legend) {
        let points: Vec<(f64, f64)> = times
            .iter()
            .zip(line)
            .filter(|(_, c)| c.is_finite() && **c > 0.0)
            .map(|(&t, &c)| (xs.at(t), ys.at(c)))
            .collect();
        chart.draw_series(LineSeries::new(points, colour.stroke_width(2)))?;
    }
    draw_legend_beside(&key, &legend, family, 40)?;
    root.present()?;
    Ok(())
}

/// Each entry's label and colour, as the legend beside a figure lists them.
pub(super) fn entry_legend(entries: &[Entry]) -> Vec<(String, RGBColor)> {
    entries
        .iter()
        .enumerate()
        .map(|(e, entry)| (entry.label(), COLOURS[e % COLOURS.len()]))
        .collect()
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
    let legend = entry_legend(entries);
    let (plots, key) = split_for_legend(&root, &legend, size.0);
    let panels = plots.split_evenly((2, 1));
    let (f_min, f_max, h) = (limits.tension_min, limits.tension_max, limits.thrust_max);
    let envelopes: Vec<_> = (0..entries.len())
        .map(|e| envelope(records, s, e))
        .collect();
    let panel_specs = [
        (
            "cable tension (N)",
            [0usize, 1],
            vec![(f_min, "tension_min"), (f_max, "tension_max")],
            ["lowest t_min", "highest t_max"],
        ),
        (
            "robot force (N)",
            [2, 3],
            vec![(h, "max_thrust")],
            ["lowest m_ij", "highest m_ij"],
        ),
    ];
    for (panel, (label, series, limits, ends)) in panels.iter().zip(panel_specs) {
        let values = envelopes
            .iter()
            .flatten()
            .flat_map(|step| [step[series[0]].0, step[series[1]].1]);
        let ys = Axis::fitted(values.chain(limits.iter().map(|l| l.0)), false);
        let xs = Axis::linear(0.0, (PROFILE_STEPS - 1) as f64);
        let mut chart = ChartBuilder::on(panel)
            .margin(12)
            .x_label_area_size(36)
            .y_label_area_size(56)
            .build_cartesian_2d(xs.coord(), ys.coord())?;
        draw_mesh(
            &mut chart,
            (&xs, "step along the path (of 100)"),
            (&ys, label),
            family,
            (14, 15),
        )?;
        for &(l, key) in &limits {
            let text = format!("{key} {} N", number(l));
            draw_limit(&mut chart, (0.0, PROFILE_STEPS as f64), l, text, family)?;
        }
        for (e, (env, (_, colour))) in envelopes.iter().zip(&legend).enumerate() {
            let Some(last) = env.last() else { continue };
            let low = env
                .iter()
                .enumerate()
                .map(|(k, v)| (k as f64, v[series[0]].0));
            let high = env
                .iter()
                .enumerate()
                .map(|(k, v)| (k as f64, v[series[1]].1));
            chart.draw_series(LineSeries::new(low, colour.stroke_width(2)))?;
            chart.draw_series(LineSeries::new(high, colour.stroke_width(2)))?;
            // Which line is which, once, at the right end of the first planner's.
            if e > 0 {
                continue;
            }
            let x = (env.len() - 1) as f64;
            let style = (family, 12).into_font().color(&RGBColor(90, 90, 90));
            chart.draw_series([
                EmptyElement::at((x, last[series[0]].0))
                    + Text::new(ends[0], (-80, 4), style.clone()),
                EmptyElement::at((x, last[series[1]].1)) + Text::new(ends[1], (-84, -16), style),
            ])?;
        }
    }
    draw_legend_beside(&key, &legend, family, 40)?;
    root.present()?;
    Ok(())
}
