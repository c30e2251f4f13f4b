//! The `[map]` section: mode, mapping policy, resolution, OctoMap sensor model, ranges.
//!
//! Entry points: [`MapConfig`], [`MapMode`], [`MappingPolicy`].

use super::MapKind;
use crate::sdf::SdfConfig;
use crate::{Error, Result};
use serde::{Deserialize, Serialize};

/// The smallest `max_memory_bytes` accepted: an empty octree's arenas take ≈ 150 KB.
pub const MIN_MEMORY_BYTES: u64 = 1 << 20;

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
    /// Constant in mode "3d" (OctoSLAM), threshold in mode "2d" (Hector's default;
    /// docs/design.md §11 and §14).
    #[default]
    Auto,
    /// Every scan (needed to build a 3D map from a 2D scanner).
    Constant,
    /// Only after moving more than `map_update_distance_thresh` or turning more than
    /// `map_update_angle_thresh` since the last insertion (hector_mapping's behaviour).
    Threshold,
    /// Never: scans are registered against the map (a loaded prior map, `Slam::load_map`) and
    /// never inserted, the octree and the 2D grid stay as they are (localization in a known
    /// map, docs/design.md §19). Mode "3d" only: the 2D grid is filled by inserted scans
    /// alone, never from a loaded octree.
    Off,
}

