//! One planner run of the viewer ([`PlannerRun`]): the planner on its worker thread, its trees
//! mirrored from the worker's node events (the drawn segments only ever appended), the latest
//! status and step trace, the outcome and the path (smoothed on a thread of its own), the
//! path's playback and metrics, the temperature history and the live statistics. The viewer's
//! state ([`super::state`]) holds one, or two in compare mode, and says when to take reports.

use super::playback::Playback;
use super::state::ViewerError;
use crate::planner::metrics::{PathMetrics, path_metrics};
use crate::planner::parameters::Settings;
use crate::planner::smoothing::{self, Smoothing};
use crate::planner::trace::StepTrace;
use crate::planner::worker::{Command, NodeEvent, Report, Status, Worker};
use crate::planner::{Improvement, Limits, Link, Outcome, Planner, Rewired, Space, StartError};
use crate::planners::PlannerId;
use crate::problem::{Problem, StateOf};
use crate::views::TreeSegments;
use crate::views::{Drawn, View};
use std::sync::Arc;
use std::sync::mpsc::{self, Receiver, TryRecvError};

/// The space the viewer's planners run in (shared with the UI thread for costs and checks).
pub type SharedSpace<D> = Arc<<D as Problem>::Space>;

/// The counters the side panel shows.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Stats {
    /// Nodes in all trees (N).
    pub nodes: usize,
    /// Expansion attempts (X).
    pub expansions: u64,
    /// Each tree's temperature.
    pub temperatures: Vec<f64>,
    /// Lowest and highest node cost.
    pub cost_bounds: Option<(f64, f64)>,
    /// The planner's counters by name beside N and X: the shared `invalid` and its own,
    /// in its order (T-RRT's transition verdicts, refinement refusals, …).
    pub counters: Vec<(&'static str, u64)>,
    /// Time spent expanding, s.
    pub elapsed_s: f64,
    /// Expansions per second of expanding time.
    pub expansions_per_s: f64,
    /// The worker is expanding now.
    pub running: bool,
}

/// The planner's name as the literature writes it: `RRT`, `T-RRT`, `RRT*`.
pub fn algorithm_title(algorithm: PlannerId) -> &'static str {
    algorithm.label()
}

/// One planner on its worker thread and what it has shown so far.
pub struct PlannerRun<D: View> {
    algorithm: PlannerId,
    worker: Worker<SharedSpace<D>>,
    /// Drawn positions and costs of every node received, per tree (roots first).
    nodes: Vec<Vec<([f32; 3], f64)>>,
    /// Each tree's node → the index of its edge in `tree` (roots: none).
    segment_of: Vec<Vec<Option<u32>>>,
    tree: TreeSegments,
    status: Option<Status>,
    finished: Option<Outcome>,
    limits: Limits,
    path: Option<Vec<StateOf<D>>>,
    /// The path smoothed by random shortcuts (as `--smooth auto` smooths), once its thread is done.
    smoothed: Option<Vec<StateOf<D>>>,
    smoothing: Option<Receiver<Vec<StateOf<D>>>>,
    playback: Option<Playback>,
    /// avgC, maxC, MW, IC and length of the path shown.
    metrics: Option<PathMetrics>,
    temperature_history: Vec<[f64; 2]>,
    /// The last expansion's trace, in step-by-step mode.
    trace: Option<StepTrace<StateOf<D>>>,
    /// Each fall of the best path's cost (the live best-cost plot).
    progress: Vec<Improvement>,
    /// The nodes received, in brief.
    fingerprint: Fingerprint,
    /// Scratch for a configuration's coordinates.
    coordinates: Vec<f64>,
}

