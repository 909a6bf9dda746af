//! A planner from outside the library: RRT-Connect (Kuffner and LaValle, "RRT-Connect: An
//! efficient approach to single-query path planning", ICRA 2000), written only against the
//! public API of `flycrane-core`, handed to the `flycrane` program, which then runs it
//! through every tool:
//!
//! ```text
//! cargo run --release --example rrt_connect -- bench scenes/slot.toml --planners rrtconnect,trrt --runs 5
//! cargo run --release --example rrt_connect -- view scenes/ridges.toml --compare --planner rrtconnect --versus trrt
//! cargo run --release --example rrt_connect -- plan scenes/ridges.toml --planner rrtconnect --out p.json
//! ```
//!
//! docs/architecture.md §5 walks through it. Two trees, one from the start and one from the
//! goal; each iteration extends one tree by at most δ toward a random sample (the other tree's
//! root with the goal bias' probability), then extends the other tree toward the new node,
//! step after step, until it reaches it (the path is found) or a step fails; the trees swap
//! roles every iteration. It knows no cost beyond validity: it reads δ, the edge resolution,
//! the goal bias and the limits, and nothing of the temperature.

use flycrane_core::planner::parameters::{Parameter, Readers};
use flycrane_core::planner::path_cost::path_cost;
use flycrane_core::planner::registration::{PlannerDef, PlannerInfo};
use flycrane_core::planner::{
    Counter, Counters, Expansion, Improvement, Params, Planner, Progress, Space, StartError, Tree,
};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::process::ExitCode;

/// RRT-Connect's own counter, shown by name beside the shared ones: the nodes its CONNECT
/// steps added.
const COUNTERS: &[&str] = &["connect_steps"];
const CONNECT_STEPS: Counter = Counter::at(0);

/// RRT-Connect running in space `S`.
struct RrtConnect<S: Space> {
    space: S,
    params: Params,
    /// The start tree, then the goal tree.
    trees: Vec<Tree<S::State>>,
    rng: ChaCha8Rng,
    counters: Counters,
    scratch: Vec<f64>,
    path: Option<Vec<S::State>>,
    progress: Progress,
}

/// What one extension did.
enum Step {
    /// The new node, and whether it is the target itself.
    Added(u32, bool),
    /// The new configuration or its edge is invalid, or there is nowhere to go.
    Trapped,
}

impl<S: Space> RrtConnect<S> {
    fn new(
        space: S,
        start: S::State,
        goal: S::State,
        params: Params,
        seed: u64,
    ) -> Result<Self, StartError> {
        let start_cost = space.cost(&start).ok_or(StartError::InvalidStart)?;
        let goal_cost = space.cost(&goal).ok_or(StartError::InvalidGoal)?;
        let mut scratch = vec![0.0; space.embedding_dim()];
        let mut tree = |root: S::State, cost: f64| {
            space.embed(&root, &mut scratch);
            Tree::with_strategy(root, cost, &scratch, params.nearest)
        };
        let trees = vec![tree(start, start_cost), tree(goal, goal_cost)];
        Ok(Self {
            space,
            params,
            trees,
            rng: ChaCha8Rng::seed_from_u64(seed),
            counters: Counters::named(COUNTERS),
            scratch,
            path: None,
            progress: Progress::new(),
        })
    }

    /// EXTEND (the paper's Fig. 2): tree `t` one step of at most δ toward `target`.
    fn extend(&mut self, t: usize, target: &S::State) -> Step {
        self.space.embed(target, &mut self.scratch);
        let (near, _) = self.trees[t].nearest(&self.scratch);
        let q_near = self.trees[t].node(near).state.clone();
        let d = self.space.distance(&q_near, target);
        if d <= 0.0 {
            return Step::Trapped;
        }
        let reached = d <= self.params.step;
        let q_new = if reached {
            target.clone()
        } else {
            self.space
                .interpolate(&q_near, target, self.params.step / d)
        };
        let valid = self.space.cost(&q_new).filter(|_| {
            self.space
                .edge_valid(&q_near, &q_new, self.params.edge_resolution)
        });
        let Some(cost) = valid else {
            self.counters.invalid += 1;
            return Step::Trapped;
        };
        self.space.embed(&q_new, &mut self.scratch);
        let node = self.trees[t].push(q_new, near, cost, &self.scratch);
        self.counters.added += 1;
        Step::Added(node, reached)
    }

