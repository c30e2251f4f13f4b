//! Sensor inputs: laser scans, attitude, altitude, motion priors, and their conversion to 3D
//! endpoints (`T ⊗ d`, docs/design.md §3.2, eq. (4)).
//!
//! Entry points: [`LaserScan`], [`Attitude`], [`Altitude`], [`MotionPrior`], [`filter_scan`]
//! (beams → laser-frame endpoints), [`PlanarPose`] and [`project_to_map`] (`T ⊗ d`),
//! [`down_project`] (the 2D baseline).

mod attitude;
mod endpoints;
mod filter;
mod laser_scan;
mod motion_prior;

pub use attitude::{Altitude, AltitudeKind, Attitude};
pub use endpoints::{
    down_project, points_in_stabilized, project_to_map, stabilized_from_laser, PlanarPose,
    PlanarTransform,
};
pub use filter::{filter_scan, FilterConfig, FilteredScan, SkipCounts};
pub use laser_scan::LaserScan;
pub use motion_prior::MotionPrior;
