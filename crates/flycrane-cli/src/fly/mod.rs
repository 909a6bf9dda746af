//! `flycrane fly SCENE PATH.json`: the time-optimal schedule of a planned path (docs/usage.md
//! §fly): its duration against a constant-speed schedule's, which constraint binds where, the
//! margins left, and with `--out DIR` the timed trajectory (JSON and CSV), each robot's
//! time-stamped trajectory and its piecewise polynomials for Crazyflie's high-level commander.

use crate::Frontend;
use files::{poly_csv, robot_csv, schedule_json, simulated, simulation_csv, trajectory_csv};

mod crazyswarm;
mod files;
mod flying;
mod gusts;
use anyhow::{Context, Result, anyhow, bail};
use flycrane_core::flight::polynomial::{self, Piece};
use flycrane_core::flight::upload::{self, Memory};
use flycrane_core::flight::{MocapFrame, Sample, Schedule, Stretch, YawMode};
use flycrane_core::kinds::SceneFile;
use flycrane_core::kinds::flycrane::FlyCraneProblem;
use flycrane_core::output::write_whole;
use flycrane_core::planning::{RecordedScene, SceneName, check_scene};
use flycrane_core::scene::Scene;
use flycrane_core::validity::Validator;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

/// `fly`'s arguments.
#[derive(clap::Args)]
pub struct FlyArgs {
    /// The scene the path was planned in (TOML; a FlyCrane scene) [default: the scene the
    /// path JSON names: its scene_file, or the built-in Rescue scene where it names none].
    scene: Option<PathBuf>,
    /// The path JSON (`flycrane plan --out`, or the viewer's "save path").
    path: PathBuf,
    /// Fly a path planned on another scene (its scene_hash differs from SCENE's).
    #[arg(long)]
    force: bool,
    /// κ: the share of the wrench ellipsoid the motion may use, in (0, 1) (default: the
    /// scene's [dynamics] kappa, else 0.5); the rest stays for disturbances.
    #[arg(long, value_name = "K", value_parser = kappa)]
    kappa: Option<f64>,
    /// Samples per second in the trajectory files.
    #[arg(long, value_name = "HZ", default_value_t = 100.0, value_parser = rate)]
    rate: f64,
    /// Write the flight here: schedule.json, trajectory.csv, flight.png (tensions and thrusts
    /// against time), robot1.csv … robot3.csv and robot1_poly.csv … robot3_poly.csv (created
    /// if missing).
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Then fly the schedule in simulation (a rigid platform, six slack-capable cables, three
    /// robots under position control with thrust saturation) and report the
    /// platform's tracking error, the lowest tension and the highest thrust; with --out, also
    /// simulation.csv.
    #[arg(long)]
    simulate: bool,
    /// Film the flight into OUT.gif or OUT.mp4 (headless; MP4 through ffmpeg): the crane
    /// moving along the flown path, a time cursor, the binding constraint, the tensions.
    #[arg(long, value_name = "OUT")]
    record: Option<PathBuf>,
    /// With --record: flight seconds per film second.
    #[arg(long, value_name = "X", default_value_t = 1.0, requires = "record", value_parser = speed)]
    speed: f64,
    /// With --record: frames per second.
    #[arg(long, default_value_t = 15, requires = "record", value_parser = clap::value_parser!(u32).range(1..=60))]
    fps: u32,
    /// With --record: the film's width and height, pixels.
    #[arg(long, value_name = "WxH", default_value = "960x540", requires = "record", value_parser = film_size)]
    size: (u32, u32),
    /// How far the polynomials may stray from the trajectory, m.
    #[arg(long, value_name = "M", default_value_t = 0.005, value_parser = tolerance)]
    tolerance: f64,
    /// The robots' trajectory memory: with --out, each robot's pieces are split into uploads
    /// that fit it (robotK_uploadJ.csv, uploads.json); a Crazyflie 2.x has 4096 bytes.
    #[arg(long, value_name = "BYTES", default_value_t = upload::DEFAULT_MEMORY)]
    memory_bytes: usize,
    /// How the uploads store the pieces: poly4d (cflib's Poly4D, 132 bytes a piece) or
    /// compressed (cflib's compressed format: whole millimetres and milliseconds, 45 bytes a
    /// piece after 8; 59 with --yaw along, the yaw in tenths of a degree).
    #[arg(long, value_name = "FORMAT", default_value = "poly4d")]
    upload_format: UploadFormat,
    /// The motion-capture frame the robots fly in: its origin (m) and yaw (degrees) in the
    /// scene's world frame; every file --out writes is in it [default: the scene's frame].
    #[arg(long, value_name = "X,Y,Z,YAW_DEG", default_value = "0,0,0,0", hide_default_value = true, value_parser = flying::frame)]
    frame: MocapFrame,
    /// Each robot's yaw in the files: fixed (0), fixed:DEG, or along (facing along its
    /// horizontal motion, held where it is slow).
    #[arg(long, value_name = "MODE", default_value = "fixed", value_parser = flying::yaw)]
    yaw: YawMode,
    /// Add a take-off ramp: the whole crane, in the path's first shape, rises straight up from
    /// a hover with P at this height (m, scene frame) to the path's start, at rest at both
    /// ends; and a landing ramp down to it at the end (unless --landing-height).
    #[arg(long, value_name = "Z", value_parser = flying::height)]
    takeoff_height: Option<f64>,
    /// Add a landing ramp: the crane, in the path's last shape, descends straight down to a
    /// hover with P at this height (m, scene frame); off: none [default: --takeoff-height].
    #[arg(long, value_name = "Z|off", value_parser = flying::hover)]
    landing_height: Option<flying::Hover>,
    #[command(flatten)]
    trials: gusts::TrialArgs,
}

/// `--upload-format`.
#[derive(Clone, Copy, clap::ValueEnum)]
enum UploadFormat {
    Poly4d,
    Compressed,
}

impl UploadFormat {
    fn memory(self, args: &FlyArgs) -> Result<Memory> {
        let format = match self {
            Self::Poly4d => upload::Format::Poly4d,
            Self::Compressed => upload::Format::Compressed.with_yaw(!args.yaw.is_constant()),
        };
        upload::fit_tolerance(args.tolerance, format)
            .map_err(|e| anyhow!("--tolerance with --upload-format {}: {e}", format.name()))?;
        Memory::new(args.memory_bytes, format).map_err(|e| anyhow!("--memory-bytes: {e}"))
    }
}

fn kappa(text: &str) -> Result<f64, String> {
    let v: f64 = text
        .trim()
        .parse()
        .map_err(|_| format!("expected a number in (0, 1), got \"{text}\""))?;
    flycrane_core::scene::dynamics::kappa(v).map_err(|e| e.to_string())
}

/// A number in (0, `max`].
fn within(text: &str, max: f64, unit: &str) -> Result<f64, String> {
    match text.trim().parse::<f64>() {
        Ok(v) if v > 0.0 && v <= max => Ok(v),
        _ => Err(format!(
            "expected a number in (0, {max}] {unit}, got \"{text}\""
        )),
    }
}

fn speed(text: &str) -> Result<f64, String> {
    within(text, 1000.0, "x")
}

fn film_size(text: &str) -> Result<(u32, u32), String> {
    let parsed = text.split_once('x').and_then(|(w, h)| {
        let (w, h) = (w.trim().parse::<u32>().ok()?, h.trim().parse::<u32>().ok()?);
        ((16..=4096).contains(&w) && (16..=4096).contains(&h)).then_some((w / 2 * 2, h / 2 * 2))
    });
    parsed.ok_or_else(|| format!("expected WIDTHxHEIGHT, each 16 to 4096 pixels, got \"{text}\""))
}

fn rate(text: &str) -> Result<f64, String> {
    within(text, 10_000.0, "Hz")
}

fn tolerance(text: &str) -> Result<f64, String> {
    within(text, 1.0, "m")
}

/// How `fly --record` films the flight.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FilmOptions {
    /// Frames a second.
    pub fps: u32,
    /// Flight seconds per film second.
    pub speed: f64,
    /// Width and height, pixels.
    pub size: (u32, u32),
}

