//! Crazyflie's compressed trajectory format (the firmware's `piecewise_compressed`, cflib's
//! `CompressedStart` and `CompressedSegment`): a start point, then each piece as its duration
//! in whole milliseconds and the control points of its Bézier curve in whole millimetres,
//! each a signed 16-bit integer; the first control point of a piece is the last of the one
//! before, so it is not stored.
//!
//! It owns the conversion of a [`Piece`] to its 7th-degree Bézier control points and back,
//! their rounding, and the pieces a Crazyflie flies from the rounded numbers (so that the
//! error of the rounding is measured, not assumed). Every piece is stored in full (format
//! `11`) in x, y and z: 3 bytes of header and 3 × 7 × 2 bytes of control points, 45 bytes a
//! piece, after the start's 8; yaw (in tenths of a degree) either constant (format `00`: the
//! start's, a fixed `--yaw`) or a curve in full as well (`11`, 14 bytes more: 59 a piece).

use super::polynomial::Piece;
use crate::model::Vec3;

/// The start point's bytes: x, y, z (mm) and yaw (0.1°), each an `i16`.
pub const START_BYTES: usize = 8;
/// One piece's bytes: the header (the four axes' formats, the duration) and seven control
/// points in each of x, y and z.
pub const PIECE_BYTES: usize = 3 + 3 * 7 * 2;
/// The farthest the rounding to whole millimetres moves a position, m: half a millimetre
/// in each axis (the Bézier curve is a weighted mean of its control points).
pub const ROUNDING: f64 = 0.5e-3 * 1.732_050_807_568_877_2;
/// A yaw curve's seven control points, bytes.
pub const YAW_BYTES: usize = 7 * 2;
/// The farthest the rounding to tenths of a degree moves a yaw, rad (0.05°).
pub const YAW_ROUNDING: f64 = 0.05 * std::f64::consts::PI / 180.0;

/// One piece as stored: its duration and the eight control points of x, y and z (the first
/// the previous piece's last, or the start point).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Segment {
    /// Duration, ms.
    pub duration_ms: u16,
    /// `[x, y, z]`, each control points 0 … 7, mm; then the yaw's, tenths of a degree (all
    /// the start's where it is constant).
    pub points: [[i16; 8]; 4],
    /// Whether the yaw is stored as a curve (else constant, the start's).
    pub yaw_curve: bool,
}

/// A number that does not fit the format: an axis beyond ±32.767 m, a yaw beyond ±3276.7°,
/// or a piece longer than 32.767 s.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
#[error(
    "{what} {value} {unit} does not fit the compressed format's 16 bits (at most {max} {unit})"
)]
pub struct OutOfRange {
    /// What it is: "x", "y", "z", "yaw" or "duration".
    pub what: &'static str,
    /// The value, m or s.
    pub value: f64,
    /// Its unit.
    pub unit: &'static str,
    /// The most the format holds, in that unit.
    pub max: f64,
}

/// `C(n, k)`.
fn choose(n: usize, k: usize) -> f64 {
    (0..k).fold(1.0, |acc, j| acc * (n - j) as f64 / (j + 1) as f64)
}

fn rounded(value: f64, what: &'static str) -> Result<i16, OutOfRange> {
    // Millimetres of metres (and milliseconds of seconds); tenths of a degree of degrees.
    let (per_unit, unit) = match what {
        "duration" => (1000.0, "s"),
        "yaw" => (10.0, "°"),
        _ => (1000.0, "m"),
    };
    let q = (value * per_unit).round();
    if q.abs() > f64::from(i16::MAX) || !q.is_finite() {
        return Err(OutOfRange {
            what,
            value,
            unit,
            max: f64::from(i16::MAX) / per_unit,
        });
    }
    Ok(q as i16)
}

