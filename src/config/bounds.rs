//! The `[bounds]` section: physical limits of the inputs of one step (docs/design.md §17.7).
//! A reading outside them is a fault of the sensor or the caller, never a motion: the step is
//! rejected (the pose and the maps stay), counted by its reason like every rejected input, and
//! the next good step goes on from the last pose.
//!
//! Entry points: [`BoundsConfig`] (`validate`, `check_prior`, `check_altitude`, `check_pose`).

use crate::scan::MotionPrior;
use crate::{Error, Result};
use serde::{Deserialize, Serialize};

/// Physical bounds of the inputs (each a magnitude; all finite and > 0).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BoundsConfig {
    /// Largest odometry increment of one step (m). Default 100: a hundred times what a
    /// vehicle moves between two laser scans, even at 1 Hz.
    pub max_prior_step: f64,
    /// Largest yaw rate of a prior, and yaw turn of an odometry increment per step (rad/s,
    /// rad). Default 100.
    pub max_prior_turn: f64,
    /// Largest |altitude| reading and |z| of the base (m). Default 10 000: above any flight.
    pub max_altitude: f64,
    /// Largest |x|, |y| of a pose, predicted or matched (m). Default 1 000 000: the octree's key
    /// space ends much closer (±1638 m at 5 cm), where the maps refuse the scan.
    pub max_position: f64,
}

impl Default for BoundsConfig {
    fn default() -> Self {
        Self {
            max_prior_step: 100.0,
            max_prior_turn: 100.0,
            max_altitude: 10_000.0,
            max_position: 1e6,
        }
    }
}

fn rejected(what: String) -> Result<()> {
    Err(Error::Rejected(what))
}

impl BoundsConfig {
    /// Checks that every bound is finite and > 0.
    ///
    /// # Errors
    /// [`Error::Config`] naming the bad field.
    pub fn validate(&self) -> Result<()> {
        for (name, v) in [
            ("max_prior_step", self.max_prior_step),
            ("max_prior_turn", self.max_prior_turn),
            ("max_altitude", self.max_altitude),
            ("max_position", self.max_position),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(Error::Config(format!(
                    "bounds.{name} = {v}: must be finite and > 0"
                )));
            }
        }
        Ok(())
    }

    /// A prior within `max_prior_step` / `max_prior_turn`.
    ///
    /// # Errors
    /// [`Error::Rejected`] naming the bound.
    pub fn check_prior(&self, prior: Option<&MotionPrior>) -> Result<()> {
        let (step, turn) = match prior {
            None => return Ok(()),
            Some(MotionPrior::YawRate(w)) => (0.0, w.abs()),
            Some(MotionPrior::OdometryIncrement { dx, dy, dyaw }) => (dx.hypot(*dy), dyaw.abs()),
        };
        if !(step <= self.max_prior_step && turn <= self.max_prior_turn) {
            return rejected(format!(
                "motion prior {prior:?} beyond bounds.max_prior_step / max_prior_turn"
            ));
        }
        Ok(())
    }

    /// An altitude reading or height within `max_altitude`.
    ///
    /// # Errors
    /// [`Error::Rejected`] naming the bound.
    pub fn check_altitude(&self, what: &str, value: f64) -> Result<()> {
        if value.is_nan() || value.abs() > self.max_altitude {
            return rejected(format!(
                "{what} {value} m beyond bounds.max_altitude = {} m",
                self.max_altitude
            ));
        }
        Ok(())
    }

    /// A pose (m, m, rad) that is finite with |x|, |y| within `max_position`.
    ///
    /// # Errors
    /// [`Error::Rejected`] naming the bound.
    pub fn check_pose(&self, what: &str, x: f64, y: f64, yaw: f64) -> Result<()> {
        let inside = x.abs() <= self.max_position && y.abs() <= self.max_position;
        if !(inside && yaw.is_finite()) {
            return rejected(format!(
                "{what} pose ({x}, {y}, {yaw}) not finite or beyond bounds.max_position = {} m",
                self.max_position
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bounds_refuse_what_no_vehicle_does() {
        let b = BoundsConfig::default();
        let step = |dx| MotionPrior::OdometryIncrement {
            dx,
            dy: 0.0,
            dyaw: 0.0,
        };
        assert!(b.check_prior(Some(&step(0.5))).is_ok());
        assert!(b.check_prior(Some(&step(1e308))).is_err());
        assert!(b
            .check_prior(Some(&MotionPrior::YawRate(f64::NAN)))
            .is_err());
        assert!(b.check_prior(None).is_ok());
        assert!(b.check_altitude("z", 1.5).is_ok());
        assert!(b.check_altitude("z", 3e38).is_err());
        assert!(b.check_pose("matched", 1.0, 2.0, 0.1).is_ok());
        assert!(b.check_pose("matched", f64::INFINITY, 2.0, 0.1).is_err());
        assert!(b.check_pose("matched", 1.0, 2.0, f64::NAN).is_err());
        let bad = BoundsConfig {
            max_altitude: 0.0,
            ..b
        };
        assert!(bad.validate().is_err());
    }
}
