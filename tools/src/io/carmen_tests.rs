//! Unit tests of `carmen`: priors in rebased and raw logs, ranges, gzip, malformed input, and the
//! two fixtures in tests/data (Intel corrected log excerpt, MIT CSAIL raw log excerpt).

use super::*;
use std::io::{Read, Write};

fn fixture(name: &str) -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../tests/data")
        .join(name)
}

fn flaser(ranges: &str, n: usize, pose: (f64, f64, f64), odom: (f64, f64, f64), t: f64) -> String {
    format!(
        "FLASER {n} {ranges} {} {} {} {} {} {} {t} host {t}\n",
        pose.0, pose.1, pose.2, odom.0, odom.1, odom.2
    )
}

fn odom(p: (f64, f64, f64), t: f64) -> String {
    format!("ODOM {} {} {} 0 0 0 {t} host {t}\n", p.0, p.1, p.2)
}

fn increment_of(s: &CarmenScan) -> (f64, f64, f64) {
    match s.prior {
        Some(MotionPrior::OdometryIncrement { dx, dy, dyaw }) => (dx, dy, dyaw),
        other => panic!("no increment: {other:?}"),
    }
}

fn close(a: (f64, f64, f64), b: (f64, f64, f64)) -> bool {
    (a.0 - b.0).abs() < 1e-9 && (a.1 - b.1).abs() < 1e-9 && (a.2 - b.2).abs() < 1e-9
}

/// The corrected-log layout: ODOM chain, FLASER with the corrected pose, ODOM rebase with the
/// corrected pose and stamp 0, NEFF, then the next chain.
fn rebased_log() -> String {
    let mut s = String::from("# header\nPARAM robot_frontlaser_offset 0.1 nohost 0\n");
    s += &odom((0.0, 0.0, 0.0), 1.0);
    s += &odom((0.5, 0.0, 0.0), 1.5);
    s += &flaser(
        "1 2 3 81.8 81.8",
        5,
        (0.4, 0.1, 0.05),
        (0.4, 0.1, 0.05),
        1.5,
    );
    s += &odom((0.4, 0.1, 0.05), 0.0);
    s += "NEFF 15\n";
    s += &odom((0.9, 0.1, 0.05), 2.0);
    s += &odom((1.4, 0.1, std::f64::consts::FRAC_PI_2 + 0.05), 2.5);
    s += &flaser("1 2 0 4 5", 5, (1.3, 0.2, 1.6), (1.3, 0.2, 1.6), 2.5);
    s += &odom((1.3, 0.2, 1.6), 1.1e-42);
    s
}

#[test]
fn rebased_log_priors_start_at_the_rebase_pose() {
    let log = read_carmen(rebased_log().as_bytes(), &CarmenOptions::default()).unwrap();
    assert_eq!(log.odometry_source, OdometrySource::OdomLines);
    assert_eq!(log.scans.len(), 2);
    assert!(log.scans[0].prior.is_none());
    // From the rebase pose (0.4, 0.1, 0.05) to the last ODOM (1.4, 0.1, π/2 + 0.05): 1 m along
    // the previous heading 0.05 rad, yaw change π/2.
    let (c, s) = (0.05f64.cos(), 0.05f64.sin());
    let expect = (c * 1.0, -s * 1.0, std::f64::consts::FRAC_PI_2);
    assert!(
        close(increment_of(&log.scans[1]), expect),
        "{:?}",
        log.scans[1].prior
    );
    // Rebase lines are not odometry samples.
    assert_eq!(log.odometry.len(), 4);
    assert!(log.odometry.iter().all(|p| p.stamp >= 1.0));
    assert_eq!(log.base_from_laser.translation.x, 0.1);
    let pose = log.scans[1].world_from_laser.unwrap();
    assert_eq!(pose.translation.x, 1.3);
    assert!((pose.rotation.angle() - 1.6).abs() < 1e-15);
}

#[test]
fn ranges_no_return_and_invalid() {
    let log = read_carmen(rebased_log().as_bytes(), &CarmenOptions::default()).unwrap();
    let s0 = &log.scans[0].scan;
    assert_eq!(s0.range_max, 81.8, "detected clamp value");
    assert_eq!(&s0.ranges[..3], &[1.0, 2.0, 3.0]);
    assert!(s0.ranges[3] == f32::INFINITY && s0.ranges[4] == f32::INFINITY);
    assert!(log.scans[1].scan.ranges[2].is_nan(), "0 = invalid");
    let opts = CarmenOptions {
        no_return_range: Some(2.5),
        ..Default::default()
    };
    let log = read_carmen(rebased_log().as_bytes(), &opts).unwrap();
    assert_eq!(log.scans[0].scan.ranges[2], f32::INFINITY);
    assert_eq!(log.scans[0].scan.range_max, 2.5);
}

