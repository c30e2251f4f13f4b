//! Reading ROS 1 bags (format 2.0) with the `rosbag` crate: every chunk (uncompressed, bz2 or
//! lz4), every connection (several per topic are merged), several files of a split recording.
//!
//! [`read_bag_messages`] gives the raw messages of chosen topics in file order;
//! [`read_sensor_log`] decodes them into a [`SensorLog`]: streams sorted by header stamp (the
//! record time when a header stamp is zero), the laser frame from the scans, and
//! `base_from_laser` from `/tf_static` (then `/tf`). Messages that decode but carry no usable
//! value (an Imu without orientation, an out-of-range Range, a zero quaternion) are skipped and
//! counted in [`SensorLog::notes`]; a message that does not decode is an error.
//!
//! Entry points: [`read_bag_messages`], [`read_sensor_log`], [`BagMessage`].

use super::bag_header::check_bag_header;
use super::ros_msg::{
    ImuMsg, LaserScanMsg, OdometryMsg, PoseStampedMsg, RangeMsg, RosMessage, TfMessageMsg,
};
use super::tf_lookup::TfEdges;
use super::{msg_defs, BagTopics, MsgDef, RosTime, SensorLog, StampedPose};
use octoslam::{Error, Result};
use rosbag::{ChunkRecord, IndexRecord, MessageRecord, RosBag};
use std::collections::{BTreeMap, HashMap};
use std::path::Path;

/// One message as stored in a bag.
#[derive(Debug, Clone, PartialEq)]
pub struct BagMessage {
    /// Topic of its connection.
    pub topic: String,
    /// ROS type name of its connection.
    pub msg_type: String,
    /// md5sum of its connection's type (32 hex digits).
    pub md5sum: String,
    /// Record time (the recorder's receive time).
    pub time: RosTime,
    /// Serialized message.
    pub data: Vec<u8>,
}

#[derive(Debug, Clone)]
struct ConnInfo {
    topic: String,
    msg_type: String,
    md5sum: String,
}

fn bag_err(path: &Path, e: impl std::fmt::Display) -> Error {
    Error::format(format!("{}: {e}", path.display()))
}

fn same_topic(a: &str, b: &str) -> bool {
    a.trim_start_matches('/') == b.trim_start_matches('/')
}

/// The messages on the topics for which `wanted` is true, in file order (not sorted).
///
/// # Errors
/// [`Error::Io`] when the file cannot be opened; [`Error::Format`] when it is not an indexed
/// ROS bag 2.0 (an unindexed bag needs `rosbag reindex`), a record is malformed, or a chunk fails
/// to decompress.
pub fn read_bag_messages(path: &Path, wanted: &dyn Fn(&str) -> bool) -> Result<Vec<BagMessage>> {
    check_bag_header(path)?;
    let bag = RosBag::new(path).map_err(|e| bag_err(path, e))?;
    let mut conns: HashMap<u32, ConnInfo> = HashMap::new();
    for rec in bag.index_records() {
        if let IndexRecord::Connection(c) = rec.map_err(|e| bag_err(path, e))? {
            conns.insert(c.id, conn_info(c.topic, c.tp, &c.md5sum));
        }
    }
    let mut out = Vec::new();
    let mut pending = Vec::new();
    for rec in bag.chunk_records() {
        if let ChunkRecord::Chunk(chunk) = rec.map_err(|e| bag_err(path, e))? {
            for msg in chunk.messages() {
                let msg = msg.map_err(|e| bag_err(path, e))?;
                take_record(msg, &mut conns, wanted, &mut out, &mut pending);
            }
        }
    }
    // Messages that came before their connection record (not written by rosbag, but legal).
    for (id, time, data) in pending {
        let c = conns
            .get(&id)
            .ok_or_else(|| bag_err(path, format!("message on unknown connection {id}")))?;
        if wanted(&c.topic) {
            out.push(bag_message(c, time, &data));
        }
    }
    Ok(out)
}

/// Files one record of a chunk: a connection into `conns`, a wanted message into `out`, a
/// message of a not yet known connection into `pending`.
fn take_record(
    rec: MessageRecord<'_>,
    conns: &mut HashMap<u32, ConnInfo>,
    wanted: &dyn Fn(&str) -> bool,
    out: &mut Vec<BagMessage>,
    pending: &mut Vec<(u32, RosTime, Vec<u8>)>,
) {
    match rec {
        MessageRecord::Connection(c) => {
            conns.insert(c.id, conn_info(c.topic, c.tp, &c.md5sum));
        }
        MessageRecord::MessageData(m) => {
            let (sec, nsec) = (m.time / 1_000_000_000, m.time % 1_000_000_000);
            let time = RosTime {
                sec: sec as u32,
                nsec: nsec as u32,
            };
            match conns.get(&m.conn_id) {
                Some(c) if wanted(&c.topic) => out.push(bag_message(c, time, m.data)),
                Some(_) => {}
                None => pending.push((m.conn_id, time, m.data.to_vec())),
            }
        }
    }
}

fn conn_info(topic: &str, msg_type: &str, md5: &[u8; 16]) -> ConnInfo {
    let md5sum = md5.iter().map(|b| format!("{b:02x}")).collect();
    ConnInfo {
        topic: topic.to_owned(),
        msg_type: msg_type.to_owned(),
        md5sum,
    }
}

