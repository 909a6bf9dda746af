//! What the benchmark's plots share about axes: a range fitted to the data, ticks (plotters'
//! own on a linear axis; decades, with 2 and 5 between where few decades fit, on a
//! logarithmic one, which plotters would label at every integer multiple), tick labels in
//! plain or scientific notation ("0.5", "20", "6e8", "1.5e9": never "600000000.000"), and a
//! legend beside the plotting area rather than over the data.

use plotters::coord::ranged1d::{DefaultFormatting, KeyPointHint, Ranged};
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use std::ops::Range;

/// One axis of a plot: the plotted span, its ticks in plotted units, and whether it is
/// logarithmic (then the plotted numbers are log10 of the values).
#[derive(Clone, Debug, PartialEq)]
pub struct Axis {
    /// Lowest plotted number.
    pub lo: f64,
    /// Highest plotted number.
    pub hi: f64,
    /// Plotted numbers of the ticks.
    pub ticks: Vec<f64>,
    /// log10 of the values is plotted.
    pub log: bool,
}

impl Axis {
    /// An axis over `values` (the non-finite ignored): logarithmic where `log_if_wide` and
    /// they are positive and span a decade or more; padded by 5% of the span each side.
    pub fn fitted(values: impl IntoIterator<Item = f64>, log_if_wide: bool) -> Self {
        let v: Vec<f64> = values.into_iter().filter(|x| x.is_finite()).collect();
        let lo = v.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        if !lo.is_finite() {
            return Self::linear(0.0, 1.0);
        }
        if log_if_wide && lo > 0.0 && hi / lo >= 10.0 {
            return Self::logarithmic(lo, hi, 0.05);
        }
        let pad = 0.05 * (hi - lo).max(hi.abs() * 0.1).max(1e-12);
        Self::linear(lo - pad, hi + pad)
    }

    /// A linear axis from `lo` to `hi`, with plotters' ticks.
    pub fn linear(lo: f64, hi: f64) -> Self {
        let ticks = RangedCoordf64::from(lo..hi).key_points(TICKS);
        Self {
            lo,
            hi,
            ticks,
            log: false,
        }
    }

    /// A logarithmic axis over positive `lo`..`hi`, padded by `pad` of its span in decades
    /// each side, with [`log_ticks`].
    pub fn logarithmic(lo: f64, hi: f64, pad: f64) -> Self {
        let (a, b) = (lo.log10(), hi.log10());
        let margin = pad * (b - a).max(0.2);
        let (a, b) = (a - margin, b + margin);
        let ticks = log_ticks(10f64.powf(a), 10f64.powf(b))
            .into_iter()
            .map(f64::log10)
            .collect();
        Self {
            lo: a,
            hi: b,
            ticks,
            log: true,
        }
    }

    /// Where value `v` is plotted.
    pub fn at(&self, v: f64) -> f64 {
        if self.log { v.log10() } else { v }
    }

    /// The value at plotted number `p`.
    pub fn value(&self, p: f64) -> f64 {
        if self.log { 10f64.powf(p) } else { p }
    }

    /// The label of the tick at plotted number `p`.
    pub fn label(&self, p: f64) -> String {
        number(self.value(p))
    }

    /// The coordinate plotters draws on: the span with these ticks.
    pub fn coord(&self) -> Ticked {
        Ticked {
            inner: (self.lo..self.hi).into(),
            ticks: self.ticks.clone(),
        }
    }
}

/// A linear coordinate with an [`Axis`]'s ticks (plotters' own `WithKeyPoints` over `f64`
/// has no label formatter, so the mesh could not be configured on it).
#[derive(Clone)]
pub struct Ticked {
    inner: RangedCoordf64,
    ticks: Vec<f64>,
}

impl Ranged for Ticked {
    type ValueType = f64;
    type FormatOption = DefaultFormatting;

