//! Animated GIF through the `image` crate's encoder: each frame whole, quantised to its own
//! palette (NeuQuant), looping. Written to a temporary file beside the path and renamed into
//! place at the end.

use super::{Film, RecordError};
use image::codecs::gif::{GifEncoder, Repeat};
use image::{Delay, Frame, RgbaImage};
use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};

/// NeuQuant's sampling (1 best and slowest, 30 fastest): 10 is the `gif` crate's default
/// trade of colour for time.
const SPEED: i32 = 10;

/// A GIF being written.
pub struct GifFilm {
    path: PathBuf,
    tmp: tempfile::NamedTempFile,
    encoder: GifEncoder<BufWriter<File>>,
    delay: Delay,
}

impl GifFilm {
    /// A film at `path`, `fps` frames a second.
    pub fn create(path: &Path, fps: u32) -> Result<Self, RecordError> {
        let fail = |e: &dyn std::fmt::Display| RecordError::Write {
            path: path.to_path_buf(),
            why: e.to_string(),
        };
        let dir = match path.parent() {
            Some(p) if !p.as_os_str().is_empty() => p,
            _ => Path::new("."),
        };
        // As readable as the PNG and JSON files (0644), not a temporary file's 0600.
        let tmp = crate::output::temporary(dir).map_err(|e| fail(&e))?;
        let file = tmp.reopen().map_err(|e| fail(&e))?;
        let mut encoder = GifEncoder::new_with_speed(BufWriter::new(file), SPEED);
        encoder.set_repeat(Repeat::Infinite).map_err(|e| fail(&e))?;
        Ok(Self {
            path: path.to_path_buf(),
            tmp,
            encoder,
            delay: Delay::from_numer_denom_ms(1000, fps.max(1)),
        })
    }

    fn fail(&self, e: &dyn std::fmt::Display) -> RecordError {
        RecordError::Write {
            path: self.path.clone(),
            why: e.to_string(),
        }
    }
}

impl Film for GifFilm {
    fn push(&mut self, frame: &RgbaImage) -> Result<(), RecordError> {
        self.encoder
            .encode_frame(Frame::from_parts(frame.clone(), 0, 0, self.delay))
            .map_err(|e| self.fail(&e))
    }

    fn finish(self: Box<Self>) -> Result<u64, RecordError> {
        let me = *self;
        let path = me.path.clone();
        let fail = |e: &dyn std::fmt::Display| RecordError::Write {
            path: path.clone(),
            why: e.to_string(),
        };
        // Dropping the encoder writes the GIF's trailer and flushes the file.
        drop(me.encoder);
        me.tmp.persist(&path).map_err(|e| fail(&e.error))?;
        Ok(std::fs::metadata(&path).map_err(|e| fail(&e))?.len())
    }
}
