//! The `[map]` section: mode, mapping policy, resolution, OctoMap sensor model, ranges.
//!
//! Entry points: [`MapConfig`], [`MapMode`], [`MappingPolicy`].

use super::MapKind;
use crate::sdf::SdfConfig;
use crate::{Error, Result};
use serde::{Deserialize, Serialize};

/// Which map the scans are registered against.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum MapMode {
    /// OctoSLAM: endpoints in 3D against the occupancy octree.
    #[default]
    #[serde(rename = "3d")]
    ThreeD,
    /// The Hector baseline: down-projected endpoints against the 2D grid pyramid.
    #[serde(rename = "2d")]
    TwoD,
}

/// When a scan is inserted into the map (paper Fig. 2: (A) threshold, (B) constant).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum MappingPolicy {
    /// Constant in mode "3d" (OctoSLAM), threshold in mode "2d" (Hector's default; spec §5).
    #[default]
    Auto,
    /// Every scan (needed to build a 3D map from a 2D scanner).
    Constant,
    /// Only after moving more than `map_update_distance_thresh` or turning more than
    /// `map_update_angle_thresh` since the last insertion (hector_mapping's behaviour).
    Threshold,
}

/// The map: mode, mapping policy, resolution, OctoMap sensor model, ranges.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MapConfig {
    /// Registration target. Default: "3d".
    pub mode: MapMode,
    /// Insertion policy. Default: "auto" (constant in 3D, threshold in 2D).
    pub mapping: MappingPolicy,
    /// Threshold policy: distance moved since the last insertion (m). hector: 0.4.
    pub map_update_distance_thresh: f64,
    /// Threshold policy: yaw turned since the last insertion (rad). hector: 0.9.
    pub map_update_angle_thresh: f64,
    /// Threshold policy, mode "3d" only: height change since the last insertion (m) that also
    /// triggers one. A 2D scanner sees a new slice of the world whenever the vehicle climbs or
    /// tilts; hector's planar thresholds never map it, so the octree has nothing at the new
    /// height (the paper's "pose has changed by a certain amount", read for the 6-DoF pose).
    /// 0 = off (hector's rule). Default 0.025 (half a 5 cm cell). Measured (`octoslam run`, 3D,
    /// threshold mapping, simulated 60 s URG-04LX flights, seeds 1–8, mean position RMSE):
    /// tilted wall 1.656 m off → 0.378 m at 0.025 m / 0.01 rad (0.513 at 0.05 / 0.02, 0.620 at
    /// 0.1 / 0.05, 0.983 at 0.05 m without tilt); corridor 2.357 → 0.799 m (0.874, 1.243,
    /// 1.209). Same flights, 2D threshold: 0.512 / 2.641 m; 3D constant: 0.426 / 0.623 m. On a
    /// tilting flight this maps most scans (tests/slam_pipeline.rs: 242 of 300, RMSE 22.7 mm;
    /// 28 of 300 and 138.8 mm with the planar rule alone).
    pub map_update_height_thresh: f64,
    /// Threshold policy, mode "3d" only: roll or pitch change since the last insertion (rad)
    /// that also triggers one (a tilt of 0.01 rad moves the slice 2.5 cm at 2.5 m). 0 = off.
    /// Default 0.01 (see `map_update_height_thresh` for the measurement).
    pub map_update_tilt_thresh: f64,
    /// Finest cell edge (m): the octree's leaf and the 2D grid's finest cell. hector: 0.05.
    pub map_resolution: f64,
    /// Matching levels L (octree depths 16 … 17 − L; grid cells r … 2^(L−1)·r). hector: 3.
    pub map_multi_res_levels: usize,
    /// OctoMap `prob_hit`. Default 0.7.
    pub prob_hit: f64,
    /// OctoMap `prob_miss` of the SLAM's octree. Default 0.45, not OctoMap's 0.4: a 2D scanner's
    /// rays graze the walls of its own scan plane, and at 0.4 two grazing misses undo a hit, so
    /// walls erode in a pattern that follows the sensor's own path (the matcher then reads
    /// structure along a featureless wall; tests/registration.rs, corridor covariance) and a
    /// tilted wall loses the slices it was seen in. Measured (`octoslam run`, 3D, constant
    /// mapping, simulated 60 s flights, seeds 1–16, mean position RMSE): tilted wall 0.565 m at
    /// 0.4 → 0.370 m at 0.45 (0.48: 0.346 m on seeds 1–8, but tests/slam_pipeline.rs perfect
    /// scans 25 → 72 mm); corridor 0.468 → 0.567 m (same median; two flights that reach a
    /// fresh slice under the ceiling fail worse). tests/slam_pipeline.rs 3D RMSE 25.1 → 24.0 mm
    /// (perfect), 23.6 → 20.7 mm (noisy). The tree stays OctoMap-exact for the parameter given.
    pub prob_miss: f64,
    /// OctoMap `clamping_thres_min`. Default 0.12 (octomap_server's).
    pub clamping_thres_min: f64,
    /// OctoMap `clamping_thres_max`. Default 0.97 (octomap_server's).
    pub clamping_thres_max: f64,
    /// OctoMap `occupancy_thres`. Default 0.5.
    pub occupancy_thres: f64,
    /// OctoMap `maxrange` of insertPointCloud (m): endpoints farther from the laser only clear
    /// free space up to this distance. `None` = unlimited.
    pub max_range: Option<f64>,
    /// Beams without a return clear free space up to this distance (m), never marking a hit.
    /// `None` = they clear nothing (hector_mapping).
    pub no_return_clear_distance: Option<f64>,
    /// OctoMap `discretize` of insertPointCloud. Default false.
    pub discretize: bool,
    /// The paper's unknown-space heuristic for matching on the octree: an endpoint in unknown
    /// space is interpolated at the spacing of the deepest existing node containing it.
    /// Default false: it widens the basin of attraction but, on maps built from a 2D scanner,
    /// pulls endpoints to coarse-cell centres and raised the tracking error in our tests.
    pub widen_unknown_space: bool,
    /// The coarsest lattice level the widening may reach (cells of 2ⁿ·`map_resolution`);
    /// 15 = no cap (the deepest existing node, however coarse). Default 15.
    pub unknown_space_max_level: usize,
    /// Matching on the octree: an unknown cell is read from the nearest known cells of its
    /// column (same x, y) up to this many cells of the level below and above, interpolated in
    /// z. A 2D scanner on a tilting vehicle sees a new thin slice of the world with every scan;
    /// without this most endpoints of a fresh slice sit in unknown cells and carry no gradient.
    /// 0 = off (default): measured on the simulated flights (seeds 2–5) it helps as often as
    /// it hurts (on tilted walls the borrowed slice is biased by dz·tan(tilt)), on
    /// tests/slam_pipeline.rs it raises the 3D RMSE (28 → 67 mm at 8 cells) and costs ≈4× the
    /// matching time.
    pub vertical_search_cells: usize,
    /// Matching on the octree: interpolate each cell linearly in z between the two slices
    /// around the endpoint's height (trilinear M) instead of reading the slice containing it.
    /// Default true: with perfect poses and attitude (`slam::bias_tests`, seed 1, 10 s, noisy
    /// URG-04LX) the per-scan error from the true pose fell 14.3 → 11.1 mm mean, 58 → 27 mm max
    /// (corridor), 179 → 113 mm max (tilted wall); tests/slam_pipeline.rs 3D RMSE 33.1 → 25.1 mm
    /// (perfect scans), 28.5 → 23.6 mm (noisy).
    pub interpolate_z: bool,
    /// Octree insertion: a ray clears free space only up to this distance (m) before its
    /// endpoint, so the rays of later scans that graze a wall do not clear the cells earlier
    /// scans marked occupied. 0 = OctoMap's `insertPointCloud` exactly. Default 0: matched
    /// from the true pose (`slam::bias_tests`) 0.05 m lowered the per-scan error (with z
    /// interpolation 11.1 → 9.2 mm mean, corridor; 23.7 → 16.3 mm, tilted wall), but while
    /// tracking (tests/slam_pipeline.rs) it raised the 3D RMSE (25.1 → 86.2 mm perfect scans,
    /// 23.6 → 32.5 mm noisy): walls left behind by slightly wrong poses are never cleared.
    pub free_space_stop_distance: f64,
    /// Octree insertion: a ray clears free space only up to `margin / sin(α)` before its
    /// endpoint (at most 0.5 m), α the angle between the ray and the surface it hit (estimated
    /// from the neighbouring endpoints of the scan): the cells a grazing ray crosses within
    /// `margin` of the surface — the wall's own row — are not worn away. 0 = off (default).
    /// Measured (`octoslam run`, 3D, constant mapping, simulated flights, seeds 1–8, mean
    /// position RMSE; off: tilted wall 0.426 m, corridor 0.623 m): 0.025 m → 0.360 / 0.872 m,
    /// 0.0125 m → 0.410 / 0.609 m — mixed, so off. In tests/registration.rs's corridor octree
    /// 0.025 m raised the covariance ratio along/across from 13 to 32.
    pub free_space_grazing_margin: f64,
    /// In mode "2d", also build the octree from the 2D-SLAM poses (the paper's Fig. 3 compares
    /// these 3D maps). Default true.
    pub octree_in_2d_mode: bool,

    // Signed-distance maps (`map_kind.rs`, docs/design.md §18.9).
    /// Registration map kind: "occupancy" (default) or "sdf".
    pub kind: MapKind,
    /// The signed-distance maps' settings (`[map.sdf]`; `resolution` and `levels` are taken
    /// from `map_resolution` and `map_multi_res_levels`).
    pub sdf: SdfConfig,
}

