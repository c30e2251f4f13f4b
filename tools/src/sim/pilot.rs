//! The simulated pilot: turns exploration waypoints into a [`Trajectory`] — straight moves that
//! blend through corners where that stays clear and gentle, stops with hovers and look-around
//! turns, yaw turns towards the direction of flight — and certifies the result's clearance.
//!
//! Entry point: [`fly`].

use super::planner::{Explorer, PlannerLimits};
use super::profile::SpeedProfile;
use super::seeding::{self, Stream};
use super::trajectory::{Move, Trajectory, TrajectoryConfig, YawMove};
use super::wobble::Wobble;
use super::World;
use octoslam::math::{wrap_angle, Vec3};
use octoslam::{Error, Result};
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use std::f64::consts::PI;

/// Planning attempts (each with its own random stream) before giving up.
const ATTEMPTS: u64 = 4;
/// Extra margin of waypoints and segments over the guaranteed clearance (m).
const WAYPOINT_MARGIN: f64 = 0.1;
const SEGMENT_MARGIN: f64 = 0.08;
/// The yaw turn towards a new heading starts this long before the move (s).
const TURN_LEAD_S: f64 = 0.5;

impl Trajectory {
    /// Plans a flight of at least `duration_s` in `world`, deterministic in `seed`, that keeps
    /// `config.clearance` from all geometry at all times (checked before returning).
    ///
    /// # Errors
    /// [`Error::Config`] for a bad config or duration, or when no collision-free flight is found.
    pub fn generate(
        world: &World,
        config: &TrajectoryConfig,
        seed: u64,
        duration_s: f64,
    ) -> Result<Trajectory> {
        config.validate()?;
        if !(duration_s.is_finite() && (0.0..=86_400.0).contains(&duration_s)) {
            return Err(Error::Config(format!("flight duration {duration_s} s")));
        }
        fly(world, config, seed, duration_s)
    }
}

/// Plans a flight of at least `duration_s`; see [`Trajectory::generate`].
fn fly(world: &World, cfg: &TrajectoryConfig, seed: u64, duration_s: f64) -> Result<Trajectory> {
    for attempt in 0..ATTEMPTS {
        let mut rng = seeding::rng(seed, Stream::Trajectory, attempt);
        let traj = Pilot::new(world, cfg, &mut rng)?.fly(duration_s);
        let end = traj.duration() + 1.0;
        let clear = path_is_clear(
            world,
            |t| traj.position(t),
            (0.0, end),
            traj.speed_bound(),
            cfg.clearance + 2e-3,
        );
        if clear {
            return Ok(traj);
        }
    }
    Err(Error::Config(format!(
        "world {}: no collision-free flight found (seed {seed})",
        world.name()
    )))
}

/// Whether `path(t)` keeps `clearance` (m) from the geometry for `t ∈ span`, given that its
/// speed never exceeds `speed_bound` (m/s): sphere tracing in time with 1 ms minimum steps.
pub(crate) fn path_is_clear(
    world: &World,
    path: impl Fn(f64) -> Vec3,
    span: (f64, f64),
    speed_bound: f64,
    clearance: f64,
) -> bool {
    let mut t = span.0;
    loop {
        let d = world.clearance(&path(t), clearance + 1.0);
        if d < clearance {
            return false;
        }
        if t >= span.1 {
            return true;
        }
        t = (t + ((d - clearance) / speed_bound.max(1e-6)).max(1e-3)).min(span.1);
    }
}

struct Pilot<'a> {
    world: &'a World,
    cfg: &'a TrajectoryConfig,
    rng: &'a mut ChaCha8Rng,
    explorer: Explorer<'a>,
    wobble: Wobble,
    /// Clearance the nominal path must keep so that path + wobble keeps `cfg.clearance`.
    nominal_clearance: f64,
    z_range: (f64, f64),
    moves: Vec<Move>,
    waypoints: Vec<Vec3>,
    yaws: Vec<YawMove>,
    yaw0: f64,
    yaw_target: f64,
    /// When the last yaw turn ends (s).
    yaw_free_at: f64,
    /// Earliest start of a move from rest (s): end of the last move plus any hover.
    rest_at: f64,
    can_blend: bool,
}

