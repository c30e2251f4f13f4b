//! How much of the tracking error is the sensors' and how much the map's: simulated flights
//! replayed through the SLAM with parts of the sensor noise switched off, scored by the paper's
//! position RMSE (docs/design.md §15–§16, eq. (36)).
//!
//! ```sh
//! cargo run --release --example sensor_ablation -- --world tilted_wall --seeds 1,2,3,4 \
//!     --perfect-attitude --perfect-altitude --noiseless-laser --max-tilt-deg 0.1
//! ```
//!
//! Perfect attitude and altitude are the true roll, pitch and z at each scan stamp; otherwise
//! the last IMU and altimeter readings at or before the stamp are used (`octoslam run`
//! interpolates instead). `--max-tilt-deg` limits the pilot's roll and pitch (a level flight
//! sees only horizontal slices). `--brisk` flies fast (2–3 m/s, 1.5 rad/s turns, ±0.7 m
//! climbs). `--print-every N` prints the error of every N-th scan.

use clap::Parser;
use octoslam::config::{MapMode, MappingPolicy, SlamConfig};
use octoslam::math::Iso3;
use octoslam::scan::{Altitude, AltitudeKind, Attitude, PlanarPose};
use octoslam::slam::Slam;
use octoslam_tools::io::attitude_fit_at;
use octoslam_tools::sim::{simulate, Flight, LaserModel, SensorModel, SimConfig};

#[derive(Parser)]
struct Args {
    /// Built-in world.
    #[arg(long, default_value = "tilted_wall")]
    world: String,
    /// Comma-separated flight seeds.
    #[arg(long, value_delimiter = ',', default_value = "1,2,3,4")]
    seeds: Vec<u64>,
    /// Register against the 2D grid (the Hector baseline) instead of the octree.
    #[arg(long)]
    two_d: bool,
    /// Threshold mapping instead of constant mapping.
    #[arg(long)]
    threshold: bool,
    /// The UTM-30LX (30 m, 1081 beams) instead of the URG-04LX (5.6 m, 683 beams).
    #[arg(long)]
    utm: bool,
    /// Scan rate of the laser (Hz) instead of the model's (a driver that skips scans).
    #[arg(long)]
    rate_hz: Option<f64>,
    /// Laser without range noise and dropouts.
    #[arg(long)]
    noiseless_laser: bool,
    /// True roll and pitch instead of the IMU's.
    #[arg(long)]
    perfect_attitude: bool,
    /// True z instead of the altimeter's range.
    #[arg(long)]
    perfect_altitude: bool,
    /// White noise of the IMU's roll and pitch (deg) instead of the model's 0.5°.
    #[arg(long)]
    imu_sigma_deg: Option<f64>,
    /// Largest drifting bias of the IMU's roll and pitch (deg) instead of the model's 1°.
    #[arg(long)]
    imu_bias_deg: Option<f64>,
    /// Half-width (s) of the IMU window whose fitted line gives roll and pitch (as `octoslam
    /// run --attitude-window`); 0 = the last reading at or before the scan.
    #[arg(long, default_value_t = 0.1)]
    attitude_window: f64,
    /// Largest roll / pitch the pilot flies with (deg).
    #[arg(long)]
    max_tilt_deg: Option<f64>,
    /// Brisk flights: cruise 2–3 m/s, accelerations 2–4 m/s², turns at 1.5 rad/s, heights
    /// 0.8–2.2 m (climbs of ±0.7 m), 25° tilt (instead of 0.3–1 m/s, 0.8 rad/s, 0.5–2.5 m).
    #[arg(long)]
    brisk: bool,
    /// Start from this configuration (TOML) instead of the defaults.
    #[arg(long)]
    config: Option<std::path::PathBuf>,
    /// Shift of the map frame against the world (m, x and y): the SLAM starts at the true pose
    /// plus this, so the octree's cell lattice no longer lines up with the worlds'
    /// axis-aligned walls; errors are scored with the shift taken off.
    #[arg(long, value_delimiter = ',', default_value = "0,0")]
    map_offset: Vec<f64>,
    /// Print every N-th scan's error (0 = none).
    #[arg(long, default_value_t = 0)]
    print_every: usize,
}

