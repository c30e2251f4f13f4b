//! ROS bags → a [`SensorLog`] (docs/design.md §17.4): each wanted message streamed by
//! [`walk_bag`] is decoded as it comes (nothing raw is kept), into streams sorted by header
//! stamp (the record time when a header stamp is zero), the laser frame from the scans, and
//! `base_from_laser` from `/tf_static` (then `/tf`). Messages that decode but carry no usable
//! value (an Imu without orientation, an out-of-range Range, a zero quaternion) are skipped and
//! counted by reason in [`SensorLog::notes`] (and in the error when no scan is left); a message
//! that does not decode is an error. What the log keeps is booked against the
//! [`MemoryBudget`].
//!
//! Entry points: [`read_sensor_log`], [`read_sensor_log_with`], [`read_sensor_log_bytes`].

use super::bag_read::{walk_bag, walk_stream, MessageView};
use super::budget::{Ledger, MemoryBudget};
use super::ros_msg::{
    ImuMsg, LaserScanMsg, OdometryMsg, PoseStampedMsg, RangeMsg, RosMessage, TfMessageMsg,
};
use super::tf_lookup::TfEdges;
use super::{msg_defs, BagTopics, MsgDef, RosTime, SensorLog, StampedPose};
use octoslam::scan::{Altitude, Attitude, LaserScan};
use octoslam::{Error, Result};
use std::collections::BTreeMap;
use std::mem::size_of;
use std::path::Path;

fn same_topic(a: &str, b: &str) -> bool {
    a.trim_start_matches('/') == b.trim_start_matches('/')
}

/// Which stream a topic feeds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Stream {
    Scan,
    Imu,
    Altitude,
    Odometry,
    GroundTruth,
    Tf,
    TfStatic,
}

fn stream_of(topics: &BagTopics, topic: &str) -> Option<Stream> {
    let is = |t: &Option<String>| t.as_deref().is_some_and(|t| same_topic(t, topic));
    Some(match () {
        _ if same_topic(&topics.scan, topic) => Stream::Scan,
        _ if is(&topics.imu) => Stream::Imu,
        _ if is(&topics.altitude) => Stream::Altitude,
        _ if is(&topics.odometry) => Stream::Odometry,
        _ if is(&topics.ground_truth) => Stream::GroundTruth,
        _ if same_topic("/tf_static", topic) => Stream::TfStatic,
        _ if same_topic("/tf", topic) => Stream::Tf,
        _ => return None,
    })
}

/// Decodes `m` as `M` after checking its connection's type and md5sum.
fn decode<M: RosMessage>(m: &MessageView<'_>) -> Result<M> {
    check_type(m, M::DEF)?;
    M::decode(m.data)
        .map_err(|e| Error::format(format!("{} message at {:?}: {e}", m.conn.topic, m.time)))
}

fn check_type(m: &MessageView<'_>, def: MsgDef) -> Result<()> {
    let c = m.conn;
    if c.msg_type != def.name {
        return Err(Error::invalid(format!(
            "topic {} has type {}, expected {}",
            c.topic, c.msg_type, def.name
        )));
    }
    if c.md5sum != def.md5sum {
        return Err(Error::format(format!(
            "topic {}: md5sum {} differs from {}",
            c.topic, c.md5sum, def.md5sum
        )));
    }
    Ok(())
}

/// The header stamp, or the record time when the header stamp is zero.
fn stamp_or_record(stamp: RosTime, m: &MessageView<'_>, zero_stamps: &mut usize) -> f64 {
    if stamp == RosTime::default() {
        *zero_stamps += 1;
        m.time.to_secs()
    } else {
        stamp.to_secs()
    }
}

/// A pose message (Odometry or PoseStamped) → stamped pose, `None` for an invalid pose.
fn decode_pose(m: &MessageView<'_>, zero: &mut usize) -> Result<Option<StampedPose>> {
    let (stamp, pose) = if m.conn.msg_type == msg_defs::ODOMETRY.name {
        let o: OdometryMsg = decode(m)?;
        (o.header.stamp, o.to_stamped_pose())
    } else {
        let p: PoseStampedMsg = decode(m)?;
        (p.header.stamp, p.to_stamped_pose())
    };
    Ok(pose
        .ok()
        .map(|p| StampedPose::new(stamp_or_record(stamp, m, zero), p.pose)))
}