/// Gaps in a binding stretch shorter than this are bridged in the report, s.
const BINDING_GAP: f64 = 0.25;

/// The rate at which the polynomials are checked against the trajectory, Hz.
const CHECK_RATE: f64 = 1000.0;

/// Runs `fly`.
pub fn fly(args: &FlyArgs, frontend: &dyn Frontend) -> Result<ExitCode> {
    let text = std::fs::read_to_string(&args.path)
        .map_err(|e| anyhow!("cannot read {}: {e}", args.path.display()))?;
    let recorded = RecordedScene::of(&text).map_err(|e| anyhow!("{}: {e}", args.path.display()))?;
    let file = match &args.scene {
        Some(scene) => Some(scene.clone()),
        None => crate::scenes::named_scene(&recorded, &args.path, "fly")?,
    };
    let SceneFile::FlyCrane(scene) = super::load_any_scene(file.as_deref())? else {
        bail!(
            "{}: fly takes a FlyCrane scene (a cost map has no dynamics)",
            file.as_deref()
                .map_or("the built-in scene".into(), |f| f.display().to_string())
        );
    };
    let problem = FlyCraneProblem::new(scene.clone());
    if args.scene.is_none() && !recorded.is_recorded() {
        // A path JSON from before scene_file: the built-in scene, if that is the one it names.
        if let Some(name) = recorded.scene.as_ref().filter(|n| **n != scene.name) {
            bail!(
                "{}: the path JSON names no scene file (it was written before scene_file), and \
                 its scene \"{name}\" is not the built-in \"{}\"; name the scene: flycrane fly \
                 SCENE {}",
                args.path.display(),
                scene.name,
                args.path.display()
            );
        }
    }
    super::scenes::path_scene_checked(
        check_scene(&problem, &text, args.force),
        &SceneName::of(&problem),
        &args.path,
        "",
    )?;
    if let Some(film) = &args.record {
        // Fail before the schedule; nothing is created.
        frontend.check_film(film)?;
    }
    let memory = args.upload_format.memory(args)?;
    let path = flycrane_core::planning::read_path(&problem, &text)
        .map_err(|e| anyhow!("{}: {e}", args.path.display()))?;
    let kappa = args.kappa.unwrap_or(scene.dynamics.kappa);
    let started = Instant::now();
    let validator = Validator::new(&scene);
    let schedule = Schedule::new(&scene, &validator, &path, kappa)
        .map_err(|e| anyhow!("{}: {e}", args.path.display()))?;
    let schedule = flying::with_ramps(schedule, &scene, &validator, args)?;
    let took = started.elapsed().as_secs_f64();
    for c in &schedule.contacts {
        eprintln!(
            "warning: {}: the planned path itself is invalid after waypoint {} (s {:.3}..{:.3}: \
             {}); the planner checks its edges every edge_resolution, and the schedule follows \
             the path there as planned (plan with a smaller --edge-resolution for a clear one)",
            args.path.display(),
            c.waypoint,
            c.s.0,
            c.s.1,
            c.why
        );
    }
    let samples = schedule.samples(&scene, args.rate.max(CHECK_RATE));
    let binding = Schedule::binding(&samples, BINDING_GAP);
    print!("{}", summary(&scene, &schedule, &samples, &binding, took));
    print!("{}", flying::summary(&schedule, args));
    if let Some(dir) = &args.out {
        write(dir, &scene, &schedule, &samples, &binding, args, &memory)?;
    }
    if let Some(film) = &args.record {
        let options = FilmOptions {
            fps: args.fps,
            speed: args.speed,
            size: args.size,
        };
        frontend.film_flight(&scene, &schedule, film, &options)?;
    }
    if args.simulate {
        let flight = flycrane_sim::fly(&scene, &schedule, args.rate);
        println!("{}", simulated(&flight));
        if let Some(dir) = &args.out {
            write_whole(
                &dir.join("simulation.csv"),
                "--out",
                simulation_csv(&flight, &args.frame).as_bytes(),
            )?;
            println!("wrote simulation.csv to {}", dir.display());
        }
        gusts::run(&scene, &schedule, kappa, &args.trials, args.out.as_deref())?;
    }
    Ok(ExitCode::SUCCESS)
}

