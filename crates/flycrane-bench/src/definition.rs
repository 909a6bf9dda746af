//! What a benchmark is, whole: its scenes (with their files' text), each scene's entries
//! (a planner with its settings and one combination of swept values), the runs per entry and
//! the shard. It is written to `bench.json` when a benchmark begins, and a resume or a merge
//! compares it field by field: the same definition is the same run list (the
//! [`super::runs`] order) and the same results, so runs of two definitions are never mixed.

use super::RangeLimits;
use super::runs::{RunId, Shard, run_list};
use flycrane_core::planner::parameters::{ParameterError, Settings, all};
use flycrane_core::planner::smoothing::Smoothing;
use flycrane_core::planners;
use flycrane_core::planning::Job;

/// One planner's settings in a benchmark, with the name the reports give it.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(into = "EntryFile", try_from = "EntryFile")]
pub struct Entry {
    /// `rrt`, `trrt`, … (see [`Job::planner_name`]).
    pub name: String,
    /// What to run; the seed is replaced by each run's.
    pub job: Job,
    /// The swept parameters' values in this entry (empty without `--sweep`).
    pub swept: Vec<(String, f64)>,
}

/// One scene of a benchmark.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct BenchScene {
    /// Its name (the scene file's `name`).
    pub name: String,
    /// Where it was read from, as given (the built-in scene: `built-in`).
    pub source: String,
    /// The file's text, so that a changed file is noticed and a merge needs no file.
    pub contents: String,
    /// The space's unit of distance (for the header's settings).
    pub length_unit: String,
    /// Fig. 6's limits, where the scene has tension and force ranges.
    pub limits: Option<RangeLimits>,
    /// Its entries, the same planners and combinations in every scene.
    pub entries: Vec<Entry>,
    /// The suite family of the problem (`bench --suite`; `None` for a scene given by file,
    /// and in `bench.json` files written before suites).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub family: Option<String>,
}

/// A whole benchmark.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Bench {
    /// The format of `bench.json`.
    pub format: u32,
    /// Runs per scene and entry (seeds 1..=runs).
    pub runs: u64,
    /// The scenes.
    pub scenes: Vec<BenchScene>,
    /// The swept parameters (names, in sweep order).
    pub swept: Vec<String>,
    /// The shard this folder runs (`None`: all of it).
    pub shard: Option<Shard>,
}

/// The version of `bench.json` this code writes and reads.
pub const FORMAT: u32 = 1;

impl Bench {
    /// The entries (every scene has the same planners and combinations; the first scene's).
    pub fn entries(&self) -> &[Entry] {
        self.scenes.first().map_or(&[], |s| &s.entries)
    }

    /// The scenes' names.
    pub fn names(&self) -> Vec<&str> {
        self.scenes.iter().map(|s| s.name.as_str()).collect()
    }

    /// The longest time limit of any entry, s (∞: none).
    pub fn time_limit(&self) -> f64 {
        self.scenes
            .iter()
            .flat_map(|s| &s.entries)
            .map(|e| e.job.settings.max_time_s)
            .fold(0.0, f64::max)
    }

    /// The checkpoint times (s) of runs.csv's and the anytime table's best costs: those
    /// within the longest time limit of any entry.
    pub fn checkpoints(&self) -> Vec<f64> {
        super::anytime::checkpoints(self.time_limit())
    }

    /// Every run of the benchmark, all shards.
    pub fn all_runs(&self) -> Vec<RunId> {
        run_list(self.scenes.len(), self.entries().len(), self.runs)
    }

    /// The runs of this folder's shard (all of them without one).
    pub fn my_runs(&self) -> Vec<RunId> {
        let all = self.all_runs();
        match self.shard {
            Some(s) => s.select(&all),
            None => all,
        }
    }

    /// A run as messages name it: `Slot, trrt temperature_rate=0.5, seed 3`.
    pub fn describe(&self, id: RunId) -> String {
        let scene = self.scenes.get(id.scene);
        let entry = scene.and_then(|s| s.entries.get(id.entry));
        format!(
            "{}, {}, seed {}",
            scene.map_or("?", |s| s.name.as_str()),
            entry.map_or_else(|| "?".to_string(), Entry::label),
            id.seed
        )
    }

