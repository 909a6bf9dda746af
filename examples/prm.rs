//! A second planner from outside the library, of another shape: a roadmap, not a tree. PRM\*
//! (Karaman and Frazzoli, "Sampling-based algorithms for optimal motion planning", IJRR 2011;
//! the probabilistic roadmap of Kavraki, Švestka, Latombe and Overmars, 1996), written only
//! against the public API of `flycrane-core`, with two parameters of its own declared to the
//! tools, and handed to the `flycrane` program, which then runs it through every tool:
//!
//! ```text
//! cargo run --release --example prm -- plan scenes/ridges.toml --planner prm --prm-radius 4
//! cargo run --release --example prm -- bench scenes/ridges.toml --planners prm --sweep prm_k_factor=0.5,1,2 --runs 5
//! cargo run --release --example prm -- view scenes/ridges.toml --planner prm --render prm.png
//! cargo run --release --example prm -- plan --list-parameters --planner prm
//! ```
//!
//! Each iteration draws a configuration uniformly; a valid one joins the roadmap and is
//! connected to each of its `k(n) = ceil(k_factor · e(1 + 1/d) · ln n)` nearest nodes
//! (PRM\*'s k, `prm_k_factor` = 1) no farther than `prm_radius`, each edge checked at the edge
//! resolution as it is added. Once the start and the goal are in one component (a union-find),
//! the shortest path between them along the roadmap (Dijkstra, by the space's distance) is the
//! path. It reads the edge resolution and the limits, and neither δ nor the goal bias: the
//! tools say so when they are given. The roadmap's nodes are one tree without parents
//! (`Tree::push_unlinked`) and its edges are `Link`s, which every view draws as it draws a
//! tree's edges. It knows no path cost, so it gives none: a feasibility planner implements only
//! what it has (its path; the tools measure it).

use flycrane_core::planner::parameters::{Parameter, Readers, declared};
use flycrane_core::planner::registration::{PlannerDef, PlannerInfo};
use flycrane_core::planner::{
    Counter, Counters, Expansion, Link, Params, Planner, Space, StartError, Tree,
};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use std::cmp::Reverse;
use std::collections::BinaryHeap;
use std::process::ExitCode;

/// The parameters PRM\* declares of its own: every tool takes them by these names.
static PRM_PARAMETERS: [Parameter; 2] = [
    Parameter {
        infinite: true,
        ..declared(
            "prm_radius",
            "r_prm",
            1.5,
            (0.0, false),
            f64::INFINITY,
            "m",
            Some((0.2, 6.0)),
            "the longest roadmap edge tried: a new node connects only to neighbours this close \
             (inf: to all its k nearest)",
        )
    },
    declared(
        "prm_k_factor",
        "k_prm",
        1.0,
        (0.0, false),
        f64::MAX,
        "",
        Some((0.1, 4.0)),
        "neighbours each new node tries: ceil(factor * e(1 + 1/d) * ln n) nearest (1: PRM*'s)",
    ),
];

/// PRM\*'s own counters, shown by name beside the shared ones (`invalid` counts the samples
/// that were not valid): the roadmap's edges and the candidate edges found invalid.
const COUNTERS: &[&str] = &["edges", "edges_refused"];
const EDGES: Counter = Counter::at(0);
const EDGES_REFUSED: Counter = Counter::at(1);

/// PRM\* in space `S`.
struct Prm<S: Space> {
    space: S,
    params: Params,
    /// The roadmap's nodes, unlinked: the start (0), the goal (1), then the samples.
    roadmap: Vec<Tree<S::State>>,
    /// Each node's neighbours along a valid edge, with the edge's length.
    adjacency: Vec<Vec<(u32, f64)>>,
    /// The roadmap's edges, in the order they were added (drawn).
    links: Vec<Link>,
    /// Union-find over the nodes: each node's representative.
    component: Vec<u32>,
    rng: ChaCha8Rng,
    counters: Counters,
    scratch: Vec<f64>,
    found: Vec<(f64, u32)>,
    path: Option<Vec<S::State>>,
}

