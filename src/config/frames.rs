//! The `[frames]` section: the laser's mounting and the altitude sensor's offset.
//!
//! Entry points: [`FramesConfig`], [`MountPose`].

use crate::math::{iso3_from_xyz_rpy, Iso3};
use serde::{Deserialize, Serialize};

/// A fixed mounting as translation (m) and roll/pitch/yaw (rad): Trans · Rz(yaw) · Ry(pitch) ·
/// Rx(roll). Missing keys are 0.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MountPose {
    /// Forward offset (m).
    pub x: f64,
    /// Leftward offset (m).
    pub y: f64,
    /// Upward offset (m).
    pub z: f64,
    /// Rotation about x (rad).
    pub roll: f64,
    /// Rotation about y (rad).
    pub pitch: f64,
    /// Rotation about z (rad).
    pub yaw: f64,
}

impl MountPose {
    /// The transform.
    pub fn to_iso3(&self) -> Iso3 {
        iso3_from_xyz_rpy(self.x, self.y, self.z, self.roll, self.pitch, self.yaw)
    }
    pub(crate) fn is_finite(&self) -> bool {
        [self.x, self.y, self.z, self.roll, self.pitch, self.yaw]
            .iter()
            .all(|v| v.is_finite())
    }
}

/// Fixed frames and sensor offsets.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct FramesConfig {
    /// The laser in the base frame (docs/design.md §2). Default identity, what a bag without
    /// the transform implies (docs/design.md §17.3).
    pub base_from_laser: MountPose,
    /// Added to a downward range's height: z = r·cos φ·cos θ + `altitude_offset` (m), e.g. the
    /// height of the base origin above the range sensor. Not applied to z readings. Default 0:
    /// the range is read as the base's height.
    pub altitude_offset: f64,
}
