//! One extension of a tree (Algorithm 1, lines 4–9): the nearest node q_near, refinement
//! control (Algorithm 3), the step of at most δ to q_new, the validity of q_new and its edge,
//! and the transition test (Algorithm 2), counted and, while tracing, recorded.

use super::outcome::{
    ABOVE_MAX_COST, COUNTER_NAMES, DOWNHILL, REFINEMENT_REJECTED, UPHILL_ACCEPTED, UPHILL_REJECTED,
};
use super::{Expansion, TreeIndex, TreePlanner};
use crate::planner::refinement_control::refinement_control;
use crate::planner::space::Space;
use crate::planner::trace::{ExtendOutcome, ExtendTrace, RefinementTrace, TransitionTrace};
use crate::planner::transition_test::Transition;

/// Why an extension added nothing.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Failure {
    /// Refinement control refused it.
    Refinement(RefinementTrace),
    /// The target is the nearest node.
    NoProgress,
    /// q_new is invalid.
    InvalidState,
    /// q_new is valid, its edge is not.
    InvalidEdge,
    /// The transition test refused q_new.
    Transition(TransitionTrace),
}

impl Failure {
    pub(super) fn expansion(self) -> Expansion {
        match self {
            Failure::Refinement(_) => Expansion::Refused(COUNTER_NAMES[4]),
            Failure::NoProgress | Failure::InvalidState | Failure::InvalidEdge => {
                Expansion::Invalid
            }
            Failure::Transition(t) => match t.verdict {
                Transition::AboveMaxCost => Expansion::Refused(COUNTER_NAMES[3]),
                _ => Expansion::Refused(COUNTER_NAMES[2]),
            },
        }
    }
}

/// The outcome of one extension toward a target.
pub(super) enum Extend<St> {
    /// A node was added.
    Added { node: u32 },
    /// The target is within δ of the nearest node and the edge to it passes: nothing added.
    Reaches,
    /// Nothing added; q_new and its cost where extend made one.
    Failed {
        why: Failure,
        q_new: Option<St>,
        c_new: Option<f64>,
    },
}

impl<S: Space> TreePlanner<S> {
    /// The transition test for tree `t`, moving from cost `c_i` to `c_j` along the path; also
    /// kept as the last transition (for tracing).
    pub(super) fn transition(&mut self, t: TreeIndex, c_i: f64, c_j: f64) -> TransitionTrace {
        let range = self.trees[t].cost_range();
        let temperature_before = self.temperatures[t].value;
        let (verdict, threshold) = self.temperatures[t].test_with_threshold(
            c_i,
            c_j,
            self.params.max_cost,
            range,
            self.params.transition,
            &mut self.rng,
        );
        let tested = TransitionTrace {
            verdict,
            c_i,
            c_j,
            c_max: self.params.max_cost,
            cost_range: range,
            mode: self.params.transition,
            threshold,
            temperature_before,
            temperature_after: self.temperatures[t].value,
        };
        self.last_transition = Some(tested);
        self.counters[match verdict {
            Transition::AboveMaxCost => ABOVE_MAX_COST,
            Transition::Downhill => DOWNHILL,
            Transition::UphillAccepted { .. } => UPHILL_ACCEPTED,
            Transition::UphillRejected { .. } => UPHILL_REJECTED,
        }] += 1;
        tested
    }

    /// Extends tree `t` from node `near` toward `target` by at most δ (Algorithm 1, lines 4–9).
    /// With `refine`, T-RRT's refinement control applies. When `target_cost` is given, the target
    /// is a node of the other tree: within δ it is not added but reported as reached once its
    /// edge and transition test pass. While tracing, the extension is recorded.
    pub(super) fn extend(
        &mut self,
        t: TreeIndex,
        near: u32,
        target: &S::State,
        target_cost: Option<f64>,
        refine: bool,
    ) -> Extend<S::State> {
        let near_state = self.trees[t].node(near).state.clone();
        let near_cost = self.trees[t].node(near).cost;
        let d = self.space.distance(&near_state, target);
        self.last_transition = None;
        let result = self.extend_from(
            t,
            near,
            &near_state,
            near_cost,
            d,
            target,
            target_cost,
            refine,
        );
        if self.tracing {
            let (q_new, c_new, outcome) = match &result {
                Extend::Added { node } => (
                    Some(self.trees[t].node(*node).state.clone()),
                    Some(self.trees[t].node(*node).cost),
                    ExtendOutcome::Added {
                        node: *node,
                        transition: self.last_transition,
                    },
                ),
                Extend::Reaches => (
                    Some(target.clone()),
                    target_cost,
                    ExtendOutcome::Reached {
                        transition: self.last_transition,
                    },
                ),
                Extend::Failed { why, q_new, c_new } => (
                    q_new.clone(),
                    *c_new,
                    match why {
                        Failure::Refinement(r) => ExtendOutcome::RefinementRejected(*r),
                        Failure::NoProgress => ExtendOutcome::NoProgress,
                        Failure::InvalidState => ExtendOutcome::InvalidConfiguration,
                        Failure::InvalidEdge => ExtendOutcome::InvalidEdge,
                        Failure::Transition(tr) => ExtendOutcome::TransitionRejected(*tr),
                    },
                ),
            };
            self.recording.extends.push(ExtendTrace {
                tree: t,
                near,
                q_near: near_state,
                c_near: near_cost,
                distance: d,
                q_new,
                c_new,
                outcome,
            });
        }
        result
    }