impl<S: Space> Prm<S> {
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
        space.embed(&start, &mut scratch);
        let mut roadmap = Tree::with_strategy(start, start_cost, &scratch, params.nearest);
        space.embed(&goal, &mut scratch);
        roadmap.push_unlinked(goal, goal_cost, &scratch);
        let mut prm = Self {
            space,
            params,
            roadmap: vec![roadmap],
            adjacency: vec![Vec::new(), Vec::new()],
            links: Vec::new(),
            component: vec![0, 1],
            rng: ChaCha8Rng::seed_from_u64(seed),
            counters: Counters::named(COUNTERS),
            scratch,
            found: Vec::new(),
            path: None,
        };
        prm.connect(1);
        prm.solve_if_joined();
        Ok(prm)
    }

    /// The representative of node `i`'s component (with path halving).
    fn find(&mut self, mut i: u32) -> u32 {
        while self.component[i as usize] != i {
            let up = self.component[self.component[i as usize] as usize];
            self.component[i as usize] = up;
            i = up;
        }
        i
    }

    /// PRM\*'s k for a roadmap of `n` nodes, scaled by `prm_k_factor`.
    fn neighbours(&self, n: usize) -> usize {
        let d = self.space.dimension() as f64;
        let factor = self.params.declared(&PRM_PARAMETERS[1]);
        let k = factor * std::f64::consts::E * (1.0 + 1.0 / d) * (n.max(2) as f64).ln();
        (k.ceil() as usize).clamp(1, n)
    }

    /// Connects node `node` to its nearest earlier nodes within the radius, each edge checked.
    fn connect(&mut self, node: u32) {
        let tree = &self.roadmap[0];
        let q = tree.node(node).state.clone();
        self.scratch.copy_from_slice(tree.embedding(node));
        let k = self.neighbours(tree.len() - 1);
        // One more than k: the node itself is among its nearest.
        tree.k_nearest(&self.scratch, k + 1, &mut self.found);
        let radius = self.params.declared(&PRM_PARAMETERS[0]);
        let resolution = self.params.edge_resolution;
        let candidates: Vec<u32> = self
            .found
            .iter()
            .filter(|&&(d2, other)| other != node && d2.sqrt() <= radius)
            .map(|&(_, other)| other)
            .collect();
        for other in candidates {
            let q_other = &self.roadmap[0].node(other).state;
            if !self.space.edge_valid(q_other, &q, resolution) {
                self.counters[EDGES_REFUSED] += 1;
                continue;
            }
            self.counters[EDGES] += 1;
            let length = self.space.distance(q_other, &q);
            self.adjacency[node as usize].push((other, length));
            self.adjacency[other as usize].push((node, length));
            self.links.push(Link {
                tree: 0,
                a: other,
                b: node,
            });
            let (a, b) = (self.find(other), self.find(node));
            self.component[a as usize] = b;
        }
    }

    /// Once the start and the goal share a component: the shortest path between them.
    fn solve_if_joined(&mut self) -> bool {
        if self.find(0) != self.find(1) {
            return false;
        }
        let Some(nodes) = self.shortest(0, 1) else {
            return false;
        };
        let path = nodes.iter().map(|&i| self.roadmap[0].node(i).state.clone());
        self.path = Some(path.collect());
        true
    }

    /// Dijkstra from `from` to `to` along the roadmap: the nodes of the shortest path.
    fn shortest(&self, from: u32, to: u32) -> Option<Vec<u32>> {
        let n = self.adjacency.len();
        let mut best = vec![f64::INFINITY; n];
        let mut previous = vec![u32::MAX; n];
        let mut open = BinaryHeap::new();
        best[from as usize] = 0.0;
        open.push(Reverse((Length(0.0), from)));
        while let Some(Reverse((Length(d), i))) = open.pop() {
            if i == to {
                break;
            }
            if d > best[i as usize] {
                continue;
            }
            for &(j, length) in &self.adjacency[i as usize] {
                let through = d + length;
                if through < best[j as usize] {
                    best[j as usize] = through;
                    previous[j as usize] = i;
                    open.push(Reverse((Length(through), j)));
                }
            }
        }
        if !best[to as usize].is_finite() {
            return None;
        }
        let mut nodes = vec![to];
        while let Some(&last) = nodes.last().filter(|&&i| i != from) {
            nodes.push(previous[last as usize]);
        }
        nodes.reverse();
        Some(nodes)
    }
}

/// A path length ordered for the heap (lengths are finite and non-negative).
#[derive(Clone, Copy, PartialEq)]
struct Length(f64);

impl Eq for Length {}

impl PartialOrd for Length {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for Length {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        self.0.total_cmp(&other.0)
    }
}

impl<S: Space> Planner<S> for Prm<S> {
    fn space(&self) -> &S {
        &self.space
    }

    fn params(&self) -> &Params {
        &self.params
    }

    fn step(&mut self) -> Expansion {
        // (The tools never step a finished planner.)
        self.counters.expansions += 1;
        let q = self.space.sample(&mut self.rng);
        let Some(cost) = self.space.cost(&q) else {
            self.counters.invalid += 1;
            return Expansion::Invalid;
        };
        self.space.embed(&q, &mut self.scratch);
        let node = self.roadmap[0].push_unlinked(q, cost, &self.scratch);
        self.adjacency.push(Vec::new());
        self.component.push(node);
        self.counters.added += 1;
        self.connect(node);
        let solved = self.solve_if_joined();
        Expansion::Added {
            tree: 0,
            node,
            parent: node,
            solved,
        }
    }

    fn path(&self) -> Option<Vec<S::State>> {
        self.path.clone()
    }

    fn counters(&self) -> &Counters {
        &self.counters
    }

    fn trees(&self) -> &[Tree<S::State>] {
        &self.roadmap
    }

    fn links(&self) -> &[Link] {
        &self.links
    }

    fn set_params(&mut self, params: Params) {
        // The edge resolution and the two radii apply from the next node; the nearest-
        // neighbour strategy stays as made.
        self.params = Params {
            nearest: self.params.nearest,
            ..params
        };
    }
}

/// PRM\* as the tools know it: its name, label, doc, its parameters, how it is made.
struct PrmDef;

impl PlannerDef for PrmDef {
    fn info(&self) -> PlannerInfo {
        PlannerInfo {
            name: "prm",
            label: "PRM*",
            doc: "PRM* (Karaman and Frazzoli, 2011): a roadmap of valid samples, each joined to \
                  its k nearest; the shortest path along it once start and goal meet",
            anytime: false,
        }
    }

    fn parameters(&self) -> &'static [Parameter] {
        &PRM_PARAMETERS
    }

    fn reads(&self, row: &Parameter) -> bool {
        let own = PRM_PARAMETERS.iter().any(|p| p.name == row.name);
        let common = row.read_by == Readers::All && !matches!(row.name, "step" | "goal_bias");
        own || common
    }

    fn make<S: Space + 'static>(
        &self,
        space: S,
        start: S::State,
        goal: S::State,
        params: Params,
        seed: u64,
    ) -> Result<Box<dyn Planner<S>>, StartError> {
        Ok(Box::new(Prm::new(space, start, goal, params, seed)?))
    }
}

static PRM: PrmDef = PrmDef;

fn main() -> ExitCode {
    if let Err(e) = flycrane::planners::register(&PRM) {
        eprintln!("error: {e}");
        return ExitCode::from(2);
    }
    flycrane::cli::main()
}
