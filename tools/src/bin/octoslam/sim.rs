//! `octoslam sim --world NAME --seed N [--sensor urg04lx|utm30lx] [--scan-rate HZ] [--duration S]
//! [--pilot gentle|normal|brisk] [--start-time S] [--truth-map F.bt] --out F.bag` — simulates a flight through a built-in world and records it as a ROS 1 bag,
//! stamped from `--start-time` (default 1 s): the scan on `/scan` (frame `laser`), the IMU on
//! `/imu`, the ultrasonic altitude on `/altitude` (frame `base_link`), the true pose on
//! `/ground_truth` (`geometry_msgs/PoseStamped` in `map`) and the laser mounting on `/tf_static`;
//! `--truth-map` also writes the world's true surfaces as an OctoMap tree, the prior map of a
//! localization run (`run --map-in F.bt --mapping off`).

use std::path::PathBuf;

use octoslam::config::MapConfig;
use octoslam::{Error, Result};
use octoslam_tools::io::{parse_bytes, write_atomic, write_sensor_log, write_tum_file, Outputs};
use octoslam_tools::io::{BagTopics, SensorLog, StampedPose};
use octoslam_tools::sim::{
    simulate, truth_octree, Flight, PilotStyle, SensorModel, SimConfig, World,
};

use crate::eval::with_path;

/// The laser models on the command line.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Sensor {
    /// Hokuyo URG-04LX: 240°, 683 beams, 5.6 m, 10 Hz (the paper's UAV).
    Urg04lx,
    /// Hokuyo UTM-30LX: 270°, 1081 beams, 30 m, 40 Hz.
    Utm30lx,
}

impl Sensor {
    /// The spelling on the command line.
    pub fn cli_name(self) -> &'static str {
        match self {
            Sensor::Urg04lx => "urg04lx",
            Sensor::Utm30lx => "utm30lx",
        }
    }

    /// The simulator's model.
    pub fn model(self) -> SensorModel {
        match self {
            Sensor::Urg04lx => SensorModel::Urg04lx,
            Sensor::Utm30lx => SensorModel::Utm30lx,
        }
    }

    /// The model read at `rate_hz` scans per second instead of its own rate, as a driver that
    /// keeps every n-th scan does (urg_node's `skip`); `None` = the model's rate.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] unless `0 < rate_hz ≤` the model's own rate.
    pub fn model_at(self, rate_hz: Option<f64>) -> Result<SensorModel> {
        let Some(rate) = rate_hz else {
            return Ok(self.model());
        };
        let mut laser = self.model().model();
        if !(rate > 0.0 && rate <= laser.rate_hz) {
            return Err(Error::invalid(format!(
                "--scan-rate {rate} Hz: the {} scans at most {} Hz",
                self.cli_name(),
                laser.rate_hz
            )));
        }
        laser.rate_hz = rate;
        Ok(SensorModel::Custom(laser))
    }
}

/// The simulated pilots on the command line.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Pilot {
    /// Cruise 0.2–0.5 m/s, gentle turns, frequent hovers.
    Gentle,
    /// Cruise 0.3–1.0 m/s (the demo's pilot).
    Normal,
    /// Cruise 2–3 m/s, heading swings up to ±1.5 rad, ±0.7 m climbs, tilts up to ±15°.
    Brisk,
}

impl Pilot {
    /// The simulator's pilot.
    pub fn style(self) -> PilotStyle {
        match self {
            Pilot::Gentle => PilotStyle::Gentle,
            Pilot::Normal => PilotStyle::Normal,
            Pilot::Brisk => PilotStyle::Brisk,
        }
    }
}

/// Arguments of `octoslam sim`.
#[derive(clap::Args)]
pub struct Args {
    /// World: corridor, tilted_wall, office, atrium, warehouse, long_hall or mezzanine.
    #[arg(long)]
    world: String,
    /// How the simulated pilot flies.
    #[arg(long, value_enum, default_value_t = Pilot::Normal)]
    pilot: Pilot,
    /// Seed of the trajectory and of all sensor noise.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Laser model.
    #[arg(long, value_enum, default_value_t = Sensor::Urg04lx)]
    sensor: Sensor,
    /// Scans kept per second (Hz), at most the laser's own rate (the driver skips the rest);
    /// default: every scan.
    #[arg(long)]
    scan_rate: Option<f64>,
    /// Length of the flight (s).
    #[arg(long, default_value_t = 60.0)]
    duration: f64,
    /// Output bag.
    #[arg(long)]
    out: PathBuf,
    /// Stamp of the flight's start (s). Not 0: ROS reads time 0 as "unset" (Debian's `rosbag
    /// play` drops messages recorded at 0, among them the only `/tf_static`).
    #[arg(long, default_value_t = 1.0, value_parser = start_time)]
    start_time: f64,
    /// Also write the ground truth as a TUM trajectory (for `octoslam eval`).
    #[arg(long, value_name = "F.tum")]
    ground_truth_tum: Option<PathBuf>,
    /// Also write the world's true surfaces as an octree (`.bt` or `.ot`): every voxel a
    /// surface passes through occupied at the clamping maximum, free space unknown.
    #[arg(long, value_name = "F.bt")]
    truth_map: Option<PathBuf>,
    /// Voxel edge of `--truth-map` (m); the localizing run's `map_resolution` must match.
    #[arg(long, default_value_t = 0.05)]
    truth_resolution: f64,
    /// Most bytes the flight's scans may take in memory (e.g. 512M, 4G).
    #[arg(long, default_value = "2G", value_parser = parse_bytes)]
    max_memory: u64,
}

