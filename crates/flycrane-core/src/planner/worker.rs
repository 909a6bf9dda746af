//! A planner driven by commands and reporting in batches: what a viewer needs to keep its UI
//! responsive while the tree grows. On the desktop it runs on its own thread; in the browser,
//! which has no threads, it runs on the caller's, one batch of a few milliseconds each time
//! the caller takes its reports ([`Worker::inline`]): the same commands, reports and trees. Commands: run, pause, step N
//! expansions, change the live parameters (T_rate, ρ, δ, …), stop (which hands the planner
//! back). Reports: the nodes added since the last batch (with their configurations), a status
//! (counters, temperatures, cost range, best cost, elapsed running time), the nodes an optimal
//! planner rewired, its path each time it improves, and, once, the path or the reason the
//! search ended.
//!
//! For teaching, [`Command::SetTracing`] switches the planner's step tracing on
//! ([`crate::planner::Planner::set_tracing`]); then every batch that expanded also sends the [`StepTrace`] of its
//! last expansion as a [`Report::Trace`], in order with the other reports: after the batch's
//! nodes, before its status (after a `Command::Step(1)`, the trace of that one step; its
//! caption is its `Display`).

use super::counters::Counters;
use super::growth::Growth;
use super::observer::{Limits, Outcome};
use super::space::Space;
use super::stepwise::Planner;
use super::trace::StepTrace;
use super::tree::Link;
use super::trrt::{Improvement, Params, Rewired, TreeIndex};
use std::cell::RefCell;
use std::collections::VecDeque;
use std::sync::mpsc::{self, Receiver, RecvTimeoutError, Sender, TryRecvError};
use std::thread::JoinHandle;
use std::time::Duration;
use web_time::Instant;

/// What the worker is told to do.
#[derive(Clone, Copy, Debug, PartialEq)]
#[allow(
    clippy::large_enum_variant,
    reason = "one command at a time through a channel, a handful a second; boxing the \
              parameters would cost the commands Copy for no memory worth saving"
)]
pub enum Command {
    /// Expand continuously until solved, a limit, or a pause.
    Run,
    /// Stop expanding (the planner keeps its state).
    Pause,
    /// Make this many more expansions, then pause.
    Step(u64),
    /// Change the live parameters (see [`crate::planner::Planner::set_params`]).
    SetParams(Params),
    /// Switch step tracing on or off (see [`crate::planner::Planner::set_tracing`]).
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
    Status(Box<Status>),
    /// The search ended: why, and the path when solved. Sent once.
    Finished(Outcome, Option<Vec<St>>),
    /// The last expansion of a batch, traced (only while tracing is on).
    Trace(Box<StepTrace<St>>),
    /// Nodes the batch moved to a new parent (the optimal planners), in order, after the
    /// batch's nodes.
    Rewired(Vec<Rewired>),
    /// Edges of the planner's graph the batch added beyond the parent links (a roadmap's,
    /// [`Planner::links`]), in order, after the batch's nodes.
    Linked(Vec<Link>),
    /// The best path's cost fell during the batch (or the first path was found): the
    /// improvement and the path now (an anytime planner's path, sent as it improves).
    Improved(Improvement, Vec<St>),
}

/// The handle of a planner that runs on its own thread or, inline, on the caller's.
pub struct Worker<S: Space + 'static> {
    inner: Inner<S>,
}

enum Inner<S: Space + 'static> {
    Thread {
        commands: Sender<Command>,
        reports: Receiver<Report<S::State>>,
        handle: Option<JoinHandle<Box<dyn Planner<S>>>>,
    },
    Inline {
        engine: Box<RefCell<Engine<S>>>,
        reports: RefCell<VecDeque<Report<S::State>>>,
    },
}

/// How long one batch of expansions may take before reporting.
const BATCH_TIME: Duration = Duration::from_millis(8);

