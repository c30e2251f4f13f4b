//! The non-laser inputs of one step: their checks (a rejected input changes nothing), z from the
//! altitude reading (docs/design.md §3.3, eq. (6)) and the prediction from the last pose and a
//! motion prior.
//!
//! Entry points: [`check_inputs`], [`base_height`], [`predict`].

use crate::scan::{Altitude, AltitudeKind, Attitude, MotionPrior, PlanarPose};
use crate::{Error, Result};

/// Rejects a stamp that is non-finite or older than `last_stamp`, a non-finite attitude, altitude
/// or prior.
///
/// # Errors
/// [`Error::Rejected`] naming the input.
pub fn check_inputs(
    stamp: f64,
    last_stamp: Option<f64>,
    attitude: &Attitude,
    altitude: &Altitude,
    prior: Option<&MotionPrior>,
) -> Result<()> {
    let reject = |what: String| Err(Error::Rejected(what));
    if !stamp.is_finite() {
        return reject(format!("scan stamp {stamp}"));
    }
    if let Some(last) = last_stamp.filter(|&last| stamp < last) {
        return reject(format!("scan stamp {stamp} s goes back from {last} s"));
    }
    let optional = [attitude.yaw, attitude.yaw_rate];
    if !(attitude.roll.is_finite() && attitude.pitch.is_finite())
        || optional.iter().flatten().any(|v| !v.is_finite())
    {
        return reject(format!("attitude {attitude:?}"));
    }
    if !altitude.value.is_finite() {
        return reject(format!("altitude {altitude:?}"));
    }
    let prior_ok = match prior {
        None => true,
        Some(MotionPrior::YawRate(w)) => w.is_finite(),
        Some(MotionPrior::OdometryIncrement { dx, dy, dyaw }) => {
            dx.is_finite() && dy.is_finite() && dyaw.is_finite()
        }
    };
    if !prior_ok {
        return reject(format!("motion prior {prior:?}"));
    }
    Ok(())
}

/// Height z of the base origin in the map frame (m): a downward range r over flat ground gives
/// z = r·cos φ·cos θ + `offset`; a z reading is taken as is.
///
/// # Errors
/// [`Error::Rejected`] for a negative range, or a range sensor tilted by 90° or more.
pub fn base_height(altitude: &Altitude, attitude: &Attitude, offset: f64) -> Result<f64> {
    match altitude.kind {
        AltitudeKind::Z => Ok(altitude.value),
        AltitudeKind::DownwardRange => {
            let tilt = attitude.roll.cos() * attitude.pitch.cos();
            if altitude.value < 0.0 || tilt <= 0.0 {
                return Err(Error::Rejected(format!(
                    "downward range {} m at roll {} rad, pitch {} rad",
                    altitude.value, attitude.roll, attitude.pitch
                )));
            }
            Ok(altitude.value * tilt + offset)
        }
    }
}

/// The start of the match: the last pose (hector), moved by the prior if there is one. An
/// odometry increment is in the previous base frame; a yaw rate is integrated over `dt` (s).
pub fn predict(last: &PlanarPose, prior: Option<&MotionPrior>, dt: f64) -> PlanarPose {
    match prior {
        None => *last,
        Some(MotionPrior::YawRate(w)) => PlanarPose::new(last.x, last.y, last.yaw + w * dt),
        Some(&MotionPrior::OdometryIncrement { dx, dy, dyaw }) => {
            let (s, c) = last.yaw.sin_cos();
            PlanarPose::new(
                last.x + c * dx - s * dy,
                last.y + s * dx + c * dy,
                last.yaw + dyaw,
            )
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn level() -> Attitude {
        Attitude::default()
    }

    fn z_reading(value: f64) -> Altitude {
        Altitude {
            stamp: 0.0,
            value,
            kind: AltitudeKind::Z,
        }
    }

    #[test]
    fn rejects_bad_inputs() {
        let ok = |stamp, last, att: &Attitude, alt: &Altitude, prior: Option<&MotionPrior>| {
            check_inputs(stamp, last, att, alt, prior).is_ok()
        };
        let (att, alt) = (level(), z_reading(1.0));
        assert!(
            ok(1.0, Some(1.0), &att, &alt, None),
            "equal stamps are fine"
        );
        assert!(!ok(0.9, Some(1.0), &att, &alt, None));
        assert!(!ok(f64::NAN, None, &att, &alt, None));
        let nan_roll = Attitude {
            roll: f64::NAN,
            ..level()
        };
        assert!(!ok(1.0, None, &nan_roll, &alt, None));
        let nan_rate = Attitude {
            yaw_rate: Some(f64::INFINITY),
            ..level()
        };
        assert!(!ok(1.0, None, &nan_rate, &alt, None));
        assert!(!ok(1.0, None, &att, &z_reading(f64::NAN), None));
        assert!(!ok(
            1.0,
            None,
            &att,
            &alt,
            Some(&MotionPrior::YawRate(f64::NAN))
        ));
    }

    #[test]
    fn height_from_a_tilted_downward_range() {
        let att = Attitude {
            roll: 0.1,
            pitch: -0.2,
            ..level()
        };
        let range = Altitude {
            stamp: 0.0,
            value: 2.0,
            kind: AltitudeKind::DownwardRange,
        };
        let z = base_height(&range, &att, 0.05).unwrap();
        assert!((z - (2.0 * 0.1f64.cos() * 0.2f64.cos() + 0.05)).abs() < 1e-12);
        assert_eq!(base_height(&z_reading(1.5), &att, 0.05).unwrap(), 1.5);
        let negative = Altitude {
            value: -0.1,
            ..range
        };
        assert!(base_height(&negative, &att, 0.0).is_err());
        let flipped = Attitude {
            roll: 2.0,
            ..level()
        };
        assert!(base_height(&range, &flipped, 0.0).is_err());
    }

    #[test]
    fn prediction_applies_the_prior() {
        let last = PlanarPose::new(1.0, 2.0, std::f64::consts::FRAC_PI_2);
        assert_eq!(predict(&last, None, 0.1), last);
        let odo = MotionPrior::OdometryIncrement {
            dx: 0.5,
            dy: 0.1,
            dyaw: 0.2,
        };
        let p = predict(&last, Some(&odo), 0.1);
        assert!((p.x - 0.9).abs() < 1e-12 && (p.y - 2.5).abs() < 1e-12);
        assert!((p.yaw - last.yaw - 0.2).abs() < 1e-12);
        let turn = predict(&last, Some(&MotionPrior::YawRate(0.5)), 0.2);
        assert!((turn.yaw - last.yaw - 0.1).abs() < 1e-12 && turn.x == last.x);
    }
}
