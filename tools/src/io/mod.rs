//! Data in and out: CARMEN logs, TUM trajectories, ROS 1 bags, and stamp interpolation.
//!
//! Entry points:
//! - [`read_carmen`] / [`read_carmen_file`] → [`CarmenLog`]: scans, odometry, the log's poses and
//!   odometry motion priors between consecutive scans (`FLASER`, `ROBOTLASER1`, `RAWLASER1`,
//!   `ODOM`; plain or gzip).
//! - [`read_tum`] / [`write_tum`] (and `_file` variants): `t x y z qx qy qz qw` trajectories.
//! - [`attitude_at`], [`altitude_at`], [`pose_at`]: values interpolated to a stamp;
//!   [`odometry_increment`]: the odometry motion prior between two stamps;
//!   [`attitude_fit_at`]: roll and pitch from a line fitted through the IMU samples around a stamp;
//!   [`StampedPose`]: re-exported from the core's [`octoslam::sync`], which the ROS node uses
//!   too (one implementation of the stamp matching).
//! - [`read_sensor_log`] / [`read_sensor_log_with`] → [`SensorLog`]: the typed sensor streams of
//!   one or more ROS 1 bags, streamed chunk by chunk within a [`MemoryBudget`];
//!   [`read_bag_messages`]: the raw messages of chosen topics.
//! - [`BagWriter`] and [`write_sensor_log`]: ROS bag format 2.0 output.
//! - [`Outputs`], [`write_atomic`], [`replace_with`]: output paths checked before any work
//!   (never an input, known extension, writable directory) and written atomically.
//! - [`ros_msg`]: the ROS message structs with hand-written, bounds-checked (de)serialization;
//!   [`msg_defs`]: their type names, md5sums and definitions.

mod bag_chunk;
mod bag_decode;
mod bag_header;
mod bag_read;
mod bag_record;
mod bag_write;
mod budget;
mod carmen;
mod carmen_line;
mod line_reader;
pub mod msg_defs;
mod output;
mod ros_convert;
pub mod ros_msg;
mod ros_wire;
mod sensor_log;
mod tf_lookup;
mod tum;

pub use bag_decode::{read_sensor_log, read_sensor_log_bytes, read_sensor_log_with};
pub use bag_read::{read_bag_messages, read_bag_messages_with, BagMessage};
pub(crate) use bag_write::single_chunk_bag;
pub use bag_write::BagWriter;
pub use budget::{parse_bytes, MemoryBudget, DEFAULT_MAX_MEMORY, MAX_CHUNK_BYTES};
pub use carmen::{
    read_carmen, read_carmen_file, CarmenLog, CarmenOptions, CarmenScan, OdometrySource,
};
pub use msg_defs::MsgDef;
pub use octoslam::sync::{
    altitude_at, attitude_at, attitude_fit_at, odometry_increment, pose_at, StampedPose,
};
pub use output::{replace_with, write_atomic, Outputs};
pub use ros_convert::{iso3_to_pose, pose_to_iso3};
pub use ros_wire::{RosTime, WireReader, WireWriter};
pub use sensor_log::{write_sensor_log, BagTopics, SensorLog};
pub use tum::{read_tum, read_tum_file, write_tum, write_tum_file};
