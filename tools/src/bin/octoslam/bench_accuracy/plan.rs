//! What `bench-accuracy` flies: worlds × sensor settings × pilots × seeds, the methods each
//! world's flights are fed to, the seed sets (tuning and held-out, kept apart) and the quick
//! slice.
//!
//! Entry points: [`Plan::from_args`], [`Plan::jobs`], [`methods_for`], [`SensorSetting`].

use octoslam::config::{MapMode, MappingPolicy, SlamConfig};
use octoslam::{Error, Result};
use octoslam_tools::sim::{SensorModel, World};

use super::Args;
use crate::demo::trial::{method_tag, METHODS};
use crate::eval::with_path;
use crate::sim::{Pilot, Sensor};

/// Seeds to tune on: settings may be chosen by looking at these.
pub const TUNING_SEEDS: [u64; 5] = [1001, 1002, 1003, 1004, 1005];
/// Held-out seeds: the reported figures; never used to choose a setting.
pub const HELD_OUT_SEEDS: [u64; 5] = [2001, 2002, 2003, 2004, 2005];
/// The demo's worlds: every flight there is fed to all four methods.
pub const DEMO_WORLDS: [&str; 2] = ["corridor", "tilted_wall"];
/// Worlds of `--quick`.
pub const QUICK_WORLDS: [&str; 3] = ["tilted_wall", "long_hall", "mezzanine"];
/// Flight length of the full matrix and of `--quick` (s).
pub const DURATION_S: (f64, f64) = (60.0, 30.0);

/// The three laser settings of the matrix.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, clap::ValueEnum)]
pub enum SensorSetting {
    /// Hokuyo URG-04LX at its 10 Hz (240°, 5.6 m).
    #[value(name = "urg04lx-10hz")]
    Urg10,
    /// Hokuyo UTM-30LX read at 10 Hz: every 4th scan (270°, 30 m).
    #[value(name = "utm30lx-10hz")]
    Utm10,
    /// Hokuyo UTM-30LX at its 40 Hz.
    #[value(name = "utm30lx-40hz")]
    Utm40,
}

impl SensorSetting {
    /// Every setting.
    pub const ALL: [SensorSetting; 3] = [Self::Urg10, Self::Utm10, Self::Utm40];

    /// The command-line and file-name spelling.
    pub fn name(self) -> &'static str {
        match self {
            Self::Urg10 => "urg04lx-10hz",
            Self::Utm10 => "utm30lx-10hz",
            Self::Utm40 => "utm30lx-40hz",
        }
    }

    /// The laser and the scan rate kept (Hz).
    fn parts(self) -> (Sensor, f64) {
        match self {
            Self::Urg10 => (Sensor::Urg04lx, 10.0),
            Self::Utm10 => (Sensor::Utm30lx, 10.0),
            Self::Utm40 => (Sensor::Utm30lx, 40.0),
        }
    }

    /// Scans kept per second (Hz).
    pub fn rate_hz(self) -> f64 {
        self.parts().1
    }

    /// The simulator's model, as `octoslam sim --sensor … --scan-rate …` builds it.
    ///
    /// # Errors
    /// None in practice (the rates are the lasers' own or below).
    pub fn model(self) -> Result<SensorModel> {
        let (sensor, rate) = self.parts();
        sensor.model_at(Some(rate))
    }
}

/// One flight of the matrix.
#[derive(Debug, Clone, PartialEq)]
pub struct Job {
    /// World name.
    pub world: String,
    /// Laser setting.
    pub sensor: SensorSetting,
    /// Pilot.
    pub pilot: Pilot,
    /// Seed of the flight.
    pub seed: u64,
}

/// The whole run.
#[derive(Debug, Clone)]
pub struct Plan {
    /// Worlds, in table order.
    pub worlds: Vec<String>,
    /// Laser settings.
    pub sensors: Vec<SensorSetting>,
    /// Pilots.
    pub pilots: Vec<Pilot>,
    /// Seeds of every cell.
    pub seeds: Vec<u64>,
    /// `tuning`, `held-out` or `custom`.
    pub seed_set: &'static str,
    /// Flight length (s).
    pub duration_s: f64,
    /// The settings every run starts from (`--config`, else the defaults).
    pub config: SlamConfig,
    /// Method tags to keep (`--methods`, e.g. `3d_constant`); empty = all.
    pub methods: Vec<String>,
}

/// The methods every flight of `world` is fed to: 3D map with constant mapping and 2D map with
/// threshold mapping (hector_mapping's default), all four on the demo's worlds.
fn all_methods_for(world: &str) -> Vec<(MapMode, MappingPolicy)> {
    if DEMO_WORLDS.contains(&world) {
        METHODS.to_vec()
    } else {
        vec![
            (MapMode::TwoD, MappingPolicy::Threshold),
            (MapMode::ThreeD, MappingPolicy::Constant),
        ]
    }
}

