//! The subcommands, each written once over `flycrane::problem::Problem`: `inspect` and
//! `check`, `plan`, `bench` and `view` (with `--render`), and the tuning flags they share;
//! `suite`, which writes generated problems.

pub mod bench;
pub mod inspect;
pub mod plan;
pub mod record;
pub mod suite;
pub mod tuning;
pub mod typos;
pub mod view;

use anyhow::{Result, bail};
use flycrane::problem::Problem;

/// An error naming what makes the problem's start or goal invalid, if either is.
pub fn ends_valid<P: Problem>(problem: &P) -> Result<()> {
    let [start, goal] = problem.ends();
    for (label, state) in [("start", start), ("goal", goal)] {
        let v = problem.verdict(&state);
        if !v.valid {
            bail!(
                "{}: the {label} configuration is invalid: {}",
                problem.source(),
                v.violations.join("; ")
            );
        }
    }
    Ok(())
}
