//! Sensor values interpolated to a stamp (docs/design.md §17.2: readings matched by stamp).
//!
//! Every function takes samples sorted by stamp (as a [`super::StampBuffer`] holds them) and
//! returns `None` when `t` lies outside the covered span `[first.stamp, last.stamp]`, is not
//! finite, or there are no samples: it never extrapolates. Unsorted input gives unspecified values
//! but never panics.
//!
//! Entry points: [`attitude_at`] (slerp when both samples carry a yaw, angle-wrapped linear
//! interpolation of roll and pitch otherwise), [`altitude_at`] (linear), [`pose_at`] (linear
//! translation, slerp rotation), [`odometry_increment`] (the motion prior between two stamps),
//! [`nearest`] (the sample closest to a stamp within a tolerance, for stamps just outside the
//! span).

use super::{Stamped, StampedPose};
use crate::math::{wrap_angle, Iso3, UnitQuat};
use crate::scan::{Altitude, Attitude, MotionPrior};
use nalgebra::Translation3;

/// The two samples around `t` and the fraction `f ∈ [0, 1]` of the way from the first to the
/// second; both indices are equal when `t` hits a sample stamp exactly.
fn bracket<T: Stamped>(samples: &[T], t: f64) -> Option<(usize, usize, f64)> {
    let (first, last) = (samples.first()?, samples.last()?);
    if !t.is_finite() || t < first.stamp() || t > last.stamp() {
        return None;
    }
    // First index with stamp > t; t ≥ first stamp, so it is ≥ 1 for sorted input.
    let hi = samples.partition_point(|s| s.stamp() <= t);
    if hi == 0 {
        return None;
    }
    let lo = hi - 1;
    let t_lo = samples[lo].stamp();
    if hi == samples.len() || t == t_lo {
        return Some((lo, lo, 0.0));
    }
    let dt = samples[hi].stamp() - t_lo;
    let f = if dt > 0.0 {
        ((t - t_lo) / dt).clamp(0.0, 1.0)
    } else {
        0.0
    };
    Some((lo, hi, f))
}

fn lerp(a: f64, b: f64, f: f64) -> f64 {
    a + (b - a) * f
}

fn lerp_angle(a: f64, b: f64, f: f64) -> f64 {
    wrap_angle(a + wrap_angle(b - a) * f)
}

fn lerp_opt(a: Option<f64>, b: Option<f64>, f: f64, angle: bool) -> Option<f64> {
    let (a, b) = (a?, b?);
    Some(if angle {
        lerp_angle(a, b, f)
    } else {
        lerp(a, b, f)
    })
}

/// Spherical interpolation along the shorter arc; never panics on opposite rotations.
fn slerp(a: &UnitQuat, b: &UnitQuat, f: f64) -> UnitQuat {
    let b = if a.coords.dot(&b.coords) < 0.0 {
        UnitQuat::new_unchecked(-b.into_inner())
    } else {
        *b
    };
    a.try_slerp(&b, f, 1e-12).unwrap_or(*a)
}

/// Attitude at `t`. With a yaw in both neighbours the full orientation is slerped (so roll and
/// pitch stay consistent through a turn); otherwise roll and pitch are interpolated linearly along
/// the shorter arc and the yaw is `None`. The yaw rate is linear when both neighbours have one.
pub fn attitude_at(samples: &[Attitude], t: f64) -> Option<Attitude> {
    let (i, j, f) = bracket(samples, t)?;
    let (a, b) = (&samples[i], &samples[j]);
    let yaw_rate = lerp_opt(a.yaw_rate, b.yaw_rate, f, false);
    if let (Some(ya), Some(yb)) = (a.yaw, b.yaw) {
        let qa = UnitQuat::from_euler_angles(a.roll, a.pitch, ya);
        let qb = UnitQuat::from_euler_angles(b.roll, b.pitch, yb);
        let (roll, pitch, yaw) = slerp(&qa, &qb, f).euler_angles();
        return Some(Attitude {
            stamp: t,
            roll,
            pitch,
            yaw: Some(yaw),
            yaw_rate,
        });
    }
    Some(Attitude {
        stamp: t,
        roll: lerp_angle(a.roll, b.roll, f),
        pitch: lerp_angle(a.pitch, b.pitch, f),
        yaw: None,
        yaw_rate,
    })
}