/// The summary `fly` prints.
fn summary(
    scene: &Scene,
    schedule: &Schedule,
    samples: &[Sample],
    binding: &[Stretch],
    took: f64,
) -> String {
    let mut out = String::new();
    let (d, c) = (schedule.path_duration(), schedule.constant_speed.duration());
    let _ = writeln!(
        out,
        "flight of {:.2} s over {} waypoints (kappa {}, scheduled in {:.3} s); constant speed \
         under the same limits {:.2} s ({:.2}x)",
        d,
        schedule.spline.points().len() - schedule.knots_added,
        schedule.kappa,
        took,
        c,
        c / d
    );
    let m = Margins::of(scene, samples);
    let _ = writeln!(
        out,
        "inertial wrench at most {:.0}% of kappa E; tension {:.2}..{:.2} N with the rest of E \
         (limits {:.2}..{:.2}); thrust at most {:.2} N (max {:.2}); robot speed {:.2} m/s, \
         acceleration {:.2} m/s²",
        100.0 * m.wrench_share,
        m.tension.0,
        m.tension.1,
        m.tension_limits.0,
        m.tension_limits.1,
        m.thrust,
        m.thrust_limit,
        m.speed,
        m.acceleration
    );
    let mut shares: Vec<(String, f64)> = Vec::new();
    for s in binding {
        let name = s.bound.name();
        match shares.iter_mut().find(|(n, _)| *n == name) {
            Some(entry) => entry.1 += s.t.1 - s.t.0,
            None => shares.push((name, s.t.1 - s.t.0)),
        }
    }
    let shares: Vec<String> = shares
        .iter()
        .map(|(n, t)| format!("{n} {:.0}%", 100.0 * t / schedule.duration()))
        .collect();
    let _ = writeln!(
        out,
        "binding (at {:.0}% of a limit or more) over the flight: {}",
        100.0 * flycrane_core::flight::trajectory::BINDING,
        shares.join(", ")
    );
    for s in binding.iter().take(SHOWN_STRETCHES) {
        let _ = writeln!(
            out,
            "  {:>6.2}..{:<6.2} s  {}",
            s.t.0,
            s.t.1,
            s.bound.name()
        );
    }
    if binding.len() > SHOWN_STRETCHES {
        let _ = writeln!(
            out,
            "  … {} more stretches (schedule.json lists them all)",
            binding.len() - SHOWN_STRETCHES
        );
    }
    out
}

