//! The robots' trajectories in uploads that fit a Crazyflie's trajectory memory (4 KB in a
//! Crazyflie 2.x: 31 pieces in cflib's `Poly4D` format, 90 in the compressed one).
//!
//! It owns the formats' sizes ([`Format`]), the memory an upload must fit ([`Memory`], the
//! error where not even one piece does), and the split of the three trajectories into
//! uploads ([`split`]): the pieces fitted as [`polynomial::fit`] makes them, in uploads of at
//! most the memory's pieces, all robots' uploads ending at the same instant (one start
//! command for the three at each hand-over). An upload ends where the next begins, at a join
//! of pieces, so the trajectory goes on twice differentiably across it; where the robots are
//! still moving there, the hand-over state (each robot's position, velocity and acceleration)
//! is part of the [`Upload`], for the files to say. No I/O.

use super::compressed::{self, OutOfRange, Segment};
use super::polynomial::{self, Piece, State};
use super::trajectory::Sample;
use super::yaw::YawMode;
use crate::model::Vec3;

/// cflib's `Poly4D`: eight `f32` coefficients in each of x, y, z and yaw, and the duration.
pub const POLY4D_BYTES: usize = (4 * 8 + 1) * 4;
/// A Crazyflie 2.x's trajectory memory, bytes.
pub const DEFAULT_MEMORY: usize = 4096;
/// Below this speed a robot is at rest, m/s.
pub const REST_SPEED: f64 = 1e-3;

/// How the pieces are stored in the trajectory memory.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// cflib's `Poly4D`: every coefficient a 32-bit float, [`POLY4D_BYTES`] a piece.
    Poly4d,
    /// cflib's `CompressedStart` and `CompressedSegment` ([`compressed`]), the yaw constant.
    Compressed,
    /// The same with the yaw a curve of its own (14 bytes more a piece).
    CompressedYaw,
}

impl Format {
    /// The name on the command line and in the files.
    pub fn name(self) -> &'static str {
        match self {
            Self::Poly4d => "poly4d",
            Self::Compressed | Self::CompressedYaw => "compressed",
        }
    }

    /// The compressed format holding a yaw that turns where `turns` (poly4d holds any).
    pub fn with_yaw(self, turns: bool) -> Self {
        match self {
            Self::Compressed | Self::CompressedYaw if turns => Self::CompressedYaw,
            Self::Compressed | Self::CompressedYaw => Self::Compressed,
            Self::Poly4d => Self::Poly4d,
        }
    }

    /// How the yaw is stored: `curve` (poly4d, or compressed with its own curve) or
    /// `constant`.
    pub fn yaw_stored(self) -> &'static str {
        match self {
            Self::Compressed => "constant",
            Self::Poly4d | Self::CompressedYaw => "curve",
        }
    }

    /// Bytes before the first piece.
    pub fn header_bytes(self) -> usize {
        match self {
            Self::Poly4d => 0,
            Self::Compressed | Self::CompressedYaw => compressed::START_BYTES,
        }
    }

    /// Bytes a piece.
    pub fn piece_bytes(self) -> usize {
        match self {
            Self::Poly4d => POLY4D_BYTES,
            Self::Compressed => compressed::PIECE_BYTES,
            Self::CompressedYaw => compressed::PIECE_BYTES + compressed::YAW_BYTES,
        }
    }

    /// The bytes of an upload of `pieces` pieces.
    pub fn bytes(self, pieces: usize) -> usize {
        self.header_bytes() + pieces * self.piece_bytes()
    }

    /// How far the format's rounding may move a position, m (left out of the fit's
    /// tolerance).
    pub fn rounding(self) -> f64 {
        match self {
            Self::Poly4d => 0.0,
            Self::Compressed | Self::CompressedYaw => compressed::ROUNDING,
        }
    }
}