/// [`read_sensor_log_with`] under the default [`MemoryBudget`].
///
/// # Errors
/// As [`read_sensor_log_with`].
pub fn read_sensor_log<P: AsRef<Path>>(paths: &[P], topics: &BagTopics) -> Result<SensorLog> {
    read_sensor_log_with(paths, topics, MemoryBudget::default())
}

/// Reads one or more bags (a split recording) into a [`SensorLog`], holding at most `budget`
/// bytes of decoded data and decompressed chunk at any time.
///
/// # Errors
/// As [`super::read_bag_messages_with`]; [`Error::InvalidArgument`] when a topic has another
/// type than its stream expects; [`Error::Format`] when a message does not decode;
/// [`Error::Rejected`] when no usable scan was found on `topics.scan` (with the skip counts by
/// reason) or the data exceeds the budget.
pub fn read_sensor_log_with<P: AsRef<Path>>(
    paths: &[P],
    topics: &BagTopics,
    budget: MemoryBudget,
) -> Result<SensorLog> {
    let mut ledger = Ledger::new(budget);
    let mut acc = Accumulator::default();
    for p in paths {
        let wanted = |t: &str| stream_of(topics, t).is_some();
        walk_bag(
            p.as_ref(),
            &mut ledger,
            &wanted,
            &mut decoder(topics, &mut acc),
        )?;
    }
    acc.finish(topics)
}

/// [`read_sensor_log_with`] on the bytes of one bag held in memory (named `<memory>` in
/// errors).
///
/// # Errors
/// As [`read_sensor_log_with`].
pub fn read_sensor_log_bytes(
    bytes: &[u8],
    topics: &BagTopics,
    budget: MemoryBudget,
) -> Result<SensorLog> {
    let mut ledger = Ledger::new(budget);
    let mut acc = Accumulator::default();
    let wanted = |t: &str| stream_of(topics, t).is_some();
    let (len, name) = (bytes.len() as u64, Path::new("<memory>"));
    let mut r = std::io::Cursor::new(bytes);
    walk_stream(
        &mut r,
        len,
        name,
        &mut ledger,
        &wanted,
        &mut decoder(topics, &mut acc),
    )?;
    acc.finish(topics)
}