/// The binding stretches the summary lists.
const SHOWN_STRETCHES: usize = 12;

/// The margins over a flight's samples.
struct Margins {
    wrench_share: f64,
    tension: (f64, f64),
    tension_limits: (f64, f64),
    thrust: f64,
    thrust_limit: f64,
    speed: f64,
    acceleration: f64,
}

impl Margins {
    fn of(scene: &Scene, samples: &[Sample]) -> Self {
        let p = scene.crane.params();
        let fold = |f: &dyn Fn(&Sample) -> f64, lo: bool| {
            samples.iter().map(f).fold(
                if lo { f64::INFINITY } else { f64::NEG_INFINITY },
                |a, b| if lo { a.min(b) } else { a.max(b) },
            )
        };
        let low = |s: &Sample| (s.tensions - s.tension_spread).min();
        let high = |s: &Sample| (s.tensions + s.tension_spread).max();
        Self {
            wrench_share: fold(&|s| s.wrench_share, false),
            tension: (fold(&low, true), fold(&high, false)),
            tension_limits: (
                p.tension_min.iter().copied().fold(f64::INFINITY, f64::min),
                p.tension_max
                    .iter()
                    .copied()
                    .fold(f64::NEG_INFINITY, f64::max),
            ),
            thrust: fold(&|s| s.thrusts.iter().copied().fold(0.0, f64::max), false),
            thrust_limit: p.max_thrust.iter().copied().fold(0.0, f64::max),
            speed: fold(
                &|s| s.robots.iter().map(|r| r[1].norm()).fold(0.0, f64::max),
                false,
            ),
            acceleration: fold(
                &|s| s.robots.iter().map(|r| r[2].norm()).fold(0.0, f64::max),
                false,
            ),
        }
    }
}