/// Why the trajectories cannot be uploaded.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum UploadError {
    /// The memory holds not even one piece.
    #[error(
        "a trajectory memory of {bytes} bytes holds no piece in the {} format (one takes {}, \
         at least {} bytes in all)",
        format.name(),
        format.piece_bytes(),
        format.bytes(1)
    )]
    MemoryTooSmall {
        /// The memory, bytes.
        bytes: usize,
        /// The format.
        format: Format,
    },
    /// The tolerance is finer than the format's rounding.
    #[error(
        "a tolerance of {tolerance} m is finer than the {} format's rounding to whole \
         millimetres (up to {:.5} m); give more than that",
        format.name(),
        format.rounding()
    )]
    ToleranceTooFine {
        /// The tolerance, m.
        tolerance: f64,
        /// The format.
        format: Format,
    },
    /// A yaw that turns, which the compressed pieces here do not store.
    #[error(
        "the compressed format's pieces here hold a constant yaw, and robot {robot}'s turns \
         (store it as a curve: Format::CompressedYaw)"
    )]
    YawTurns {
        /// The robot, from 1.
        robot: usize,
    },
    /// A number the compressed format cannot hold.
    #[error("robot {robot}: {source}")]
    OutOfRange {
        /// The robot, from 1.
        robot: usize,
        /// What does not fit.
        source: OutOfRange,
    },
}

/// The trajectory memory an upload must fit.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Memory {
    /// Its size, bytes.
    pub bytes: usize,
    /// The format of its pieces.
    pub format: Format,
}

impl Memory {
    /// A memory of `bytes` bytes in `format`: an error where it holds no piece.
    pub fn new(bytes: usize, format: Format) -> Result<Self, UploadError> {
        let memory = Self { bytes, format };
        if memory.capacity() == 0 {
            return Err(UploadError::MemoryTooSmall { bytes, format });
        }
        Ok(memory)
    }

    /// The most pieces one upload holds.
    pub fn capacity(&self) -> usize {
        self.bytes.saturating_sub(self.format.header_bytes()) / self.format.piece_bytes()
    }
}

/// One upload: every robot's pieces over the same stretch of time.
#[derive(Clone, Debug, PartialEq)]
pub struct Upload {
    /// From and to, s (times of the flight).
    pub t: (f64, f64),
    /// Each robot's pieces, as fitted.
    pub pieces: Vec<Vec<Piece>>,
    /// Each robot's pieces as the compressed format stores them (empty in `Poly4d`).
    pub segments: Vec<Vec<Segment>>,
    /// Each robot's position, velocity and acceleration at the start (the hand-over from the
    /// upload before, or the flight's start).
    pub start: Vec<[Vec3; 3]>,
    /// The same at the end.
    pub end: Vec<[Vec3; 3]>,
    /// The format.
    pub format: Format,
}

impl Upload {
    /// The bytes of robot `k`'s upload (every robot's are the same size where their pieces
    /// are as many).
    pub fn bytes(&self, k: usize) -> usize {
        self.format.bytes(self.pieces[k].len())
    }

    /// The pieces a Crazyflie flies from robot `k`'s upload: the fitted ones, or those the
    /// compressed numbers make.
    pub fn flown(&self, k: usize) -> Vec<Piece> {
        match self.format {
            Format::Poly4d => self.pieces[k].clone(),
            Format::Compressed | Format::CompressedYaw => {
                self.segments[k].iter().map(Segment::piece).collect()
            }
        }
    }

    /// Whether every robot is at rest at the start (speed below [`REST_SPEED`]).
    pub fn starts_at_rest(&self) -> bool {
        self.start.iter().all(|s| s[1].norm() < REST_SPEED)
    }

    /// Whether every robot is at rest at the end.
    pub fn ends_at_rest(&self) -> bool {
        self.end.iter().all(|s| s[1].norm() < REST_SPEED)
    }

    /// Robot `k`'s upload as a CSV: `uav_trajectories`' in `Poly4d`
    /// ([`polynomial::csv_header`]), the control points in `Compressed`
    /// ([`compressed::csv_header`]).
    pub fn csv(&self, k: usize) -> String {
        let (header, rows): (String, Vec<String>) = match self.format {
            Format::Poly4d => (
                polynomial::csv_header(),
                self.pieces[k].iter().map(polynomial::csv_row).collect(),
            ),
            Format::Compressed | Format::CompressedYaw => (
                compressed::csv_header(),
                self.segments[k].iter().map(compressed::csv_row).collect(),
            ),
        };
        let mut out = header;
        out.push('\n');
        for row in rows {
            out.push_str(&row);
            out.push('\n');
        }
        out
    }
}

