//! The `[altitude]` section: how a downward range sensor's readings become the height z.
//!
//! Entry points: [`AltitudeConfig`].

use crate::{Error, Result};
use serde::{Deserialize, Serialize};

/// Floor-step handling for a downward range sensor (an ultrasonic or laser altimeter reads the
/// distance to whatever is below: flying over a crate or a desk it drops by the object's
/// height while the vehicle stays where it is).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct AltitudeConfig {
    /// A change of the range-derived height between consecutive scans that departs from the
    /// expected one by more than this plus the allowance below (m) is taken as a step of the
    /// surface below, not as a climb: z follows the expected height across it and the step is
    /// added to the floor height under the vehicle. 0 = off (z follows the range, as over flat
    /// ground). Default 0.1 m: ten times an altimeter's centimetre noise, below a stair's
    /// 0.15–0.2 m riser and the crates and desks a vehicle flies over (docs/design.md §12).
    pub floor_step_threshold: f64,
    /// Fastest vertical speed the vehicle flies (m/s): the bound of the climb-rate estimate
    /// and, without `climb_prediction`, the allowance `max_climb_rate·Δt`. Default 1.0, a
    /// brisk climb for an indoor quadrotor.
    pub max_climb_rate: f64,
    /// The expected height is the last one moved by the estimated climb rate, and the
    /// allowance `max_climb_acceleration·Δt²` (eq. (33)). `false`: the expected height is the
    /// last one and the allowance `max_climb_rate·Δt` (eq. (32)), under which a step smaller
    /// than the vehicle's climb per scan (a stair's riser at 10 Hz) passes as a climb.
    /// Default true.
    pub climb_prediction: bool,
    /// Largest change of the climb rate (m/s²) for the allowance of `climb_prediction`.
    /// Default 3.0, a quadrotor's brisk change from climb to descent.
    pub max_climb_acceleration: f64,
}

impl Default for AltitudeConfig {
    fn default() -> Self {
        Self {
            floor_step_threshold: 0.1,
            max_climb_rate: 1.0,
            climb_prediction: true,
            max_climb_acceleration: 3.0,
        }
    }
}

impl AltitudeConfig {
    /// Checks that both values are finite and not negative.
    ///
    /// # Errors
    /// [`Error::Config`] naming the bad field.
    pub fn validate(&self) -> Result<()> {
        for (name, v) in [
            ("floor_step_threshold", self.floor_step_threshold),
            ("max_climb_rate", self.max_climb_rate),
            ("max_climb_acceleration", self.max_climb_acceleration),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(Error::Config(format!(
                    "altitude.{name} = {v}: must be finite and ≥ 0"
                )));
            }
        }
        Ok(())
    }
}
