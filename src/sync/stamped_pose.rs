//! A time-stamped rigid pose, the element of every trajectory octoslam reads or writes (TUM files,
//! odometry and ground truth from bags, CARMEN odometry), and [`Stamped`], the stamp of any
//! reading the synchronisation buffers or interpolates.
//!
//! Entry points: [`StampedPose`], [`Stamped`] (implemented for [`Attitude`], [`Altitude`] and
//! [`StampedPose`]).

use crate::math::Iso3;
use crate::scan::{Altitude, Attitude};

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

/// A reading with a measurement time.
pub trait Stamped {
    /// Measurement time (s).
    fn stamp(&self) -> f64;
    /// Whether every value of the reading (its stamp included) is finite: a reading that is
    /// not is never buffered.
    fn is_finite(&self) -> bool;
}

impl Stamped for Attitude {
    fn stamp(&self) -> f64 {
        self.stamp
    }
    fn is_finite(&self) -> bool {
        let optional_ok = |v: Option<f64>| v.map_or(true, f64::is_finite);
        self.stamp.is_finite()
            && self.roll.is_finite()
            && self.pitch.is_finite()
            && optional_ok(self.yaw)
            && optional_ok(self.yaw_rate)
    }
}

impl Stamped for Altitude {
    fn stamp(&self) -> f64 {
        self.stamp
    }
    fn is_finite(&self) -> bool {
        self.stamp.is_finite() && self.value.is_finite()
    }
}

impl Stamped for StampedPose {
    fn stamp(&self) -> f64 {
        self.stamp
    }
    fn is_finite(&self) -> bool {
        let (t, q) = (&self.pose.translation.vector, self.pose.rotation.coords);
        self.stamp.is_finite() && t.iter().chain(q.iter()).all(|v| v.is_finite())
    }
}
