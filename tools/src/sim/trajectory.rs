//! The flight of a manually flown quadrotor, as a smooth function of time: straight moves
//! between exploration waypoints that blend through corners (or stop, pause and look around),
//! climbs and descents, yaw turns, a small wobble, and roll/pitch that follow the horizontal
//! accelerations (a quadrotor tilts its thrust to accelerate) up to ±15°.
//!
//! Entry points: [`Trajectory::generate`] (planned by the pilot, `super::pilot`, which builds
//! the moves defined here), [`Trajectory::state`] → [`VehicleState`], [`TrajectoryConfig`].

use super::profile::{min_jerk, SpeedProfile};
use super::wobble::Wobble;
use octoslam::math::{iso3_from_xyz_rpy, wrap_angle, Iso3, Vec3};
use octoslam::{Error, Result};

/// Standard gravity (m/s²).
pub const GRAVITY: f64 = 9.80665;

/// How the simulated pilot flies. Ranges are `(min, max)`; each move draws its own values.
#[derive(Debug, Clone, PartialEq)]
pub struct TrajectoryConfig {
    /// Cruise speed of a move (m/s).
    pub speed: (f64, f64),
    /// Peak acceleration when speeding up or slowing down (m/s²).
    pub accel: (f64, f64),
    /// Flight altitude of the base origin above z = 0 (m).
    pub altitude: (f64, f64),
    /// Guaranteed minimum distance of the base origin from all geometry (m).
    pub clearance: f64,
    /// Horizontal distance between waypoints (m).
    pub step: (f64, f64),
    /// Roll and pitch limit (rad), as a flight controller's angle mode enforces.
    pub max_tilt: f64,
    /// Largest acceleration allowed while blending through a corner (m/s²); sharper corners stop.
    pub max_corner_accel: f64,
    /// Yaw rate of a turn at its midpoint (rad/s).
    pub yaw_rate: f64,
    /// Probability of hovering at a waypoint.
    pub pause_probability: f64,
    /// Length of a hover (s).
    pub pause_s: (f64, f64),
    /// Size of the wobble (0 = none, 1 = a few cm and ≈0.2 m/s² of sway).
    pub wobble: f64,
    /// Largest altitude change from one waypoint to the next (m): each waypoint's height is
    /// drawn uniformly within `±climb` of the last one's, folded back into the altitude range.
    pub climb: f64,
    /// Probability that a move is flown crabbing: the heading held off the direction of flight.
    pub crab_probability: f64,
    /// Largest heading offset of a crabbing move (rad), drawn uniformly within `±crab`.
    pub crab: f64,
}

impl Default for TrajectoryConfig {
    fn default() -> Self {
        TrajectoryConfig {
            speed: (0.3, 1.0),
            accel: (0.8, 1.6),
            altitude: (0.5, 2.5),
            clearance: 0.3,
            step: (1.5, 6.0),
            max_tilt: 15f64.to_radians(),
            max_corner_accel: 2.3,
            yaw_rate: 0.8,
            pause_probability: 0.15,
            pause_s: (1.0, 3.0),
            wobble: 1.0,
            climb: 1.0,
            crab_probability: 0.2,
            crab: 0.7,
        }
    }
}

impl TrajectoryConfig {
    /// Checks that every range is ordered, finite and positive where it must be.
    ///
    /// # Errors
    /// [`Error::Config`] naming the bad field.
    pub fn validate(&self) -> Result<()> {
        let ranges = [
            ("speed", self.speed, 1e-3),
            ("accel", self.accel, 1e-3),
            ("altitude", self.altitude, 0.0),
            ("step", self.step, 0.1),
            ("pause_s", self.pause_s, 0.0),
        ];
        for (name, (lo, hi), min) in ranges {
            if !(lo.is_finite() && hi.is_finite() && lo >= min && lo <= hi) {
                return Err(Error::Config(format!("trajectory.{name} = ({lo}, {hi})")));
            }
        }
        let scalars = [
            ("clearance", self.clearance, 0.0, 10.0),
            ("max_tilt", self.max_tilt, 1e-3, 1.2),
            ("max_corner_accel", self.max_corner_accel, 0.0, 50.0),
            ("yaw_rate", self.yaw_rate, 1e-3, 20.0),
            ("pause_probability", self.pause_probability, 0.0, 1.0),
            ("wobble", self.wobble, 0.0, 10.0),
            ("climb", self.climb, 1e-3, 10.0),
            ("crab_probability", self.crab_probability, 0.0, 1.0),
            ("crab", self.crab, 1e-3, 3.0),
        ];
        for (name, v, lo, hi) in scalars {
            if !(v >= lo && v <= hi) {
                return Err(Error::Config(format!(
                    "trajectory.{name} = {v} not in [{lo}, {hi}]"
                )));
            }
        }
        Ok(())
    }
}

