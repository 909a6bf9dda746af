//! # flycrane-cli
//!
//! The headless `flycrane` program: the command line's glue between the planning core and
//! the user (docs/design.md §Interface, docs/usage.md), with no GPU, window or GUI crate in
//! its dependencies. Exit codes: 0 success, 1 planning found no path within its limits, 2 bad
//! input. [`main`] is the program; a program of one's own registers its planners
//! ([`register`]) and calls it, and gets `plan`, `bench`, `suite`, `fly`, `check` and
//! `inspect` for them (docs/architecture.md §5). The `flycrane` program above it adds the
//! viewer and its pictures through a [`Frontend`] ([`main_with`]).
//!
//! The subcommands, each written once over `flycrane_core::problem::Problem`: `inspect` and
//! `check`, `plan`, `bench`, `fly`, and the tuning flags they share; `suite`, which writes
//! generated problems; `view`'s flags, which the frontend runs.

mod bench;
mod figures;
mod fly;
mod frontend;
mod inspect;
mod plan;
mod scenes;
mod suite;
mod tuning;
mod typos;

use anyhow::Result;
use clap::{Parser, Subcommand};
use flycrane_core::planners::PlannerId;
use std::path::PathBuf;
use std::process::ExitCode;

pub use fly::FilmOptions;
pub use flycrane_core::planners::register;
pub use frontend::{Frontend, Headless};
use scenes::with_scene;
pub use scenes::{ends_valid, load_any_scene, named_scene, path_scene_checked, view_scene};
pub use tuning::TuningArgs;

#[derive(Parser)]
#[command(
    name = "flycrane",
    version,
    about = "Plan and explore 6-D manipulation with the FlyCrane, an aerial towed-cable system",
    long_about = "Plan and explore 6-D manipulation with the FlyCrane: a platform hung from three \
flying robots by six fixed-length cables (Manubens et al., RSS 2013).\n\n\
Angles are in degrees on the command line and in scene files. Without a SCENE, the built-in \
Rescue scene is used.\n\nExit codes: 0 success; 1 planning found no path within its limits; 130 a benchmark stopped by Ctrl-C (its finished runs kept); 2 bad input (scene file or arguments), with a \
message naming the file, line and key, or the argument.\n\n\
Without a subcommand, `view` is meant: `flycrane [SCENE] --render OUT.png` is `flycrane view [SCENE] \
--render OUT.png`.",
    args_conflicts_with_subcommands = true
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
    /// `view`'s arguments, when no subcommand is named.
    #[command(flatten)]
    view: ViewArgs,
}

