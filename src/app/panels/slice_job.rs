//! One cost slice being computed for the slice panel, without the UI ever waiting for it: on
//! a background thread where threads exist, or — where they do not (the browser's
//! wasm32, where a thread cannot be spawned) — a few rows at a time on the UI's own thread,
//! within a budget of milliseconds each time the panel is drawn.

use crate::cost_slice::{CostSlice, SliceError, SliceRequest};
use crate::model::Configuration;
use crate::spaces::FlyCraneSpace;
use std::sync::Arc;
use std::sync::mpsc::{self, Receiver, TryRecvError};
use std::time::Duration;
use web_time::Instant;

/// Why a slice job has no slice.
#[derive(Debug, thiserror::Error)]
pub(super) enum JobError {
    /// The request was refused, or a cell failed.
    #[error(transparent)]
    Slice(#[from] SliceError),
    /// Its thread ended without an answer.
    #[error("the slice computation failed")]
    Failed,
    /// Its result was taken before.
    #[error("the slice was already taken")]
    Taken,
}

/// How a computation stands.
pub(super) enum Progress {
    /// Not finished yet.
    Running,
    /// Finished: the slice, or why there is none.
    Done(Result<CostSlice, JobError>),
}

/// A slice being computed.
pub(super) enum SliceJob {
    /// On a thread of its own.
    Thread(Receiver<Result<CostSlice, SliceError>>),
    /// Row by row between frames; `next` is the first row not computed yet.
    Rows {
        space: Arc<FlyCraneSpace>,
        slice: CostSlice,
        next: usize,
    },
    /// Refused before any cell was computed.
    Refused(Option<SliceError>),
}

impl SliceJob {
    /// Starts the slice of `request` through `q`: on a thread, or in rows between frames
    /// where no thread can be had.
    pub(super) fn start(
        space: &Arc<FlyCraneSpace>,
        q: Configuration,
        request: SliceRequest,
    ) -> Self {
        let (tx, results) = mpsc::channel();
        let worker = Arc::clone(space);
        let spawned = std::thread::Builder::new()
            .name("flycrane-slice".into())
            .spawn(move || {
                let _ = tx.send(CostSlice::compute(worker.validator(), &q, request));
            });
        match spawned {
            Ok(_) => Self::Thread(results),
            Err(_) => Self::in_rows(space, q, request),
        }
    }

    /// The slice of `request` through `q`, to be computed a few rows at each
    /// [`Self::poll`].
    pub(super) fn in_rows(
        space: &Arc<FlyCraneSpace>,
        q: Configuration,
        request: SliceRequest,
    ) -> Self {
        match CostSlice::unfilled(space.validator(), &q, request) {
            Ok(slice) => Self::Rows {
                space: Arc::clone(space),
                slice,
                next: 0,
            },
            Err(e) => Self::Refused(Some(e)),
        }
    }

    /// True when giving the job up wastes nothing already spent on another thread (a job in
    /// rows is only computed while polled).
    pub(super) fn stops_when_dropped(&self) -> bool {
        !matches!(self, Self::Thread(_))
    }

    /// Where the job stands; a job in rows first computes rows for up to `budget` (one row
    /// at least).
    pub(super) fn poll(&mut self, budget: Duration) -> Progress {
        match self {
            Self::Thread(results) => match results.try_recv() {
                Ok(result) => Progress::Done(result.map_err(JobError::from)),
                Err(TryRecvError::Empty) => Progress::Running,
                Err(TryRecvError::Disconnected) => Progress::Done(Err(JobError::Failed)),
            },
            Self::Rows { space, slice, next } => {
                let rows = slice.resolution()[1];
                let started = Instant::now();
                while *next < rows {
                    slice.fill_rows(space.validator(), *next..*next + 1);
                    *next += 1;
                    if started.elapsed() >= budget {
                        break;
                    }
                }
                if *next < rows {
                    return Progress::Running;
                }
                match std::mem::replace(self, Self::Refused(None)) {
                    Self::Rows { slice, .. } => Progress::Done(Ok(slice)),
                    _ => Progress::Running,
                }
            }
            Self::Refused(why) => match why.take() {
                Some(e) => Progress::Done(Err(e.into())),
                None => Progress::Done(Err(JobError::Taken)),
            },
        }
    }
}