/// The vehicle at one instant (map frame, SI units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VehicleState {
    /// Base origin (m).
    pub position: Vec3,
    /// Velocity (m/s).
    pub velocity: Vec3,
    /// Acceleration (m/s²).
    pub acceleration: Vec3,
    /// Roll (rad), REP 103.
    pub roll: f64,
    /// Pitch (rad), REP 103 (positive = nose down, accelerating forward).
    pub pitch: f64,
    /// Yaw (rad) in (−π, π].
    pub yaw: f64,
    /// Yaw rate about the map z axis (rad/s).
    pub yaw_rate: f64,
}

impl VehicleState {
    /// `map_from_base = Trans(x, y, z) · Rz(yaw) · Ry(pitch) · Rx(roll)`.
    pub fn map_from_base(&self) -> Iso3 {
        let p = self.position;
        iso3_from_xyz_rpy(p.x, p.y, p.z, self.roll, self.pitch, self.yaw)
    }
}

/// A straight move along `dir` starting at `start` (s) with speed profile `profile`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Move {
    pub start: f64,
    pub dir: Vec3,
    pub profile: SpeedProfile,
}

impl Move {
    pub(crate) fn end(&self) -> f64 {
        self.start + self.profile.duration()
    }
}

/// A minimum-jerk yaw turn by `delta` (rad) over `duration` (s) from `start` (s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct YawMove {
    pub start: f64,
    pub duration: f64,
    pub delta: f64,
}

/// A flight: sample it at any time with [`Trajectory::state`]; before 0 it is at the start,
/// after its last move it hovers at the last waypoint.
#[derive(Debug, Clone)]
pub struct Trajectory {
    /// Moves sorted by start; their ends are sorted too (a blend starts within the ramp down).
    pub(crate) moves: Vec<Move>,
    /// `waypoints[k]` is where move `k` starts; the last one is where the flight ends.
    pub(crate) waypoints: Vec<Vec3>,
    /// Non-overlapping yaw turns sorted by start.
    pub(crate) yaws: Vec<YawMove>,
    pub(crate) yaw0: f64,
    pub(crate) wobble: Wobble,
    pub(crate) max_tilt: f64,
    /// End of the last move or hover (s).
    pub(crate) end: f64,
}

impl Trajectory {
    /// End of the last move or hover (s): the flight is planned up to here.
    pub fn duration(&self) -> f64 {
        self.end
    }

    /// The waypoints in flight order (m).
    pub fn waypoints(&self) -> &[Vec3] {
        &self.waypoints
    }

    /// The vehicle state at time `t` (s).
    pub fn state(&self, t: f64) -> VehicleState {
        let (p, v, a) = self.nominal(t);
        let (wp, wv, wa) = self.wobble.eval(t);
        let (yaw, yaw_rate) = self.yaw(t);
        let acceleration = a + wa;
        let (roll, pitch) = tilt_for_acceleration(&acceleration, yaw, self.max_tilt);
        VehicleState {
            position: p + wp,
            velocity: v + wv,
            acceleration,
            roll,
            pitch,
            yaw,
            yaw_rate,
        }
    }

    /// `map_from_base` at time `t` (s).
    pub fn map_from_base(&self, t: f64) -> Iso3 {
        self.state(t).map_from_base()
    }

    /// Position of the base origin at `t` (m), cheaper than [`Trajectory::state`].
    pub fn position(&self, t: f64) -> Vec3 {
        self.nominal(t).0 + self.wobble.eval(t).0
    }

    /// An upper bound of the speed over the whole flight (m/s).
    pub fn speed_bound(&self) -> f64 {
        let cruise = self.moves.iter().map(|m| m.profile.v).fold(0.0, f64::max);
        cruise + self.wobble.speed_bound()
    }

