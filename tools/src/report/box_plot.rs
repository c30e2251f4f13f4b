//! Box plots in the style of the paper's Fig. 2: per method, a middle line at the mean, an inner
//! box for the 95 % confidence interval, an outer box for ± one standard deviation, and a point
//! for every trial.
//!
//! Entry points: [`write_box_plot`], [`BoxPlot`], [`BoxGroup`], [`BoxEntry`].

use super::font::{ensure_font, plot_error, FAMILY};
use super::palette::series_color;
use crate::eval::TrialSummary;
use octoslam::{Error, Result};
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
    /// Logarithmic y axis (for results that span decades, e.g. with diverged trials); box
    /// edges at or below zero are drawn at half the smallest positive value.
    pub log_y: bool,
}

impl BoxPlot {
    /// Whether the trial values span more than a factor 30 (a log axis reads better then).
    pub fn spans_decades(&self) -> bool {
        let values = self
            .groups
            .iter()
            .flat_map(|g| &g.entries)
            .flat_map(|e| &e.summary.values);
        let (lo, hi) = values
            .filter(|v| **v > 0.0)
            .fold((f64::INFINITY, 0.0f64), |(lo, hi), &v| {
                (lo.min(v), hi.max(v))
            });
        hi > 30.0 * lo
    }
}

/// The y mapping: identity, or log10 above a floor.
#[derive(Clone, Copy)]
struct Scale {
    log: bool,
    floor: f64,
}

impl Scale {
    fn new(plot: &BoxPlot) -> Self {
        let values = plot
            .groups
            .iter()
            .flat_map(|g| &g.entries)
            .flat_map(|e| &e.summary.values);
        let smallest = values
            .copied()
            .filter(|v| *v > 0.0)
            .fold(f64::INFINITY, f64::min);
        let floor = if smallest.is_finite() {
            0.5 * smallest
        } else {
            1e-3
        };
        Scale {
            log: plot.log_y,
            floor,
        }
    }
    fn y(self, v: f64) -> f64 {
        if self.log {
            v.max(self.floor).log10()
        } else {
            v.max(0.0)
        }
    }
    /// The axis range for values up to `top`.
    fn range(self, top: f64) -> std::ops::Range<f64> {
        if self.log {
            let (lo, hi) = (self.y(self.floor), self.y(top.max(self.floor * 10.0)));
            lo..hi + 0.08 * (hi - lo)
        } else {
            0.0..(top * 1.12).max(1e-3)
        }
    }
    /// Tick label text for axis value `y`.
    fn label(self, y: f64) -> String {
        let v = if self.log { 10f64.powf(y) } else { y };
        let digits = if v != 0.0 && v.abs() < 0.1 {
            3
        } else if v.abs() < 10.0 {
            2
        } else {
            0
        };
        format!("{v:.digits$}")
    }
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
fn draw_entry(
    chart: &mut Chart<'_>,
    x: f64,
    s: &TrialSummary,
    color: RGBColor,
    sc: Scale,
) -> Result<()> {
    let (lo, hi) = (sc.y(s.mean - s.std), sc.y(s.mean + s.std));
    let outer = [(x - 0.36, lo), (x + 0.36, hi)];
    chart
        .draw_series([Rectangle::new(outer, color.mix(0.18).filled())])
        .map_err(plot_error)?;
    chart
        .draw_series([Rectangle::new(outer, color.stroke_width(2))])
        .map_err(plot_error)?;
    if let Some((c_lo, c_hi)) = s.ci95() {
        let inner = [(x - 0.22, sc.y(c_lo)), (x + 0.22, sc.y(c_hi))];
        chart
            .draw_series([Rectangle::new(inner, color.mix(0.55).filled())])
            .map_err(plot_error)?;
    }
    let mean = vec![(x - 0.36, sc.y(s.mean)), (x + 0.36, sc.y(s.mean))];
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
        Circle::new((x + 0.4 * spread, sc.y(v)), 4, BLACK.mix(0.8).filled())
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
    y_min: f64,
) -> Result<()> {
    let centered =
        |size| TextStyle::from((FAMILY, size).into_font()).pos(Pos::new(HPos::Center, VPos::Top));
    for (g, group) in plot.groups.iter().enumerate() {
        for (e, entry) in group.entries.iter().enumerate() {
            let (px, py) = chart.backend_coord(&(xs[g][e], y_min));
            root.draw(&Text::new(entry.label.clone(), (px, py + 8), centered(16)))
                .map_err(plot_error)?;
        }
        if let (Some(first), Some(last)) = (xs[g].first(), xs[g].last()) {
            let (px, py) = chart.backend_coord(&(0.5 * (first + last), y_min));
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
    let scale = Scale::new(plot);
    let y_range = scale.range(top(plot));
    let y_min = y_range.start;
    let root = BitMapBackend::new(path, (width, height)).into_drawing_area();
    root.fill(&WHITE).map_err(plot_error)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(&plot.title, (FAMILY, 22))
        .margin(14)
        .x_label_area_size(62)
        .y_label_area_size(70)
        .build_cartesian_2d(0.3..slots + 0.7, y_range)
        .map_err(plot_error)?;
    chart
        .configure_mesh()
        .disable_x_mesh()
        .disable_x_axis()
        .y_desc(plot.y_label.as_str())
        .y_label_formatter(&|y| scale.label(*y))
        .label_style((FAMILY, 14))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(plot_error)?;
    for (g, group) in plot.groups.iter().enumerate() {
        for (e, entry) in group.entries.iter().enumerate() {
            draw_entry(
                &mut chart,
                xs[g][e],
                &entry.summary,
                series_color(e + 1),
                scale,
            )?;
        }
    }
    draw_labels(&root, &chart, plot, &xs, y_min)?;
    root.present().map_err(plot_error)?;
    Ok(())
}
