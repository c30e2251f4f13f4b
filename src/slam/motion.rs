//! The motion model between scans (docs/design.md §8.1, eqs. (47)–(49)): the prediction that
//! starts each match and the velocity carried from scan to scan.
//!
//! A multirotor accelerates by tilting its thrust: with the thrust along the body z axis and
//! no drag, the horizontal acceleration in the map frame is
//! `a = g · Rz(ψ) · (tan θ, −tan φ / cos θ)` (eq. (47)), so the IMU's roll φ and pitch θ tell
//! how the velocity changes while the vehicle flies briskly. Without that model (a ground
//! robot, a handheld box) `a = 0` and the prediction is the constant-velocity one.
//!
//! Entry points: [`tilt_acceleration`], [`Kinematics`] (the velocity and the last
//! acceleration, [`Kinematics::predict`], [`Kinematics::update`]), [`extrapolated`] (the
//! horizon of the constant-velocity model, eq. (55)).

use crate::scan::{Attitude, PlanarPose};

/// Standard gravity (m/s²).
pub const GRAVITY: f64 = 9.80665;

/// The largest horizontal acceleration the model takes from a tilt (m/s², 1 g: a tilt of 45°).
const MAX_ACCELERATION: f64 = GRAVITY;

/// Eq. (47): the horizontal acceleration (m/s², map frame) of a multirotor at `attitude` and
/// yaw `yaw` (rad), capped at 1 g.
pub fn tilt_acceleration(attitude: &Attitude, yaw: f64) -> (f64, f64) {
    let (roll, pitch) = (attitude.roll, attitude.pitch);
    let forward = GRAVITY * pitch.tan();
    let left = -GRAVITY * roll.tan() / pitch.cos();
    let (s, c) = yaw.sin_cos();
    let (ax, ay) = (c * forward - s * left, s * forward + c * left);
    let norm = ax.hypot(ay);
    if norm > MAX_ACCELERATION && norm.is_finite() {
        let k = MAX_ACCELERATION / norm;
        (ax * k, ay * k)
    } else if norm.is_finite() {
        (ax, ay)
    } else {
        (0.0, 0.0)
    }
}

/// The horizontal velocity (m/s, map frame) at the last scan and the acceleration (m/s²) the
/// model gave there.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Kinematics {
    /// (ẋ, ẏ) at the last registered scan; `None` before two scans.
    pub velocity: Option<(f64, f64)>,
    /// The acceleration at the last scan (0 without the tilt model).
    pub acceleration: (f64, f64),
}

impl Kinematics {
    /// Eq. (48): the displacement (m) over `dt` (s) from the last scan, with `acceleration` at
    /// the new scan: `v·dt + ½·ā·dt²`, `ā` the mean of the two scans' accelerations.
    pub fn predict(&self, acceleration: (f64, f64), dt: f64) -> (f64, f64) {
        let Some((vx, vy)) = self.velocity else {
            return (0.0, 0.0);
        };
        let (ax, ay) = self.mean_acceleration(acceleration);
        (vx * dt + 0.5 * ax * dt * dt, vy * dt + 0.5 * ay * dt * dt)
    }

    /// Eqs. (49), (58): the velocity after a registered move `moved` (m) over `dt` (s): the
    /// model's `v + ā·dt` moved by the share `gain` of its difference to the measured
    /// `moved / dt + ā·dt/2` (the measured mean velocity carried to the interval's end);
    /// `gain` = ½ is eq. (49)'s mean of the two. The first move is taken as measured.
    pub fn update(&self, moved: (f64, f64), acceleration: (f64, f64), dt: f64, gain: f64) -> Self {
        let (ax, ay) = self.mean_acceleration(acceleration);
        let measured = (moved.0 / dt + 0.5 * ax * dt, moved.1 / dt + 0.5 * ay * dt);
        // A share of ½ to within the stamps' rounding (10 Hz with τ = 0.2 s) is evaluated as
        // eq. (49)'s mean, bit for bit.
        let half = (gain - 0.5).abs() < 1e-9;
        let blend = |model: f64, measured: f64| {
            if half {
                0.5 * (model + measured)
            } else {
                model + gain * (measured - model)
            }
        };
        let velocity = match self.velocity {
            Some((vx, vy)) => (
                blend(vx + ax * dt, measured.0),
                blend(vy + ay * dt, measured.1),
            ),
            None => measured,
        };
        Self {
            velocity: Some(velocity),
            acceleration,
        }
    }

    fn mean_acceleration(&self, now: (f64, f64)) -> (f64, f64) {
        (
            0.5 * (self.acceleration.0 + now.0),
            0.5 * (self.acceleration.1 + now.1),
        )
    }
}

/// Eq. (58): the share of a registered move's velocity error the carried velocity takes
/// after `dt` (s) with time constant `tau` (s): min(1, dt/τ); τ = 0 gives eq. (49)'s ½.
pub fn velocity_gain(dt: f64, tau: f64) -> f64 {
    if tau > 0.0 {
        (dt / tau).min(1.0)
    } else {
        0.5
    }
}

