//! `flycrane fly … --record OUT.gif|OUT.mp4`: the flight filmed headless, in real time or
//! at `--speed`: the FlyCrane moving along the flown spline with its cables' tension ranges
//! in the overlay, and a time cursor with the binding constraint, the tensions and the
//! thrusts in the status lines.

use crate::flight::Schedule;
use crate::kinds::flycrane::FlyCraneProblem;
use crate::model::Configuration;
use crate::recording::{self, Format};
use crate::render::Headless;
use crate::scene::Scene;
use crate::views::{Drawn, Framing, Moment};
use anyhow::{Result, anyhow};
use flycrane_cli::FilmOptions;
use std::path::Path;
use std::time::Instant;

/// Points of the flown spline drawn as the path.
const PATH_POINTS: usize = 400;

/// Films `schedule` of `scene` into `path` (checked writable beforehand).
pub fn film(scene: &Scene, schedule: &Schedule, path: &Path, options: &FilmOptions) -> Result<()> {
    let format = Format::of(path)?;
    let started = Instant::now();
    let domain = Drawn::new(FlyCraneProblem::new(scene.clone()))
        .map_err(|e| anyhow!("{}: {e}", scene.source))?;
    let duration = schedule.duration();
    let flown: Vec<Configuration> = (0..=PATH_POINTS)
        .map(|k| schedule.configuration_at(duration * k as f64 / PATH_POINTS as f64))
        .collect();
    let (width, height) = options.size;
    let focus: Vec<[f32; 3]> = flown.iter().map(|q| domain.node_point(q)).collect();
    let camera = Framing::Auto.camera(&domain, width as f32 / height.max(1) as f32, &focus);
    let mut headless = Headless::new()?;
    let mut movie = recording::open(format, path, (width, height), options.fps)?;
    let frames = (duration / options.speed * f64::from(options.fps)).ceil() as u32 + 1;
    let (start, goal) = (&flown[0], &flown[PATH_POINTS]);
    for k in 0..frames {
        let t = (f64::from(k) * options.speed / f64::from(options.fps)).min(duration);
        let sample = schedule.sample(scene, t);
        let low = (sample.tensions - sample.tension_spread).min();
        let high = (sample.tensions + sample.tension_spread).max();
        let thrust = sample.thrusts.iter().copied().fold(0.0, f64::max);
        let status = vec![
            format!("t {t:5.1} of {duration:.1} s ({}x)", options.speed),
            format!(
                "binding: {} at {:.0}%",
                sample.binding.0.name(),
                100.0 * sample.binding.1
            ),
            format!("tensions {low:.2}..{high:.2} N, thrust {thrust:.1} N"),
        ];
        let frame = domain.frame(&Moment {
            camera,
            shown: Some(sample.q),
            ends: [(start, true), (goal, true)],
            tree: None,
            path: Some(&flown),
            status: Some(status),
            height_px: height,
            step: None,
            gauges: true,
        });
        movie.push(&headless.render(&frame, width, height)?)?;
    }
    let bytes = movie.finish()?;
    eprintln!(
        "wrote {} ({frames} frames, {width}x{height}, the {duration:.1} s flight at {}x, {} \
         fps, {} KB, made in {:.1} s)",
        path.display(),
        options.speed,
        options.fps,
        bytes.div_ceil(1024),
        started.elapsed().as_secs_f64()
    );
    Ok(())
}
