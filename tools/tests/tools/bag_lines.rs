//! The Rust mirror of tests/tools/bag_lines.py: one token list per message (key: topic, stamp
//! sec, stamp nsec, seq), and a comparison that treats numeric tokens as numbers.

use octoslam_tools::io::ros_msg::*;
use octoslam_tools::io::*;
use std::path::Path;

/// Any message type the tests write (a few hundred per test: variant sizes do not matter).
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone)]
pub enum AnyMsg {
    Scan(LaserScanMsg),
    Imu(ImuMsg),
    Range(RangeMsg),
    Odom(OdometryMsg),
    Pose(PoseStampedMsg),
    Tf(TfMessageMsg),
}

impl AnyMsg {
    /// The header stamp (of the first transform for TFMessage).
    pub fn stamp(&self) -> RosTime {
        match self {
            AnyMsg::Scan(m) => m.header.stamp,
            AnyMsg::Imu(m) => m.header.stamp,
            AnyMsg::Range(m) => m.header.stamp,
            AnyMsg::Odom(m) => m.header.stamp,
            AnyMsg::Pose(m) => m.header.stamp,
            AnyMsg::Tf(m) => m
                .transforms
                .first()
                .map(|t| t.header.stamp)
                .unwrap_or_default(),
        }
    }

    /// Writes the message with our writer on its own connection per callerid.
    pub fn write<W: std::io::Write + std::io::Seek>(
        &self,
        bag: &mut BagWriter<W>,
        topic: &str,
        caller: &str,
        t: RosTime,
    ) {
        let (def, data) = match self {
            AnyMsg::Scan(m) => (LaserScanMsg::DEF, m.encode()),
            AnyMsg::Imu(m) => (ImuMsg::DEF, m.encode()),
            AnyMsg::Range(m) => (RangeMsg::DEF, m.encode()),
            AnyMsg::Odom(m) => (OdometryMsg::DEF, m.encode()),
            AnyMsg::Pose(m) => (PoseStampedMsg::DEF, m.encode()),
            AnyMsg::Tf(m) => (TfMessageMsg::DEF, m.encode()),
        };
        bag.write_raw(topic, def, caller, t, &data.unwrap())
            .unwrap();
    }

    /// Decodes a bag message by its connection type.
    pub fn decode(m: &BagMessage) -> AnyMsg {
        let d = &m.data;
        match m.msg_type.as_str() {
            "sensor_msgs/LaserScan" => AnyMsg::Scan(LaserScanMsg::decode(d).unwrap()),
            "sensor_msgs/Imu" => AnyMsg::Imu(ImuMsg::decode(d).unwrap()),
            "sensor_msgs/Range" => AnyMsg::Range(RangeMsg::decode(d).unwrap()),
            "nav_msgs/Odometry" => AnyMsg::Odom(OdometryMsg::decode(d).unwrap()),
            "geometry_msgs/PoseStamped" => AnyMsg::Pose(PoseStampedMsg::decode(d).unwrap()),
            "tf2_msgs/TFMessage" => AnyMsg::Tf(TfMessageMsg::decode(d).unwrap()),
            other => panic!("unexpected type {other}"),
        }
    }

