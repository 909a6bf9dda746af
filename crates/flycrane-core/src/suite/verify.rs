//! The optional check of a written suite by planning: T-RRT (the default planner, seed 1,
//! no smoothing) on every problem with a time limit, in parallel, each problem's result
//! handed on as it finishes. Problems it does not solve are reported (`verify.json`,
//! [`VerifyReport::unsolved`]), never dropped from the suite.

use super::SuiteError;
use super::generate::GeneratedProblem;
use crate::kinds::{self, Kind, Visit};
use crate::planner::StartError;
use crate::planner::observer::Unobserved;
use crate::planner::{Algorithm, Smoothing};
use crate::planning::{self, Job};
use crate::scene::load::DiskAssets;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// The report's file name inside a suite's folder.
pub const VERIFY_FILE: &str = "verify.json";

/// The seed of every check's planner.
pub const VERIFY_SEED: u64 = 1;

/// What the check found.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct VerifyReport {
    /// The planner, `trrt`.
    pub planner: String,
    /// Its seed.
    pub seed: u64,
    /// Its time limit per problem, s.
    pub max_time_s: f64,
    /// Every problem, in the suite's order.
    pub problems: Vec<VerifyEntry>,
    /// The files of the problems it did not solve in time.
    pub unsolved: Vec<PathBuf>,
}

/// One problem's check.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct VerifyEntry {
    /// Its scene file, relative to the suite's folder.
    pub file: PathBuf,
    /// Its family.
    pub family: String,
    /// Its index in the family.
    pub index: usize,
    /// Whether a path was found within the limit.
    pub solved: bool,
    /// Planning time, s (the limit where unsolved).
    pub time_s: f64,
    /// Nodes in the trees.
    pub nodes: usize,
}

/// Plans every problem of `problems` with T-RRT for at most `seconds` each, on `threads`
/// worker threads; `done` sees each entry as its run finishes.
pub fn verify(
    problems: &[GeneratedProblem],
    seconds: f64,
    threads: usize,
    done: &(dyn Fn(&VerifyEntry) + Sync),
) -> Result<VerifyReport, SuiteError> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| SuiteError::Threads {
            threads,
            why: e.to_string(),
        })?;
    let entries: Result<Vec<VerifyEntry>, SuiteError> = pool.install(|| {
        problems
            .par_iter()
            .map(|p| {
                let entry = verify_one(p, seconds)?;
                done(&entry);
                Ok(entry)
            })
            .collect()
    });
    let entries = entries?;
    Ok(VerifyReport {
        planner: Algorithm::Trrt.name().to_string(),
        seed: VERIFY_SEED,
        max_time_s: seconds,
        unsolved: entries
            .iter()
            .filter(|e| !e.solved)
            .map(|e| e.file.clone())
            .collect(),
        problems: entries,
    })
}

/// T-RRT on one problem.
fn verify_one(p: &GeneratedProblem, seconds: f64) -> Result<VerifyEntry, SuiteError> {
    let file = p.entry.file.display().to_string();
    let failed = |why: String| SuiteError::Verify {
        file: file.clone(),
        why,
    };
    let assets = DiskAssets {
        dir: PathBuf::new(),
    };
    let scene =
        kinds::load_any_str(&p.text, &file, None, &assets).map_err(|e| failed(e.to_string()))?;
    let (solved, time_s, nodes) = kinds::dispatch(scene, Plan { seconds })
        .map_err(|e| failed(e.to_string()))?
        .map_err(|e| failed(e.to_string()))?;
    Ok(VerifyEntry {
        file: p.entry.file.clone(),
        family: p.entry.family.clone(),
        index: p.entry.index,
        solved,
        time_s,
        nodes,
    })
}

/// One T-RRT run: solved, time, nodes.
struct Plan {
    seconds: f64,
}

impl Visit for Plan {
    type Output = Result<(bool, f64, usize), StartError>;

    fn visit<K: Kind>(self, problem: K) -> Self::Output {
        let mut job = Job::for_problem(&problem, Algorithm::Trrt, VERIFY_SEED);
        job.settings.max_time_s = self.seconds;
        job.smoothing = Smoothing::None;
        let run = planning::run(&problem, &job, &mut Unobserved)?;
        Ok((run.path.is_some(), run.time_s, run.nodes))
    }
}
