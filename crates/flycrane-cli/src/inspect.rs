//! `flycrane inspect` and `flycrane check`: one state's report as JSON, and whether a scene's
//! start and goal are valid (with the cost's factors, or every violation). Written once over
//! [`Problem`]; the kind of scene is picked at [`flycrane_core::kinds::dispatch`].

use anyhow::{Result, anyhow};
use flycrane_core::kinds::{Kind, Visit};
use flycrane_core::problem::Verdict;
use std::process::ExitCode;

/// `inspect`'s arguments.
pub struct Inspect<'a> {
    /// `--config`, as typed.
    pub config: Option<&'a str>,
    /// `--goal`.
    pub goal: bool,
    /// `--compact`.
    pub compact: bool,
}

impl Visit for Inspect<'_> {
    type Output = Result<ExitCode>;

    fn visit<K: Kind>(self, problem: K) -> Result<ExitCode> {
        let [start, goal] = problem.ends();
        let state = match self.config {
            Some(text) => problem
                .parse_state(text)
                .map_err(|e| anyhow!("argument --config: {e}"))?,
            None if self.goal => goal,
            None => start,
        };
        let report = problem.inspect(&state);
        let text = if self.compact {
            serde_json::to_string(&report)?
        } else {
            serde_json::to_string_pretty(&report)?
        };
        println!("{text}");
        Ok(ExitCode::SUCCESS)
    }
}

/// `check`: what the scene holds and whether its start and goal are valid; exit 0 when both
/// are, else 2.
pub struct Check;

impl Visit for Check {
    type Output = ExitCode;

    fn visit<K: Kind>(self, problem: K) -> ExitCode {
        let note = problem
            .kind_note()
            .map_or_else(String::new, |n| format!(" ({n})"));
        println!(
            "scene {} ({}): loaded{note}",
            problem.name(),
            problem.source()
        );
        if !problem.description().is_empty() {
            println!("  {}", problem.description());
        }
        for line in problem.summary() {
            println!("  {line}");
        }
        let [start, goal] = problem.ends();
        report_ends([
            ("start", problem.verdict(&start)),
            ("goal", problem.verdict(&goal)),
        ])
    }
}

/// Prints whether each end is valid (with its cost and the cost's factors) or what it
/// violates; exit 0 when both are valid, else 2.
pub fn report_ends(ends: [(&str, Verdict); 2]) -> ExitCode {
    let mut all_valid = true;
    for (label, verdict) in ends {
        if verdict.valid {
            let cost = verdict.cost.unwrap_or(f64::NAN);
            println!("{label}: valid (cost {cost:.6e})");
            for f in &verdict.factors {
                println!("  {f}");
            }
        } else {
            all_valid = false;
            println!("{label}: INVALID");
            for v in &verdict.violations {
                println!("  - {v}");
            }
        }
    }
    if all_valid {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(2)
    }
}
