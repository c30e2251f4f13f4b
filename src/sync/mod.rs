//! Sensor synchronisation: IMU attitudes, altitude readings and odometry matched to scan stamps
//! (docs/design.md §17.2, with the IMU line fit of §13). One implementation serves the offline
//! replay (`octoslam run` and the demo, over whole sorted streams) and the online case (the ROS
//! node, through the C++ facade's `octoslam::SensorSync`, or the C ABI's
//! `octoslam_sensor_sync`), so both give every scan the same inputs.
//!
//! Entry points:
//! - over sorted slices: [`attitude_at`], [`altitude_at`], [`pose_at`] (interpolation, never
//!   extrapolated), [`odometry_increment`], [`nearest`], [`attitude_fit_at`] (roll and pitch
//!   from a line through the IMU samples around a stamp), and the per-scan rules
//!   [`attitude_for_scan`] / [`altitude_for_scan`] (fit or interpolation, else the nearest
//!   reading within a tolerance);
//! - online: [`SensorSync`] with [`SyncConfig`] over bounded [`StampBuffer`]s ([`PushResult`]);
//! - types: [`StampedPose`], [`Stamped`].

mod attitude_fit;
mod interpolate;
mod scan_inputs;
mod sensor_sync;
mod stamp_buffer;
mod stamped_pose;

pub use attitude_fit::attitude_fit_at;
pub use interpolate::{altitude_at, attitude_at, nearest, odometry_increment, pose_at};
pub use scan_inputs::{altitude_for_scan, attitude_for_scan};
pub use sensor_sync::{SensorSync, SyncConfig};
pub use stamp_buffer::{PushResult, StampBuffer};
pub use stamped_pose::{Stamped, StampedPose};
