//! Step tracing: what a traced iteration records as it goes ([`Recording`]) and the
//! [`StepTrace`] it becomes when the iteration ends.

use super::{Expansion, TreePlanner};
use crate::planner::space::Space;
use crate::planner::trace::{
    ConnectTrace, ExtendOutcome, ExtendTrace, GoalTrace, OptimalTrace, StepTrace, Target,
};

/// What a traced iteration has recorded so far (see [`crate::planner::trace`]).
pub(super) struct Recording<St> {
    pub(super) target: Target,
    pub(super) q_rand: Option<St>,
    pub(super) extends: Vec<ExtendTrace<St>>,
    pub(super) goal: Option<GoalTrace>,
    pub(super) optimal: Option<OptimalTrace>,
}

impl<St> Default for Recording<St> {
    fn default() -> Self {
        Self {
            target: Target::Sample,
            q_rand: None,
            extends: Vec::new(),
            goal: None,
            optimal: None,
        }
    }
}

impl<S: Space> TreePlanner<S> {
    /// Starts recording an iteration toward `q_rand` (while tracing).
    pub(super) fn record_target(&mut self, target: Target, q_rand: &S::State) {
        if self.tracing {
            self.recording = Recording {
                target,
                q_rand: Some(q_rand.clone()),
                ..Recording::default()
            };
        }
    }

    /// The recorded iteration as a [`StepTrace`].
    pub(super) fn finish_trace(
        &mut self,
        temperatures_before: Vec<f64>,
        expansion: &Expansion,
    ) -> Option<StepTrace<S::State>> {
        let recording = std::mem::take(&mut self.recording);
        let mut extends = recording.extends.into_iter();
        let extension = extends.next()?;
        let solved = matches!(expansion, Expansion::Added { solved: true, .. });
        let connection = match (self.params.bidirectional, extension.outcome) {
            (true, ExtendOutcome::Added { node, .. }) => Some(ConnectTrace {
                tree: 1 - extension.tree,
                target: node,
                steps: extends.collect(),
                joined: solved,
            }),
            _ => None,
        };
        Some(StepTrace {
            iteration: self.counters.expansions,
            algorithm: self.algorithm,
            target: recording.target,
            q_rand: recording.q_rand?,
            extension,
            goal: recording.goal,
            connection,
            temperatures_before,
            temperatures_after: self.temperatures(),
            solved,
            optimal: recording.optimal,
        })
    }
}
