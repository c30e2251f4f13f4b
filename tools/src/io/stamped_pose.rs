//! A time-stamped rigid pose, the element of every trajectory octoslam reads or writes (TUM files,
//! odometry and ground truth from bags, CARMEN odometry).
//!
//! Entry point: [`StampedPose`].

use octoslam::math::Iso3;

/// A pose at a time. Which frames `pose` relates is fixed by the container: a trajectory named
/// `odometry` holds `odom_from_base`, `ground_truth` holds `map_from_base`, and so on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StampedPose {
    /// Time (s).
    pub stamp: f64,
    /// parent_from_child at `stamp`.
    pub pose: Iso3,
}

impl StampedPose {
    /// A stamped pose.
    pub fn new(stamp: f64, pose: Iso3) -> Self {
        StampedPose { stamp, pose }
    }
}
