//! Unit tests of `bag_write` + `bag_read` + `sensor_log`: round trips through our own writer,
//! record layout, and malformed bags (every truncation, unindexed, garbage).

use crate::io::ros_msg::{self, Header, RangeMsg, RosMessage};
use crate::io::*;
use octoslam::math::iso3_from_xyz_rpy;
use octoslam::scan::{Altitude, AltitudeKind, Attitude, LaserScan};
use octoslam::Error;
use std::io::Cursor;

/// A file in the temp dir, removed when dropped.
struct Tmp(std::path::PathBuf);

impl std::ops::Deref for Tmp {
    type Target = std::path::Path;
    fn deref(&self) -> &std::path::Path {
        &self.0
    }
}

impl AsRef<std::path::Path> for Tmp {
    fn as_ref(&self) -> &std::path::Path {
        &self.0
    }
}

impl Drop for Tmp {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.0);
    }
}

fn tmp(name: &str) -> Tmp {
    Tmp(std::env::temp_dir().join(format!("octoslam-io-{}-{name}", std::process::id())))
}

pub(crate) fn sample_log(n: usize) -> SensorLog {
    let scan = |i: usize| LaserScan {
        stamp: 100.0 + i as f64 * 0.1,
        angle_min: -2.0,
        angle_increment: 0.01,
        range_min: 0.1,
        range_max: 30.0,
        ranges: (0..400)
            .map(|k| {
                if k % 50 == 0 {
                    f32::INFINITY
                } else {
                    1.0 + (k + i) as f32 * 0.01
                }
            })
            .collect(),
        intensities: vec![],
    };
    let att = |i: usize| Attitude {
        stamp: 100.0 + i as f64 * 0.05,
        roll: 0.01 * i as f64,
        pitch: -0.02,
        yaw: None,
        yaw_rate: Some(0.1),
    };
    let alt = |i: usize| Altitude {
        stamp: 100.0 + i as f64 * 0.05,
        value: 1.0 + i as f64 * 0.125,
        kind: AltitudeKind::DownwardRange,
    };
    let pose = |i: usize| {
        StampedPose::new(
            100.0 + i as f64 * 0.1,
            iso3_from_xyz_rpy(i as f64, 0.5, 1.0, 0.0, 0.1, 0.2 * i as f64),
        )
    };
    SensorLog {
        scans: (0..n).map(scan).collect(),
        attitudes: (0..2 * n).map(att).collect(),
        altitudes: (0..2 * n).map(alt).collect(),
        odometry: (0..n).map(pose).collect(),
        ground_truth: (0..n).map(pose).collect(),
        base_from_laser: Some(iso3_from_xyz_rpy(0.1, 0.0, 0.2, 3.0, 0.0, 0.0)),
        laser_frame: "laser".into(),
        notes: vec![],
    }
}

fn near(a: &octoslam::math::Iso3, b: &octoslam::math::Iso3, tol: f64) -> bool {
    (a.to_homogeneous() - b.to_homogeneous()).abs().max() < tol
}

#[test]
fn sensor_log_round_trip_through_our_writer() {
    let log = sample_log(30);
    let path = tmp("round_trip.bag");
    let file = std::fs::File::create(&path).unwrap();
    write_sensor_log(file, &log, &BagTopics::default()).unwrap();
    let back = read_sensor_log(&[&path], &BagTopics::default()).unwrap();
    assert_eq!(back.scans.len(), 30);
    assert_eq!(back.scans[7].ranges, log.scans[7].ranges);
    assert!((back.scans[7].stamp - log.scans[7].stamp).abs() < 1e-6);
    assert_eq!((back.attitudes.len(), back.altitudes.len()), (60, 60));
    assert!((back.attitudes[9].roll - 0.09).abs() < 1e-12 && back.attitudes[9].yaw.is_none());
    assert_eq!(back.altitudes[3].value, 1.375);
    assert!(near(&back.odometry[4].pose, &log.odometry[4].pose, 1e-12));
    assert!(near(
        &back.ground_truth[4].pose,
        &log.ground_truth[4].pose,
        1e-12
    ));
    assert!(near(
        &back.base_from_laser.unwrap(),
        &log.base_from_laser.unwrap(),
        1e-12
    ));
    assert_eq!(back.laser_frame, "laser");
    assert!(back.notes.is_empty(), "{:?}", back.notes);
}

