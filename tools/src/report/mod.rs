//! Reports: PNG plots drawn with `plotters` (pure-Rust bitmap backend, text in the embedded
//! DejaVu Sans, so no system library or font is needed) and a Markdown summary writer.
//!
//! Entry points:
//! - [`write_box_plot`] ([`BoxPlot`], [`BoxGroup`], [`BoxEntry`]): the paper's Fig. 2 style —
//!   mean (middle line), 95 % confidence interval (inner box), standard deviation (outer box),
//!   each trial's value (points).
//! - [`write_line_plot`] ([`LinePlot`], [`Series`]): top-view trajectories (equal aspect) and
//!   error over time.
//! - [`write_map_slice`] ([`MapSlice`]): the occupied voxels of an octree within an altitude
//!   band, seen from above, with trajectories on top.
//! - [`write_map_view`] ([`MapView`], [`Camera`], [`ViewStats`]): the occupied voxels of an
//!   octree as cubes shaded by height under an orthographic camera, with trajectories on top.
//! - [`DistanceField`] (a signed-distance slice as a grid), [`write_sdf_slice`] (seen from
//!   above: diverging colours, grey unknown, the zero crossing) and [`write_sdf_height_field`]
//!   (the distance as a surface over x, y).
//! - [`Markdown`]: a small Markdown document builder; [`trial_row`] / [`TRIAL_COLUMNS`] format
//!   trial statistics for it, [`text_table`] for the terminal.
//! - [`check_png`]: structural validation of a PNG file (chunks, CRCs, image data size).

mod box_plot;
mod font;
mod line_plot;
mod map_slice;
mod map_view;
mod markdown;
mod palette;
mod png_check;
mod sdf_field;
mod sdf_height;
mod sdf_slice;
mod table;

#[cfg(test)]
mod plot_tests;
#[cfg(test)]
mod sdf_tests;

pub use box_plot::{write_box_plot, BoxEntry, BoxGroup, BoxPlot};
pub use line_plot::{write_line_plot, LinePlot, Series};
pub use map_slice::{write_map_slice, MapSlice};
pub use map_view::{write_map_view, Camera, MapView, ViewStats};
pub use markdown::Markdown;
pub use png_check::check_png;
pub use sdf_field::{DistanceField, MAX_FIELD_SIDE};
pub use sdf_height::write_sdf_height_field;
pub use sdf_slice::{distance_color, write_sdf_slice};
pub use table::{text_table, trial_row, TRIAL_COLUMNS};
