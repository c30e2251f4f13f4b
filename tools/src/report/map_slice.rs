//! A map slice: the occupied voxels of an octree whose vertical extent overlaps an altitude band,
//! drawn from above as filled squares (x/y in m, equal aspect), with trajectories on top.
//!
//! Entry points: [`write_map_slice`], [`MapSlice`].

use super::font::{ensure_font, plot_error, FAMILY};
use super::line_plot::{equalize, padded_range};
use super::palette::series_color;
use super::Series;
use octoslam::octree::OcTree;
use octoslam::{Error, Result};
use plotters::prelude::*;
use std::path::Path;

/// What to draw.
#[derive(Debug, Clone)]
pub struct MapSlice<'a> {
    /// Title above the plot.
    pub title: String,
    /// The map.
    pub tree: &'a OcTree,
    /// Altitude band `(z_min, z_max)` (m, map frame).
    pub z_band: (f64, f64),
    /// Trajectories drawn over the voxels (series `i` in palette colour `i`).
    pub overlay: Vec<Series>,
}

/// `(x_min, y_min, x_max, y_max)` of every occupied leaf overlapping the band.
fn occupied_squares(tree: &OcTree, (z_lo, z_hi): (f64, f64)) -> Vec<[f64; 4]> {
    let keys = tree.key_space();
    tree.iter_leafs(0)
        .filter(|n| tree.params().is_occupied(n.value))
        .filter_map(|n| {
            let [x, y, z] = n.center(keys);
            let h = 0.5 * n.size(keys);
            (z + h > z_lo && z - h < z_hi).then_some([x - h, y - h, x + h, y + h])
        })
        .collect()
}

/// Draws `slice` as a `width × height` PNG at `path`; returns the number of voxels drawn.
///
/// # Errors
/// [`Error::InvalidArgument`] for an empty or inverted band, or when there is neither a voxel
/// nor a trajectory point to draw; [`Error::Io`] when drawing or writing fails.
pub fn write_map_slice(
    path: &Path,
    slice: &MapSlice<'_>,
    (width, height): (u32, u32),
) -> Result<usize> {
    let (z_lo, z_hi) = slice.z_band;
    if !(z_lo.is_finite() && z_hi.is_finite() && z_lo < z_hi) {
        return Err(Error::invalid(format!("map slice band {z_lo} .. {z_hi} m")));
    }
    ensure_font()?;
    let squares = occupied_squares(slice.tree, slice.z_band);
    let corners = squares.iter().flat_map(|s| [(s[0], s[1]), (s[2], s[3])]);
    let lines = slice.overlay.iter().flat_map(|s| s.points.iter().copied());
    let range = padded_range(corners.chain(lines), 1.0)
        .ok_or_else(|| Error::invalid(format!("map slice {:?}: nothing to draw", slice.title)))?;
    let range = equalize(range, (f64::from(width) - 95.0, f64::from(height) - 105.0));
    let root = BitMapBackend::new(path, (width, height)).into_drawing_area();
    root.fill(&WHITE).map_err(plot_error)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(&slice.title, (FAMILY, 22))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(55)
        .build_cartesian_2d(range[0].0..range[0].1, range[1].0..range[1].1)
        .map_err(plot_error)?;
    chart
        .configure_mesh()
        .x_desc("x (m)")
        .y_desc("y (m)")
        .label_style((FAMILY, 14))
        .light_line_style(RGBColor(240, 240, 240))
        .draw()
        .map_err(plot_error)?;
    let fill = RGBColor(90, 90, 90).filled();
    let boxes = squares
        .iter()
        .map(|s| Rectangle::new([(s[0], s[1]), (s[2], s[3])], fill));
    chart.draw_series(boxes).map_err(plot_error)?;
    for (i, s) in slice.overlay.iter().enumerate() {
        let color = series_color(i);
        let points = s
            .points
            .iter()
            .copied()
            .filter(|(x, y)| x.is_finite() && y.is_finite());
        chart
            .draw_series(LineSeries::new(points, color.stroke_width(2)))
            .map_err(plot_error)?
            .label(s.label.as_str())
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(3))
            });
    }
    if !slice.overlay.is_empty() {
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font((FAMILY, 14))
            .draw()
            .map_err(plot_error)?;
    }
    root.present().map_err(plot_error)?;
    Ok(squares.len())
}
