//! Colours with a meaning: viridis (perceptual, monotone in lightness) for the tree's node cost
//! on a log scale, and the red → yellow → green ramp for a cable's tension margin, grey where
//! the configuration is infeasible. Also the sRGB ↔ linear conversions the renderer uses.
//!
//! `shaders/lines.wgsl` holds the same viridis table for the tree (mapped on the GPU so that
//! appending nodes never recolours the ones already uploaded); a test keeps the two equal.

use super::frame::{Rgba, Srgba8};

/// Viridis at 0, 0.1, …, 1 (matplotlib's), sRGB bytes.
pub const VIRIDIS: [[u8; 3]; 11] = [
    [68, 1, 84],
    [72, 36, 117],
    [65, 68, 135],
    [53, 95, 141],
    [42, 120, 142],
    [33, 145, 140],
    [34, 168, 132],
    [68, 191, 112],
    [122, 209, 81],
    [189, 223, 38],
    [253, 231, 37],
];

/// Viridis at `t` (clamped to 0..=1), sRGB components in 0..=1, linear between the table's
/// entries.
pub fn viridis(t: f32) -> [f32; 3] {
    let t = if t.is_nan() { 0.0 } else { t.clamp(0.0, 1.0) };
    let x = t * (VIRIDIS.len() - 1) as f32;
    let k = (x.floor() as usize).min(VIRIDIS.len() - 2);
    let f = x - k as f32;
    let (a, b) = (VIRIDIS[k], VIRIDIS[k + 1]);
    std::array::from_fn(|i| (a[i] as f32 * (1.0 - f) + b[i] as f32 * f) / 255.0)
}

/// One sRGB component (0..=1) to linear.
pub fn srgb_to_linear(c: f32) -> f32 {
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

/// One linear component (0..=1) to sRGB.
pub fn linear_to_srgb(c: f32) -> f32 {
    let c = c.clamp(0.0, 1.0);
    if c <= 0.003_130_8 {
        c * 12.92
    } else {
        1.055 * c.powf(1.0 / 2.4) - 0.055
    }
}

/// A linear colour from sRGB components in 0..=1 and an alpha.
pub fn srgb(r: f32, g: f32, b: f32, a: f32) -> Rgba {
    [srgb_to_linear(r), srgb_to_linear(g), srgb_to_linear(b), a]
}

/// A linear colour from sRGB bytes.
pub fn srgb8(c: [u8; 3], a: f32) -> Rgba {
    srgb(
        c[0] as f32 / 255.0,
        c[1] as f32 / 255.0,
        c[2] as f32 / 255.0,
        a,
    )
}

/// A linear colour as overlay (sRGB) bytes.
pub fn to_srgba8(c: Rgba) -> Srgba8 {
    let b = |x: f32| (linear_to_srgb(x) * 255.0).round() as u8;
    [
        b(c[0]),
        b(c[1]),
        b(c[2]),
        (c[3].clamp(0.0, 1.0) * 255.0).round() as u8,
    ]
}

/// Positive values mapped to 0..=1 by their logarithm: `t = (ln v − ln lo) / (ln hi − ln lo)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LogScale {
    /// ln of the value at t = 0.
    pub ln_low: f64,
    /// ln of the value at t = 1.
    pub ln_high: f64,
}

impl LogScale {
    /// The scale spanning the positive, finite values among `values`; `None` if there are
    /// none. A single value (or equal ones) maps to the middle.
    pub fn spanning(values: impl IntoIterator<Item = f64>) -> Option<Self> {
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for v in values {
            if v.is_finite() && v > 0.0 {
                lo = lo.min(v);
                hi = hi.max(v);
            }
        }
        (lo <= hi).then(|| Self {
            ln_low: lo.ln(),
            ln_high: hi.ln(),
        })
    }

    /// The scale spanning both `self` and `other`.
    pub fn union(self, other: Self) -> Self {
        Self {
            ln_low: self.ln_low.min(other.ln_low),
            ln_high: self.ln_high.max(other.ln_high),
        }
    }

    /// The lowest and highest value.
    pub fn bounds(&self) -> (f64, f64) {
        (self.ln_low.exp(), self.ln_high.exp())
    }

    /// Where `value` falls, clamped to 0..=1 (0.5 when the scale has no width; 1 for
    /// infinite or non-positive values, which have no logarithm).
    pub fn position(&self, value: f64) -> f32 {
        if !(value.is_finite() && value > 0.0) {
            return 1.0;
        }
        let width = self.ln_high - self.ln_low;
        if width <= 0.0 {
            return 0.5;
        }
        ((value.ln() - self.ln_low) / width).clamp(0.0, 1.0) as f32
    }

    /// The viridis colour of `value` (linear).
    pub fn color(&self, value: f64) -> Rgba {
        let [r, g, b] = viridis(self.position(value));
        srgb(r, g, b, 1.0)
    }
}

/// Grey: a cable of an infeasible configuration.
pub const INFEASIBLE_GREY: [u8; 3] = [150, 150, 150];

/// The red → yellow → green ramp of a margin in 0..=1 (0: at a limit), sRGB bytes.
pub fn margin_srgb(margin: f32) -> [u8; 3] {
    let m = if margin.is_nan() {
        0.0
    } else {
        margin.clamp(0.0, 1.0)
    };
    const RED: [f32; 3] = [220.0, 30.0, 30.0];
    const YELLOW: [f32; 3] = [240.0, 200.0, 30.0];
    const GREEN: [f32; 3] = [40.0, 190.0, 60.0];
    let (a, b, f) = if m < 0.5 {
        (RED, YELLOW, m * 2.0)
    } else {
        (YELLOW, GREEN, m * 2.0 - 1.0)
    };
    std::array::from_fn(|i| (a[i] * (1.0 - f) + b[i] * f).round() as u8)
}

