//! Conversions between the ROS message structs of `ros_msg` and octoslam's sensor types
//! ([`LaserScan`], [`Attitude`], [`Altitude`], [`StampedPose`]).
//!
//! Conventions: quaternions are normalized on reading (a zero or non-finite one is an error);
//! an Imu's orientation gives roll, pitch and yaw (REP 103, `Rz(yaw)·Ry(pitch)·Rx(roll)`); its
//! body angular velocity gives the yaw rate about the map z axis (the Euler rate
//! `ψ̇ = (ωy·sin φ + ωz·cos φ) / cos θ`, which is `ωz` when level). A covariance whose element 0
//! is −1 marks a missing field (sensor_msgs/Imu convention); octoslam also writes −1 in the yaw
//! variance (element 8) when it has no yaw, and reads a negative yaw variance as "no yaw".
//!
//! Entry points: [`pose_to_iso3`], [`iso3_to_pose`] and the `to_*` / `from_*` methods.

use super::ros_msg::{
    Header, ImuMsg, LaserScanMsg, OdometryMsg, Pose, PoseStampedMsg, RangeMsg, TransformStampedMsg,
};
use super::StampedPose;
use nalgebra::{Quaternion, Translation3};
use octoslam::math::{Iso3, UnitQuat};
use octoslam::scan::{Altitude, AltitudeKind, Attitude, LaserScan};
use octoslam::{Error, Result};

/// The rigid transform a ROS pose (or transform) describes.
///
/// # Errors
/// [`Error::Format`] when a value is not finite or the quaternion is (near) zero.
pub fn pose_to_iso3(p: &Pose) -> Result<Iso3> {
    let [x, y, z, w] = p.orientation;
    let q = Quaternion::new(w, x, y, z);
    let norm = q.norm();
    if !norm.is_finite() || norm < 1e-9 || p.position.iter().any(|v| !v.is_finite()) {
        return Err(Error::format(format!("invalid pose {p:?}")));
    }
    let t = Translation3::new(p.position[0], p.position[1], p.position[2]);
    Ok(Iso3::from_parts(t, UnitQuat::new_normalize(q)))
}

/// The ROS pose of a rigid transform.
pub fn iso3_to_pose(t: &Iso3) -> Pose {
    let q = t.rotation.quaternion();
    Pose {
        position: [t.translation.x, t.translation.y, t.translation.z],
        orientation: [q.i, q.j, q.k, q.w],
    }
}

impl LaserScanMsg {
    /// The scan as octoslam's [`LaserScan`], stamped with the header stamp. Intensities are kept
    /// only when there is one per beam.
    ///
    /// # Errors
    /// [`Error::Format`] when the angles or range limits are not finite.
    pub fn to_scan(&self) -> Result<LaserScan> {
        let limits = [
            self.angle_min,
            self.angle_increment,
            self.range_min,
            self.range_max,
        ];
        if limits.iter().any(|v| !v.is_finite()) {
            return Err(Error::format(
                "LaserScan with non-finite angle or range limits",
            ));
        }
        let keep_intensities = self.intensities.len() == self.ranges.len();
        Ok(LaserScan {
            stamp: self.header.stamp.to_secs(),
            angle_min: self.angle_min as f64,
            angle_increment: self.angle_increment as f64,
            range_min: self.range_min as f64,
            range_max: self.range_max as f64,
            ranges: self.ranges.clone(),
            intensities: if keep_intensities {
                self.intensities.clone()
            } else {
                Vec::new()
            },
        })
    }

    /// The message for `scan` with the given header (its stamp is not taken from `scan`).
    pub fn from_scan(scan: &LaserScan, header: Header) -> Self {
        let last = scan.ranges.len().saturating_sub(1);
        LaserScanMsg {
            header,
            angle_min: scan.angle_min as f32,
            angle_max: scan.beam_angle(last) as f32,
            angle_increment: scan.angle_increment as f32,
            time_increment: 0.0,
            scan_time: 0.0,
            range_min: scan.range_min as f32,
            range_max: scan.range_max as f32,
            ranges: scan.ranges.clone(),
            intensities: scan.intensities.clone(),
        }
    }
}

