//! Line plots: trajectories seen from above (equal aspect, x/y in m) and errors over time.
//!
//! Entry points: [`write_line_plot`], [`LinePlot`], [`Series`].

use super::font::{ensure_font, plot_error, FAMILY};
use super::palette::series_color;
use octoslam::{Error, Result};
use plotters::prelude::*;
use std::path::Path;

/// One named polyline.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Series {
    /// Legend text.
    pub label: String,
    /// Points in plot units; non-finite points are left out.
    pub points: Vec<(f64, f64)>,
}

/// A plot of several series; series `i` gets palette colour `i` (black first).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct LinePlot {
    /// Title above the plot.
    pub title: String,
    /// x axis caption.
    pub x_label: String,
    /// y axis caption.
    pub y_label: String,
    /// The series, drawn in order; one with an empty label stays out of the legend (an empty
    /// series with an empty label just skips a palette colour).
    pub series: Vec<Series>,
    /// One unit on x is as long as one unit on y (for maps and trajectories).
    pub equal_aspect: bool,
}

/// The data range of all finite points, padded by 5 % (and at least `min_span`).
pub(crate) fn padded_range(
    points: impl Iterator<Item = (f64, f64)>,
    min_span: f64,
) -> Option<[(f64, f64); 2]> {
    let mut r = [(f64::INFINITY, f64::NEG_INFINITY); 2];
    for (x, y) in points.filter(|(x, y)| x.is_finite() && y.is_finite()) {
        r[0] = (r[0].0.min(x), r[0].1.max(x));
        r[1] = (r[1].0.min(y), r[1].1.max(y));
    }
    if !r[0].0.is_finite() {
        return None;
    }
    Some(r.map(|(lo, hi)| {
        let pad = ((hi - lo) * 0.05)
            .max(0.5 * (min_span - (hi - lo)).max(0.0))
            .max(1e-9);
        (lo - pad, hi + pad)
    }))
}

/// Widens the smaller axis so that a unit has the same length on both axes in a plotting area
/// of `area` pixels.
pub(crate) fn equalize(range: [(f64, f64); 2], area: (f64, f64)) -> [(f64, f64); 2] {
    let (sx, sy) = (range[0].1 - range[0].0, range[1].1 - range[1].0);
    let (ppx, ppy) = (area.0 / sx, area.1 / sy);
    let grow = |(lo, hi): (f64, f64), span: f64| {
        let mid = 0.5 * (lo + hi);
        (mid - 0.5 * span, mid + 0.5 * span)
    };
    if ppx > ppy {
        [grow(range[0], area.0 / ppy), range[1]]
    } else {
        [range[0], grow(range[1], area.1 / ppx)]
    }
}

/// Draws `plot` as a `width × height` PNG at `path`.
///
/// # Errors
/// [`Error::InvalidArgument`] when no series has a finite point; [`Error::Io`] when drawing or
/// writing fails.
pub fn write_line_plot(path: &Path, plot: &LinePlot, (width, height): (u32, u32)) -> Result<()> {
    ensure_font()?;
    let all = plot.series.iter().flat_map(|s| s.points.iter().copied());
    let min_span = if plot.equal_aspect { 1.0 } else { 1e-6 };
    let mut range = padded_range(all, min_span)
        .ok_or_else(|| Error::invalid(format!("plot {:?}: no finite point to draw", plot.title)))?;
    if plot.equal_aspect {
        range = equalize(range, (f64::from(width) - 95.0, f64::from(height) - 105.0));
    }
    let root = BitMapBackend::new(path, (width, height)).into_drawing_area();
    root.fill(&WHITE).map_err(plot_error)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(&plot.title, (FAMILY, 22))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(55)
        .build_cartesian_2d(range[0].0..range[0].1, range[1].0..range[1].1)
        .map_err(plot_error)?;
    chart
        .configure_mesh()
        .x_desc(plot.x_label.as_str())
        .y_desc(plot.y_label.as_str())
        .label_style((FAMILY, 14))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(plot_error)?;
    for (i, s) in plot.series.iter().enumerate() {
        let color = series_color(i);
        let points = s
            .points
            .iter()
            .copied()
            .filter(|(x, y)| x.is_finite() && y.is_finite());
        let drawn = chart
            .draw_series(LineSeries::new(points, color.stroke_width(2)))
            .map_err(plot_error)?;
        if !s.label.is_empty() {
            drawn.label(s.label.as_str()).legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(3))
            });
        }
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font((FAMILY, 14))
        .position(SeriesLabelPosition::UpperRight)
        .draw()
        .map_err(plot_error)?;
    root.present().map_err(plot_error)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_pad_and_equalize() {
        let r = padded_range([(0.0, 0.0), (10.0, 2.0), (f64::NAN, 99.0)].into_iter(), 0.0).unwrap();
        assert!((r[0].0 + 0.5).abs() < 1e-12 && (r[0].1 - 10.5).abs() < 1e-12);
        assert!((r[1].0 + 0.1).abs() < 1e-12 && (r[1].1 - 2.1).abs() < 1e-12);
        let e = equalize(r, (1100.0, 550.0));
        let ppx = 1100.0 / (e[0].1 - e[0].0);
        let ppy = 550.0 / (e[1].1 - e[1].0);
        assert!((ppx - ppy).abs() < 1e-9);
        assert!(padded_range([(f64::NAN, 0.0)].into_iter(), 0.0).is_none());
        let single = padded_range([(1.0, 1.0)].into_iter(), 1.0).unwrap();
        assert!((single[0].1 - single[0].0 - 1.0).abs() < 1e-12);
    }
}