    fn range(&self) -> Range<f64> {
        self.inner.range()
    }

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        self.inner.map(value, limit)
    }

    fn key_points<Hint: KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        if hint.weight().allow_light_points() {
            Vec::new()
        } else {
            self.ticks.clone()
        }
    }

    fn axis_pixel_range(&self, limit: (i32, i32)) -> Range<i32> {
        self.inner.axis_pixel_range(limit)
    }
}

/// Ticks plotters aims at on a linear axis.
const TICKS: usize = 8;

/// Ticks of a logarithmic axis over positive `lo`..`hi`: the decades inside it and, where
/// fewer than three fit, 2 and 5 times each decade too (and 1.5, 3 and 7 where even those
/// leave fewer than three ticks).
pub fn log_ticks(lo: f64, hi: f64) -> Vec<f64> {
    if !(lo > 0.0 && hi > lo && hi.is_finite()) {
        return Vec::new();
    }
    let inside = |mults: &[f64]| -> Vec<f64> {
        let first = lo.log10().floor() as i32;
        let last = hi.log10().ceil() as i32;
        (first..=last)
            .flat_map(|e| mults.iter().map(move |m| m * 10f64.powi(e)))
            .filter(|&t| t >= lo * (1.0 - 1e-12) && t <= hi * (1.0 + 1e-12))
            .collect()
    };
    for mults in [
        &[1.0][..],
        &[1.0, 2.0, 5.0],
        &[1.0, 1.5, 2.0, 3.0, 5.0, 7.0],
    ] {
        let ticks = inside(mults);
        if ticks.len() >= 3 {
            return ticks;
        }
    }
    inside(&[1.0, 1.5, 2.0, 3.0, 5.0, 7.0])
}

/// A tick label: three significant digits at most, trailing zeros dropped; plain between
/// 0.001 and 10,000, else scientific (`6e8`, `1.5e9`, `2e-4`).
pub fn number(v: f64) -> String {
    if v == 0.0 {
        return "0".into();
    }
    if !v.is_finite() {
        return "—".into();
    }
    let a = v.abs();
    if (1e-3..1e4).contains(&a) {
        let digits = (2 - a.log10().floor() as i32).max(0) as usize;
        let text = format!("{v:.digits$}");
        return trim(&text).to_string();
    }
    let text = format!("{v:.2e}");
    match text.split_once('e') {
        Some((m, e)) => format!("{}e{e}", trim(m)),
        None => text,
    }
}

/// `text` without trailing zeros after a decimal point (nor the point itself).
fn trim(text: &str) -> &str {
    if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.')
    } else {
        text
    }
}

/// Width in pixels of a legend beside a plot, for `labels` at `size` points.
pub fn legend_width<'a>(labels: impl IntoIterator<Item = &'a str>, size: u32) -> u32 {
    let widest = labels
        .into_iter()
        .map(|l| l.chars().count())
        .max()
        .unwrap_or(0);
    // The embedded font's letters average about 0.55 of its size.
    40 + (widest as f64 * size as f64 * 0.55) as u32
}

/// `root` (`width` pixels wide) split into the plotting area and, on its right, the room a
/// legend of `legend` needs.
pub fn split_for_legend<DB: DrawingBackend>(
    root: &DrawingArea<DB, plotters::coord::Shift>,
    legend: &[(String, RGBColor)],
    width: u32,
) -> (
    DrawingArea<DB, plotters::coord::Shift>,
    DrawingArea<DB, plotters::coord::Shift>,
) {
    let beside = legend_width(legend.iter().map(|l| l.0.as_str()), 14);
    root.split_horizontally(width.saturating_sub(beside))
}