impl ImuMsg {
    /// Roll, pitch, yaw and yaw rate, or `None` when the message has no usable orientation.
    pub fn to_attitude(&self) -> Option<Attitude> {
        if self.orientation_covariance[0] == -1.0 {
            return None;
        }
        let pose = Pose {
            position: [0.0; 3],
            orientation: self.orientation,
        };
        let (roll, pitch, yaw) = pose_to_iso3(&pose).ok()?.rotation.euler_angles();
        let [_, wy, wz] = self.angular_velocity;
        let rates_known = self.angular_velocity_covariance[0] != -1.0;
        let yaw_rate =
            (rates_known && pitch.cos().abs() > 1e-6 && wy.is_finite() && wz.is_finite())
                .then(|| (wy * roll.sin() + wz * roll.cos()) / pitch.cos());
        Some(Attitude {
            stamp: self.header.stamp.to_secs(),
            roll,
            pitch,
            yaw: (self.orientation_covariance[8] >= 0.0).then_some(yaw),
            yaw_rate,
        })
    }

    /// The message for `a` (body rates from the yaw rate alone, no acceleration).
    pub fn from_attitude(a: &Attitude, header: Header) -> Self {
        let q = UnitQuat::from_euler_angles(a.roll, a.pitch, a.yaw.unwrap_or(0.0));
        let mut orientation_covariance = [0.0; 9];
        if a.yaw.is_none() {
            orientation_covariance[8] = -1.0;
        }
        let mut angular_velocity_covariance = [0.0; 9];
        let rate = a.yaw_rate.unwrap_or_else(|| {
            angular_velocity_covariance[0] = -1.0;
            0.0
        });
        let (sr, cr, sp, cp) = (a.roll.sin(), a.roll.cos(), a.pitch.sin(), a.pitch.cos());
        let mut linear_acceleration_covariance = [0.0; 9];
        linear_acceleration_covariance[0] = -1.0;
        ImuMsg {
            header,
            orientation: iso3_to_pose(&Iso3::from_parts(Translation3::identity(), q)).orientation,
            orientation_covariance,
            angular_velocity: [-sp * rate, sr * cp * rate, cr * cp * rate],
            angular_velocity_covariance,
            linear_acceleration: [0.0; 3],
            linear_acceleration_covariance,
        }
    }
}

impl RangeMsg {
    /// The reading as a downward-range altitude, or `None` when it is not a valid distance
    /// (±Inf, NaN, or outside `[min_range, max_range]`, REP 117).
    pub fn to_altitude(&self) -> Option<Altitude> {
        let r = self.range;
        (r.is_finite() && r >= self.min_range && r <= self.max_range).then(|| Altitude {
            stamp: self.header.stamp.to_secs(),
            value: r as f64,
            kind: AltitudeKind::DownwardRange,
        })
    }

    /// An ultrasound `Range` message carrying `a.value` with the given limits (m).
    pub fn from_altitude(a: &Altitude, header: Header, min_range: f32, max_range: f32) -> Self {
        RangeMsg {
            header,
            radiation_type: 0,
            field_of_view: 0.5,
            min_range,
            max_range,
            range: a.value as f32,
        }
    }
}

impl OdometryMsg {
    /// `odom_from_child` at the header stamp.
    ///
    /// # Errors
    /// As [`pose_to_iso3`].
    pub fn to_stamped_pose(&self) -> Result<StampedPose> {
        Ok(StampedPose::new(
            self.header.stamp.to_secs(),
            pose_to_iso3(&self.pose)?,
        ))
    }

    /// The message for `p` (zero twist and covariances).
    pub fn from_stamped_pose(p: &StampedPose, header: Header, child_frame_id: &str) -> Self {
        OdometryMsg {
            header,
            child_frame_id: child_frame_id.to_owned(),
            pose: iso3_to_pose(&p.pose),
            ..Default::default()
        }
    }
}

impl PoseStampedMsg {
    /// The pose at the header stamp.
    ///
    /// # Errors
    /// As [`pose_to_iso3`].
    pub fn to_stamped_pose(&self) -> Result<StampedPose> {
        Ok(StampedPose::new(
            self.header.stamp.to_secs(),
            pose_to_iso3(&self.pose)?,
        ))
    }
}