/// Eq. (55): the time (s) over which the velocity is extrapolated, `dt` capped at `horizon`
/// (s; 0 = no cap).
pub fn extrapolated(dt: f64, horizon: f64) -> f64 {
    if horizon > 0.0 {
        dt.min(horizon)
    } else {
        dt
    }
}

/// The pose `moved` (m) from `pose`, yaw unchanged.
pub fn displaced(pose: &PlanarPose, moved: (f64, f64)) -> PlanarPose {
    PlanarPose::new(pose.x + moved.0, pose.y + moved.1, pose.yaw)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tilted(roll: f64, pitch: f64) -> Attitude {
        Attitude {
            roll,
            pitch,
            ..Default::default()
        }
    }

    #[test]
    fn pitch_forward_accelerates_along_the_heading() {
        let pitch = 10f64.to_radians();
        let (ax, ay) = tilt_acceleration(&tilted(0.0, pitch), std::f64::consts::FRAC_PI_2);
        assert!(ax.abs() < 1e-12 && (ay - GRAVITY * pitch.tan()).abs() < 1e-12);
        // A positive roll (right side down) accelerates to the right, −y in the base frame.
        let (ax, ay) = tilt_acceleration(&tilted(0.1, 0.0), 0.0);
        assert!(ax.abs() < 1e-12 && (ay + GRAVITY * 0.1f64.tan()).abs() < 1e-12);
        let (ax, ay) = tilt_acceleration(&tilted(1.4, 1.4), 0.3);
        assert!((ax.hypot(ay) - GRAVITY).abs() < 1e-9);
        assert_eq!(tilt_acceleration(&tilted(f64::NAN, 0.0), 0.0), (0.0, 0.0));
    }

    #[test]
    fn without_acceleration_the_model_is_constant_velocity() {
        let k = Kinematics::default().update((0.2, -0.1), (0.0, 0.0), 0.1, 0.5);
        assert_eq!(k.velocity, Some((2.0, -1.0)));
        let (dx, dy) = k.predict((0.0, 0.0), 0.1);
        assert!((dx - 0.2).abs() < 1e-12 && (dy + 0.1).abs() < 1e-12);
        // The old blend: v = ½ (v_last + moved / dt).
        let k2 = k.update((0.4, 0.0), (0.0, 0.0), 0.1, 0.5);
        assert_eq!(k2.velocity, Some((0.5 * (2.0 + 4.0), 0.5 * (-1.0 + 0.0))));
    }

    #[test]
    fn the_velocity_follows_the_moves_at_a_rate_in_time() {
        // Eq. (58): at 10 Hz with τ = 0.2 s the share is eq. (49)'s half, bit for bit.
        let k = Kinematics::default().update((0.2, 0.0), (0.0, 0.0), 0.1, 0.5);
        let dt = 0.30000000000000004 - 0.2;
        let gain = velocity_gain(dt, 0.2);
        assert_ne!(gain, 0.5);
        let half = k.update((0.3, 0.1), (0.0, 0.0), dt, 0.5);
        assert_eq!(k.update((0.3, 0.1), (0.0, 0.0), dt, gain), half);
        // At 40 Hz an eighth of the difference between the measured and the model's velocity.
        assert_eq!(velocity_gain(0.025, 0.2), 0.125);
        let k = Kinematics::default().update((0.05, 0.0), (0.0, 0.0), 0.025, 0.5);
        let next = k.update((0.075, 0.0), (0.0, 0.0), 0.025, 0.125);
        let (vx, vy) = next.velocity.unwrap();
        assert!(
            (vx - (2.0 + 0.125 * (3.0 - 2.0))).abs() < 1e-12 && vy == 0.0,
            "{vx}"
        );
        // τ = 0 is eq. (49) at every rate; a long gap takes the measured velocity.
        assert_eq!(velocity_gain(0.025, 0.0), 0.5);
        assert_eq!(velocity_gain(3.0, 0.2), 1.0);
    }

    #[test]
    fn the_velocity_is_extrapolated_up_to_the_horizon() {
        let k = Kinematics::default().update((0.5, 0.0), (0.0, 0.0), 1.0, 0.5);
        let (dx, _) = k.predict((0.0, 0.0), extrapolated(38.0, 1.0));
        assert!((dx - 0.5).abs() < 1e-12, "{dx}");
        assert_eq!(extrapolated(0.1, 1.0), 0.1);
        assert_eq!(extrapolated(38.0, 0.0), 38.0);
    }

    #[test]
    fn a_constant_acceleration_is_followed_exactly() {
        // x(t) = ½ a t², sampled every dt: the prediction after the first two moves is exact.
        let (a, dt) = (2.5, 0.1);
        let x = |k: f64| 0.5 * a * (k * dt).powi(2);
        let mut state = Kinematics {
            velocity: Some((0.0, 0.0)),
            acceleration: (a, 0.0),
        };
        for k in 1..20 {
            let (dx, _) = state.predict((a, 0.0), dt);
            let truth = x(k as f64) - x(k as f64 - 1.0);
            assert!((dx - truth).abs() < 1e-12, "scan {k}: {dx} vs {truth}");
            state = state.update((truth, 0.0), (a, 0.0), dt, 0.5);
        }
    }
}
