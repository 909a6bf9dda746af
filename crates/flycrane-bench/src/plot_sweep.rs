//! The sweep figure of one swept parameter (`DIR/sweep_<name>.png`): the median planning
//! time (left) and the median mechanical work of the solved runs (right) against the
//! parameter's value, one line per planner (and scene, with several), over the runs of every
//! combination that has that value. An axis is logarithmic where its values are positive
//! and span a decade or more. Drawn into memory; no file I/O here.

use super::anytime::median;
use super::plot::{COLOURS, PlotError, draw_legend, font, png, swatch};
use super::{Bench, Record};
use plotters::prelude::*;

/// One line: its label and its (value, median time, median MW) points.
type Line = (String, Vec<(f64, f64, f64)>);

/// The figure of swept parameter `k` of `bench` as PNG bytes.
pub fn sweep_png(
    bench: &Bench,
    k: usize,
    records: &[Record],
    size: (u32, u32),
) -> Result<Vec<u8>, PlotError> {
    png(size, |rgb| draw(bench, k, records, size, rgb))
}

/// The lines of swept parameter `k`: per scene and planner, the medians at each value.
/// A planner that does not read the parameter ran once, without it: its line is flat.
fn lines(bench: &Bench, k: usize, records: &[Record]) -> Vec<Line> {
    let name = bench.swept.get(k).map_or("", String::as_str);
    let mut values: Vec<f64> = bench
        .entries()
        .iter()
        .filter_map(|e| e.swept_value(name))
        .collect();
    values.sort_by(f64::total_cmp);
    values.dedup();
    let mut planners: Vec<&str> = bench.entries().iter().map(|e| e.name.as_str()).collect();
    planners.dedup();
    let several = bench.scenes.len() > 1;
    let mut out = Vec::new();
    for (s, scene) in bench.scenes.iter().enumerate() {
        for planner in &planners {
            let points = values
                .iter()
                .map(|&v| {
                    let runs: Vec<&Record> = records
                        .iter()
                        .filter(|r| r.scene == s && r.solved)
                        .filter(|r| {
                            let e = &scene.entries[r.entry];
                            e.name == *planner && e.swept_value(name).is_none_or(|x| x == v)
                        })
                        .collect();
                    let time = median(runs.iter().map(|r| Some(r.time_s)));
                    let mw = median(runs.iter().map(|r| r.metrics.map(|m| m.mechanical_work)));
                    (v, time, mw)
                })
                .collect();
            let unread = scene
                .entries
                .iter()
                .any(|e| e.name == *planner && e.swept_value(name).is_none());
            let label = format!(
                "{planner}{}{}",
                if several {
                    format!(" · {}", scene.name)
                } else {
                    String::new()
                },
                if unread { " (does not read it)" } else { "" }
            );
            out.push((label, points));
        }
    }
    out
}

/// An axis over `values`: its span, and whether it is logarithmic (then the span and the
/// points are log10 of the values).
fn axis(values: impl Iterator<Item = f64>) -> (f64, f64, bool) {
    let v: Vec<f64> = values.filter(|x| x.is_finite()).collect();
    let lo = v.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if !lo.is_finite() {
        return (0.0, 1.0, false);
    }
    if lo > 0.0 && hi / lo >= 10.0 {
        let (a, b) = (lo.log10(), hi.log10());
        let pad = 0.05 * (b - a);
        return (a - pad, b + pad, true);
    }
    let pad = 0.05 * (hi - lo).max(hi.abs() * 0.1).max(1e-12);
    (lo - pad, hi + pad, false)
}

/// `v` on an axis (log10 where the axis is logarithmic).
fn at(v: f64, log: bool) -> f64 {
    if log { v.log10() } else { v }
}

fn draw(
    bench: &Bench,
    k: usize,
    records: &[Record],
    size: (u32, u32),
    rgb: &mut [u8],
) -> Result<(), Box<dyn std::error::Error>> {
    let family = font();
    let name = bench.swept.get(k).map_or("?", String::as_str);
    let lines = lines(bench, k, records);
    let root = BitMapBackend::with_buffer(rgb, size).into_drawing_area();
    root.fill(&WHITE)?;
    let root = root.titled(
        &format!("sweep of {name}: medians over the runs"),
        (family, 22),
    )?;
    let panels = root.split_evenly((1, 2));
    let xs = axis(lines.iter().flat_map(|l| l.1.iter().map(|p| p.0)));
    for (panel, (label, pick)) in panels.iter().zip([
        (
            "median planning time (s)",
            (|p: &(f64, f64, f64)| p.1) as fn(&_) -> f64,
        ),
        ("median MW of the solved runs", |p| p.2),
    ]) {
        let ys = axis(lines.iter().flat_map(|l| l.1.iter().map(pick)));
        let mut chart = ChartBuilder::on(panel)
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(72)
            .build_cartesian_2d(xs.0..xs.1, ys.0..ys.1)?;
        let shown = |log: bool| {
            move |v: &f64| {
                let x = if log { 10f64.powf(*v) } else { *v };
                format!("{x:.3}")
            }
        };
        chart
            .configure_mesh()
            .x_desc(name)
            .y_desc(label)
            .x_label_formatter(&shown(xs.2))
            .y_label_formatter(&shown(ys.2))
            .label_style((family, 13))
            .axis_desc_style((family, 15))
            .light_line_style(RGBColor(235, 235, 235))
            .draw()?;
        for (e, (line_label, points)) in lines.iter().enumerate() {
            let colour = COLOURS[e % COLOURS.len()];
            let pts: Vec<(f64, f64)> = points
                .iter()
                .filter(|p| pick(p).is_finite())
                .map(|p| (at(p.0, xs.2), at(pick(p), ys.2)))
                .collect();
            if pts.is_empty() {
                continue;
            }
            chart.draw_series(pts.iter().map(|&p| Circle::new(p, 3, colour.filled())))?;
            chart
                .draw_series(LineSeries::new(pts, colour.stroke_width(2)))?
                .label(line_label.clone())
                .legend(swatch(colour));
        }
        draw_legend(&mut chart, family)?;
    }
    root.present()?;
    Ok(())
}
