//! The best path's cost each time it fell ([`Progress`]), stamped by the framework with the
//! time since the planner was made, so that a planner keeps no clock of its own: it says
//! what fell, at how many expansions and nodes, and the list says when.

use web_time::Instant;

/// The best path's cost at a moment it fell (docs/design.md §Path cost).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Improvement {
    /// Seconds since the planner was made.
    pub time_s: f64,
    /// Expansion attempts so far (X).
    pub expansions: u64,
    /// Nodes so far (N).
    pub nodes: usize,
    /// The best path's cost: its mechanical work plus w × length.
    pub cost: f64,
}

/// Each fall of a planner's best path cost, the first path's included, timed from when the
/// list was made (with the planner).
#[derive(Clone, Debug)]
pub struct Progress {
    made: Instant,
    falls: Vec<Improvement>,
}

impl Default for Progress {
    fn default() -> Self {
        Self::new()
    }
}

impl Progress {
    /// An empty list whose clock starts now.
    pub fn new() -> Self {
        Self {
            made: Instant::now(),
            falls: Vec::new(),
        }
    }

    /// Records a fall to `cost` after `expansions` expansions with `nodes` nodes, now; returns
    /// it as recorded.
    pub fn record(&mut self, expansions: u64, nodes: usize, cost: f64) -> Improvement {
        let at = Improvement {
            time_s: self.made.elapsed().as_secs_f64(),
            expansions,
            nodes,
            cost,
        };
        self.falls.push(at);
        at
    }

    /// The falls so far, oldest first.
    pub fn falls(&self) -> &[Improvement] {
        &self.falls
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn falls_are_kept_in_order_and_timed_from_the_start() {
        let mut p = Progress::new();
        let a = p.record(10, 5, 3.0);
        let b = p.record(20, 9, 2.0);
        assert_eq!(p.falls(), [a, b]);
        assert!(0.0 <= a.time_s && a.time_s <= b.time_s);
        assert_eq!((b.expansions, b.nodes, b.cost), (20, 9, 2.0));
    }
}
