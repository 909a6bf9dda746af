//! Both cores on one problem: a job with `threads` = N > 1 runs N copies of its planner, each
//! with its own seed ([`thread_seed`]: thread 0 keeps the job's), in a race to the first path,
//! deterministic for a given seed and N. Threads do not share trees; what makes the race
//! fast is the spread of a planner's first-path time across seeds on a narrow passage (the
//! first of two draws of a long-tailed time is often far below the median of one).
//!
//! The winner is the thread whose first path took the **fewest expansions**, ties to the
//! lower thread, never the one that came first on the clock: a thread stops as soon as it
//! can no longer win (its expansion count has passed the best first path announced), so the
//! winner, its path and everything after are those of a single run with the winner's seed
//! (`plan --seed W --threads 1` repeats it, smoothing included) whatever the threads' speeds.
//! An anytime winner goes on improving alone to the job's limits. Time limits stay what they
//! are in a single run: the one source of chance in what comes out.

use super::{Job, Run, finish};
use crate::planner::{Control, Expansion, Observer, Outcome, Planner, Space};
use serde::Serialize;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use web_time::Instant;

/// The most threads a job races (keys keep the thread in their low 8 bits).
pub const MAX_THREADS: usize = 64;

/// What the path JSON says of a race (`race`, absent for one thread).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct RaceReport {
    /// Planners raced (`--threads`).
    pub threads: usize,
    /// The thread whose path this is (0: the job's own seed).
    pub winner: usize,
    /// Its seed: a single run with it repeats the path.
    pub winner_seed: u64,
    /// Expansions over all threads (the losers' depend on the threads' speeds: how far each
    /// got before it learnt it had lost).
    pub expansions: u64,
}

/// Thread `k`'s seed: the job's own for thread 0, mixed with `k` for the others (so that
/// jobs with neighbouring seeds do not share threads' seeds).
pub fn thread_seed(seed: u64, k: usize) -> u64 {
    seed ^ (k as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15)
}

/// Thread `k`'s key for a first path found at expansion `x`: smaller wins.
fn key(x: u64, k: usize) -> u64 {
    (x << 8) | k as u64
}

/// What every thread reads and writes.
struct Shared {
    /// The smallest key of a first path announced so far.
    best: AtomicU64,
    /// Set when the caller's observer stopped thread 0: every thread stops.
    halt: AtomicBool,
}

/// One thread's part: stops its planner once it cannot win.
struct Racer<'a> {
    shared: &'a Shared,
    thread: usize,
    /// Its first path's key, once it has one.
    found: Option<u64>,
}

impl<S: Space> Observer<S> for Racer<'_> {
    fn observe(&mut self, planner: &dyn Planner<S>, _: &Expansion) -> Control {
        if self.found.is_none() && planner.is_solved() {
            let k = key(planner.expansions(), self.thread);
            self.found = Some(k);
            self.shared.best.fetch_min(k, Ordering::SeqCst);
        }
        let best = self.shared.best.load(Ordering::SeqCst);
        // Unsolved, its first path could come at the next expansion at the earliest.
        let own = self
            .found
            .unwrap_or_else(|| key(planner.expansions() + 1, self.thread));
        if best < own || self.shared.halt.load(Ordering::SeqCst) {
            Control::Stop
        } else {
            Control::Continue
        }
    }
}

/// A thread's planner after the race, with how its run ended.
struct Finished<S: Space> {
    planner: Box<dyn Planner<S>>,
    outcome: Outcome,
    found: Option<u64>,
}

/// The race's winner: its planner (trees and all), how its run ended, the race's wall time
/// and its report.
pub struct Won<S: Space> {
    /// The winning thread's planner.
    pub planner: Box<dyn Planner<S>>,
    /// How its run ended.
    pub outcome: Outcome,
    /// The race's wall time, s.
    pub time_s: f64,
    /// Which thread won, with its seed.
    pub report: RaceReport,
}

