//! Readings into an [`octoslam_sensor_sync`] and the values of a scan out of it
//! (docs/design.md §17.2 and §13).
//!
//! Entry points: [`octoslam_sensor_sync_push_imu`] (an [`octoslam_imu_reading`]),
//! [`octoslam_sensor_sync_push_altitude`] (an `octoslam_altitude`),
//! [`octoslam_sensor_sync_push_odometry`] (an [`octoslam_stamped_pose`]), each reporting an
//! [`octoslam_push_result`]; [`octoslam_sensor_sync_settled`] (may a scan be processed yet),
//! [`octoslam_sensor_sync_attitude`], [`octoslam_sensor_sync_altitude`],
//! [`octoslam_sensor_sync_odometry`], [`octoslam_sensor_sync_odometry_increment`].

use nalgebra::{Quaternion, Translation3};

use super::boundary::{status_boundary, Failure, FfiResult, Out};
use super::slam_scan::{
    altitude_from_c, altitude_to_c, octoslam_altitude, octoslam_motion_prior,
    OCTOSLAM_MOTION_PRIOR_ODOMETRY_INCREMENT,
};
use super::status::octoslam_status;
use super::sync::{octoslam_sensor_sync, sync_ref, sync_update};
use crate::math::{Iso3, UnitQuat};
use crate::scan::{Attitude, MotionPrior};
use crate::sync::{PushResult, StampedPose};

/// One IMU attitude reading, and the attitude the synchroniser gives a scan.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct octoslam_imu_reading {
    /// Measurement time (s).
    pub stamp: f64,
    /// Rotation about the base x axis (rad).
    pub roll: f64,
    /// Rotation about the base y axis (rad).
    pub pitch: f64,
    /// Absolute yaw (rad, e.g. from a magnetometer), NaN when the IMU gives none. Between two
    /// readings with a yaw the whole orientation is slerped.
    pub yaw: f64,
    /// Yaw rate about the map z axis (rad/s), NaN when unknown.
    pub yaw_rate: f64,
}

/// What a push did with a reading.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum octoslam_push_result {
    /// Stored (the oldest reading may have been dropped to stay within the capacity).
    Stored = 0,
    /// Older than the stream's newest reading by at most `jump_back_s`: dropped.
    OutOfOrder = 1,
    /// Older by more than `jump_back_s`: the stream's readings were dropped, this one stored.
    JumpedBack = 2,
    /// The stamp or a value (roll, pitch, altitude, position, quaternion) is NaN or
    /// infinite: dropped.
    NonFinite = 3,
}

/// A pose at a time: here `odom_from_base`, the base in the odometry frame.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct octoslam_stamped_pose {
    /// Time (s).
    pub stamp: f64,
    /// Translation x, y, z (m).
    pub xyz: [f64; 3],
    /// Rotation as a quaternion x, y, z, w (normalised on input; a zero one is refused).
    pub quat_xyzw: [f64; 4],
}

impl From<PushResult> for octoslam_push_result {
    fn from(r: PushResult) -> Self {
        match r {
            PushResult::Stored => Self::Stored,
            PushResult::OutOfOrder => Self::OutOfOrder,
            PushResult::JumpedBack => Self::JumpedBack,
            PushResult::NonFinite => Self::NonFinite,
        }
    }
}

/// NaN (or any non-finite value) = none.
fn optional(v: f64) -> Option<f64> {
    v.is_finite().then_some(v)
}

impl From<&octoslam_imu_reading> for Attitude {
    fn from(r: &octoslam_imu_reading) -> Self {
        Attitude {
            stamp: r.stamp,
            roll: r.roll,
            pitch: r.pitch,
            yaw: optional(r.yaw),
            yaw_rate: optional(r.yaw_rate),
        }
    }
}