/// The visitor that decodes each message into `acc` and books what it keeps.
fn decoder<'a>(
    topics: &'a BagTopics,
    acc: &'a mut Accumulator,
) -> impl FnMut(&MessageView<'_>, &mut Ledger) -> Result<()> + 'a {
    move |m, ledger| {
        let stream = stream_of(topics, &m.conn.topic).expect("filtered by `wanted`");
        let bytes = acc.add(stream, m)?;
        ledger.charge(bytes, &|| "decoded messages".into())
    }
}

/// Bytes a kept element of type `T` costs in a growing vector (up to twice its size).
fn kept<T>() -> u64 {
    2 * size_of::<T>() as u64
}

#[derive(Default)]
struct Accumulator {
    log: SensorLog,
    scans_seen: usize,
    scan_frames: BTreeMap<String, usize>,
    tf: TfEdges,
    skipped: BTreeMap<&'static str, usize>,
    zero_stamps: usize,
}

impl Accumulator {
    fn skip(&mut self, what: &'static str) -> u64 {
        *self.skipped.entry(what).or_default() += 1;
        0
    }

    fn stamp(&mut self, stamp: RosTime, m: &MessageView<'_>) -> f64 {
        stamp_or_record(stamp, m, &mut self.zero_stamps)
    }

    /// Decodes and files one message; the bytes it added to the log.
    fn add(&mut self, stream: Stream, m: &MessageView<'_>) -> Result<u64> {
        Ok(match stream {
            Stream::Scan => self.add_scan(m)?,
            Stream::Imu => {
                let msg: ImuMsg = decode(m)?;
                let Some(mut a) = msg.to_attitude() else {
                    return Ok(self.skip("Imu without orientation"));
                };
                a.stamp = self.stamp(msg.header.stamp, m);
                self.log.attitudes.push(a);
                kept::<Attitude>()
            }
            Stream::Altitude => {
                let msg: RangeMsg = decode(m)?;
                let Some(mut a) = msg.to_altitude() else {
                    return Ok(self.skip("Range outside [min_range, max_range] or not finite"));
                };
                a.stamp = self.stamp(msg.header.stamp, m);
                self.log.altitudes.push(a);
                kept::<Altitude>()
            }
            Stream::Odometry | Stream::GroundTruth => self.add_pose(stream, m)?,
            Stream::Tf | Stream::TfStatic => {
                let msg: TfMessageMsg = decode(m)?;
                let before = self.tf.len();
                self.tf.add(&msg, stream == Stream::TfStatic);
                // New edges cost at most the message's own bytes.
                if self.tf.len() > before {
                    m.data.len() as u64
                } else {
                    0
                }
            }
        })
    }

    fn add_scan(&mut self, m: &MessageView<'_>) -> Result<u64> {
        let msg: LaserScanMsg = decode(m)?;
        self.scans_seen += 1;
        let Ok(mut scan) = msg.to_scan() else {
            return Ok(self.skip("LaserScan with non-finite limits"));
        };
        scan.stamp = self.stamp(msg.header.stamp, m);
        let beams = (scan.ranges.capacity() + scan.intensities.capacity()) as u64;
        let mut bytes = kept::<LaserScan>() + 4 * beams;
        let frame = msg.header.frame_id;
        if !self.scan_frames.contains_key(&frame) {
            bytes += 64 + frame.len() as u64;
        }
        *self.scan_frames.entry(frame).or_default() += 1;
        self.log.scans.push(scan);
        Ok(bytes)
    }

    fn add_pose(&mut self, stream: Stream, m: &MessageView<'_>) -> Result<u64> {
        match decode_pose(m, &mut self.zero_stamps)? {
            Some(p) if stream == Stream::Odometry => self.log.odometry.push(p),
            Some(p) => self.log.ground_truth.push(p),
            None => return Ok(self.skip("pose with an invalid quaternion")),
        }
        Ok(kept::<StampedPose>())
    }

    /// "skipped 3 messages: …; skipped 1 message: …".
    fn skip_counts(&self) -> Vec<String> {
        self.skipped
            .iter()
            .map(|(what, n)| format!("skipped {n} messages: {what}"))
            .collect()
    }

    fn no_scans(&self, topics: &BagTopics) -> Error {
        let mut msg = if self.scans_seen == 0 {
            format!("no sensor_msgs/LaserScan on {}", topics.scan)
        } else {
            format!(
                "none of the {} sensor_msgs/LaserScan messages on {} is usable",
                self.scans_seen, topics.scan
            )
        };
        let counts = self.skip_counts();
        if !counts.is_empty() {
            msg = format!("{msg} ({})", counts.join("; "));
        }
        Error::Rejected(msg)
    }

    fn finish(mut self, topics: &BagTopics) -> Result<SensorLog> {
        if self.log.scans.is_empty() {
            return Err(self.no_scans(topics));
        }
        let log = &mut self.log;
        log.scans.sort_by(|a, b| a.stamp.total_cmp(&b.stamp));
        log.attitudes.sort_by(|a, b| a.stamp.total_cmp(&b.stamp));
        log.altitudes.sort_by(|a, b| a.stamp.total_cmp(&b.stamp));
        log.odometry.sort_by(|a, b| a.stamp.total_cmp(&b.stamp));
        log.ground_truth.sort_by(|a, b| a.stamp.total_cmp(&b.stamp));
        let frame = self
            .scan_frames
            .iter()
            .max_by_key(|(_, n)| **n)
            .map(|(f, _)| f.clone());
        log.laser_frame = frame.unwrap_or_default();
        log.base_from_laser = self.tf.lookup(&topics.base_frame, &log.laser_frame);
        self.add_notes(topics);
        Ok(self.log)
    }

    fn add_notes(&mut self, topics: &BagTopics) {
        let counts = self.skip_counts();
        let log = &mut self.log;
        if self.scan_frames.len() > 1 {
            log.notes.push(format!(
                "scans carry several frame ids: {:?}",
                self.scan_frames
            ));
        }
        if log.base_from_laser.is_none() {
            log.notes.push(format!(
                "no transform {} → {} in /tf_static or /tf: base_from_laser unknown",
                topics.base_frame, log.laser_frame
            ));
        }
        let requested = [
            (&topics.imu, log.attitudes.len()),
            (&topics.altitude, log.altitudes.len()),
            (&topics.odometry, log.odometry.len()),
            (&topics.ground_truth, log.ground_truth.len()),
        ];
        for (topic, n) in requested {
            if let (Some(t), 0) = (topic, n) {
                log.notes.push(format!("no usable messages on {t}"));
            }
        }
        log.notes.extend(counts);
        if self.zero_stamps > 0 {
            let n = self.zero_stamps;
            log.notes.push(format!(
                "{n} messages with zero header stamp used the record time"
            ));
        }
    }
}
