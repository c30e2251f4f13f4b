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
    /// A change of the range-derived height between consecutive scans larger than
    /// `floor_step_threshold + max_climb_rate·Δt` (m) is taken as a step of the surface below,
    /// not as a climb: z is held across it and the step is added to the floor height under
    /// the vehicle. 0 = off (z follows the range, as over flat ground). Default 0.2 m: far
    /// above an ultrasonic altimeter's centimetre noise, below the crates and desks a vehicle
    /// flies over (docs/design.md §12).
    pub floor_step_threshold: f64,
    /// Fastest vertical speed the vehicle flies (m/s), for the threshold above. Default 1.0, a
    /// brisk climb for an indoor quadrotor.
    pub max_climb_rate: f64,
}

impl Default for AltitudeConfig {
    fn default() -> Self {
        Self {
            floor_step_threshold: 0.2,
            max_climb_rate: 1.0,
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
