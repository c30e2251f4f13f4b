//! `octoslam run (--bag F | --carmen F [--odometry none|auto|odom-lines|laser-lines]) [topics]
//! [--mode 3d|2d] [--mapping constant|threshold|off] [--map-kind occupancy|sdf] [--config F.toml]
//! [--map-in prior.bt] [--initial-pose x,y,yaw] [--trajectory out.tum] [--map out.bt]
//! [--diagnostics out.csv]` — replays
//! recorded sensor data through the SLAM with a progress bar, writes the trajectory, the map and
//! the per-scan diagnostics, and ends with a summary: scans used and skipped by reason, beams skipped by reason, time per scan, real-time
//! factor, where the laser transform came from, and the error against the ground truth (bag
//! `/ground_truth`) or the corrected poses (CARMEN) when there are any.

mod carmen_input;
mod diagnostics_csv;
mod outputs;
pub mod replay;
mod summary;

use std::path::PathBuf;

use indicatif::{ProgressBar, ProgressStyle};
use octoslam::config::{MapKind, MapMode, MappingPolicy, MountPose, SlamConfig};
use octoslam::math::Iso3;
use octoslam::scan::PlanarPose;
use octoslam::slam::Slam;
use octoslam::{Error, Result};
use octoslam_tools::io::write_tum_file;
use octoslam_tools::io::{parse_bytes, read_sensor_log_with, replace_with, MemoryBudget};
use octoslam_tools::io::{pose_at, BagTopics, StampedPose};

use crate::eval::with_path;
use carmen_input::{read_carmen_input, Odometry};
use replay::{replay, Priors, ReplayOutput, Streams};

/// `--mode`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Mode {
    /// OctoSLAM: register against the 3D octree.
    #[value(name = "3d")]
    ThreeD,
    /// The Hector baseline: register against the 2D grid.
    #[value(name = "2d")]
    TwoD,
}

/// `--mapping`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Mapping {
    /// Insert every scan.
    Constant,
    /// Insert after 0.4 m or 0.9 rad of motion (hector_mapping).
    Threshold,
    /// Insert nothing: localize in the `--map-in` map without changing it (mode 3d).
    Off,
}

/// `--map-kind`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Kind {
    /// Occupancy: the octree (3d) or the grid pyramid (2d).
    Occupancy,
    /// Signed distance: a sparse 3D volume (3d) or a dense 2D grid (2d).
    Sdf,
}