/// Writes the flight's files into `dir`.
fn write(
    dir: &Path,
    scene: &Scene,
    schedule: &Schedule,
    dense: &[Sample],
    binding: &[Stretch],
    args: &FlyArgs,
    memory: &Memory,
) -> Result<()> {
    std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    let frame = &args.frame;
    let at_rate: Vec<Sample> = schedule
        .samples(scene, args.rate)
        .iter()
        .map(|s| frame.sample(s))
        .collect();
    let dense: Vec<Sample> = dense.iter().map(|s| frame.sample(s)).collect();
    let file = |name: &str| dir.join(name);
    let json = schedule_json(scene, schedule, &at_rate, binding, args);
    write_whole(
        &file("schedule.json"),
        "--out",
        serde_json::to_string_pretty(&json)?.as_bytes(),
    )?;
    write_whole(
        &file("trajectory.csv"),
        "--out",
        trajectory_csv(&at_rate).as_bytes(),
    )?;
    let plot =
        crate::figures::flight(scene, &at_rate, binding).map_err(|e| anyhow!("flight.png: {e}"))?;
    if let Some(plot) = &plot {
        write_whole(&file("flight.png"), "--out", plot)?;
    }
    let robots = upload::robot_states(&dense, args.yaw);
    let uploads = upload::split(&robots, args.tolerance, memory)?;
    let mut worst = Vec::new();
    for (k, states) in robots.iter().enumerate() {
        write_whole(
            &file(&format!("robot{}.csv", k + 1)),
            "--out",
            robot_csv(&at_rate, k, states).as_bytes(),
        )?;
        let pieces: Vec<Piece> = uploads.iter().flat_map(|u| u.pieces[k].clone()).collect();
        let flown: Vec<Piece> = uploads.iter().flat_map(|u| u.flown(k)).collect();
        worst.push((pieces.len(), polynomial::max_error(&flown, states)));
        write_whole(
            &file(&format!("robot{}_poly.csv", k + 1)),
            "--out",
            poly_csv(&pieces).as_bytes(),
        )?;
        for (j, u) in uploads.iter().enumerate() {
            write_whole(
                &file(&upload::file_name(k, j)),
                "--out",
                u.csv(k).as_bytes(),
            )?;
        }
    }
    let mut report = upload::report_json(&uploads, memory, args.tolerance, &robots);
    report["frame"] = frame.describe().into();
    report["yaw"] = args.yaw.name().into();
    if let Some(first) = at_rate.first() {
        write_whole(
            &file("crazyflies.yaml"),
            "--out",
            crazyswarm::crazyflies_yaml(first, &uploads, &frame.describe()).as_bytes(),
        )?;
    }
    write_whole(
        &file("uploads.json"),
        "--out",
        serde_json::to_string_pretty(&report)?.as_bytes(),
    )?;
    let pieces: Vec<String> = worst.iter().map(|(n, _)| n.to_string()).collect();
    let error = worst.iter().map(|w| w.1).fold(0.0, f64::max);
    println!(
        "wrote schedule.json, trajectory.csv, {}robot1..3.csv, robot1..3_poly.csv ({} \
         pieces; {} within {:.1} mm of the trajectory at 1 kHz), {}, uploads.json and \
         crazyflies.yaml to {}",
        if plot.is_some() { "flight.png, " } else { "" },
        pieces.join(", "),
        memory.format.name(),
        1000.0 * error,
        match uploads.len() {
            1 => "robot1..3_upload1.csv".to_string(),
            n => format!("robot1..3_upload1..{n}.csv"),
        },
        dir.display()
    );
    if plot.is_none() {
        println!("{}", crate::figures::NOT_DRAWN);
    }
    println!("{}", upload::summary(&uploads, memory));
    if let Some(w) = upload::warning(&uploads, memory) {
        eprintln!("warning: {w}");
    }
    Ok(())
}
