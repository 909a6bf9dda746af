//! Ctrl-C during a long call: the work runs with the GIL released and asks a [`Watch`] now
//! and then whether to stop; the watch takes the GIL at most every [`EVERY`] to let Python
//! run its signal handlers (`KeyboardInterrupt` on the main thread), and keeps the error to
//! raise once the work has stopped.

use pyo3::prelude::*;
use std::time::{Duration, Instant};

/// How often the watch looks for a signal: well inside the 0.2 s a user waits.
pub const EVERY: Duration = Duration::from_millis(50);

/// Calls between two looks at the clock (a planner iteration takes microseconds).
const CALLS: u32 = 256;

/// Watches for a signal while the GIL is released.
pub struct Watch {
    calls: u32,
    last: Instant,
    /// The error Python's signal handler raised, once it has.
    pub error: Option<PyErr>,
}

impl Default for Watch {
    /// A watch starting now.
    fn default() -> Self {
        Self {
            calls: 0,
            last: Instant::now(),
            error: None,
        }
    }
}

impl Watch {
    /// True once a signal handler raised (then for good): cheap on most calls.
    pub fn interrupted(&mut self) -> bool {
        if self.error.is_some() {
            return true;
        }
        self.calls += 1;
        if self.calls < CALLS {
            return false;
        }
        self.calls = 0;
        self.look()
    }

    /// Looks for a signal now if [`EVERY`] has passed since the last look.
    pub fn look(&mut self) -> bool {
        if self.last.elapsed() < EVERY {
            return self.error.is_some();
        }
        self.last = Instant::now();
        if let Err(e) = Python::attach(|py| py.check_signals()) {
            self.error = Some(e);
        }
        self.error.is_some()
    }

    /// The raised error, for the caller to return (`Ok` where none was).
    pub fn result(self) -> PyResult<()> {
        self.error.map_or(Ok(()), Err)
    }
}