impl From<&Attitude> for octoslam_imu_reading {
    fn from(a: &Attitude) -> Self {
        octoslam_imu_reading {
            stamp: a.stamp,
            roll: a.roll,
            pitch: a.pitch,
            yaw: a.yaw.unwrap_or(f64::NAN),
            yaw_rate: a.yaw_rate.unwrap_or(f64::NAN),
        }
    }
}

/// The pose of `p`; a finite quaternion of norm < 1e-9 is `INVALID_ARGUMENT` (non-finite values
/// pass through, so that the push reports them as `NON_FINITE`).
fn stamped_pose(p: &octoslam_stamped_pose) -> FfiResult<StampedPose> {
    let [x, y, z, w] = p.quat_xyzw;
    let q = Quaternion::new(w, x, y, z);
    if q.norm().is_finite() && q.norm() < 1e-9 {
        return Err(Failure::invalid("`reading.quat_xyzw` is (near) zero"));
    }
    let t = Translation3::new(p.xyz[0], p.xyz[1], p.xyz[2]);
    Ok(StampedPose::new(
        p.stamp,
        Iso3::from_parts(t, UnitQuat::new_normalize(q)),
    ))
}

fn stamped_pose_to_c(stamp: f64, pose: &Iso3) -> octoslam_stamped_pose {
    let (t, q) = (pose.translation.vector, pose.rotation.coords); // nalgebra: (i, j, k, w)
    octoslam_stamped_pose {
        stamp,
        xyz: [t.x, t.y, t.z],
        quat_xyzw: [q[0], q[1], q[2], q[3]],
    }
}

/// Writes `result` to `out` unless the caller passed NULL.
///
/// # Safety
/// `out` must be NULL or valid for one write.
unsafe fn report(out: Option<Out<octoslam_push_result>>, result: PushResult) {
    if let Some(out) = out {
        // SAFETY: `Out` checked it non-NULL and aligned; valid for one write per `# Safety`.
        unsafe { out.write(result.into()) };
    }
}

/// Adds an IMU reading. From the first call on the IMU counts as present (scans then need a
/// reading within `nearest_tolerance_s`), even if this reading is dropped.
///
/// Returns `OCTOSLAM_STATUS_OK` with what happened to the reading in `*out` (NULL: not
/// wanted); `OCTOSLAM_STATUS_NULL_ARGUMENT`; `OCTOSLAM_STATUS_POISONED`. On failure nothing
/// changes and `*out` is left unchanged.
///
/// Ownership: the caller keeps ownership of every argument; octoslam keeps no pointer after the call returns.
///
/// Thread safety: needs exclusive access to `sync`: no other call may use it at the same time.
///
/// # Safety
/// `sync` must be NULL or a live synchroniser; `out` NULL or valid for one write.
#[no_mangle]
pub unsafe extern "C" fn octoslam_sensor_sync_push_imu(
    sync: *mut octoslam_sensor_sync,
    reading: octoslam_imu_reading,
    out: *mut octoslam_push_result,
) -> octoslam_status {
    status_boundary(|| {
        let out = Out::optional(out, "out")?;
        // SAFETY: NULL or a live handle no other call uses meanwhile (`# Safety`).
        let result = unsafe { sync_update(sync, |s| Ok(s.push_imu(Attitude::from(&reading)))) }?;
        // SAFETY: the caller's callback is valid for `user_data` (`# Safety`).
        unsafe { report(out, result) };
        Ok(())
    })
}

