//! The per-family report as text: the Markdown table with its legend and the problems no
//! planner solved (`families.md`, and printed), and the CSV (`families.csv`).

use super::{ALL, FamilyRow, Report, Spread, Unsolved};
use crate::csv_field;
use std::fmt::Write as _;

/// A number as the table shows it: `-` for none, `∞` for +∞.
fn shown(v: Option<f64>, format: fn(f64) -> String) -> String {
    match v {
        Some(x) if x == f64::INFINITY => "∞".to_string(),
        Some(x) if x.is_finite() => format(x),
        _ => "-".to_string(),
    }
}

fn fixed2(x: f64) -> String {
    format!("{x:.2}")
}

fn fixed3(x: f64) -> String {
    format!("{x:.3}")
}

fn sci(x: f64) -> String {
    format!("{x:.3e}")
}

/// The references named in the rows, in order.
fn references(report: &Report) -> Vec<&str> {
    let mut out: Vec<&str> = Vec::new();
    for r in &report.rows {
        if !out.contains(&r.reference.as_str()) {
            out.push(&r.reference);
        }
    }
    out
}

/// The report as Markdown: the table, its legend, and the problems no planner solved.
pub fn markdown(report: &Report) -> String {
    let reference = references(report).join(", ");
    let mut out = String::from(
        "Per family (runs: problems x seeds of each planner; medians and means over them):\n\n\
         | family | planner | problems | runs | solved |",
    );
    for t in &report.checkpoints {
        let _ = write!(out, " by {t} s |");
    }
    let _ = writeln!(
        out,
        " t first, median (s) | MW first, median | MW first, mean | MW final, median | \
         MW final, mean | improvements, median | MW final / {reference}, median | \
         / {reference}, of means | pairs | at bound | above bound / {reference}, median | \
         / {reference}, of means |"
    );
    out.push_str(&"|---".repeat(17 + report.checkpoints.len()));
    out.push_str("|\n");
    for r in &report.rows {
        markdown_row(&mut out, r);
    }
    out.push('\n');
    out.push_str(&legend(&reference));
    out.push('\n');
    out.push_str(&unsolved_markdown(&report.unsolved, &report.not_run));
    out
}

fn markdown_row(out: &mut String, r: &FamilyRow) {
    let family = if r.family == ALL {
        format!("**{ALL}**")
    } else {
        r.family.clone()
    };
    let _ = write!(
        out,
        "| {family} | {} | {} | {} | {}/{} |",
        r.planner, r.problems, r.runs, r.solved, r.runs
    );
    for &f in &r.solved_at {
        let _ = write!(out, " {} |", fixed2(f));
    }
    let spread = |s: Option<Spread>| {
        [
            shown(s.map(|s| s.median), sci),
            shown(s.map(|s| s.mean), sci),
        ]
    };
    let [first_median, first_mean] = spread(r.first_mw);
    let [final_median, final_mean] = spread(r.final_mw);
    let _ = writeln!(
        out,
        " {} | {first_median} | {first_mean} | {final_median} | {final_mean} | {} | {} | {} | {} | {} | {} | {} |",
        shown(Some(r.median_first_s), fixed3),
        shown(r.improvements, |x| format!("{x}")),
        shown(r.ratio.map(|q| q.median), fixed3),
        shown(r.ratio.map(|q| q.of_means), fixed3),
        r.ratio.map_or(0, |q| q.pairs),
        shown(r.at_bound, fixed2),
        shown(r.excess_ratio.map(|q| q.median), fixed3),
        shown(r.excess_ratio.map(|q| q.of_means), fixed3),
    );
}

/// What the table's columns mean.
fn legend(reference: &str) -> String {
    format!(
        "- solved: runs with a path at the end; by T s: the fraction of the runs whose first \
         path came by T s (the checkpoints within the time limit).\n\
         - t first: the median time to the first path over all the runs, an unsolved run \
         counting as +inf (so ∞ when half the runs or more have no path).\n\
         - MW first, MW final: the mechanical work of the first and of the final path, both \
         after the run's smoothing, over the solved runs (first: those that kept it; - where \
         none did).\n\
         - improvements: falls of the best path cost after the first path, median over the \
         solved runs.\n\
         - MW final / {reference}: per problem and seed where both have a path (pairs), the \
         final MW over {reference}'s final MW; the median of those ratios, and the ratio of \
         the two means over the same pairs ({reference}: the entry with the same swept values).\n\
         - at bound: the fraction of the solved runs whose final MW is within 0.1% of the \
         problem's lower bound max(0, c(goal) - c(start)) (every path climbs at least from the \
         start's cost to the goal's): no planner can do better there. above bound / \
         {reference}: the same ratios of the MW above that bound (0/0 counting as 1), which \
         say how much of what could be improved was.\n"
    )
}

fn unsolved_markdown(unsolved: &[Unsolved], not_run: &[Unsolved]) -> String {
    let mut out = match (unsolved.is_empty(), not_run.is_empty()) {
        (true, true) => return "Every problem was solved by at least one planner.\n".to_string(),
        (true, false) => "Every problem that ran was solved by at least one planner.\n".to_string(),
        (false, _) => {
            let mut out = format!("Problems no planner solved ({}):\n\n", unsolved.len());
            for u in unsolved {
                let _ = writeln!(out, "- {} ({}, {} runs)", u.file, u.family, u.runs);
            }
            out
        }
    };
    if !not_run.is_empty() {
        let mut families: Vec<&str> = not_run.iter().map(|u| u.family.as_str()).collect();
        families.dedup();
        let _ = writeln!(
            out,
            "\nNot run ({} problem{}, the benchmark was stopped before them; `--resume` runs \
             them): families {}.",
            not_run.len(),
            if not_run.len() == 1 { "" } else { "s" },
            families.join(", ")
        );
    }
    out
}

/// The report as CSV: one line per row, empty fields for no value.
pub fn csv(report: &Report) -> String {
    let mut out = String::from("family,planner,reference,problems,runs,solved");
    for t in &report.checkpoints {
        let _ = write!(out, ",solved_by_{t}s");
    }
    out.push_str(
        ",median_first_time_s,first_mw_median,first_mw_mean,final_mw_median,final_mw_mean,\
         improvements_median,ratio_median,ratio_of_means,pairs,at_bound,\
         above_bound_ratio_median,above_bound_ratio_of_means\n",
    );
    let v = |x: Option<f64>| {
        x.filter(|x| !x.is_nan())
            .map_or(String::new(), |x| format!("{x:e}"))
    };
    for r in &report.rows {
        let _ = write!(
            out,
            "{},{},{},{},{},{}",
            csv_field(&r.family),
            csv_field(&r.planner),
            csv_field(&r.reference),
            r.problems,
            r.runs,
            r.solved
        );
        for &f in &r.solved_at {
            let _ = write!(out, ",{f}");
        }
        let _ = writeln!(
            out,
            ",{},{},{},{},{},{},{},{},{},{},{},{}",
            v(Some(r.median_first_s)),
            v(r.first_mw.map(|s| s.median)),
            v(r.first_mw.map(|s| s.mean)),
            v(r.final_mw.map(|s| s.median)),
            v(r.final_mw.map(|s| s.mean)),
            r.improvements.map_or(String::new(), |x| x.to_string()),
            v(r.ratio.map(|q| q.median)),
            v(r.ratio.map(|q| q.of_means)),
            r.ratio.map_or(0, |q| q.pairs),
            v(r.at_bound),
            v(r.excess_ratio.map(|q| q.median)),
            v(r.excess_ratio.map(|q| q.of_means))
        );
    }
    out
}
