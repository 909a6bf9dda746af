//! The [`Planner`] trait: a planner over any [`Space`], run one iteration at a time, as every
//! tool runs it (the observer, the worker, planning jobs, `bench`, the viewer, `--render` and
//! `--record`). No layer above names a concrete planner type: they hold a
//! `Box<dyn Planner<S>>` (docs/decisions/0010-planner-trait.md says why a trait object).
//!
//! A planner must step and give its path once it has one; the rest has defaults for a
//! planner that lacks a part: no cost (a feasibility planner), no tree to draw (the viewer
//! draws none), no roadmap links, no temperature, no trace, no improvements after the first
//! path, no live parameter changes. RRT, T-RRT, RRT*, T-RRT* and AT-RRT are one implementation,
//! [`TreePlanner`](super::trrt::TreePlanner).

use super::counters::Counters;
use super::observer::{Control, Limits, Observer, Outcome};
use super::space::Space;
use super::trace::StepTrace;
use super::tree::{Link, Tree};
use super::trrt::{Expansion, FirstSolution, Improvement, Params, Rewired};
use web_time::Instant;

/// A planner over the space `S`, stepped one iteration (one expansion attempt, X) at a time.
pub trait Planner<S: Space>: Send {
    /// The space it plans in.
    fn space(&self) -> &S;

    /// The parameters it was made with (with the live changes since).
    fn params(&self) -> &Params;

    /// One iteration of its main loop: [`Expansion::Added`] or [`Expansion::Invalid`], the
    /// outcomes every planner shares, or [`Expansion::Refused`] for a reason it names (one of
    /// its own counters). The tools never step a planner that is finished
    /// ([`Planner::is_finished`]: `run`, the worker and the race check first), so a planner
    /// need not guard against it.
    fn step(&mut self) -> Expansion;

    /// The path from start to goal, once it has one (an anytime planner's best so far).
    fn path(&self) -> Option<Vec<S::State>>;

    /// What it counted so far: the shared counters, `expansions` at least (each
    /// [`Planner::step`] counts one), and its own, named by it ([`Counters::named`]), which
    /// every tool shows by name.
    fn counters(&self) -> &Counters;

    /// True once it has a path (by default: once it has a best cost, or else a path).
    fn is_solved(&self) -> bool {
        self.best_cost().is_some() || self.path().is_some()
    }

    /// True when stepping on can change nothing (a planner that stops at its first path:
    /// once solved).
    fn is_finished(&self) -> bool {
        self.is_solved()
    }

    /// The best path's cost (docs/design.md §Path cost), once it has a path; what the anytime
    /// table, `target_cost` and the progress lines read. By default none: a feasibility
    /// planner, which knows no cost, implements only [`Planner::path`] (the tools measure the
    /// path they are given: its MW, maxC and length).
    fn best_cost(&self) -> Option<f64> {
        None
    }

    /// Each fall of the best path's cost, the first path's included (none by default).
    fn progress(&self) -> &[Improvement] {
        &[]
    }

    /// The first path found, with when (none by default: the final path is the first).
    fn first_solution(&self) -> Option<&FirstSolution<S::State>> {
        None
    }

    /// Its trees, the start tree first, for drawing and counting (none by default).
    fn trees(&self) -> &[Tree<S::State>] {
        &[]
    }

    /// The edges of its graph beyond its trees' parent links, in the order it added them
    /// (a roadmap's: a PRM keeps its nodes unlinked in one tree and its edges here); only
    /// ever appended to, so that a drawing extends (none by default).
    fn links(&self) -> &[Link] {
        &[]
    }

    /// Nodes in all its trees (N).
    fn nodes(&self) -> usize {
        self.trees().iter().map(Tree::len).sum()
    }

    /// Expansion attempts so far (X).
    fn expansions(&self) -> u64 {
        self.counters().expansions
    }

    /// Each tree's temperature, where it has one (T-RRT's; none by default).
    fn temperatures(&self) -> Vec<f64> {
        Vec::new()
    }

    /// Lowest and highest node cost over all its trees.
    fn cost_bounds(&self) -> (f64, f64) {
        self.trees()
            .iter()
            .fold((f64::INFINITY, 0.0), |(lo, hi), t| {
                let (a, b) = t.cost_bounds();
                (lo.min(a), hi.max(b))
            })
    }

    /// Whether its steps now move nodes to new parents (RRT*'s rewiring), so that a drawing of
    /// its trees must be redrawn rather than extended (not by default).
    fn rewires(&self) -> bool {
        false
    }

    /// The nodes the last step moved to a new parent (none by default).
    fn last_rewired(&self) -> &[Rewired] {
        &[]
    }

    /// Takes changed parameters between steps; what it cannot change while running it keeps
    /// (by default, everything: the change applies to the next planner made).
    fn set_params(&mut self, _params: Params) {}

    /// Switches step tracing on or off, where it traces (not by default).
    fn set_tracing(&mut self, _on: bool) {}

    /// True while step tracing is on.
    fn is_tracing(&self) -> bool {
        false
    }

    /// The trace of the last step, while tracing is on.
    fn last_trace(&self) -> Option<&StepTrace<S::State>> {
        None
    }
}

impl<S: Space> dyn Planner<S> + '_ {
    /// True when the best path costs at most `target`.
    pub fn reached(&self, target: Option<f64>) -> bool {
        target.is_some_and(|t| self.best_cost().is_some_and(|b| b <= t))
    }

    /// Steps until finished (an anytime planner: until its best path reaches the target
    /// cost), a limit is hit or the observer stops the run. An anytime planner stopped by a
    /// limit keeps its best path.
    pub fn run(&mut self, limits: &Limits, observer: &mut impl Observer<S>) -> Outcome {
        let started = Instant::now();
        loop {
            if self.is_finished() || self.reached(limits.target_cost) {
                return Outcome::Solved;
            }
            if limits
                .max_expansions
                .is_some_and(|m| self.expansions() >= m)
            {
                return Outcome::ExpansionLimit;
            }
            if limits.max_nodes.is_some_and(|m| self.nodes() >= m) {
                return Outcome::NodeLimit;
            }
            // Reading the clock costs ~20 ns; every 16th iteration keeps it out of the profile.
            if self.expansions().is_multiple_of(16)
                && limits.max_time.is_some_and(|t| started.elapsed() >= t)
            {
                return Outcome::TimeLimit;
            }
            let e = self.step();
            if observer.observe(self, &e) == Control::Stop {
                return if self.is_finished() {
                    Outcome::Solved
                } else {
                    Outcome::Stopped
                };
            }
        }
    }
}