    #[allow(clippy::too_many_arguments)]
    fn extend_from(
        &mut self,
        t: TreeIndex,
        near: u32,
        near_state: &S::State,
        near_cost: f64,
        d: f64,
        target: &S::State,
        target_cost: Option<f64>,
        refine: bool,
    ) -> Extend<S::State> {
        // The two numbers it reads, copied: not the whole Params (its declared values).
        let (step, refinement_ratio) = (self.params.step, self.params.refinement_ratio);
        let solved = self.solution.is_some();
        let tests_transitions = self.algorithm.tests_transitions(solved);
        let (refinement_nodes, nodes) = (self.refinement_nodes[t], self.trees[t].len());
        let fail = |why| Extend::Failed {
            why,
            q_new: None,
            c_new: None,
        };
        if refine
            && self.algorithm.controls_refinement(solved)
            && !refinement_control(d, step, refinement_nodes, nodes, refinement_ratio)
        {
            self.counters[REFINEMENT_REJECTED] += 1;
            return fail(Failure::Refinement(RefinementTrace {
                distance: d,
                step,
                refinement_nodes,
                nodes,
                ratio: refinement_ratio,
            }));
        }
        if d <= 1e-12 {
            return if target_cost.is_some() {
                Extend::Reaches
            } else {
                fail(Failure::NoProgress)
            };
        }
        let reaches = d <= step;
        let (q_new, c_new) = match (reaches, target_cost) {
            (true, Some(c)) => (target.clone(), Some(c)),
            (true, None) => (target.clone(), self.space.cost(target)),
            (false, _) => {
                let q = self.space.interpolate(near_state, target, step / d);
                let c = self.space.cost(&q);
                (q, c)
            }
        };
        let Some(c_new) = c_new else {
            self.counters.invalid += 1;
            return Extend::Failed {
                why: Failure::InvalidState,
                q_new: Some(q_new),
                c_new: None,
            };
        };
        // A goal tree that keeps costs to go costs its edges toward the goal, new to near.
        let edge = if t == 1 && self.keeps_costs(1) {
            self.edge(&q_new, c_new, near_state)
        } else {
            self.edge(near_state, near_cost, &q_new)
        };
        let Some(edge_cost) = edge else {
            self.counters.invalid += 1;
            return Extend::Failed {
                why: Failure::InvalidEdge,
                q_new: Some(q_new),
                c_new: Some(c_new),
            };
        };
        if tests_transitions {
            let tested = self.transition(t, near_cost, c_new);
            if !tested.verdict.accepted() {
                return Extend::Failed {
                    why: Failure::Transition(tested),
                    q_new: Some(q_new),
                    c_new: Some(c_new),
                };
            }
        }
        if reaches && target_cost.is_some() {
            return Extend::Reaches;
        }
        let d_new = self.space.distance(near_state, &q_new);
        let node = self.push_node(t, q_new, (near, d_new), c_new);
        self.track(t, node, near, edge_cost);
        self.counters.added += 1;
        Extend::Added { node }
    }

    pub(super) fn nearest(&mut self, t: TreeIndex, q: &S::State) -> u32 {
        self.nearest_with_distance(t, q).0
    }

    /// The nearest node of tree `t` to `q` and its squared distance.
    pub(super) fn nearest_with_distance(&mut self, t: TreeIndex, q: &S::State) -> (u32, f64) {
        self.space.embed(q, &mut self.scratch);
        self.trees[t].nearest(&self.scratch)
    }

    /// An extension of tree `t` from `near` that added nothing: a node whose extension hit
    /// an obstacle becomes a boundary node (dynamic domain).
    pub(super) fn failed(&mut self, t: TreeIndex, near: u32, why: Failure) -> Expansion {
        if matches!(why, Failure::InvalidState | Failure::InvalidEdge) {
            self.mark_boundary(t, near);
        }
        why.expansion()
    }
}
