//! `octoslam::SensorSync` over [`SensorSync`]: [`RsSensorSync`] and [`sensor_sync_new`]. The
//! facade's `Attitude` (NaN yaw / yaw rate = none) and `Altitude` become [`Attitude`] and
//! [`Altitude`] here; a scan without a close enough reading comes back as `found = false` with
//! the reason, not as an error (it is an ordinary outcome online).

use nalgebra::{Matrix3, Matrix4, Rotation3, Translation3, Vector3};

use super::config::iso3_to_array;
use super::ffi::{
    AltitudeAt, AltitudeIn, AttitudeAt, AttitudeSample, IncrementAt, OdometryIn, PoseAt,
    SyncConfigFields,
};
use super::status::{guard, guard_change, guard_read, BridgeResult};
use crate::ffi::failure::Guarded;
use crate::math::{Iso3, UnitQuat};
use crate::scan::{Altitude, AltitudeKind, Attitude, MotionPrior};
use crate::sync::{PushResult, SensorSync, StampedPose, SyncConfig};
use crate::{Error, Result};

/// A synchroniser owned by a C++ `octoslam::SensorSync`.
#[derive(Debug)]
pub struct RsSensorSync {
    sync: Guarded<SensorSync>,
}

/// `SensorSync(config)`.
pub fn sensor_sync_new(c: &SyncConfigFields) -> BridgeResult<Box<RsSensorSync>> {
    guard(|| {
        let sync = SensorSync::new(SyncConfig {
            nearest_tolerance_s: c.nearest_tolerance_s,
            attitude_window_s: c.attitude_window_s,
            wait_s: c.wait_s,
            jump_back_s: c.jump_back_s,
            capacity: c.capacity,
            use_imu: c.use_imu,
            use_altitude: c.use_altitude,
            use_odometry: c.use_odometry,
        })?;
        Ok(Box::new(RsSensorSync {
            sync: Guarded::new(sync),
        }))
    })
}

/// The facade's code of a push result (`octoslam::PushResult` in declaration order).
fn push_code(r: PushResult) -> u8 {
    match r {
        PushResult::Stored => 0,
        PushResult::OutOfOrder => 1,
        PushResult::JumpedBack => 2,
        PushResult::NonFinite => 3,
    }
}

fn attitude_of(a: &AttitudeSample) -> Attitude {
    let optional = |v: f64| v.is_finite().then_some(v);
    Attitude {
        stamp: a.stamp,
        roll: a.roll,
        pitch: a.pitch,
        yaw: optional(a.yaw),
        yaw_rate: optional(a.yaw_rate),
    }
}

fn sample_of(a: &Attitude) -> AttitudeSample {
    AttitudeSample {
        stamp: a.stamp,
        roll: a.roll,
        pitch: a.pitch,
        yaw: a.yaw.unwrap_or(f64::NAN),
        yaw_rate: a.yaw_rate.unwrap_or(f64::NAN),
    }
}

/// `odom_from_base` from a column-major 4×4; `None` when a value is not finite.
///
/// # Errors
/// [`Error::InvalidArgument`] when the upper-left 3×3 is not a rotation (tolerance 1e-6).
fn pose_from_array(m: &[f64; 16]) -> Result<Option<Iso3>> {
    if !m.iter().all(|v| v.is_finite()) {
        return Ok(None);
    }
    let m = Matrix4::from_column_slice(m);
    let r: Matrix3<f64> = m.fixed_view::<3, 3>(0, 0).into_owned();
    let orthonormal = (r.transpose() * r - Matrix3::identity()).amax() < 1e-6;
    if !orthonormal || (r.determinant() - 1.0).abs() > 1e-6 {
        return Err(Error::invalid(format!(
            "odom_from_base is not a rigid transform: {m}"
        )));
    }
    let t: Vector3<f64> = m.fixed_view::<3, 1>(0, 3).into_owned();
    let q = UnitQuat::from_rotation_matrix(&Rotation3::from_matrix_unchecked(r));
    Ok(Some(Iso3::from_parts(Translation3::from(t), q)))
}

/// `found = false` with the reason for [`Error::Rejected`]; other errors stay errors.
fn found_or_why<T>(r: Result<T>) -> Result<(Option<T>, String)> {
    match r {
        Ok(v) => Ok((Some(v), String::new())),
        Err(Error::Rejected(why)) => Ok((None, why)),
        Err(e) => Err(e),
    }
}

impl RsSensorSync {
    fn read<T>(&self, body: impl FnOnce(&SensorSync) -> Result<T>) -> BridgeResult<T> {
        guard_read(&self.sync, body)
    }

    fn change<T>(&mut self, body: impl FnOnce(&mut SensorSync) -> Result<T>) -> BridgeResult<T> {
        guard_change(&mut self.sync, body)
    }

    /// `SensorSync::push_imu`.
    pub fn push_imu(&mut self, reading: &AttitudeSample) -> BridgeResult<u8> {
        self.change(|s| Ok(push_code(s.push_imu(attitude_of(reading)))))
    }

    /// `SensorSync::push_altitude`.
    pub fn push_altitude(&mut self, reading: &AltitudeIn) -> BridgeResult<u8> {
        let kind = if reading.downward_range {
            AltitudeKind::DownwardRange
        } else {
            AltitudeKind::Z
        };
        let altitude = Altitude {
            stamp: reading.stamp,
            value: reading.value,
            kind,
        };
        self.change(|s| Ok(push_code(s.push_altitude(altitude))))
    }