#[test]
fn big_bags_span_several_chunks_and_split_files_merge() {
    let log = sample_log(1200); // ≈ 2 MB of scans → 3 chunks
    let (a, b) = (tmp("split_0.bag"), tmp("split_1.bag"));
    let mut first = log.clone();
    first.scans.truncate(600);
    let mut second = SensorLog {
        scans: log.scans[600..].to_vec(),
        ..SensorLog::default()
    };
    second.laser_frame = "laser".into();
    write_sensor_log(
        std::fs::File::create(&a).unwrap(),
        &first,
        &BagTopics::default(),
    )
    .unwrap();
    write_sensor_log(
        std::fs::File::create(&b).unwrap(),
        &second,
        &BagTopics::default(),
    )
    .unwrap();
    let back = read_sensor_log(&[&b, &a], &BagTopics::default()).unwrap();
    assert_eq!(back.scans.len(), 1200);
    assert!(
        back.scans.windows(2).all(|w| w[0].stamp < w[1].stamp),
        "sorted across files"
    );
}

#[test]
fn out_of_order_messages_and_two_connections_per_topic() {
    let range = |t: u32, r: f32| RangeMsg {
        header: Header {
            seq: t,
            stamp: RosTime { sec: t, nsec: 0 },
            frame_id: "sonar".into(),
        },
        min_range: 0.0,
        max_range: 5.0,
        range: r,
        ..Default::default()
    };
    let mut bag = BagWriter::new(Cursor::new(Vec::new())).unwrap();
    bag.write("/scan", RosTime { sec: 1, nsec: 0 }, &sample_scan_msg())
        .unwrap();
    // Two publishers (callerids) on one topic, spelled with and without the leading slash.
    for (t, r, caller, topic) in [
        (5, 1.5, "/a", "/altitude"),
        (3, 1.25, "/b", "altitude"),
        (9, 9.0, "/a", "/altitude"),
        (4, 2.0, "/b", "/altitude"),
    ] {
        let data = range(t, r).encode().unwrap();
        bag.write_raw(
            topic,
            msg_defs::RANGE,
            caller,
            RosTime { sec: t, nsec: 0 },
            &data,
        )
        .unwrap();
    }
    let path = tmp("order.bag");
    std::fs::write(&path, bag.finish().unwrap().into_inner()).unwrap();
    let msgs = read_bag_messages(&path, &|t| t.ends_with("altitude")).unwrap();
    assert_eq!(msgs.len(), 4);
    let log = read_sensor_log(&[&path], &BagTopics::default()).unwrap();
    let values: Vec<f64> = log.altitudes.iter().map(|a| a.value).collect();
    assert_eq!(
        values,
        vec![1.25, 2.0, 1.5],
        "sorted, 9.0 > max_range skipped"
    );
    assert!(
        log.notes.iter().any(|n| n.contains("skipped 1")),
        "{:?}",
        log.notes
    );
    assert!(log
        .notes
        .iter()
        .any(|n| n.contains("base_from_laser unknown")));
}

fn sample_scan_msg() -> ros_msg::LaserScanMsg {
    let scan = &sample_log(1).scans[0];
    let header = Header {
        stamp: RosTime { sec: 1, nsec: 0 },
        frame_id: "laser".into(),
        ..Default::default()
    };
    ros_msg::LaserScanMsg::from_scan(scan, header)
}

