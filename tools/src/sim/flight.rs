//! A whole simulated flight: world + trajectory + laser, IMU and altimeter readings + ground
//! truth, as the SLAM consumes them (the paper records each trial's sensor readings and feeds
//! them to every method).
//!
//! Entry points: [`simulate`] (world by name), [`simulate_in`] (a given world), [`SimConfig`],
//! [`Flight`].

use super::altimeter::AltimeterModel;
use super::imu::ImuModel;
use super::laser::{LaserModel, SensorModel};
use super::seeding::{self, Stream};
use super::trajectory::{Trajectory, TrajectoryConfig};
use super::World;
use octoslam::math::Iso3;
use octoslam::scan::{Altitude, Attitude, LaserScan, MotionPrior};
use octoslam::{Error, Result};
use rand::Rng;
use rayon::prelude::*;

/// Everything that defines a simulated flight; equal configs give identical flights.
#[derive(Debug, Clone, PartialEq)]
pub struct SimConfig {
    /// World name ([`World::NAMES`]).
    pub world: String,
    /// Seed of every random choice (trajectory, noise, clock offsets).
    pub seed: u64,
    /// The laser.
    pub sensor: SensorModel,
    /// Length of the recording (s).
    pub duration_s: f64,
    /// Laser mounting (REP 105 `base_link → laser`); identity by default.
    pub base_from_laser: Iso3,
    /// How the pilot flies.
    pub trajectory: TrajectoryConfig,
    /// The IMU.
    pub imu: ImuModel,
    /// The altimeter.
    pub altimeter: AltimeterModel,
    /// Give the IMU and altimeter clocks a random phase against the laser's, so that their
    /// stamps do not coincide with scan stamps (as on a real vehicle).
    pub async_clocks: bool,
}

impl Default for SimConfig {
    fn default() -> Self {
        SimConfig {
            world: "corridor".to_string(),
            seed: 0,
            sensor: SensorModel::Urg04lx,
            duration_s: 60.0,
            base_from_laser: Iso3::identity(),
            trajectory: TrajectoryConfig::default(),
            imu: ImuModel::default(),
            altimeter: AltimeterModel::default(),
            async_clocks: true,
        }
    }
}

impl SimConfig {
    /// Checks every part of the config (the world name is checked by [`simulate`]).
    ///
    /// # Errors
    /// [`Error::Config`] naming the bad part.
    pub fn validate(&self) -> Result<()> {
        if !(self.duration_s.is_finite() && (0.0..=86_400.0).contains(&self.duration_s)) {
            return Err(Error::Config(format!("duration_s = {}", self.duration_s)));
        }
        let t = &self.base_from_laser;
        if !t
            .translation
            .vector
            .iter()
            .chain(t.rotation.coords.iter())
            .all(|v| v.is_finite())
        {
            return Err(Error::Config("base_from_laser is not finite".into()));
        }
        self.sensor.model().validate()?;
        self.trajectory.validate()?;
        self.imu.validate()?;
        self.altimeter.validate()
    }
}

/// A recorded flight: sensor streams in stamp order plus the ground truth.
#[derive(Debug, Clone)]
pub struct Flight {
    /// The world flown in.
    pub world: String,
    /// The laser's parameters.
    pub laser: LaserModel,
    /// Scans at `k / rate_hz`, k = 0, 1, … below the duration.
    pub scans: Vec<LaserScan>,
    /// IMU readings (roll, pitch, yaw rate) at the IMU rate.
    pub attitudes: Vec<Attitude>,
    /// Altimeter readings ([`octoslam::scan::AltitudeKind::DownwardRange`]) at its rate.
    pub altitudes: Vec<Altitude>,
    /// True `map_from_base` at each scan stamp: `(stamp, map_from_base)`.
    pub ground_truth: Vec<(f64, Iso3)>,
    /// The laser mounting used.
    pub base_from_laser: Iso3,
    /// Per scan: the mean measured yaw rate (IMU) over the scan period ending at its stamp,
    /// as [`MotionPrior::YawRate`].
    pub motion_priors: Vec<MotionPrior>,
    /// The true trajectory, to evaluate the ground truth at any time.
    pub trajectory: Trajectory,
}

