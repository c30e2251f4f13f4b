//! Hand-written ROS 1 (de)serialization of the messages octoslam reads from and writes to bags:
//! `std_msgs/Header`, `sensor_msgs/LaserScan`, `sensor_msgs/Imu`, `sensor_msgs/Range`,
//! `nav_msgs/Odometry`, `geometry_msgs/PoseStamped`, `tf2_msgs/TFMessage`. The structs mirror the
//! ROS fields one to one; conversions to octoslam's sensor types live in `ros_convert`.
//!
//! Every decode is bounds-checked and rejects trailing bytes ([`octoslam::Error::Format`]); it never
//! panics and never allocates more than the input could hold.
//!
//! Entry points: the [`RosMessage`] trait (`decode`, `encode`, `DEF`) and the message structs.

use super::msg_defs::{self, MsgDef};
use super::ros_wire::{RosTime, WireReader, WireWriter};
use octoslam::Result;

/// A ROS 1 message type that octoslam can decode and encode.
pub trait RosMessage: Sized {
    /// Type name, md5sum and full definition.
    const DEF: MsgDef;
    /// Reads the fields from `r`.
    ///
    /// # Errors
    /// [`octoslam::Error::Format`] on truncated input.
    fn read(r: &mut WireReader<'_>) -> Result<Self>;
    /// Appends the serialized fields to `w`.
    ///
    /// # Errors
    /// [`octoslam::Error::InvalidArgument`] when a string or array exceeds 2³² − 1 elements.
    fn write(&self, w: &mut WireWriter) -> Result<()>;

    /// Decodes one whole serialized message.
    ///
    /// # Errors
    /// [`octoslam::Error::Format`] when `bytes` is truncated or longer than the message.
    fn decode(bytes: &[u8]) -> Result<Self> {
        let mut r = WireReader::new(bytes);
        let msg = Self::read(&mut r)?;
        r.finish()?;
        Ok(msg)
    }

    /// Serializes the message.
    ///
    /// # Errors
    /// As [`RosMessage::write`].
    fn encode(&self) -> Result<Vec<u8>> {
        let mut w = WireWriter::default();
        self.write(&mut w)?;
        Ok(w.buf)
    }
}

/// `std_msgs/Header`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Header {
    /// Sequence number.
    pub seq: u32,
    /// Acquisition time.
    pub stamp: RosTime,
    /// Frame the data is expressed in.
    pub frame_id: String,
}

impl Header {
    fn read(r: &mut WireReader<'_>) -> Result<Self> {
        Ok(Header {
            seq: r.u32()?,
            stamp: r.time()?,
            frame_id: r.string()?,
        })
    }
    fn write(&self, w: &mut WireWriter) -> Result<()> {
        w.u32(self.seq);
        w.time(self.stamp);
        w.string(&self.frame_id)
    }
}

/// `geometry_msgs/Pose` (also the layout of `geometry_msgs/Transform`).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Pose {
    /// Position / translation (m).
    pub position: [f64; 3],
    /// Orientation quaternion (x, y, z, w).
    pub orientation: [f64; 4],
}

impl Pose {
    fn read(r: &mut WireReader<'_>) -> Result<Self> {
        Ok(Pose {
            position: r.f64_fixed()?,
            orientation: r.f64_fixed()?,
        })
    }
    fn write(&self, w: &mut WireWriter) {
        w.f64_fixed(&self.position);
        w.f64_fixed(&self.orientation);
    }
}

/// `sensor_msgs/LaserScan`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct LaserScanMsg {
    /// Header; `stamp` is the time of the first beam.
    pub header: Header,
    /// Angle of the first beam (rad).
    pub angle_min: f32,
    /// Angle of the last beam (rad).
    pub angle_max: f32,
    /// Angle between beams (rad).
    pub angle_increment: f32,
    /// Time between beams (s).
    pub time_increment: f32,
    /// Time between scans (s).
    pub scan_time: f32,
    /// Minimum valid range (m).
    pub range_min: f32,
    /// Maximum valid range (m).
    pub range_max: f32,
    /// Ranges (m).
    pub ranges: Vec<f32>,
    /// Intensities (device units), empty or one per beam.
    pub intensities: Vec<f32>,
}