#[derive(Subcommand)]
enum Command {
    /// Show a scene, the planner's tree and its path (the default subcommand).
    ///
    /// Without --render, a window: the planner grows its tree live (run, pause, step, reset,
    /// sliders for its parameters), the camera orbits (left drag), pans (right or middle
    /// drag) and zooms (wheel). Needs a display (DISPLAY or WAYLAND_DISPLAY).
    ///
    /// With --render OUT.png, no window: plan (seeded, to completion or its limits, or
    /// --iterations expansions), draw the final frame offscreen and write the PNG. Both need a
    /// GPU or Mesa's software Vulkan (Debian: mesa-vulkan-drivers).
    View(ViewArgs),
    /// Print the statics, validity and cost of one configuration as JSON.
    ///
    /// Keys: robots (3x3, m), tensions (f0, 6, N), tension_lowest and tension_highest (each
    /// cable's over the wrench ellipsoid, 6 each, N: to hold against the scene's tension_min
    /// and tension_max), thrust_highest (each robot's required, 3, N: against max_thrust),
    /// feasible (statics only), collision_free, valid (feasible, in bounds
    /// and collision-free), cost (null where infeasible) and violations (each failed
    /// constraint, named).
    ///
    /// On a cost-map scene (kind = "costmap"), --config is x,y and the keys are cost (null
    /// where invalid), valid and violations.
    Inspect {
        /// Scene file (TOML); the built-in Rescue scene if omitted.
        scene: Option<PathBuf>,
        /// The configuration: x,y,z (m), phi,theta,sigma (deg), a16,a23,a45 (deg); on a cost-map
        /// scene the point x,y. Defaults to the scene's start.
        #[arg(
            long,
            value_name = "x,y,z,phi,theta,sigma,a16,a23,a45",
            allow_hyphen_values = true
        )]
        config: Option<String>,
        /// Inspect the scene's goal instead of its start (when --config is not given).
        #[arg(long, conflicts_with = "config")]
        goal: bool,
        /// Print the JSON on one line instead of indented.
        #[arg(long)]
        compact: bool,
    },
    /// Plan a path from the scene's start to its goal, print a summary, write the path JSON.
    ///
    /// Exits 0 with a path, 1 when the limits ran out first ("no path found in …"), 2 on bad
    /// input. Parameters come from the scene's [planner] table, then --set and the flags below;
    /// `flycrane plan --list-parameters` lists them with their defaults and ranges. Takes
    /// FlyCrane and cost-map scenes (kind = "costmap"; δ and the edge resolution then default
    /// to the map's size).
    Plan(PlanArgs),
    /// Schedule a planned path time-optimally and write the flight (docs/usage.md §fly).
    ///
    /// The path (a path JSON; SCENE defaults to the scene it names, and a path planned on
    /// another scene is refused unless --force) is followed along a smooth spline through its
    /// waypoints as fast as the limits allow: the platform and load's inertial wrench inside
    /// kappa times the wrench ellipsoid (the rest left for disturbances, so every tension
    /// stays in its range), each robot's thrust within max_thrust, its speed and acceleration
    /// within the scene's [dynamics] limits. Prints the duration (and a constant-speed
    /// schedule's under the same limits), the margins and which constraint binds where; with
    /// --out, writes the timed trajectory, each robot's, and each robot's piecewise
    /// polynomials in the CSV format Crazyflie's high-level commander uploads.
    #[command(allow_missing_positional = true)]
    Fly(fly::FlyArgs),
    /// Run planners many times over scenes in parallel and report Table I and Fig. 6.
    ///
    /// Prints Table I (avgC, maxC, MW, IC, t, N, X averaged over the solved runs, success rate,
    /// median t) as Markdown; with --out, keeps every run as it finishes (records.jsonl,
    /// runs.csv) and writes the tables, the Fig. 6 data (tension and force ranges along the
    /// paths) and the figures. Cost-map scenes get Table I's rows but no Fig. 6.
    ///
    /// Ctrl-C stops after the runs in flight and exits 130; --resume finishes the rest.
    /// --sweep runs parameters over values, --shard K/N a part of the runs, and
    /// `bench merge` joins the parts (scripts/slurm/ runs them as a Slurm job array).
    Bench(BenchArgs),
    /// Load and validate a scene; report whether its start and goal are valid and why not.
    ///
    /// Exits 0 when both are valid, 2 when the scene cannot be loaded or either is invalid.
    /// Takes FlyCrane and cost-map scenes.
    Check {
        /// Scene file (TOML); the built-in Rescue scene if omitted.
        scene: Option<PathBuf>,
    },
    /// Generate a problem suite: seeded families of problems, each a scene file (docs/suite.md).
    ///
    /// Writes DIR/suite.json (the manifest `bench --suite` reads) and
    /// DIR/<family>/<family>-<index>.toml, every problem checked valid (start and goal feasible,
    /// inside the bounds, collision-free; invalid draws are drawn again). The same arguments
    /// write the same files. --list names the families; --verify SECONDS plans each problem
    /// with T-RRT and reports the ones it did not solve in time (DIR/verify.json).
    Suite(suite::SuiteArgs),
}