/// Adds an altitude reading (a downward range or a z). From the first call on the altitude
/// sensor counts as present.
///
/// Returns `OCTOSLAM_STATUS_OK` with what happened to the reading in `*out` (NULL: not
/// wanted); `OCTOSLAM_STATUS_INVALID_ARGUMENT` for an unknown `reading.kind`;
/// `OCTOSLAM_STATUS_NULL_ARGUMENT`; `OCTOSLAM_STATUS_POISONED`. On failure nothing changes
/// and `*out` is left unchanged.
///
/// Ownership: the caller keeps ownership of every argument; octoslam keeps no pointer after the call returns.
///
/// Thread safety: needs exclusive access to `sync`: no other call may use it at the same time.
///
/// # Safety
/// `sync` must be NULL or a live synchroniser; `out` NULL or valid for one write.
#[no_mangle]
pub unsafe extern "C" fn octoslam_sensor_sync_push_altitude(
    sync: *mut octoslam_sensor_sync,
    reading: octoslam_altitude,
    out: *mut octoslam_push_result,
) -> octoslam_status {
    status_boundary(|| {
        let out = Out::optional(out, "out")?;
        let altitude = altitude_from_c(&reading, "reading")?;
        // SAFETY: NULL or a live handle no other call uses meanwhile (`# Safety`).
        let result = unsafe { sync_update(sync, |s| Ok(s.push_altitude(altitude))) }?;
        // SAFETY: the caller's callback is valid for `user_data` (`# Safety`).
        unsafe { report(out, result) };
        Ok(())
    })
}

/// Adds an odometry pose (`odom_from_base` at `reading.stamp`).
///
/// Returns `OCTOSLAM_STATUS_OK` with what happened to the reading in `*out` (NULL: not
/// wanted); `OCTOSLAM_STATUS_INVALID_ARGUMENT` for a zero quaternion;
/// `OCTOSLAM_STATUS_NULL_ARGUMENT`; `OCTOSLAM_STATUS_POISONED`. On failure nothing changes
/// and `*out` is left unchanged.
///
/// Ownership: the caller keeps ownership of every argument; octoslam keeps no pointer after the call returns.
///
/// Thread safety: needs exclusive access to `sync`: no other call may use it at the same time.
///
/// # Safety
/// `sync` must be NULL or a live synchroniser; `out` NULL or valid for one write.
#[no_mangle]
pub unsafe extern "C" fn octoslam_sensor_sync_push_odometry(
    sync: *mut octoslam_sensor_sync,
    reading: octoslam_stamped_pose,
    out: *mut octoslam_push_result,
) -> octoslam_status {
    status_boundary(|| {
        let out = Out::optional(out, "out")?;
        let pose = stamped_pose(&reading)?;
        // SAFETY: NULL or a live handle no other call uses meanwhile (`# Safety`).
        let result = unsafe { sync_update(sync, |s| Ok(s.push_odometry(pose))) }?;
        // SAFETY: the caller's callback is valid for `user_data` (`# Safety`).
        unsafe { report(out, result) };
        Ok(())
    })
}

/// Stores in `*out` whether every expected stream is final for a scan at `t` (s), given the
/// newest scan stamp seen `newest_scan`: the IMU once it has a reading at or after
/// `t + attitude_window_s`, altitude and odometry at or after `t`; a stream is no longer
/// waited for once `newest_scan` is `wait_s` past that stamp.
///
/// Returns `OCTOSLAM_STATUS_OK`, or `OCTOSLAM_STATUS_NULL_ARGUMENT` / `OCTOSLAM_STATUS_POISONED`
/// (`*out` unchanged).
///
/// Ownership: the caller keeps ownership of every argument; octoslam keeps no pointer after the call returns.
///
/// Thread safety: calls taking `const octoslam_sensor_sync *` may run concurrently on the same synchroniser; none may overlap a call taking `octoslam_sensor_sync *` on it.
///
/// # Safety
/// `sync` must be NULL or a live synchroniser; `out` NULL or valid for one write.
#[no_mangle]
pub unsafe extern "C" fn octoslam_sensor_sync_settled(
    sync: *const octoslam_sensor_sync,
    t: f64,
    newest_scan: f64,
    out: *mut bool,
) -> octoslam_status {
    status_boundary(|| {
        let out = Out::new(out, "out")?;
        // SAFETY: NULL or a live handle no other call uses meanwhile (`# Safety`).
        let settled = unsafe { sync_ref(sync) }?.settled(t, newest_scan);
        // SAFETY: `Out` checked it non-NULL and aligned; valid for one write per `# Safety`.
        unsafe { out.write(settled) };
        Ok(())
    })
}

