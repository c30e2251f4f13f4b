//! Unit tests of `ros_msg`: round trips, bytes produced by Debian's genpy, malformed input.

use super::*;
use octoslam::Error;

fn hex(s: &str) -> Vec<u8> {
    (0..s.len())
        .step_by(2)
        .map(|i| u8::from_str_radix(&s[i..i + 2], 16).unwrap())
        .collect()
}

fn header(frame: &str) -> Header {
    Header {
        seq: 3,
        stamp: RosTime {
            sec: 5,
            nsec: 250_000_000,
        },
        frame_id: frame.into(),
    }
}

fn sample_tf() -> TfMessageMsg {
    let t = |parent: &str, child: &str| TransformStampedMsg {
        header: header(parent),
        child_frame_id: child.into(),
        transform: Pose {
            position: [0.1, 0.0, 0.2],
            orientation: [0.0, 0.0, 0.0, 1.0],
        },
    };
    TfMessageMsg {
        transforms: vec![t("base_link", "laser"), t("base_link", "imu")],
    }
}

/// Serializes, decodes, compares, then checks that every strict prefix and one extra byte fail
/// with `Error::Format` (and never panic).
fn check_round_trip_and_truncation<M: RosMessage + PartialEq + std::fmt::Debug>(m: &M) {
    let bytes = m.encode().unwrap();
    assert_eq!(&M::decode(&bytes).unwrap(), m);
    for n in 0..bytes.len() {
        assert!(
            matches!(M::decode(&bytes[..n]), Err(Error::Format(_))),
            "prefix {n}"
        );
    }
    let mut long = bytes.clone();
    long.push(0);
    assert!(matches!(M::decode(&long), Err(Error::Format(_))));
}

#[test]
fn range_matches_genpy_bytes() {
    let m = RangeMsg {
        header: header("sonar"),
        radiation_type: 0,
        field_of_view: 0.5,
        min_range: 0.02,
        max_range: 3.0,
        range: 1.25,
    };
    let genpy = hex("030000000500000080b2e60e05000000736f6e6172000000003f0ad7a33c000040400000a03f");
    assert_eq!(m.encode().unwrap(), genpy);
    assert_eq!(RangeMsg::decode(&genpy).unwrap(), m);
    check_round_trip_and_truncation(&m);
}

#[test]
fn laser_scan_matches_genpy_bytes() {
    let genpy = hex(concat!(
        "010000000700000005000000050000006c61736572000080bf0000803f0000803f00000000000000",
        "00cdcccc3d0000f041030000000000803f0000807f0000204000000000"
    ));
    let m = LaserScanMsg::decode(&genpy).unwrap();
    assert_eq!(m.header.frame_id, "laser");
    assert_eq!(m.header.stamp, RosTime { sec: 7, nsec: 5 });
    assert_eq!(m.ranges, vec![1.0, f32::INFINITY, 2.5]);
    assert_eq!((m.angle_min, m.range_max), (-1.0, 30.0));
    assert_eq!(m.encode().unwrap(), genpy);
    check_round_trip_and_truncation(&m);
}

#[test]
fn all_types_round_trip() {
    let imu = ImuMsg {
        header: header("imu"),
        orientation: [0.1, 0.2, 0.3, 0.9],
        orientation_covariance: [0.5; 9],
        angular_velocity: [1.0, 2.0, 3.0],
        angular_velocity_covariance: [-1.0; 9],
        linear_acceleration: [0.0, 0.0, 9.81],
        linear_acceleration_covariance: [0.0; 9],
    };
    check_round_trip_and_truncation(&imu);
    let mut odom = OdometryMsg {
        header: header("odom"),
        child_frame_id: "base_link".into(),
        ..Default::default()
    };
    odom.pose.orientation = [0.0, 0.0, 0.6, 0.8];
    odom.twist_covariance[35] = 2.0;
    check_round_trip_and_truncation(&odom);
    let pose = PoseStampedMsg {
        header: header("map"),
        pose: odom.pose,
    };
    check_round_trip_and_truncation(&pose);
    check_round_trip_and_truncation(&sample_tf());
    check_round_trip_and_truncation(&LaserScanMsg {
        header: header("l"),
        ..Default::default()
    });
}

#[test]
fn huge_announced_lengths_fail_cleanly() {
    // A TFMessage claiming 2^32-1 transforms in 4 bytes.
    assert!(matches!(
        TfMessageMsg::decode(&[0xff; 4]),
        Err(Error::Format(_))
    ));
    // A LaserScan whose range count exceeds the buffer.
    let mut bytes = LaserScanMsg::default().encode().unwrap();
    let n = bytes.len();
    bytes[n - 8..n - 4].copy_from_slice(&u32::MAX.to_le_bytes());
    assert!(matches!(
        LaserScanMsg::decode(&bytes),
        Err(Error::Format(_))
    ));
}

#[test]
fn garbage_never_panics() {
    let mut state = 0x1234_5678_u32;
    for len in 0..300 {
        let buf: Vec<u8> = (0..len)
            .map(|_| {
                state = state.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
                (state >> 24) as u8
            })
            .collect();
        let _ = LaserScanMsg::decode(&buf);
        let _ = ImuMsg::decode(&buf);
        let _ = RangeMsg::decode(&buf);
        let _ = OdometryMsg::decode(&buf);
        let _ = PoseStampedMsg::decode(&buf);
        let _ = TfMessageMsg::decode(&buf);
    }
}
