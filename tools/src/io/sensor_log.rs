//! The typed sensor streams of a run ([`SensorLog`]), the bag topics they come from
//! ([`BagTopics`]), and writing them as a ROS 1 bag ([`write_sensor_log`]).
//!
//! Entry points: [`SensorLog`], [`BagTopics`], [`write_sensor_log`]; reading is
//! [`crate::io::read_sensor_log`].

use super::bag_write::BagWriter;
use super::ros_msg::{
    Header, ImuMsg, LaserScanMsg, OdometryMsg, PoseStampedMsg, RangeMsg, TfMessageMsg,
    TransformStampedMsg,
};
use super::{iso3_to_pose, RosTime, StampedPose};
use octoslam::math::Iso3;
use octoslam::scan::{Altitude, AltitudeKind, Attitude, LaserScan};
use octoslam::{Error, Result};
use std::io::{Seek, Write};

/// Which bag topics and frames feed which stream. Topic names match with or without the leading
/// `/`; a `None` topic is not read (or written).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct BagTopics {
    /// `sensor_msgs/LaserScan`.
    pub scan: String,
    /// `sensor_msgs/Imu` → attitudes.
    pub imu: Option<String>,
    /// `sensor_msgs/Range` → downward-range altitudes.
    pub altitude: Option<String>,
    /// `nav_msgs/Odometry` (or `geometry_msgs/PoseStamped`) → `odom_from_base`.
    pub odometry: Option<String>,
    /// `geometry_msgs/PoseStamped` (or `nav_msgs/Odometry`) → `map_from_base`.
    pub ground_truth: Option<String>,
    /// The vehicle frame, the target of the `base_from_laser` lookup in `/tf_static` and `/tf`.
    pub base_frame: String,
}

impl Default for BagTopics {
    /// `/scan`, `/imu/data`, `/altitude`, `/odom`, `/ground_truth`, frame `base_link`.
    fn default() -> Self {
        BagTopics {
            scan: "/scan".into(),
            imu: Some("/imu/data".into()),
            altitude: Some("/altitude".into()),
            odometry: Some("/odom".into()),
            ground_truth: Some("/ground_truth".into()),
            base_frame: "base_link".into(),
        }
    }
}

/// All sensor streams of one run, each sorted by stamp (s).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SensorLog {
    /// Laser scans in the laser frame.
    pub scans: Vec<LaserScan>,
    /// Roll, pitch (and yaw, yaw rate) from the IMU.
    pub attitudes: Vec<Attitude>,
    /// Altitude readings (valid ones only).
    pub altitudes: Vec<Altitude>,
    /// `odom_from_base`.
    pub odometry: Vec<StampedPose>,
    /// `map_from_base` (simulated or motion-capture ground truth).
    pub ground_truth: Vec<StampedPose>,
    /// The laser mounting from the bag's transforms; `None` when the bag has none (callers then
    /// assume identity and should say so, docs/design.md §17.3).
    pub base_from_laser: Option<Iso3>,
    /// The scans' `frame_id`.
    pub laser_frame: String,
    /// What the reader noticed: skipped messages, missing topics or transforms.
    pub notes: Vec<String>,
}

impl SensorLog {
    /// Moves every stamp by `dt` (s): the simulator's clock starts at 0, and ROS tools treat
    /// time 0 as "unset" (Debian's `rosbag play` drops messages recorded at 0, tf2 reads stamp
    /// 0 as "latest"), so `octoslam sim` writes its bags from a later start.
    pub fn shift_stamps(&mut self, dt: f64) {
        self.scans.iter_mut().for_each(|s| s.stamp += dt);
        self.attitudes.iter_mut().for_each(|a| a.stamp += dt);
        self.altitudes.iter_mut().for_each(|a| a.stamp += dt);
        self.odometry.iter_mut().for_each(|p| p.stamp += dt);
        self.ground_truth.iter_mut().for_each(|p| p.stamp += dt);
    }
}

fn header(seq: usize, stamp: f64, frame: &str) -> Result<Header> {
    Ok(Header {
        seq: seq as u32,
        stamp: RosTime::from_secs(stamp)?,
        frame_id: frame.to_owned(),
    })
}

/// Writes `log` as a bag on `topics`: scans in `log.laser_frame` (`laser` when empty), IMU and
/// altitude in `base_frame`, odometry `odom → base_frame`, ground truth in `map`, and
/// `base_from_laser` (when known) once on latching `/tf_static`. Record times are the stamps.
///
/// # Errors
/// [`Error::InvalidArgument`] for a negative or non-finite stamp or an altitude that is not a
/// downward range; [`Error::Io`] on write failure.
pub fn write_sensor_log<W: Write + Seek>(out: W, log: &SensorLog, topics: &BagTopics) -> Result<W> {
    let mut bag = BagWriter::new(out)?;
    let laser_frame = if log.laser_frame.is_empty() {
        "laser"
    } else {
        &log.laser_frame
    };
    let base = topics.base_frame.as_str();
    if let Some(base_from_laser) = &log.base_from_laser {
        let stamp = log.scans.first().map_or(0.0, |s| s.stamp);
        write_tf_static(
            &mut bag,
            base_from_laser,
            header(0, stamp, base)?,
            laser_frame,
        )?;
    }
    for (i, s) in log.scans.iter().enumerate() {
        let m = LaserScanMsg::from_scan(s, header(i, s.stamp, laser_frame)?);
        bag.write(&topics.scan, m.header.stamp, &m)?;
    }
    if let Some(topic) = &topics.imu {
        for (i, a) in log.attitudes.iter().enumerate() {
            let m = ImuMsg::from_attitude(a, header(i, a.stamp, base)?);
            bag.write(topic, m.header.stamp, &m)?;
        }
    }
    if let Some(topic) = &topics.altitude {
        write_altitudes(&mut bag, topic, &log.altitudes, base)?;
    }
    if let Some(topic) = &topics.odometry {
        for (i, p) in log.odometry.iter().enumerate() {
            let m = OdometryMsg::from_stamped_pose(p, header(i, p.stamp, "odom")?, base);
            bag.write(topic, m.header.stamp, &m)?;
        }
    }
    if let Some(topic) = &topics.ground_truth {
        for (i, p) in log.ground_truth.iter().enumerate() {
            let m = PoseStampedMsg {
                header: header(i, p.stamp, "map")?,
                pose: iso3_to_pose(&p.pose),
            };
            bag.write(topic, m.header.stamp, &m)?;
        }
    }
    bag.finish()
}

fn write_tf_static<W: Write + Seek>(
    bag: &mut BagWriter<W>,
    base_from_laser: &Iso3,
    header: Header,
    laser_frame: &str,
) -> Result<()> {
    let time = header.stamp;
    let tf = TransformStampedMsg {
        header,
        child_frame_id: laser_frame.to_owned(),
        transform: iso3_to_pose(base_from_laser),
    };
    bag.write(
        "/tf_static",
        time,
        &TfMessageMsg {
            transforms: vec![tf],
        },
    )
}

fn write_altitudes<W: Write + Seek>(
    bag: &mut BagWriter<W>,
    topic: &str,
    altitudes: &[Altitude],
    frame: &str,
) -> Result<()> {
    for (i, a) in altitudes.iter().enumerate() {
        if a.kind != AltitudeKind::DownwardRange {
            return Err(Error::invalid(
                "only downward-range altitudes fit sensor_msgs/Range",
            ));
        }
        let m = RangeMsg::from_altitude(a, header(i, a.stamp, frame)?, 0.0, f32::MAX);
        bag.write(topic, m.header.stamp, &m)?;
    }
    Ok(())
}
