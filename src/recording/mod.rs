//! Films of the planner at work (`flycrane view --record OUT.gif|OUT.mp4`): the schedule of
//! frames ([`Schedule`]: the tree growing at a steady number of expansions per frame, the
//! solution arriving before the end, then the path played back) and the encoders that write
//! the frames whole ([`gif::GifFilm`] through the `image` crate, [`ffmpeg::Mp4Film`] through
//! an `ffmpeg` process). Drawing the frames is the renderer's job; choosing them is the
//! caller's.

pub mod ffmpeg;
pub mod gif;

use std::path::{Path, PathBuf};

/// Why a film cannot be made.
#[derive(Debug, thiserror::Error)]
pub enum RecordError {
    /// Not `.gif` or `.mp4`.
    #[error("argument --record: {} has no film extension: use .gif or .mp4", path.display())]
    Extension {
        /// The path.
        path: PathBuf,
    },
    /// MP4 without ffmpeg.
    #[error(
        "argument --record: an .mp4 needs ffmpeg, which is not on PATH ({why}); install it (Debian and Ubuntu: apt-get install ffmpeg) or record a .gif"
    )]
    NoFfmpeg {
        /// What running it said.
        why: String,
    },
    /// ffmpeg failed.
    #[error("ffmpeg failed: {0}")]
    Ffmpeg(String),
    /// Encoding or writing failed.
    #[error("argument --record: cannot write {}: {why}", path.display())]
    Write {
        /// The film's path.
        path: PathBuf,
        /// Why.
        why: String,
    },
}

/// A film's container.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// An animated GIF, a palette per frame.
    Gif,
    /// H.264 in MP4, by ffmpeg.
    Mp4,
}

impl Format {
    /// The format `path`'s extension names.
    pub fn of(path: &Path) -> Result<Self, RecordError> {
        let ext = path
            .extension()
            .map(|e| e.to_string_lossy().to_ascii_lowercase());
        match ext.as_deref() {
            Some("gif") => Ok(Format::Gif),
            Some("mp4") => Ok(Format::Mp4),
            _ => Err(RecordError::Extension {
                path: path.to_path_buf(),
            }),
        }
    }
}

/// Where a film's frames go, in order.
pub trait Film {
    /// Adds the next frame (RGBA, the film's size).
    fn push(&mut self, frame: &image::RgbaImage) -> Result<(), RecordError>;
    /// Ends the film and puts the file in place; returns its size in bytes.
    fn finish(self: Box<Self>) -> Result<u64, RecordError>;
}

/// A film of `format` at `path`, `fps` frames a second.
pub fn open(
    format: Format,
    path: &Path,
    size: (u32, u32),
    fps: u32,
) -> Result<Box<dyn Film>, RecordError> {
    Ok(match format {
        Format::Gif => Box::new(gif::GifFilm::create(path, fps)?),
        Format::Mp4 => Box::new(ffmpeg::Mp4Film::start(path, size, fps)?),
    })
}

/// Which frames show what: the first `growth` frames the tree growing, `per_frame`
/// expansions more each (the last of them at the first solution), the rest the path played
/// back. Without a solution every frame is growth.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Schedule {
    /// Frames in all.
    pub frames: u32,
    /// Frames of growth.
    pub growth: u32,
    /// Expansions added per frame of growth.
    pub per_frame: u64,
}

/// The share of a film spent growing the tree, when there is a path to play back after.
const GROWTH_SHARE: f64 = 0.7;

impl Schedule {
    /// `frames` frames for a run that reaches its first path after `solved_at` expansions
    /// (`None`: it ends without one after `ended_at`).
    pub fn new(frames: u32, solved_at: Option<u64>, ended_at: u64) -> Self {
        let frames = frames.max(1);
        let (growth, x) = match solved_at {
            Some(x) if frames >= 2 => {
                let g = ((f64::from(frames) * GROWTH_SHARE).round() as u32).clamp(1, frames - 1);
                (g, x)
            }
            Some(x) => (1, x),
            None => (frames, ended_at),
        };
        Self {
            frames,
            growth,
            per_frame: x.div_ceil(u64::from(growth)).max(1),
        }
    }

    /// The expansions to have made by frame `k` (capped by the run's own end elsewhere).
    pub fn expansions_at(&self, k: u32) -> u64 {
        self.per_frame * u64::from(k.min(self.growth - 1) + 1)
    }

    /// Where along the path frame `k` of the playback is, 0..=1 (`None` in the growth).
    pub fn playback_at(&self, k: u32) -> Option<f64> {
        let played = k.checked_sub(self.growth)?;
        let span = self.frames - self.growth;
        Some(if span <= 1 {
            1.0
        } else {
            f64::from(played) / f64::from(span - 1)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_solution_arrives_before_the_playback() {
        let s = Schedule::new(150, Some(1000), 5000);
        assert_eq!((s.frames, s.growth), (150, 105));
        assert!(s.expansions_at(s.growth - 1) >= 1000);
        assert!(
            s.expansions_at(s.growth * 9 / 10) < 1000,
            "not too early either"
        );
        assert_eq!(s.playback_at(s.growth - 1), None);
        assert_eq!(s.playback_at(s.growth), Some(0.0));
        assert_eq!(s.playback_at(149), Some(1.0));
        let none = Schedule::new(16, None, 320);
        assert_eq!((none.growth, none.per_frame), (16, 20));
        assert_eq!(none.playback_at(15), None);
        assert_eq!(Schedule::new(1, Some(10), 10).growth, 1);
    }

    #[test]
    fn formats_come_from_the_extension() {
        assert_eq!(Format::of(Path::new("a/b.GIF")).unwrap(), Format::Gif);
        assert_eq!(Format::of(Path::new("b.mp4")).unwrap(), Format::Mp4);
        assert!(Format::of(Path::new("b.avi")).is_err());
        assert!(Format::of(Path::new("b")).is_err());
    }
}