/// `view`'s flags (also the program's own, without a subcommand), as the frontend takes them.
#[derive(clap::Args)]
pub struct ViewArgs {
    /// Scene file (TOML); the built-in Rescue scene if omitted.
    pub scene: Option<PathBuf>,
    /// Draw the final frame into this PNG instead of opening a window (an anytime planner
    /// stops at twice its first path's time, at least a second after it, unless a limit is
    /// given: --max-time, --max-expansions, --target-cost or --iterations).
    #[arg(long, value_name = "OUT.png")]
    pub render: Option<PathBuf>,
    /// Run the window for this many frames with the planner going, then close it (smoke
    /// tests; with --screenshot, the last frame is saved).
    #[arg(long, value_name = "N", conflicts_with = "render", value_parser = clap::value_parser!(u64).range(1..))]
    pub frames: Option<u64>,
    /// With --frames: write a picture of the window (side panel and 3-D view) here at the end.
    #[arg(long, value_name = "OUT.png", requires = "frames")]
    pub screenshot: Option<PathBuf>,
    /// Picture width, pixels (the window's width in logical pixels) [default: 1280; a
    /// recording's 640].
    #[arg(long, value_parser = clap::value_parser!(u32).range(16..=8192))]
    pub width: Option<u32>,
    /// Picture height, pixels (the window's height in logical pixels) [default: 720; a
    /// recording's 360].
    #[arg(long, value_parser = clap::value_parser!(u32).range(16..=8192))]
    pub height: Option<u32>,
    /// Film the planner at work into OUT.gif or OUT.mp4 (MP4 through ffmpeg), headless: the
    /// tree growing at a steady pace until the first path, then the path played back.
    #[arg(long, value_name = "OUT.gif|OUT.mp4", conflicts_with_all = ["render", "frames", "path"])]
    pub record: Option<PathBuf>,
    /// A recording's frames per second.
    #[arg(long, default_value_t = 15, requires = "record", value_parser = clap::value_parser!(u32).range(1..=60))]
    pub fps: u32,
    /// A recording's length, seconds.
    #[arg(long, default_value_t = 10.0, requires = "record", value_parser = positive_seconds)]
    pub duration: f64,
    /// The camera: still, or orbiting the scene once (over a recording, or over --frames in
    /// the window: to time frames with the camera moving).
    #[arg(long, value_enum, default_value = "still")]
    pub camera: CameraArg,
    /// With --render or --record: the direction of view [default: the scene's own], framed
    /// on the start, the goal and the path, with obstacles that would hide them see-through.
    #[arg(long, value_enum)]
    pub view: Option<ViewArg>,
    /// With --render or --record: the eye, X,Y,Z in m (alone: looking at the framed view's
    /// centre).
    #[arg(long, value_name = "X,Y,Z", value_parser = point3, allow_hyphen_values = true)]
    pub look_from: Option<[f32; 3]>,
    /// With --render or --record: the point looked at, X,Y,Z in m (alone: from the framed
    /// view's eye).
    #[arg(long, value_name = "X,Y,Z", value_parser = point3, allow_hyphen_values = true)]
    pub look_at: Option<[f32; 3]>,
    /// With --render or --record: the text and legends over the picture (full: the scene's
    /// name, the run's lines and the legends; minimal: the legends alone; none: the 3-D view
    /// alone, for a figure captioned elsewhere).
    #[arg(long, value_enum, default_value = "full")]
    pub overlay: OverlayArg,
    /// The tree, in the window and with --render or --record (auto: faint and thin beneath
    /// the path once there is one, full before).
    #[arg(long, value_enum, default_value = "auto")]
    pub tree: TreeArg,
    /// The planner.
    #[arg(long, value_parser = planner_names(), default_value = "trrt")]
    pub planner: PlannerId,
    /// Seed of the planner's random numbers: the same seed gives the same picture.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Stop the planner after this many expansions (X): to picture a tree mid-growth with
    /// --render, or to time the window with a tree of a given size.
    #[arg(long, value_name = "N")]
    pub iterations: Option<u64>,
    /// Two planners side by side on the same scene, start, goal and seed (the viewer's
    /// compare mode): --versus (RRT) on the left, --planner (T-RRT) on the right.
    #[arg(long)]
    pub compare: bool,
    /// With --compare: the planner on the left.
    #[arg(long, value_parser = planner_names(), default_value = "rrt", requires = "compare")]
    pub versus: PlannerId,
    /// Play back this path JSON (`plan --out`'s, or saved by the viewer or Python) in the
    /// window, the planner waiting for Run; with --render, draw this path as it is (no
    /// planning, no smoothing, no tree).
    #[arg(long, value_name = "PATH.json", conflicts_with = "compare")]
    pub path: Option<PathBuf>,
    /// With --path: play back a path planned on another scene (its scene_hash differs).
    #[arg(long, requires = "path")]
    pub force: bool,
    /// The planner's parameters (`--set`, `--NAME`, `--paper`, `--trees`).
    #[command(flatten)]
    pub tuning: TuningArgs,
}

