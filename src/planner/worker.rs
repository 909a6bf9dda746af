//! A planner on its own thread, driven by commands and reporting in batches: what a viewer
//! needs to keep its UI responsive while the tree grows. Commands: run, pause, step N
//! expansions, change the live parameters (T_rate, ρ, δ, …), stop (which hands the planner
//! back). Reports: the nodes added since the last batch (with their configurations), a status
//! (counters, temperatures, cost range, best cost, elapsed running time), the nodes an optimal
//! planner rewired, its path each time it improves, and, once, the path or the reason the
//! search ended.
//!
//! For teaching, [`Command::SetTracing`] switches the planner's step tracing on
//! ([`Planner::set_tracing`]); then every batch that expanded also sends the [`StepTrace`] of its
//! last expansion as a [`Report::Trace`], in order with the other reports: after the batch's
//! nodes, before its status (after a `Command::Step(1)`, the trace of that one step; its
//! caption is its `Display`).

use super::observer::{Limits, Outcome};
use super::space::Space;
use super::trace::StepTrace;
use super::trrt::{Counters, Improvement, Params, Planner, Rewired, TreeIndex};
use std::sync::mpsc::{self, Receiver, RecvTimeoutError, Sender, TryRecvError};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

/// What the worker is told to do.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Command {
    /// Expand continuously until solved, a limit, or a pause.
    Run,
    /// Stop expanding (the planner keeps its state).
    Pause,
    /// Make this many more expansions, then pause.
    Step(u64),
    /// Change the live parameters (see [`Planner::set_params`]).
    SetParams(Params),
    /// Switch step tracing on or off (see [`Planner::set_tracing`]).
    SetTracing(bool),
}

/// A node added to a tree, with its configuration.
#[derive(Clone, Debug, PartialEq)]
pub struct NodeEvent<St> {
    /// 0: the start tree, 1: the goal tree.
    pub tree: TreeIndex,
    /// Its index in the tree.
    pub node: u32,
    /// Its parent's index.
    pub parent: u32,
    /// Its cost.
    pub cost: f64,
    /// Its configuration.
    pub state: St,
}

/// The planner's state after a batch.
#[derive(Clone, Debug, PartialEq)]
pub struct Status {
    /// Expansion attempts (X).
    pub expansions: u64,
    /// Nodes in all trees (N).
    pub nodes: usize,
    /// Each tree's temperature.
    pub temperatures: Vec<f64>,
    /// Lowest and highest node cost.
    pub cost_bounds: (f64, f64),
    /// What the planner counted.
    pub counters: Counters,
    /// Expanding now (not paused).
    pub running: bool,
    /// Time spent expanding.
    pub elapsed: Duration,
    /// Step tracing is on.
    pub tracing: bool,
    /// The best path's cost (docs/design.md §Path cost), once there is a path.
    pub best_cost: Option<f64>,
}

/// What the worker sends back.
#[derive(Clone, Debug, PartialEq)]
pub enum Report<St> {
    /// Nodes added since the last report, in order.
    Nodes(Vec<NodeEvent<St>>),
    /// The state after a batch or a command.
    Status(Status),
    /// The search ended: why, and the path when solved. Sent once.
    Finished(Outcome, Option<Vec<St>>),
    /// The last expansion of a batch, traced (only while tracing is on).
    Trace(Box<StepTrace<St>>),
    /// Nodes the batch moved to a new parent (the optimal planners), in order, after the
    /// batch's nodes.
    Rewired(Vec<Rewired>),
    /// The best path's cost fell during the batch (or the first path was found): the
    /// improvement and the path now (an anytime planner's path, sent as it improves).
    Improved(Improvement, Vec<St>),
}

/// The handle of a planner running on its own thread.
pub struct Worker<S: Space + 'static> {
    commands: Sender<Command>,
    reports: Receiver<Report<S::State>>,
    handle: Option<JoinHandle<Planner<S>>>,
}

/// How long one batch of expansions may take before reporting.
const BATCH_TIME: Duration = Duration::from_millis(8);

impl<S: Space + 'static> Worker<S> {
    /// Starts a thread that owns `planner`, paused; `limits` end its search.
    pub fn spawn(planner: Planner<S>, limits: Limits) -> Self {
        let (commands, command_rx) = mpsc::channel();
        let (report_tx, reports) = mpsc::channel();
        let handle = std::thread::Builder::new()
            .name("flycrane-planner".into())
            .spawn(move || work(planner, limits, &command_rx, &report_tx))
            .ok();
        Self {
            commands,
            reports,
            handle,
        }
    }

    /// Sends a command (ignored once the thread has ended).
    pub fn send(&self, command: Command) {
        let _ = self.commands.send(command);
    }

    /// Every report that has arrived, without waiting.
    pub fn drain(&self) -> Vec<Report<S::State>> {
        self.reports.try_iter().collect()
    }

    /// Waits up to `timeout` for the next report.
    pub fn next(&self, timeout: Duration) -> Option<Report<S::State>> {
        self.reports.recv_timeout(timeout).ok()
    }

    /// Stops the thread and hands the planner back (`None` if the thread panicked).
    pub fn stop(mut self) -> Option<Planner<S>> {
        let handle = self.handle.take()?;
        drop(std::mem::replace(&mut self.commands, mpsc::channel().0));
        handle.join().ok()
    }
}

