//! A loaded problem of any kind behind one object-safe trait, [`Held`], so that the Python
//! `Scene` holds one type: [`hold`] hands a scene file to the core's dispatch, which makes a
//! [`Holder`] of its kind. Everything here is plain Rust data (no Python): numbers in and
//! out in the command line's units, the path JSON as the CLI writes it, runs as the bench
//! runs them. The one generic implementation serves every kind.

use flycrane_bench::{self as bench, BenchScene, Control, Entry, Record, RunId};
use flycrane_core::kinds::{self, Kind, KindError, SceneFile, Visit};
use flycrane_core::planner::parameters::Settings;
use flycrane_core::planner::{Control as Step, Expansion, Planner, StartError};
use flycrane_core::planning::{self, Job, PathReport};
use flycrane_core::problem::{Evaluation, Quantity, StateError, StateOf, Verdict};
use rayon::prelude::*;
use std::sync::Arc;
use std::time::Instant;

/// What `check` reports of a problem.
pub struct CheckReport {
    /// The scene's one-line description.
    pub description: String,
    /// What it holds, a line each.
    pub summary: Vec<String>,
    /// The start's and the goal's verdicts.
    pub ends: [Verdict; 2],
}

/// One tree of a planner: its nodes' states (flattened, `dimension` numbers each), their
/// parents (-1 for the root) and costs.
pub struct TreeData {
    /// States, row by row.
    pub states: Vec<f64>,
    /// Parent indices, -1 at the root.
    pub parents: Vec<i64>,
    /// Node costs.
    pub costs: Vec<f64>,
}

/// What one planning job gave.
pub struct PlanData {
    /// The path JSON, exactly as `flycrane plan --out` writes it.
    pub json: String,
    /// A path was found.
    pub solved: bool,
    /// The returned (smoothed) path's states, flattened.
    pub waypoints: Vec<f64>,
    /// The planner's own path, before smoothing, flattened.
    pub raw_waypoints: Vec<f64>,
    /// Each fall of the best path's cost: time (s), expansions, nodes, cost.
    pub progress: Vec<[f64; 4]>,
    /// The planner's trees.
    pub trees: Vec<TreeData>,
}

/// A bad row of `evaluate`'s input: its index and why.
pub struct BadRow(pub usize, pub StateError);

/// A loaded problem of any kind, as the bindings use it.
pub trait Held: Send + Sync {
    /// The scene's name.
    fn name(&self) -> &str;
    /// Where it came from.
    fn source(&self) -> &str;
    /// Its `kind` keyword.
    fn keyword(&self) -> &'static str;
    /// The names of a state's numbers (`x`, `y`, ...).
    fn state_names(&self) -> Vec<&'static str>;
    /// The unit of the space's lengths (`m`, or none).
    fn length_unit(&self) -> &'static str;
    /// The cost's name (`normalized`, `paper`, the map's).
    fn cost_kind(&self) -> &'static str;
    /// What `evaluate` writes besides validity, cost and contact.
    fn quantities(&self) -> &'static [Quantity];
    /// The start's and goal's numbers.
    fn ends(&self) -> [Vec<f64>; 2];
    /// The table's defaults with the scene's `[planner]` values.
    fn settings(&self) -> Settings;
    /// What `flycrane check` prints.
    fn check(&self) -> CheckReport;
    /// `flycrane inspect`'s JSON at the state `numbers` describe.
    fn inspect_json(&self, numbers: &[f64]) -> Result<String, StateError>;
    /// `evaluate` of `rows` (flattened, a state's numbers each), in parallel: validity, cost
    /// (NaN where none), contact and the quantities (their widths summed per row).
    fn evaluate(&self, rows: &[f64], out: EvaluateOut<'_>) -> Result<(), BadRow>;
    /// Plans `job` from the scene's start to its goal; `interrupted` is asked now and then
    /// (true: stop now and give back nothing).
    fn plan(
        &self,
        job: &Job,
        interrupted: &mut dyn FnMut() -> bool,
    ) -> Result<Option<PlanData>, StartError>;
    /// Runs `ids` of a benchmark whose entries for this scene are `entries`.
    fn bench(
        &self,
        entries: &[Entry],
        ids: &[RunId],
        control: &Control,
    ) -> Result<Vec<Record>, bench::BenchError>;
    /// Table I's scene: its name, where it came from and the entries it is run with.
    fn bench_scene(&self, entries: Vec<Entry>, source: String, contents: String) -> BenchScene;
}

/// Where `evaluate` writes, one item (or a quantity's width) per row.
pub struct EvaluateOut<'a> {
    /// Valid.
    pub valid: &'a mut [bool],
    /// c(q), NaN where none.
    pub cost: &'a mut [f64],
    /// Something touches.
    pub collides: &'a mut [bool],
    /// The quantities, row by row, each row the quantities' widths summed long (at least
    /// 1, so that every row has a place even where there are none).
    pub values: &'a mut [f64],
}

/// Rows per parallel task: large enough that rayon's overhead vanishes.
const CHUNK: usize = 256;

/// A problem of kind `K`.
pub struct Holder<K: Kind> {
    problem: K,
}

/// A scene's problem, whatever its kind, or why the scene cannot become one.
pub fn hold(scene: SceneFile) -> Result<Arc<dyn Held>, KindError> {
    kinds::dispatch(scene, Hold)
}

/// The visit that wraps a problem of any kind.
struct Hold;

impl Visit for Hold {
    type Output = Arc<dyn Held>;

    fn visit<K: Kind>(self, problem: K) -> Arc<dyn Held> {
        Arc::new(Holder { problem })
    }
}