/// Runs `planners` (thread k's with [`thread_seed`]`(job.seed, k)`, thread 0's watched by
/// `observer` on the calling thread) in a race to the first path, then finishes the winner's
/// run as [`finish`] does (smoothed with its seed).
pub fn race<S: Space>(
    planners: Vec<Box<dyn Planner<S>>>,
    job: &Job,
    observer: &mut impl Observer<S>,
) -> Run<S::State> {
    race_to_first_path(planners, job, observer).finish(job)
}

impl<S: Space> Won<S> {
    /// The winner's run finished as [`finish`] does, smoothed with its own seed, with the
    /// race's report; the planner stays (its trees, for a caller that draws them).
    pub fn finish(&self, job: &Job) -> Run<S::State> {
        let own = Job {
            seed: self.report.winner_seed,
            ..*job
        };
        let mut run = finish(self.planner.as_ref(), &own, self.outcome, self.time_s);
        run.race = Some(self.report);
        run
    }
}

/// [`race`] without the finish: the winner's planner, for a caller that keeps its trees.
pub fn race_to_first_path<S: Space>(
    planners: Vec<Box<dyn Planner<S>>>,
    job: &Job,
    observer: &mut impl Observer<S>,
) -> Won<S> {
    let started = Instant::now();
    let shared = Shared {
        best: AtomicU64::new(u64::MAX),
        halt: AtomicBool::new(false),
    };
    let limits = job.settings.limits();
    let mut finished = std::thread::scope(|scope| {
        let mut planners = planners.into_iter();
        let first = planners.next();
        let handles: Vec<_> = planners
            .enumerate()
            .map(|(k, mut planner)| {
                let shared = &shared;
                scope.spawn(move || {
                    let mut racer = Racer {
                        shared,
                        thread: k + 1,
                        found: None,
                    };
                    let outcome = planner.run(&limits, &mut racer);
                    (planner, outcome, racer.found)
                })
            })
            .collect();
        let mut all = Vec::new();
        if let Some(mut planner) = first {
            let mut racer = Racer {
                shared: &shared,
                thread: 0,
                found: None,
            };
            let mut both = |p: &dyn Planner<S>, e: &Expansion| {
                if observer.observe(p, e) == Control::Stop {
                    shared.halt.store(true, Ordering::SeqCst);
                    return Control::Stop;
                }
                racer.observe(p, e)
            };
            let outcome = planner.run(&limits, &mut both);
            all.push(Finished {
                planner,
                outcome,
                found: racer.found,
            });
        }
        for h in handles {
            // A thread that panicked (a bug) is a thread that did not win.
            if let Ok((planner, outcome, found)) = h.join() {
                all.push(Finished {
                    planner,
                    outcome,
                    found,
                });
            }
        }
        all
    });
    let time_s = started.elapsed().as_secs_f64();
    let expansions = finished.iter().map(|f| f.planner.expansions()).sum();
    let threads = finished.len();
    let winner = (0..threads)
        .min_by_key(|&k| finished[k].found.unwrap_or(u64::MAX))
        .unwrap_or(0);
    let thread = finished[winner].found.map_or(0, |k| (k & 0xFF) as usize);
    let w = finished.swap_remove(winner);
    // The winner is never stopped by the race (no key is below its own): its outcome is
    // that of a single run, or `Stopped` where the caller's observer stopped it.
    Won {
        planner: w.planner,
        outcome: w.outcome,
        time_s,
        report: RaceReport {
            threads,
            winner: thread,
            winner_seed: thread_seed(job.seed, thread),
            expansions,
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thread_zero_keeps_the_seed_and_the_others_differ() {
        assert_eq!(thread_seed(7, 0), 7);
        let seeds: Vec<u64> = (0..8).map(|k| thread_seed(7, k)).collect();
        for (i, a) in seeds.iter().enumerate() {
            for b in &seeds[i + 1..] {
                assert_ne!(a, b);
            }
        }
        // Neighbouring jobs do not share threads' seeds.
        assert_ne!(thread_seed(7, 1), thread_seed(8, 0));
        assert_ne!(thread_seed(7, 1), thread_seed(8, 1));
    }

    #[test]
    fn fewer_expansions_win_and_ties_go_to_the_lower_thread() {
        assert!(key(10, 3) < key(11, 0));
        assert!(key(10, 0) < key(10, 1));
    }
}
