//! One trial of the demo: a simulated flight replayed through one SLAM configuration and scored
//! against its ground truth with the paper's position RMSE.

use std::time::Duration;

use octoslam::config::{MapMode, MappingPolicy, SlamConfig};
use octoslam::slam::Slam;
use octoslam::Result;
use octoslam_tools::eval::{associate_poses, position_errors, position_rmse, DEFAULT_MAX_DIFF_S};
use octoslam_tools::io::StampedPose;
use octoslam_tools::sim::Flight;

use crate::run::replay::{replay, Priors, Streams, DEFAULT_ATTITUDE_WINDOW_S};
use crate::run::{mount_pose, planar};

/// The four methods of the paper's Fig. 2, in table order.
pub const METHODS: [(MapMode, MappingPolicy); 4] = [
    (MapMode::TwoD, MappingPolicy::Threshold),
    (MapMode::ThreeD, MappingPolicy::Threshold),
    (MapMode::TwoD, MappingPolicy::Constant),
    (MapMode::ThreeD, MappingPolicy::Constant),
];

/// "2D map" / "3D map".
pub fn mode_name(mode: MapMode) -> &'static str {
    match mode {
        MapMode::ThreeD => "3D map",
        MapMode::TwoD => "2D map",
    }
}

/// "threshold" / "constant" (the demo always names its policy; `Auto` never occurs there).
pub fn mapping_name(mapping: MappingPolicy) -> &'static str {
    match mapping {
        MappingPolicy::Threshold => "threshold",
        MappingPolicy::Constant | MappingPolicy::Auto => "constant",
    }
}

/// File-name tag, e.g. `3d_constant`.
pub fn method_tag(mode: MapMode, mapping: MappingPolicy) -> String {
    let m = if mode == MapMode::ThreeD { "3d" } else { "2d" };
    format!("{m}_{}", mapping_name(mapping))
}

/// What one run of one method on one flight produced.
pub struct TrialResult {
    /// World name.
    pub world: String,
    /// Trial index (0-based) and its seed.
    pub trial: usize,
    /// The flight's seed.
    pub seed: u64,
    /// Registration map.
    pub mode: MapMode,
    /// Mapping policy.
    pub mapping: MappingPolicy,
    /// The paper's position RMSE (m).
    pub rmse: f64,
    /// `(t, ‖p̂ − p‖)` per scan.
    pub errors: Vec<(f64, f64)>,
    /// The estimated `map_from_base` per used scan.
    pub trajectory: Vec<StampedPose>,
    /// Scans offered and used, scans mapped.
    pub scans: (usize, usize, usize),
    /// Wall-clock time of the replay.
    pub wall: Duration,
    /// The octree as `.bt` (kept for the first trial only).
    pub map_bt: Option<Vec<u8>>,
}

/// The configuration of a method, starting at the flight's first true pose (x, y, ψ) with the
/// flight's laser mounting. A 2D-map run records its octree (the paper's Fig. 3 map) only when
/// `keep_map`: the 2D poses do not depend on it, and it is a third of such a run's time.
pub fn config_for(
    flight: &Flight,
    mode: MapMode,
    mapping: MappingPolicy,
    keep_map: bool,
) -> SlamConfig {
    let mut config = SlamConfig::default();
    config.map.mode = mode;
    config.map.mapping = mapping;
    config.map.octree_in_2d_mode = keep_map;
    config.frames.base_from_laser = mount_pose(&flight.base_from_laser);
    if let Some((_, start)) = flight.ground_truth.first() {
        config.initial_pose = planar(start);
    }
    config
}

/// Replays `flight` through one method and scores it.
///
/// # Errors
/// A configuration error, or no scan matched to the ground truth.
pub fn run_trial(
    flight: &Flight,
    trial: usize,
    seed: u64,
    method: (MapMode, MappingPolicy),
    keep_map: bool,
    on_scan: &dyn Fn(),
) -> Result<TrialResult> {
    let (mode, mapping) = method;
    let mut slam = Slam::new(config_for(flight, mode, mapping, keep_map))?;
    let streams = Streams {
        scans: &flight.scans,
        attitudes: &flight.attitudes,
        altitudes: &flight.altitudes,
        priors: Priors::PerScan(flight.motion_priors.iter().copied().map(Some).collect()),
        attitude_window: DEFAULT_ATTITUDE_WINDOW_S,
    };
    let out = replay(&mut slam, &streams, on_scan);
    let truth = crate::sim::ground_truth(flight);
    let matched = associate_poses(&out.trajectory, &truth, DEFAULT_MAX_DIFF_S)?;
    let errors = matched
        .iter()
        .map(|m| m.stamp)
        .zip(position_errors(&matched))
        .collect();
    Ok(TrialResult {
        world: flight.world.clone(),
        trial,
        seed,
        mode,
        mapping,
        rmse: position_rmse(&matched)?,
        errors,
        trajectory: out.trajectory,
        scans: (out.stats.scans, out.stats.used, out.stats.mapped),
        wall: out.stats.wall,
        map_bt: keep_map.then(|| slam.map_bytes_bt()),
    })
}