impl TransformStampedMsg {
    /// parent_from_child.
    ///
    /// # Errors
    /// As [`pose_to_iso3`].
    pub fn parent_from_child(&self) -> Result<Iso3> {
        pose_to_iso3(&self.transform)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use octoslam::math::iso3_from_xyz_rpy;

    #[test]
    fn attitude_round_trip_including_tilted_yaw_rate() {
        for yaw in [Some(0.4), None] {
            let a = Attitude {
                stamp: 2.5,
                roll: 0.2,
                pitch: -0.25,
                yaw,
                yaw_rate: Some(0.3),
            };
            let h = Header {
                stamp: super::super::RosTime {
                    sec: 2,
                    nsec: 500_000_000,
                },
                ..Default::default()
            };
            let b = ImuMsg::from_attitude(&a, h).to_attitude().unwrap();
            assert!((a.roll - b.roll).abs() < 1e-12 && (a.pitch - b.pitch).abs() < 1e-12);
            assert!((a.yaw_rate.unwrap() - b.yaw_rate.unwrap()).abs() < 1e-12);
            assert_eq!(a.yaw.is_some(), b.yaw.is_some());
            assert_eq!(b.stamp, 2.5);
        }
    }

    #[test]
    fn imu_without_orientation_or_rates() {
        let mut m = ImuMsg {
            orientation: [0.0, 0.0, 0.0, 1.0],
            ..Default::default()
        };
        m.angular_velocity_covariance[0] = -1.0;
        assert_eq!(m.to_attitude().unwrap().yaw_rate, None);
        m.orientation_covariance[0] = -1.0;
        assert!(m.to_attitude().is_none());
        let zero = ImuMsg::default();
        assert!(zero.to_attitude().is_none(), "zero quaternion");
    }

    #[test]
    fn range_validity_follows_rep117() {
        let m = |r: f32| RangeMsg {
            min_range: 0.02,
            max_range: 3.0,
            range: r,
            ..Default::default()
        };
        assert_eq!(m(1.0).to_altitude().unwrap().value, 1.0);
        for bad in [f32::INFINITY, f32::NEG_INFINITY, f32::NAN, 0.01, 3.5] {
            assert!(m(bad).to_altitude().is_none(), "{bad}");
        }
    }

    #[test]
    fn pose_conversion() {
        let t = iso3_from_xyz_rpy(1.0, -2.0, 0.5, 0.1, 0.2, 2.9);
        let back = pose_to_iso3(&iso3_to_pose(&t)).unwrap();
        assert!((back.to_homogeneous() - t.to_homogeneous()).abs().max() < 1e-12);
        let unnormalized = Pose {
            position: [0.0; 3],
            orientation: [0.0, 0.0, 0.0, 2.0],
        };
        assert_eq!(pose_to_iso3(&unnormalized).unwrap(), Iso3::identity());
        let nan = Pose {
            position: [f64::NAN, 0.0, 0.0],
            orientation: [0.0, 0.0, 0.0, 1.0],
        };
        assert!(pose_to_iso3(&nan).is_err());
    }

    #[test]
    fn scan_conversion() {
        let s = LaserScan {
            stamp: 7.0,
            angle_min: -1.0,
            angle_increment: 0.5,
            range_min: 0.1,
            range_max: 30.0,
            ranges: vec![1.0, f32::INFINITY, 2.0, f32::NAN, 0.0],
            intensities: vec![],
        };
        let h = Header {
            stamp: super::super::RosTime { sec: 7, nsec: 0 },
            ..Default::default()
        };
        let m = LaserScanMsg::from_scan(&s, h);
        assert_eq!(m.angle_max, 1.0);
        let back = m.to_scan().unwrap();
        assert_eq!(back.ranges.len(), 5);
        assert!(back.ranges[3].is_nan() && back.ranges[1] == f32::INFINITY);
        assert_eq!(
            (back.stamp, back.angle_min, back.range_max),
            (7.0, -1.0, 30.0)
        );
    }
}