/// Stores the attitude of a scan at `t` (s) in `*out`: roll and pitch from the least-squares
/// line through the IMU readings within ±`attitude_window_s` when there are at least three with
/// some on each side of `t`, else interpolated between the two readings around `t`, else the
/// nearest reading within `nearest_tolerance_s` as it was measured (its own stamp). Without an
/// IMU (`use_imu` false or no reading pushed yet): level, yaw and yaw rate NaN.
///
/// Returns `OCTOSLAM_STATUS_OK`; `OCTOSLAM_STATUS_REJECTED` when no reading is close enough
/// (the scan cannot be used; the last-error message says so); `OCTOSLAM_STATUS_NULL_ARGUMENT`;
/// `OCTOSLAM_STATUS_POISONED`. On failure `*out` is left unchanged.
///
/// Ownership: the caller keeps ownership of every argument; octoslam keeps no pointer after the call returns.
///
/// Thread safety: calls taking `const octoslam_sensor_sync *` may run concurrently on the same synchroniser; none may overlap a call taking `octoslam_sensor_sync *` on it.
///
/// # Safety
/// `sync` must be NULL or a live synchroniser; `out` NULL or valid for one write.
#[no_mangle]
pub unsafe extern "C" fn octoslam_sensor_sync_attitude(
    sync: *const octoslam_sensor_sync,
    t: f64,
    out: *mut octoslam_imu_reading,
) -> octoslam_status {
    status_boundary(|| {
        let out = Out::new(out, "out")?;
        // SAFETY: NULL or a live handle no other call uses meanwhile (`# Safety`).
        let attitude = unsafe { sync_ref(sync) }?.attitude_at(t)?;
        // SAFETY: `Out` checked it non-NULL and aligned; valid for one write per `# Safety`.
        unsafe { out.write(octoslam_imu_reading::from(&attitude)) };
        Ok(())
    })
}

/// Stores the altitude of a scan at `t` (s) in `*out`: interpolated linearly, else the nearest
/// reading within `nearest_tolerance_s`. Without an altitude sensor (`use_altitude` false or no
/// reading pushed yet): value 0 of kind `OCTOSLAM_ALTITUDE_Z`.
///
/// Returns `OCTOSLAM_STATUS_OK`; `OCTOSLAM_STATUS_REJECTED` when no reading is close enough;
/// `OCTOSLAM_STATUS_NULL_ARGUMENT`; `OCTOSLAM_STATUS_POISONED`. On failure `*out` is left
/// unchanged.
///
/// Ownership: the caller keeps ownership of every argument; octoslam keeps no pointer after the call returns.
///
/// Thread safety: calls taking `const octoslam_sensor_sync *` may run concurrently on the same synchroniser; none may overlap a call taking `octoslam_sensor_sync *` on it.
///
/// # Safety
/// `sync` must be NULL or a live synchroniser; `out` NULL or valid for one write.
#[no_mangle]
pub unsafe extern "C" fn octoslam_sensor_sync_altitude(
    sync: *const octoslam_sensor_sync,
    t: f64,
    out: *mut octoslam_altitude,
) -> octoslam_status {
    status_boundary(|| {
        let out = Out::new(out, "out")?;
        // SAFETY: NULL or a live handle no other call uses meanwhile (`# Safety`).
        let altitude = unsafe { sync_ref(sync) }?.altitude_at(t)?;
        // SAFETY: `Out` checked it non-NULL and aligned; valid for one write per `# Safety`.
        unsafe { out.write(altitude_to_c(&altitude)) };
        Ok(())
    })
}

/// `REJECTED`: no odometry covers `what`.
fn no_odometry(what: String) -> Failure {
    Failure::new(
        octoslam_status::Rejected,
        format!("no odometry around {what} (never extrapolated)"),
    )
}