impl Default for MapConfig {
    fn default() -> Self {
        Self {
            mode: MapMode::ThreeD,
            mapping: MappingPolicy::Auto,
            map_update_distance_thresh: 0.4,
            map_update_angle_thresh: 0.9,
            map_update_height_thresh: 0.025,
            map_update_tilt_thresh: 0.01,
            map_resolution: 0.05,
            map_multi_res_levels: 3,
            prob_hit: 0.7,
            prob_miss: 0.45,
            clamping_thres_min: 0.12,
            clamping_thres_max: 0.97,
            occupancy_thres: 0.5,
            max_range: None,
            no_return_clear_distance: None,
            discretize: false,
            widen_unknown_space: false,
            unknown_space_max_level: 15,
            vertical_search_cells: 0,
            interpolate_z: true,
            free_space_stop_distance: 0.0,
            free_space_grazing_margin: 0.0,
            octree_in_2d_mode: true,
            kind: MapKind::Occupancy,
            sdf: SdfConfig::default(),
        }
    }
}

impl MapConfig {
    /// The policy in effect: [`MappingPolicy::Auto`] resolved by the mode.
    pub fn effective_mapping(&self) -> MappingPolicy {
        match (self.mapping, self.mode) {
            (MappingPolicy::Auto, MapMode::ThreeD) => MappingPolicy::Constant,
            (MappingPolicy::Auto, MapMode::TwoD) => MappingPolicy::Threshold,
            (policy, _) => policy,
        }
    }