    /// Position, velocity and acceleration of the waypoint path without the wobble.
    pub(crate) fn nominal(&self, t: f64) -> (Vec3, Vec3, Vec3) {
        let done = self.moves.partition_point(|m| m.end() <= t);
        let mut p = self.waypoints[done];
        let (mut v, mut a) = (Vec3::zeros(), Vec3::zeros());
        for m in self.moves[done..].iter().take_while(|m| m.start < t) {
            let (s, ds, dds) = m.profile.eval(t - m.start);
            p += m.dir * s;
            v += m.dir * ds;
            a += m.dir * dds;
        }
        (p, v, a)
    }

    /// Yaw (rad, wrapped) and yaw rate (rad/s) at `t`.
    fn yaw(&self, t: f64) -> (f64, f64) {
        let done = self.yaws.partition_point(|y| y.start + y.duration <= t);
        let mut yaw = self.yaw0 + self.yaws[..done].iter().map(|y| y.delta).sum::<f64>();
        let mut rate = 0.0;
        if let Some(y) = self.yaws.get(done).filter(|y| y.start < t) {
            let (m, dm, _) = min_jerk((t - y.start) / y.duration);
            yaw += y.delta * m;
            rate = y.delta * dm / y.duration;
        }
        (wrap_angle(yaw), rate)
    }
}

/// Roll and pitch (rad) that point the thrust along `acceleration + g·ẑ` for a vehicle at
/// `yaw`, each clamped to `±max_tilt`: with `f = Rz(−yaw)·(a + g ẑ)`, pitch = atan2(fx, fz),
/// roll = atan2(−fy, √(fx² + fz²)) (the body z axis of Rz·Ry·Rx is then along f).
pub fn tilt_for_acceleration(acceleration: &Vec3, yaw: f64, max_tilt: f64) -> (f64, f64) {
    let (s, c) = yaw.sin_cos();
    let a = acceleration;
    let fx = c * a.x + s * a.y;
    let fy = -s * a.x + c * a.y;
    let fz = GRAVITY + a.z;
    let pitch = fx.atan2(fz).clamp(-max_tilt, max_tilt);
    let roll = (-fy).atan2(fx.hypot(fz)).clamp(-max_tilt, max_tilt);
    (roll, pitch)
}

#[cfg(test)]
mod tests {
    use super::super::World;
    use super::*;

    #[test]
    fn tilt_points_thrust_along_acceleration() {
        let a = Vec3::new(1.2, -0.7, 0.3);
        for yaw in [0.0, 0.8, -2.5] {
            let (roll, pitch) = tilt_for_acceleration(&a, yaw, 1.0);
            let body_z = iso3_from_xyz_rpy(0.0, 0.0, 0.0, roll, pitch, yaw).rotation * Vec3::z();
            let f = (a + Vec3::new(0.0, 0.0, GRAVITY)).normalize();
            assert!((body_z - f).norm() < 1e-12, "yaw {yaw}");
        }
        // Accelerating forward pitches nose down (positive pitch); leftwards rolls negative.
        let (r, p) = tilt_for_acceleration(&Vec3::new(1.0, 0.0, 0.0), 0.0, 1.0);
        assert!(p > 0.0 && r.abs() < 1e-15);
        let (r, _) = tilt_for_acceleration(&Vec3::new(0.0, 1.0, 0.0), 0.0, 1.0);
        assert!(r < 0.0);
        let (_, p) = tilt_for_acceleration(&Vec3::new(9.0, 0.0, 0.0), 0.0, 15f64.to_radians());
        assert_eq!(p, 15f64.to_radians());
    }

    #[test]
    fn config_validation() {
        assert!(TrajectoryConfig::default().validate().is_ok());
        let bad = TrajectoryConfig {
            speed: (1.0, 0.5),
            ..Default::default()
        };
        assert!(bad.validate().is_err());
        let bad = TrajectoryConfig {
            clearance: f64::NAN,
            ..Default::default()
        };
        assert!(bad.validate().is_err());
        let w = World::by_name("corridor").unwrap();
        assert!(Trajectory::generate(&w, &TrajectoryConfig::default(), 0, -1.0).is_err());
    }
}
