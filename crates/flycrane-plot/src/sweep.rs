//! The sweep figure of one swept parameter (`DIR/sweep_<name>.png`): the median planning
//! time (left) and the median mechanical work of the solved runs (right) against the
//! parameter's value, one line per planner (and scene, with several), over the runs of every
//! combination that has that value. An axis is logarithmic where its values are positive
//! and span a decade or more ([`Axis`]); a value no run solved is a cross at the foot of the
//! right panel with "0/4 solved", not a gap; the legend stands beside the panels. Drawn into
//! memory; no file I/O here.

use super::axes::{Axis, draw_legend_beside, draw_mesh, split_for_legend};
use super::runs::{COLOURS, PlotError, font, png};
use flycrane_bench::anytime::median;
use flycrane_bench::{Bench, Record};
use plotters::prelude::*;

/// One point of a line: the value, the median time and MW of the solved runs, and how many
/// runs solved of how many.
#[derive(Clone, Copy, Debug)]
struct Point {
    value: f64,
    time: f64,
    mw: f64,
    solved: usize,
    runs: usize,
}

/// What a panel plots of a point.
type Pick = fn(&Point) -> f64;

/// One line: its label and its points.
type Line = (String, Vec<Point>);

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
                    let all: Vec<&Record> = records
                        .iter()
                        .filter(|r| r.scene == s)
                        .filter(|r| {
                            let e = &scene.entries[r.entry];
                            e.name == *planner && e.swept_value(name).is_none_or(|x| x == v)
                        })
                        .collect();
                    let solved: Vec<&&Record> = all.iter().filter(|r| r.solved).collect();
                    Point {
                        value: v,
                        time: median(solved.iter().map(|r| Some(r.time_s))),
                        mw: median(solved.iter().map(|r| r.metrics.map(|m| m.mechanical_work))),
                        solved: solved.len(),
                        runs: all.len(),
                    }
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
        &format!("sweep of {name}: medians over the solved runs"),
        (family, 22),
    )?;
    let legend: Vec<(String, RGBColor)> = lines
        .iter()
        .enumerate()
        .map(|(e, l)| (l.0.clone(), COLOURS[e % COLOURS.len()]))
        .collect();
    let (plots, key) = split_for_legend(&root, &legend, size.0);
    let panels = plots.split_evenly((1, 2));
    let xs = Axis::fitted(lines.iter().flat_map(|l| l.1.iter().map(|p| p.value)), true);
    let panel_specs: [(&str, Pick); 2] = [
        ("median planning time, solved runs (s)", |p| p.time),
        ("median MW, solved runs", |p| p.mw),
    ];
    for (panel, (label, pick)) in panels.iter().zip(panel_specs) {
        let ys = Axis::fitted(lines.iter().flat_map(|l| l.1.iter().map(pick)), true);
        // Room below the data for the unsolved values' crosses.
        let ys = Axis {
            lo: ys.lo - 0.08 * (ys.hi - ys.lo),
            ..ys
        };
        let mut chart = ChartBuilder::on(panel)
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(64)
            .build_cartesian_2d(xs.coord(), ys.coord())?;
        draw_mesh(&mut chart, (&xs, name), (&ys, label), family, (13, 15))?;
        let foot = ys.lo + 0.03 * (ys.hi - ys.lo);
        for (e, (_, points)) in lines.iter().enumerate() {
            let colour = COLOURS[e % COLOURS.len()];
            let pts: Vec<(f64, f64)> = points
                .iter()
                .filter(|p| pick(p).is_finite())
                .map(|p| (xs.at(p.value), ys.at(pick(p))))
                .collect();
            chart.draw_series(pts.iter().map(|&p| Circle::new(p, 3, colour.filled())))?;
            chart.draw_series(LineSeries::new(pts, colour.stroke_width(2)))?;
            for p in points.iter().filter(|p| p.solved == 0) {
                let text = format!("{}/{} solved", p.solved, p.runs);
                let style = (family, 12).into_font().color(&colour);
                chart.draw_series([EmptyElement::at((xs.at(p.value), foot))
                    + Cross::new((0, 0), 5, colour.stroke_width(2))
                    + Text::new(text, (-8, -22), style)])?;
            }
        }
    }
    draw_legend_beside(&key, &legend, family, 40)?;
    root.present()?;
    Ok(())
}
