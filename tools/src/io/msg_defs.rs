//! The ROS 1 type names, md5sums and full message definitions of the messages octoslam reads and
//! writes, exactly as Debian's genpy (python3-sensor-msgs 1.13.1, python3-nav-msgs 1.13.1,
//! python3-geometry-msgs 1.13.1, python3-tf2-msgs 0.7.6) reports them in `_md5sum` / `_full_text`.
//! A bag connection record must carry both for `rosbag` and `rqt_bag` to decode the messages.
//!
//! Entry points: [`MsgDef`] and one constant per type.

/// What a bag connection record says about a message type.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct MsgDef {
    /// ROS type name, e.g. `sensor_msgs/LaserScan`.
    pub name: &'static str,
    /// md5sum of the definition, 32 lowercase hex digits.
    pub md5sum: &'static str,
    /// Full text of the definition including dependencies (`MSG:` sections).
    pub definition: &'static str,
}

/// `sensor_msgs/LaserScan`.
pub const LASER_SCAN: MsgDef = MsgDef {
    name: "sensor_msgs/LaserScan",
    md5sum: "90c7ef2dc6895d81024acba2ac42f369",
    definition: include_str!("msg_defs/sensor_msgs__LaserScan.msg"),
};

/// `sensor_msgs/Imu`.
pub const IMU: MsgDef = MsgDef {
    name: "sensor_msgs/Imu",
    md5sum: "6a62c6daae103f4ff57a132d6f95cec2",
    definition: include_str!("msg_defs/sensor_msgs__Imu.msg"),
};

/// `sensor_msgs/Range`.
pub const RANGE: MsgDef = MsgDef {
    name: "sensor_msgs/Range",
    md5sum: "c005c34273dc426c67a020a87bc24148",
    definition: include_str!("msg_defs/sensor_msgs__Range.msg"),
};

/// `nav_msgs/Odometry`.
pub const ODOMETRY: MsgDef = MsgDef {
    name: "nav_msgs/Odometry",
    md5sum: "cd5e73d190d741a2f92e81eda573aca7",
    definition: include_str!("msg_defs/nav_msgs__Odometry.msg"),
};

/// `geometry_msgs/PoseStamped`.
pub const POSE_STAMPED: MsgDef = MsgDef {
    name: "geometry_msgs/PoseStamped",
    md5sum: "d3812c3cbc69362b77dc0b19b345f8f5",
    definition: include_str!("msg_defs/geometry_msgs__PoseStamped.msg"),
};

/// `tf2_msgs/TFMessage`.
pub const TF_MESSAGE: MsgDef = MsgDef {
    name: "tf2_msgs/TFMessage",
    md5sum: "94810edda583a504dfda3829e70d7eec",
    definition: include_str!("msg_defs/tf2_msgs__TFMessage.msg"),
};

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn definitions_are_complete() {
        for d in [LASER_SCAN, IMU, RANGE, ODOMETRY, POSE_STAMPED, TF_MESSAGE] {
            assert_eq!(d.md5sum.len(), 32);
            assert!(d.md5sum.bytes().all(|b| b.is_ascii_hexdigit()));
            assert!(d.definition.contains("MSG: std_msgs/Header"), "{}", d.name);
        }
    }
}