impl<S: Space + 'static> Worker<S> {
    /// Starts a thread that owns `planner`, paused; `limits` end its search. Where there
    /// are no threads (the browser), the worker is [`Worker::inline`].
    pub fn spawn(planner: Box<dyn Planner<S>>, limits: Limits) -> Self {
        if cfg!(target_arch = "wasm32") {
            return Self::inline(planner, limits);
        }
        let (commands, command_rx) = mpsc::channel();
        let (report_tx, reports) = mpsc::channel();
        let handle = std::thread::Builder::new()
            .name("flycrane-planner".into())
            .spawn(move || work(planner, limits, &command_rx, &report_tx))
            .ok();
        Self {
            inner: Inner::Thread {
                commands,
                reports,
                handle,
            },
        }
    }

    /// A worker without a thread, paused: each [`Worker::drain`] (or [`Worker::next`] with
    /// nothing waiting) runs one batch of expansions on the caller's thread first.
    pub fn inline(planner: Box<dyn Planner<S>>, limits: Limits) -> Self {
        Self {
            inner: Inner::Inline {
                engine: Box::new(RefCell::new(Engine::new(planner, limits))),
                reports: RefCell::new(VecDeque::new()),
            },
        }
    }

    /// Sends a command (ignored once the thread has ended).
    pub fn send(&self, command: Command) {
        match &self.inner {
            Inner::Thread { commands, .. } => {
                let _ = commands.send(command);
            }
            Inner::Inline { engine, reports } => {
                let status = engine.borrow_mut().command(command);
                reports.borrow_mut().push_back(status);
            }
        }
    }

    /// Every report that has arrived, without waiting (inline: after one batch).
    pub fn drain(&self) -> Vec<Report<S::State>> {
        match &self.inner {
            Inner::Thread { reports, .. } => reports.try_iter().collect(),
            Inner::Inline { engine, reports } => {
                let mut reports = reports.borrow_mut();
                engine
                    .borrow_mut()
                    .batch(BATCH_TIME, &mut |r| reports.push_back(r));
                reports.drain(..).collect()
            }
        }
    }

    /// Waits up to `timeout` for the next report (inline: runs batches until one comes, or
    /// returns `None` at once when the planner is idle).
    pub fn next(&self, timeout: Duration) -> Option<Report<S::State>> {
        match &self.inner {
            Inner::Thread { reports, .. } => reports.recv_timeout(timeout).ok(),
            Inner::Inline { engine, reports } => {
                let mut reports = reports.borrow_mut();
                if reports.is_empty() {
                    engine
                        .borrow_mut()
                        .batch(BATCH_TIME, &mut |r| reports.push_back(r));
                }
                reports.pop_front()
            }
        }
    }

    /// Stops the thread and hands the planner back (`None` if the thread panicked).
    pub fn stop(mut self) -> Option<Box<dyn Planner<S>>> {
        match std::mem::replace(
            &mut self.inner,
            Inner::Thread {
                commands: mpsc::channel().0,
                reports: mpsc::channel().1,
                handle: None,
            },
        ) {
            Inner::Thread {
                commands, handle, ..
            } => {
                drop(commands);
                handle?.join().ok()
            }
            Inner::Inline { engine, .. } => Some(engine.into_inner().planner),
        }
    }
}

impl<S: Space + 'static> Drop for Worker<S> {
    fn drop(&mut self) {
        if let Inner::Thread {
            commands, handle, ..
        } = &mut self.inner
            && let Some(handle) = handle.take()
        {
            drop(std::mem::replace(commands, mpsc::channel().0));
            let _ = handle.join();
        }
    }
}