/// Simulates a flight in the built-in world `config.world`.
///
/// # Errors
/// [`Error::InvalidArgument`] for an unknown world, [`Error::Config`] for a bad config or when
/// no collision-free trajectory is found.
pub fn simulate(config: &SimConfig) -> Result<Flight> {
    let world = World::by_name(&config.world)?;
    simulate_in(&world, config)
}

/// Simulates a flight in `world` (`config.world` is ignored; the flight carries `world`'s name).
///
/// # Errors
/// As [`simulate`].
pub fn simulate_in(world: &World, config: &SimConfig) -> Result<Flight> {
    config.validate()?;
    let seed = config.seed;
    let trajectory = Trajectory::generate(world, &config.trajectory, seed, config.duration_s)?;
    let laser = config.sensor.model();
    let (imu_phase, alt_phase) = clock_phases(config);
    let duration = config.duration_s;
    let mut imu_rng = seeding::rng(seed, Stream::Imu, 0);
    let attitudes = config
        .imu
        .simulate(&trajectory, imu_phase, duration, &mut imu_rng);
    let mut alt_rng = seeding::rng(seed, Stream::Altimeter, 0);
    let altitudes =
        config
            .altimeter
            .simulate(world, &trajectory, alt_phase, duration, &mut alt_rng);
    let count = (duration * laser.rate_hz).ceil() as usize;
    let stamps: Vec<f64> = (0..count).map(|k| k as f64 / laser.rate_hz).collect();
    let ground_truth: Vec<(f64, Iso3)> = stamps
        .iter()
        .map(|&t| (t, trajectory.map_from_base(t)))
        .collect();
    let scans = ground_truth
        .par_iter()
        .enumerate()
        .map(|(k, (t, map_from_base))| {
            let mut rng = seeding::rng(seed, Stream::Laser, k as u64);
            laser.scan(
                world,
                &(map_from_base * config.base_from_laser),
                *t,
                &mut rng,
            )
        })
        .collect();
    let motion_priors = stamps
        .iter()
        .map(|&t| mean_yaw_rate(&attitudes, t - 1.0 / laser.rate_hz, t))
        .collect();
    Ok(Flight {
        world: world.name().to_string(),
        laser,
        scans,
        attitudes,
        altitudes,
        ground_truth,
        base_from_laser: config.base_from_laser,
        motion_priors,
        trajectory,
    })
}

/// Start times (s) of the IMU and altimeter clocks: random within one period, or 0.
fn clock_phases(config: &SimConfig) -> (f64, f64) {
    if !config.async_clocks {
        return (0.0, 0.0);
    }
    let mut rng = seeding::rng(config.seed, Stream::Timing, 0);
    (
        rng.random::<f64>() / config.imu.rate_hz,
        rng.random::<f64>() / config.altimeter.rate_hz,
    )
}