/// The map: mode, mapping policy, resolution, OctoMap sensor model, ranges. Each field's doc
/// says why its default is what it is; the measurements behind them are in
/// `docs/experiments.md`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MapConfig {
    /// Registration target. Default "3d": OctoSLAM is what the library is for.
    pub mode: MapMode,
    /// Insertion policy. Default "auto": constant in 3D, threshold in 2D, the paper's pairing
    /// of each method with the policy it is known for.
    pub mapping: MappingPolicy,
    /// Threshold policy: distance moved since the last insertion (m). Default 0.4, hector's.
    pub map_update_distance_thresh: f64,
    /// Threshold policy: yaw turned since the last insertion (rad). Default 0.9, hector's.
    pub map_update_angle_thresh: f64,
    /// Threshold policy, mode "3d" only: height change since the last insertion (m) that also
    /// triggers one; 0 = off (hector's planar rule). Default 0.025 (half a 5 cm cell): a 2D
    /// scanner sees a new slice of the world whenever the vehicle climbs, and with the planar
    /// rule alone those slices are never mapped (docs/design.md §11).
    pub map_update_height_thresh: f64,
    /// Threshold policy, mode "3d" only: roll or pitch change since the last insertion (rad)
    /// that also triggers one; 0 = off. Default 0.01: at 2.5 m range a tilt of 0.01 rad moves
    /// the scan plane by 2.5 cm, half a cell, as `map_update_height_thresh` does.
    pub map_update_tilt_thresh: f64,
    /// Evidence by novelty (the octree, docs/design.md §4.6, eq. (57)): a mapped scan's hit and
    /// miss log-odds are scaled by δ / `evidence_distance`, δ how far its endpoints moved since
    /// the last mapped scan, between `evidence_min_fraction` and 1. Default 0.5 m, about
    /// hector's `map_update_distance_thresh`: a scan that has moved that far counts as a new
    /// observation and adds OctoMap's full update; one from nearly the same place adds a share,
    /// so the log-odds do not grow with the scan rate (docs/experiments.md §11). 0 = off: every
    /// mapped scan adds the full `prob_hit` / `prob_miss`, as OctoMap's `insertPointCloud`.
    pub evidence_distance: f64,
    /// The smallest share of the log-odds a mapped scan adds (evidence by novelty), in (0, 1].
    /// Default 1/32: a hovering 40 Hz scanner adds one full update in 0.8 s.
    pub evidence_min_fraction: f64,
    /// Finest cell edge (m): the octree's leaf and the 2D grid's finest cell. Default 0.05,
    /// hector's.
    pub map_resolution: f64,
    /// Matching levels L (octree depths 16 … 17 − L; grid cells r … 2^(L−1)·r). Default 3,
    /// hector's.
    pub map_multi_res_levels: usize,
    /// OctoMap `prob_hit`. Default 0.7, OctoMap's.
    pub prob_hit: f64,
    /// OctoMap `prob_miss` of the SLAM's octree. Default 0.45 rather than OctoMap's 0.4: a 2D
    /// scanner's rays graze the walls of its own scan plane, and at 0.4 two grazing misses
    /// undo a hit, so the walls erode along the sensor's path (docs/design.md §4.2). The tree
    /// stays OctoMap-exact for the value given.
    pub prob_miss: f64,
    /// OctoMap `clamping_thres_min`. Default 0.12, octomap_server's.
    pub clamping_thres_min: f64,
    /// OctoMap `clamping_thres_max`. Default 0.97, octomap_server's.
    pub clamping_thres_max: f64,
    /// OctoMap `occupancy_thres`. Default 0.5, OctoMap's.
    pub occupancy_thres: f64,
    /// OctoMap `maxrange` of insertPointCloud (m): endpoints farther from the laser only clear
    /// free space up to this distance. Default `None` (unlimited), OctoMap's.
    pub max_range: Option<f64>,
    /// Beams without a return clear free space up to this distance (m), never marking a hit.
    /// Default `None` (they clear nothing), hector_mapping's behaviour (docs/design.md §4.3).
    pub no_return_clear_distance: Option<f64>,
    /// OctoMap `discretize` of insertPointCloud. Default false, OctoMap's.
    pub discretize: bool,
    /// The paper's unknown-space heuristic for matching on the octree: an endpoint in unknown
    /// space is interpolated at the spacing of the deepest existing node containing it
    /// (docs/design.md §5.4). Default false: it widens the basin of attraction, but on maps
    /// built from a 2D scanner it pulls endpoints to coarse-cell centres and tracks worse.
    pub widen_unknown_space: bool,
    /// The coarsest lattice level the widening may reach (cells of 2ⁿ·`map_resolution`).
    /// Default 15, no cap: the deepest existing node, however coarse, as in the paper.
    pub unknown_space_max_level: usize,
    /// Matching on the octree: an unknown cell is read from the nearest known cells of its
    /// column (same x, y) up to this many cells of the level below and above, interpolated in
    /// z (docs/design.md §5.5). Default 0 (off): on tilted walls the borrowed slice is biased
    /// by dz·tan(tilt), and it tracked worse than without.
    pub vertical_search_cells: usize,
    /// Matching on the octree: interpolate each cell linearly in z between the two slices
    /// around the endpoint's height (trilinear M) instead of reading the slice containing it
    /// (docs/design.md §5.3). Default true: it lowers the error of every 3D configuration
    /// measured.
    pub interpolate_z: bool,
    /// In mode "2d", also build the octree from the 2D-SLAM poses. Default true: the paper's
    /// Fig. 3 compares these 3D maps.
    pub octree_in_2d_mode: bool,

    // Signed-distance maps (`map_kind.rs`, docs/design.md §18.9).
    /// Registration map kind: "occupancy" (default) or "sdf".
    pub kind: MapKind,
    /// The signed-distance maps' settings (`[map.sdf]`; `resolution` and `levels` are taken
    /// from `map_resolution` and `map_multi_res_levels`).
    pub sdf: SdfConfig,

    /// Memory budget of each map (bytes): the octree refuses a scan whose insertion could take
    /// it (or the scan's key sets) past this, and a configuration whose 2D grid pyramid could
    /// outgrow it is invalid (docs/design.md §17.6). Default 8 GiB: far above what a legal
    /// flight needs, so the maps are exactly OctoMap's and hector's.
    pub max_memory_bytes: u64,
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
            evidence_distance: 0.5,
            evidence_min_fraction: 1.0 / 32.0,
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
            octree_in_2d_mode: true,
            kind: MapKind::Occupancy,
            sdf: SdfConfig::default(),
            max_memory_bytes: crate::octree::DEFAULT_MAX_MEMORY_BYTES,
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
        if !nonneg(self.evidence_distance) {
            return bad("evidence_distance must be finite and >= 0");
        }
        let fraction = self.evidence_min_fraction;
        if !(fraction > 0.0 && fraction <= 1.0) {
            return bad("evidence_min_fraction must be in (0, 1]");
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
        if self.mapping == MappingPolicy::Off && self.mode == MapMode::TwoD {
            return bad(
                "mapping = \"off\" needs mode \"3d\": the 2D grid is filled only by inserted \
                 scans, never from a loaded octree, so mode \"2d\" cannot localize in a loaded map",
            );
        }
        if self.max_memory_bytes < MIN_MEMORY_BYTES || self.max_memory_bytes > i64::MAX as u64 {
            return bad("max_memory_bytes must be in [1 MiB, 2^63 - 1]");
        }
        self.sdf_config().validate()
    }
}
