//! Tests of the synchroniser's readings in and scan values out through the C ABI.

use super::*;
use crate::ffi::slam_scan::{OCTOSLAM_ALTITUDE_DOWNWARD_RANGE, OCTOSLAM_ALTITUDE_Z};
use crate::ffi::sync::tests::default_config;
use crate::ffi::sync::{octoslam_sensor_sync_free, octoslam_sensor_sync_new};
use std::ptr::{null, null_mut};

fn new_sync(use_odometry: bool) -> *mut octoslam_sensor_sync {
    let c = crate::ffi::sync::octoslam_sync_config {
        use_odometry,
        ..default_config()
    };
    let mut s = null_mut();
    assert_eq!(
        // SAFETY: test code: live handles and valid pointers made above.
        unsafe { octoslam_sensor_sync_new(&c, &mut s) },
        octoslam_status::Ok
    );
    s
}

fn imu(stamp: f64, roll: f64) -> octoslam_imu_reading {
    octoslam_imu_reading {
        stamp,
        roll,
        pitch: -roll,
        yaw: f64::NAN,
        yaw_rate: 0.5,
    }
}

unsafe fn push_imu(s: *mut octoslam_sensor_sync, r: octoslam_imu_reading) -> octoslam_push_result {
    let mut out = octoslam_push_result::Stored;
    // SAFETY: `s` is a live synchroniser (the caller's contract); `out` is a local.
    let st = unsafe { octoslam_sensor_sync_push_imu(s, r, &mut out) };
    assert_eq!(st, octoslam_status::Ok);
    out
}

#[test]
fn imu_readings_in_attitude_out_with_the_rules_of_the_core() {
    // SAFETY: test code: live handles and valid pointers made above.
    unsafe {
        let s = new_sync(false);
        let mut a = octoslam_imu_reading::default();
        assert_eq!(
            octoslam_sensor_sync_attitude(s, 3.0, &mut a),
            octoslam_status::Ok
        );
        assert!(a.roll == 0.0 && a.stamp == 3.0 && a.yaw.is_nan() && a.yaw_rate.is_nan());
        for k in 0..=50 {
            let t = 1.0 + 0.02 * f64::from(k);
            assert_eq!(push_imu(s, imu(t, 0.1 * t)), octoslam_push_result::Stored);
        }
        assert_eq!(push_imu(s, imu(1.5, 0.0)), octoslam_push_result::OutOfOrder);
        assert_eq!(
            push_imu(s, imu(f64::NAN, 0.0)),
            octoslam_push_result::NonFinite
        );
        assert_eq!(
            octoslam_sensor_sync_push_imu(s, imu(2.02, 0.202), null_mut()),
            octoslam_status::Ok
        );
        let mut settled = true;
        assert_eq!(
            octoslam_sensor_sync_settled(s, 1.95, 1.95, &mut settled),
            octoslam_status::Ok
        );
        assert!(
            !settled,
            "the altitude stream is expected and has sent nothing"
        );
        assert_eq!(
            octoslam_sensor_sync_attitude(s, 1.5, &mut a),
            octoslam_status::Ok
        );
        assert!(
            (a.roll - 0.15).abs() < 1e-12 && (a.pitch + 0.15).abs() < 1e-12,
            "{a:?}"
        );
        assert!(a.yaw.is_nan() && a.yaw_rate == 0.5 && a.stamp == 1.5);
        let marker = octoslam_imu_reading { stamp: -7.0, ..a };
        let mut untouched = marker;
        let st = octoslam_sensor_sync_attitude(s, 2.5, &mut untouched);
        assert_eq!(st, octoslam_status::Rejected);
        assert_eq!(untouched.stamp, marker.stamp);
        assert_eq!(
            octoslam_sensor_sync_attitude(null(), 1.0, &mut a),
            octoslam_status::NullArgument
        );
        assert_eq!(
            octoslam_sensor_sync_attitude(s, 1.0, null_mut()),
            octoslam_status::NullArgument
        );
        octoslam_sensor_sync_free(s);
    }
}