impl<D: View> PlannerRun<D> {
    /// A paused worker with a new `algorithm` planner from `ends[0]` to `ends[1]`, its trees'
    /// roots drawn; `id` names its tree for the renderer.
    pub(super) fn spawn(
        domain: &Drawn<D>,
        ends: &[StateOf<D>; 2],
        settings: &Settings,
        algorithm: PlannerId,
        seed: u64,
        id: u64,
    ) -> Result<Self, ViewerError> {
        let planner = algorithm
            .make::<D>(
                Arc::clone(domain.space()),
                ends[0].clone(),
                ends[1].clone(),
                settings.params,
                seed,
            )
            .map_err(|error| {
                let end = match error {
                    StartError::InvalidStart => &ends[0],
                    StartError::InvalidGoal => &ends[1],
                };
                ViewerError::Start {
                    scene: domain.source().to_string(),
                    error,
                    reasons: domain.violations(end),
                }
            })?;
        let nodes: Vec<Vec<([f32; 3], f64)>> = planner
            .trees()
            .iter()
            .map(|t| {
                t.nodes()
                    .iter()
                    .map(|n| (domain.node_point(&n.state), n.cost))
                    .collect()
            })
            .collect();
        let limits = settings.limits();
        let space = domain.space();
        let mut coordinates = vec![0.0; space.embedding_dim()];
        let mut fingerprint = Fingerprint::default();
        for (t, tree) in planner.trees().iter().enumerate() {
            for n in tree.nodes() {
                space.embed(&n.state, &mut coordinates);
                fingerprint.node(t, &coordinates);
            }
        }
        Ok(Self {
            algorithm,
            worker: Worker::spawn(planner, limits),
            segment_of: nodes_roots(&nodes),
            nodes,
            tree: TreeSegments::new(id),
            status: None,
            finished: None,
            limits,
            path: None,
            smoothed: None,
            smoothing: None,
            playback: None,
            metrics: None,
            temperature_history: Vec::new(),
            trace: None,
            progress: Vec::new(),
            fingerprint,
            coordinates,
        })
    }

    /// A fingerprint of the trees received so far ([`Fingerprint`]): equal on two runs that
    /// grew the same trees (the browser's against the desktop's).
    pub fn fingerprint(&self) -> u64 {
        self.fingerprint.value()
    }

    /// What the page's status shows of this run (JSON): planner, N, X, running, outcome,
    /// fingerprint, best cost, expanding time.
    pub fn summary(&self) -> serde_json::Value {
        let stats = self.stats();
        serde_json::json!({
            "planner": self.algorithm.label(),
            "nodes": stats.nodes,
            "expansions": stats.expansions,
            "running": stats.running,
            "finished": self.outcome_text(),
            "fingerprint": format!("{:016x}", self.fingerprint()),
            "best_cost": self.best_cost(),
            "expanding_s": stats.elapsed_s,
        })
    }

    /// avgC, maxC, MW, IC and length (docs/design.md §Metrics) of the path shown, once there is one.
    pub fn metrics(&self) -> Option<&PathMetrics> {
        self.metrics.as_ref()
    }

    /// The last expansion's trace (q_rand, q_near, q_new, the transition test, the
    /// temperatures), once a step was made in step-by-step mode.
    pub fn trace(&self) -> Option<&StepTrace<StateOf<D>>> {
        self.trace.as_ref()
    }

    /// RRT or T-RRT.
    pub fn algorithm(&self) -> PlannerId {
        self.algorithm
    }

    /// The drawn tree's segments.
    pub fn tree(&self) -> &TreeSegments {
        &self.tree
    }

    /// Nodes received so far, roots included (equals the planner's N once the reports are in).
    pub fn nodes_drawn(&self) -> usize {
        self.nodes.iter().map(Vec::len).sum()
    }

    /// The latest status from the worker.
    pub fn status(&self) -> Option<&Status> {
        self.status.as_ref()
    }

    /// How the search ended, once it has.
    pub fn finished(&self) -> Option<Outcome> {
        self.finished
    }

    /// The outcome in words (`solved`, `stopped by the limit of …`).
    pub fn outcome_text(&self) -> Option<String> {
        self.finished.map(|o| match o {
            Outcome::Solved => "solved".to_string(),
            other => format!("stopped by {}", other.describe(&self.limits)),
        })
    }

    /// The raw path as the planner found it.
    pub fn raw_path(&self) -> Option<&[StateOf<D>]> {
        self.path.as_deref()
    }

    /// The smoothed path, once its thread is done.
    pub fn smoothed_path(&self) -> Option<&[StateOf<D>]> {
        self.smoothed.as_deref()
    }

