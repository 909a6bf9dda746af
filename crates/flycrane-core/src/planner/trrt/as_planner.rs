//! RRT, T-RRT, RRT*, T-RRT* and AT-RRT as a [`Planner`]: [`TreePlanner`]'s own methods behind
//! the trait every tool runs, and its `run` to limits through the trait's.

use super::{Counters, Expansion, FirstSolution, Improvement, Params, Rewired, TreePlanner};
use crate::planner::observer::{Limits, Observer, Outcome};
use crate::planner::space::Space;
use crate::planner::stepwise::Planner;
use crate::planner::trace::StepTrace;
use crate::planner::tree::Tree;

impl<S: Space> Planner<S> for TreePlanner<S> {
    fn space(&self) -> &S {
        TreePlanner::space(self)
    }

    fn params(&self) -> &Params {
        TreePlanner::params(self)
    }

    fn step(&mut self) -> Expansion {
        TreePlanner::step(self)
    }

    fn path(&self) -> Option<Vec<S::State>> {
        TreePlanner::path(self)
    }

    fn counters(&self) -> &Counters {
        TreePlanner::counters(self)
    }

    fn is_solved(&self) -> bool {
        TreePlanner::is_solved(self)
    }

    fn is_finished(&self) -> bool {
        TreePlanner::is_finished(self)
    }

    fn best_cost(&self) -> Option<f64> {
        TreePlanner::best_cost(self)
    }

    fn progress(&self) -> &[Improvement] {
        TreePlanner::progress(self)
    }

    fn first_solution(&self) -> Option<&FirstSolution<S::State>> {
        TreePlanner::first_solution(self)
    }

    fn trees(&self) -> &[Tree<S::State>] {
        TreePlanner::trees(self)
    }

    fn nodes(&self) -> usize {
        TreePlanner::nodes(self)
    }

    fn temperatures(&self) -> Vec<f64> {
        TreePlanner::temperatures(self)
    }

    fn cost_bounds(&self) -> (f64, f64) {
        TreePlanner::cost_bounds(self)
    }

    fn rewires(&self) -> bool {
        self.algorithm.rewires(self.is_solved())
    }

    fn last_rewired(&self) -> &[Rewired] {
        TreePlanner::last_rewired(self)
    }

    fn set_params(&mut self, params: Params) {
        TreePlanner::set_params(self, params);
    }

    fn set_tracing(&mut self, on: bool) {
        TreePlanner::set_tracing(self, on);
    }

    fn is_tracing(&self) -> bool {
        TreePlanner::is_tracing(self)
    }

    fn last_trace(&self) -> Option<&StepTrace<S::State>> {
        TreePlanner::last_trace(self)
    }
}

impl<S: Space> TreePlanner<S> {
    /// True when the best path costs at most `target`.
    pub fn reached(&self, target: Option<f64>) -> bool {
        (self as &dyn Planner<S>).reached(target)
    }

    /// Steps until solved (an anytime planner: until its best path reaches the target
    /// cost), a limit is hit or the observer stops the run, as every planner runs
    /// ([`Planner`]'s `run`).
    pub fn run(&mut self, limits: &Limits, observer: &mut impl Observer<S>) -> Outcome {
        (self as &mut dyn Planner<S>).run(limits, observer)
    }
}