/// Altitude at `t`, linear in value; `None` also when the two neighbours measure different
/// kinds of altitude.
pub fn altitude_at(samples: &[Altitude], t: f64) -> Option<Altitude> {
    let (i, j, f) = bracket(samples, t)?;
    let (a, b) = (&samples[i], &samples[j]);
    (a.kind == b.kind).then(|| Altitude {
        stamp: t,
        value: lerp(a.value, b.value, f),
        kind: a.kind,
    })
}

/// Pose at `t`: translation linear, rotation slerped.
pub fn pose_at(samples: &[StampedPose], t: f64) -> Option<Iso3> {
    let (i, j, f) = bracket(samples, t)?;
    let (a, b) = (&samples[i].pose, &samples[j].pose);
    let trans = a.translation.vector.lerp(&b.translation.vector, f);
    Some(Iso3::from_parts(
        Translation3::from(trans),
        slerp(&a.rotation, &b.rotation, f),
    ))
}

/// The odometry motion from `t_prev` to `t` expressed in the base frame at `t_prev`, as a
/// [`MotionPrior::OdometryIncrement`] (x, y and the yaw of `odom_from_base(t_prev)⁻¹ ·
/// odom_from_base(t)`); `None` when either stamp is outside the odometry's span.
pub fn odometry_increment(odometry: &[StampedPose], t_prev: f64, t: f64) -> Option<MotionPrior> {
    let (a, b) = (pose_at(odometry, t_prev)?, pose_at(odometry, t)?);
    let d = a.inverse() * b;
    let (dx, dy) = (d.translation.x, d.translation.y);
    Some(MotionPrior::OdometryIncrement {
        dx,
        dy,
        dyaw: d.rotation.euler_angles().2,
    })
}

