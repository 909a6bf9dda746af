//! `flight.png` (`flycrane fly --out`): the cable tensions and the robots' thrusts against
//! time, with their limits dashed, each tension's band with a disturbance anywhere in the
//! rest of the wrench ellipsoid, and the stretches where a constraint binds shaded and named.
//! Drawn into memory; no file I/O here.

use super::axes::{
    AxesChart, Axis, draw_legend_beside, draw_limit, draw_mesh, number, split_for_legend,
};
use super::runs::{COLOURS, PlotError, font, png};
use flycrane_core::flight::{Bound, Sample, Stretch};
use flycrane_core::scene::Scene;
use plotters::prelude::*;

/// The figure's size, pixels.
const SIZE: (u32, u32) = (1100, 760);

/// The shade of each kind of binding constraint.
fn shade(bound: Bound) -> RGBColor {
    match bound {
        Bound::Wrench => RGBColor(255, 236, 200),
        Bound::Thrust(_) => RGBColor(255, 210, 210),
        Bound::Speed(_) => RGBColor(210, 230, 255),
        Bound::Acceleration(_) => RGBColor(215, 245, 215),
    }
}

/// Robot `k`'s thrust line: black, dark and light grey.
fn grey(k: usize) -> RGBColor {
    let v = [0u8, 90, 160][k % 3];
    RGBColor(v, v, v)
}

/// The kind's name in the legend.
fn kind(bound: Bound) -> &'static str {
    match bound {
        Bound::Wrench => "binds: wrench ellipsoid",
        Bound::Thrust(_) => "binds: a thrust",
        Bound::Speed(_) => "binds: a robot's speed",
        Bound::Acceleration(_) => "binds: a robot's acceleration",
    }
}

/// `flight.png` of `samples` (in time order) in `scene`, `binding` its stretches.
pub fn flight_png(
    scene: &Scene,
    samples: &[Sample],
    binding: &[Stretch],
) -> Result<Vec<u8>, PlotError> {
    png(SIZE, |rgb| draw(scene, samples, binding, rgb))
}

fn draw(
    scene: &Scene,
    samples: &[Sample],
    binding: &[Stretch],
    rgb: &mut [u8],
) -> Result<(), Box<dyn std::error::Error>> {
    let family = font();
    let p = scene.crane.params();
    let root = BitMapBackend::with_buffer(rgb, SIZE).into_drawing_area();
    root.fill(&WHITE)?;
    let end = samples.last().map_or(1.0, |s| s.t).max(1e-3);
    let title = format!(
        "{}: tensions and thrusts along the flight ({end:.1} s)",
        scene.name
    );
    let root = root.titled(&title, (family, 22))?;
    let mut legend: Vec<(String, RGBColor)> = (0..6)
        .map(|i| (format!("cable {}", i + 1), COLOURS[i % COLOURS.len()]))
        .collect();
    let mut kinds: Vec<Bound> = Vec::new();
    for s in binding {
        if !kinds.iter().any(|k| kind(*k) == kind(s.bound)) {
            kinds.push(s.bound);
        }
    }
    legend.extend((0..3).map(|k| (format!("thrust robot {}", k + 1), grey(k))));
    legend.extend(kinds.iter().map(|&b| (kind(b).to_string(), shade(b))));
    let (plots, key) = split_for_legend(&root, &legend, SIZE.0);
    let (upper, lower) = plots.split_vertically(SIZE.1 * 55 / 100);
    let xs = Axis::linear(0.0, end);
    let band = |s: &Sample, i: usize| {
        (
            s.tensions[i] - s.tension_spread[i],
            s.tensions[i] + s.tension_spread[i],
        )
    };
    let lows = samples
        .iter()
        .flat_map(|s| (0..6).map(move |i| band(s, i).0));
    let highs = samples
        .iter()
        .flat_map(|s| (0..6).map(move |i| band(s, i).1));
    let limits = p.tension_min.iter().chain(p.tension_max.iter()).copied();
    let ys = Axis::fitted(lows.chain(highs).chain(limits), false);
    let mut chart = panel(&upper, (&xs, &ys), "tension (N)", binding, family)?;
    for i in 0..6 {
        let colour = COLOURS[i % COLOURS.len()];
        let upper_edge: Vec<(f64, f64)> = samples.iter().map(|s| (s.t, band(s, i).1)).collect();
        let lower_edge: Vec<(f64, f64)> =
            samples.iter().rev().map(|s| (s.t, band(s, i).0)).collect();
        let outline: Vec<(f64, f64)> = upper_edge.into_iter().chain(lower_edge).collect();
        chart.draw_series(std::iter::once(Polygon::new(
            outline,
            colour.mix(0.12).filled(),
        )))?;
        chart.draw_series(LineSeries::new(
            samples.iter().map(|s| (s.t, s.tensions[i])),
            colour.stroke_width(2),
        ))?;
    }
    for (limit, name) in [
        (p.tension_min[0], "tension_min"),
        (p.tension_max[0], "tension_max"),
    ] {
        if limit >= ys.lo && limit <= ys.hi {
            draw_limit(
                &mut chart,
                (0.0, end),
                limit,
                limit_text(name, limit),
                family,
            )?;
        }
    }
    let ts = Axis::fitted(
        samples
            .iter()
            .flat_map(|s| s.thrusts)
            .chain(p.max_thrust.iter().copied()),
        false,
    );
    let mut chart = panel(&lower, (&xs, &ts), "thrust (N)", binding, family)?;
    for k in 0..3 {
        chart.draw_series(LineSeries::new(
            samples.iter().map(|s| (s.t, s.thrusts[k])),
            grey(k).stroke_width(2),
        ))?;
    }
    let h = p.max_thrust[0];
    draw_limit(
        &mut chart,
        (0.0, end),
        h,
        limit_text("max_thrust", h),
        family,
    )?;
    draw_legend_beside(&key, &legend, family, 40)?;
    root.present()?;
    Ok(())
}

/// A limit's name and value, as Fig. 6 names its limits.
fn limit_text(name: &str, value: f64) -> String {
    format!("{name} {} N", number(value))
}

/// One panel in `area` over `xs` and `ys`, its y axis titled `y_desc`, the stretches where a
/// constraint binds shaded behind the data.
fn panel<'a, DB: DrawingBackend + 'a>(
    area: &'a DrawingArea<DB, plotters::coord::Shift>,
    (xs, ys): (&Axis, &Axis),
    y_desc: &str,
    binding: &[Stretch],
    family: &str,
) -> Result<AxesChart<'a, DB>, Box<dyn std::error::Error>>
where
    DB::ErrorType: 'static,
{
    let mut chart = ChartBuilder::on(area)
        .margin(12)
        .x_label_area_size(36)
        .y_label_area_size(60)
        .build_cartesian_2d(xs.coord(), ys.coord())?;
    draw_mesh(&mut chart, (xs, "time (s)"), (ys, y_desc), family, (14, 15))?;
    chart.draw_series(
        binding
            .iter()
            .map(|s| Rectangle::new([(s.t.0, ys.lo), (s.t.1, ys.hi)], shade(s.bound).filled())),
    )?;
    Ok(chart)
}