/// The tolerance the pieces are fitted to where the flown ones must keep within `tolerance`
/// in `format`: less its rounding; an error where nothing is left.
pub fn fit_tolerance(tolerance: f64, format: Format) -> Result<f64, UploadError> {
    let left = tolerance - format.rounding();
    if left > 0.0 {
        Ok(left)
    } else {
        Err(UploadError::ToleranceTooFine { tolerance, format })
    }
}

/// Each robot's trajectory in `samples` (in the frame its files are written in), its yaw
/// as `yaw` makes it ([`super::yaw::track`]): its states for [`split`].
pub fn robot_states(samples: &[Sample], yaw: YawMode) -> Vec<Vec<State>> {
    let times: Vec<f64> = samples.iter().map(|s| s.t).collect();
    (0..3)
        .map(|k| {
            let velocities: Vec<Vec3> = samples.iter().map(|s| s.robots[k][1]).collect();
            let yaws = super::yaw::track(yaw, &times, &velocities);
            samples
                .iter()
                .zip(yaws)
                .map(|(s, y)| (s.t, s.robots[k][0], s.robots[k][1], s.robots[k][2], y))
                .collect()
        })
        .collect()
}

/// Robot `k`'s (from 0) file for upload `j` (from 0): `robot1_upload1.csv`, ….
pub fn file_name(k: usize, j: usize) -> String {
    format!("robot{}_upload{}.csv", k + 1, j + 1)
}

/// `uploads.json`: the format and memory, and for each upload its times, whether the robots
/// are at rest at its ends, and for each robot its file, pieces, bytes, state at both ends
/// (the hand-over) and how far its flown pieces stray from `robots`' samples.
pub fn report_json(
    uploads: &[Upload],
    memory: &Memory,
    tolerance: f64,
    robots: &[Vec<State>],
) -> serde_json::Value {
    let v3 = |v: &Vec3| [v.x, v.y, v.z];
    let state = |s: &[Vec3; 3]| {
        serde_json::json!({
            "position": v3(&s[0]), "velocity": v3(&s[1]), "acceleration": v3(&s[2]),
        })
    };
    let items: Vec<serde_json::Value> = uploads
        .iter()
        .enumerate()
        .map(|(j, u)| {
            let per_robot: Vec<serde_json::Value> = (0..u.pieces.len())
                .map(|k| {
                    let inside: Vec<State> = robots[k]
                        .iter()
                        .filter(|s| s.0 >= u.t.0 && s.0 <= u.t.1)
                        .copied()
                        .collect();
                    serde_json::json!({
                        "robot": k + 1,
                        "file": file_name(k, j),
                        "pieces": u.pieces[k].len(),
                        "bytes": u.bytes(k),
                        "start": state(&u.start[k]),
                        "end": state(&u.end[k]),
                        "max_error_m": polynomial::max_error(&u.flown(k), &inside),
                        "max_yaw_error_deg":
                            polynomial::max_errors(&u.flown(k), &inside).1.to_degrees(),
                    })
                })
                .collect();
            serde_json::json!({
                "upload": j + 1,
                "t": [u.t.0, u.t.1],
                "starts_at_rest": u.starts_at_rest(),
                "ends_at_rest": u.ends_at_rest(),
                "robots": per_robot,
            })
        })
        .collect();
    serde_json::json!({
        "format": memory.format.name(),
        "yaw_stored": memory.format.yaw_stored(),
        "memory_bytes": memory.bytes,
        "capacity_pieces": memory.capacity(),
        "tolerance_m": tolerance,
        "rest_speed_m_s": REST_SPEED,
        "boundary": "each upload starts where the one before ends, at the same instant for \
            every robot and at a join of its pieces (position, velocity and acceleration go on \
            unbroken); starts_at_rest and ends_at_rest say whether every robot is at rest \
            there, start and end give each robot's hand-over state",
        "uploads": items,
    })
}