    /// Checks the map parameters.
    ///
    /// # Errors
    /// [`Error::Config`] naming the first bad field.
    pub fn validate(&self) -> Result<()> {
        let bad = |what: &str| Err(Error::Config(format!("map: {what}")));
        let nonneg = |v: f64| v.is_finite() && v >= 0.0;
        if !nonneg(self.map_update_distance_thresh) || !nonneg(self.map_update_angle_thresh) {
            return bad("map_update_distance_thresh/_angle_thresh must be finite and >= 0");
        }
        if !nonneg(self.map_update_height_thresh) || !nonneg(self.map_update_tilt_thresh) {
            return bad("map_update_height_thresh/_tilt_thresh must be finite and >= 0");
        }
        if !(self.map_resolution.is_finite() && self.map_resolution > 0.0) {
            return bad("map_resolution must be finite and > 0");
        }
        if !(1..=16).contains(&self.map_multi_res_levels) {
            return bad("map_multi_res_levels must be in 1..=16");
        }
        if self.vertical_search_cells > 1024 {
            return bad("vertical_search_cells must be in 0..=1024");
        }
        if !nonneg(self.free_space_stop_distance) || !nonneg(self.free_space_grazing_margin) {
            return bad("free_space_stop_distance/_grazing_margin must be finite and >= 0");
        }
        if self.unknown_space_max_level > 15 {
            return bad("unknown_space_max_level must be in 0..=15");
        }
        let (lo, miss, hit, hi) = (
            self.clamping_thres_min,
            self.prob_miss,
            self.prob_hit,
            self.clamping_thres_max,
        );
        if !(0.0 < lo && lo < miss && miss < 0.5 && 0.5 < hit && hit < hi && hi < 1.0) {
            return bad(
                "need 0 < clamping_thres_min < prob_miss < 0.5 < prob_hit < clamping_thres_max < 1",
            );
        }
        if !(self.occupancy_thres > 0.0 && self.occupancy_thres < 1.0) {
            return bad("occupancy_thres must be in (0, 1)");
        }
        let positive = |v: Option<f64>| v.map_or(true, |v| v.is_finite() && v > 0.0);
        if !positive(self.max_range) || !positive(self.no_return_clear_distance) {
            return bad("max_range and no_return_clear_distance must be finite and > 0");
        }
        self.sdf_config().validate()
    }
}