/// The Bézier control points of `c` (power basis, in the piece's own time) over `duration`.
fn bezier(c: &[f64; 8], duration: f64) -> [f64; 8] {
    // In u = τ / T: a_k = c_k T^k; the Bézier points b_i = Σ_{k≤i} C(i,k)/C(7,k) a_k.
    let a: Vec<f64> = (0..8).map(|k| c[k] * duration.powi(k as i32)).collect();
    std::array::from_fn(|i| (0..=i).map(|k| choose(i, k) / choose(7, k) * a[k]).sum())
}

/// The power basis of Bézier control points `b` over `duration`.
fn power(b: &[f64; 8], duration: f64) -> [f64; 8] {
    std::array::from_fn(|k| {
        // a_k = C(7,k) Σ_{i≤k} (−1)^{k−i} C(k,i) b_i, and c_k = a_k / T^k.
        let a: f64 = (0..=k)
            .map(|i| {
                let sign = if (k - i) % 2 == 0 { 1.0 } else { -1.0 };
                sign * choose(k, i) * b[i]
            })
            .sum::<f64>()
            * choose(7, k);
        a / duration.powi(k as i32)
    })
}

/// `pieces`, played one after the other from `t0` s, as stored: the segments, the first's
/// control point 0 the start point. Each duration is the difference of the pieces' rounded
/// start and end times, so the rounding does not add up along the trajectory. With
/// `yaw_curve`, the yaw is a curve of its own (in tenths of a degree); else it is the first
/// piece's, constant (wrapped to ±180°).
pub fn encode(pieces: &[Piece], t0: f64, yaw_curve: bool) -> Result<Vec<Segment>, OutOfRange> {
    let mut out: Vec<Segment> = Vec::with_capacity(pieces.len());
    let mut t = t0;
    let first_yaw = crate::model::tilt_torsion::wrap_angle(
        pieces.first().map_or(0.0, |p| p.coefficients[3][0]),
    );
    let constant = rounded(first_yaw.to_degrees(), "yaw")?;
    for piece in pieces {
        let (start_ms, end_ms) = (
            (t * 1000.0).round(),
            ((t + piece.duration) * 1000.0).round(),
        );
        t += piece.duration;
        let ms = (end_ms - start_ms).max(1.0);
        if ms > f64::from(i16::MAX) {
            return Err(OutOfRange {
                what: "duration",
                value: piece.duration,
                unit: "s",
                max: 32.767,
            });
        }
        let mut points = [[0i16; 8]; 4];
        for (d, axis) in points.iter_mut().enumerate() {
            let what = ["x", "y", "z", "yaw"][d];
            if d == 3 && !yaw_curve {
                *axis = [constant; 8];
                continue;
            }
            // The yaw's radians in degrees.
            let scale = if d == 3 {
                180.0 / std::f64::consts::PI
            } else {
                1.0
            };
            for (p, b) in axis
                .iter_mut()
                .zip(bezier(&piece.coefficients[d], piece.duration))
            {
                *p = rounded(b * scale, what)?;
            }
            match out.last() {
                Some(before) => axis[0] = before.points[d][7],
                None if d == 3 => axis[0] = constant,
                None => {}
            }
        }
        out.push(Segment {
            duration_ms: ms as u16,
            points,
            yaw_curve,
        });
    }
    Ok(out)
}

impl Segment {
    /// The piece a Crazyflie flies from this segment: the power-basis polynomials of its
    /// rounded control points over its rounded duration.
    pub fn piece(&self) -> Piece {
        let t = f64::from(self.duration_ms) / 1000.0;
        let coefficients = std::array::from_fn(|d| {
            let unit = if d == 3 { 0.1f64.to_radians() } else { 1e-3 };
            power(&self.points[d].map(|p| f64::from(p) * unit), t)
        });
        Piece {
            duration: t,
            coefficients,
        }
    }

    /// Its bytes in the trajectory memory: the header, and seven control points in each of
    /// x, y and z, and yaw where it is a curve.
    pub fn bytes(&self) -> usize {
        PIECE_BYTES + if self.yaw_curve { YAW_BYTES } else { 0 }
    }

