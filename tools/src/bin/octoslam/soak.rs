//! `octoslam soak`: a long simulated 40 Hz flight (UTM-30LX) fed in-process to one SLAM, to show
//! that memory stays bounded and the pose keeps up (docs/results.md §13, docs/design.md §17.6).
//!
//! The trajectory, IMU and altimeter streams of the whole flight are simulated first (a fixed
//! part of the input, ≈ 80 bytes per IMU sample); the scans are simulated one block of
//! `--report-every` seconds at a time and dropped after processing, so what grows is only what
//! the SLAM keeps. After every block one CSV line: simulated minutes, resident set size (MiB),
//! octree nodes, the position error against the ground truth (m), the mean and largest
//! `process` time of the block (ms) and the scans skipped. The pose keeps up when the mean
//! time stays below the 25 ms scan period.
//!
//! Entry points: [`Args`], [`run`], [`soak`].

use std::io::Write;
use std::path::PathBuf;
use std::time::{Duration, Instant};

use octoslam::scan::{Altitude, Attitude, LaserScan, MotionPrior};
use octoslam::slam::Slam;
use octoslam::sync::{altitude_for_scan, attitude_for_scan};
use octoslam::{Error, Result};
use octoslam_tools::sim::{SensorModel, SimConfig, Trajectory, World};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;

use crate::run::replay::{DEFAULT_ATTITUDE_WINDOW_S, NEAREST_TOLERANCE_S};
use crate::run::{mount_pose, planar};

/// Arguments of `octoslam soak`.
#[derive(clap::Args)]
pub struct Args {
    /// Simulated flight time (min).
    #[arg(long, default_value_t = 60.0)]
    minutes: f64,
    /// World flown in.
    #[arg(long, default_value = "warehouse")]
    world: String,
    /// Seed of the trajectory and the sensor noise.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Simulated seconds per CSV line.
    #[arg(long, default_value_t = 60.0)]
    report_every: f64,
    /// Write the CSV here as well as to standard output.
    #[arg(long)]
    csv: Option<PathBuf>,
}

/// One block of the soak.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SoakLine {
    /// Simulated time at the end of the block (min).
    pub minutes: f64,
    /// Resident set size (MiB) after the block.
    pub rss_mib: f64,
    /// Octree nodes.
    pub nodes: usize,
    /// Horizontal position error at the block's last used scan (m).
    pub error_m: f64,
    /// Mean `process` time of the block (ms).
    pub mean_ms: f64,
    /// Largest `process` time of the block (ms).
    pub max_ms: f64,
    /// Scans of the block that were skipped.
    pub skipped: usize,
}

impl SoakLine {
    /// The CSV header of [`SoakLine::csv`].
    pub const HEADER: &'static str = "minutes,rss_mib,nodes,error_m,mean_ms,max_ms,skipped";

    /// The line as CSV.
    pub fn csv(&self) -> String {
        format!(
            "{:.2},{:.1},{},{:.3},{:.2},{:.2},{}",
            self.minutes,
            self.rss_mib,
            self.nodes,
            self.error_m,
            self.mean_ms,
            self.max_ms,
            self.skipped
        )
    }
}

/// Runs `octoslam soak`.
///
/// # Errors
/// A bad argument, a world or trajectory error, or an output error.
pub fn run(args: &Args) -> Result<()> {
    let mut file = match &args.csv {
        Some(p) => Some(std::fs::File::create(p).map_err(|e| {
            Error::Io(std::io::Error::new(
                e.kind(),
                format!("{}: {e}", p.display()),
            ))
        })?),
        None => None,
    };
    let mut emit = |line: &str| -> Result<()> {
        println!("{line}");
        if let Some(f) = file.as_mut() {
            writeln!(f, "{line}")?;
            f.flush()?;
        }
        Ok(())
    };
    emit(SoakLine::HEADER)?;
    soak(args, &mut |l| emit(&l.csv()))
}

/// The resident set size of this process (MiB), from `/proc/self/statm`; 0 where unavailable.
pub fn rss_mib() -> f64 {
    let text = std::fs::read_to_string("/proc/self/statm").unwrap_or_default();
    let pages: f64 = text
        .split_whitespace()
        .nth(1)
        .and_then(|v| v.parse().ok())
        .unwrap_or(0.0);
    pages * 4096.0 / f64::from(1u32 << 20)
}

/// The streams of the whole flight but its scans.
struct Streams {
    world: World,
    config: SimConfig,
    trajectory: Trajectory,
    attitudes: Vec<Attitude>,
    altitudes: Vec<Altitude>,
}

