//! A step-by-step record of one planner iteration, for teaching: which line of the paper's
//! Algorithms 1–3 (Section IV-B) decided what, with the values it decided on.
//!
//! [`crate::planner::Planner::set_tracing`] switches recording on; then
//! [`crate::planner::Planner::last_trace`] holds a [`StepTrace`] of the last
//! [`crate::planner::Planner::step`]: the target q_rand (Alg. 1 l. 3), the nearest node q_near
//! (l. 4), refinement control (Alg. 3), the extension and its validity (l. 6–7), the transition
//! test (Alg. 2, with `exp(−Δc/T)`, the threshold it was compared with — the paper's 0.5 or the
//! random draw u — and `costRange`), the node added (l. 9), the temperatures before and after,
//! and the attempt on the goal (one tree) or the greedy connection of the other tree (two
//! trees). Its [`std::fmt::Display`] is a caption of one or two lines naming the lines of the
//! algorithms as printed in the paper. With tracing off nothing is recorded and nothing is
//! cloned.
//!
//! Line numbers, as printed: Algorithm 1 — l. 3 sample, l. 4 nearest, l. 5 refinementControl,
//! l. 6 extend, l. 7 `q_new ≠ null`, l. 8 transitionTest, l. 9 addNewNodeAndEdge. Algorithm 2 —
//! l. 1 `c_j > c_max` → false, l. 2 `c_j ≤ c_i` → true, l. 3 `exp(−Δc/T) > 0.5`, l. 4 cooling,
//! l. 5 true, l. 7 heating, l. 8 false. Algorithm 3 — l. 1–2 the test, l. 3 false, l. 4 true.
//! The values are the ones `super::transition_test` used: its deterministic threshold 0.5 or
//! its draw u, its cooling `T/2^(Δc/(0.1·costRange))` (none when costRange is 0), its heating
//! `T·2^T_rate`, and its tolerance for level moves (`LEVEL_TOLERANCE`), which a caption names
//! when a move judged downhill is a rounding above its start. Captions are written with the
//! glyphs egui's built-in fonts have (`->`, not an arrow that would draw as a box).

use super::transition_test::{LEVEL_TOLERANCE, Transition, TransitionMode};
use super::trrt::{Algorithm, TreeIndex};
use std::fmt;

/// What the iteration extended toward.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Target {
    /// A random configuration from the space.
    Sample,
    /// The goal, drawn with probability `goal_bias` (one tree).
    Goal,
    /// The other tree's root, aimed at on the first iteration and with probability
    /// `goal_bias` after (two trees).
    OtherRoot,
    /// The midpoint of a bridge between two obstructed configurations
    /// ([`super::narrow_passage`]).
    Bridge,
    /// The space's guide to its narrow passages ([`super::narrow_passage`]).
    Guided,
}

/// Algorithm 2 on one move, with every value it used.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TransitionTrace {
    /// The verdict.
    pub verdict: Transition,
    /// `c_i`: the cost of the node moved from.
    pub c_i: f64,
    /// `c_j`: the cost of the configuration moved to.
    pub c_j: f64,
    /// `c_max`.
    pub c_max: f64,
    /// `costRange(T)` of the tree before the move.
    pub cost_range: f64,
    /// How the uphill move was judged.
    pub mode: TransitionMode,
    /// What `exp(−Δc/T)` was compared with (0.5, or the draw u); `None` unless uphill.
    pub threshold: Option<f64>,
    /// `T` before the test.
    pub temperature_before: f64,
    /// `T` after the test.
    pub temperature_after: f64,
}

impl TransitionTrace {
    /// `Δc = c_j − c_i`.
    pub fn delta(&self) -> f64 {
        self.c_j - self.c_i
    }
}

/// Algorithm 3's inputs when it refused an expansion.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RefinementTrace {
    /// `distance(q_near, q_rand)`.
    pub distance: f64,
    /// δ.
    pub step: f64,
    /// Refinement nodes in the tree.
    pub refinement_nodes: usize,
    /// Nodes in the tree.
    pub nodes: usize,
    /// ρ.
    pub ratio: f64,
}

