//! The suite benchmark's pictures (`bench --suite`): `suite_success.png`, the fraction of
//! the runs with a first path against time (log time axis), one panel per family and one
//! over all of them, one line per planner; and `suite_mw.png`, the mechanical work of the
//! final path (after smoothing) per family and planner, log scale, each planner's runs as a
//! box (quartiles, median) with whiskers to the extremes over its points. Families as
//! [`flycrane_bench::families::groups`] makes them. Axes and legends as [`super::axes`] draws them
//! (decade ticks, short labels, the legend beside the data). Drawn into memory; no file I/O
//! here.

use super::axes::{Axis, Ticked, draw_legend_beside, draw_mesh, split_for_legend};
use super::runs::{PlotError, entry_legend, font, png};
use flycrane_bench::families::{ALL, final_mw, groups, solved_by};
use flycrane_bench::{Bench, Record};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// One panel's size in the success figure, pixels.
const PANEL: (u32, u32) = (440, 330);

/// A family as the pictures take it: its name and its scenes.
type Group<'a> = (&'a str, Vec<usize>);

/// `n problems`, or `1 problem`.
fn problems(n: usize) -> String {
    if n == 1 {
        "1 problem".to_string()
    } else {
        format!("{n} problems")
    }
}

/// The families, then (with more than one) all of them together.
fn panels(bench: &Bench) -> Vec<Group<'_>> {
    let mut out = groups(bench);
    if out.len() > 1 {
        let all = out.iter().flat_map(|(_, s)| s.clone()).collect();
        out.push((ALL, all));
    }
    out
}

/// The time axis: from the earliest first path (or 0.01 s with none) to the time limit
/// (the longest run where there is none).
fn time_axis(bench: &Bench, records: &[Record]) -> (f64, f64) {
    let limit = bench.time_limit();
    let end = if limit.is_finite() {
        limit
    } else {
        records.iter().map(|r| r.time_s).fold(1e-2, f64::max)
    };
    let first = records
        .iter()
        .filter_map(solved_by)
        .filter(|&t| t > 0.0)
        .fold(f64::INFINITY, f64::min);
    let start = if first.is_finite() { first * 0.9 } else { 1e-2 };
    (start.min(end / 10.0).max(1e-6), end)
}

/// The solved fraction of entry `e` on `scenes` against time, as the corners of its steps
/// from `start` to `end`.
fn steps(
    records: &[Record],
    scenes: &[usize],
    e: usize,
    (start, end): (f64, f64),
) -> Vec<(f64, f64)> {
    let mine: Vec<&Record> = records
        .iter()
        .filter(|r| r.entry == e && scenes.contains(&r.scene))
        .collect();
    let n = mine.len().max(1) as f64;
    let mut times: Vec<f64> = mine.iter().filter_map(|r| solved_by(r)).collect();
    times.sort_by(f64::total_cmp);
    let mut points = vec![(start, 0.0)];
    for (k, t) in times.iter().enumerate() {
        let t = t.clamp(start, end);
        points.push((t, k as f64 / n));
        points.push((t, (k + 1) as f64 / n));
    }
    points.push((end, times.len() as f64 / n));
    points
}

/// `suite_success.png` of `bench`: a panel per family (and one over all), in a grid.
pub fn success_png(bench: &Bench, records: &[Record]) -> Result<Vec<u8>, PlotError> {
    let n = panels(bench).len().max(1) as u32;
    let cols = (n as f64).sqrt().ceil() as u32;
    let rows = n.div_ceil(cols);
    let size = (PANEL.0 * cols, PANEL.1 * rows + 40);
    png(size, |rgb| {
        draw_success(bench, records, (rows, cols), size, rgb)
    })
}

fn draw_success(
    bench: &Bench,
    records: &[Record],
    grid: (u32, u32),
    size: (u32, u32),
    rgb: &mut [u8],
) -> Result<(), Box<dyn std::error::Error>> {
    let family = font();
    let legend = entry_legend(bench.entries());
    let axis = time_axis(bench, records);
    let xs = Axis::logarithmic(axis.0, axis.1, 0.0);
    let ys = Axis::linear(0.0, 1.05);
    let root = BitMapBackend::with_buffer(rgb, size).into_drawing_area();
    root.fill(&WHITE)?;
    let root = root.titled(
        "solved fraction against time, per family (first path by t)",
        (family, 22),
    )?;
    let (plots, key) = split_for_legend(&root, &legend, size.0);
    let areas = plots.split_evenly((grid.0 as usize, grid.1 as usize));
    for ((name, scenes), area) in panels(bench).into_iter().zip(&areas) {
        let mut chart = ChartBuilder::on(area)
            .caption(format!("{name} ({})", problems(scenes.len())), (family, 16))
            .margin(10)
            .x_label_area_size(34)
            .y_label_area_size(48)
            .build_cartesian_2d(xs.coord(), ys.coord())?;
        draw_mesh(
            &mut chart,
            (&xs, "time (s)"),
            (&ys, "solved fraction"),
            family,
            (12, 13),
        )?;
        for (e, (_, colour)) in legend.iter().enumerate() {
            let line = steps(records, &scenes, e, axis)
                .into_iter()
                .map(|(t, f)| (xs.at(t), f));
            chart.draw_series(LineSeries::new(line, colour.stroke_width(2)))?;
        }
    }
    draw_legend_beside(&key, &legend, family, 40)?;
    root.present()?;
    Ok(())
}

