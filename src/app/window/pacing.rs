//! The window's clock: when to draw the next frame ("planner first": while a planner runs,
//! wait a few times as long as the last frame took, so that drawing leaves the planner most
//! of the machine), the frames per second shown in the side panel, the playback's time step,
//! and the frame-time statistics of the exit line (the drawing's own time, apart from the
//! pacing, while planning and with every planner stopped).

use std::time::Duration;
use web_time::Instant;

/// The longest the window sleeps between frames while nothing happens (the planner's
/// reports after a step still show within this).
const IDLE_FRAME: Duration = Duration::from_millis(100);

/// With "planner first" on, while a planner runs the window waits this many times as long
/// as its last frame took before drawing the next, so that drawing (on a software renderer,
/// all the cores for a while) takes at most a sixth of the time and the planner keeps its
/// speed; on a GPU, where a frame costs a few milliseconds, the wait stays under a frame.
const PLANNER_FIRST_WAIT: u32 = 5;

/// Median frame times, ms (the drawing's own time, not the pacing between frames).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FrameTimes {
    /// While a planner was expanding.
    pub planning: Option<f64>,
    /// With every planner stopped (solved, paused or at a limit).
    pub stopped: Option<f64>,
}

fn median_ms(times: &mut [Duration]) -> Option<f64> {
    times.sort();
    times.get(times.len() / 2).map(|t| t.as_secs_f64() * 1e3)
}

/// What a frame tells the clock about itself.
pub(super) struct FrameDone {
    /// How long it took to draw.
    pub(super) took: Duration,
    /// A planner was expanding.
    pub(super) planning: bool,
    /// Something moves (a planner, a playback, egui's animation, a smoke test's frame
    /// count): the next frame comes without the idle sleep.
    pub(super) busy: bool,
    /// The side panel's "planner first" is on.
    pub(super) planner_first: bool,
}

/// When frames are drawn, and how long they took.
pub(super) struct Pacing {
    /// When the window came up.
    started: Option<Instant>,
    /// Start and frame count of the current frames-per-second measurement.
    fps_window: (Instant, u64),
    next_frame: Instant,
    previous_frame: Instant,
    /// How long each frame took to draw, while planning and not.
    frame_times: [Vec<Duration>; 2],
}

impl Pacing {
    /// A clock that has not started.
    pub(super) fn new() -> Self {
        let now = Instant::now();
        Self {
            started: None,
            fps_window: (now, 0),
            next_frame: now,
            previous_frame: now,
            frame_times: [Vec::new(), Vec::new()],
        }
    }

    /// The window is up: the session and the frames-per-second measurement start now.
    pub(super) fn start(&mut self) {
        self.started = Some(Instant::now());
        self.fps_window = (Instant::now(), 0);
    }

    /// Seconds since the previous frame began (how far a playback moves); this frame begins.
    pub(super) fn playback_step(&mut self) -> f64 {
        let now = Instant::now();
        let dt = now.duration_since(self.previous_frame).as_secs_f64();
        self.previous_frame = now;
        dt
    }

    /// The frames per second over about the last second, once a second has passed since the
    /// last measurement (`frames`: presented so far).
    pub(super) fn frames_per_s(&mut self, frames: u64) -> Option<f64> {
        let (since, count) = self.fps_window;
        let seconds = since.elapsed().as_secs_f64();
        if seconds < 1.0 {
            return None;
        }
        self.fps_window = (Instant::now(), frames);
        Some((frames - count) as f64 / seconds)
    }

    /// Records a frame's time and schedules the next: at once when busy (after the planner's
    /// share of time while planning with "planner first"), else after the idle sleep.
    pub(super) fn frame_done(&mut self, frame: FrameDone) {
        self.frame_times[usize::from(!frame.planning)].push(frame.took);
        let wait = if frame.planner_first && frame.planning {
            frame.took * PLANNER_FIRST_WAIT
        } else {
            Duration::ZERO
        };
        self.next_frame = Instant::now()
            + if frame.busy {
                wait
            } else {
                IDLE_FRAME.max(wait)
            };
    }

    /// When the next frame is due.
    pub(super) fn next_frame(&self) -> Instant {
        self.next_frame
    }

    /// `frames` per second of the whole session (0 before it started).
    pub(super) fn session_frames_per_s(&self, frames: u64) -> f64 {
        let seconds = self.started.map_or(0.0, |t| t.elapsed().as_secs_f64());
        if seconds > 0.0 {
            frames as f64 / seconds
        } else {
            0.0
        }
    }

    /// The median frame times so far.
    pub(super) fn medians(&mut self) -> FrameTimes {
        let [planning, stopped] = &mut self.frame_times;
        FrameTimes {
            planning: median_ms(planning),
            stopped: median_ms(stopped),
        }
    }
}
