//! The stamp matching called through bindgen's declarations only, next to a Rust `SensorSync`
//! fed the same readings: every answer must be identical, so a wrong field order, type or
//! parameter in the header shows up as a different value.

use std::ptr::null_mut;

use octoslam::math::iso3_from_xyz_rpy;
use octoslam::scan::{Altitude, AltitudeKind, Attitude, MotionPrior};
use octoslam::sync::{SensorSync, StampedPose, SyncConfig};

use crate::sys;

/// A C synchroniser with odometry expected and a 0.06 s attitude window.
unsafe fn c_sync() -> *mut sys::octoslam_sensor_sync {
    let mut c: sys::octoslam_sync_config = std::mem::zeroed();
    let size = std::mem::size_of::<sys::octoslam_sync_config>();
    assert_eq!(
        sys::octoslam_sync_config_default(size, &mut c),
        sys::OCTOSLAM_STATUS_OK
    );
    c.attitude_window_s = 0.06;
    c.use_odometry = true;
    let mut s = null_mut();
    assert_eq!(
        sys::octoslam_sensor_sync_new(&c, &mut s),
        sys::OCTOSLAM_STATUS_OK
    );
    s
}

fn rust_sync() -> SensorSync {
    SensorSync::new(SyncConfig {
        attitude_window_s: 0.06,
        use_odometry: true,
        ..SyncConfig::default()
    })
    .unwrap()
}

/// IMU reading `k` (50 Hz): roll and pitch with a wobble, a yaw, a yaw rate.
fn imu(k: u32) -> Attitude {
    let t = 0.02 * f64::from(k);
    Attitude {
        stamp: t,
        roll: 0.1 * (3.0 * t).sin() + if k.is_multiple_of(2) { 0.01 } else { -0.01 },
        pitch: -0.05 + 0.02 * t,
        yaw: Some(1.0 + 0.3 * t),
        yaw_rate: Some(0.3),
    }
}

/// Pushes the same readings into both, checking that the push results agree.
unsafe fn feed(c: *mut sys::octoslam_sensor_sync, r: &mut SensorSync) {
    for k in 0..100 {
        let a = imu(k);
        let reading = sys::octoslam_imu_reading {
            stamp: a.stamp,
            roll: a.roll,
            pitch: a.pitch,
            yaw: a.yaw.unwrap(),
            yaw_rate: a.yaw_rate.unwrap(),
        };
        let mut out = sys::OCTOSLAM_PUSH_RESULT_NON_FINITE;
        assert_eq!(sys::octoslam_sensor_sync_push_imu(c, reading, &mut out), 0);
        assert_eq!(out, r.push_imu(a) as u32);
        if k % 5 == 0 {
            let h = Altitude {
                stamp: a.stamp,
                value: 1.0 + 0.1 * a.stamp,
                kind: AltitudeKind::DownwardRange,
            };
            let c_h = sys::octoslam_altitude {
                stamp: h.stamp,
                value: h.value,
                kind: sys::OCTOSLAM_ALTITUDE_DOWNWARD_RANGE,
            };
            assert_eq!(
                sys::octoslam_sensor_sync_push_altitude(c, c_h, null_mut()),
                0
            );
            r.push_altitude(h);
            let pose = iso3_from_xyz_rpy(a.stamp, 0.5 * a.stamp, 0.0, 0.0, 0.0, 0.2 * a.stamp);
            let q = pose.rotation.coords;
            let c_p = sys::octoslam_stamped_pose {
                stamp: a.stamp,
                xyz: [pose.translation.x, pose.translation.y, 0.0],
                quat_xyzw: [q[0], q[1], q[2], q[3]],
            };
            assert_eq!(
                sys::octoslam_sensor_sync_push_odometry(c, c_p, null_mut()),
                0
            );
            r.push_odometry(StampedPose::new(a.stamp, pose));
        }
    }
}

#[test]
fn the_c_synchroniser_answers_as_the_rust_one() {
    unsafe {
        let (c, mut r) = (c_sync(), rust_sync());
        feed(c, &mut r);
        for &(t, newest) in &[(1.0, 1.0), (1.93, 1.93), (1.93, 2.1), (2.5, 2.5)] {
            let mut settled = false;
            assert_eq!(
                sys::octoslam_sensor_sync_settled(c, t, newest, &mut settled),
                0
            );
            assert_eq!(settled, r.settled(t, newest), "settled({t}, {newest})");
        }
        for t in [0.0, 0.37, 1.01, 1.96, 1.985] {
            let (mut a, want) = (
                std::mem::zeroed::<sys::octoslam_imu_reading>(),
                r.attitude_at(t),
            );
            assert_eq!(sys::octoslam_sensor_sync_attitude(c, t, &mut a), 0);
            let want = want.unwrap();
            assert_eq!(
                (a.stamp, a.roll, a.pitch),
                (want.stamp, want.roll, want.pitch),
                "{t}"
            );
            assert_eq!(
                (a.yaw, a.yaw_rate),
                (want.yaw.unwrap(), want.yaw_rate.unwrap())
            );
            let mut h = std::mem::zeroed::<sys::octoslam_altitude>();
            assert_eq!(sys::octoslam_sensor_sync_altitude(c, t, &mut h), 0);
            let want = r.altitude_at(t).unwrap();
            assert_eq!((h.stamp, h.value), (want.stamp, want.value), "{t}");
            let mut p = std::mem::zeroed::<sys::octoslam_stamped_pose>();
            let status = sys::octoslam_sensor_sync_odometry(c, t, &mut p);
            match r.odometry_at(t) {
                Some(pose) => {
                    assert_eq!(status, 0);
                    assert_eq!(p.xyz[..2], [pose.translation.x, pose.translation.y]);
                    assert_eq!(p.quat_xyzw[2], pose.rotation.coords[2]);
                }
                None => assert_eq!(status, sys::OCTOSLAM_STATUS_REJECTED),
            }
        }
        let mut m = std::mem::zeroed::<sys::octoslam_motion_prior>();
        assert_eq!(
            sys::octoslam_sensor_sync_odometry_increment(c, 0.3, 1.7, &mut m),
            0
        );
        let Some(MotionPrior::OdometryIncrement { dx, dy, dyaw }) = r.odometry_increment(0.3, 1.7)
        else {
            panic!("no increment")
        };
        assert_eq!((m.kind, m.dx, m.dy, m.dyaw), (1, dx, dy, dyaw));
        sys::octoslam_sensor_sync_free(c);
    }
}
