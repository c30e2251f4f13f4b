//! Data in and out: CARMEN logs, TUM trajectories, ROS 1 bags, and stamp interpolation.
//!
//! Entry points:
//! - [`read_carmen`] / [`read_carmen_file`] → [`CarmenLog`]: scans, odometry, the log's poses and
//!   odometry motion priors between consecutive scans (`FLASER`, `ROBOTLASER1`, `RAWLASER1`,
//!   `ODOM`; plain or gzip).
//! - [`read_tum`] / [`write_tum`] (and `_file` variants): `t x y z qx qy qz qw` trajectories.
//! - [`attitude_at`], [`altitude_at`], [`pose_at`]: values interpolated to a stamp.
//! - [`read_sensor_log`] → [`SensorLog`]: the typed sensor streams of one or more ROS 1 bags.
//! - [`BagWriter`] and [`write_sensor_log`]: ROS bag format 2.0 output.
//! - [`ros_msg`]: the ROS message structs with hand-written, bounds-checked (de)serialization.

mod carmen;
mod carmen_line;
mod interpolate;
mod msg_defs;
mod ros_convert;
pub mod ros_msg;
mod ros_wire;
mod stamped_pose;
mod tum;

pub use carmen::{
    read_carmen, read_carmen_file, CarmenLog, CarmenOptions, CarmenScan, OdometrySource,
};
pub use interpolate::{altitude_at, attitude_at, pose_at};
pub use msg_defs::MsgDef;
pub use ros_convert::{iso3_to_pose, pose_to_iso3};
pub use ros_wire::{RosTime, WireReader, WireWriter};
pub use stamped_pose::StampedPose;
pub use tum::{read_tum, read_tum_file, write_tum, write_tum_file};