/// Stores `odom_from_base` at `t` (s) in `*out`: translation linear, rotation slerped between
/// the two poses around `t`.
///
/// Returns `OCTOSLAM_STATUS_OK`; `OCTOSLAM_STATUS_REJECTED` when `t` is outside the buffered
/// poses' span (never extrapolated); `OCTOSLAM_STATUS_NULL_ARGUMENT`; `OCTOSLAM_STATUS_POISONED`.
/// On failure `*out` is left unchanged.
///
/// Ownership: the caller keeps ownership of every argument; octoslam keeps no pointer after the call returns.
///
/// Thread safety: calls taking `const octoslam_sensor_sync *` may run concurrently on the same synchroniser; none may overlap a call taking `octoslam_sensor_sync *` on it.
///
/// # Safety
/// `sync` must be NULL or a live synchroniser; `out` NULL or valid for one write.
#[no_mangle]
pub unsafe extern "C" fn octoslam_sensor_sync_odometry(
    sync: *const octoslam_sensor_sync,
    t: f64,
    out: *mut octoslam_stamped_pose,
) -> octoslam_status {
    status_boundary(|| {
        let out = Out::new(out, "out")?;
        // SAFETY: NULL or a live handle no other call uses meanwhile (`# Safety`).
        let pose = unsafe { sync_ref(sync) }?.odometry_at(t);
        let pose = pose.ok_or_else(|| no_odometry(format!("{t} s")))?;
        // SAFETY: `Out` checked it non-NULL and aligned; valid for one write per `# Safety`.
        unsafe { out.write(stamped_pose_to_c(t, &pose)) };
        Ok(())
    })
}

/// Stores in `*out` the odometry motion from `t_prev` to `t` (s) in the base frame at `t_prev`,
/// as an `OCTOSLAM_MOTION_PRIOR_ODOMETRY_INCREMENT` (x, y and the yaw of
/// `odom_from_base(t_prev)⁻¹ · odom_from_base(t)`), ready for `octoslam_slam_input.prior`.
///
/// Returns `OCTOSLAM_STATUS_OK`; `OCTOSLAM_STATUS_REJECTED` when either stamp is outside the
/// buffered poses' span; `OCTOSLAM_STATUS_NULL_ARGUMENT`; `OCTOSLAM_STATUS_POISONED`. On
/// failure `*out` is left unchanged.
///
/// Ownership: the caller keeps ownership of every argument; octoslam keeps no pointer after the call returns.
///
/// Thread safety: calls taking `const octoslam_sensor_sync *` may run concurrently on the same synchroniser; none may overlap a call taking `octoslam_sensor_sync *` on it.
///
/// # Safety
/// `sync` must be NULL or a live synchroniser; `out` NULL or valid for one write.
#[no_mangle]
pub unsafe extern "C" fn octoslam_sensor_sync_odometry_increment(
    sync: *const octoslam_sensor_sync,
    t_prev: f64,
    t: f64,
    out: *mut octoslam_motion_prior,
) -> octoslam_status {
    status_boundary(|| {
        let out = Out::new(out, "out")?;
        // SAFETY: NULL or a live handle no other call uses meanwhile (`# Safety`).
        let prior = unsafe { sync_ref(sync) }?.odometry_increment(t_prev, t);
        let Some(MotionPrior::OdometryIncrement { dx, dy, dyaw }) = prior else {
            return Err(no_odometry(format!("both {t_prev} s and {t} s")));
        };
        // SAFETY: `Out` checked it non-NULL and aligned; valid for one write per `# Safety`.
        unsafe {
            out.write(octoslam_motion_prior {
                kind: OCTOSLAM_MOTION_PRIOR_ODOMETRY_INCREMENT,
                dx,
                dy,
                dyaw,
                yaw_rate: 0.0,
            })
        };
        Ok(())
    })
}

#[cfg(test)]
#[path = "sync_io_tests.rs"]
mod tests;
