//! Three simulated pilots (docs/design.md §15.3) as [`TrajectoryConfig`] presets: a gentle one (≤ 0.5 m/s), the normal
//! one (≤ 1 m/s, [`TrajectoryConfig::default`], the demo's) and a brisk one (2–3 m/s, the
//! heading swinging up to ±1.5 rad off the direction of flight, ±0.7 m climbs between
//! waypoints, roll/pitch up to ±15° as the multirotor tilts to accelerate).
//!
//! Entry points: [`PilotStyle`], [`PilotStyle::trajectory_config`], [`PilotStyle::NAMES`].

use super::TrajectoryConfig;
use octoslam::{Error, Result};

/// How the simulated pilot flies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum PilotStyle {
    /// Slow and smooth: cruise 0.2–0.5 m/s, gentle accelerations and turns, frequent hovers.
    Gentle,
    /// The default pilot: cruise 0.3–1.0 m/s ([`TrajectoryConfig::default`]).
    Normal,
    /// Fast and aggressive: cruise 2–3 m/s, accelerations up to 2.6 m/s² (≈ 15° of tilt),
    /// long moves, quick turns, half the moves crabbing up to ±1.5 rad, ±0.7 m climbs.
    Brisk,
}

impl PilotStyle {
    /// Every pilot, slowest first.
    pub const ALL: [PilotStyle; 3] = [PilotStyle::Gentle, PilotStyle::Normal, PilotStyle::Brisk];

    /// Names accepted by [`PilotStyle::by_name`], in [`PilotStyle::ALL`] order.
    pub const NAMES: [&'static str; 3] = ["gentle", "normal", "brisk"];

    /// The pilot's name (`gentle`, `normal`, `brisk`).
    pub fn name(self) -> &'static str {
        match self {
            PilotStyle::Gentle => "gentle",
            PilotStyle::Normal => "normal",
            PilotStyle::Brisk => "brisk",
        }
    }

    /// The pilot called `name`.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] for an unknown name.
    pub fn by_name(name: &str) -> Result<PilotStyle> {
        PilotStyle::ALL
            .into_iter()
            .find(|p| p.name() == name)
            .ok_or_else(|| {
                Error::invalid(format!(
                    "unknown pilot {name:?} (known: {})",
                    PilotStyle::NAMES.join(", ")
                ))
            })
    }

    /// How this pilot flies. `Normal` is exactly [`TrajectoryConfig::default`], so flights with
    /// it are the same as before the presets existed.
    pub fn trajectory_config(self) -> TrajectoryConfig {
        let normal = TrajectoryConfig::default();
        match self {
            PilotStyle::Normal => normal,
            PilotStyle::Gentle => TrajectoryConfig {
                speed: (0.2, 0.5),
                accel: (0.4, 0.8),
                step: (1.0, 4.0),
                max_corner_accel: 1.2,
                yaw_rate: 0.5,
                pause_probability: 0.25,
                climb: 0.5,
                ..normal
            },
            PilotStyle::Brisk => TrajectoryConfig {
                speed: (2.0, 3.0),
                accel: (1.8, 2.6),
                step: (3.0, 9.0),
                max_corner_accel: 3.5,
                yaw_rate: 2.0,
                pause_probability: 0.05,
                pause_s: (0.5, 1.5),
                climb: 0.7,
                crab_probability: 0.5,
                crab: 1.5,
                ..normal
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::{Trajectory, World};

    #[test]
    fn names_round_trip_and_configs_validate() {
        for (p, name) in PilotStyle::ALL.into_iter().zip(PilotStyle::NAMES) {
            assert_eq!(PilotStyle::by_name(name).unwrap(), p);
            assert_eq!(p.name(), name);
            p.trajectory_config().validate().unwrap();
        }
        assert!(PilotStyle::by_name("reckless").is_err());
        assert_eq!(
            PilotStyle::Normal.trajectory_config(),
            TrajectoryConfig::default()
        );
    }

    /// (max speed, max |tilt|, max |yaw rate|, largest heading offset from the direction of
    /// flight while moving faster than 1 m/s) of a 60 s flight sampled every 10 ms.
    fn measure(world: &World, pilot: PilotStyle, seed: u64) -> (f64, f64, f64, f64) {
        let traj = Trajectory::generate(world, &pilot.trajectory_config(), seed, 60.0).unwrap();
        let (mut v_max, mut tilt, mut rate, mut crab) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
        for k in 0..=6000 {
            let s = traj.state(k as f64 * 0.01);
            let v = s.velocity.xy();
            v_max = v_max.max(s.velocity.norm());
            tilt = tilt.max(s.roll.abs()).max(s.pitch.abs());
            rate = rate.max(s.yaw_rate.abs());
            if v.norm() > 1.0 {
                let off = octoslam::math::wrap_angle(s.yaw - v.y.atan2(v.x));
                crab = crab.max(off.abs());
            }
        }
        (v_max, tilt, rate, crab)
    }

    #[test]
    fn every_pilot_flies_every_world() {
        for name in World::NAMES {
            let world = World::by_name(name).unwrap();
            for pilot in PilotStyle::ALL {
                let cfg = pilot.trajectory_config();
                for seed in [1001, 2001] {
                    let traj = Trajectory::generate(&world, &cfg, seed, 60.0);
                    assert!(traj.is_ok(), "{name}, {}, seed {seed}", pilot.name());
                }
            }
        }
    }

    #[test]
    fn gentle_is_slow_and_brisk_is_fast_tilted_and_swings() {
        let world = World::by_name("long_hall").unwrap();
        for seed in [1, 2] {
            let (v, tilt, _, _) = measure(&world, PilotStyle::Gentle, seed);
            assert!(v <= 0.6, "gentle seed {seed}: {v:.2} m/s");
            assert!(
                tilt < 8f64.to_radians(),
                "gentle seed {seed}: tilt {tilt:.3}"
            );
            let (v, tilt, rate, crab) = measure(&world, PilotStyle::Brisk, seed);
            let msg =
                format!("brisk seed {seed}: v {v:.2} tilt {tilt:.3} rate {rate:.2} crab {crab:.2}");
            assert!((2.0..=3.3).contains(&v), "{msg}");
            assert!(
                tilt > 12f64.to_radians() && tilt <= 15f64.to_radians() + 1e-12,
                "{msg}"
            );
            assert!(rate > 1.5 && crab > 0.8, "{msg}");
        }
    }
}