/// The quartiles (q1, median, q3) of sorted `v` (linear between order statistics).
fn quartiles(v: &[f64]) -> (f64, f64, f64) {
    let at = |q: f64| {
        let x = q * (v.len() - 1) as f64;
        let (k, f) = (x.floor() as usize, x.fract());
        v[k] + f * (v[(k + 1).min(v.len() - 1)] - v[k])
    };
    (at(0.25), at(0.5), at(0.75))
}

/// One box of the MW figure: a family's and an entry's final MWs (sorted) and its runs.
struct Cell {
    mw: Vec<f64>,
    runs: usize,
}

/// The MW figure's cells, per family (in [`groups`] order) and entry.
fn cells(bench: &Bench, records: &[Record]) -> Vec<Vec<Cell>> {
    let cell = |scenes: &[usize], e: usize| {
        let mine: Vec<&Record> = records
            .iter()
            .filter(|r| r.entry == e && scenes.contains(&r.scene))
            .collect();
        let mut mw: Vec<f64> = mine.iter().filter_map(|r| final_mw(r)).collect();
        mw.sort_by(f64::total_cmp);
        Cell {
            mw,
            runs: mine.len(),
        }
    };
    groups(bench)
        .iter()
        .map(|(_, scenes)| {
            (0..bench.entries().len())
                .map(|e| cell(scenes, e))
                .collect()
        })
        .collect()
}

/// The MW axis over the cells' positive values: the floor (where MW 0 is drawn) half the
/// lowest, the top twice the highest.
fn mw_axis(cells: &[Vec<Cell>]) -> (f64, f64) {
    let positive = cells
        .iter()
        .flatten()
        .flat_map(|c| &c.mw)
        .filter(|&&v| v > 0.0);
    let (lo, hi) = positive.fold((f64::INFINITY, 0.0f64), |(l, h), &v| (l.min(v), h.max(v)));
    if lo.is_finite() {
        (lo / 2.0, hi * 2.0)
    } else {
        (1e-3, 1.0)
    }
}

/// Where family `k`'s box of entry `e` stands, boxes `width` apart.
fn box_x(k: usize, e: usize, width: f64) -> f64 {
    k as f64 - 0.4 + width * (e as f64 + 0.5)
}

/// `suite_mw.png` of `bench`: the final paths' MW, a group of boxes per family.
pub fn mw_png(bench: &Bench, records: &[Record]) -> Result<Vec<u8>, PlotError> {
    let families = groups(bench).len().max(1) as u32;
    let size = ((200 * families + 160).max(900), 620);
    png(size, |rgb| draw_mw(bench, records, size, rgb))
}

/// The MW figure's chart (its MW axis an [`Axis`]'s ticks).
type MwChart<'a, 'b> = ChartContext<
    'a,
    BitMapBackend<'b>,
    Cartesian2d<plotters::coord::types::RangedCoordf64, Ticked>,
>;

fn draw_mw(
    bench: &Bench,
    records: &[Record],
    size: (u32, u32),
    rgb: &mut [u8],
) -> Result<(), Box<dyn std::error::Error>> {
    let family = font();
    let legend = entry_legend(bench.entries());
    let cells = cells(bench, records);
    let (lo, hi) = mw_axis(&cells);
    let ys = Axis::logarithmic(lo, hi, 0.0);
    let full = BitMapBackend::with_buffer(rgb, size).into_drawing_area();
    full.fill(&WHITE)?;
    let limit = bench.time_limit();
    let runs = if limit.is_finite() {
        format!("runs of {limit} s")
    } else {
        "runs without a time limit".to_string()
    };
    let title = format!("MW of the final path (after smoothing) per family and planner, {runs}");
    let root = full.titled(&title, (family, 22))?;
    let (plot, key) = split_for_legend(&root, &legend, size.0);
    let n = cells.len().max(1) as f64;
    let mut chart = ChartBuilder::on(&plot)
        .margin(14)
        .x_label_area_size(60)
        .y_label_area_size(64)
        .build_cartesian_2d(-0.5..n - 0.5, ys.coord())?;
    chart
        .configure_mesh()
        .disable_x_mesh()
        .x_labels(0)
        .x_desc("family (above each box: runs with a path / runs; MW 0, a path downhill all the way, at the floor)")
        .y_desc("mechanical work of the final path (solved runs)")
        .y_label_formatter(&|v| ys.label(*v))
        .label_style((family, 14))
        .axis_desc_style((family, 15))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()?;
    let width = 0.8 / legend.len().max(1) as f64;
    for (e, (_, colour)) in legend.iter().enumerate() {
        let boxes: Vec<(f64, Vec<f64>)> = cells
            .iter()
            .enumerate()
            .map(|(k, f)| {
                (
                    box_x(k, e, width),
                    f[e].mw.iter().map(|&v| v.max(lo)).collect(),
                )
            })
            .filter(|(_, v): &(f64, Vec<f64>)| !v.is_empty())
            .collect();
        draw_boxes(&mut chart, &ys, &boxes, width * 0.35, *colour)?;
    }
    draw_legend_beside(&key, &legend, family, 40)?;
    label_boxes(&full, &chart, bench, &cells, (ys.at(lo), width))?;
    full.present()?;
    Ok(())
}

