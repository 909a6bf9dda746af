//! Ctrl-C and SIGTERM during a benchmark: the first stops it after the runs in flight (the
//! rest are skipped; what finished is reported and kept); the second ends the program at
//! once, exit code 130, after taking the folder's lock so that no line is cut.

use anyhow::{Context, Result};
use flycrane_bench::store::Folder;
use indicatif::ProgressBar;
use signal_hook::consts::{SIGINT, SIGTERM};
use signal_hook::iterator::Signals;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

/// The exit code of a benchmark stopped by a signal (128 + SIGINT, as shells report it).
pub const INTERRUPTED: u8 = 130;

/// Watches for SIGINT and SIGTERM on a thread of its own; `stop` is set by the first.
pub struct Interrupt {
    /// Set once a signal came.
    pub stop: Arc<AtomicBool>,
    handle: signal_hook::iterator::Handle,
}

impl Interrupt {
    /// Starts watching. `in_flight` says how many runs are going (for the message).
    pub fn install(
        folder: Option<Arc<Folder>>,
        bar: ProgressBar,
        in_flight: impl Fn() -> usize + Send + 'static,
    ) -> Result<Self> {
        let stop = Arc::new(AtomicBool::new(false));
        let mut signals =
            Signals::new([SIGINT, SIGTERM]).context("cannot watch for Ctrl-C and SIGTERM")?;
        let handle = signals.handle();
        let flag = Arc::clone(&stop);
        std::thread::spawn(move || {
            for _ in signals.forever() {
                if !flag.swap(true, Ordering::SeqCst) {
                    let n = in_flight();
                    bar.suspend(|| {
                        eprintln!(
                            "stopping after the {n} run{} in flight (again to stop at once); \
                             finished runs are kept",
                            if n == 1 { "" } else { "s" }
                        )
                    });
                    continue;
                }
                let _held = folder.as_ref().map(|f| f.hold());
                bar.suspend(|| eprintln!("stopped at once; finished runs are kept"));
                std::process::exit(i32::from(INTERRUPTED));
            }
        });
        Ok(Self { stop, handle })
    }

    /// Whether a signal came.
    pub fn fired(&self) -> bool {
        self.stop.load(Ordering::SeqCst)
    }
}

impl Drop for Interrupt {
    fn drop(&mut self) {
        self.handle.close();
    }
}