/// A legend, one line per `(label, colour)`, drawn in `area` (beside the plot) from its top.
pub fn draw_legend_beside<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    entries: &[(String, RGBColor)],
    family: &str,
    top: i32,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let size = 14;
    for (k, (label, colour)) in entries.iter().enumerate() {
        let y = top + k as i32 * (size + 8);
        area.draw(&PathElement::new(
            vec![(4, y + size / 2), (26, y + size / 2)],
            colour.stroke_width(3),
        ))?;
        area.draw(&Text::new(label.clone(), (32, y), (family, size)))?;
    }
    Ok(())
}

/// A chart whose both coordinates are [`Axis`]es.
pub type AxesChart<'a, DB> = ChartContext<'a, DB, Cartesian2d<Ticked, Ticked>>;

/// `chart`'s mesh: `xs`' and `ys`' ticks with their short labels, each axis titled, a light
/// grid; tick labels and titles at `sizes` (pixels).
pub fn draw_mesh<DB: DrawingBackend>(
    chart: &mut AxesChart<'_, DB>,
    (xs, x_desc): (&Axis, &str),
    (ys, y_desc): (&Axis, &str),
    family: &str,
    sizes: (u32, u32),
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    chart
        .configure_mesh()
        .x_desc(x_desc)
        .y_desc(y_desc)
        .x_label_formatter(&|v| xs.label(*v))
        .y_label_formatter(&|v| ys.label(*v))
        .label_style((family, sizes.0))
        .axis_desc_style((family, sizes.1))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
}

/// A limit across `chart`: a dashed line at `y` over `x` (fifty dashes), named by `text`
/// just above its left end.
pub fn draw_limit<DB: DrawingBackend>(
    chart: &mut AxesChart<'_, DB>,
    x: (f64, f64),
    y: f64,
    text: String,
    family: &str,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let dash = (x.1 - x.0) / 100.0;
    chart.draw_series((0..50).map(|k| {
        let a = x.0 + 2.0 * k as f64 * dash;
        PathElement::new(vec![(a, y), (a + dash, y)], BLACK.stroke_width(1))
    }))?;
    chart.draw_series([EmptyElement::at((x.0 + dash, y))
        + Text::new(text, (2, -16), (family, 12).into_font().color(&BLACK))])?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn labels_are_short_in_plain_or_scientific_notation() {
        assert_eq!(number(600_000_000.0), "6e8");
        assert_eq!(number(1.5e9), "1.5e9");
        assert_eq!(number(10.0), "10");
        assert_eq!(number(0.5), "0.5");
        assert_eq!(number(0.126), "0.126");
        assert_eq!(number(1234.0), "1234");
        assert_eq!(number(2e-4), "2e-4");
        assert_eq!(number(0.0), "0");
        assert_eq!(number(f64::NAN), "—");
    }

    #[test]
    fn log_ticks_are_decades_with_2_and_5_where_few_fit() {
        assert_eq!(log_ticks(0.5, 2000.0), vec![1.0, 10.0, 100.0, 1000.0]);
        let few = log_ticks(0.09, 1.1);
        assert_eq!(few, vec![0.1, 0.2, 0.5, 1.0]);
        // Less than half a decade: 1.5, 3 and 7 join in.
        assert_eq!(log_ticks(6e8, 1.3e9), vec![7e8, 1e9]);
        assert!(log_ticks(1.0, 0.5).is_empty());
    }

    #[test]
    fn a_fitted_axis_holds_its_data_and_goes_logarithmic_over_decades() {
        let a = Axis::fitted([0.1, 0.3, 1.0, 3.0], true);
        assert!(a.log && a.lo < a.at(0.1) && a.hi > a.at(3.0));
        assert_eq!(a.label(a.at(0.3)), "0.3");
        assert!(a.ticks.iter().all(|t| (a.lo..=a.hi).contains(t)));
        let b = Axis::fitted([2.0, 4.0], true);
        assert!(!b.log && b.lo < 2.0 && b.hi > 4.0 && !b.ticks.is_empty());
        assert_eq!(Axis::fitted([f64::NAN], true), Axis::linear(0.0, 1.0));
    }
}