/// How one extension ended.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ExtendOutcome {
    /// q_new joined the tree (Alg. 1 l. 9); `transition` is T-RRT's passed test.
    Added {
        /// The new node's index.
        node: u32,
        /// The passed transition test (T-RRT), `None` for RRT.
        transition: Option<TransitionTrace>,
    },
    /// Connection only: the other tree's node is within δ and its edge (and transition test)
    /// pass, so the trees are joined without a new node.
    Reached {
        /// The passed transition test (T-RRT), `None` for RRT.
        transition: Option<TransitionTrace>,
    },
    /// Refinement control refused the expansion (Alg. 3 l. 3).
    RefinementRejected(RefinementTrace),
    /// The target coincides with q_near: extend made no progress.
    NoProgress,
    /// q_new is invalid (Alg. 1 l. 7, q_new = null).
    InvalidConfiguration,
    /// q_new is valid but the edge from q_near to it is not (Alg. 1 l. 7, q_new = null).
    InvalidEdge,
    /// The transition test refused q_new: above c_max or uphill and rejected (Alg. 1 l. 8).
    TransitionRejected(TransitionTrace),
}

/// One extension of a tree from q_near toward a target (Algorithm 1, lines 4–9).
#[derive(Clone, Debug, PartialEq)]
pub struct ExtendTrace<St> {
    /// The tree extended.
    pub tree: TreeIndex,
    /// q_near's index.
    pub near: u32,
    /// q_near.
    pub q_near: St,
    /// c(q_near).
    pub c_near: f64,
    /// `distance(q_near, target)`.
    pub distance: f64,
    /// q_new, once extend made one (`None` when refused before, or no progress).
    pub q_new: Option<St>,
    /// c(q_new), `None` where invalid or not made.
    pub c_new: Option<f64>,
    /// How it ended.
    pub outcome: ExtendOutcome,
}

/// A neighbour an optimal planner moved under the new node (RRT*'s rewire).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RewireTrace {
    /// The neighbour.
    pub node: u32,
    /// Its parent before.
    pub old_parent: u32,
    /// Its cost-to-come before and after.
    pub g: (f64, f64),
}

/// What an optimal planner did around its new node: choose-parent and rewire.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct OptimalTrace {
    /// The neighbours considered (k, and the goal where near).
    pub neighbours: usize,
    /// The parent chosen, when it is not q_near.
    pub chosen: Option<u32>,
    /// The new node's cost-to-come through q_near, and through its parent.
    pub g: (f64, f64),
    /// The neighbours moved under it.
    pub rewired: Vec<RewireTrace>,
}

/// One tree's attempt on the goal after a new node within δ of it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GoalTrace {
    /// `distance(q_new, q_goal)`.
    pub distance: f64,
    /// The new node is the goal itself.
    pub at_goal: bool,
    /// The edge to the goal is valid (`true` when `at_goal`).
    pub edge_valid: bool,
    /// The transition test on the move to the goal (T-RRT, when the edge was valid).
    pub transition: Option<TransitionTrace>,
    /// The goal joined the tree.
    pub reached: bool,
}

/// Two trees: the other tree's greedy extension toward the new node.
#[derive(Clone, Debug, PartialEq)]
pub struct ConnectTrace<St> {
    /// The tree extended.
    pub tree: TreeIndex,
    /// The new node of the first tree it aims at.
    pub target: u32,
    /// Each extension in order; the last one reached the target or failed.
    pub steps: Vec<ExtendTrace<St>>,
    /// The trees were joined.
    pub joined: bool,
}

/// What one [`crate::planner::Planner::step`] did, line by line.
#[derive(Clone, Debug, PartialEq)]
pub struct StepTrace<St> {
    /// The iteration (X) this was.
    pub iteration: u64,
    /// RRT or T-RRT.
    pub algorithm: Algorithm,
    /// What q_rand is.
    pub target: Target,
    /// q_rand (Alg. 1 l. 3).
    pub q_rand: St,
    /// The extension of the tree toward q_rand.
    pub extension: ExtendTrace<St>,
    /// One tree: the attempt on the goal, when q_new came within δ of it.
    pub goal: Option<GoalTrace>,
    /// Two trees: the connection attempt, when the extension added a node.
    pub connection: Option<ConnectTrace<St>>,
    /// Each tree's temperature before the iteration.
    pub temperatures_before: Vec<f64>,
    /// Each tree's temperature after it.
    pub temperatures_after: Vec<f64>,
    /// The iteration completed the path.
    pub solved: bool,
    /// The optimal planners: choose-parent and rewire.
    pub optimal: Option<OptimalTrace>,
}