#[test]
fn raw_log_uses_laser_line_odometry() {
    let mut s = flaser("1 2 3", 3, (9.0, 9.0, 0.0), (1.0, 2.0, 0.0), 1.0);
    s += &flaser("1 2 4", 3, (9.0, 9.0, 0.0), (1.0, 3.0, 0.5), 2.0);
    let log = read_carmen(s.as_bytes(), &CarmenOptions::default()).unwrap();
    assert_eq!(log.odometry_source, OdometrySource::LaserLines);
    assert!(close(increment_of(&log.scans[1]), (0.0, 1.0, 0.5)));
    // The largest reading occurs once → no clamp detected → all finite.
    assert!(log.scans[0].scan.ranges.iter().all(|r| r.is_finite()));
    // Forcing ODOM lines without any gives no prior.
    let opts = CarmenOptions {
        odometry_source: OdometrySource::OdomLines,
        ..Default::default()
    };
    let log = read_carmen(s.as_bytes(), &opts).unwrap();
    assert!(log.scans[1].prior.is_none());
}

#[test]
fn gzip_equals_plain() {
    let text = rebased_log();
    let mut gz = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::default());
    gz.write_all(text.as_bytes()).unwrap();
    let gz = gz.finish().unwrap();
    let a = read_carmen(text.as_bytes(), &CarmenOptions::default()).unwrap();
    let b = read_carmen(gz.as_slice(), &CarmenOptions::default()).unwrap();
    assert_eq!(
        format!("{a:?}"),
        format!("{b:?}"),
        "NaN ranges compare by text"
    );
    assert!(matches!(
        read_carmen(&gz[..gz.len() / 2], &CarmenOptions::default()),
        Err(Error::Io(_))
    ));
}

#[test]
fn malformed_logs_are_errors() {
    let e = read_carmen("# x\nODOM 1 2\n".as_bytes(), &CarmenOptions::default()).unwrap_err();
    assert!(e.to_string().contains("line 2"), "{e}");
    let e = read_carmen(
        "ODOM 1 2 3 0 0 0 1 h 1\n".as_bytes(),
        &CarmenOptions::default(),
    );
    assert!(matches!(e, Err(Error::Format(_))), "no scan");
    let bad_utf8: &[u8] = b"FLASER 1 \xff\n";
    assert!(read_carmen(bad_utf8, &CarmenOptions::default()).is_err());
}

#[test]
fn intel_excerpt_fixture() {
    let log = read_carmen_file(
        fixture("intel-corrected-head300.log.gz"),
        &Default::default(),
    );
    let log = log.unwrap();
    assert_eq!(log.scans.len(), 11);
    assert_eq!(log.odometry_source, OdometrySource::OdomLines);
    let s0 = &log.scans[0];
    assert_eq!((s0.scan.ranges.len(), s0.scan.range_max), (180, 81.83));
    assert!((s0.scan.angle_increment - 1f64.to_radians()).abs() < 1e-12);
    assert_eq!(s0.scan.stamp, 32.9068);
    assert_eq!(s0.world_from_laser.unwrap().translation.x, 0.600266);
    // The odometry prior predicts the corrected relative pose to within a few cm / degrees.
    for w in log.scans.windows(2) {
        let truth = w[0].world_from_laser.unwrap().inverse() * w[1].world_from_laser.unwrap();
        let (dx, dy, dyaw) = increment_of(&w[1]);
        let err = truth.inverse() * Iso2::new(Vector2::new(dx, dy), dyaw);
        assert!(err.translation.vector.norm() < 0.2 && err.rotation.angle().abs() < 0.2);
    }
}