fn flight(args: &Args, seed: u64) -> octoslam::Result<Flight> {
    let mut laser = if args.utm {
        LaserModel::utm_30lx()
    } else {
        LaserModel::urg_04lx()
    };
    if args.noiseless_laser {
        laser = laser.without_noise();
    }
    if let Some(hz) = args.rate_hz {
        laser.rate_hz = hz;
    }
    let mut config = SimConfig {
        world: args.world.clone(),
        seed,
        sensor: SensorModel::Custom(laser),
        ..Default::default()
    };
    if let Some(deg) = args.imu_sigma_deg {
        config.imu.roll_pitch_sigma = deg.to_radians();
    }
    if let Some(deg) = args.imu_bias_deg {
        config.imu.bias_max = deg.to_radians();
    }
    if args.brisk {
        let t = &mut config.trajectory;
        (t.speed, t.accel, t.yaw_rate) = ((2.0, 3.0), (2.0, 4.0), 1.5);
        (t.altitude, t.max_tilt, t.max_corner_accel) = ((0.8, 2.2), 25f64.to_radians(), 4.0);
    }
    if let Some(deg) = args.max_tilt_deg {
        config.trajectory.max_tilt = deg.to_radians();
    }
    simulate(&config)
}

fn slam_config(args: &Args, start: &Iso3) -> octoslam::Result<SlamConfig> {
    let mut config = match &args.config {
        Some(path) => SlamConfig::load(path)?,
        None => SlamConfig::default(),
    };
    config.map.mode = if args.two_d {
        MapMode::TwoD
    } else {
        MapMode::ThreeD
    };
    config.map.mapping = if args.threshold {
        MappingPolicy::Threshold
    } else {
        MappingPolicy::Constant
    };
    let (_, _, yaw) = start.rotation.euler_angles();
    let (dx, dy) = map_offset(args);
    config.initial_pose = PlanarPose::new(start.translation.x + dx, start.translation.y + dy, yaw);
    Ok(config)
}

/// `--map-offset` as (dx, dy) (m).
fn map_offset(args: &Args) -> (f64, f64) {
    let at = |i: usize| args.map_offset.get(i).copied().unwrap_or(0.0);
    (at(0), at(1))
}

/// The reading of `stream` last at or before `stamp` (the first one before any).
fn latest<T: Copy>(stream: &[T], stamp: f64, stamp_of: impl Fn(&T) -> f64) -> T {
    let i = stream.partition_point(|r| stamp_of(r) <= stamp);
    stream[i.max(1) - 1]
}

/// Position RMSE (m) and largest error of one flight.
fn run(args: &Args, f: &Flight) -> octoslam::Result<(f64, f64)> {
    let mut slam = Slam::new(slam_config(args, &f.ground_truth[0].1)?)?;
    let (mut sum_sq, mut n, mut worst) = (0.0, 0usize, 0.0f64);
    for (k, (scan, (_, truth))) in f.scans.iter().zip(&f.ground_truth).enumerate() {
        let (roll, pitch, _) = truth.rotation.euler_angles();
        let attitude = if args.perfect_attitude {
            Attitude {
                stamp: scan.stamp,
                roll,
                pitch,
                ..Default::default()
            }
        } else if args.attitude_window > 0.0 {
            attitude_fit_at(&f.attitudes, scan.stamp, args.attitude_window)
                .unwrap_or_else(|| latest(&f.attitudes, scan.stamp, |a| a.stamp))
        } else {
            latest(&f.attitudes, scan.stamp, |a| a.stamp)
        };
        let altitude = if args.perfect_altitude {
            Altitude {
                stamp: scan.stamp,
                value: truth.translation.z,
                kind: AltitudeKind::Z,
            }
        } else {
            latest(&f.altitudes, scan.stamp, |a| a.stamp)
        };
        let Ok(e) = slam.process(scan, &attitude, &altitude, Some(f.motion_priors[k])) else {
            continue;
        };
        let t = truth.translation;
        let (dx, dy) = map_offset(args);
        let (ex, ey) = (e.pose.x - dx - t.x, e.pose.y - dy - t.y);
        let d = ex.hypot(ey);
        (sum_sq, n, worst) = (sum_sq + d * d, n + 1, worst.max(d));
        if args.print_every > 0 && k % args.print_every == 0 {
            println!(
                "  t {:6.2} s  true ({:5.2}, {:5.2}, z {:4.2})  error ({:+.3}, {:+.3}) m  {} endpoints",
                scan.stamp, t.x, t.y, t.z, ex, ey, e.diagnostics.points_used
            );
        }
    }
    Ok(((sum_sq / n.max(1) as f64).sqrt(), worst))
}

fn main() -> octoslam::Result<()> {
    let args = Args::parse();
    let mut total = 0.0;
    for &seed in &args.seeds {
        let (rmse, worst) = run(&args, &flight(&args, seed)?)?;
        println!("seed {seed}: position RMSE {rmse:.4} m, largest error {worst:.3} m");
        total += rmse;
    }
    println!(
        "mean RMSE {:.4} m over {} flights",
        total / args.seeds.len() as f64,
        args.seeds.len()
    );
    Ok(())
}