/// The mean measured yaw rate over `(t0, t1]`, or the reading nearest to `t1` if none falls in.
fn mean_yaw_rate(attitudes: &[Attitude], t0: f64, t1: f64) -> MotionPrior {
    let lo = attitudes.partition_point(|a| a.stamp <= t0);
    let hi = attitudes.partition_point(|a| a.stamp <= t1);
    let rates: Vec<f64> = attitudes[lo..hi]
        .iter()
        .filter_map(|a| a.yaw_rate)
        .collect();
    if !rates.is_empty() {
        return MotionPrior::YawRate(rates.iter().sum::<f64>() / rates.len() as f64);
    }
    let nearest = attitudes
        .iter()
        .skip(hi.saturating_sub(1))
        .take(2)
        .min_by(|a, b| (a.stamp - t1).abs().total_cmp(&(b.stamp - t1).abs()));
    MotionPrior::YawRate(nearest.and_then(|a| a.yaw_rate).unwrap_or(0.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn short(world: &str, seed: u64, sensor: SensorModel) -> SimConfig {
        SimConfig {
            world: world.into(),
            seed,
            sensor,
            duration_s: 3.0,
            ..Default::default()
        }
    }

    #[test]
    fn utm_scan_in_the_corridor() {
        let f = simulate(&short("corridor", 1, SensorModel::Utm30lx)).unwrap();
        assert_eq!(f.scans.len(), 120);
        assert_eq!((f.ground_truth.len(), f.motion_priors.len()), (120, 120));
        let s = &f.scans[37];
        assert_eq!(s.ranges.len(), 1081);
        assert!((s.stamp - 37.0 / 40.0).abs() < 1e-12 && s.intensities.is_empty());
        assert!((s.angle_min + 135f64.to_radians()).abs() < 1e-12);
        assert!((s.angle_increment - 0.25f64.to_radians()).abs() < 1e-12);
        let valid = s.ranges.iter().filter(|r| r.is_finite()).count();
        assert!(valid > 900, "most beams hit the corridor: {valid}");
        for r in &s.ranges {
            assert!(
                r.is_infinite() || (0.1..=30.0).contains(&(*r as f64)),
                "{r}"
            );
        }
    }

    #[test]
    fn same_seed_same_flight_other_seed_other_flight() {
        let a = simulate(&short("tilted_wall", 3, SensorModel::Urg04lx)).unwrap();
        let b = simulate(&short("tilted_wall", 3, SensorModel::Urg04lx)).unwrap();
        let c = simulate(&short("tilted_wall", 4, SensorModel::Urg04lx)).unwrap();
        assert_eq!(a.scans, b.scans);
        assert_eq!((&a.attitudes, &a.altitudes), (&b.attitudes, &b.altitudes));
        assert_eq!(a.ground_truth, b.ground_truth);
        assert_eq!(a.motion_priors, b.motion_priors);
        assert_ne!(a.scans, c.scans);
        assert_ne!(a.ground_truth, c.ground_truth);
        assert_ne!(a.attitudes, c.attitudes);
    }

    #[test]
    fn streams_have_their_rates_and_stay_consistent() {
        let f = simulate(&short("warehouse", 2, SensorModel::Urg04lx)).unwrap();
        assert_eq!(f.scans.len(), 30);
        assert_eq!(f.attitudes.len(), 150);
        assert_eq!(f.altitudes.len(), 60);
        assert!(
            f.attitudes[0].stamp > 0.0 && f.attitudes[0].stamp < 0.02,
            "async IMU clock"
        );
        for (k, (t, pose)) in f.ground_truth.iter().enumerate() {
            assert_eq!(*t, f.scans[k].stamp);
            let alt = f
                .altitudes
                .iter()
                .min_by(|a, b| (a.stamp - t).abs().total_cmp(&(b.stamp - t).abs()))
                .unwrap();
            let z = pose.translation.vector.z;
            assert!(
                alt.value >= z - 0.05 && alt.value < z * 1.1 + 0.05,
                "{} vs z {z}",
                alt.value
            );
        }
        let MotionPrior::YawRate(w) = f.motion_priors[10] else {
            panic!("yaw-rate prior")
        };
        assert!((w - f.trajectory.state(0.95).yaw_rate).abs() < 0.05);
    }

    #[test]
    fn bad_configs_are_rejected() {
        assert!(simulate(&SimConfig {
            world: "moon".into(),
            ..Default::default()
        })
        .is_err());
        assert!(simulate(&SimConfig {
            duration_s: f64::NAN,
            ..Default::default()
        })
        .is_err());
        let bad = LaserModel {
            range_max: 0.0,
            ..LaserModel::urg_04lx()
        };
        assert!(simulate(&SimConfig {
            sensor: SensorModel::Custom(bad),
            ..Default::default()
        })
        .is_err());
    }
}