#[derive(clap::Args)]
struct PlanArgs {
    /// Scene file (TOML); the built-in Rescue scene if omitted.
    scene: Option<PathBuf>,
    /// The planner [default: trrt]; with --list-parameters, list only the rows it reads.
    #[arg(long, value_parser = planner_names())]
    planner: Option<PlannerId>,
    /// Seed of the planner's random numbers: the same seed gives the same path.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Race N planners, one per thread, each with its own seed (thread 0: --seed), to the
    /// first path: the one found in the fewest expansions wins, so the same seed and N give
    /// the same path; the path JSON's `race` names the winner's seed.
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u64).range(1..=64))]
    threads: u64,
    /// Smoothing by random shortcut after planning (auto: by length after RRT and T-RRT, by
    /// cost after an anytime planner, which never raises its mechanical work).
    #[arg(long, value_enum, default_value = "auto")]
    smooth: SmoothArg,
    /// Write the path JSON here (also when no path is found).
    #[arg(long, value_name = "PATH.json")]
    out: Option<PathBuf>,
    #[command(flatten)]
    tuning: TuningArgs,
    /// Print the parameter table (name, default, range, unit, the planners that read each,
    /// help) and exit; with --planner, only the rows that planner reads.
    #[arg(long)]
    list_parameters: bool,
    /// No progress bar and no summary (the exit code and --out still tell the result).
    #[arg(long, short)]
    quiet: bool,
}

#[derive(clap::Args)]
#[command(args_conflicts_with_subcommands = true)]
struct BenchArgs {
    #[command(subcommand)]
    command: Option<BenchCommand>,
    /// Scene files (TOML); the built-in Rescue scene if none.
    scenes: Vec<PathBuf>,
    /// Bench every problem of the suite in DIR (`DIR/suite.json`, as `flycrane suite`
    /// writes it) instead of scene files, and report per family (families.md, families.csv,
    /// suite_success.png, suite_mw.png).
    #[arg(long, value_name = "DIR", conflicts_with = "scenes")]
    suite: Option<PathBuf>,
    /// Planners to compare, comma-separated.
    #[arg(long, value_parser = planner_names(), value_delimiter = ',', default_value = "rrt,trrt")]
    planners: Vec<PlannerId>,
    /// Runs per scene and planner (seeds 1..=runs, the same for every planner).
    #[arg(long, default_value_t = 100, value_parser = clap::value_parser!(u64).range(1..))]
    runs: u64,
    /// Worker threads (default: one per core); each run is single-threaded unless --race.
    #[arg(long, value_parser = clap::value_parser!(u64).range(1..=1024))]
    threads: Option<u64>,
    /// Each run races N planners on N threads, as `plan --threads N` (reported as
    /// PLANNER-raceN); give --threads the cores divided by N.
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u64).range(1..=64))]
    race: u64,
    /// Smoothing of every path before its metrics (the paper smooths by random shortcut; auto:
    /// by length after RRT and T-RRT, by cost after an anytime planner).
    #[arg(long, value_enum, default_value = "auto")]
    smooth: SmoothArg,
    /// Keep the benchmark here (created if missing): each run as it finishes (records.jsonl,
    /// runs.csv), then table.md and the figures.
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Finish the benchmark in --out DIR: skip the runs it holds (the same scenes, planners,
    /// parameters and shard, or refused) and run the rest.
    #[arg(long, requires = "out")]
    resume: bool,
    /// Sweep a planner parameter over values, e.g. --sweep temperature_rate=0.1,0.5,1
    /// (repeatable: every combination runs).
    #[arg(long, value_name = "NAME=V1,V2,...")]
    sweep: Vec<String>,
    /// Run shard K of N: every N-th run of the benchmark's run list from the K-th (K from 1);
    /// `bench merge` joins the shards' folders.
    #[arg(long, value_name = "K/N")]
    shard: Option<flycrane_bench::Shard>,
    /// Also write OMPL's benchmark log (Planner Arena): one experiment per scene, several
    /// scenes as FILE's name with _<scene> added.
    #[arg(long, value_name = "FILE")]
    ompl_log: Option<PathBuf>,
    #[command(flatten)]
    tuning: TuningArgs,
    /// No progress bar.
    #[arg(long, short)]
    quiet: bool,
}

