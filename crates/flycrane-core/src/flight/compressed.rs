//! Crazyflie's compressed trajectory format (the firmware's `piecewise_compressed`, cflib's
//! `CompressedStart` and `CompressedSegment`): a start point, then each piece as its duration
//! in whole milliseconds and the control points of its Bézier curve in whole millimetres,
//! each a signed 16-bit integer; the first control point of a piece is the last of the one
//! before, so it is not stored.
//!
//! It owns the conversion of a [`Piece`] to its 7th-degree Bézier control points and back,
//! their rounding, and the pieces a Crazyflie flies from the rounded numbers (so that the
//! error of the rounding is measured, not assumed). Every piece is stored in full (format
//! `11`) in x, y and z, and yaw as constant (format `00`: the start's yaw, in tenths of a
//! degree, the first piece's; a fixed `--yaw`): 3 bytes of header and 3 × 7 × 2 bytes of
//! control points, 45 bytes a piece, after the start's 8.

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

/// One piece as stored: its duration and the eight control points of x, y and z (the first
/// the previous piece's last, or the start point).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Segment {
    /// Duration, ms.
    pub duration_ms: u16,
    /// `[x, y, z]`, each control points 0 … 7, mm.
    pub points: [[i16; 8]; 3],
    /// The yaw, constant: the start's, in tenths of a degree.
    pub yaw_decideg: i16,
}

/// A number that does not fit the format: an axis beyond ±32.767 m, or a piece longer than
/// 32.767 s.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
#[error("{what} {value} does not fit the compressed format's 16 bits (at most 32.767 {unit})")]
pub struct OutOfRange {
    /// What it is: "x", "y", "z" or "duration".
    pub what: &'static str,
    /// The value, m or s.
    pub value: f64,
    /// Its unit.
    pub unit: &'static str,
}

/// `C(n, k)`.
fn choose(n: usize, k: usize) -> f64 {
    (0..k).fold(1.0, |acc, j| acc * (n - j) as f64 / (j + 1) as f64)
}

fn rounded(value: f64, what: &'static str) -> Result<i16, OutOfRange> {
    let q = (value * 1000.0).round();
    if q.abs() > f64::from(i16::MAX) || !q.is_finite() {
        return Err(OutOfRange {
            what,
            value,
            unit: if what == "duration" { "s" } else { "m" },
        });
    }
    Ok(q as i16)
}

/// `pieces`, played one after the other from `t0` s, as stored: the segments, the first's
/// control point 0 the start point. Each duration is the difference of the pieces' rounded
/// start and end times, so the rounding does not add up along the trajectory.
pub fn encode(pieces: &[Piece], t0: f64) -> Result<Vec<Segment>, OutOfRange> {
    let mut out: Vec<Segment> = Vec::with_capacity(pieces.len());
    let mut t = t0;
    // Constant: the first piece's yaw, rad to tenths of a degree, within ±180°.
    let yaw_rad = crate::model::tilt_torsion::wrap_angle(
        pieces.first().map_or(0.0, |p| p.coefficients[3][0]),
    );
    let yaw = (yaw_rad.to_degrees() * 10.0).round().clamp(-1800.0, 1800.0) as i16;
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
            });
        }
        let mut points = [[0i16; 8]; 3];
        for (d, axis) in points.iter_mut().enumerate() {
            let c = &piece.coefficients[d];
            // In u = τ / T: a_k = c_k T^k; the Bézier points b_i = Σ_{k≤i} C(i,k)/C(7,k) a_k.
            let a: Vec<f64> = (0..8)
                .map(|k| c[k] * piece.duration.powi(k as i32))
                .collect();
            let what = ["x", "y", "z"][d];
            for (i, p) in axis.iter_mut().enumerate() {
                let b: f64 = (0..=i).map(|k| choose(i, k) / choose(7, k) * a[k]).sum();
                *p = rounded(b, what)?;
            }
            if let Some(before) = out.last() {
                axis[0] = before.points[d][7];
            }
        }
        out.push(Segment {
            duration_ms: ms as u16,
            points,
            yaw_decideg: yaw,
        });
    }
    Ok(out)
}

impl Segment {
    /// The piece a Crazyflie flies from this segment: the power-basis polynomials of its
    /// rounded control points over its rounded duration (its yaw the start's, constant).
    pub fn piece(&self) -> Piece {
        let t = f64::from(self.duration_ms) / 1000.0;
        let mut coefficients = [[0.0; 8]; 4];
        for (c, axis) in coefficients.iter_mut().zip(&self.points) {
            let b: Vec<f64> = axis.iter().map(|&p| f64::from(p) / 1000.0).collect();
            for (k, ck) in c.iter_mut().enumerate() {
                // a_k = C(7,k) Σ_{i≤k} (−1)^{k−i} C(k,i) b_i, and c_k = a_k / T^k.
                let a: f64 = (0..=k)
                    .map(|i| {
                        let sign = if (k - i) % 2 == 0 { 1.0 } else { -1.0 };
                        sign * choose(k, i) * b[i]
                    })
                    .sum::<f64>()
                    * choose(7, k);
                *ck = a / t.powi(k as i32);
            }
        }
        coefficients[3][0] = (f64::from(self.yaw_decideg) / 10.0).to_radians();
        Piece {
            duration: t,
            coefficients,
        }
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
/// x, y and z in mm (point 0 the start point, or the previous row's point 7), then the
/// constant yaw in tenths of a degree (the start's, as `CompressedStart` holds it).
pub fn csv_header() -> String {
    let mut cols = vec!["duration_ms".to_string()];
    for axis in ["x", "y", "z"] {
        cols.extend((0..8).map(|k| format!("{axis}{k}_mm")));
    }
    cols.push("yaw_decideg".into());
    cols.join(",")
}

/// One segment as a CSV row.
pub fn csv_row(segment: &Segment) -> String {
    let mut cols = vec![segment.duration_ms.to_string()];
    for axis in &segment.points {
        cols.extend(axis.iter().map(i16::to_string));
    }
    cols.push(segment.yaw_decideg.to_string());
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
        let segments = encode(&pieces, 0.0).unwrap();
        assert_eq!(segments.len(), 2);
        assert_eq!(segments[0].duration_ms, 1250);
        assert_eq!(segments[1].duration_ms, 700);
        // The second starts where the first ends.
        for d in 0..3 {
            assert_eq!(segments[1].points[d][0], segments[0].points[d][7]);
        }
        assert_eq!(segments[1].yaw_decideg, -286);
        let flown = segments[0].piece();
        assert!((flown.yaw(0.3) + 0.5).abs() < 0.1f64.to_radians());
        for k in 0..=100 {
            let tau = 1.25 * k as f64 / 100.0;
            let off = flown.position(tau) - pieces[0].position(tau);
            assert!(off.amax() <= 0.5e-3 + 1e-12, "{off:?} at {tau}");
        }
        assert_eq!(csv_header().split(',').count(), 26);
        assert_eq!(csv_row(&segments[0]).split(',').count(), 26);
    }

    #[test]
    fn a_number_beyond_16_bits_is_refused_by_name() {
        let far = piece(1.0, [40.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
        let e = encode(&[far], 0.0).unwrap_err();
        assert_eq!(e.what, "x");
        assert!(e.to_string().contains("32.767"));
    }
}
