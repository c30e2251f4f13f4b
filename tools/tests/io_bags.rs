//! ROS bags against Debian's own rosbag (python3-rosbag 1.15):
//! - our writer → `rosbag info` and the rosbag Python API (tests/tools/bag_dump.py) read every
//!   message back with the values we wrote, and accept our md5sums and definitions;
//! - Debian's writer (tests/tools/bag_make.py: bz2 and lz4 chunks, out-of-order messages, two
//!   connections on one topic) → our reader gives the same messages and the expected SensorLog.
//!
//! Skipped (with a printed note; a failure when `OCTOSLAM_REQUIRE_REFERENCE=1`) when `/usr/bin/python3` cannot import rosbag and the message
//! packages (python3-rosbag python3-sensor-msgs python3-nav-msgs python3-geometry-msgs
//! python3-tf2-msgs).

#[path = "tools/bag_lines.rs"]
mod bag_lines;

use bag_lines::{rust_lines, source_lines, AnyMsg, Lines};
use octoslam::math::iso3_from_xyz_rpy;
use octoslam::scan::Attitude;
use octoslam_tools::io::ros_msg::*;
use octoslam_tools::io::*;
use std::path::{Path, PathBuf};
use std::process::Command;

const PY: &str = "/usr/bin/python3";

fn python_ok() -> bool {
    let probe = "import rosbag, roslib.message, sensor_msgs.msg, nav_msgs.msg, geometry_msgs.msg, tf2_msgs.msg";
    let ok = Command::new(PY)
        .args(["-c", probe])
        .output()
        .is_ok_and(|o| o.status.success());
    if !ok {
        let msg = format!("{PY} cannot import Debian's rosbag and message packages");
        // CI sets this so that a missing tool fails the run instead of skipping it.
        if std::env::var_os("OCTOSLAM_REQUIRE_REFERENCE").is_some_and(|v| v == "1") {
            panic!("{msg}");
        }
        println!("note: skipping: {msg}");
    }
    ok
}

fn tools() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/tools")
}