#[derive(Subcommand)]
enum BenchCommand {
    /// Join the folders of one benchmark's shards into one: the same tables, CSVs and figures
    /// as a single machine would write. Refused when they are of different benchmarks, hold
    /// a run twice, or miss runs (named).
    Merge(MergeArgs),
}

#[derive(clap::Args)]
struct MergeArgs {
    /// The shards' folders (each a `bench --out DIR --shard K/N`).
    #[arg(required = true)]
    dirs: Vec<PathBuf>,
    /// The merged benchmark's folder (created; must not hold a benchmark).
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
    /// Also write OMPL's benchmark log of the merged runs.
    #[arg(long, value_name = "FILE")]
    ompl_log: Option<PathBuf>,
}

#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum PlannerArg {
    /// Transition-based RRT (Algorithms 1-3).
    Trrt,
    /// RRT over valid configurations.
    Rrt,
}

/// A named direction of view for a picture.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum ViewArg {
    /// From above a corner, 35 degrees up.
    Iso,
    /// From -y, slightly above.
    Front,
    /// From +x, slightly above.
    Side,
    /// From straight above.
    Top,
}

/// What a picture draws over the 3-D view (`--overlay`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum OverlayArg {
    /// The scene's name, the run's lines (planner, nodes, result) and the legends.
    Full,
    /// The legends alone: the colour bars and the swatches.
    Minimal,
    /// Nothing: the 3-D view alone.
    None,
}

/// How a picture draws the tree.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum TreeArg {
    /// Full before a path exists, faint and thin beneath it after.
    Auto,
    /// Always full.
    Full,
    /// Always faint and thin.
    Faint,
    /// Not drawn.
    Hidden,
}

/// `X,Y,Z`: three finite numbers (m).
pub fn point3(text: &str) -> Result<[f32; 3], String> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    let numbers: Vec<f32> = parts
        .iter()
        .filter_map(|p| p.parse::<f32>().ok().filter(|v| v.is_finite()))
        .collect();
    match numbers.as_slice() {
        [x, y, z] if parts.len() == 3 => Ok([*x, *y, *z]),
        _ => Err(format!(
            "expected three comma-separated finite numbers X,Y,Z (m), got \"{text}\""
        )),
    }
}

/// A film's or a timed window's camera (`--camera`).
#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum CameraArg {
    /// The scene's own view, fixed.
    Still,
    /// Once round the scene over the film.
    Orbit,
}

/// The planners' names as the command line takes them, each with its one-line doc: a
/// planner's name, or its label in any case (`RRT`, `T-RRT`, `rrt*`); anything else is
/// refused naming the nearest planner and all of them.
fn planner_names() -> PlannerNames {
    PlannerNames
}

/// The value parser of `--planner`, `--planners` and `--versus`.
#[derive(Clone, Copy)]
struct PlannerNames;

impl clap::builder::TypedValueParser for PlannerNames {
    type Value = PlannerId;

    fn parse_ref(
        &self,
        cmd: &clap::Command,
        arg: Option<&clap::Arg>,
        value: &std::ffi::OsStr,
    ) -> std::result::Result<PlannerId, clap::Error> {
        let text = value.to_string_lossy();
        let all = flycrane_core::planners::all();
        let same = |p: &PlannerId| {
            p.name().eq_ignore_ascii_case(&text) || p.label().eq_ignore_ascii_case(&text)
        };
        if let Some(p) = all.iter().find(|p| same(p)) {
            return Ok(*p);
        }
        let lower = text.to_lowercase();
        let nearest = all
            .iter()
            .min_by_key(|p| strsim::damerau_levenshtein(&lower, p.name()))
            .filter(|p| strsim::damerau_levenshtein(&lower, p.name()) <= (lower.len() / 3).max(1));
        let hint = nearest.map_or(String::new(), |p| {
            format!(" (did you mean `{}`?)", p.name())
        });
        let names: Vec<&str> = all.iter().map(|p| p.name()).collect();
        let arg = arg.map_or_else(|| "--planner".to_string(), ToString::to_string);
        let message = format!(
            "invalid value '{text}' for '{arg}': no planner of that name{hint}; the planners: {}\n",
            names.join(", ")
        );
        Err(clap::Error::raw(clap::error::ErrorKind::InvalidValue, message).with_cmd(cmd))
    }