fn streams(args: &Args) -> Result<Streams> {
    let duration = args.minutes * 60.0;
    if !(duration.is_finite() && duration > 0.0 && duration <= 86_400.0) {
        return Err(Error::invalid(format!(
            "--minutes {} is not in (0, 1440]",
            args.minutes
        )));
    }
    if !(args.report_every.is_finite() && args.report_every >= 1.0) {
        return Err(Error::invalid("--report-every must be at least 1 s"));
    }
    let world = World::by_name(&args.world)?;
    let config = SimConfig {
        world: args.world.clone(),
        seed: args.seed,
        sensor: SensorModel::Utm30lx,
        duration_s: duration,
        ..Default::default()
    };
    config.validate()?;
    let trajectory = Trajectory::generate(&world, &config.trajectory, args.seed, duration)?;
    let mut rng = ChaCha8Rng::seed_from_u64(args.seed ^ 0x50a6);
    let attitudes = config.imu.simulate(&trajectory, 0.003, duration, &mut rng);
    let altitudes = config
        .altimeter
        .simulate(&world, &trajectory, 0.007, duration, &mut rng);
    Ok(Streams {
        world,
        config,
        trajectory,
        attitudes,
        altitudes,
    })
}

/// Simulates the scans `k0..k1` in parallel.
fn scans(s: &Streams, k0: usize, k1: usize, rate: f64) -> Vec<LaserScan> {
    let laser = s.config.sensor.model();
    (k0..k1)
        .into_par_iter()
        .map(|k| {
            let t = k as f64 / rate;
            let mut rng = ChaCha8Rng::seed_from_u64(s.config.seed.wrapping_mul(1 << 32) ^ k as u64);
            let pose = s.trajectory.map_from_base(t) * s.config.base_from_laser;
            laser.scan(&s.world, &pose, t, &mut rng)
        })
        .collect()
}

/// Runs the soak of `args`, handing each block's line to `report`.
///
/// # Errors
/// As [`run`], or what `report` returns.
pub fn soak(args: &Args, report: &mut dyn FnMut(&SoakLine) -> Result<()>) -> Result<()> {
    let s = streams(args)?;
    let rate = s.config.sensor.model().rate_hz;
    let mut config = octoslam::config::SlamConfig::default();
    config.frames.base_from_laser = mount_pose(&s.config.base_from_laser);
    config.initial_pose = planar(&s.trajectory.map_from_base(0.0));
    let mut slam = Slam::new(config)?;
    let total = (args.minutes * 60.0 * rate).floor() as usize;
    let block = (args.report_every * rate).round() as usize;
    let mut k0 = 0;
    while k0 < total {
        let k1 = (k0 + block).min(total);
        let line = run_block(&mut slam, &s, &scans(&s, k0, k1, rate))?;
        report(&SoakLine {
            minutes: k1 as f64 / rate / 60.0,
            ..line
        })?;
        k0 = k1;
    }
    Ok(())
}

/// One block of scans through the SLAM.
fn run_block(slam: &mut Slam, s: &Streams, scans: &[LaserScan]) -> Result<SoakLine> {
    let (mut times, mut skipped, mut error) = (Vec::new(), 0, f64::NAN);
    for scan in scans {
        let t = scan.stamp;
        let attitude = attitude_for_scan(
            &s.attitudes,
            t,
            DEFAULT_ATTITUDE_WINDOW_S,
            NEAREST_TOLERANCE_S,
        );
        let altitude = altitude_for_scan(&s.altitudes, t, NEAREST_TOLERANCE_S);
        let (Some(attitude), Some(altitude)) = (attitude, altitude) else {
            skipped += 1;
            continue;
        };
        let prior = attitude.yaw_rate.map(MotionPrior::YawRate);
        let start = Instant::now();
        match slam.process(scan, &attitude, &altitude, prior) {
            Ok(_) => times.push(start.elapsed()),
            Err(_) => skipped += 1,
        }
        let truth = s.trajectory.map_from_base(t).translation.vector;
        let p = slam.pose();
        error = (p.x - truth.x).hypot(p.y - truth.y);
    }
    let ms = |d: &Duration| d.as_secs_f64() * 1e3;
    let mean_ms = times.iter().map(ms).sum::<f64>() / times.len().max(1) as f64;
    Ok(SoakLine {
        minutes: 0.0,
        rss_mib: rss_mib(),
        nodes: slam.map_handle().read()?.size(),
        error_m: error,
        mean_ms,
        max_ms: times.iter().map(ms).fold(0.0, f64::max),
        skipped,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_short_soak_reports_each_block() {
        let args = Args {
            minutes: 2.0 / 60.0,
            world: "corridor".into(),
            seed: 1,
            report_every: 1.0,
            csv: None,
        };
        let mut lines = Vec::new();
        soak(&args, &mut |l| {
            lines.push(*l);
            Ok(())
        })
        .unwrap();
        assert_eq!(lines.len(), 2);
        assert!((lines[1].minutes - 2.0 / 60.0).abs() < 1e-9);
        assert!(lines[1].rss_mib > 0.0 && lines[1].nodes > 0);
        assert!(lines[1].error_m < 0.5, "{:?}", lines[1]);
    }
}