    /// The path shown: smoothed when asked and ready, else raw.
    pub(super) fn path_shown(&self, smoothed: bool) -> Option<&[StateOf<D>]> {
        match (&self.smoothed, smoothed) {
            (Some(s), true) => Some(s),
            _ => self.path.as_deref(),
        }
    }

    /// The path's playback, once there is a path of two waypoints or more.
    pub fn playback(&self) -> Option<&Playback> {
        self.playback.as_ref()
    }

    /// The playback, to move it.
    pub(super) fn playback_mut(&mut self) -> Option<&mut Playback> {
        self.playback.as_mut()
    }

    /// (expansions X, temperature of the start tree) after each batch.
    pub fn temperature_history(&self) -> &[[f64; 2]] {
        &self.temperature_history
    }

    /// Whether the worker reported itself expanding.
    pub fn is_running(&self) -> bool {
        self.status.as_ref().is_some_and(|s| s.running)
    }

    /// The live statistics.
    pub fn stats(&self) -> Stats {
        let Some(s) = &self.status else {
            return Stats {
                nodes: self.nodes_drawn(),
                ..Stats::default()
            };
        };
        let elapsed_s = s.elapsed.as_secs_f64();
        Stats {
            nodes: s.nodes,
            expansions: s.expansions,
            temperatures: s.temperatures.clone(),
            cost_bounds: (s.cost_bounds.0 <= s.cost_bounds.1).then_some(s.cost_bounds),
            counters: s
                .counters
                .all()
                .filter(|(name, _)| !matches!(*name, "expansions" | "added"))
                .collect(),
            elapsed_s,
            expansions_per_s: if elapsed_s > 0.0 {
                s.expansions as f64 / elapsed_s
            } else {
                0.0
            },
            running: s.running,
        }
    }

    /// Each fall of the best path's cost so far, the first path's included.
    pub fn progress(&self) -> &[Improvement] {
        &self.progress
    }

    /// Seconds the planner has spent expanding.
    pub fn elapsed_s(&self) -> f64 {
        self.status
            .as_ref()
            .map_or(0.0, |s| s.elapsed.as_secs_f64())
    }

    /// The best path's cost (docs/design.md §Path cost), once there is a path.
    pub fn best_cost(&self) -> Option<f64> {
        self.progress.last().map(|i| i.cost)
    }

    /// Rewires applied to the drawn tree so far.
    pub fn rewires(&self) -> u64 {
        self.tree.rewritten().len() as u64
    }

    /// Sends `command` to the worker.
    pub(super) fn send(&self, command: Command) {
        self.worker.send(command);
    }

    /// Forgets the last step trace (step-by-step mode switched off).
    pub(super) fn clear_trace(&mut self) {
        self.trace = None;
    }

    /// The drawn tree, to share its colour scale with the other run's.
    pub(super) fn tree_mut(&mut self) -> &mut TreeSegments {
        &mut self.tree
    }

    /// Stops the worker and hands the planner back.
    pub(super) fn into_planner(self) -> Option<Box<dyn Planner<SharedSpace<D>>>> {
        self.worker.stop()
    }

    /// Takes every report that has arrived (never waits): the new nodes drawn, the latest
    /// status and trace kept and, once, the outcome and the path (whose smoothing starts on
    /// its own thread, by `settings` with `seed`). Returns the number of nodes appended and
    /// whether the path arrived.
    pub(super) fn take_reports(
        &mut self,
        domain: &Drawn<D>,
        settings: &Settings,
        seed: u64,
    ) -> (usize, bool) {
        let mut added = 0;
        let mut path_arrived = false;
        for report in self.worker.drain() {
            match report {
                Report::Nodes(batch) => {
                    added += batch.len();
                    // The nodes first, then their edges: a node's parent (as it is at the end
                    // of the batch, after any rewiring) may have come after it.
                    for event in &batch {
                        self.add_node(domain, event);
                    }
                    for event in &batch {
                        self.draw_edge(event);
                    }
                }
                Report::Status(status) => {
                    if let Some(t) = status.temperatures.first() {
                        let x = status.expansions as f64;
                        if self.temperature_history.last().is_none_or(|p| p[0] < x) {
                            self.temperature_history.push([x, *t]);
                        }
                    }
                    self.status = Some(*status);
                }
                Report::Finished(outcome, path) => {
                    self.finished = Some(outcome);
                    if let Some(p) = &path {
                        self.smoothing = Some(smooth_in_background(
                            domain.space(),
                            settings,
                            (self.algorithm.is_anytime(), seed),
                            p.clone(),
                        ));
                    }
                    self.path = path;
                    path_arrived = true;
                }
                Report::Trace(trace) => self.trace = Some(*trace),
                Report::Rewired(batch) => {
                    for r in &batch {
                        self.rewire(r);
                    }
                }
                Report::Linked(batch) => {
                    for link in &batch {
                        self.link(link);
                    }
                }
                Report::Improved(at, path) => {
                    self.progress.push(at);
                    self.smoothed = None;
                    self.path = Some(path);
                    path_arrived = true;
                }
            }
        }
        (added, path_arrived)
    }