/// A cable's colour from its tension margin: `None` (the configuration is infeasible) is
/// grey, otherwise [`margin_srgb`]. Linear.
pub fn tension_margin_color(margin: Option<f32>) -> Rgba {
    match margin {
        None => srgb8(INFEASIBLE_GREY, 1.0),
        Some(m) => srgb8(margin_srgb(m), 1.0),
    }
}

/// A cable's tension margin in 0..=1 from its tension range `[t_min, t_max]` and limits
/// `[f_min, f_max]` (N): the distance to the nearer limit over half the allowed width. 0 at a
/// limit (or past it), 1 when the range sits at the middle and has no width.
pub fn tension_margin(t_min: f64, t_max: f64, f_min: f64, f_max: f64) -> f32 {
    let half = 0.5 * (f_max - f_min);
    if half.is_nan() || half <= 0.0 {
        return 0.0;
    }
    let gap = (t_min - f_min).min(f_max - t_max);
    if gap.is_nan() {
        return 0.0;
    }
    (gap / half).clamp(0.0, 1.0) as f32
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lightness(c: [f32; 3]) -> f32 {
        0.2126 * srgb_to_linear(c[0])
            + 0.7152 * srgb_to_linear(c[1])
            + 0.0722 * srgb_to_linear(c[2])
    }

    #[test]
    fn viridis_ends_are_the_table_ends() {
        let b = |c: [f32; 3]| c.map(|x| (x * 255.0).round() as u8);
        assert_eq!(b(viridis(0.0)), VIRIDIS[0]);
        assert_eq!(b(viridis(1.0)), VIRIDIS[10]);
        assert_eq!(b(viridis(-3.0)), VIRIDIS[0]);
        assert_eq!(b(viridis(7.0)), VIRIDIS[10]);
        assert_eq!(b(viridis(f32::NAN)), VIRIDIS[0]);
        assert_eq!(b(viridis(0.5)), VIRIDIS[5]);
    }

    #[test]
    fn the_log_scale_is_monotone_and_viridis_brightens_with_cost() {
        let scale = LogScale::spanning([1e-3, 5.0, 20.0, 1e4]).expect("positive values");
        assert_eq!(scale.position(1e-3), 0.0);
        assert_eq!(scale.position(1e4), 1.0);
        assert!(
            (scale.position(0.1) - 2.0 / 7.0).abs() < 1e-6,
            "log, not linear"
        );
        let mut last = (-1.0f32, -1.0f32);
        for k in 0..=700 {
            let cost = 1e-3 * 10f64.powf(k as f64 / 100.0);
            let t = scale.position(cost);
            let l = lightness(viridis(t));
            assert!(t >= last.0 && l >= last.1 - 1e-6, "at cost {cost}");
            last = (t, l);
        }
        assert_eq!(scale.position(f64::INFINITY), 1.0);
        let flat = LogScale::spanning([3.0, 3.0]).expect("one value");
        assert_eq!(flat.position(3.0), 0.5);
        assert!(LogScale::spanning([0.0, -1.0, f64::NAN]).is_none());
    }

    #[test]
    fn the_margin_is_zero_at_either_limit_and_one_in_the_middle() {
        assert_eq!(tension_margin(0.5, 4.0, 0.5, 10.0), 0.0);
        assert_eq!(tension_margin(2.0, 10.0, 0.5, 10.0), 0.0);
        assert_eq!(tension_margin(0.2, 4.0, 0.5, 10.0), 0.0);
        assert_eq!(tension_margin(5.25, 5.25, 0.5, 10.0), 1.0);
        assert!((tension_margin(2.875, 7.0, 0.5, 10.0) - 0.5).abs() < 1e-6);
        assert_eq!(margin_srgb(0.0), [220, 30, 30]);
        assert_eq!(margin_srgb(1.0), [40, 190, 60]);
        assert_eq!(to_srgba8(tension_margin_color(None)), [150, 150, 150, 255]);
        assert_eq!(
            to_srgba8(tension_margin_color(Some(0.0))),
            [220, 30, 30, 255]
        );
    }

    #[test]
    fn srgb_round_trips() {
        for k in 0..=255u8 {
            let c = srgb8([k, k, k], 1.0);
            assert_eq!(to_srgba8(c)[0], k);
        }
    }

    #[test]
    fn the_shader_holds_the_same_viridis_table() {
        let wgsl = include_str!("../../../shaders/lines.wgsl");
        let start = wgsl.find("VIRIDIS").expect("the shader names its table");
        let body = &wgsl[start..];
        let open = body.find('(').expect("an array") + 1;
        let close = body.find(");").expect("its end");
        let numbers: Vec<f32> = body[open..close]
            .split(|c: char| !(c.is_ascii_digit() || c == '.'))
            .filter(|s| !s.is_empty() && s.contains('.'))
            .map(|s| s.parse().expect("a number"))
            .collect();
        let expected: Vec<f32> = VIRIDIS
            .iter()
            .flat_map(|c| c.map(|x| x as f32 / 255.0))
            .collect();
        assert_eq!(numbers.len(), expected.len(), "{numbers:?}");
        for (a, b) in numbers.iter().zip(&expected) {
            assert!((a - b).abs() < 1e-3, "{a} vs {b}");
        }
    }
}
