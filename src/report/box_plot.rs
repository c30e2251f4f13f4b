//! Box plots in the style of the paper's Fig. 2: per method, a middle line at the mean, an inner
//! box for the 95 % confidence interval, an outer box for ± one standard deviation, and a point
//! for every trial.
//!
//! Entry points: [`write_box_plot`], [`BoxPlot`], [`BoxGroup`], [`BoxEntry`].

use super::font::{ensure_font, plot_error, FAMILY};
use super::palette::series_color;
use crate::eval::TrialSummary;
use crate::{Error, Result};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::path::Path;

/// One box: a method's trial values.
#[derive(Debug, Clone, PartialEq)]
pub struct BoxEntry {
    /// Label under the box (e.g. "2D map").
    pub label: String,
    /// The trials.
    pub summary: TrialSummary,
}

/// Boxes drawn side by side under one caption (e.g. "(A) threshold mapping"). Entry `i` of every
/// group gets palette colour `i + 1`.
#[derive(Debug, Clone, PartialEq)]
pub struct BoxGroup {
    /// Caption under the group.
    pub label: String,
    /// The boxes.
    pub entries: Vec<BoxEntry>,
}

/// A whole figure.
#[derive(Debug, Clone, PartialEq)]
pub struct BoxPlot {
    /// Title above the plot.
    pub title: String,
    /// y axis caption (e.g. "position RMSE (m)").
    pub y_label: String,
    /// Groups from left to right.
    pub groups: Vec<BoxGroup>,
}

/// x position of every entry: groups one slot apart, entries one unit apart, from 1.
fn positions(plot: &BoxPlot) -> Vec<Vec<f64>> {
    let mut x = 0.0;
    plot.groups
        .iter()
        .map(|g| {
            let xs = g
                .entries
                .iter()
                .map(|_| {
                    x += 1.0;
                    x
                })
                .collect();
            x += 1.0;
            xs
        })
        .collect()
}

/// The highest value any box or point reaches.
fn top(plot: &BoxPlot) -> f64 {
    let entries = plot.groups.iter().flat_map(|g| &g.entries);
    entries
        .flat_map(|e| {
            let s = &e.summary;
            let ci = s.ci95().map_or(s.mean, |c| c.1);
            s.values.iter().copied().chain([s.mean + s.std, ci])
        })
        .fold(0.0, f64::max)
}

type Chart<'a> = ChartContext<
    'a,
    BitMapBackend<'a>,
    Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
>;

/// Outer box, inner box, mean line and trial points of one entry at `x`.
fn draw_entry(chart: &mut Chart<'_>, x: f64, s: &TrialSummary, color: RGBColor) -> Result<()> {
    let (lo, hi) = ((s.mean - s.std).max(0.0), s.mean + s.std);
    let outer = [(x - 0.36, lo), (x + 0.36, hi)];
    chart
        .draw_series([Rectangle::new(outer, color.mix(0.18).filled())])
        .map_err(plot_error)?;
    chart
        .draw_series([Rectangle::new(outer, color.stroke_width(2))])
        .map_err(plot_error)?;
    if let Some((c_lo, c_hi)) = s.ci95() {
        let inner = [(x - 0.22, c_lo.max(0.0)), (x + 0.22, c_hi)];
        chart
            .draw_series([Rectangle::new(inner, color.mix(0.55).filled())])
            .map_err(plot_error)?;
    }
    let mean = vec![(x - 0.36, s.mean), (x + 0.36, s.mean)];
    chart
        .draw_series([PathElement::new(mean, BLACK.stroke_width(3))])
        .map_err(plot_error)?;
    let n = s.values.len();
    let points = s.values.iter().enumerate().map(|(k, &v)| {
        let spread = if n > 1 {
            k as f64 / (n - 1) as f64 - 0.5
        } else {
            0.0
        };
        Circle::new((x + 0.4 * spread, v), 4, BLACK.mix(0.8).filled())
    });
    chart.draw_series(points).map_err(plot_error)?;
    Ok(())
}

/// Writes the labels under the boxes and groups, in pixel coordinates of `root`.
fn draw_labels(
    root: &DrawingArea<BitMapBackend<'_>, plotters::coord::Shift>,
    chart: &Chart<'_>,
    plot: &BoxPlot,
    xs: &[Vec<f64>],
) -> Result<()> {
    let centered =
        |size| TextStyle::from((FAMILY, size).into_font()).pos(Pos::new(HPos::Center, VPos::Top));
    for (g, group) in plot.groups.iter().enumerate() {
        for (e, entry) in group.entries.iter().enumerate() {
            let (px, py) = chart.backend_coord(&(xs[g][e], 0.0));
            root.draw(&Text::new(entry.label.clone(), (px, py + 8), centered(16)))
                .map_err(plot_error)?;
        }
        if let (Some(first), Some(last)) = (xs[g].first(), xs[g].last()) {
            let (px, py) = chart.backend_coord(&(0.5 * (first + last), 0.0));
            root.draw(&Text::new(group.label.clone(), (px, py + 32), centered(17)))
                .map_err(plot_error)?;
        }
    }
    Ok(())
}

/// Draws `plot` as a `width × height` PNG at `path`.
///
/// # Errors
/// [`Error::InvalidArgument`] for a plot without entries; [`Error::Io`] when drawing or writing
/// fails.
pub fn write_box_plot(path: &Path, plot: &BoxPlot, (width, height): (u32, u32)) -> Result<()> {
    ensure_font()?;
    let xs = positions(plot);
    let slots = xs.iter().flatten().fold(0.0, |a: f64, &b| a.max(b));
    if slots == 0.0 {
        return Err(Error::invalid(format!(
            "box plot {:?} has no entries",
            plot.title
        )));
    }
    let y_max = (top(plot) * 1.12).max(1e-3);
    let root = BitMapBackend::new(path, (width, height)).into_drawing_area();
    root.fill(&WHITE).map_err(plot_error)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(&plot.title, (FAMILY, 22))
        .margin(14)
        .x_label_area_size(62)
        .y_label_area_size(70)
        .build_cartesian_2d(0.3..slots + 0.7, 0.0..y_max)
        .map_err(plot_error)?;
    chart
        .configure_mesh()
        .disable_x_mesh()
        .disable_x_axis()
        .y_desc(plot.y_label.as_str())
        .label_style((FAMILY, 14))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(plot_error)?;
    for (g, group) in plot.groups.iter().enumerate() {
        for (e, entry) in group.entries.iter().enumerate() {
            draw_entry(&mut chart, xs[g][e], &entry.summary, series_color(e + 1))?;
        }
    }
    draw_labels(&root, &chart, plot, &xs)?;
    root.present().map_err(plot_error)?;
    Ok(())
}