fn bag_message(c: &ConnInfo, time: RosTime, data: &[u8]) -> BagMessage {
    let (topic, msg_type, md5sum) = (c.topic.clone(), c.msg_type.clone(), c.md5sum.clone());
    BagMessage {
        topic,
        msg_type,
        md5sum,
        time,
        data: data.to_vec(),
    }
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
fn decode<M: RosMessage>(m: &BagMessage) -> Result<M> {
    check_type(m, M::DEF)?;
    M::decode(&m.data)
        .map_err(|e| Error::format(format!("{} message at {:?}: {e}", m.topic, m.time)))
}

fn check_type(m: &BagMessage, def: MsgDef) -> Result<()> {
    if m.msg_type != def.name {
        return Err(Error::invalid(format!(
            "topic {} has type {}, expected {}",
            m.topic, m.msg_type, def.name
        )));
    }
    if m.md5sum != def.md5sum {
        return Err(Error::format(format!(
            "topic {}: md5sum {} differs from {}",
            m.topic, m.md5sum, def.md5sum
        )));
    }
    Ok(())
}

/// The header stamp, or the record time when the header stamp is zero.
fn stamp_or_record(stamp: RosTime, m: &BagMessage, zero_stamps: &mut usize) -> f64 {
    if stamp == RosTime::default() {
        *zero_stamps += 1;
        m.time.to_secs()
    } else {
        stamp.to_secs()
    }
}

/// A pose message (Odometry or PoseStamped) → stamped pose, `None` for an invalid pose.
fn decode_pose(m: &BagMessage, zero: &mut usize) -> Result<Option<StampedPose>> {
    let (stamp, pose) = if m.msg_type == msg_defs::ODOMETRY.name {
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

/// Reads one or more bags (a split recording) into a [`SensorLog`].
///
/// # Errors
/// As [`read_bag_messages`]; [`Error::InvalidArgument`] when a topic has another type than its
/// stream expects; [`Error::Format`] when a message does not decode; [`Error::Rejected`] when no
/// scan was found on `topics.scan`.
pub fn read_sensor_log<P: AsRef<Path>>(paths: &[P], topics: &BagTopics) -> Result<SensorLog> {
    let mut messages = Vec::new();
    for p in paths {
        messages.extend(read_bag_messages(p.as_ref(), &|t| {
            stream_of(topics, t).is_some()
        })?);
    }
    let mut acc = Accumulator::default();
    for m in &messages {
        let stream = stream_of(topics, &m.topic).expect("filtered by read_bag_messages");
        acc.add(stream, m)?;
    }
    acc.finish(topics)
}

#[derive(Default)]
struct Accumulator {
    log: SensorLog,
    scan_frames: BTreeMap<String, usize>,
    tf: TfEdges,
    skipped: BTreeMap<&'static str, usize>,
    zero_stamps: usize,
}

impl Accumulator {
    fn skip(&mut self, what: &'static str) {
        *self.skipped.entry(what).or_default() += 1;
    }

    fn stamp(&mut self, stamp: RosTime, m: &BagMessage) -> f64 {
        stamp_or_record(stamp, m, &mut self.zero_stamps)
    }

    fn add(&mut self, stream: Stream, m: &BagMessage) -> Result<()> {
        match stream {
            Stream::Scan => {
                let msg: LaserScanMsg = decode(m)?;
                let Ok(mut scan) = msg.to_scan() else {
                    self.skip("LaserScan with non-finite limits");
                    return Ok(());
                };
                scan.stamp = self.stamp(msg.header.stamp, m);
                *self.scan_frames.entry(msg.header.frame_id).or_default() += 1;
                self.log.scans.push(scan);
            }
            Stream::Imu => {
                let msg: ImuMsg = decode(m)?;
                let Some(mut a) = msg.to_attitude() else {
                    self.skip("Imu without orientation");
                    return Ok(());
                };
                a.stamp = self.stamp(msg.header.stamp, m);
                self.log.attitudes.push(a);
            }
            Stream::Altitude => {
                let msg: RangeMsg = decode(m)?;
                let Some(mut a) = msg.to_altitude() else {
                    self.skip("Range outside [min_range, max_range] or not finite");
                    return Ok(());
                };
                a.stamp = self.stamp(msg.header.stamp, m);
                self.log.altitudes.push(a);
            }
            Stream::Odometry | Stream::GroundTruth => self.add_pose(stream, m)?,
            Stream::Tf | Stream::TfStatic => {
                let msg: TfMessageMsg = decode(m)?;
                self.tf.add(&msg, stream == Stream::TfStatic);
            }
        }
        Ok(())
    }

    fn add_pose(&mut self, stream: Stream, m: &BagMessage) -> Result<()> {
        match decode_pose(m, &mut self.zero_stamps)? {
            Some(p) if stream == Stream::Odometry => self.log.odometry.push(p),
            Some(p) => self.log.ground_truth.push(p),
            None => self.skip("pose with an invalid quaternion"),
        }
        Ok(())
    }

    fn finish(mut self, topics: &BagTopics) -> Result<SensorLog> {
        let log = &mut self.log;
        if log.scans.is_empty() {
            return Err(Error::Rejected(format!(
                "no sensor_msgs/LaserScan on {}",
                topics.scan
            )));
        }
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
        for (what, n) in &self.skipped {
            log.notes.push(format!("skipped {n} messages: {what}"));
        }
        if self.zero_stamps > 0 {
            let n = self.zero_stamps;
            log.notes.push(format!(
                "{n} messages with zero header stamp used the record time"
            ));
        }
    }
}