/// Arguments of `octoslam run`.
#[derive(clap::Args)]
#[command(group(clap::ArgGroup::new("input").required(true).args(["bag", "carmen"])))]
pub struct Args {
    /// ROS 1 bag(s) (repeat for a split recording).
    #[arg(long, num_args = 1..)]
    bag: Vec<PathBuf>,
    /// CARMEN log (plain or .gz); 2D mode with the odometry prior unless --mode says otherwise.
    #[arg(long)]
    carmen: Option<PathBuf>,
    /// `sensor_msgs/LaserScan` topic.
    #[arg(long, default_value = "/scan")]
    scan_topic: String,
    /// `sensor_msgs/Imu` topic ("" = none: level vehicle).
    #[arg(long, default_value = "/imu")]
    imu_topic: String,
    /// `sensor_msgs/Range` topic ("" = none: z = 0).
    #[arg(long, default_value = "/altitude")]
    altitude_topic: String,
    /// Half-width (s) of the window of IMU samples whose least-squares line gives roll and
    /// pitch at each scan stamp (averages the IMU's white noise; 0 = interpolate between the
    /// two nearest samples).
    #[arg(long, default_value_t = replay::DEFAULT_ATTITUDE_WINDOW_S, value_parser = window)]
    attitude_window: f64,
    /// `nav_msgs/Odometry` topic for the motion prior (default: the IMU's yaw rate).
    #[arg(long)]
    odom_topic: Option<String>,
    /// CARMEN odometry for the motion prior: `auto` (the ODOM lines, else the laser lines'
    /// odometry fields unless they equal the laser poses, as in the corrected logs), `odom-lines`,
    /// `laser-lines` (refused when they equal the laser poses) or `none` (no prior).
    #[arg(long, value_enum, default_value_t = Odometry::Auto)]
    odometry: Odometry,
    /// Ground-truth `geometry_msgs/PoseStamped` topic, scored at the end when present.
    #[arg(long, default_value = "/ground_truth")]
    ground_truth_topic: String,
    /// Registration map (overrides the config file).
    #[arg(long, value_enum)]
    mode: Option<Mode>,
    /// Mapping policy (overrides the config file).
    #[arg(long, value_enum)]
    mapping: Option<Mapping>,
    /// Registration map kind (overrides the config file's `map.kind`).
    #[arg(long, value_enum)]
    map_kind: Option<Kind>,
    /// Threads of each registration's sampling (overrides the config file's
    /// `matcher.threads`): 1, or 2 for a helper thread (the same trajectory bit for bit).
    #[arg(long, value_parser = clap::value_parser!(u8).range(1..=2))]
    threads: Option<u8>,
    /// TOML configuration (see `octoslam::config`).
    #[arg(long)]
    config: Option<PathBuf>,
    /// Start at the first ground-truth (or corrected) pose instead of the configured one.
    #[arg(long, conflicts_with = "initial_pose")]
    init_from_ground_truth: bool,
    /// Start at this pose `x,y,yaw` (m, m, rad) instead of the configured one; with `--map-in`
    /// the first scan searches ±`[localization] search_radius` / `search_yaw` around it.
    #[arg(long, value_name = "X,Y,YAW", value_parser = initial_pose, allow_hyphen_values = true)]
    initial_pose: Option<PlanarPose>,
    /// Prior map (`.bt` or `.ot`, of the configured resolution) loaded before the first scan:
    /// with `--mapping off` the run localizes in it without changing it; otherwise the scans
    /// are mapped on top of it.
    #[arg(long, value_name = "PRIOR.bt")]
    map_in: Option<PathBuf>,
    /// Write the estimated `map_from_base` per scan as TUM.
    #[arg(long, value_name = "OUT.tum")]
    trajectory: Option<PathBuf>,
    /// Write the octree (`.bt` or `.ot`).
    #[arg(long, value_name = "OUT.bt")]
    map: Option<PathBuf>,
    /// Write the signed-distance map (`--map-kind sdf`; docs/design.md §18.6).
    #[arg(long, value_name = "OUT.sdf")]
    sdf_map: Option<PathBuf>,
    /// Write the signed-distance map's zero crossing as an OctoMap tree (`--map-kind sdf`).
    #[arg(long, value_name = "OUT.bt")]
    sdf_bt: Option<PathBuf>,
    /// Draw the signed-distance map's slice seen from above (`--map-kind sdf`; a 3D map at the
    /// layer with the most known voxels).
    #[arg(long, value_name = "OUT.png")]
    sdf_png: Option<PathBuf>,
    /// Draw the signed-distance slice as a surface over x, y (`--map-kind sdf`).
    #[arg(long, value_name = "OUT.png")]
    sdf_height_png: Option<PathBuf>,
    /// Write one CSV line per registered scan: pose, covariance diagonal, H's eigenvalues,
    /// endpoints matched / used, GN steps per level, residual, mapped, stage times.
    #[arg(long, value_name = "OUT.csv")]
    diagnostics: Option<PathBuf>,
    /// Most bytes the bag reader may hold: decoded messages plus the chunk being decompressed
    /// (e.g. 512M, 4G; a chunk is limited to 256M); for a CARMEN log, its decompressed text.
    #[arg(long, default_value = "2G", value_parser = parse_bytes)]
    max_memory: u64,
}

/// Everything a replay needs, from a bag or a CARMEN log.
pub struct Input {
    /// Scans, attitudes, altitudes.
    pub log: octoslam_tools::io::SensorLog,
    /// The prior source.
    pub priors: Priors,
    /// Reference trajectory (ground truth or corrected poses), maybe empty.
    pub reference: Vec<StampedPose>,
    /// Lines for the summary (reader notes, assumptions).
    pub notes: Vec<String>,
    /// Whether the reference is a CARMEN corrected log (scored by keyframe error).
    pub carmen: bool,
}

fn optional(topic: &str) -> Option<String> {
    (!topic.is_empty()).then(|| topic.to_string())
}