impl<St> StepTrace<St> {
    /// The temperature of the extended tree before and after the iteration.
    pub fn temperature_change(&self) -> (f64, f64) {
        let t = self.extension.tree;
        (
            self.temperatures_before.get(t).copied().unwrap_or(f64::NAN),
            self.temperatures_after.get(t).copied().unwrap_or(f64::NAN),
        )
    }

    /// The caption as a string (the same as `to_string()`).
    pub fn caption(&self) -> String {
        self.to_string()
    }
}

fn tree_name(t: TreeIndex) -> &'static str {
    if t == 0 { "start tree" } else { "goal tree" }
}

/// `1.0e-6`-style numbers: short and readable across the cost scales of the scenes.
struct Num(f64);

impl fmt::Display for Num {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let x = self.0;
        if x == f64::INFINITY {
            write!(f, "∞")
        } else if x == 0.0 || (x.abs() >= 1e-2 && x.abs() < 1e4) {
            write!(f, "{}", (x * 1000.0).round() / 1000.0)
        } else {
            write!(f, "{x:.2e}")
        }
    }
}

/// Alg. 2 in words: the test, its verdict and the temperature's change.
fn transition_caption(f: &mut fmt::Formatter<'_>, tr: &TransitionTrace) -> fmt::Result {
    let (t0, t1) = (Num(tr.temperature_before), Num(tr.temperature_after));
    match tr.verdict {
        Transition::AboveMaxCost => write!(
            f,
            "Alg. 2 transitionTest: c_j = {} > c_max = {} -> rejected (l. 1); T {t0} unchanged",
            Num(tr.c_j),
            Num(tr.c_max)
        ),
        Transition::Downhill if tr.c_j > tr.c_i => write!(
            f,
            "Alg. 2 transitionTest: c_j = {} level with c_i = {} to {LEVEL_TOLERANCE:.0e} relative -> accepted as downhill (l. 2); T {t0} unchanged",
            Num(tr.c_j),
            Num(tr.c_i)
        ),
        Transition::Downhill => write!(
            f,
            "Alg. 2 transitionTest: c_j = {} ≤ c_i = {} -> accepted downhill (l. 2); T {t0} unchanged",
            Num(tr.c_j),
            Num(tr.c_i)
        ),
        Transition::UphillAccepted { probability } | Transition::UphillRejected { probability } => {
            let accepted = tr.verdict.accepted();
            let threshold = match (tr.mode, tr.threshold) {
                (TransitionMode::Deterministic, _) => "0.5".to_string(),
                (TransitionMode::Random, Some(u)) => format!("u = {}", Num(u)),
                (TransitionMode::Random, None) => "u".to_string(),
            };
            write!(
                f,
                "Alg. 2 transitionTest: uphill Δc = {}, p = exp(−Δc/T) = {} {} {threshold} (l. 3) -> ",
                Num(tr.delta()),
                Num(probability),
                if accepted { ">" } else { "≤" },
            )?;
            if accepted && tr.cost_range > 0.0 {
                write!(
                    f,
                    "accepted; T {t0} -> {t1} = T/2^(Δc/(0.1·costRange)), costRange = {} (l. 4)",
                    Num(tr.cost_range)
                )
            } else if accepted {
                write!(f, "accepted; T {t0} unchanged, costRange = 0 (l. 4)")
            } else {
                write!(f, "rejected (l. 8); T {t0} -> {t1} = T·2^T_rate (l. 7)")
            }
        }
    }
}

/// One extension's ending in words.
fn outcome_caption<St>(f: &mut fmt::Formatter<'_>, e: &ExtendTrace<St>) -> fmt::Result {
    match &e.outcome {
        ExtendOutcome::Added { node, transition } => {
            if let Some(tr) = transition {
                transition_caption(f, tr)?;
                write!(f, "; ")?;
            }
            write!(f, "node {node} added (Alg. 1 l. 9)")
        }
        ExtendOutcome::Reached { transition } => {
            if let Some(tr) = transition {
                transition_caption(f, tr)?;
                write!(f, "; ")?;
            }
            write!(f, "target reached")
        }
        ExtendOutcome::RefinementRejected(r) => write!(
            f,
            "Alg. 3 refinementControl: d(q_near, q_rand) = {} < δ = {} and {} refinement nodes > ρ·N = {}·{} -> rejected (l. 3)",
            Num(r.distance),
            Num(r.step),
            r.refinement_nodes,
            Num(r.ratio),
            r.nodes
        ),
        ExtendOutcome::NoProgress => write!(
            f,
            "Alg. 1 l. 6 extend: the target is q_near itself -> no progress, nothing added"
        ),
        ExtendOutcome::InvalidConfiguration => write!(
            f,
            "Alg. 1 l. 7: q_new invalid (infeasible, out of bounds or in collision) -> q_new = null"
        ),
        ExtendOutcome::InvalidEdge => write!(
            f,
            "Alg. 1 l. 7: q_new valid but the edge q_near -> q_new is not -> q_new = null"
        ),
        ExtendOutcome::TransitionRejected(tr) => transition_caption(f, tr),
    }
}

