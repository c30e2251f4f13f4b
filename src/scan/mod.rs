//! Sensor inputs: laser scans, attitude, altitude, motion priors, and their conversion to 3D
//! endpoints (`T ⊗ d`, spec `slam.md` §2).
//!
//! Entry points: [`LaserScan`], [`Attitude`], [`Altitude`], [`MotionPrior`].

mod attitude;
mod laser_scan;
mod motion_prior;

pub use attitude::{Altitude, AltitudeKind, Attitude};
pub use laser_scan::LaserScan;
pub use motion_prior::MotionPrior;