/// `tuning`, `held-out` or a comma-separated list.
fn parse_seeds(text: &str) -> Result<(&'static str, Vec<u64>)> {
    match text {
        "tuning" => Ok(("tuning", TUNING_SEEDS.to_vec())),
        "held-out" => Ok(("held-out", HELD_OUT_SEEDS.to_vec())),
        list => {
            let seeds = list
                .split(',')
                .map(|s| s.trim().parse::<u64>())
                .collect::<std::result::Result<Vec<_>, _>>()
                .map_err(|_| {
                    Error::invalid(format!("--seeds {list:?}: tuning, held-out or a list"))
                })?;
            Ok(("custom", seeds))
        }
    }
}

impl Plan {
    /// The plan of the command line: the full matrix, or the quick slice with `--quick`, cut
    /// down by the filters.
    ///
    /// # Errors
    /// An unknown world, bad seeds, no flight left, or a bad duration.
    pub fn from_args(a: &Args) -> Result<Plan> {
        let quick = a.quick;
        let worlds: Vec<String> = match (&a.worlds[..], quick) {
            ([], false) => World::NAMES.iter().map(|s| s.to_string()).collect(),
            ([], true) => QUICK_WORLDS.iter().map(|s| s.to_string()).collect(),
            (list, _) => list.to_vec(),
        };
        if let Some(w) = worlds.iter().find(|w| !World::NAMES.contains(&w.as_str())) {
            let known = World::NAMES.join(", ");
            return Err(Error::invalid(format!(
                "unknown world {w:?}; choose from {known}"
            )));
        }
        let sensors = match (&a.sensors[..], quick) {
            ([], false) => SensorSetting::ALL.to_vec(),
            ([], true) => vec![SensorSetting::Urg10, SensorSetting::Utm10],
            (list, _) => list.to_vec(),
        };
        let pilots = match (&a.pilots[..], quick) {
            ([], false) => vec![Pilot::Gentle, Pilot::Normal, Pilot::Brisk],
            ([], true) => vec![Pilot::Normal, Pilot::Brisk],
            (list, _) => list.to_vec(),
        };
        let (seed_set, mut seeds) = parse_seeds(&a.seeds)?;
        let trials = a.trials.unwrap_or(if quick { 2 } else { seeds.len() });
        seeds.truncate(trials);
        let duration_s = a
            .duration
            .unwrap_or(if quick { DURATION_S.1 } else { DURATION_S.0 });
        if seeds.is_empty() || !(duration_s > 0.0 && duration_s <= 3600.0) {
            return Err(Error::invalid(
                "no seed to fly, or --duration not in (0, 3600] s",
            ));
        }
        let config = match &a.config {
            Some(path) => SlamConfig::load(path).map_err(with_path(path))?,
            None => SlamConfig::default(),
        };
        let known: Vec<String> = METHODS.iter().map(|&(m, p)| method_tag(m, p)).collect();
        if let Some(m) = a.methods.iter().find(|m| !known.contains(m)) {
            let known = known.join(", ");
            return Err(Error::invalid(format!(
                "unknown method {m:?}; choose from {known}"
            )));
        }
        Ok(Plan {
            worlds,
            sensors,
            pilots,
            seeds,
            seed_set,
            duration_s,
            config,
            methods: a.methods.clone(),
        })
    }

    /// The methods every flight of `world` is fed to ([`all_methods_for`]), kept to
    /// `--methods` when given.
    pub fn methods_for(&self, world: &str) -> Vec<(MapMode, MappingPolicy)> {
        all_methods_for(world)
            .into_iter()
            .filter(|&(m, p)| self.methods.is_empty() || self.methods.contains(&method_tag(m, p)))
            .collect()
    }

    /// Every flight, one laser setting after the other in [`SensorSetting::ALL`] order (the
    /// cheap URG-04LX first, so that an interrupted run leaves whole settings behind in
    /// `runs.partial.csv`), within a setting the worlds with four methods first.
    pub fn jobs(&self) -> Vec<Job> {
        let mut jobs = Vec::new();
        for world in &self.worlds {
            for &sensor in &self.sensors {
                for &pilot in &self.pilots {
                    for &seed in &self.seeds {
                        let world = world.clone();
                        jobs.push(Job {
                            world,
                            sensor,
                            pilot,
                            seed,
                        });
                    }
                }
            }
        }
        jobs.sort_by(|a, b| {
            let key = |j: &Job| (j.sensor, std::cmp::Reverse(self.scans(j)));
            key(a).cmp(&key(b))
        });
        jobs
    }

    /// Scans `job` feeds through the SLAM, all methods together.
    pub fn scans(&self, job: &Job) -> usize {
        let per_flight = (self.duration_s * job.sensor.rate_hz()).ceil() as usize;
        per_flight * self.methods_for(&job.world).len()
    }
}