/// The line `fly` prints: each robot's uploads and pieces, and where they hand over.
pub fn summary(uploads: &[Upload], memory: &Memory) -> String {
    let robots = uploads.first().map_or(0, |u| u.pieces.len());
    let per_robot: Vec<String> = (0..robots)
        .map(|k| {
            let counts: Vec<String> = uploads
                .iter()
                .map(|u| u.pieces[k].len().to_string())
                .collect();
            let n = uploads.len();
            format!(
                "robot {}: {n} upload{} ({} pieces)",
                k + 1,
                if n == 1 { "" } else { "s" },
                counts.join("+")
            )
        })
        .collect();
    let mut out = format!(
        "uploads ({}, {} bytes: at most {} pieces each): {}",
        memory.format.name(),
        memory.bytes,
        memory.capacity(),
        per_robot.join(", ")
    );
    if let Some(h) = hand_overs(uploads) {
        out.push_str(&format!("; {h}"));
    }
    out
}

/// Where the uploads hand over, or `None` where there is one upload.
fn hand_overs(uploads: &[Upload]) -> Option<String> {
    if uploads.len() < 2 {
        return None;
    }
    let at: Vec<String> = uploads[1..]
        .iter()
        .map(|u| {
            let rest = if u.starts_at_rest() { " (at rest)" } else { "" };
            format!("{:.3} s{rest}", u.t.0)
        })
        .collect();
    let moving = uploads[1..].iter().any(|u| !u.starts_at_rest());
    Some(format!(
        "the next upload takes over at {}{} (uploads.json gives each robot's state there)",
        at.join(", "),
        if moving {
            " with the robots moving"
        } else {
            ""
        }
    ))
}

/// The warning where the trajectories need more than one upload.
pub fn warning(uploads: &[Upload], memory: &Memory) -> Option<String> {
    let h = hand_overs(uploads)?;
    let mut out = format!(
        "the robots' trajectories need {} uploads each (at most {} {} pieces in {} bytes); {h}",
        uploads.len(),
        memory.capacity(),
        memory.format.name(),
        memory.bytes
    );
    if memory.format == Format::Poly4d {
        let turns = uploads
            .iter()
            .flat_map(|u| u.pieces.iter().flatten())
            .any(|p| p.coefficients[3][1..].iter().any(|c| *c != 0.0));
        let compressed = Memory {
            bytes: memory.bytes,
            format: Format::Compressed.with_yaw(turns),
        };
        out.push_str(&format!(
            "; --upload-format compressed holds {} pieces in the same memory",
            compressed.capacity()
        ));
    }
    Some(out)
}