    /// How `other` differs from this benchmark, in words (the first difference), or
    /// `None` for the same definition; shards are compared only when `shards` is set.
    pub fn difference(&self, other: &Bench, shards: bool) -> Option<String> {
        if self.scenes.len() != other.scenes.len() {
            return Some(format!(
                "{} scenes there, {} here",
                self.scenes.len(),
                other.scenes.len()
            ));
        }
        for (k, (a, b)) in self.scenes.iter().zip(&other.scenes).enumerate() {
            if a.contents != b.contents || a.name != b.name {
                return Some(format!(
                    "scene {} ({}, read from {}) is not the file it was when the benchmark began ({})",
                    k + 1,
                    b.name,
                    b.source,
                    a.source
                ));
            }
            if a.family != b.family {
                let show = |f: &Option<String>| {
                    f.as_ref()
                        .map_or("no family".to_string(), |f| format!("family {f}"))
                };
                return Some(format!(
                    "scene {} ({}, read from {}) is in {} there, {} here",
                    k + 1,
                    b.name,
                    b.source,
                    show(&a.family),
                    show(&b.family)
                ));
            }
            if let Some(d) = entries_difference(&a.entries, &b.entries) {
                return Some(format!("{}: {d}", b.name));
            }
        }
        if self.runs != other.runs {
            return Some(format!("--runs {} there, {} here", self.runs, other.runs));
        }
        if self.swept != other.swept {
            return Some(format!(
                "swept parameters [{}] there, [{}] here",
                self.swept.join(", "),
                other.swept.join(", ")
            ));
        }
        if shards && self.shard != other.shard {
            let show = |s: Option<Shard>| s.map_or("no --shard".to_string(), |s| s.to_string());
            return Some(format!(
                "--shard {} there, {} here",
                show(self.shard),
                show(other.shard)
            ));
        }
        None
    }
}

/// How two scenes' entries differ, in words.
fn entries_difference(a: &[Entry], b: &[Entry]) -> Option<String> {
    let labels = |e: &[Entry]| e.iter().map(Entry::label).collect::<Vec<_>>().join(", ");
    if a.len() != b.len() || a.iter().zip(b).any(|(x, y)| x.label() != y.label()) {
        return Some(format!(
            "planners [{}] there, [{}] here",
            labels(a),
            labels(b)
        ));
    }
    for (x, y) in a.iter().zip(b) {
        for p in all() {
            let (u, v) = (p.get(&x.job.settings), p.get(&y.job.settings));
            if u.to_bits() != v.to_bits() {
                return Some(format!(
                    "{}: parameter {} is {} there, {} here",
                    x.label(),
                    p.name,
                    p.format(u),
                    p.format(v)
                ));
            }
        }
        if x.job.smoothing != y.job.smoothing
            || x.job.smoothing_attempts != y.job.smoothing_attempts
        {
            return Some(format!(
                "{}: smoothing {} there, {} here",
                x.label(),
                x.job.smoothing.name(),
                y.job.smoothing.name()
            ));
        }
    }
    None
}

impl Entry {
    /// The value of swept parameter `name` in this entry; `None` where its planner does not
    /// read it (it then ran once for every value of it).
    pub fn swept_value(&self, name: &str) -> Option<f64> {
        self.swept.iter().find(|(n, _)| n == name).map(|&(_, v)| v)
    }

    /// The planner with its swept values: `trrt`, `trrt temperature_rate=0.5`.
    pub fn label(&self) -> String {
        if self.swept.is_empty() {
            self.name.clone()
        } else {
            format!("{} {}", self.name, super::sweep::label(&self.swept))
        }
    }
}

/// An entry as `bench.json` holds it: the planner and smoothing by name, every parameter
/// by its table name.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
struct EntryFile {
    name: String,
    planner: String,
    swept: Vec<(String, f64)>,
    smoothing: String,
    smoothing_attempts: usize,
    parameters: serde_json::Map<String, serde_json::Value>,
}

impl From<Entry> for EntryFile {
    fn from(e: Entry) -> Self {
        Self {
            name: e.name,
            planner: e.job.planner.name().to_string(),
            swept: e.swept,
            smoothing: e.job.smoothing.name().to_string(),
            smoothing_attempts: e.job.smoothing_attempts,
            parameters: e.job.settings.to_json(),
        }
    }
}

/// Why an entry of `bench.json` cannot be read back.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum EntryError {
    /// No planner of that name here (a planner another program registered).
    #[error("unknown planner `{name}` (the planners here: {known})")]
    Planner {
        /// The name in the file.
        name: String,
        /// The planners this program knows.
        known: String,
    },
    /// No smoothing of that name.
    #[error("unknown smoothing `{0}`")]
    Smoothing(String),
    /// A parameter that is unknown or out of range.
    #[error(transparent)]
    Parameter(#[from] ParameterError),
}

impl TryFrom<EntryFile> for Entry {
    type Error = EntryError;

    fn try_from(f: EntryFile) -> Result<Self, EntryError> {
        let planner = planners::find(&f.planner).ok_or_else(|| {
            let names: Vec<&str> = planners::all().into_iter().map(|p| p.name()).collect();
            EntryError::Planner {
                name: f.planner.clone(),
                known: names.join(", "),
            }
        })?;
        let smoothing = [Smoothing::None, Smoothing::Length, Smoothing::Cost]
            .into_iter()
            .find(|s| s.name() == f.smoothing)
            .ok_or_else(|| EntryError::Smoothing(f.smoothing.clone()))?;
        let settings = Settings::from_json(&f.parameters)?;
        let mut job = Job::new(settings, planner, 1);
        job.smoothing = smoothing;
        job.smoothing_attempts = f.smoothing_attempts;
        Ok(Self {
            name: f.name,
            job,
            swept: f.swept,
        })
    }
}