#[test]
fn layout_matches_the_format() {
    let mut bag = BagWriter::new(Cursor::new(Vec::new())).unwrap();
    bag.write("/scan", RosTime { sec: 1, nsec: 2 }, &sample_scan_msg())
        .unwrap();
    let bytes = bag.finish().unwrap().into_inner();
    assert!(bytes.starts_with(b"#ROSBAG V2.0\n"));
    // Bag header record: 4 + header + 4 + padding = 4096 + 8 bytes; first chunk right after.
    assert_eq!(
        &bytes[4117 + 4..4117 + 4 + 8],
        b"\x04\x00\x00\x00op=\x05".get(..8).unwrap()
    );
    let conn_count_pos = bytes.windows(11).position(|w| w == b"conn_count=").unwrap();
    assert_eq!(
        &bytes[conn_count_pos + 11..conn_count_pos + 15],
        &1u32.to_le_bytes()
    );
}

#[test]
fn type_mismatch_is_an_error() {
    let mut bag = BagWriter::new(Cursor::new(Vec::new())).unwrap();
    let range = RangeMsg {
        max_range: 1.0,
        ..Default::default()
    };
    bag.write("/scan", RosTime { sec: 1, nsec: 0 }, &range)
        .unwrap();
    let path = tmp("mismatch.bag");
    std::fs::write(&path, bag.finish().unwrap().into_inner()).unwrap();
    let e = read_sensor_log(&[&path], &BagTopics::default()).unwrap_err();
    assert!(matches!(e, Error::InvalidArgument(_)), "{e}");
}

#[test]
fn malformed_bags_fail_cleanly() {
    let log = sample_log(3);
    let bytes = write_sensor_log(Cursor::new(Vec::new()), &log, &BagTopics::default())
        .unwrap()
        .into_inner();
    let path = tmp("malformed.bag");
    // Every truncation (sampled) and a few corruptions: an error or a (partial) read, no panic.
    for cut in (0..bytes.len())
        .step_by(97)
        .chain([12, 13, 4116, 4117, bytes.len() - 1])
    {
        std::fs::write(&path, &bytes[..cut]).unwrap();
        let _ = read_sensor_log(&[&path], &BagTopics::default());
    }
    let mut state = 7u32;
    for _ in 0..300 {
        let mut bad = bytes.clone();
        for _ in 0..4 {
            state = state.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
            let i = 4117 + (state as usize >> 8) % (bad.len() - 4117);
            bad[i] ^= 1 << (state % 8);
        }
        std::fs::write(&path, &bad).unwrap();
        let _ = read_sensor_log(&[&path], &BagTopics::default());
    }
    // An unindexed bag (index_pos = 0, as left by a killed recorder).
    let mut unindexed = bytes.clone();
    let at = unindexed
        .windows(10)
        .position(|w| w == b"index_pos=")
        .unwrap()
        + 10;
    unindexed[at..at + 8].fill(0);
    std::fs::write(&path, unindexed).unwrap();
    let e = read_sensor_log(&[&path], &BagTopics::default()).unwrap_err();
    assert!(e.to_string().contains("reindex"), "{e}");
    std::fs::write(&path, b"#ROSBAG V1.2\n").unwrap();
    assert!(matches!(
        read_sensor_log(&[&path], &BagTopics::default()),
        Err(Error::Format(_))
    ));
    assert!(matches!(
        read_sensor_log(&[tmp("missing.bag")], &BagTopics::default()),
        Err(Error::Io(_))
    ));
}

#[test]
fn compressed_chunk_announcing_a_huge_size_is_rejected_before_allocation() {
    let mut chunk_header = Vec::new();
    super::field(&mut chunk_header, "op", &[0x05]);
    super::field(&mut chunk_header, "compression", b"bz2");
    super::field(&mut chunk_header, "size", &u32::MAX.to_le_bytes());
    let mut chunk = Vec::new();
    super::record(&mut chunk, &chunk_header, b"BZh91AY&SY").unwrap();
    let index_pos = (13 + 4104 + chunk.len()) as u64;
    let mut bytes = b"#ROSBAG V2.0\n".to_vec();
    bytes.extend(super::bag_header_record(index_pos, 0, 1).unwrap());
    bytes.extend(chunk);
    let path = tmp("bomb.bag");
    std::fs::write(&path, &bytes).unwrap();
    let e = read_sensor_log(&[&path], &BagTopics::default()).unwrap_err();
    assert!(e.to_string().contains("announces"), "{e}");
}