#[test]
fn mit_csail_excerpt_fixture() {
    let log = read_carmen_file(fixture("mit-csail-head12.clf"), &Default::default()).unwrap();
    assert_eq!(log.scans.len(), 9);
    // The raw log's poses are its odometry: Auto does not take them as the prior …
    assert_eq!(log.odometry_source, OdometrySource::None);
    assert!(log.scans[1].prior.is_none() && !log.warnings.is_empty());
    // … asked for, they are.
    let opts = CarmenOptions {
        odometry_source: OdometrySource::LaserLines,
        ..Default::default()
    };
    let log = read_carmen_file(fixture("mit-csail-head12.clf"), &opts).unwrap();
    assert!(log.prior_is_reference);
    let s = &log.scans[0].scan;
    assert_eq!((s.ranges.len(), s.range_max), (361, 81.91));
    assert!((s.beam_angle(360) - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
    assert_eq!(s.ranges[24], f32::INFINITY);
    assert_eq!(s.ranges[0], 1.40);
    assert!(log.scans[1].prior.is_some());
}

/// The Intel excerpt without its ODOM lines: laser lines whose odometry is the corrected pose.
fn intel_excerpt_without_odom_lines() -> String {
    let file = std::fs::File::open(fixture("intel-corrected-head300.log.gz")).unwrap();
    let mut text = String::new();
    flate2::read::GzDecoder::new(file)
        .read_to_string(&mut text)
        .unwrap();
    text.lines()
        .filter(|l| !l.starts_with("ODOM"))
        .map(|l| format!("{l}\n"))
        .collect()
}

#[test]
fn laser_line_odometry_equal_to_the_poses_is_not_picked_by_auto() {
    let text = intel_excerpt_without_odom_lines();
    let with = |source| {
        let opts = CarmenOptions {
            odometry_source: source,
            ..Default::default()
        };
        read_carmen(text.as_bytes(), &opts)
    };
    // Auto falls back to no odometry, and says so.
    let auto = with(OdometrySource::Auto).unwrap();
    assert_eq!(auto.odometry_source, OdometrySource::None);
    assert!(auto.scans.iter().all(|s| s.prior.is_none()));
    assert!(
        auto.warnings[0].contains("equal their poses"),
        "{:?}",
        auto.warnings
    );
    assert!(!auto.prior_is_reference);
    // Asked for, it is used, flagged as no reference to score against.
    let asked = with(OdometrySource::LaserLines).unwrap();
    assert!(asked.prior_is_reference && asked.scans[1].prior.is_some());
    assert!(
        asked.warnings[0].contains("no reference"),
        "{:?}",
        asked.warnings
    );
    // None gives no prior even where ODOM lines exist.
    let opts = CarmenOptions {
        odometry_source: OdometrySource::None,
        ..Default::default()
    };
    let none = read_carmen_file(fixture("intel-corrected-head300.log.gz"), &opts).unwrap();
    assert!(none.scans.iter().all(|s| s.prior.is_none()) && none.warnings.is_empty());
    // Raw logs (odometry differs from the poses) keep the laser-line prior, without warning.
    let mut raw = flaser("1 2 3", 3, (9.0, 9.0, 0.0), (1.0, 2.0, 0.0), 1.0);
    raw += &flaser("1 2 4", 3, (9.0, 9.0, 0.0), (1.0, 3.0, 0.5), 2.0);
    let log = read_carmen(raw.as_bytes(), &CarmenOptions::default()).unwrap();
    assert!(log.warnings.is_empty() && log.scans[1].prior.is_some());
}

#[test]
fn a_gzip_bomb_ends_at_the_budget() {
    // 64 MiB of comment lines compress to ≈ 64 KiB; a 1 MiB budget stops the read early.
    let mut gz = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::best());
    let line = [b"# ".as_slice(), &[b'x'; 1021], b"\n"].concat();
    for _ in 0..(64 << 10) {
        gz.write_all(&line).unwrap();
    }
    let gz = gz.finish().unwrap();
    let options = CarmenOptions {
        budget: MemoryBudget::new(1 << 20),
        ..CarmenOptions::default()
    };
    let e = read_carmen(gz.as_slice(), &options).unwrap_err();
    assert!(matches!(e, Error::Rejected(_)), "{e}");
    assert!(
        e.to_string().contains("over the memory budget of 1048576"),
        "{e}"
    );
    // One line without an end is refused at 1 MiB whatever the budget.
    let endless = vec![b'7'; (2 << 20) as usize];
    let e = read_carmen(endless.as_slice(), &CarmenOptions::default()).unwrap_err();
    assert!(
        e.to_string().contains("CARMEN log line 1: longer than"),
        "{e}"
    );
}