impl RosMessage for LaserScanMsg {
    const DEF: MsgDef = msg_defs::LASER_SCAN;
    fn read(r: &mut WireReader<'_>) -> Result<Self> {
        Ok(LaserScanMsg {
            header: Header::read(r)?,
            angle_min: r.f32()?,
            angle_max: r.f32()?,
            angle_increment: r.f32()?,
            time_increment: r.f32()?,
            scan_time: r.f32()?,
            range_min: r.f32()?,
            range_max: r.f32()?,
            ranges: r.f32_seq()?,
            intensities: r.f32_seq()?,
        })
    }
    fn write(&self, w: &mut WireWriter) -> Result<()> {
        self.header.write(w)?;
        for v in [
            self.angle_min,
            self.angle_max,
            self.angle_increment,
            self.time_increment,
        ] {
            w.f32(v);
        }
        for v in [self.scan_time, self.range_min, self.range_max] {
            w.f32(v);
        }
        w.f32_seq(&self.ranges)?;
        w.f32_seq(&self.intensities)
    }
}

/// `sensor_msgs/Imu`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ImuMsg {
    /// Header.
    pub header: Header,
    /// Orientation quaternion (x, y, z, w) of the IMU frame in a gravity-aligned frame.
    pub orientation: [f64; 4],
    /// Row-major covariance; element 0 = −1 means "no orientation estimate".
    pub orientation_covariance: [f64; 9],
    /// Angular velocity in the IMU frame (rad/s).
    pub angular_velocity: [f64; 3],
    /// Row-major covariance; element 0 = −1 means "no angular velocity".
    pub angular_velocity_covariance: [f64; 9],
    /// Linear acceleration in the IMU frame (m/s²).
    pub linear_acceleration: [f64; 3],
    /// Row-major covariance; element 0 = −1 means "no linear acceleration".
    pub linear_acceleration_covariance: [f64; 9],
}

impl RosMessage for ImuMsg {
    const DEF: MsgDef = msg_defs::IMU;
    fn read(r: &mut WireReader<'_>) -> Result<Self> {
        Ok(ImuMsg {
            header: Header::read(r)?,
            orientation: r.f64_fixed()?,
            orientation_covariance: r.f64_fixed()?,
            angular_velocity: r.f64_fixed()?,
            angular_velocity_covariance: r.f64_fixed()?,
            linear_acceleration: r.f64_fixed()?,
            linear_acceleration_covariance: r.f64_fixed()?,
        })
    }
    fn write(&self, w: &mut WireWriter) -> Result<()> {
        self.header.write(w)?;
        w.f64_fixed(&self.orientation);
        w.f64_fixed(&self.orientation_covariance);
        w.f64_fixed(&self.angular_velocity);
        w.f64_fixed(&self.angular_velocity_covariance);
        w.f64_fixed(&self.linear_acceleration);
        w.f64_fixed(&self.linear_acceleration_covariance);
        Ok(())
    }
}

/// `sensor_msgs/Range`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct RangeMsg {
    /// Header.
    pub header: Header,
    /// 0 = ultrasound, 1 = infrared.
    pub radiation_type: u8,
    /// Arc of the reading (rad).
    pub field_of_view: f32,
    /// Minimum range (m).
    pub min_range: f32,
    /// Maximum range (m).
    pub max_range: f32,
    /// The reading (m); REP 117: +Inf = nothing in range, −Inf = too close.
    pub range: f32,
}

impl RosMessage for RangeMsg {
    const DEF: MsgDef = msg_defs::RANGE;
    fn read(r: &mut WireReader<'_>) -> Result<Self> {
        Ok(RangeMsg {
            header: Header::read(r)?,
            radiation_type: r.u8()?,
            field_of_view: r.f32()?,
            min_range: r.f32()?,
            max_range: r.f32()?,
            range: r.f32()?,
        })
    }
    fn write(&self, w: &mut WireWriter) -> Result<()> {
        self.header.write(w)?;
        w.u8(self.radiation_type);
        for v in [
            self.field_of_view,
            self.min_range,
            self.max_range,
            self.range,
        ] {
            w.f32(v);
        }
        Ok(())
    }
}

