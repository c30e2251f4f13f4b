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

impl MotionPrior {
    /// The motion of `self` followed by `next`: for two odometry increments their composition
    /// in SE(2) (`next` is in the frame `self` ends in); otherwise `next` (a yaw rate is
    /// integrated over the whole time since the last used scan anyway). A replay uses it to
    /// keep a skipped scan's motion for the next one.
    pub fn then(self, next: MotionPrior) -> MotionPrior {
        match (self, next) {
            (
                MotionPrior::OdometryIncrement { dx, dy, dyaw },
                MotionPrior::OdometryIncrement {
                    dx: nx,
                    dy: ny,
                    dyaw: nyaw,
                },
            ) => {
                let (s, c) = dyaw.sin_cos();
                MotionPrior::OdometryIncrement {
                    dx: dx + c * nx - s * ny,
                    dy: dy + s * nx + c * ny,
                    dyaw: dyaw + nyaw,
                }
            }
            (_, next) => next,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::{Iso3, Vec3};

    /// The increment as a rigid transform (an independent formula: nalgebra's SE(3)).
    fn as_iso(m: MotionPrior) -> Iso3 {
        let MotionPrior::OdometryIncrement { dx, dy, dyaw } = m else {
            panic!("not an increment");
        };
        Iso3::new(Vec3::new(dx, dy, 0.0), Vec3::new(0.0, 0.0, dyaw))
    }

    #[test]
    fn composed_increments_predict_the_same_pose_as_two_steps() {
        let a = MotionPrior::OdometryIncrement {
            dx: 0.8,
            dy: -0.1,
            dyaw: 0.6,
        };
        let b = MotionPrior::OdometryIncrement {
            dx: 0.3,
            dy: 0.2,
            dyaw: -0.25,
        };
        let two_steps = as_iso(a) * as_iso(b);
        let once = as_iso(a.then(b));
        let (t, u) = (two_steps.translation.vector, once.translation.vector);
        assert!((t - u).norm() < 1e-12, "{t:?} vs {u:?}");
        assert!(two_steps.rotation.angle_to(&once.rotation) < 1e-12);
    }

    #[test]
    fn a_yaw_rate_is_replaced_not_summed() {
        let odo = MotionPrior::OdometryIncrement {
            dx: 1.0,
            dy: 0.0,
            dyaw: 0.0,
        };
        assert_eq!(
            MotionPrior::YawRate(0.3).then(MotionPrior::YawRate(0.1)),
            MotionPrior::YawRate(0.1)
        );
        assert_eq!(MotionPrior::YawRate(0.3).then(odo), odo);
        assert_eq!(
            odo.then(MotionPrior::YawRate(0.1)),
            MotionPrior::YawRate(0.1)
        );
    }
}