/// A fresh directory under cargo's per-target temp dir (overwritten by the next run).
fn tmp_dir(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("io_bags")
        .join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn run_py(args: &[&str]) -> String {
    let path = format!("/usr/bin:{}", std::env::var("PATH").unwrap_or_default());
    let out = Command::new(PY)
        .args(args)
        .env("PATH", path)
        .output()
        .expect("run python");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{args:?} failed:\n{stderr}");
    String::from_utf8(out.stdout).expect("utf-8 output")
}

/// `bag_dump.py` output: message lines, DEF verdicts, per-topic counts.
fn python_dump(bag: &Path) -> (Lines, Vec<String>, Vec<(String, usize)>) {
    let out = run_py(&[
        tools().join("bag_dump.py").to_str().unwrap(),
        bag.to_str().unwrap(),
    ]);
    let (mut lines, mut defs, mut counts) = (Vec::new(), Vec::new(), Vec::new());
    for l in out.lines() {
        let mut t: Vec<String> = l.split('\t').map(str::to_owned).collect();
        match t.remove(0).as_str() {
            "MSG" => lines.push(t),
            "DEF" => defs.push(t.join(" ")),
            "COUNT" => counts.push((t[0].clone(), t[1].parse().unwrap())),
            other => panic!("unexpected dump line {other}"),
        }
    }
    (Lines(lines), defs, counts)
}

fn rosbag_info(bag: &Path) -> String {
    run_py(&["/usr/bin/rosbag", "info", bag.to_str().unwrap()])
}

/// (topic, callerid, record time, message).
type Written = Vec<(String, String, RosTime, AnyMsg)>;

/// A header `ms` milliseconds after our bags' start time.
fn hdr(seq: u32, ms: u32, frame: &str) -> Header {
    let stamp = RosTime {
        sec: 1_700_000_000 + ms / 1000,
        nsec: (ms % 1000) * 1_000_000,
    };
    Header {
        seq,
        stamp,
        frame_id: frame.into(),
    }
}

fn push(out: &mut Written, topic: &str, caller: &str, m: AnyMsg) {
    out.push((topic.into(), caller.into(), m.stamp(), m));
}

/// 300 scans of 1081 beams (several chunks), newest first (out of stamp order), alternating
/// between two publishers (two connections on /scan).
fn our_scans(out: &mut Written) {
    for i in (0..300u32).rev() {
        let mut s = LaserScanMsg {
            header: hdr(i, 25 * i, "laser"),
            angle_min: -2.35,
            angle_increment: 0.0043,
            range_max: 30.0,
            ..Default::default()
        };
        let range = |k: u32| {
            if k == 5 {
                f32::INFINITY
            } else {
                0.5 + ((k + i) % 97) as f32 * 0.1
            }
        };
        s.ranges = (0..1081).map(range).collect();
        s.intensities = if i % 3 == 0 { vec![7.0; 1081] } else { vec![] };
        let caller = if i % 2 == 0 { "/driver_a" } else { "/driver_b" };
        push(out, "/scan", caller, AnyMsg::Scan(s));
    }
}

/// Messages for our writer: all six types.
fn our_messages() -> Written {
    let mut out = Vec::new();
    let laser = iso3_from_xyz_rpy(0.1, 0.0, 0.2, std::f64::consts::PI, 0.0, 0.3);
    let tf = TransformStampedMsg {
        header: hdr(0, 0, "base_link"),
        child_frame_id: "laser".into(),
        transform: iso3_to_pose(&laser),
    };
    push(
        &mut out,
        "/tf_static",
        "",
        AnyMsg::Tf(TfMessageMsg {
            transforms: vec![tf],
        }),
    );
    our_scans(&mut out);
    for i in 0..100u32 {
        let roll = 0.01 * i as f64;
        let a = Attitude {
            stamp: 0.0,
            roll,
            pitch: -0.1,
            yaw: Some(0.2),
            yaw_rate: Some(0.3),
        };
        let imu = ImuMsg::from_attitude(&a, hdr(i, 10 * i + 3, "imu"));
        push(&mut out, "/imu/data", "", AnyMsg::Imu(imu));
        let range = 0.3 + 0.01 * i as f32;
        let header = hdr(i, 10 * i + 5, "sonar");
        let r = RangeMsg {
            header,
            min_range: 0.02,
            max_range: 3.0,
            range,
            ..Default::default()
        };
        push(&mut out, "/altitude", "", AnyMsg::Range(r));
    }
    for i in 0..50u32 {
        let pose = iso3_from_xyz_rpy(i as f64 * 0.1, 1.0, 0.0, 0.0, 0.0, 0.05 * i as f64);
        let p = StampedPose::new(0.0, pose);
        let mut o = OdometryMsg::from_stamped_pose(&p, hdr(i, 100 * i + 7, "odom"), "base_link");
        o.linear_velocity[0] = 0.4;
        push(&mut out, "/odom", "", AnyMsg::Odom(o));
        let g = PoseStampedMsg {
            header: hdr(i, 100 * i + 9, "map"),
            pose: iso3_to_pose(&pose),
        };
        push(&mut out, "/ground_truth", "", AnyMsg::Pose(g));
    }
    out
}

#[test]
fn our_bags_read_by_debian_rosbag() {
    if !python_ok() {
        return;
    }
    let dir = tmp_dir("ours");
    let bag_path = dir.join("ours.bag");
    let msgs = our_messages();
    let mut bag = BagWriter::create(&bag_path).unwrap();
    for (topic, caller, time, m) in &msgs {
        m.write(&mut bag, topic, caller, *time);
    }
    bag.finish().unwrap();

    let info = rosbag_info(&bag_path);
    assert!(
        info.contains("version:     2.0") && info.contains(&format!("messages:    {}", msgs.len())),
        "{info}"
    );
    assert!(
        info.contains("compression: none") && info.contains("(2 connections)"),
        "{info}"
    );
    assert!(
        info.contains("sensor_msgs/LaserScan     [90c7ef2dc6895d81024acba2ac42f369]"),
        "{info}"
    );

    let (lines, defs, counts) = python_dump(&bag_path);
    assert!(
        defs.iter().all(|d| d.ends_with(" ok")) && defs.len() == 7,
        "{defs:?}"
    );
    assert!(
        counts.contains(&("/scan".into(), 300)) && counts.contains(&("/imu/data".into(), 100)),
        "{counts:?}"
    );
    lines.assert_same(
        &source_lines(&msgs),
        "Debian's reading of our bag vs what we wrote",
    );
    rust_lines(&bag_path).assert_same(&lines, "our reading vs Debian's reading of our bag");
}

#[test]
fn sensor_log_bag_read_by_debian_rosbag() {
    if !python_ok() {
        return;
    }
    let dir = tmp_dir("log");
    let path = dir.join("log.bag");
    let log = read_sensor_log(&[make_debian_bags()[0].clone()], &BagTopics::default()).unwrap();
    write_sensor_log(
        std::fs::File::create(&path).unwrap(),
        &log,
        &BagTopics::default(),
    )
    .unwrap();
    let info = rosbag_info(&path);
    assert!(info.contains("/scan           40 msgs"), "{info}");
    let (lines, defs, _) = python_dump(&path);
    assert!(defs.iter().all(|d| d.ends_with(" ok")), "{defs:?}");
    rust_lines(&path).assert_same(
        &lines,
        "our reading vs Debian's reading of write_sensor_log",
    );
    let back = read_sensor_log(&[&path], &BagTopics::default()).unwrap();
    assert_eq!(
        (back.scans.len(), back.attitudes.len(), back.altitudes.len()),
        (40, 79, 72)
    );
    assert!(
        (back.base_from_laser.unwrap().translation.vector
            - log.base_from_laser.unwrap().translation.vector)
            .norm()
            < 1e-12
    );
}

/// Runs bag_make.py once per test process; returns [bz2, lz4, unordered].
fn make_debian_bags() -> Vec<PathBuf> {
    static DIR: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    let dir = DIR.get_or_init(|| {
        let d = tmp_dir("debian");
        run_py(&[
            tools().join("bag_make.py").to_str().unwrap(),
            d.to_str().unwrap(),
        ]);
        d
    });
    ["bz2.bag", "lz4.bag", "unordered.bag"]
        .iter()
        .map(|f| dir.join(f))
        .collect()
}

#[test]
fn debian_bags_read_by_us() {
    if !python_ok() {
        return;
    }
    for path in make_debian_bags() {
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        let (lines, _, counts) = python_dump(&path);
        assert_eq!(lines.0.len(), 281, "{name}");
        rust_lines(&path).assert_same(&lines, &name);
        assert!(counts.contains(&("/scan".into(), 40)));
        check_debian_sensor_log(
            &read_sensor_log(&[&path], &BagTopics::default()).unwrap(),
            &name,
        );
    }
    let info = rosbag_info(&make_debian_bags()[2]);
    assert!(
        info.contains("(2 connections)"),
        "unordered.bag must hold two /scan connections: {info}"
    );
}

/// What bag_make.py wrote, as a SensorLog.
fn check_debian_sensor_log(log: &SensorLog, name: &str) {
    let t0 = 1_600_000_000.0;
    assert_eq!(log.scans.len(), 40, "{name}");
    assert!(
        log.scans.windows(2).all(|w| w[0].stamp < w[1].stamp),
        "{name}: sorted"
    );
    assert!((log.scans[3].stamp - (t0 + 0.3)).abs() < 1e-6);
    let s = &log.scans[1];
    assert_eq!((s.ranges.len(), s.intensities.len()), (271, 271));
    assert!(
        s.ranges[0] == f32::INFINITY && s.ranges[1] == f32::NEG_INFINITY && s.ranges[2].is_nan()
    );
    assert_eq!(
        (s.ranges[3], s.range_min as f32, s.range_max),
        (45.0, 0.1, 30.0)
    );
    assert!(log.scans[0].intensities.is_empty());
    assert_eq!(log.laser_frame, "laser");
    assert_eq!(
        log.attitudes.len(),
        79,
        "{name}: one Imu without orientation"
    );
    let a = &log.attitudes[0];
    assert!(a.roll.abs() < 1e-12 && (a.pitch + 0.05).abs() < 1e-12 && a.yaw.unwrap().abs() < 1e-12);
    assert!((a.yaw_rate.unwrap() - 0.4 / 0.05f64.cos()).abs() < 1e-12);
    assert_eq!(log.altitudes.len(), 72, "{name}: +Inf ranges skipped");
    assert!((log.altitudes[1].value - 0.51).abs() < 1e-6);
    assert_eq!((log.odometry.len(), log.ground_truth.len()), (40, 40));
    assert!((log.ground_truth[10].pose.translation.z - 1.1).abs() < 1e-12);
    let expect = iso3_from_xyz_rpy(0.1, 0.0, 0.25, std::f64::consts::PI, 0.0, 0.3);
    let got = log.base_from_laser.expect("tf_static");
    assert!(
        (got.to_homogeneous() - expect.to_homogeneous()).abs().max() < 1e-12,
        "{name}: {got}"
    );
    assert!(
        log.notes
            .iter()
            .any(|n| n.contains("Imu without orientation")),
        "{:?}",
        log.notes
    );
}
