//! The picture of a signed-distance slice seen from above: every known cell filled with a
//! diverging colour for its distance (blue behind the surface, white on it, red in free space,
//! saturated at ±τ), unknown space grey, and the zero crossing drawn in black (docs/design.md
//! §18.4).
//!
//! Entry points: [`write_sdf_slice`], [`distance_color`].

use super::font::{ensure_font, plot_error, FAMILY};
use super::line_plot::equalize;
use super::sdf_field::DistanceField;
use octoslam::Result;
use plotters::prelude::*;
use std::path::Path;

/// Unknown space.
pub const UNKNOWN_GREY: RGBColor = RGBColor(170, 170, 170);
const NEGATIVE: (f64, f64, f64) = (33.0, 102.0, 172.0);
const ZERO: (f64, f64, f64) = (247.0, 247.0, 247.0);
const POSITIVE: (f64, f64, f64) = (178.0, 24.0, 43.0);

/// The diverging colour of distance `d` on the scale ±`tau`.
pub fn distance_color(d: f64, tau: f64) -> RGBColor {
    let t = if tau > 0.0 {
        (d / tau).clamp(-1.0, 1.0)
    } else {
        0.0
    };
    let end = if t < 0.0 { NEGATIVE } else { POSITIVE };
    let u = t.abs();
    let mix = |a: f64, b: f64| (a + u * (b - a)).round() as u8;
    RGBColor(mix(ZERO.0, end.0), mix(ZERO.1, end.1), mix(ZERO.2, end.2))
}

/// Draws `field` as a `width × height` PNG at `path` under `title`; returns the number of
/// zero-crossing segments drawn.
///
/// # Errors
/// [`octoslam::Error::Io`] when drawing or writing fails.
pub fn write_sdf_slice(
    path: &Path,
    title: &str,
    field: &DistanceField,
    (width, height): (u32, u32),
) -> Result<usize> {
    ensure_font()?;
    let (x0, y0) = field.origin;
    let (x1, y1) = (
        x0 + field.size.0 as f64 * field.cell,
        y0 + field.size.1 as f64 * field.cell,
    );
    let range = equalize(
        [(x0, x1), (y0, y1)],
        (f64::from(width) - 95.0, f64::from(height) - 105.0),
    );
    let root = BitMapBackend::new(path, (width, height)).into_drawing_area();
    root.fill(&WHITE).map_err(plot_error)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, (FAMILY, 22))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(55)
        .build_cartesian_2d(range[0].0..range[0].1, range[1].0..range[1].1)
        .map_err(plot_error)?;
    chart
        .plotting_area()
        .fill(&UNKNOWN_GREY)
        .map_err(plot_error)?;
    chart
        .configure_mesh()
        .x_desc("x (m)")
        .y_desc("y (m)")
        .label_style((FAMILY, 14))
        .disable_mesh()
        .draw()
        .map_err(plot_error)?;
    let s = field.cell;
    let cells = (0..field.size.1).flat_map(|j| (0..field.size.0).map(move |i| (i, j)));
    let squares = cells.filter_map(|(i, j)| {
        let d = field.get(i, j)?;
        let (cx, cy) = field.centre(i, j);
        let corners = [(cx - 0.5 * s, cy - 0.5 * s), (cx + 0.5 * s, cy + 0.5 * s)];
        Some(Rectangle::new(
            corners,
            distance_color(d, field.truncation).filled(),
        ))
    });
    chart.draw_series(squares).map_err(plot_error)?;
    let segments = field.zero_crossing();
    let lines = segments
        .iter()
        .map(|seg| PathElement::new(seg.to_vec(), BLACK.stroke_width(2)));
    chart.draw_series(lines).map_err(plot_error)?;
    root.present().map_err(plot_error)?;
    Ok(segments.len())
}