/// "no IMU data on \"/imu\"", or "no IMU topic" when the topic was switched off with "".
fn missing(what: &str, topic: &str) -> String {
    if topic.is_empty() {
        format!("no {what} topic")
    } else {
        format!("no {what} data on {topic:?}")
    }
}

fn read_bag_input(a: &Args) -> Result<Input> {
    let topics = BagTopics {
        scan: a.scan_topic.clone(),
        imu: optional(&a.imu_topic),
        altitude: optional(&a.altitude_topic),
        odometry: a.odom_topic.clone(),
        ground_truth: optional(&a.ground_truth_topic),
        base_frame: "base_link".into(),
    };
    let budget = MemoryBudget::new(a.max_memory);
    let log =
        read_sensor_log_with(&a.bag, &topics, budget).map_err(|e| match a.bag.as_slice() {
            [one] => with_path(one)(e),
            _ => e,
        })?;
    let mut notes = log.notes.clone();
    if log.attitudes.is_empty() {
        notes.push(format!(
            "{}: roll = pitch = 0 assumed",
            missing("IMU", &a.imu_topic)
        ));
    }
    if log.altitudes.is_empty() {
        notes.push(format!(
            "{}: z = 0 assumed",
            missing("altitude", &a.altitude_topic)
        ));
    }
    let priors = match (&a.odom_topic, log.odometry.is_empty()) {
        (Some(_), false) => Priors::Odometry(log.odometry.clone()),
        (Some(t), true) => {
            notes.push(format!("no odometry on {t:?}: no motion prior"));
            Priors::None
        }
        (None, _) => Priors::ImuYawRate,
    };
    let reference = log.ground_truth.clone();
    Ok(Input {
        log,
        priors,
        reference,
        notes,
        carmen: false,
    })
}

/// A transform as the config's mount pose.
pub fn mount_pose(t: &Iso3) -> MountPose {
    let (roll, pitch, yaw) = t.rotation.euler_angles();
    let v = t.translation.vector;
    MountPose {
        x: v.x,
        y: v.y,
        z: v.z,
        roll,
        pitch,
        yaw,
    }
}

/// The planar part (x, y, yaw) of a pose.
pub fn planar(t: &Iso3) -> PlanarPose {
    PlanarPose::new(
        t.translation.x,
        t.translation.y,
        t.rotation.euler_angles().2,
    )
}

/// Builds the configuration: file, then command-line overrides, then the laser mounting.
fn configure(a: &Args, input: &mut Input) -> Result<SlamConfig> {
    let mut config = match &a.config {
        Some(path) => SlamConfig::load(path).map_err(with_path(path))?,
        None if input.carmen => SlamConfig::for_planar_logs(),
        None => SlamConfig::default(),
    };
    match a.mode {
        Some(Mode::ThreeD) => config.map.mode = MapMode::ThreeD,
        Some(Mode::TwoD) => config.map.mode = MapMode::TwoD,
        None => {}
    }
    match a.mapping {
        Some(Mapping::Constant) => config.map.mapping = MappingPolicy::Constant,
        Some(Mapping::Threshold) => config.map.mapping = MappingPolicy::Threshold,
        Some(Mapping::Off) => config.map.mapping = MappingPolicy::Off,
        None => {}
    }
    match a.map_kind {
        Some(Kind::Occupancy) => config.map.kind = MapKind::Occupancy,
        Some(Kind::Sdf) => config.map.kind = MapKind::Sdf,
        None => {}
    }
    if let Some(threads) = a.threads {
        config.matcher.threads = usize::from(threads);
    }
    let configured = config.frames.base_from_laser != MountPose::default();
    match (&input.log.base_from_laser, configured) {
        (_, true) => input.notes.push("laser transform: from the configuration".into()),
        (Some(t), false) => {
            config.frames.base_from_laser = mount_pose(t);
            input.notes.push(format!("laser transform: base_link → {} from the data", input.log.laser_frame));
        }
        (None, false) => input.notes.push(format!(
            "laser transform: none found for frame {:?}: identity assumed (set [frames] base_from_laser to override)",
            input.log.laser_frame
        )),
    }
    if a.init_from_ground_truth {
        let first = input.log.scans.first().map_or(0.0, |s| s.stamp);
        let start = pose_at(&input.reference, first).or(input.reference.first().map(|p| p.pose));
        let start = start.ok_or_else(|| {
            Error::invalid("--init-from-ground-truth: the input has no ground truth")
        })?;
        config.initial_pose = planar(&start);
    }
    if let Some(pose) = a.initial_pose {
        config.initial_pose = pose;
    }
    config.validate()?;
    Ok(config)
}