/// The sample nearest to `t` if it is at most `tolerance_s` away (the earlier one of two at the
/// same distance); `None` for no samples or a non-finite `t`. Used where [`attitude_at`] or
/// [`altitude_at`] find nothing because `t` lies just before the first or after the last sample.
pub fn nearest<T: Stamped>(samples: &[T], t: f64, tolerance_s: f64) -> Option<&T> {
    // For sorted samples the nearest is one of the two around the first stamp > t.
    let hi = samples.partition_point(|s| s.stamp() <= t);
    let candidates = samples.iter().skip(hi.saturating_sub(1)).take(2);
    candidates
        .min_by(|a, b| (a.stamp() - t).abs().total_cmp(&(b.stamp() - t).abs()))
        .filter(|s| (s.stamp() - t).abs() <= tolerance_s)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::iso3_from_xyz_rpy;
    use crate::scan::AltitudeKind;
    use std::f64::consts::PI;

    fn att(stamp: f64, roll: f64, pitch: f64, yaw: Option<f64>) -> Attitude {
        Attitude {
            stamp,
            roll,
            pitch,
            yaw,
            yaw_rate: Some(stamp),
        }
    }

    #[test]
    fn outside_span_is_none() {
        let s = [att(1.0, 0.0, 0.0, None), att(2.0, 0.2, 0.0, None)];
        for t in [0.999, 2.001, f64::NAN, f64::INFINITY] {
            assert!(attitude_at(&s, t).is_none(), "{t}");
        }
        assert!(attitude_at(&[], 1.0).is_none());
        assert!(pose_at(&[], 0.0).is_none());
        assert_eq!(attitude_at(&s[..1], 1.0).unwrap().roll, 0.0);
        assert!(attitude_at(&s[..1], 1.5).is_none());
    }

    #[test]
    fn attitude_linear_and_wrapped() {
        let s = [
            att(1.0, 0.0, 0.1, None),
            att(2.0, 0.2, -0.1, None),
            att(3.0, 0.0, 0.0, None),
        ];
        let a = attitude_at(&s, 1.25).unwrap();
        assert!((a.roll - 0.05).abs() < 1e-12 && (a.pitch - 0.05).abs() < 1e-12);
        assert!((a.yaw_rate.unwrap() - 1.25).abs() < 1e-12);
        assert_eq!(attitude_at(&s, 2.0).unwrap().roll, 0.2);
        assert_eq!(attitude_at(&s, 3.0).unwrap().stamp, 3.0);
        // Across ±π the shorter arc is taken.
        let w = [
            att(0.0, PI - 0.1, 0.0, None),
            att(1.0, -PI + 0.1, 0.0, None),
        ];
        assert!((attitude_at(&w, 0.5).unwrap().roll.abs() - PI).abs() < 1e-12);
    }

    #[test]
    fn attitude_slerp_with_yaw() {
        let s = [
            att(0.0, 0.1, 0.0, Some(PI - 0.2)),
            att(1.0, 0.1, 0.0, Some(-PI + 0.2)),
        ];
        let a = attitude_at(&s, 0.5).unwrap();
        assert!((a.yaw.unwrap().abs() - PI).abs() < 1e-9, "{:?}", a.yaw);
        assert!((a.roll.abs() - 0.1).abs() < 1e-9);
    }

    #[test]
    fn altitude_linear_and_kind_checked() {
        let k = AltitudeKind::DownwardRange;
        let s = [
            Altitude {
                stamp: 0.0,
                value: 1.0,
                kind: k,
            },
            Altitude {
                stamp: 2.0,
                value: 2.0,
                kind: k,
            },
            Altitude {
                stamp: 3.0,
                value: 2.0,
                kind: AltitudeKind::Z,
            },
        ];
        assert!((altitude_at(&s, 0.5).unwrap().value - 1.25).abs() < 1e-12);
        assert!(altitude_at(&s, 2.5).is_none());
        assert_eq!(altitude_at(&s, 3.0).unwrap().kind, AltitudeKind::Z);
    }

    #[test]
    fn odometry_increment_in_previous_frame() {
        let a = StampedPose::new(0.0, iso3_from_xyz_rpy(1.0, 1.0, 0.0, 0.0, 0.0, PI / 2.0));
        let b = StampedPose::new(
            2.0,
            iso3_from_xyz_rpy(1.0, 3.0, 0.0, 0.0, 0.0, PI / 2.0 + 0.4),
        );
        let Some(MotionPrior::OdometryIncrement { dx, dy, dyaw }) =
            odometry_increment(&[a, b], 0.0, 1.0)
        else {
            panic!("no increment")
        };
        // Half of 2 m along the initial heading (+y in the odom frame = +x in the base frame).
        assert!((dx - 1.0).abs() < 1e-12 && dy.abs() < 1e-12 && (dyaw - 0.2).abs() < 1e-12);
        assert!(odometry_increment(&[a, b], -0.1, 1.0).is_none());
    }

    #[test]
    fn pose_interpolation() {
        let a = StampedPose::new(10.0, iso3_from_xyz_rpy(0.0, 0.0, 0.0, 0.0, 0.0, 0.0));
        let b = StampedPose::new(12.0, iso3_from_xyz_rpy(2.0, 4.0, 0.0, 0.0, 0.0, 1.0));
        let p = pose_at(&[a, b], 11.0).unwrap();
        assert!((p.translation.vector - nalgebra::Vector3::new(1.0, 2.0, 0.0)).norm() < 1e-12);
        assert!((p.rotation.euler_angles().2 - 0.5).abs() < 1e-12);
        // Opposite rotations (yaw 0 and π) do not panic.
        let c = StampedPose::new(14.0, iso3_from_xyz_rpy(0.0, 0.0, 0.0, 0.0, 0.0, PI));
        assert!(pose_at(&[a, c], 12.0).is_some());
        // Duplicate stamps are fine.
        assert!(pose_at(&[a, a, b], 10.0).is_some());
    }

    #[test]
    fn nearest_within_tolerance() {
        let a: Vec<Attitude> = [1.0, 2.0].iter().map(|&t| att(t, 0.0, 0.0, None)).collect();
        let stamp_of = |t: f64| nearest(&a, t, 0.1).map(|a| a.stamp);
        assert_eq!(stamp_of(0.95), Some(1.0));
        assert_eq!(stamp_of(2.05), Some(2.0));
        let tie = nearest(&a, 1.5, 1.0).map(|a| a.stamp);
        assert_eq!(tie, Some(1.0), "a tie goes to the earlier sample");
        assert!(stamp_of(0.5).is_none() && stamp_of(f64::NAN).is_none());
        assert!(nearest::<Attitude>(&[], 1.0, 0.1).is_none());
    }
}