/// Each robot's trajectory (`robots[k]`, all sampled at the same times) in uploads of at
/// most `memory`'s pieces, every piece within `tolerance` m of the samples inside it (the
/// format's rounding included): the uploads in time order, their pieces played one after
/// the other reproducing the whole trajectory. Each upload takes as many pieces as the
/// robot that needs the most in it allows; the others end with it.
pub fn split(
    robots: &[Vec<State>],
    tolerance: f64,
    memory: &Memory,
) -> Result<Vec<Upload>, UploadError> {
    let fitted_to = fit_tolerance(tolerance, memory.format)?;
    let n = memory.capacity();
    let len = robots.iter().map(Vec::len).min().unwrap_or(0);
    let mut uploads = Vec::new();
    if len < 2 {
        return Ok(uploads);
    }
    if memory.format == Format::Compressed {
        for (k, r) in robots.iter().enumerate() {
            if r.iter().any(|s| s.4 != r[0].4) {
                return Err(UploadError::YawTurns { robot: k + 1 });
            }
        }
    }
    let last = len - 1;
    let mut a = 0;
    while a < last {
        // The farthest each robot gets in n pieces; all end at the nearest of those, and a
        // robot whose pieces refitted up to there are more than n ends them sooner.
        let mut b = robots
            .iter()
            .map(|r| a + polynomial::fit_prefix(&r[a..=last], fitted_to, n).1)
            .min()
            .unwrap_or(last);
        let pieces = loop {
            let fits: Vec<(Vec<Piece>, usize)> = robots
                .iter()
                .map(|r| polynomial::fit_prefix(&r[a..=b], fitted_to, n))
                .collect();
            match fits.iter().map(|f| a + f.1).min() {
                Some(end) if end < b => b = end,
                _ => break fits.into_iter().map(|f| f.0).collect::<Vec<_>>(),
            }
        };
        let state = |k: usize, i: usize| [robots[k][i].1, robots[k][i].2, robots[k][i].3];
        let segments = match memory.format {
            Format::Poly4d => Vec::new(),
            Format::Compressed | Format::CompressedYaw => pieces
                .iter()
                .enumerate()
                .map(|(k, p)| {
                    let curve = memory.format == Format::CompressedYaw;
                    compressed::encode(p, robots[k][a].0, curve).map_err(|source| {
                        UploadError::OutOfRange {
                            robot: k + 1,
                            source,
                        }
                    })
                })
                .collect::<Result<_, _>>()?,
        };
        uploads.push(Upload {
            t: (robots[0][a].0, robots[0][b].0),
            start: (0..robots.len()).map(|k| state(k, a)).collect(),
            end: (0..robots.len()).map(|k| state(k, b)).collect(),
            pieces,
            segments,
            format: memory.format,
        });
        a = b;
    }
    Ok(uploads)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A wiggle of `period` s, `seconds` long, at 1 kHz; robot `k` a little out of phase.
    fn wiggle(seconds: f64, period: f64, k: usize) -> Vec<State> {
        let w = std::f64::consts::TAU / period;
        let n = (seconds * 1000.0) as usize;
        (0..=n)
            .map(|i| {
                let t = i as f64 / 1000.0;
                let phase = w * t + 0.3 * k as f64;
                (
                    t,
                    Vec3::new(phase.sin(), 0.5 * phase.cos(), 1.0 + 0.1 * t),
                    Vec3::new(w * phase.cos(), -0.5 * w * phase.sin(), 0.1),
                    Vec3::new(-w * w * phase.sin(), -0.5 * w * w * phase.cos(), 0.0),
                    [0.0; 3],
                )
            })
            .collect()
    }

    #[test]
    fn the_sizes_are_cflibs() {
        assert_eq!(POLY4D_BYTES, 132);
        let m = Memory::new(DEFAULT_MEMORY, Format::Poly4d).unwrap();
        assert_eq!(m.capacity(), 31);
        let c = Memory::new(DEFAULT_MEMORY, Format::Compressed).unwrap();
        assert_eq!(c.capacity(), 90);
        assert_eq!(Format::Compressed.bytes(90), 4058);
        let y = Memory::new(DEFAULT_MEMORY, Format::CompressedYaw).unwrap();
        assert_eq!(
            (y.capacity(), Format::CompressedYaw.piece_bytes()),
            (69, 59)
        );
        assert_eq!(Format::Compressed.with_yaw(true), Format::CompressedYaw);
        assert_eq!(Format::Poly4d.with_yaw(true), Format::Poly4d);
        assert!(matches!(
            Memory::new(131, Format::Poly4d),
            Err(UploadError::MemoryTooSmall { bytes: 131, .. })
        ));
        let e = Memory::new(52, Format::Compressed).unwrap_err().to_string();
        assert!(e.contains("52 bytes") && e.contains("at least 53"), "{e}");
    }

    #[test]
    fn uploads_end_together_and_hand_over_where_the_last_ended() {
        let robots: Vec<Vec<State>> = (0..3).map(|k| wiggle(20.0, 2.0, k)).collect();
        for format in [Format::Poly4d, Format::Compressed, Format::CompressedYaw] {
            let memory = Memory::new(format.bytes(8), format).unwrap();
            let uploads = split(&robots, 2e-3, &memory).unwrap();
            assert!(uploads.len() > 1, "{format:?}");
            for (k, r) in robots.iter().enumerate() {
                let all: Vec<Piece> = uploads.iter().flat_map(|u| u.flown(k)).collect();
                assert!(
                    polynomial::max_error(&all, r) <= 2e-3,
                    "{format:?} robot {k}"
                );
            }
            for w in uploads.windows(2) {
                assert_eq!(w[0].t.1, w[1].t.0);
                assert_eq!(w[0].end, w[1].start);
                assert!(!w[0].ends_at_rest());
            }
            for u in &uploads {
                assert!(u.pieces.iter().all(|p| !p.is_empty() && p.len() <= 8));
                assert!((0..3).all(|k| u.bytes(k) <= memory.bytes));
            }
        }
        let e = split(
            &robots,
            5e-4,
            &Memory::new(4096, Format::Compressed).unwrap(),
        );
        assert!(matches!(e, Err(UploadError::ToleranceTooFine { .. })));
    }
}
