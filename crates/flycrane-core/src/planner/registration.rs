//! A planner as the tools know it: its name, label and one-line doc, the parameters it
//! declares of its own and the rows it reads, and how it is made in any space
//! ([`PlannerDef`]). The built-in planners (RRT, T-RRT,
//! RRT*, T-RRT*, AT-RRT) are each a [`BuiltIn`]; a program adds its own by implementing
//! [`PlannerDef`] and registering it (`flycrane_core::planners::register`), after which
//! `--planner`, `--planners`, `--versus`, the viewer's picker, the path JSON and the bench's
//! files all know it by its name. Nothing here knows a kind of scene: `make` is generic over
//! the space.

use super::parameters::{PARAMETERS, Parameter, Readers};
use super::space::Space;
use super::stepwise::Planner;
use super::trrt::{Algorithm, Params, StartError, TreePlanner};

/// What the tools show of a planner.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PlannerInfo {
    /// Its name on the command line, in the path JSON and in the bench's files: lower case,
    /// no spaces (`rrtconnect`).
    pub name: &'static str,
    /// Its name as the literature writes it (the viewer's labels): `RRT-Connect`.
    pub label: &'static str,
    /// What it does, in one line (the command line's help).
    pub doc: &'static str,
    /// Whether it goes on improving its path after the first one, until a limit (the bench's
    /// anytime columns, the default smoothing by cost).
    pub anytime: bool,
}

/// A planner the tools can make and run, in any space.
pub trait PlannerDef: Sync + 'static {
    /// Its name, label, doc and whether it is anytime.
    fn info(&self) -> PlannerInfo;

    /// The parameters it declares of its own (OMPL's `declareParam`): rows of the table
    /// like the built-in ones, which registering it adds to every tool (`--set`, `--NAME`,
    /// `--sweep`, `--list-parameters`, the scene's `[planner]` table, the path JSON, runs.csv,
    /// the viewer's sliders, Python's keywords). Make each with
    /// [`declared`](crate::planner::parameters::declared) (stored among
    /// [`Params::declared`]'s values; `read_by: Readers::Declarer`) and read it in `make` with
    /// `params.declared(&ROW)`. By default none.
    fn parameters(&self) -> &'static [Parameter] {
        &[]
    }

    /// Whether it reads parameter `row`: where it does not, the viewer shows no slider for it,
    /// `--list-parameters --planner NAME` leaves it out, a sweep over it runs this planner
    /// once and a value given for it gets a note. By default the rows every planner reads
    /// (steering, edges, goal bias, limits) and its own ([`PlannerDef::parameters`]).
    fn reads(&self, row: &Parameter) -> bool {
        row.read_by == Readers::All || self.parameters().iter().any(|p| p.name == row.name)
    }

    /// The name a run is reported under, given the parameters it ran with (the built-ins add
    /// `-1tree` or `-published`); by default its name.
    fn report_name(&self, _params: &Params) -> String {
        self.info().name.to_string()
    }

    /// The planner in `space` from `start` to `goal`, with `params`, seeded; an error where
    /// the start or the goal is invalid.
    fn make<S: Space + 'static>(
        &self,
        space: S,
        start: S::State,
        goal: S::State,
        params: Params,
        seed: u64,
    ) -> Result<Box<dyn Planner<S>>, StartError>;
}

/// A built-in planner: [`TreePlanner`] running `Algorithm`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BuiltIn(pub Algorithm);

/// The built-in planners, in the order pickers list them.
pub static BUILT_IN: [BuiltIn; 5] = [
    BuiltIn(Algorithm::Rrt),
    BuiltIn(Algorithm::Trrt),
    BuiltIn(Algorithm::RrtStar),
    BuiltIn(Algorithm::TrrtStar),
    BuiltIn(Algorithm::AtRrt),
];

impl PlannerDef for BuiltIn {
    fn info(&self) -> PlannerInfo {
        PlannerInfo {
            name: self.0.name(),
            label: self.0.label(),
            doc: self.0.doc(),
            anytime: self.0.is_anytime(),
        }
    }

    /// The built-in table: the rows every planner reads and the built-in planners' own,
    /// of which each reads those its behaviour asks ([`Readers`]).
    fn parameters(&self) -> &'static [Parameter] {
        PARAMETERS
    }

    fn reads(&self, row: &Parameter) -> bool {
        row.is_read_by(self.0)
    }

    fn report_name(&self, params: &Params) -> String {
        self.0.report_name(&self.0.effective(*params))
    }

    fn make<S: Space + 'static>(
        &self,
        space: S,
        start: S::State,
        goal: S::State,
        params: Params,
        seed: u64,
    ) -> Result<Box<dyn Planner<S>>, StartError> {
        Ok(Box::new(TreePlanner::new(
            space,
            start,
            goal,
            (self.0, params),
            seed,
        )?))
    }
}
