//! Evaluation: how far an estimated trajectory is from a reference (docs/design.md §16,
//! eqs. (36)–(37)).
//!
//! Entry points:
//! - [`associate`] / [`associate_poses`] → [`Matched`] pairs: TUM's `associate.py` matching by
//!   stamp (greedy, closest first, each pose used once, within a maximum difference).
//! - [`position_errors`], [`position_rmse`]: the paper's measure, per trial the RMSE over all
//!   scans of the Euclidean distance between true and localized position.
//! - [`TrialSummary`]: mean, sample standard deviation and 95 % confidence interval (Student's
//!   t, [`t_quantile_975`]) over trials, with each trial's value.
//! - [`ate`] with [`AteOptions`]: absolute trajectory error after an optional SE(3) alignment
//!   ([`align_se3`], Umeyama/Horn).
//! - [`rpe`] with [`RpeOptions`]: relative pose error over a fixed path distance, evo's
//!   conventions.
//! - [`keyframe_error`]: relative error between consecutive keyframes of a CARMEN corrected log
//!   (Kümmerle et al. 2009), translational (m) and rotational (deg), mean ± std.
//! - [`ErrorStats`]: rmse / mean / median / std / min / max of a list of errors (evo's set).
//! - [`map_quality`] → [`MapQuality`]: precision, recall and mean surface distance of an octree
//!   against a world's true surface, over the samples a flight observed ([`SurfaceReference`]);
//!   [`PointGrid`], the exact radius query it is built on.

mod align;
mod associate;
mod ate;
mod error_stats;
mod keyframe;
mod map_quality;
mod point_grid;
mod position;
mod rpe;
mod t_dist;
mod trials;

pub use align::{align_se3, apply_alignment};
pub use associate::{associate, associate_poses, Matched, DEFAULT_MAX_DIFF_S};
pub use ate::{ate, AteOptions, AteResult};
pub use error_stats::ErrorStats;
pub use keyframe::{keyframe_error, KeyframeError};
pub use map_quality::{
    map_quality, occupied_centres, voxel_tolerance, MapQuality, SurfaceReference,
};
pub use point_grid::PointGrid;
pub use position::{position_errors, position_rmse};
pub use rpe::{rpe, RpeOptions, RpeResult};
pub use t_dist::t_quantile_975;
pub use trials::TrialSummary;