impl<'a> Pilot<'a> {
    fn new(
        world: &'a World,
        cfg: &'a TrajectoryConfig,
        rng: &'a mut ChaCha8Rng,
    ) -> Result<Pilot<'a>> {
        let wobble = Wobble::new(cfg.wobble, rng);
        let nominal_clearance = cfg.clearance + wobble.offset_bound();
        let (b, wz) = (world.bounds(), wobble.vertical_bound());
        let z_range = (
            cfg.altitude.0.max(b.min.z) + wz,
            cfg.altitude.1.min(b.max.z) - wz,
        );
        if z_range.0 > z_range.1 {
            return Err(Error::Config(format!(
                "world {}: altitude range {:?} is empty",
                world.name(),
                cfg.altitude
            )));
        }
        let limits = PlannerLimits {
            waypoint_clearance: nominal_clearance + WAYPOINT_MARGIN,
            segment_clearance: nominal_clearance + SEGMENT_MARGIN,
            step: cfg.step,
            z: z_range,
            climb: cfg.climb,
        };
        let explorer = Explorer::new(world, limits, rng)?;
        let yaw0 = rng.random_range(-PI..PI);
        let waypoints = vec![explorer.current()];
        Ok(Pilot {
            world,
            cfg,
            rng,
            explorer,
            wobble,
            nominal_clearance,
            z_range,
            moves: Vec::new(),
            waypoints,
            yaws: Vec::new(),
            yaw0,
            yaw_target: yaw0,
            yaw_free_at: 0.0,
            rest_at: 0.0,
            can_blend: false,
        })
    }

    /// Flies waypoint to waypoint until the moves last `duration_s`.
    fn fly(mut self, duration_s: f64) -> Trajectory {
        while self.rest_at < duration_s {
            let from = self.explorer.current();
            let d = self.explorer.next(self.rng) - from;
            let len = d.norm();
            if len < 0.05 {
                // Stuck (no clear candidate and nowhere to go back to): hover, always for a while.
                self.hover();
                self.rest_at += 0.5;
                continue;
            }
            let v = self.rng.random_range(self.cfg.speed.0..=self.cfg.speed.1);
            let a = self.rng.random_range(self.cfg.accel.0..=self.cfg.accel.1);
            let blended = if self.can_blend {
                self.try_blend(d / len, len, v, a)
            } else {
                None
            };
            let mv = blended.unwrap_or(Move {
                start: self.rest_at,
                dir: d / len,
                profile: SpeedProfile::from_rest(len, v, a),
            });
            self.turn_towards(&d, mv.start);
            self.rest_at = mv.end();
            self.moves.push(mv);
            self.waypoints.push(from + d);
            self.can_blend = true;
            if self.rng.random::<f64>() < self.cfg.pause_probability {
                self.hover();
            }
        }
        Trajectory {
            moves: self.moves,
            waypoints: self.waypoints,
            yaws: self.yaws,
            yaw0: self.yaw0,
            wobble: self.wobble,
            max_tilt: self.cfg.max_tilt,
            end: self.rest_at,
        }
    }

    /// Hovers at the current waypoint for a while, sometimes looking around.
    fn hover(&mut self) {
        let start = self.rest_at;
        self.rest_at += self
            .rng
            .random_range(self.cfg.pause_s.0..=self.cfg.pause_s.1);
        self.can_blend = false;
        if self.rng.random::<f64>() < 0.5 {
            let look = self.rng.random_range(0.8..2.0)
                * if self.rng.random::<bool>() { 1.0 } else { -1.0 };
            self.turn_to(self.yaw_target + look, start);
        }
    }

    /// Yaw towards the horizontal direction of `d` (sometimes a little off, as pilots crab).
    fn turn_towards(&mut self, d: &Vec3, move_start: f64) {
        if d.x.hypot(d.y) < 0.5 {
            return;
        }
        let crab = if self.rng.random::<f64>() < self.cfg.crab_probability {
            self.rng.random_range(-self.cfg.crab..self.cfg.crab)
        } else {
            0.0
        };
        self.turn_to(d.y.atan2(d.x) + crab, (move_start - TURN_LEAD_S).max(0.0));
    }

    /// Schedules a minimum-jerk turn to `target` (rad) starting at `start` or when the previous
    /// turn ends.
    fn turn_to(&mut self, target: f64, start: f64) {
        let delta = wrap_angle(target - self.yaw_target);
        if delta.abs() < 0.03 {
            return;
        }
        let start = start.max(self.yaw_free_at);
        let duration = (1.875 * delta.abs() / self.cfg.yaw_rate).max(1.0);
        self.yaws.push(YawMove {
            start,
            duration,
            delta,
        });
        self.yaw_target += delta;
        self.yaw_free_at = start + duration;
    }

    /// The next move starting within the last one's ramp down, if the corner's acceleration,
    /// altitude and clearance stay within limits.
    fn try_blend(&self, dir: Vec3, len: f64, v: f64, a: f64) -> Option<Move> {
        let prev = *self.moves.last()?;
        let t_blend = prev.profile.t_down;
        let profile = SpeedProfile::continuing(len, v, t_blend, a);
        let dv = dir * profile.v - prev.dir * prev.profile.v;
        if 1.5 * dv.norm() / t_blend > self.cfg.max_corner_accel {
            return None;
        }
        let next = Move {
            start: prev.end() - t_blend,
            dir,
            profile,
        };
        let corner = *self.waypoints.last()?;
        let path = |t: f64| {
            let remaining = prev.profile.len - prev.profile.eval(t - prev.start).0;
            corner - prev.dir * remaining + dir * profile.eval(t - next.start).0
        };
        let span = (next.start, prev.end());
        let z_ok = (0..=32).all(|k| {
            let z = path(span.0 + (span.1 - span.0) * k as f64 / 32.0).z;
            z >= self.z_range.0 && z <= self.z_range.1
        });
        let speed = prev.profile.v.max(profile.v);
        let clear =
            z_ok && path_is_clear(self.world, path, span, speed, self.nominal_clearance + 0.01);
        clear.then_some(next)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Samples a 60 s flight every 10 ms and returns (min clearance, z range, max speed,
    /// mean horizontal speed, max |tilt|, total |yaw change|).
    fn fly_and_measure(world: &World, seed: u64) -> (f64, (f64, f64), f64, f64, f64, f64) {
        let cfg = TrajectoryConfig::default();
        let traj = Trajectory::generate(world, &cfg, seed, 60.0).unwrap();
        assert!(traj.duration() >= 60.0);
        let (mut min_d, mut z, mut v_max, mut v_sum, mut tilt, mut turned) =
            (f64::MAX, (f64::MAX, 0.0f64), 0.0f64, 0.0, 0.0f64, 0.0);
        let mut last_yaw = traj.state(0.0).yaw;
        let n = 6000;
        for k in 0..=n {
            let s = traj.state(k as f64 * 0.01);
            min_d = min_d.min(world.distance(&s.position));
            z = (z.0.min(s.position.z), z.1.max(s.position.z));
            v_max = v_max.max(s.velocity.norm());
            v_sum += s.velocity.xy().norm();
            tilt = tilt.max(s.roll.abs()).max(s.pitch.abs());
            turned += wrap_angle(s.yaw - last_yaw).abs();
            last_yaw = s.yaw;
        }
        (min_d, z, v_max, v_sum / n as f64, tilt, turned)
    }

    #[test]
    fn every_world_keeps_clearance_for_a_minute() {
        for name in World::NAMES {
            let world = World::by_name(name).unwrap();
            for seed in [1, 2, 3] {
                let (d, z, v_max, v_mean, tilt, turned) = fly_and_measure(&world, seed);
                let tilt_deg = tilt.to_degrees();
                let msg = format!(
                    "{name} seed {seed}: d {d:.3} z {z:.2?} v {v_max:.2}/{v_mean:.2} \
                     tilt {tilt_deg:.1}° yaw {turned:.1}"
                );
                assert!(d >= 0.3, "{msg}");
                assert!(z.0 >= 0.5 && z.1 <= 2.5, "{msg}");
                assert!(v_max <= 1.3 && (0.15..=1.0).contains(&v_mean), "{msg}");
                assert!(
                    tilt <= 15f64.to_radians() + 1e-12 && tilt > 2f64.to_radians(),
                    "{msg}"
                );
                assert!(turned > 1.0, "{msg}");
            }
        }
    }

    #[test]
    fn flights_climb_and_descend_and_are_deterministic() {
        let world = World::by_name("corridor").unwrap();
        let cfg = TrajectoryConfig::default();
        let a = Trajectory::generate(&world, &cfg, 5, 60.0).unwrap();
        let b = Trajectory::generate(&world, &cfg, 5, 60.0).unwrap();
        let c = Trajectory::generate(&world, &cfg, 6, 60.0).unwrap();
        assert_eq!(a.state(17.3), b.state(17.3));
        assert_ne!(a.state(17.3).position, c.state(17.3).position);
        let zs: Vec<f64> = (0..600).map(|k| a.position(k as f64 * 0.1).z).collect();
        let (lo, hi) = zs
            .iter()
            .fold((f64::MAX, f64::MIN), |(l, h), z| (l.min(*z), h.max(*z)));
        assert!(hi - lo > 0.5, "altitude varies: {lo:.2}..{hi:.2}");
    }

    #[test]
    fn path_check_finds_a_collision() {
        let w = World::by_name("corridor").unwrap();
        // Straight across the corridor into the left wall at 1 m/s.
        let into_wall = |t: f64| Vec3::new(5.0, t, 1.5);
        assert!(!path_is_clear(&w, into_wall, (0.0, 2.0), 1.0, 0.3));
        assert!(path_is_clear(&w, into_wall, (0.0, 0.9), 1.0, 0.3));
    }
}