/// Bytes the scans of `flights` flights of `duration_s` take (ranges and a fixed part per
/// scan), to be refused before simulating beyond the memory budget.
///
/// # Errors
/// [`Error::InvalidArgument`] when they exceed `max_memory`.
pub fn check_flight_memory(
    sensor: &SensorModel,
    duration_s: f64,
    flights: u64,
    max_memory: u64,
) -> Result<()> {
    if !(duration_s.is_finite() && duration_s >= 0.0) {
        return Ok(()); // the simulator's own check names the bad duration
    }
    let laser = sensor.model();
    let scans = (duration_s.max(0.0) * laser.rate_hz).ceil();
    let per_scan = (laser.beams * 4 + 256) as f64;
    let bytes = flights as f64 * scans * per_scan;
    if bytes.is_nan() || bytes > max_memory as f64 {
        return Err(Error::invalid(format!(
            "{flights} flight(s) of {duration_s} s hold about {:.0} MB of scans, over the memory \
             budget of {:.0} MB (--max-memory)",
            bytes / 1e6,
            max_memory as f64 / 1e6
        )));
    }
    Ok(())
}

/// `--start-time`: a finite stamp > 0.
fn start_time(text: &str) -> std::result::Result<f64, String> {
    match text.parse::<f64>() {
        Ok(t) if t.is_finite() && t > 0.0 => Ok(t),
        _ => Err(format!("{text:?} is not a stamp > 0 (s)")),
    }
}

/// The topics `sim` writes and `run` reads by default.
pub fn sim_topics() -> BagTopics {
    BagTopics {
        scan: "/scan".into(),
        imu: Some("/imu".into()),
        altitude: Some("/altitude".into()),
        odometry: None,
        ground_truth: Some("/ground_truth".into()),
        base_frame: "base_link".into(),
    }
}

/// A flight's streams as a [`SensorLog`] (ground truth at the scan stamps).
pub fn flight_to_log(flight: &Flight) -> SensorLog {
    SensorLog {
        scans: flight.scans.clone(),
        attitudes: flight.attitudes.clone(),
        altitudes: flight.altitudes.clone(),
        odometry: Vec::new(),
        ground_truth: ground_truth(flight),
        base_from_laser: Some(flight.base_from_laser),
        laser_frame: "laser".into(),
        notes: Vec::new(),
    }
}

/// The true `map_from_base` at every scan stamp.
pub fn ground_truth(flight: &Flight) -> Vec<StampedPose> {
    flight
        .ground_truth
        .iter()
        .map(|(t, pose)| StampedPose::new(*t, *pose))
        .collect()
}

/// Horizontal path length of the ground truth (m).
pub fn path_length(flight: &Flight) -> f64 {
    flight
        .ground_truth
        .windows(2)
        .map(|w| {
            (w[1].1.translation.vector - w[0].1.translation.vector)
                .xy()
                .norm()
        })
        .sum()
}

/// Writes the world's true surfaces at `resolution` to `path` (`.bt` maximum likelihood, or
/// `.ot` with log-odds), atomically.
fn write_truth_map(world: &str, resolution: f64, path: &std::path::Path) -> Result<()> {
    let world = World::by_name(world)?;
    let mut tree = truth_octree(&world, resolution, &MapConfig::default())?;
    let ot = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("ot"));
    let bytes = if ot { tree.write_ot() } else { tree.write_bt() };
    write_atomic(path, |w| Ok(std::io::Write::write_all(w, &bytes)?)).map_err(with_path(path))?;
    println!(
        "{}: true surfaces of {}, {} nodes at {resolution} m",
        path.display(),
        world.name(),
        tree.size()
    );
    Ok(())
}

/// Runs the subcommand.
pub fn run(a: &Args) -> Result<()> {
    if !World::NAMES.contains(&a.world.as_str()) {
        return Err(Error::invalid(format!(
            "unknown world {:?}; choose one of {}",
            a.world,
            World::NAMES.join(", ")
        )));
    }
    let mut outputs = Outputs::new::<&std::path::Path>(&[]);
    outputs.add(&a.out, &[])?;
    if let Some(path) = &a.ground_truth_tum {
        outputs.add(path, &[])?;
    }
    if let Some(path) = &a.truth_map {
        outputs.add(path, &["bt", "ot"])?;
    }
    let config = SimConfig {
        world: a.world.clone(),
        seed: a.seed,
        sensor: a.sensor.model_at(a.scan_rate)?,
        duration_s: a.duration,
        trajectory: a.pilot.style().trajectory_config(),
        ..Default::default()
    };
    config.validate()?;
    check_flight_memory(&config.sensor, a.duration, 1, a.max_memory)?;
    let flight = simulate(&config)?;
    let mut log = flight_to_log(&flight);
    log.shift_stamps(a.start_time);
    write_atomic(&a.out, |w| {
        write_sensor_log(w, &log, &sim_topics()).map(drop)
    })
    .map_err(with_path(&a.out))?;
    if let Some(path) = &a.ground_truth_tum {
        write_tum_file(path, &log.ground_truth).map_err(with_path(path))?;
    }
    if let Some(path) = &a.truth_map {
        write_truth_map(&a.world, a.truth_resolution, path)?;
    }
    let bytes = std::fs::metadata(&a.out)?.len();
    println!(
        "{}: world {}, seed {}, {} pilot, {:?}, {:.1} s, {} scans, {} IMU, {} altitude readings, \
         path {:.1} m, {:.1} MB",
        a.out.display(),
        flight.world,
        a.seed,
        a.pilot.style().name(),
        a.sensor,
        a.duration,
        flight.scans.len(),
        flight.attitudes.len(),
        flight.altitudes.len(),
        path_length(&flight),
        bytes as f64 / 1e6
    );
    Ok(())
}
