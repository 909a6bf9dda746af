//! The per-family report of a suite benchmark (`bench --suite`; `families.md` and
//! `families.csv`): per family of problems and planner entry, and over all families, the
//! runs, the fraction solved by 1, 10 and 60 s, the median time to the first path, the
//! median and mean mechanical work of the first and final paths after the run's smoothing,
//! the median number of improvements after the first path, and each entry's final MW over
//! the reference planner's (T-RRT's) on the same problems and seeds; where each problem's
//! lower bound of MW is known (`max(0, c(goal) − c(start))`: every path climbs at least from
//! the start's cost to the goal's), also the share of runs at that bound and the MW above it
//! over the reference's; then the problems no planner solved. Computed from the [`Bench`],
//! its [`Record`]s and the bounds (which follow from the scenes' texts), so `bench merge`
//! reports what one machine would.

use super::anytime::{median, within};
use super::{Bench, Entry, Record};
use std::collections::HashMap;

mod table;

pub use table::{csv, markdown};

/// The times (s) at which the report gives the solved fraction, those within the limit.
pub const SOLVED_AT_S: [f64; 3] = [1.0, 10.0, 60.0];

/// The family name of the rows over every family.
pub const ALL: &str = "all";

/// The planner the ratios divide by, where the benchmark has it.
pub const REFERENCE: &str = "trrt";

/// The families of `bench`, in the order of their first problems, each with the indices of
/// its scenes; empty when no scene has a family.
pub fn groups(bench: &Bench) -> Vec<(&str, Vec<usize>)> {
    let mut out: Vec<(&str, Vec<usize>)> = Vec::new();
    for (s, scene) in bench.scenes.iter().enumerate() {
        let Some(family) = scene.family.as_deref() else {
            continue;
        };
        match out.iter_mut().find(|(f, _)| *f == family) {
            Some((_, scenes)) => scenes.push(s),
            None => out.push((family, vec![s])),
        }
    }
    out
}

/// When run `r` had its first path (s after the planner started), `None` if it had none:
/// [`super::First::time_s`], or the run's time where it kept no first path.
pub fn solved_by(r: &Record) -> Option<f64> {
    r.solved.then(|| r.first.map_or(r.time_s, |f| f.time_s))
}

/// The entry the ratios of entry `e` divide by: the `trrt` entry with the same swept values
/// (or any `trrt` entry), else the first entry with those values.
pub fn reference(entries: &[Entry], e: usize) -> usize {
    let same: Vec<usize> = (0..entries.len())
        .filter(|&k| entries[k].swept == entries[e].swept)
        .collect();
    let trrt = |k: &usize| entries[*k].name == REFERENCE;
    same.iter()
        .copied()
        .find(trrt)
        .or_else(|| (0..entries.len()).find(trrt))
        .or_else(|| same.first().copied())
        .unwrap_or(0)
}

/// A median and a mean.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spread {
    /// The median.
    pub median: f64,
    /// The mean.
    pub mean: f64,
}

impl Spread {
    /// The median and mean of `values`; `None` for none.
    pub fn of(values: &[f64]) -> Option<Self> {
        (!values.is_empty()).then(|| Self {
            median: median(values.iter().map(|&v| Some(v))),
            mean: values.iter().sum::<f64>() / values.len() as f64,
        })
    }
}

/// An entry's final MW over its reference's, paired on the same problems and seeds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ratio {
    /// The median over the pairs of the per-run ratio.
    pub median: f64,
    /// The mean MW over the reference's mean MW, over the same pairs.
    pub of_means: f64,
    /// The pairs: problem and seed where both runs have a path.
    pub pairs: usize,
}