fn status<S: Space>(p: &dyn Planner<S>, running: bool, elapsed: Duration) -> Status {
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

/// The planner and what it was told: the same whether a thread or the caller drives it.
struct Engine<S: Space> {
    planner: Box<dyn Planner<S>>,
    limits: Limits,
    running: bool,
    steps_left: u64,
    elapsed: Duration,
    finished: bool,
}

impl<S: Space> Engine<S> {
    fn new(planner: Box<dyn Planner<S>>, limits: Limits) -> Self {
        Self {
            planner,
            limits,
            running: false,
            steps_left: 0,
            elapsed: Duration::ZERO,
            finished: false,
        }
    }

    /// Nothing to do until the next command.
    fn idle(&self) -> bool {
        self.finished || (!self.running && self.steps_left == 0)
    }

    /// Obeys `c`; the status after it.
    fn command(&mut self, c: Command) -> Report<S::State> {
        match c {
            Command::Run => self.running = true,
            Command::Pause => {
                self.running = false;
                self.steps_left = 0;
            }
            Command::Step(n) => {
                self.running = false;
                self.steps_left = n;
            }
            Command::SetParams(p) => self.planner.set_params(p),
            Command::SetTracing(on) => self.planner.set_tracing(on),
        }
        Report::Status(Box::new(status(
            self.planner.as_ref(),
            self.running,
            self.elapsed,
        )))
    }

    /// The limit that ends the search now, if any (`batch`: the time spent in this batch).
    fn limit_reached(&self, batch: Duration) -> Option<Outcome> {
        let (p, l) = (&self.planner, &self.limits);
        if l.max_expansions.is_some_and(|m| p.expansions() >= m) {
            Some(Outcome::ExpansionLimit)
        } else if l.max_nodes.is_some_and(|m| p.nodes() >= m) {
            Some(Outcome::NodeLimit)
        } else if l.max_time.is_some_and(|t| self.elapsed + batch >= t) {
            Some(Outcome::TimeLimit)
        } else {
            None
        }
    }

    /// One batch of expansions of at most `budget` (none when idle), its reports handed to
    /// `send` in order: nodes, rewires, the improvement, the trace, the status, and the
    /// outcome once.
    fn batch(&mut self, budget: Duration, send: &mut dyn FnMut(Report<S::State>)) {
        if self.idle() {
            return;
        }
        let started = Instant::now();
        let mut rewired = Vec::new();
        let improvements = self.planner.progress().len();
        let links = self.planner.links().len();
        let mut growth = Growth::of(self.planner.as_ref());
        let mut outcome = None;
        let mut expanded = false;
        while started.elapsed() < budget && (self.running || self.steps_left > 0) {
            if let Some(o) = self.limit_reached(started.elapsed()) {
                outcome = Some(o);
                break;
            }
            let planner = &mut self.planner;
            planner.step();
            expanded = true;
            self.steps_left = self.steps_left.saturating_sub(1);
            rewired.extend_from_slice(planner.last_rewired());
            if planner.is_finished() || planner.reached(self.limits.target_cost) {
                outcome = Some(Outcome::Solved);
                break;
            }
        }
        self.elapsed += started.elapsed();
        let planner = &self.planner;
        let nodes: Vec<NodeEvent<S::State>> = growth
            .added(planner.as_ref())
            .into_iter()
            .map(|a| NodeEvent {
                tree: a.tree,
                node: a.node,
                parent: a.parent,
                cost: a.cost,
                state: planner.trees()[a.tree].node(a.node).state.clone(),
            })
            .collect();
        if !nodes.is_empty() {
            send(Report::Nodes(nodes));
        }
        if !rewired.is_empty() {
            send(Report::Rewired(rewired));
        }
        if let Some(new) = planner.links().get(links..).filter(|l| !l.is_empty()) {
            send(Report::Linked(new.to_vec()));
        }
        if planner.progress().len() > improvements
            && let (Some(&at), Some(path)) = (planner.progress().last(), planner.path())
        {
            send(Report::Improved(at, path));
        }
        if expanded && let Some(trace) = planner.last_trace() {
            send(Report::Trace(Box::new(trace.clone())));
        }
        if outcome.is_some() {
            self.running = false;
            self.steps_left = 0;
        }
        send(Report::Status(Box::new(status(
            planner.as_ref(),
            self.running,
            self.elapsed,
        ))));
        if let Some(o) = outcome {
            self.finished = true;
            send(Report::Finished(o, planner.path()));
        }
    }
}

/// The thread's loop. Returns the planner when the command channel closes.
fn work<S: Space>(
    planner: Box<dyn Planner<S>>,
    limits: Limits,
    commands: &Receiver<Command>,
    reports: &Sender<Report<S::State>>,
) -> Box<dyn Planner<S>> {
    let mut engine = Engine::new(planner, limits);
    loop {
        let command = if engine.idle() {
            match commands.recv_timeout(Duration::from_millis(200)) {
                Ok(c) => Some(c),
                Err(RecvTimeoutError::Timeout) => None,
                Err(RecvTimeoutError::Disconnected) => return engine.planner,
            }
        } else {
            match commands.try_recv() {
                Ok(c) => Some(c),
                Err(TryRecvError::Empty) => None,
                Err(TryRecvError::Disconnected) => return engine.planner,
            }
        };
        match command {
            Some(c) => {
                let _ = reports.send(engine.command(c));
            }
            None => engine.batch(BATCH_TIME, &mut |r| {
                let _ = reports.send(r);
            }),
        }
    }
}