/// Draws one entry's boxes in `colour` (each at its x, over its sorted values, plotted where
/// `ys` puts them): the quartile box, the median thick, whiskers to the extremes, the runs as
/// points.
fn draw_boxes(
    chart: &mut MwChart<'_, '_>,
    ys: &Axis,
    boxes: &[(f64, Vec<f64>)],
    half: f64,
    colour: RGBColor,
) -> Result<(), Box<dyn std::error::Error>> {
    let line = |a: (f64, f64), b: (f64, f64), w: u32| {
        PathElement::new(
            vec![(a.0, ys.at(a.1)), (b.0, ys.at(b.1))],
            colour.stroke_width(w),
        )
    };
    chart.draw_series(boxes.iter().flat_map(|(x, v)| {
        let (q1, m, q3) = quartiles(v);
        let (min, max, x) = (v[0], v[v.len() - 1], *x);
        [
            line((x - half, q1), (x + half, q1), 1),
            line((x - half, q3), (x + half, q3), 1),
            line((x - half, q1), (x - half, q3), 1),
            line((x + half, q1), (x + half, q3), 1),
            line((x - half, m), (x + half, m), 3),
            line((x, min), (x, q1), 1),
            line((x, q3), (x, max), 1),
            line((x - half / 2.0, min), (x + half / 2.0, min), 1),
            line((x - half / 2.0, max), (x + half / 2.0, max), 1),
        ]
    }))?;
    chart.draw_series(boxes.iter().flat_map(|(x, v)| {
        v.iter().enumerate().map(move |(k, &mw)| {
            let jitter = half * 0.8 * (((k * 7919) % 13) as f64 / 6.0 - 1.0);
            Circle::new((x + jitter, ys.at(mw)), 2, colour.mix(0.6).filled())
        })
    }))?;
    chart.draw_series(boxes.iter().map(|(x, v)| {
        let (q1, _, q3) = quartiles(v);
        Rectangle::new(
            [(x - half, ys.at(q1)), (x + half, ys.at(q3))],
            colour.mix(0.3).filled(),
        )
    }))?;
    Ok(())
}

/// The family names under their groups, and each box's solved runs over its runs above it
/// (`floor`: the plotted bottom of the MW axis, where MW 0 is drawn).
fn label_boxes(
    full: &DrawingArea<BitMapBackend<'_>, plotters::coord::Shift>,
    chart: &MwChart<'_, '_>,
    bench: &Bench,
    cells: &[Vec<Cell>],
    (floor, width): (f64, f64),
) -> Result<(), Box<dyn std::error::Error>> {
    let family = font();
    let centre = |h: HPos, v: VPos, size: u32| {
        TextStyle::from((family, size).into_font()).pos(Pos::new(h, v))
    };
    let (name_style, count_style) = (
        centre(HPos::Center, VPos::Top, 15),
        centre(HPos::Center, VPos::Top, 12),
    );
    for (k, (name, scenes)) in groups(bench).iter().enumerate() {
        let (x, y) = chart.backend_coord(&(k as f64, floor));
        full.draw(&Text::new(name.to_string(), (x, y + 6), name_style.clone()))?;
        let count = problems(scenes.len());
        full.draw(&Text::new(count, (x, y + 24), count_style.clone()))?;
    }
    let above = centre(HPos::Center, VPos::Bottom, 11);
    for (k, per_entry) in cells.iter().enumerate() {
        for (e, c) in per_entry.iter().enumerate() {
            let top = c.mw.last().map_or(floor, |&m| m.log10().max(floor));
            let (x, y) = chart.backend_coord(&(box_x(k, e, width), top));
            let text = format!("{}/{}", c.mw.len(), c.runs);
            full.draw(&Text::new(text, (x, y - 4), above.clone()))?;
        }
    }
    Ok(())
}