    /// The start point of the segments beginning with this one, m.
    pub fn first_point(&self) -> Vec3 {
        Vec3::new(
            f64::from(self.points[0][0]),
            f64::from(self.points[1][0]),
            f64::from(self.points[2][0]),
        ) / 1000.0
    }
}

/// The compressed upload's CSV header: the duration in ms, then the eight control points of
/// x, y and z in mm (point 0 the start point, or the previous row's point 7), then those of
/// the yaw in tenths of a degree (all eight the start's where it is constant).
pub fn csv_header() -> String {
    let mut cols = vec!["duration_ms".to_string()];
    for axis in ["x", "y", "z"] {
        cols.extend((0..8).map(|k| format!("{axis}{k}_mm")));
    }
    cols.extend((0..8).map(|k| format!("yaw{k}_decideg")));
    cols.join(",")
}

/// One segment as a CSV row.
pub fn csv_row(segment: &Segment) -> String {
    let mut cols = vec![segment.duration_ms.to_string()];
    for axis in &segment.points {
        cols.extend(axis.iter().map(i16::to_string));
    }
    cols.join(",")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn piece(duration: f64, c: [f64; 8]) -> Piece {
        let mut coefficients = [[0.0; 8]; 4];
        coefficients[0] = c;
        coefficients[1] = c.map(|v| -0.5 * v);
        coefficients[2][0] = 1.0;
        coefficients[3][0] = -0.5;
        Piece {
            duration,
            coefficients,
        }
    }

    #[test]
    fn a_piece_survives_the_rounding_within_half_a_millimetre_per_axis() {
        let pieces = [
            piece(1.25, [0.3, 0.2, -0.1, 0.05, 0.01, -0.004, 0.001, -0.0002]),
            piece(0.7, [1.0, -0.4, 0.2, 0.0, 0.0, 0.0, 0.0, 0.0]),
        ];
        let segments = encode(&pieces, 0.0, false).unwrap();
        assert_eq!(segments.len(), 2);
        assert_eq!(segments[0].duration_ms, 1250);
        assert_eq!(segments[1].duration_ms, 700);
        // The second starts where the first ends.
        for d in 0..3 {
            assert_eq!(segments[1].points[d][0], segments[0].points[d][7]);
        }
        assert_eq!(segments[1].points[3], [-286; 8]);
        assert_eq!(segments[1].bytes(), 45);
        let flown = segments[0].piece();
        assert!((flown.yaw(0.3) + 0.5).abs() < 0.1f64.to_radians());
        for k in 0..=100 {
            let tau = 1.25 * k as f64 / 100.0;
            let off = flown.position(tau) - pieces[0].position(tau);
            assert!(off.amax() <= 0.5e-3 + 1e-12, "{off:?} at {tau}");
        }
        assert_eq!(csv_header().split(',').count(), 33);
        assert_eq!(csv_row(&segments[0]).split(',').count(), 33);
        // A yaw curve: within a twentieth of a degree, continuous from piece to piece.
        let mut turning = pieces;
        turning[0].coefficients[3] = [0.5, 0.3, -0.2, 0.05, 0.0, 0.0, 0.0, 0.0];
        turning[1].coefficients[3][0] = turning[0].yaw(1.25);
        let segments = encode(&turning, 0.0, true).unwrap();
        assert_eq!(segments[0].bytes(), 59);
        assert_eq!(segments[1].points[3][0], segments[0].points[3][7]);
        let flown = segments[0].piece();
        for k in 0..=100 {
            let tau = 1.25 * k as f64 / 100.0;
            let off = (flown.yaw(tau) - turning[0].yaw(tau)).abs();
            assert!(off <= YAW_ROUNDING + 1e-12, "{off} at {tau}");
        }
    }

    #[test]
    fn a_number_beyond_16_bits_is_refused_by_name() {
        let far = piece(1.0, [40.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
        let e = encode(&[far], 0.0, false).unwrap_err();
        assert_eq!(e.what, "x");
        assert!(e.to_string().contains("32.767"));
    }
}