    /// `SensorSync::push_odometry`; a non-finite pose is dropped as `NonFinite`.
    pub fn push_odometry(&mut self, reading: &OdometryIn) -> BridgeResult<u8> {
        self.change(|s| {
            let Some(pose) = pose_from_array(&reading.odom_from_base)? else {
                return Ok(push_code(PushResult::NonFinite));
            };
            Ok(push_code(
                s.push_odometry(StampedPose::new(reading.stamp, pose)),
            ))
        })
    }

    /// `SensorSync::settled`.
    pub fn settled(&self, t: f64, newest_scan: f64) -> BridgeResult<bool> {
        self.read(|s| Ok(s.settled(t, newest_scan)))
    }

    /// `SensorSync::attitude_at`.
    pub fn attitude_at(&self, t: f64) -> BridgeResult<AttitudeAt> {
        self.read(|s| {
            let (found, why) = found_or_why(s.attitude_at(t))?;
            Ok(AttitudeAt {
                found: found.is_some(),
                why,
                attitude: sample_of(&found.unwrap_or_default()),
            })
        })
    }

    /// `SensorSync::altitude_at`.
    pub fn altitude_at(&self, t: f64) -> BridgeResult<AltitudeAt> {
        self.read(|s| {
            let (found, why) = found_or_why(s.altitude_at(t))?;
            let altitude = AltitudeIn {
                stamp: found.map_or(0.0, |a| a.stamp),
                value: found.map_or(0.0, |a| a.value),
                downward_range: found.is_some_and(|a| a.kind == AltitudeKind::DownwardRange),
            };
            Ok(AltitudeAt {
                found: found.is_some(),
                why,
                altitude,
            })
        })
    }

    /// `SensorSync::odometry_at` (column-major 4×4).
    pub fn odometry_at(&self, t: f64) -> BridgeResult<PoseAt> {
        self.read(|s| {
            let pose = s.odometry_at(t);
            Ok(PoseAt {
                found: pose.is_some(),
                odom_from_base: iso3_to_array(&pose.unwrap_or_else(Iso3::identity)),
            })
        })
    }

    /// `SensorSync::odometry_increment`.
    pub fn odometry_increment(&self, t_prev: f64, t: f64) -> BridgeResult<IncrementAt> {
        self.read(|s| {
            let found = s.odometry_increment(t_prev, t);
            let (dx, dy, dyaw) = match found {
                Some(MotionPrior::OdometryIncrement { dx, dy, dyaw }) => (dx, dy, dyaw),
                _ => (0.0, 0.0, 0.0),
            };
            Ok(IncrementAt {
                found: found.is_some(),
                dx,
                dy,
                dyaw,
            })
        })
    }

    /// `SensorSync::clear`.
    pub fn clear(&mut self) -> BridgeResult<()> {
        self.change(|s| {
            s.clear();
            Ok(())
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn config() -> SyncConfigFields {
        SyncConfigFields {
            nearest_tolerance_s: 0.1,
            attitude_window_s: 0.1,
            wait_s: 0.1,
            jump_back_s: 1.0,
            capacity: 100,
            use_imu: true,
            use_altitude: false,
            use_odometry: true,
        }
    }

    #[test]
    fn readings_in_values_out_and_missing_readings_are_not_errors() {
        let mut s = sensor_sync_new(&config()).unwrap();
        let sample = |stamp, roll| AttitudeSample {
            stamp,
            roll,
            pitch: 0.0,
            yaw: f64::NAN,
            yaw_rate: 0.25,
        };
        assert_eq!(s.push_imu(&sample(1.0, 0.1)).unwrap(), 0);
        assert_eq!(s.push_imu(&sample(2.0, 0.3)).unwrap(), 0);
        assert_eq!(s.push_imu(&sample(1.5, 0.0)).unwrap(), 1);
        let a = s.attitude_at(1.5).unwrap();
        assert!(a.found && (a.attitude.roll - 0.2).abs() < 1e-12 && a.attitude.yaw.is_nan());
        assert_eq!(a.attitude.yaw_rate, 0.25);
        let missing = s.attitude_at(3.0).unwrap();
        assert!(
            !missing.found && missing.why.contains("no IMU reading"),
            "{}",
            missing.why
        );
        let h = s.altitude_at(1.0).unwrap();
        assert!(h.found && h.altitude.value == 0.0 && !h.altitude.downward_range);
        let odo = |stamp, x| {
            let mut m = iso3_to_array(&Iso3::identity());
            m[12] = x;
            OdometryIn {
                stamp,
                odom_from_base: m,
            }
        };
        assert_eq!(s.push_odometry(&odo(1.0, 0.0)).unwrap(), 0);
        assert_eq!(s.push_odometry(&odo(2.0, f64::NAN)).unwrap(), 3);
        assert_eq!(s.push_odometry(&odo(2.0, 1.0)).unwrap(), 0);
        let p = s.odometry_at(1.5).unwrap();
        assert!(p.found && (p.odom_from_base[12] - 0.5).abs() < 1e-12);
        let inc = s.odometry_increment(1.0, 2.0).unwrap();
        assert!(inc.found && (inc.dx - 1.0).abs() < 1e-12);
        assert!(!s.odometry_increment(0.0, 2.0).unwrap().found);
        let mut sheared = odo(3.0, 0.0);
        sheared.odom_from_base[4] = 0.5;
        let e = s.push_odometry(&sheared).unwrap_err();
        assert_eq!(
            e.status,
            crate::ffi::octoslam_status::InvalidArgument as i32
        );
        s.clear().unwrap();
        assert!(!s.attitude_at(1.5).unwrap().found);
        let bad = SyncConfigFields {
            wait_s: -1.0,
            ..config()
        };
        assert_eq!(
            sensor_sync_new(&bad).unwrap_err().status,
            crate::ffi::octoslam_status::Config as i32
        );
    }
}