fn progress_bar(len: usize) -> ProgressBar {
    let bar = ProgressBar::new(len as u64);
    if let Ok(style) = ProgressStyle::with_template(
        "{spinner} [{elapsed_precise}] {bar:40.cyan/blue} {pos}/{len} scans ({per_sec}, eta {eta})",
    ) {
        bar.set_style(style);
    }
    bar
}

/// `--attitude-window`: a finite half-width ≥ 0 (s).
fn window(text: &str) -> std::result::Result<f64, String> {
    match text.parse::<f64>() {
        Ok(w) if w.is_finite() && w >= 0.0 => Ok(w),
        _ => Err(format!("{text:?} is not a half-width ≥ 0 (s)")),
    }
}

/// `--initial-pose`: three finite numbers `x,y,yaw`.
fn initial_pose(text: &str) -> std::result::Result<PlanarPose, String> {
    let values: Vec<f64> = text
        .split(',')
        .map(|v| v.trim().parse::<f64>())
        .collect::<std::result::Result<_, _>>()
        .map_err(|e| format!("{text:?}: {e}"))?;
    match values[..] {
        [x, y, yaw] if values.iter().all(|v| v.is_finite()) => Ok(PlanarPose::new(x, y, yaw)),
        _ => Err(format!("{text:?} is not x,y,yaw (three finite numbers)")),
    }
}

/// Loads `--map-in` into the pipeline (nothing changes on an error).
fn load_prior(a: &Args, slam: &mut Slam, notes: &mut Vec<String>) -> Result<()> {
    let Some(path) = &a.map_in else {
        if slam.config().map.mapping == MappingPolicy::Off {
            notes.push("mapping off without --map-in: the scans meet an empty map".into());
        }
        return Ok(());
    };
    slam.load_map(path).map_err(with_path(path))?;
    let tree = slam.map_handle();
    let nodes = tree.read()?.size();
    notes.push(format!("prior map: {} ({nodes} nodes)", path.display()));
    Ok(())
}

/// Runs the subcommand.
pub fn run(a: &Args) -> Result<()> {
    outputs::check(a)?;
    let mut input = match &a.carmen {
        Some(path) => read_carmen_input(path, a.odometry, MemoryBudget::new(a.max_memory))?,
        None => read_bag_input(a)?,
    };
    let config = configure(a, &mut input)?;
    let mut slam = Slam::new(config.clone())?;
    load_prior(a, &mut slam, &mut input.notes)?;
    let streams = Streams {
        scans: &input.log.scans,
        attitudes: &input.log.attitudes,
        altitudes: &input.log.altitudes,
        priors: input.priors.clone(),
        attitude_window: a.attitude_window,
    };
    let bar = progress_bar(streams.scans.len());
    let ReplayOutput {
        trajectory,
        estimates,
        stats,
    } = replay(&mut slam, &streams, &|| bar.inc(1));
    bar.finish_and_clear();
    if let Some(path) = &a.diagnostics {
        diagnostics_csv::write(path, &estimates).map_err(with_path(path))?;
        input.notes.push(format!("diagnostics: {}", path.display()));
    }
    if let Some(path) = &a.trajectory {
        write_tum_file(path, &trajectory).map_err(with_path(path))?;
        input.notes.push(format!(
            "trajectory: {} poses → {}",
            trajectory.len(),
            path.display()
        ));
    }
    if let Some(path) = &a.map {
        replace_with(path, |tmp| slam.save_map(tmp)).map_err(with_path(path))?;
        input.notes.push(format!("map: {}", path.display()));
    }
    outputs::write_sdf(a, &slam, &mut input.notes)?;
    summary::print(&config, &stats, &input.notes);
    summary::print_score(&trajectory, &input.reference, input.carmen);
    if stats.used == 0 {
        return Err(Error::Rejected(
            "no scan could be used (see the reasons above)".into(),
        ));
    }
    Ok(())
}
