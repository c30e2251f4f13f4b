//! One trial of the demo (and of `bench-accuracy`): a simulated flight replayed through one SLAM
//! configuration and scored against its ground truth with the paper's position RMSE, the largest
//! position error and, when asked, the map's quality against the world's true surface.

use std::time::Duration;

use octoslam::config::{MapKind, MapMode, MappingPolicy, SlamConfig};
use octoslam::slam::Slam;
use octoslam::Result;
use octoslam_tools::eval::{
    associate_poses, map_quality, position_errors, position_rmse, MapQuality, SurfaceReference,
    DEFAULT_MAX_DIFF_S,
};
use octoslam_tools::io::StampedPose;
use octoslam_tools::report::DistanceField;
use octoslam_tools::sim::{Flight, World};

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

/// "2D map" / "3D map" for occupancy, "2D SDF" / "3D SDF" for signed-distance maps.
pub fn map_name(mode: MapMode, kind: MapKind) -> &'static str {
    match (kind, mode) {
        (MapKind::Occupancy, _) => mode_name(mode),
        (MapKind::Sdf, MapMode::ThreeD) => "3D SDF",
        (MapKind::Sdf, MapMode::TwoD) => "2D SDF",
    }
}

/// File-name tag of a run: [`method_tag`], with `_sdf` for a signed-distance map.
pub fn run_tag(mode: MapMode, mapping: MappingPolicy, kind: MapKind) -> String {
    match kind {
        MapKind::Occupancy => method_tag(mode, mapping),
        MapKind::Sdf => format!("{}_sdf", method_tag(mode, mapping)),
    }
}

/// "threshold" / "constant" (the demo always names its policy; `Auto` never occurs there).
pub fn mapping_name(mapping: MappingPolicy) -> &'static str {
    match mapping {
        MappingPolicy::Threshold => "threshold",
        MappingPolicy::Off => "off",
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
    /// Registration map kind.
    pub kind: MapKind,
    /// The paper's position RMSE (m).
    pub rmse: f64,
    /// The largest position error over the scans (m).
    pub max_error: f64,
    /// The octree against the true surface, when asked for ([`TrialOptions::quality`]).
    pub quality: Option<MapQuality>,
    /// `(t, ‖p̂ − p‖)` per scan.
    pub errors: Vec<(f64, f64)>,
    /// The estimated `map_from_base` per used scan.
    pub trajectory: Vec<StampedPose>,
    /// Scans offered and used, scans mapped.
    pub scans: (usize, usize, usize),
    /// Wall-clock time of the replay.
    pub wall: Duration,
    /// The octree as `.bt` (when [`TrialOptions::keep_bt`]).
    pub map_bt: Option<Vec<u8>>,
    /// A signed-distance run's slice (a 3D map at the layer with the most known voxels) and
    /// zero crossing as `.bt` (when [`TrialOptions::keep_bt`]).
    pub sdf: Option<(DistanceField, Vec<u8>)>,
}

/// The true surface a trial's map is scored against.
#[derive(Clone, Copy)]
pub struct QualityInput<'a> {
    /// The world flown in (its distance to the true surface).
    pub world: &'a World,
    /// The surface samples the flight observed.
    pub reference: &'a SurfaceReference,
}

/// What a trial keeps and computes besides its trajectory and errors.
#[derive(Clone, Copy)]
pub struct TrialOptions<'a> {
    /// Record the octree in a 2D-map run (3D-map runs always build it).
    pub record_octree: bool,
    /// Keep the octree as `.bt` bytes.
    pub keep_bt: bool,
    /// Score the octree against the true surface (needs the octree: in a 2D-map run only with
    /// `record_octree`); a 3D signed-distance run scores its zero crossing instead.
    pub quality: Option<QualityInput<'a>>,
    /// The settings every method starts from (its map mode, mapping policy, laser mounting and
    /// initial pose are then set per trial); the defaults unless the user gave a file.
    pub base: &'a SlamConfig,
    /// Registration map kind.
    pub kind: MapKind,
}

/// The configuration of a method: `base` with the method's map mode and policy, starting at the
/// flight's first true pose (x, y, ψ) with the flight's laser mounting. A 2D-map run records its octree (the paper's Fig. 3 map) only when
/// `record_octree`: the 2D poses do not depend on it, and it is a third of such a run's time.
pub fn config_for(
    base: &SlamConfig,
    flight: &Flight,
    mode: MapMode,
    mapping: MappingPolicy,
    record_octree: bool,
) -> SlamConfig {
    let mut config = base.clone();
    config.map.mode = mode;
    config.map.mapping = mapping;
    config.map.octree_in_2d_mode = record_octree;
    config.frames.base_from_laser = mount_pose(&flight.base_from_laser);
    if let Some((_, start)) = flight.ground_truth.first() {
        config.initial_pose = planar(start);
    }
    config
}

/// Replays `flight` through one method and scores it.
///
/// # Errors
/// A configuration error, no scan matched to the ground truth, or no observed surface sample to
/// score the map against.
pub fn run_trial(
    flight: &Flight,
    trial: usize,
    seed: u64,
    method: (MapMode, MappingPolicy),
    options: &TrialOptions<'_>,
    on_scan: &dyn Fn(),
) -> Result<TrialResult> {
    let (mode, mapping) = method;
    let mut config = config_for(options.base, flight, mode, mapping, options.record_octree);
    config.map.kind = options.kind;
    let mut slam = Slam::new(config)?;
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
    let errors: Vec<(f64, f64)> = matched
        .iter()
        .map(|m| m.stamp)
        .zip(position_errors(&matched))
        .collect();
    let has_octree = mode == MapMode::ThreeD || options.record_octree;
    let quality = match options.quality.filter(|_| has_octree) {
        Some(q) => {
            let distance = |p: &octoslam::math::Vec3| q.world.distance_to_surface(p);
            if options.kind == MapKind::Sdf && mode == MapMode::ThreeD {
                let tree = slam.sdf_surface_octree()?;
                Some(map_quality(&tree, q.reference, &distance)?)
            } else {
                let handle = slam.map_handle();
                let tree = handle.read()?;
                Some(map_quality(&tree, q.reference, &distance)?)
            }
        }
        None => None,
    };
    let sdf = match slam.sdf_map().filter(|_| options.keep_bt) {
        Some(map) => {
            let z = crate::sdf_view::busiest_layer(map);
            let mut tree = map.surface_octree()?;
            Some((DistanceField::from_sdf(map, z)?, tree.write_bt()))
        }
        None => None,
    };
    Ok(TrialResult {
        world: flight.world.clone(),
        trial,
        seed,
        mode,
        mapping,
        kind: options.kind,
        rmse: position_rmse(&matched)?,
        max_error: errors.iter().map(|e| e.1).fold(0.0, f64::max),
        quality,
        errors,
        trajectory: out.trajectory,
        scans: (out.stats.scans, out.stats.used, out.stats.mapped),
        wall: out.stats.wall,
        map_bt: options.keep_bt.then(|| slam.map_bytes_bt()).transpose()?,
        sdf,
    })
}