    /// `path` as this run's path, raw and smoothed alike (a saved path played back); any
    /// smoothing under way is dropped.
    pub(super) fn load_path(&mut self, path: Vec<StateOf<D>>) {
        self.smoothing = None;
        self.smoothed = Some(path.clone());
        self.path = Some(path);
    }

    /// Takes the smoothed path if its thread is done (never waits); whether it arrived.
    pub(super) fn take_smoothed(&mut self) -> bool {
        let Some(rx) = &self.smoothing else {
            return false;
        };
        match rx.try_recv() {
            Ok(smoothed) => {
                self.smoothed = Some(smoothed);
                self.smoothing = None;
                true
            }
            Err(TryRecvError::Empty) => false,
            Err(TryRecvError::Disconnected) => {
                self.smoothing = None;
                false
            }
        }
    }

    /// The playback and metrics of the path shown (smoothed when `smoothed` and ready), at
    /// `place` (fraction, playing) along it.
    pub(super) fn show_path(
        &mut self,
        domain: &Drawn<D>,
        resolution: f64,
        smoothed: bool,
        place: (f64, bool),
    ) {
        let path = self.path_shown(smoothed);
        let metrics = path.map(|p| path_metrics(domain.space(), p, resolution));
        let mut playback = path
            .filter(|p| p.len() >= 2)
            .map(|p| Playback::along(domain.problem(), p));
        if let Some(p) = &mut playback {
            (p.fraction, p.playing) = place;
        }
        self.playback = playback;
        self.metrics = metrics;
    }

    fn add_node(&mut self, domain: &Drawn<D>, event: &NodeEvent<StateOf<D>>) {
        if self.nodes.len() <= event.tree {
            self.nodes.resize(event.tree + 1, Vec::new());
        }
        let child = (domain.node_point(&event.state), event.cost);
        if self.segment_of.len() <= event.tree {
            self.segment_of.resize(event.tree + 1, Vec::new());
        }
        self.nodes[event.tree].push(child);
        self.segment_of[event.tree].push(None);
        domain.space().embed(&event.state, &mut self.coordinates);
        self.fingerprint.node(event.tree, &self.coordinates);
    }

    /// Draws a new node's edge from its parent (none for a node that is its own parent, a
    /// roadmap's).
    fn draw_edge(&mut self, event: &NodeEvent<StateOf<D>>) {
        let nodes = &self.nodes[event.tree];
        if event.parent == event.node {
            return;
        }
        let (Some(&parent), Some(&child)) = (
            nodes.get(event.parent as usize),
            nodes.get(event.node as usize),
        ) else {
            return;
        };
        let segment = self.tree.segments().len() as u32;
        self.tree.push_edge(parent, child);
        if let Some(s) = self.segment_of[event.tree].get_mut(event.node as usize) {
            *s = Some(segment);
        }
    }

    /// Draws an edge of the planner's graph beyond the parent links (a roadmap's).
    fn link(&mut self, link: &Link) {
        let nodes = self.nodes.get(link.tree);
        let a = nodes.and_then(|n| n.get(link.a as usize));
        let b = nodes.and_then(|n| n.get(link.b as usize));
        if let (Some(&a), Some(&b)) = (a, b) {
            self.tree.push_edge(a, b);
        }
    }

