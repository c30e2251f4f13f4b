//! Tests of [`SensorSync`]: the waiting rule, interpolation, the line fit and the fallbacks.

use super::*;
use crate::math::iso3_from_xyz_rpy;

fn imu(stamp: f64, roll: f64, pitch: f64, yaw: Option<f64>, rate: Option<f64>) -> Attitude {
    Attitude {
        stamp,
        roll,
        pitch,
        yaw,
        yaw_rate: rate,
    }
}

fn range(stamp: f64, value: f64) -> Altitude {
    Altitude {
        stamp,
        value,
        kind: AltitudeKind::DownwardRange,
    }
}

fn near(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

fn sync(config: SyncConfig) -> SensorSync {
    SensorSync::new(config).unwrap()
}

#[test]
fn attitude_interpolated_then_nearest_then_missing() {
    let mut s = sync(SyncConfig::default());
    let level = s.attitude_at(5.0).unwrap();
    assert_eq!(
        (level.roll, level.pitch, level.stamp),
        (0.0, 0.0, 5.0),
        "no IMU: level"
    );
    assert!(level.yaw_rate.is_none());
    s.push_imu(imu(1.0, 0.1, -0.2, Some(3.1), Some(0.5)));
    s.push_imu(imu(2.0, 0.3, 0.0, Some(-3.1), Some(1.5))); // the yaw wraps through ±π
    let a = s.attitude_at(1.5).unwrap();
    assert!(
        near(a.roll, 0.2, 5e-3) && near(a.pitch, -0.1, 5e-3),
        "{a:?}"
    );
    assert!(near(a.yaw_rate.unwrap(), 1.0, 1e-12));
    assert!(near(a.yaw.unwrap().abs(), std::f64::consts::PI, 1e-2));
    assert_eq!(
        s.attitude_at(2.05).unwrap().roll,
        0.3,
        "nearest within 0.1 s"
    );
    let missing = s.attitude_at(2.2).unwrap_err().to_string();
    assert!(missing.contains("no IMU reading within 0.1 s"), "{missing}");
    // Without a yaw, roll and pitch are linear along the shorter arc.
    let mut flat = sync(SyncConfig::default());
    flat.push_imu(imu(1.0, 0.1, -0.2, None, None));
    flat.push_imu(imu(2.0, 0.3, 0.0, None, None));
    let a = flat.attitude_at(1.5).unwrap();
    assert!(near(a.roll, 0.2, 1e-12) && near(a.pitch, -0.1, 1e-12) && a.yaw_rate.is_none());
    // A switched-off IMU stream is level whatever was pushed.
    let mut off = sync(SyncConfig {
        use_imu: false,
        ..SyncConfig::default()
    });
    off.push_imu(imu(1.0, 0.5, 0.5, None, None));
    assert_eq!(off.attitude_at(1.0).unwrap().roll, 0.0);
}

#[test]
fn roll_and_pitch_from_the_line_through_the_window() {
    // 50 Hz readings of a linear roll/pitch with ±1° alternating noise on roll.
    let mut s = sync(SyncConfig::default()); // attitude_window_s = 0.1
    for k in 0..=100 {
        let t = 1.0 + 0.02 * k as f64;
        let noise = if k % 2 == 0 { 0.0175 } else { -0.0175 };
        let (roll, pitch) = (0.1 + 0.3 * (t - 1.0) + noise, -0.05 - 0.2 * (t - 1.0));
        s.push_imu(imu(t, roll, pitch, Some(0.5), Some(0.0)));
    }
    let a = s.attitude_at(2.0).unwrap();
    // 11 readings, 6 of one sign: the line is off by 0.0175/11 at most; one reading by 0.0175.
    assert!(
        near(a.roll, 0.4, 0.0175 / 5.0) && near(a.pitch, -0.25, 1e-9),
        "{a:?}"
    );
    let edge = s.attitude_at(1.0).unwrap();
    assert!(
        near(edge.roll, 0.1 + 0.0175, 1e-9),
        "at the first reading: as read"
    );
    let mut plain = sync(SyncConfig {
        attitude_window_s: 0.0,
        ..SyncConfig::default()
    });
    for (t, roll) in [(1.0, 0.1), (1.02, 0.3), (1.04, 0.1)] {
        plain.push_imu(imu(t, roll, 0.0, None, None));
    }
    assert!(near(plain.attitude_at(1.02).unwrap().roll, 0.3, 1e-12));
}

#[test]
fn a_scan_waits_for_the_imu_window_and_the_altitude() {
    // The IMU is settled once it reaches the scan stamp + the window, or given up waiting for
    // wait_s + the window of scan stamps.
    let mut w = sync(SyncConfig {
        use_altitude: false,
        ..SyncConfig::default()
    });
    w.push_imu(imu(3.0, 0.0, 0.0, None, None));
    assert!(!w.settled(2.95, 2.95) && w.settled(2.9, 2.95));
    assert!(!w.settled(3.5, 3.65) && w.settled(3.5, 3.75));
    let mut s = sync(SyncConfig {
        use_imu: false,
        ..SyncConfig::default()
    });
    assert!(
        !s.settled(1.0, 1.0),
        "waiting for an altitude at or after 1.0"
    );
    s.push_altitude(range(0.9, 1.0));
    assert!(
        !s.settled(1.0, 1.05) && s.settled(1.0, 1.1),
        "…or a scan 0.1 s newer"
    );
    s.push_altitude(range(1.1, 2.0));
    assert!(s.settled(1.0, 1.0));
    let h = s.altitude_at(1.0).unwrap();
    assert!(near(h.value, 1.5, 1e-12) && h.kind == AltitudeKind::DownwardRange);
    assert!(s
        .altitude_at(1.3)
        .unwrap_err()
        .to_string()
        .contains("no altitude reading"));
    assert!(s.odometry_at(1.0).is_none());
    let none = sync(SyncConfig::default()).altitude_at(2.0).unwrap();
    assert_eq!(
        (none.value, none.kind),
        (0.0, AltitudeKind::Z),
        "no altitude sensor: z = 0"
    );
}

#[test]
fn odometry_interpolated_and_as_an_increment() {
    let mut s = sync(SyncConfig {
        use_imu: false,
        use_altitude: false,
        use_odometry: true,
        ..SyncConfig::default()
    });
    assert!(!s.settled(1.0, 1.0));
    let a = iso3_from_xyz_rpy(1.0, 1.0, 0.0, 0.0, 0.0, std::f64::consts::FRAC_PI_2);
    let b = iso3_from_xyz_rpy(1.0, 3.0, 0.0, 0.0, 0.0, std::f64::consts::FRAC_PI_2 + 0.4);
    assert_eq!(
        s.push_odometry(StampedPose::new(0.0, a)),
        PushResult::Stored
    );
    assert_eq!(
        s.push_odometry(StampedPose::new(2.0, b)),
        PushResult::Stored
    );
    assert!(s.settled(1.0, 1.0));
    let mid = s.odometry_at(1.0).unwrap();
    assert!(near(mid.translation.y, 2.0, 1e-12));
    let Some(MotionPrior::OdometryIncrement { dx, dy, dyaw }) = s.odometry_increment(0.0, 1.0)
    else {
        panic!("no increment")
    };
    assert!(near(dx, 1.0, 1e-12) && near(dy, 0.0, 1e-12) && near(dyaw, 0.2, 1e-12));
    assert!(s.odometry_increment(-0.1, 1.0).is_none());
    s.clear();
    assert!(s.odometry_at(1.0).is_none());
}

#[test]
fn seen_streams_stay_present_after_a_clear_and_bad_configs_are_errors() {
    let mut s = sync(SyncConfig::default());
    assert_eq!(
        s.push_imu(imu(f64::NAN, 0.0, 0.0, None, None)),
        PushResult::NonFinite
    );
    assert!(s.imu_seen() && !s.altitude_seen());
    assert!(
        s.attitude_at(0.0).is_err(),
        "an IMU that sent nothing usable is not 'level'"
    );
    s.push_altitude(range(1.0, 1.0));
    s.clear();
    assert!(s.altitude_at(1.0).is_err());
    for bad in [
        SyncConfig {
            attitude_window_s: f64::INFINITY,
            ..SyncConfig::default()
        },
        SyncConfig {
            nearest_tolerance_s: -0.1,
            ..SyncConfig::default()
        },
        SyncConfig {
            wait_s: f64::NAN,
            ..SyncConfig::default()
        },
    ] {
        let e = SensorSync::new(bad).unwrap_err();
        assert!(matches!(e, Error::Config(_)), "{e}");
    }
    let forever = SyncConfig {
        wait_s: f64::INFINITY,
        jump_back_s: f64::INFINITY,
        ..SyncConfig::default()
    };
    assert!(SensorSync::new(forever).is_ok());
}