/// One row of the report: a family (or [`ALL`]) and an entry.
#[derive(Clone, Debug, PartialEq)]
pub struct FamilyRow {
    /// The family, or [`ALL`].
    pub family: String,
    /// The entry's label.
    pub planner: String,
    /// The entry the ratio divides by (its label).
    pub reference: String,
    /// Problems in the family.
    pub problems: usize,
    /// Runs (records) of this entry on them.
    pub runs: usize,
    /// Runs with a path at the end.
    pub solved: usize,
    /// The fraction of the runs with a first path by each of the report's checkpoints.
    pub solved_at: Vec<f64>,
    /// The median time to the first path, s (an unsolved run counts as +∞).
    pub median_first_s: f64,
    /// MW of the first path after smoothing, over the solved runs that kept it.
    pub first_mw: Option<Spread>,
    /// MW of the final path after smoothing, over the solved runs.
    pub final_mw: Option<Spread>,
    /// The median number of falls of the best cost after the first path.
    pub improvements: Option<f64>,
    /// The final MW over the reference's.
    pub ratio: Option<Ratio>,
    /// The fraction of the solved runs whose final MW is at the problem's lower bound
    /// (within [`AT_BOUND`]), where the bounds are known.
    pub at_bound: Option<f64>,
    /// The final MW above the bound over the reference's above it.
    pub excess_ratio: Option<Ratio>,
}

/// A final MW at most this much above its problem's lower bound, relative, is at it.
pub const AT_BOUND: f64 = 1e-3;

/// A problem that no planner solved in any run.
#[derive(Clone, Debug, PartialEq)]
pub struct Unsolved {
    /// Its family.
    pub family: String,
    /// Its scene file, as the benchmark read it.
    pub file: String,
    /// Its runs, all planners.
    pub runs: usize,
}

/// The whole report.
#[derive(Clone, Debug, PartialEq)]
pub struct Report {
    /// The times of the solved fractions (s).
    pub checkpoints: Vec<f64>,
    /// Per family and entry, then over all families.
    pub rows: Vec<FamilyRow>,
    /// The problems no planner solved.
    pub unsolved: Vec<Unsolved>,
    /// The problems with no run at all (a benchmark interrupted before them), by file.
    pub not_run: Vec<Unsolved>,
}

/// The report of `bench`'s `records`; `None` when the benchmark has no families.
pub fn report(bench: &Bench, records: &[Record]) -> Option<Report> {
    report_with_bounds(bench, records, &[])
}

/// [`report`], with each scene's lower bound of MW (by scene index; `None` or missing where
/// unknown).
pub fn report_with_bounds(
    bench: &Bench,
    records: &[Record],
    bounds: &[Option<f64>],
) -> Option<Report> {
    let families = groups(bench);
    if families.is_empty() {
        return None;
    }
    let limit = bench.time_limit();
    let checkpoints: Vec<f64> = SOLVED_AT_S
        .into_iter()
        .filter(|&t| within(t, limit))
        .collect();
    let all: Vec<usize> = families.iter().flat_map(|(_, s)| s.clone()).collect();
    let mut rows = Vec::new();
    let named = families.iter().map(|(f, s)| (*f, s.as_slice()));
    for group in named.chain([(ALL, all.as_slice())]) {
        for e in 0..bench.entries().len() {
            rows.push(row(bench, (records, bounds), group, e, &checkpoints));
        }
    }
    Some(Report {
        checkpoints,
        rows,
        unsolved: unsolved(bench, records),
        not_run: not_run(bench, records),
    })
}

