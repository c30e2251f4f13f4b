//! The height-field view of a 2D signed-distance slice: the distance drawn as a surface over
//! the x–y plane in perspective, each patch coloured as in [`super::write_sdf_slice`], unknown
//! space left out (docs/design.md §18.4). The zero crossing is where the surface passes through
//! the grey plane d = 0.
//!
//! Entry point: [`write_sdf_height_field`].

use super::font::{ensure_font, plot_error, FAMILY};
use super::sdf_field::DistanceField;
use super::sdf_slice::distance_color;
use octoslam::{Error, Result};
use plotters::prelude::*;
use std::path::Path;

/// Most patches per side (the field is sampled every `⌈side / this⌉` cells).
pub const MAX_PATCHES_PER_SIDE: usize = 120;

/// One patch: its corners (x, d, y) and its mean distance.
type Patch = ([(f64, f64, f64); 4], f64);

fn patches(field: &DistanceField) -> Vec<Patch> {
    let step = field
        .size
        .0
        .max(field.size.1)
        .div_ceil(MAX_PATCHES_PER_SIDE)
        .max(1);
    let mut out = Vec::new();
    for j in (0..field.size.1.saturating_sub(step)).step_by(step) {
        for i in (0..field.size.0.saturating_sub(step)).step_by(step) {
            let corners = [(i, j), (i + step, j), (i + step, j + step), (i, j + step)];
            let d: Option<Vec<f64>> = corners.iter().map(|&(a, b)| field.get(a, b)).collect();
            let Some(d) = d else { continue };
            let mut points = [(0.0, 0.0, 0.0); 4];
            for (k, &(a, b)) in corners.iter().enumerate() {
                let (x, y) = field.centre(a, b);
                points[k] = (x, d[k], y);
            }
            out.push((points, d.iter().sum::<f64>() / 4.0));
        }
    }
    out
}

/// Draws `field` as a `width × height` PNG at `path` under `title`; returns the number of
/// patches drawn.
///
/// # Errors
/// [`Error::InvalidArgument`] when no four neighbouring samples are known,
/// [`Error::Io`] when drawing or writing fails.
pub fn write_sdf_height_field(
    path: &Path,
    title: &str,
    field: &DistanceField,
    (width, height): (u32, u32),
) -> Result<usize> {
    let mut patches = patches(field);
    if patches.is_empty() {
        return Err(Error::invalid(format!("{title}: no known patch to draw")));
    }
    ensure_font()?;
    let (x0, y0) = field.origin;
    let (x1, y1) = (
        x0 + field.size.0 as f64 * field.cell,
        y0 + field.size.1 as f64 * field.cell,
    );
    let tau = field.truncation;
    let root = BitMapBackend::new(path, (width, height)).into_drawing_area();
    root.fill(&WHITE).map_err(plot_error)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, (FAMILY, 22))
        .margin(12)
        .margin_top(45)
        .build_cartesian_3d(x0..x1, -tau..tau, y0..y1)
        .map_err(plot_error)?;
    chart.with_projection(|mut p| {
        p.pitch = 0.4;
        p.yaw = 0.6;
        p.scale = 0.8;
        p.into_matrix()
    });
    chart
        .configure_axes()
        .label_style((FAMILY, 12))
        .light_grid_style(RGBColor(235, 235, 235))
        .max_light_lines(2)
        .draw()
        .map_err(plot_error)?;
    let plane = [(x0, 0.0, y0), (x1, 0.0, y0), (x1, 0.0, y1), (x0, 0.0, y1)];
    chart
        .draw_series(std::iter::once(Polygon::new(
            plane.to_vec(),
            RGBColor(200, 200, 200).mix(0.5),
        )))
        .map_err(plot_error)?;
    let depth = |p: &Patch| {
        let c =
            p.0.iter()
                .fold((0.0, 0.0, 0.0), |s, q| (s.0 + q.0, s.1 + q.1, s.2 + q.2));
        chart
            .as_coord_spec()
            .projected_depth(&(c.0 / 4.0), &(c.1 / 4.0), &(c.2 / 4.0))
    };
    patches.sort_by_cached_key(|p| std::cmp::Reverse(depth(p)));
    let n = patches.len();
    let polygons = patches
        .into_iter()
        .map(|(points, d)| Polygon::new(points.to_vec(), distance_color(d, tau).filled()));
    chart.draw_series(polygons).map_err(plot_error)?;
    root.present().map_err(plot_error)?;
    Ok(n)
}