    fn possible_values(
        &self,
    ) -> Option<Box<dyn Iterator<Item = clap::builder::PossibleValue> + '_>> {
        Some(Box::new(flycrane_core::planners::all().into_iter().map(
            |a| clap::builder::PossibleValue::new(a.name()).help(a.doc()),
        )))
    }
}

/// A duration in seconds: finite, above 0, at most 10 minutes.
pub fn positive_seconds(text: &str) -> Result<f64, NumberError> {
    match text.trim().parse::<f64>() {
        Ok(v) if v > 0.0 && v <= 600.0 => Ok(v),
        Ok(v) => Err(NumberError::Outside("(0, 600] s", v)),
        Err(_) => Err(NumberError::NotANumber(text.to_string(), " of seconds")),
    }
}

/// A number on the command line that is none, or outside its range.
#[derive(Debug, thiserror::Error)]
pub enum NumberError {
    /// Not a number (of what).
    #[error("\"{0}\" is not a number{1}")]
    NotANumber(String, &'static str),
    /// Outside the range.
    #[error("must be within {0}, got {1}")]
    Outside(&'static str, f64),
}

impl ViewArgs {
    /// The picture's size: the flags, else 1280 × 720 (640 × 360 for a recording).
    pub fn size(&self) -> (u32, u32) {
        let (w, h) = if self.record.is_some() {
            (640, 360)
        } else {
            (1280, 720)
        };
        (self.width.unwrap_or(w), self.height.unwrap_or(h))
    }
}

/// The smoothing after planning (`--smooth`).
#[derive(Clone, Copy, clap::ValueEnum)]
pub enum SmoothArg {
    /// The planner's own: by length after RRT and T-RRT, by cost after an anytime planner.
    Auto,
    /// Shortcuts that make the path shorter.
    Length,
    /// Shortcuts that do not raise its mechanical work.
    Cost,
    /// No smoothing.
    None,
}

/// A reader that stops early (`flycrane plan … | head`) ends the program quietly, as it does
/// any Unix tool, instead of a panic on the next line printed: Rust starts programs with
/// SIGPIPE ignored, and this restores its default.
fn quiet_on_broken_pipe() {
    // SAFETY: setting a signal's disposition to its default, once, before any thread starts.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
}

/// The headless program: parses the command line and runs the subcommand; the exit code
/// says how it went (0 success, 1 no path within the limits, 2 bad input). A program that
/// adds planners of its own registers them first ([`register`]), then calls this. `view`
/// and `fly --record`, which draw, are refused with exit 2 naming the `flycrane` program.
pub fn main() -> ExitCode {
    main_with(&Headless)
}

/// The program with `frontend` running what draws: `view` (the window, `--render`,
/// `--record`) and `fly --record`. The `flycrane` program is this with its viewer.
pub fn main_with(frontend: &dyn Frontend) -> ExitCode {
    quiet_on_broken_pipe();
    let _runtime_dir = typos::ensure_runtime_dir();
    let args: Vec<std::ffi::OsString> = std::env::args_os().collect();
    let command = <Cli as clap::CommandFactory>::command();
    let mut names: Vec<&str> = command.get_subcommands().map(|c| c.get_name()).collect();
    names.push("help");
    if let Some(message) = typos::unknown_subcommand(&args, &names) {
        eprintln!("error: {message}");
        return ExitCode::from(2);
    }
    let cli = Cli::parse_from(args);
    let result = match &cli.command {
        None => frontend.view(&cli.view),
        Some(Command::View(args)) => frontend.view(args),
        Some(Command::Inspect {
            scene,
            config,
            goal,
            compact,
        }) => with_scene(
            scene.as_deref(),
            inspect::Inspect {
                config: config.as_deref(),
                goal: *goal,
                compact: *compact,
            },
        )
        .and_then(|r| r),
        Some(Command::Check { scene }) => with_scene(scene.as_deref(), inspect::Check),
        Some(Command::Plan(args)) => plan::plan(args),
        Some(Command::Fly(args)) => fly::fly(args, frontend),
        Some(Command::Bench(args)) => bench::bench(args),
        Some(Command::Suite(args)) => suite::suite(args),
    };
    match result {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::from(2)
        }
    }
}