impl<K: Kind> Holder<K> {
    fn numbers(&self, states: &[StateOf<K>]) -> Vec<f64> {
        states
            .iter()
            .flat_map(|s| self.problem.state_numbers(s))
            .collect()
    }
}

impl<K: Kind> Held for Holder<K> {
    fn name(&self) -> &str {
        self.problem.name()
    }

    fn source(&self) -> &str {
        self.problem.source()
    }

    fn keyword(&self) -> &'static str {
        K::KEYWORD
    }

    fn state_names(&self) -> Vec<&'static str> {
        self.problem.state_syntax().split(',').collect()
    }

    fn length_unit(&self) -> &'static str {
        self.problem.length_unit()
    }

    fn cost_kind(&self) -> &'static str {
        self.problem.cost_kind()
    }

    fn quantities(&self) -> &'static [Quantity] {
        self.problem.quantities()
    }

    fn ends(&self) -> [Vec<f64>; 2] {
        self.problem.ends().map(|s| self.problem.state_numbers(&s))
    }

    fn settings(&self) -> Settings {
        self.problem.settings()
    }

    fn check(&self) -> CheckReport {
        let p = &self.problem;
        CheckReport {
            description: p.description().to_string(),
            summary: p.summary(),
            ends: p.ends().map(|s| p.verdict(&s)),
        }
    }

    fn inspect_json(&self, numbers: &[f64]) -> Result<String, StateError> {
        let state = self.problem.state_from_numbers(numbers)?;
        let report = self.problem.inspect(&state);
        // The report is plain numbers, booleans and strings: it always serialises.
        Ok(serde_json::to_string(&report).unwrap_or_default())
    }

    fn evaluate(&self, rows: &[f64], out: EvaluateOut<'_>) -> Result<(), BadRow> {
        let dim = self.state_names().len();
        let width: usize = self.quantities().iter().map(|q| q.width).sum();
        let stride = width.max(1);
        let p = &self.problem;
        rows.par_chunks(dim * CHUNK)
            .zip(out.valid.par_chunks_mut(CHUNK))
            .zip(out.cost.par_chunks_mut(CHUNK))
            .zip(out.collides.par_chunks_mut(CHUNK))
            .zip(out.values.par_chunks_mut(stride * CHUNK))
            .enumerate()
            .try_for_each(|(chunk, ((((rows, valid), cost), collides), values))| {
                for (k, row) in rows.chunks(dim).enumerate() {
                    let s = p
                        .state_from_numbers(row)
                        .map_err(|e| BadRow(chunk * CHUNK + k, e))?;
                    let slot = values
                        .get_mut(k * width..(k + 1) * width)
                        .unwrap_or(&mut []);
                    let Evaluation {
                        valid: v,
                        cost: c,
                        collides: touching,
                    } = p.evaluate(&s, slot);
                    valid[k] = v;
                    cost[k] = c.unwrap_or(f64::NAN);
                    collides[k] = touching;
                }
                Ok(())
            })
    }

    fn plan(
        &self,
        job: &Job,
        interrupted: &mut dyn FnMut() -> bool,
    ) -> Result<Option<PlanData>, StartError> {
        let mut stopped = false;
        let mut observer = |_: &dyn Planner<_>, _: &Expansion| {
            stopped = stopped || interrupted();
            if stopped { Step::Stop } else { Step::Continue }
        };
        // One planner, or a race of `job.threads` (`threads=N`) whose winner's trees are kept.
        let (planner, run) = if job.threads > 1 {
            let planners = planning::planners(&self.problem, job)?;
            let won = planning::race::race_to_first_path(planners, job, &mut observer);
            let run = won.finish(job);
            (won.planner, run)
        } else {
            let mut planner = planning::planner(&self.problem, job)?;
            let started = Instant::now();
            let outcome = planner.run(&job.settings.limits(), &mut observer);
            let time_s = started.elapsed().as_secs_f64();
            let run = planning::finish(planner.as_ref(), job, outcome, time_s);
            (planner, run)
        };
        if stopped {
            return Ok(None);
        }
        let report = PathReport::new(&self.problem, job, &run);
        let mut json = serde_json::to_string_pretty(&report).unwrap_or_default();
        json.push('\n');
        let trees = planner
            .trees()
            .iter()
            .map(|t| TreeData {
                states: t
                    .nodes()
                    .iter()
                    .flat_map(|n| self.problem.state_numbers(&n.state))
                    .collect(),
                parents: t
                    .nodes()
                    .iter()
                    .map(|n| n.parent.map_or(-1, i64::from))
                    .collect(),
                costs: t.nodes().iter().map(|n| n.cost).collect(),
            })
            .collect();
        Ok(Some(PlanData {
            json,
            solved: run.path.is_some(),
            waypoints: run
                .path
                .as_deref()
                .map_or_else(Vec::new, |p| self.numbers(p)),
            raw_waypoints: run
                .raw_path
                .as_deref()
                .map_or_else(Vec::new, |p| self.numbers(p)),
            progress: run
                .progress
                .iter()
                .map(|i| [i.time_s, i.expansions as f64, i.nodes as f64, i.cost])
                .collect(),
            trees,
        }))
    }

    fn bench(
        &self,
        entries: &[Entry],
        ids: &[RunId],
        control: &Control,
    ) -> Result<Vec<Record>, bench::BenchError> {
        bench::run(&self.problem, entries, ids, control)
    }

    fn bench_scene(&self, entries: Vec<Entry>, source: String, contents: String) -> BenchScene {
        BenchScene {
            name: self.problem.name().to_string(),
            source,
            contents,
            length_unit: self.problem.length_unit().to_string(),
            limits: self.problem.range_limits(),
            entries,
            family: None,
        }
    }
}