#[test]
fn altitude_readings_in_and_out() {
    // SAFETY: test code: live handles and valid pointers made above.
    unsafe {
        let s = new_sync(false);
        let mut h = octoslam_altitude::default();
        assert_eq!(
            octoslam_sensor_sync_altitude(s, 1.0, &mut h),
            octoslam_status::Ok
        );
        assert_eq!(
            (h.value, h.kind),
            (0.0, OCTOSLAM_ALTITUDE_Z),
            "no altitude sensor: z = 0"
        );
        let reading = |stamp, value| octoslam_altitude {
            stamp,
            value,
            kind: OCTOSLAM_ALTITUDE_DOWNWARD_RANGE,
        };
        let mut r = octoslam_push_result::NonFinite;
        for (t, v) in [(1.0, 1.0), (2.0, 2.0)] {
            let st = octoslam_sensor_sync_push_altitude(s, reading(t, v), &mut r);
            assert_eq!((st, r), (octoslam_status::Ok, octoslam_push_result::Stored));
        }
        let bad = octoslam_altitude {
            kind: 0,
            ..reading(3.0, 1.0)
        };
        r = octoslam_push_result::OutOfOrder;
        let st = octoslam_sensor_sync_push_altitude(s, bad, &mut r);
        assert_eq!(
            (st, r),
            (
                octoslam_status::InvalidArgument,
                octoslam_push_result::OutOfOrder
            )
        );
        assert_eq!(
            octoslam_sensor_sync_altitude(s, 1.25, &mut h),
            octoslam_status::Ok
        );
        assert!((h.value - 1.25).abs() < 1e-12 && h.kind == OCTOSLAM_ALTITUDE_DOWNWARD_RANGE);
        assert_eq!(
            octoslam_sensor_sync_altitude(s, 2.05, &mut h),
            octoslam_status::Ok
        );
        assert_eq!(
            (h.value, h.stamp),
            (2.0, 2.0),
            "the nearest reading as measured"
        );
        assert_eq!(
            octoslam_sensor_sync_altitude(s, 2.5, &mut h),
            octoslam_status::Rejected
        );
        octoslam_sensor_sync_free(s);
    }
}

#[test]
fn odometry_poses_in_increments_out() {
    // SAFETY: test code: live handles and valid pointers made above.
    unsafe {
        let s = new_sync(true);
        let half = std::f64::consts::FRAC_1_SQRT_2;
        // Facing +y (yaw 90°), then 2 m further along +y and turned by another 0.4 rad.
        let (c, sn) = (
            (std::f64::consts::FRAC_PI_4 + 0.2).cos(),
            (std::f64::consts::FRAC_PI_4 + 0.2).sin(),
        );
        let a = octoslam_stamped_pose {
            stamp: 0.0,
            xyz: [1.0, 1.0, 0.0],
            quat_xyzw: [0.0, 0.0, 2.0 * half, 2.0 * half], // normalised on input
        };
        let b = octoslam_stamped_pose {
            stamp: 2.0,
            xyz: [1.0, 3.0, 0.0],
            quat_xyzw: [0.0, 0.0, sn, c],
        };
        for p in [a, b] {
            assert_eq!(
                octoslam_sensor_sync_push_odometry(s, p, null_mut()),
                octoslam_status::Ok
            );
        }
        let zero = octoslam_stamped_pose {
            stamp: 3.0,
            ..Default::default()
        };
        let st = octoslam_sensor_sync_push_odometry(s, zero, null_mut());
        assert_eq!(st, octoslam_status::InvalidArgument);
        let mut p = octoslam_stamped_pose::default();
        assert_eq!(
            octoslam_sensor_sync_odometry(s, 1.0, &mut p),
            octoslam_status::Ok
        );
        assert!((p.xyz[1] - 2.0).abs() < 1e-12 && p.stamp == 1.0);
        let mut m = octoslam_motion_prior::default();
        let st = octoslam_sensor_sync_odometry_increment(s, 0.0, 1.0, &mut m);
        assert_eq!(st, octoslam_status::Ok);
        assert_eq!(m.kind, OCTOSLAM_MOTION_PRIOR_ODOMETRY_INCREMENT);
        assert!((m.dx - 1.0).abs() < 1e-12 && m.dy.abs() < 1e-12 && (m.dyaw - 0.2).abs() < 1e-12);
        let st = octoslam_sensor_sync_odometry_increment(s, 0.0, 2.5, &mut m);
        assert_eq!(st, octoslam_status::Rejected);
        assert_eq!(
            octoslam_sensor_sync_odometry(s, -1.0, &mut p),
            octoslam_status::Rejected
        );
        octoslam_sensor_sync_free(s);
    }
}