impl<St> fmt::Display for StepTrace<St> {
    /// Line 1: the iteration, the target and the nearest node; line 2: what decided, with the
    /// temperature's change, then the goal attempt or the connection.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let e = &self.extension;
        let target = match self.target {
            Target::Sample => "a random sample",
            Target::Goal => "the goal (goal bias)",
            Target::OtherRoot => "the other tree's root",
            Target::Bridge => "a bridge-test sample (between two obstacles)",
            Target::Guided => "a sample from the workspace guide",
        };
        writeln!(
            f,
            "X = {} ({}, {}): q_rand = {target} (Alg. 1 l. 3); q_near = node {}, c = {}, d = {} (l. 4)",
            self.iteration,
            self.algorithm.name(),
            tree_name(e.tree),
            e.near,
            Num(e.c_near),
            Num(e.distance)
        )?;
        outcome_caption(f, e)?;
        if let Some(g) = &self.goal {
            write!(f, "; goal at d = {}: ", Num(g.distance))?;
            if g.at_goal {
                write!(f, "q_new is the goal")?;
            } else if !g.edge_valid {
                write!(f, "edge invalid")?;
            } else if let Some(tr) = &g.transition {
                write!(
                    f,
                    "transitionTest {}",
                    if tr.verdict.accepted() {
                        "passed"
                    } else {
                        "failed"
                    }
                )?;
            } else {
                write!(f, "edge valid")?;
            }
        }
        if let Some(c) = &self.connection {
            write!(
                f,
                "; connect: {} extended {} step{}",
                tree_name(c.tree),
                c.steps.len(),
                if c.steps.len() == 1 { "" } else { "s" }
            )?;
            match c.steps.last().map(|s| &s.outcome) {
                _ if c.joined => write!(f, ", joined")?,
                Some(ExtendOutcome::InvalidEdge) => write!(f, ", stopped: edge invalid")?,
                Some(ExtendOutcome::InvalidConfiguration) => write!(f, ", stopped: q_new invalid")?,
                Some(ExtendOutcome::TransitionRejected(_)) => {
                    write!(f, ", stopped: transitionTest rejected")?
                }
                _ => write!(f, ", stopped")?,
            }
            if let (Some(t0), Some(t1)) = (
                self.temperatures_before.get(c.tree),
                self.temperatures_after.get(c.tree),
            ) && t0 != t1
            {
                write!(f, " (its T {} -> {})", Num(*t0), Num(*t1))?;
            }
        }
        if self.solved {
            write!(f, "; path complete")?;
        }
        if let Some(o) = &self.optimal {
            optimal_caption(f, o)?;
        }
        Ok(())
    }
}

/// The third line: choose-parent, then the rewired neighbours (the first three).
fn optimal_caption(f: &mut fmt::Formatter<'_>, o: &OptimalTrace) -> fmt::Result {
    write!(f, "\nchoose-parent: of {} neighbours, ", o.neighbours)?;
    match o.chosen {
        Some(p) => write!(
            f,
            "node {p} is cheaper than q_near (g {} instead of {})",
            Num(o.g.1),
            Num(o.g.0)
        )?,
        None => write!(f, "q_near stays the parent (g {})", Num(o.g.0))?,
    }
    match o.rewired.len() {
        0 => write!(f, "; rewire: no neighbour is cheaper through q_new"),
        n => {
            write!(f, "; rewire: {n} moved under q_new (")?;
            for (k, r) in o.rewired.iter().take(3).enumerate() {
                let sep = if k > 0 { ", " } else { "" };
                write!(
                    f,
                    "{sep}node {}: g {} -> {}",
                    r.node,
                    Num(r.g.0),
                    Num(r.g.1)
                )?;
            }
            write!(f, "{})", if n > 3 { ", ..." } else { "" })
        }
    }
}
