//! MP4 (H.264, yuv420p) by piping raw RGBA frames into an `ffmpeg` process, which writes a
//! temporary file beside the path, renamed into place once ffmpeg succeeds. Without ffmpeg
//! on PATH, [`available`] says so before any frame is drawn.

use super::{Film, RecordError};
use image::RgbaImage;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};

/// Whether `ffmpeg` runs; the error names the package.
pub fn available() -> Result<(), RecordError> {
    match Command::new("ffmpeg")
        .arg("-version")
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
    {
        Ok(s) if s.success() => Ok(()),
        Ok(s) => Err(RecordError::NoFfmpeg {
            why: format!("`ffmpeg -version` exited with {s}"),
        }),
        Err(e) => Err(RecordError::NoFfmpeg { why: e.to_string() }),
    }
}

/// An MP4 being written by ffmpeg.
pub struct Mp4Film {
    path: PathBuf,
    tmp: PathBuf,
    child: Child,
}

impl Mp4Film {
    /// Starts ffmpeg for a `size` film at `path`, `fps` frames a second.
    pub fn start(path: &Path, (w, h): (u32, u32), fps: u32) -> Result<Self, RecordError> {
        available()?;
        let name = path
            .file_name()
            .map_or_else(|| "film.mp4".into(), |n| n.to_string_lossy().into_owned());
        let tmp = path.with_file_name(format!(".flycrane-{}-{name}", std::process::id()));
        let child = Command::new("ffmpeg")
            .args(["-hide_banner", "-loglevel", "error", "-y", "-f", "rawvideo"])
            .args(["-pix_fmt", "rgba", "-s", &format!("{w}x{h}")])
            .args(["-framerate", &fps.to_string(), "-i", "-"])
            .args(["-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264"])
            .args([
                "-pix_fmt",
                "yuv420p",
                "-movflags",
                "+faststart",
                "-f",
                "mp4",
            ])
            .arg(&tmp)
            .stdin(Stdio::piped())
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .map_err(|e| RecordError::NoFfmpeg { why: e.to_string() })?;
        Ok(Self {
            path: path.to_path_buf(),
            tmp,
            child,
        })
    }
}

impl Film for Mp4Film {
    fn push(&mut self, frame: &RgbaImage) -> Result<(), RecordError> {
        let stdin = self
            .child
            .stdin
            .as_mut()
            .ok_or_else(|| RecordError::Ffmpeg("its input is closed".into()))?;
        stdin
            .write_all(frame.as_raw())
            .map_err(|e| RecordError::Ffmpeg(format!("it stopped reading frames: {e}")))
    }

    fn finish(mut self: Box<Self>) -> Result<u64, RecordError> {
        drop(self.child.stdin.take());
        let mut said = String::new();
        if let Some(mut e) = self.child.stderr.take() {
            let _ = std::io::Read::read_to_string(&mut e, &mut said);
        }
        let status = self
            .child
            .wait()
            .map_err(|e| RecordError::Ffmpeg(e.to_string()))?;
        if !status.success() {
            return Err(RecordError::Ffmpeg(format!("{status}: {}", said.trim())));
        }
        let fail = |e: std::io::Error| RecordError::Write {
            path: self.path.clone(),
            why: e.to_string(),
        };
        std::fs::rename(&self.tmp, &self.path).map_err(fail)?;
        std::fs::metadata(&self.path).map(|m| m.len()).map_err(fail)
    }
}

impl Drop for Mp4Film {
    fn drop(&mut self) {
        // An unfinished film (an error on the way) leaves nothing behind.
        if self.child.try_wait().ok().flatten().is_none() {
            let _ = self.child.kill();
            let _ = self.child.wait();
        }
        let _ = std::fs::remove_file(&self.tmp);
    }
}
