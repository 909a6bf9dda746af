//! What a benchmark says of anytime runs (docs/evaluation.md §Anytime): for every run the
//! first path's time and mechanical work, the MW of the path at the end (both unsmoothed),
//! and the best path cost (docs/design.md §Path cost) at fixed times; per scene and planner
//! the medians of those (table.md's second table) and the median best cost against time
//! (the convergence figure, `flycrane_plot::runs::convergence_png`). Planners that stop at their
//! first path have the same numbers at the first path and at the end.

use super::{Entry, Record};
use flycrane_core::planner::Improvement;
use std::fmt::Write as _;

/// The times (s) at which runs.csv and the table give the best cost, those within the limit.
pub const CHECKPOINTS_S: [f64; 6] = [0.1, 0.3, 1.0, 3.0, 10.0, 30.0];

/// The first path of a run.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct First {
    /// When, s after the planner started.
    pub time_s: f64,
    /// Expansion attempts then (X).
    pub expansions: u64,
    /// Its mechanical work (unsmoothed).
    pub mechanical_work: f64,
    /// Its mechanical work after the run's smoothing (absent in records written before it
    /// was kept).
    #[serde(default)]
    pub smoothed_mechanical_work: Option<f64>,
}

/// Whether `t` s lies within a time limit of `limit_s` (∞: no limit).
pub(super) fn within(t: f64, limit_s: f64) -> bool {
    t <= limit_s * (1.0 + 1e-9)
}

/// The checkpoints within a time limit of `limit_s` (all of them for no limit).
pub fn checkpoints(limit_s: f64) -> Vec<f64> {
    CHECKPOINTS_S
        .into_iter()
        .filter(|&t| within(t, limit_s))
        .collect()
}

/// The best path cost `t` s into a run with `progress`; `None` before its first path.
pub fn best_at(progress: &[Improvement], t: f64) -> Option<f64> {
    let k = progress.partition_point(|i| i.time_s <= t);
    k.checked_sub(1).map(|k| progress[k].cost)
}

/// The median of `values`, where `None` (no path yet) counts as +∞; NaN for none at all.
pub fn median(values: impl IntoIterator<Item = Option<f64>>) -> f64 {
    let mut v: Vec<f64> = values
        .into_iter()
        .map(|x| x.unwrap_or(f64::INFINITY))
        .collect();
    v.sort_by(f64::total_cmp);
    match v.len() {
        0 => f64::NAN,
        n if n % 2 == 1 => v[n / 2],
        n => 0.5 * (v[n / 2 - 1] + v[n / 2]),
    }
}

/// The records of scene `scene` and entry `entry`.
fn of(records: &[Record], scene: usize, entry: usize) -> impl Iterator<Item = &Record> {
    records
        .iter()
        .filter(move |r| r.scene == scene && r.entry == entry)
}

/// The median best cost of scene `scene`'s entry `entry` at each of `times`.
pub fn convergence(records: &[Record], scene: usize, entry: usize, times: &[f64]) -> Vec<f64> {
    times
        .iter()
        .map(|&t| median(of(records, scene, entry).map(|r| best_at(&r.progress, t))))
        .collect()
}

/// runs.csv's anytime columns' names, for `times`.
pub fn csv_header(times: &[f64]) -> String {
    let mut out = String::from(
        ",first_time_s,first_expansions,first_mechanical_work,final_mechanical_work_raw,best_cost",
    );
    for t in times {
        let _ = write!(out, ",best_cost_at_{t}s");
    }
    out
}

/// Record `r`'s anytime columns, for `times` (empty where there is no value: no path, or a
/// time past the run's limit).
pub fn csv_fields(r: &Record, times: &[f64]) -> String {
    let e = |x: Option<f64>| x.map_or(String::new(), |x| format!("{x:e}"));
    let first = r.first;
    let mut out = format!(
        ",{},{},{},{},{}",
        first.map_or(String::new(), |f| f.time_s.to_string()),
        first.map_or(String::new(), |f| f.expansions.to_string()),
        e(first.map(|f| f.mechanical_work)),
        e(r.raw_mechanical_work),
        e(r.best_cost)
    );
    for &t in times {
        let kept = best_at(&r.progress, t).filter(|_| within(t, r.settings.max_time_s));
        let _ = write!(out, ",{}", e(kept));
    }
    out
}

/// table.md's anytime table: per scene and planner, the medians over the runs of the first
/// path's time and MW, the final MW (unsmoothed) and the best cost at each checkpoint
/// (a dash where fewer than half the runs had a path by then), at the checkpoints `times`
/// ([`super::Bench::checkpoints`]).
pub fn table_markdown(
    scene_names: &[&str],
    entries: &[Entry],
    records: &[Record],
    times: &[f64],
) -> String {
    let mut out = String::from(
        "Anytime (medians over the runs, unsmoothed; best cost = MW + w x length; \
         —: fewer than half the runs had a path by then):\n\n\
         | scene | planner | t first (s) | MW first | MW end |",
    );
    for t in times {
        let _ = write!(out, " best at {t} s |");
    }
    out.push_str("\n|---|---|---|---|---|");
    out.push_str(&"---|".repeat(times.len()));
    out.push('\n');
    for (s, scene) in scene_names.iter().enumerate() {
        for (e, entry) in entries.iter().enumerate() {
            let mine: Vec<&Record> = of(records, s, e).collect();
            let first = |f: fn(&First) -> f64| median(mine.iter().map(|r| r.first.as_ref().map(f)));
            let _ = write!(
                out,
                "| {scene} | {} | {} | {} | {} |",
                entry.label(),
                cell(first(|f| f.time_s), false),
                cell(first(|f| f.mechanical_work), true),
                cell(median(mine.iter().map(|r| r.raw_mechanical_work)), true)
            );
            for cost in convergence(records, s, e, times) {
                let _ = write!(out, " {} |", cell(cost, true));
            }
            out.push('\n');
        }
    }
    out
}

/// A table cell: `v` to 3 decimals (in scientific notation where `sci`), a dash where there
/// is no value (no path: an infinite or NaN median).
fn cell(v: f64, sci: bool) -> String {
    match (v.is_finite(), sci) {
        (false, _) => "—".to_string(),
        (true, true) => format!("{v:.3e}"),
        (true, false) => format!("{v:.3}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(time_s: f64, cost: f64) -> Improvement {
        Improvement {
            time_s,
            expansions: 0,
            nodes: 0,
            cost,
        }
    }

    #[test]
    fn the_best_cost_at_a_time_is_the_last_fall_before_it() {
        let p = [at(0.2, 5.0), at(0.9, 3.0), at(4.0, 2.5)];
        assert_eq!(best_at(&p, 0.1), None);
        assert_eq!(best_at(&p, 0.2), Some(5.0));
        assert_eq!(best_at(&p, 3.0), Some(3.0));
        assert_eq!(best_at(&p, 30.0), Some(2.5));
        assert_eq!(median([Some(1.0), None, Some(3.0)]), 3.0);
        assert_eq!(median([Some(1.0), None]), f64::INFINITY);
        assert_eq!(checkpoints(3.0), vec![0.1, 0.3, 1.0, 3.0]);
    }
}