    /// The tokens of bag_lines.py's `fields`.
    pub fn tokens(&self, topic: &str) -> Vec<String> {
        let mut t = Tokens(vec![topic.to_owned()]);
        match self {
            AnyMsg::Scan(m) => {
                t.header(&m.header);
                t.f32s(&[
                    m.angle_min,
                    m.angle_max,
                    m.angle_increment,
                    m.time_increment,
                    m.scan_time,
                    m.range_min,
                    m.range_max,
                ]);
                let finite: f64 = m
                    .ranges
                    .iter()
                    .filter(|r| r.is_finite())
                    .map(|&r| r as f64)
                    .sum();
                t.int(m.ranges.len());
                t.f64s(&[finite]);
                t.int(m.ranges.iter().filter(|&&r| r == f32::INFINITY).count());
                t.int(m.ranges.iter().filter(|&&r| r == f32::NEG_INFINITY).count());
                t.int(m.ranges.iter().filter(|r| r.is_nan()).count());
                t.int(m.intensities.len());
                t.f64s(&[m.intensities.iter().map(|&v| v as f64).sum()]);
            }
            AnyMsg::Imu(m) => {
                t.header(&m.header);
                t.f64s(&m.orientation);
                t.f64s(&m.angular_velocity);
                t.f64s(&m.linear_acceleration);
                t.f64s(&[
                    m.orientation_covariance[0],
                    m.orientation_covariance[8],
                    m.angular_velocity_covariance[0],
                ]);
            }
            AnyMsg::Range(m) => {
                t.header(&m.header);
                t.int(m.radiation_type as usize);
                t.f32s(&[m.field_of_view, m.min_range, m.max_range, m.range]);
            }
            AnyMsg::Odom(m) => {
                t.header(&m.header);
                t.0.push(m.child_frame_id.clone());
                t.pose(&m.pose);
                t.f64s(&[
                    m.linear_velocity[0],
                    m.linear_velocity[1],
                    m.angular_velocity[2],
                    m.pose_covariance[35],
                ]);
            }
            AnyMsg::Pose(m) => {
                t.header(&m.header);
                t.pose(&m.pose);
            }
            AnyMsg::Tf(m) => {
                match m.transforms.first() {
                    Some(f) => t.key(&f.header),
                    None => t.0.extend(["0", "0", "0"].map(String::from)),
                }
                t.int(m.transforms.len());
                for tr in &m.transforms {
                    t.0.push(tr.header.frame_id.clone());
                    t.0.push(tr.child_frame_id.clone());
                    t.pose(&tr.transform);
                }
            }
        }
        t.0
    }
}

struct Tokens(Vec<String>);

impl Tokens {
    fn key(&mut self, h: &Header) {
        self.0.extend([
            h.stamp.sec.to_string(),
            h.stamp.nsec.to_string(),
            h.seq.to_string(),
        ]);
    }
    fn header(&mut self, h: &Header) {
        self.key(h);
        self.0.push(h.frame_id.clone());
    }
    fn int(&mut self, v: usize) {
        self.0.push(v.to_string());
    }
    fn f32s(&mut self, v: &[f32]) {
        self.0.extend(v.iter().map(|&x| (x as f64).to_string()));
    }
    fn f64s(&mut self, v: &[f64]) {
        self.0.extend(v.iter().map(|x| x.to_string()));
    }
    fn pose(&mut self, p: &Pose) {
        self.f64s(&p.position);
        self.f64s(&p.orientation);
    }
}

/// Token lines of a set of messages.
#[derive(Debug)]
pub struct Lines(pub Vec<Vec<String>>);

fn key(l: &[String]) -> (String, u64, u64, u64) {
    let n = |i: usize| l.get(i).and_then(|s| s.parse().ok()).unwrap_or(0);
    (l[0].clone(), n(1), n(2), n(3))
}

fn same_token(a: &str, b: &str) -> bool {
    if a == b {
        return true;
    }
    match (a.parse::<f64>(), b.parse::<f64>()) {
        (Ok(x), Ok(y)) => {
            (x.is_nan() && y.is_nan()) || x == y || (x - y).abs() <= 1e-9 * x.abs().max(1.0)
        }
        _ => false,
    }
}

impl Lines {
    /// Asserts that both hold the same messages (in any order) with the same values.
    pub fn assert_same(&self, other: &Lines, what: &str) {
        let (mut a, mut b) = (self.0.clone(), other.0.clone());
        a.sort_by_key(|l| key(l));
        b.sort_by_key(|l| key(l));
        assert_eq!(a.len(), b.len(), "{what}: message counts");
        for (x, y) in a.iter().zip(&b) {
            let same = x.len() == y.len() && x.iter().zip(y).all(|(s, t)| same_token(s, t));
            assert!(same, "{what}:\n  {x:?}\n  {y:?}");
        }
    }
}

/// Our reading of every message in a bag.
pub fn rust_lines(path: &Path) -> Lines {
    let msgs = read_bag_messages(path, &|_| true).unwrap();
    Lines(
        msgs.iter()
            .map(|m| AnyMsg::decode(m).tokens(&m.topic))
            .collect(),
    )
}

/// The lines of the messages we wrote.
pub fn source_lines(msgs: &[(String, String, RosTime, AnyMsg)]) -> Lines {
    Lines(
        msgs.iter()
            .map(|(topic, _, _, m)| m.tokens(topic))
            .collect(),
    )
}