impl<S: Space + 'static> Drop for Worker<S> {
    fn drop(&mut self) {
        if let Some(handle) = self.handle.take() {
            drop(std::mem::replace(&mut self.commands, mpsc::channel().0));
            let _ = handle.join();
        }
    }
}

fn status<S: Space>(p: &Planner<S>, running: bool, elapsed: Duration) -> Status {
    Status {
        expansions: p.expansions(),
        nodes: p.nodes(),
        temperatures: p.temperatures(),
        cost_bounds: p.cost_bounds(),
        counters: *p.counters(),
        running,
        elapsed,
        tracing: p.is_tracing(),
        best_cost: p.best_cost(),
    }
}

/// The thread's loop. Returns the planner when the command channel closes.
fn work<S: Space>(
    mut planner: Planner<S>,
    limits: Limits,
    commands: &Receiver<Command>,
    reports: &Sender<Report<S::State>>,
) -> Planner<S> {
    let mut running = false;
    let mut steps_left: u64 = 0;
    let mut elapsed = Duration::ZERO;
    let mut finished = false;
    loop {
        let idle = finished || (!running && steps_left == 0);
        let command = if idle {
            match commands.recv_timeout(Duration::from_millis(200)) {
                Ok(c) => Some(c),
                Err(RecvTimeoutError::Timeout) => None,
                Err(RecvTimeoutError::Disconnected) => return planner,
            }
        } else {
            match commands.try_recv() {
                Ok(c) => Some(c),
                Err(TryRecvError::Empty) => None,
                Err(TryRecvError::Disconnected) => return planner,
            }
        };
        if let Some(c) = command {
            match c {
                Command::Run => running = true,
                Command::Pause => {
                    running = false;
                    steps_left = 0;
                }
                Command::Step(n) => {
                    running = false;
                    steps_left = n;
                }
                Command::SetParams(p) => planner.set_params(p),
                Command::SetTracing(on) => planner.set_tracing(on),
            }
            let _ = reports.send(Report::Status(status(&planner, running, elapsed)));
            continue;
        }
        if idle {
            continue;
        }
        // One batch of expansions.
        let started = Instant::now();
        let mut nodes = Vec::new();
        let mut rewired = Vec::new();
        let improvements = planner.progress().len();
        let mut outcome = None;
        let mut expanded = false;
        while started.elapsed() < BATCH_TIME && (running || steps_left > 0) {
            if limits
                .max_expansions
                .is_some_and(|m| planner.expansions() >= m)
            {
                outcome = Some(Outcome::ExpansionLimit);
                break;
            }
            if limits.max_nodes.is_some_and(|m| planner.nodes() >= m) {
                outcome = Some(Outcome::NodeLimit);
                break;
            }
            if limits
                .max_time
                .is_some_and(|t| elapsed + started.elapsed() >= t)
            {
                outcome = Some(Outcome::TimeLimit);
                break;
            }
            planner.step();
            expanded = true;
            steps_left = steps_left.saturating_sub(1);
            nodes.extend(planner.last_added().iter().map(|a| NodeEvent {
                tree: a.tree,
                node: a.node,
                parent: a.parent,
                cost: a.cost,
                state: planner.trees()[a.tree].node(a.node).state.clone(),
            }));
            rewired.extend_from_slice(planner.last_rewired());
            if planner.is_finished() || planner.reached(limits.target_cost) {
                outcome = Some(Outcome::Solved);
                break;
            }
        }
        elapsed += started.elapsed();
        if !nodes.is_empty() {
            let _ = reports.send(Report::Nodes(nodes));
        }
        if !rewired.is_empty() {
            let _ = reports.send(Report::Rewired(rewired));
        }
        if planner.progress().len() > improvements
            && let (Some(&at), Some(path)) = (planner.progress().last(), planner.path())
        {
            let _ = reports.send(Report::Improved(at, path));
        }
        if expanded && let Some(trace) = planner.last_trace() {
            let _ = reports.send(Report::Trace(Box::new(trace.clone())));
        }
        if outcome.is_some() {
            running = false;
            steps_left = 0;
        }
        let _ = reports.send(Report::Status(status(&planner, running, elapsed)));
        if let Some(o) = outcome {
            finished = true;
            let _ = reports.send(Report::Finished(o, planner.path()));
        }
    }
}