/// `nav_msgs/Odometry` (`PoseWithCovariance` and `TwistWithCovariance` flattened).
#[derive(Debug, Clone, PartialEq)]
pub struct OdometryMsg {
    /// Header; `frame_id` is the odometry frame.
    pub header: Header,
    /// The moving frame (usually `base_link`).
    pub child_frame_id: String,
    /// Pose of `child_frame_id` in `header.frame_id`.
    pub pose: Pose,
    /// Row-major 6×6 covariance of the pose.
    pub pose_covariance: [f64; 36],
    /// Linear velocity in `child_frame_id` (m/s).
    pub linear_velocity: [f64; 3],
    /// Angular velocity in `child_frame_id` (rad/s).
    pub angular_velocity: [f64; 3],
    /// Row-major 6×6 covariance of the twist.
    pub twist_covariance: [f64; 36],
}

impl Default for OdometryMsg {
    fn default() -> Self {
        OdometryMsg {
            header: Header::default(),
            child_frame_id: String::new(),
            pose: Pose::default(),
            pose_covariance: [0.0; 36],
            linear_velocity: [0.0; 3],
            angular_velocity: [0.0; 3],
            twist_covariance: [0.0; 36],
        }
    }
}

impl RosMessage for OdometryMsg {
    const DEF: MsgDef = msg_defs::ODOMETRY;
    fn read(r: &mut WireReader<'_>) -> Result<Self> {
        Ok(OdometryMsg {
            header: Header::read(r)?,
            child_frame_id: r.string()?,
            pose: Pose::read(r)?,
            pose_covariance: r.f64_fixed()?,
            linear_velocity: r.f64_fixed()?,
            angular_velocity: r.f64_fixed()?,
            twist_covariance: r.f64_fixed()?,
        })
    }
    fn write(&self, w: &mut WireWriter) -> Result<()> {
        self.header.write(w)?;
        w.string(&self.child_frame_id)?;
        self.pose.write(w);
        w.f64_fixed(&self.pose_covariance);
        w.f64_fixed(&self.linear_velocity);
        w.f64_fixed(&self.angular_velocity);
        w.f64_fixed(&self.twist_covariance);
        Ok(())
    }
}

/// `geometry_msgs/PoseStamped`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct PoseStampedMsg {
    /// Header; `frame_id` is the frame the pose is expressed in.
    pub header: Header,
    /// The pose.
    pub pose: Pose,
}

impl RosMessage for PoseStampedMsg {
    const DEF: MsgDef = msg_defs::POSE_STAMPED;
    fn read(r: &mut WireReader<'_>) -> Result<Self> {
        Ok(PoseStampedMsg {
            header: Header::read(r)?,
            pose: Pose::read(r)?,
        })
    }
    fn write(&self, w: &mut WireWriter) -> Result<()> {
        self.header.write(w)?;
        self.pose.write(w);
        Ok(())
    }
}

/// `geometry_msgs/TransformStamped`: `header.frame_id` = parent, `transform` = parent_from_child.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct TransformStampedMsg {
    /// Header; `frame_id` is the parent frame.
    pub header: Header,
    /// The child frame.
    pub child_frame_id: String,
    /// parent_from_child (translation, rotation); same layout as [`Pose`].
    pub transform: Pose,
}

/// `tf2_msgs/TFMessage`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct TfMessageMsg {
    /// The transforms.
    pub transforms: Vec<TransformStampedMsg>,
}

/// Smallest serialized `TransformStamped`: header (4 + 8 + 4) + child (4) + 7 × f64.
const MIN_TRANSFORM_STAMPED_BYTES: usize = 20 + 4 + 56;

impl RosMessage for TfMessageMsg {
    const DEF: MsgDef = msg_defs::TF_MESSAGE;
    fn read(r: &mut WireReader<'_>) -> Result<Self> {
        let n = r.seq_len(MIN_TRANSFORM_STAMPED_BYTES)?;
        let mut transforms = Vec::with_capacity(n);
        for _ in 0..n {
            transforms.push(TransformStampedMsg {
                header: Header::read(r)?,
                child_frame_id: r.string()?,
                transform: Pose::read(r)?,
            });
        }
        Ok(TfMessageMsg { transforms })
    }
    fn write(&self, w: &mut WireWriter) -> Result<()> {
        w.length(self.transforms.len())?;
        for t in &self.transforms {
            t.header.write(w)?;
            w.string(&t.child_frame_id)?;
            t.transform.write(w);
        }
        Ok(())
    }
}

#[cfg(test)]
#[path = "ros_msg_tests.rs"]
mod tests;
