//! Optional motion priors that seed the scan match (hector_slam #60).

/// A prediction of the motion since the previous scan.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum MotionPrior {
    /// Odometry increment in the previous base frame: (dx, dy, dyaw) in (m, m, rad).
    OdometryIncrement {
        /// Forward motion (m).
        dx: f64,
        /// Leftward motion (m).
        dy: f64,
        /// Yaw change (rad).
        dyaw: f64,
    },
    /// Yaw rate (rad/s), integrated over the time since the previous scan.
    YawRate(f64),
}