/// The row of entry `e` over `scenes`, the problems of `family`.
fn row(
    bench: &Bench,
    (records, bounds): (&[Record], &[Option<f64>]),
    (family, scenes): (&str, &[usize]),
    e: usize,
    checkpoints: &[f64],
) -> FamilyRow {
    let entries = bench.entries();
    let of = |e: usize| -> Vec<&Record> {
        records
            .iter()
            .filter(|r| r.entry == e && scenes.contains(&r.scene))
            .collect()
    };
    let mine = of(e);
    let solved: Vec<&Record> = mine.iter().copied().filter(|r| r.solved).collect();
    let fraction = |t: f64| {
        let by = mine.iter().filter(|r| solved_by(r).is_some_and(|s| s <= t));
        by.count() as f64 / mine.len().max(1) as f64
    };
    let first: Vec<f64> = solved
        .iter()
        .filter_map(|r| r.first.and_then(|f| f.smoothed_mechanical_work))
        .collect();
    let improvements: Vec<Option<f64>> = solved
        .iter()
        .filter(|r| !r.progress.is_empty())
        .map(|r| Some((r.progress.len() - 1) as f64))
        .collect();
    let reference = reference(entries, e);
    let bound = |r: &Record| bounds.get(r.scene).copied().flatten();
    let excess = |r: &Record| Some((final_mw(r)? - bound(r)?).max(0.0));
    let at: Vec<bool> = solved
        .iter()
        .filter_map(|r| Some(excess(r)? <= AT_BOUND * bound(r)?))
        .collect();
    let at_bound =
        (!at.is_empty()).then(|| at.iter().filter(|&&a| a).count() as f64 / at.len() as f64);
    FamilyRow {
        family: family.to_string(),
        planner: entries[e].label(),
        reference: entries[reference].label(),
        problems: scenes.len(),
        runs: mine.len(),
        solved: solved.len(),
        solved_at: checkpoints.iter().map(|&t| fraction(t)).collect(),
        median_first_s: median(mine.iter().map(|r| solved_by(r))),
        first_mw: Spread::of(&first),
        final_mw: Spread::of(
            &solved
                .iter()
                .filter_map(|r| final_mw(r))
                .collect::<Vec<_>>(),
        ),
        improvements: (!improvements.is_empty()).then(|| median(improvements)),
        ratio: ratio(&mine, &of(reference), &final_mw),
        at_bound,
        excess_ratio: ratio(&mine, &of(reference), &excess),
    }
}

/// The MW of run `r`'s final path after smoothing, where it has one.
pub fn final_mw(r: &Record) -> Option<f64> {
    r.metrics.filter(|_| r.solved).map(|m| m.mechanical_work)
}

/// `a` over `b`, with 0/0 = 1.
fn divide(a: f64, b: f64) -> f64 {
    if a == b { 1.0 } else { a / b }
}

/// `measure` of `runs` over that of `reference`'s runs on the same problem and seed.
fn ratio(
    runs: &[&Record],
    reference: &[&Record],
    measure: &dyn Fn(&Record) -> Option<f64>,
) -> Option<Ratio> {
    let theirs: HashMap<(usize, u64), f64> = reference
        .iter()
        .filter_map(|r| measure(r).map(|mw| ((r.scene, r.seed), mw)))
        .collect();
    let pairs: Vec<(f64, f64)> = runs
        .iter()
        .filter_map(|r| Some((measure(r)?, *theirs.get(&(r.scene, r.seed))?)))
        .collect();
    if pairs.is_empty() {
        return None;
    }
    let sum = |f: fn(&(f64, f64)) -> f64| pairs.iter().map(f).sum::<f64>();
    Some(Ratio {
        median: median(pairs.iter().map(|&(a, b)| Some(divide(a, b)))),
        of_means: divide(sum(|p| p.0), sum(|p| p.1)),
        pairs: pairs.len(),
    })
}

/// The problems with runs and no path in any of them.
fn unsolved(bench: &Bench, records: &[Record]) -> Vec<Unsolved> {
    let mut out = Vec::new();
    for (s, scene) in bench.scenes.iter().enumerate() {
        let runs: Vec<&Record> = records.iter().filter(|r| r.scene == s).collect();
        if !runs.is_empty() && runs.iter().all(|r| !r.solved) {
            out.push(Unsolved {
                family: scene.family.clone().unwrap_or_default(),
                file: scene.source.clone(),
                runs: runs.len(),
            });
        }
    }
    out
}

/// The problems with no run (`runs` 0): an interrupted benchmark's rest.
fn not_run(bench: &Bench, records: &[Record]) -> Vec<Unsolved> {
    bench
        .scenes
        .iter()
        .enumerate()
        .filter(|&(s, _)| !records.iter().any(|r| r.scene == s))
        .map(|(_, scene)| Unsolved {
            family: scene.family.clone().unwrap_or_default(),
            file: scene.source.clone(),
            runs: 0,
        })
        .collect()
}

#[cfg(test)]
mod tests;
