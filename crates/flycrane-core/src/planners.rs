//! The planners by name: the built-in ones and those a program registers ([`register`]) before
//! it starts its tools. A [`PlannerId`] is one entry: what the command line's `--planner`,
//! `--planners` and `--versus`, the viewer's picker, planning jobs, the path JSON and the
//! bench's files name a planner by. [`find`] looks one up by name, [`all`] lists them (the
//! built-ins first, in the order pickers show them).
//!
//! A program's own planner (`examples/rrt_connect.rs`) is a type implementing
//! [`PlannerDef`]; `planners::register(&MY_PLANNER)` adds it, and every tool then offers it.

use crate::kinds::{AnyPlanner, Kind, MakePlanner, PlannerMade};
use crate::planner::parameters::{DeclareError, Parameter, declare};
use crate::planner::registration::{BUILT_IN, PlannerInfo};
use crate::planner::{Algorithm, Params};
use crate::problem::StateOf;
use std::sync::{Arc, RwLock};

pub use crate::planner::registration::PlannerDef;

/// One planner of the list: a handle, copied freely, compared by name.
#[derive(Clone, Copy)]
pub struct PlannerId(&'static dyn AnyPlanner);

/// The planners registered beyond the built-in ones, in the order they were.
static REGISTERED: RwLock<Vec<PlannerId>> = RwLock::new(Vec::new());

/// Why a planner cannot be registered.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum RegisterError {
    /// Its name is taken.
    #[error("a planner called \"{0}\" is already registered")]
    Taken(&'static str),
    /// Its name is empty or holds characters other than lower-case letters, digits, `_` and `-`.
    #[error("\"{0}\" is no planner name: use lower-case letters, digits, _ and -")]
    Name(&'static str),
    /// A parameter it declares is refused.
    #[error("planner \"{0}\": {1}")]
    Parameter(&'static str, DeclareError),
}

/// Adds `planner` to the list, after the built-in ones and those added before.
pub fn register(planner: &'static dyn AnyPlanner) -> Result<PlannerId, RegisterError> {
    let id = PlannerId(planner);
    let name = id.name();
    let legal = |c: char| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_' || c == '-';
    if name.is_empty() || !name.chars().all(legal) {
        return Err(RegisterError::Name(name));
    }
    if find(name).is_some() {
        return Err(RegisterError::Taken(name));
    }
    declare(planner.declared_rows()).map_err(|e| RegisterError::Parameter(name, e))?;
    REGISTERED
        .write()
        .unwrap_or_else(std::sync::PoisonError::into_inner)
        .push(id);
    Ok(id)
}

/// Every planner: the built-in ones, then the registered ones.
pub fn all() -> Vec<PlannerId> {
    let mut out: Vec<PlannerId> = BUILT_IN.iter().map(|b| PlannerId(b)).collect();
    out.extend(
        REGISTERED
            .read()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
            .iter()
            .copied(),
    );
    out
}

/// The planner called `name`, if there is one.
pub fn find(name: &str) -> Option<PlannerId> {
    all().into_iter().find(|p| p.name() == name)
}

impl PlannerId {
    /// Its name, label, doc and whether it is anytime.
    pub fn info(self) -> PlannerInfo {
        self.0.planner_info()
    }

    /// Its name on the command line and in reports.
    pub fn name(self) -> &'static str {
        self.info().name
    }

    /// Its name as the literature writes it (the viewer's labels).
    pub fn label(self) -> &'static str {
        self.info().label
    }

    /// What it does, in one line.
    pub fn doc(self) -> &'static str {
        self.info().doc
    }

    /// Whether it improves its path after the first, until a limit.
    pub fn is_anytime(self) -> bool {
        self.info().anytime
    }

    /// Whether it reads parameter `row`.
    pub fn reads(self, row: &Parameter) -> bool {
        self.0.reads_row(row)
    }

    /// The parameters it declares of its own (the built-ins: the built-in table).
    pub fn parameters(self) -> &'static [Parameter] {
        self.0.declared_rows()
    }

    /// The name a run with `params` is reported under (`trrt-1tree`, `atrrt-published`).
    pub fn report_name(self, params: &Params) -> String {
        self.0.name_for(params)
    }

    /// The built-in algorithm it runs, where it is one.
    pub fn built_in(self) -> Option<Algorithm> {
        Algorithm::from_name(self.name())
    }

    /// This planner in the space of problem `K` from `start` to `goal`, with `params`, seeded.
    pub fn make<K: Kind>(
        self,
        space: Arc<K::Space>,
        start: StateOf<K>,
        goal: StateOf<K>,
        params: Params,
        seed: u64,
    ) -> PlannerMade<K> {
        <K as MakePlanner>::make_planner(self.0, space, start, goal, params, seed)
    }
}

impl From<Algorithm> for PlannerId {
    fn from(a: Algorithm) -> Self {
        // BUILT_IN's order; a test checks each index names its algorithm.
        let k = match a {
            Algorithm::Rrt => 0,
            Algorithm::Trrt => 1,
            Algorithm::RrtStar => 2,
            Algorithm::TrrtStar => 3,
            Algorithm::AtRrt => 4,
        };
        PlannerId(&BUILT_IN[k])
    }
}

impl Default for PlannerId {
    /// T-RRT.
    fn default() -> Self {
        Algorithm::default().into()
    }
}

impl PartialEq for PlannerId {
    fn eq(&self, other: &Self) -> bool {
        self.name() == other.name()
    }
}

impl Eq for PlannerId {}

impl PartialEq<Algorithm> for PlannerId {
    fn eq(&self, other: &Algorithm) -> bool {
        self.name() == other.name()
    }
}

impl std::hash::Hash for PlannerId {
    fn hash<H: std::hash::Hasher>(&self, state: &mut H) {
        self.name().hash(state);
    }
}

impl std::fmt::Debug for PlannerId {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::fmt::Display for PlannerId {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_algorithm_is_its_own_built_in_planner() {
        for a in Algorithm::ALL {
            assert_eq!(PlannerId::from(a).built_in(), Some(a));
            assert_eq!(PlannerId::from(a).name(), a.name());
        }
    }
}