    /// Redraws a rewired node's edge from its new parent, in place.
    fn rewire(&mut self, r: &Rewired) {
        let nodes = self.nodes.get(r.tree);
        let parent = nodes.and_then(|n| n.get(r.new_parent as usize));
        let child = nodes.and_then(|n| n.get(r.node as usize));
        let segment = self
            .segment_of
            .get(r.tree)
            .and_then(|s| s.get(r.node as usize))
            .copied()
            .flatten();
        if let (Some(&parent), Some(&child), Some(segment)) = (parent, child, segment) {
            self.tree.set_edge(segment, parent, child);
        }
    }

    /// The configuration a fraction of the way along the shown path, if there is one.
    pub(super) fn shown(&self, domain: &Drawn<D>, smoothed: bool) -> Option<StateOf<D>> {
        let (path, p) = (self.path_shown(smoothed)?, self.playback.as_ref()?);
        Some(p.configuration(domain.problem(), path))
    }
}

/// FNV-1a (64 bits) over each of a run's trees, its nodes in the order they joined it (each
/// node's tree and the bits of its configuration's coordinates, the space's embedding), then
/// over the trees' hashes in order. Two runs with the same fingerprint grew the same nodes in
/// each tree (and so, the planner being deterministic, the same trees), however the steps
/// were batched: the tools learn a batch's new nodes tree by tree, and a node's parent as it
/// is at the batch's end, so neither the order across trees nor the parents go in. It leaves
/// out costs, which go through `exp` and `ln`, whose last bits differ between platforms'
/// maths libraries.
#[derive(Clone, Debug, Default)]
pub struct Fingerprint(Vec<u64>);

/// FNV-1a's offset basis and prime (64 bits).
const FNV: (u64, u64) = (0xcbf2_9ce4_8422_2325, 0x0000_0100_0000_01b3);

fn eat(hash: &mut u64, bytes: &[u8]) {
    for b in bytes {
        *hash = (*hash ^ u64::from(*b)).wrapping_mul(FNV.1);
    }
}

impl Fingerprint {
    /// Takes in a node of `tree` at `coordinates`.
    pub fn node(&mut self, tree: usize, coordinates: &[f64]) {
        if self.0.len() <= tree {
            self.0.resize(tree + 1, FNV.0);
        }
        let hash = &mut self.0[tree];
        eat(hash, &(tree as u32).to_le_bytes());
        for x in coordinates {
            eat(hash, &x.to_bits().to_le_bytes());
        }
    }

    /// The fingerprint so far.
    pub fn value(&self) -> u64 {
        let mut hash = FNV.0;
        for tree in &self.0 {
            eat(&mut hash, &tree.to_le_bytes());
        }
        hash
    }
}

/// No edges yet: each tree's nodes (its root) without one.
fn nodes_roots<T>(nodes: &[Vec<T>]) -> Vec<Vec<Option<u32>>> {
    nodes.iter().map(|t| vec![None; t.len()]).collect()
}

/// Smooths `path` by length on its own thread (the UI never waits for it); in the browser,
/// which has no threads, at once.
fn smooth_in_background<S: Space + 'static>(
    space: &Arc<S>,
    settings: &Settings,
    (anytime, seed): (bool, u64),
    path: Vec<S::State>,
) -> Receiver<Vec<S::State>> {
    let (tx, rx) = mpsc::channel();
    let space = Arc::clone(space);
    let resolution = settings.params.edge_resolution;
    // As `plan` and `bench` smooth by default: by length after RRT and T-RRT, by cost after
    // an anytime planner.
    let mode = Smoothing::default_for(anytime);
    let smooth = move || {
        let smoothed = smoothing::shortcut(
            &space,
            &path,
            resolution,
            mode,
            smoothing::DEFAULT_ATTEMPTS,
            seed,
        );
        let _ = tx.send(smoothed);
    };
    if cfg!(target_arch = "wasm32") {
        smooth();
    } else {
        // Where no thread can be made, the sender is dropped and the raw path stays shown.
        let _ = std::thread::Builder::new()
            .name("flycrane-smoothing".into())
            .spawn(smooth);
    }
    rx
}