    /// CONNECT: tree `t` extended toward `target` until it reaches it (its node) or is trapped.
    fn connect(&mut self, t: usize, target: &S::State) -> Option<u32> {
        loop {
            let step = self.extend(t, target);
            self.counters[CONNECT_STEPS] += u64::from(matches!(step, Step::Added(..)));
            match step {
                Step::Added(node, true) => return Some(node),
                Step::Added(_, false) => {}
                Step::Trapped => return None,
            }
        }
    }

    /// The path through node `a` of the start tree and node `b` of the goal tree, which hold
    /// the same configuration.
    fn join(&mut self, a: u32, b: u32) {
        let mut path: Vec<S::State> = self.trees[0].path_to(a).into_iter().cloned().collect();
        let back = self.trees[1].path_to(b);
        path.extend(back.into_iter().rev().skip(1).cloned());
        let resolution = self.params.edge_resolution;
        let cost = path_cost(&self.space, &path, resolution, self.params.length_weight);
        let nodes = self.trees.iter().map(Tree::len).sum();
        let cost = cost.unwrap_or(f64::INFINITY);
        self.progress.record(self.counters.expansions, nodes, cost);
        self.path = Some(path);
    }
}

impl<S: Space> Planner<S> for RrtConnect<S> {
    fn space(&self) -> &S {
        &self.space
    }

    fn params(&self) -> &Params {
        &self.params
    }

    fn step(&mut self) -> Expansion {
        // (The tools never step a finished planner.)
        self.counters.expansions += 1;
        // The trees take turns: the start tree on odd iterations.
        let (a, b) = if self.counters.expansions % 2 == 1 {
            (0, 1)
        } else {
            (1, 0)
        };
        let target = if self.rng.random::<f64>() < self.params.goal_bias {
            self.trees[b].node(0).state.clone()
        } else {
            self.space.sample(&mut self.rng)
        };
        let Step::Added(new, _) = self.extend(a, &target) else {
            return Expansion::Invalid;
        };
        let q_new = self.trees[a].node(new).state.clone();
        let joined = self.connect(b, &q_new);
        if let Some(other) = joined {
            let (start_node, goal_node) = if a == 0 { (new, other) } else { (other, new) };
            self.join(start_node, goal_node);
        }
        Expansion::Added {
            tree: a,
            node: new,
            parent: self.trees[a].node(new).parent.unwrap_or(0),
            solved: joined.is_some(),
        }
    }

    fn path(&self) -> Option<Vec<S::State>> {
        self.path.clone()
    }

    fn counters(&self) -> &Counters {
        &self.counters
    }

    fn best_cost(&self) -> Option<f64> {
        self.path
            .as_ref()
            .and(self.progress.falls().last().map(|i| i.cost))
    }

    fn progress(&self) -> &[Improvement] {
        self.progress.falls()
    }

    fn trees(&self) -> &[Tree<S::State>] {
        &self.trees
    }

    fn set_params(&mut self, params: Params) {
        // δ, the edge resolution and the goal bias apply from the next step; the trees'
        // nearest-neighbour strategy stays as made.
        self.params = Params {
            nearest: self.params.nearest,
            ..params
        };
    }
}

/// RRT-Connect as the tools know it: its name, label, doc, the rows it reads, how it is made.
struct RrtConnectDef;

impl PlannerDef for RrtConnectDef {
    fn info(&self) -> PlannerInfo {
        PlannerInfo {
            name: "rrtconnect",
            label: "RRT-Connect",
            doc: "RRT-Connect (Kuffner and LaValle, 2000): two trees, each extended toward a \
                  sample, then connected to the other greedily",
            anytime: false,
        }
    }

    fn reads(&self, row: &Parameter) -> bool {
        row.read_by == Readers::All
    }

    fn make<S: Space + 'static>(
        &self,
        space: S,
        start: S::State,
        goal: S::State,
        params: Params,
        seed: u64,
    ) -> Result<Box<dyn Planner<S>>, StartError> {
        Ok(Box::new(RrtConnect::new(space, start, goal, params, seed)?))
    }
}

static RRT_CONNECT: RrtConnectDef = RrtConnectDef;

fn main() -> ExitCode {
    if let Err(e) = flycrane::planners::register(&RRT_CONNECT) {
        eprintln!("error: {e}");
        return ExitCode::from(2);
    }
    flycrane::cli::main()
}
