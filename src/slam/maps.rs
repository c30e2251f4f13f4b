//! The maps of the pipeline: the octree (registration target in mode "3d", recorded in both
//! modes) behind a lock that publisher threads can share, and the 2D grid pyramid of mode "2d".
//!
//! Entry points: [`MapHandle`] (read access from other threads); the crate-internal `Maps`
//! (register, insert, save, load).
//!
//! Locking: the octree lives in an `Arc<RwLock<OcTree>>`. [`super::Slam::process`] holds the
//! read lock while matching (other readers may hold it too) and the write lock only while
//! inserting a mapped scan. A reader should hold [`MapHandle::read`]'s guard briefly (copy or
//! serialise, then drop it): while it is held, the next insertion waits. Never hold a guard
//! across a call to `process`, `reset` or `load_map` on the same thread: that deadlocks.
//!
//! Poisoning: a panic while a scan is being inserted (the write lock held) leaves the tree
//! possibly half-updated. Readers then get [`Error::Poisoned`] instead of that tree, and so
//! does the next insertion, until `reset` or `load_map` replaces the tree.
//!
//! Budget: the octree's key sets are computed and checked against `[map] max_memory_bytes`
//! before any map changes (docs/design.md §17.6), so a scan over the budget changes nothing.

use super::evidence::weigh;
use super::projection::StabilizedBeams;
use super::sdf_maps::SdfMaps;
use crate::config::{MapConfig, MapMode, SlamConfig};
use crate::grid2d::{GridPyramid, ScanWindow};
use crate::matching::octree_map::OctreeMap;
use crate::matching::{match_scan, MatchResult, MatcherConfig, StabilizedScan};
use crate::math::{Vec2, Vec3};
use crate::octree::io::{BT_MAGIC, OT_MAGIC};
use crate::octree::{InsertOptions, OcTree, Point3f, PreparedInsert};
use crate::scan::PlanarPose;
use crate::{Error, Result};
use std::path::Path;
use std::sync::{Arc, PoisonError, RwLock, RwLockReadGuard, RwLockWriteGuard};

/// Shared, read-only access to the octree while the pipeline keeps mapping (module docs).
#[derive(Debug, Clone)]
pub struct MapHandle(Arc<RwLock<OcTree>>);

fn poisoned() -> Error {
    Error::Poisoned("a panic interrupted a scan's insertion; reset or reload the map".into())
}

impl MapHandle {
    /// Locks the octree for reading; blocks while a scan is being inserted.
    ///
    /// # Errors
    /// [`Error::Poisoned`] after a panic during an insertion (module docs).
    pub fn read(&self) -> Result<RwLockReadGuard<'_, OcTree>> {
        self.0.read().map_err(|_| poisoned())
    }

    /// The octree as `.bt` bytes as it is now (OctoMap `writeBinaryConst`, what octomap_msgs
    /// publishes), under a short read lock.
    ///
    /// # Errors
    /// As [`MapHandle::read`].
    pub fn bytes_bt(&self) -> Result<Vec<u8>> {
        Ok(self.read()?.write_bt_const())
    }

    fn write(&self) -> Result<RwLockWriteGuard<'_, OcTree>> {
        self.0.write().map_err(|_| poisoned())
    }

    /// Replaces the tree, poisoned or not, and clears the poison.
    fn replace(&self, tree: OcTree) {
        *self.0.write().unwrap_or_else(PoisonError::into_inner) = tree;
        self.0.clear_poison();
    }
}

/// Fault injection for the tests of poisoning.
#[cfg(test)]
pub(crate) mod test_hooks {
    thread_local! {
        /// Panic inside the next octree insertion on this thread, with the write lock held.
        pub(crate) static PANIC_IN_INSERT: std::cell::Cell<bool> =
            const { std::cell::Cell::new(false) };
    }
}
#[cfg(test)]
use test_hooks::PANIC_IN_INSERT;

/// The octree, and the grid pyramid in mode "2d".
#[derive(Debug)]
pub(crate) struct Maps {
    octree: MapHandle,
    grid: Option<GridPyramid>,
    /// The scans the grid holds when it is a local map (`grid.window_scans` > 0).
    window: Option<ScanWindow>,
    /// The registration map of `map.kind = "sdf"`.
    sdf: Option<SdfMaps>,
    config: MapConfig,
}

/// An empty octree with the configured resolution and sensor model.
fn empty_octree(config: &MapConfig) -> Result<OcTree> {
    let mut tree = OcTree::new(config.map_resolution)?;
    apply_sensor_model(&mut tree, config)?;
    Ok(tree)
}

/// The configured sensor model and memory budget.
fn apply_sensor_model(tree: &mut OcTree, config: &MapConfig) -> Result<()> {
    tree.set_max_memory_bytes(config.max_memory_bytes);
    let params = tree.params_mut();
    params.set_prob_hit(config.prob_hit)?;
    params.set_prob_miss(config.prob_miss)?;
    params.set_clamping_thres_min(config.clamping_thres_min)?;
    params.set_clamping_thres_max(config.clamping_thres_max)?;
    params.set_occupancy_thres(config.occupancy_thres)
}

/// The scan window of a local 2D map, if configured (mode "2d", `grid.window_scans` > 0).
fn local_window(config: &SlamConfig) -> Option<ScanWindow> {
    let n = config.grid.window_scans;
    (config.map.mode == MapMode::TwoD && n > 0).then(|| ScanWindow::new(n))
}

pub(crate) fn to_f32(p: Vec3) -> Point3f {
    [p.x as f32, p.y as f32, p.z as f32]
}

impl Maps {
    /// Empty maps for `config` (validated by the caller).
    pub(crate) fn new(config: &SlamConfig) -> Result<Self> {
        let grid = match config.map.mode {
            MapMode::TwoD => Some(GridPyramid::new(&config.grid)?),
            MapMode::ThreeD => None,
        };
        Ok(Self {
            octree: MapHandle(Arc::new(RwLock::new(empty_octree(&config.map)?))),
            grid,
            window: local_window(config),
            sdf: SdfMaps::new(config)?,
            config: config.map.clone(),
        })
    }

    pub(crate) fn handle(&self) -> &MapHandle {
        &self.octree
    }

    pub(crate) fn grid(&self) -> Option<&GridPyramid> {
        self.grid.as_ref()
    }

    /// The registration map of `map.kind = "sdf"`.
    pub(crate) fn sdf(&self) -> Option<&SdfMaps> {
        self.sdf.as_ref()
    }

    /// Replaces the registration map of `map.kind = "sdf"` (checked by the caller).
    pub(crate) fn set_sdf(&mut self, sdf: SdfMaps) {
        self.sdf = Some(sdf);
    }

    /// Gauss–Newton against the mode's map from `predicted`.
    pub(crate) fn register(
        &self,
        scan: &StabilizedScan<'_>,
        predicted: &PlanarPose,
        matcher: &MatcherConfig,
    ) -> Result<MatchResult> {
        if let Some(sdf) = &self.sdf {
            return sdf.register(scan, predicted, matcher);
        }
        if let Some(grid) = &self.grid {
            return match_scan(grid, scan, predicted, matcher);
        }
        let tree = self.octree.read()?;
        let levels = self.config.map_multi_res_levels;
        let mut map =
            OctreeMap::new(&tree, levels)?.with_vertical_search(self.config.vertical_search_cells);
        map = map.with_z_interpolation(self.config.interpolate_z);
        if self.config.widen_unknown_space {
            map = map.with_widening(self.config.unknown_space_max_level);
        }
        match_scan(&map, scan, predicted, matcher)
    }

    /// Inserts the scan at `pose`, base height `z`: the octree's key sets are computed and
    /// checked against its budget first, then the grid takes the scan (it may refuse, all or
    /// nothing), then the octree, adding `fraction` of its sensor model's log-odds
    /// (docs/design.md §4.6, eq. (57); 1 = OctoMap's update).
    ///
    /// # Errors
    /// The octree's [`Error::OverBudget`], [`Error::Poisoned`]; the grid's
    /// [`Error::OutOfBounds`] / [`Error::NonFinite`]; nothing is changed then.
    pub(crate) fn insert(
        &mut self,
        beams: &StabilizedBeams,
        pose: &PlanarPose,
        z: f64,
        config: &SlamConfig,
        fraction: f64,
    ) -> Result<()> {
        let octree = match self.grid.is_none() || self.config.octree_in_2d_mode {
            true => {
                let tree = self.octree.read()?;
                let prepared = prepare_octree(&tree, beams, pose, z, &self.config)?;
                Some(weigh(prepared, tree.params(), fraction)?)
            }
            false => None,
        };
        if let Some(grid) = &mut self.grid {
            let t = pose.with_trig();
            let flat = |points: &[Vec3]| -> Vec<Vec2> {
                points.iter().map(|d| t.apply(d, 0.0).xy()).collect()
            };
            let clear = self
                .config
                .no_return_clear_distance
                .map_or_else(Vec::new, |d| beams.flat_clear_points(d, &config.filter));
            let origin = t.apply(&beams.laser_origin(), 0.0).xy();
            let (hits, clear) = (flat(&beams.flat_points), flat(&clear));
            match &mut self.window {
                Some(window) => *grid = window.insert(&config.grid, origin, hits, clear)?,
                None => {
                    grid.insert_scan(&origin, &hits, &clear)?;
                }
            }
            if let Some(sdf) = &mut self.sdf {
                sdf.insert(beams, pose, z)?;
            }
        }
        if let (Some(sdf), None) = (&mut self.sdf, &self.grid) {
            sdf.insert(beams, pose, z)?;
        }
        if let Some(prepared) = octree {
            let mut tree = self.octree.write()?;
            #[cfg(test)]
            if PANIC_IN_INSERT.with(|p| p.replace(false)) {
                panic!("injected panic during insertion");
            }
            tree.apply_prepared(&prepared, false);
        }
        Ok(())
    }

    /// Empties both maps.
    pub(crate) fn reset(&mut self, config: &SlamConfig) -> Result<()> {
        self.octree.replace(empty_octree(&config.map)?);
        if self.grid.is_some() {
            self.grid = Some(GridPyramid::new(&config.grid)?);
        }
        self.window = local_window(config);
        self.sdf = SdfMaps::new(config)?;
        Ok(())
    }

    /// Writes the octree to `path`: `.bt` as OctoMap's `writeBinary` (maximum likelihood,
    /// pruned; done on a copy, the live map keeps its log-odds), `.ot` verbatim.
    pub(crate) fn save(&self, path: &Path) -> Result<()> {
        let bytes = match map_format(path)? {
            MapFormat::Bt => {
                let mut copy = self.octree.read()?.clone();
                copy.write_bt()
            }
            MapFormat::Ot => self.octree.read()?.write_ot(),
        };
        std::fs::write(path, bytes)?;
        Ok(())
    }

    /// Replaces the octree by the file's (same resolution required; the configured sensor model
    /// is applied, files do not store it: `.bt` leaves take its clamping values, as OctoMap's
    /// `readBinary` does). The 2D grid is not touched.
    pub(crate) fn load(&mut self, path: &Path) -> Result<()> {
        let format = map_format(path)?;
        // An I/O error names the file too (`map file F: No such file or directory`).
        let io_named = |e: std::io::Error| {
            std::io::Error::new(e.kind(), format!("map file {}: {e}", path.display()))
        };
        let size = std::fs::metadata(path).map_err(io_named)?.len();
        check_load_budget(&format!("map file {}", path.display()), size, &self.config)?;
        let data = std::fs::read(path).map_err(io_named)?;
        let named = |msg: String| format!("map file {}: {msg}", path.display());
        self.load_bytes(&data, format).map_err(|e| match e {
            Error::InvalidArgument(msg) => Error::InvalidArgument(named(msg)),
            Error::Format(msg) => Error::Format(named(msg)),
            Error::OverBudget(msg) => Error::OverBudget(named(msg)),
            other => other,
        })
    }

    /// [`Maps::load`] from the file's bytes, the format told by its first line ([`BT_MAGIC`] or
    /// [`OT_MAGIC`]).
    pub(crate) fn load_map_bytes(&mut self, data: &[u8]) -> Result<()> {
        let format = if data.starts_with(BT_MAGIC.as_bytes()) {
            MapFormat::Bt
        } else if data.starts_with(OT_MAGIC.as_bytes()) {
            MapFormat::Ot
        } else {
            return Err(Error::format(
                "map bytes: neither an OctoMap .bt nor .ot file",
            ));
        };
        self.load_bytes(data, format)
    }

    fn load_bytes(&mut self, data: &[u8], format: MapFormat) -> Result<()> {
        check_load_budget("map bytes", data.len() as u64, &self.config)?;
        let mut tree = empty_octree(&self.config)?;
        match format {
            // readBinary into a tree with our sensor model: leaves take our clamping values.
            MapFormat::Bt => tree.read_bt_into(data)?,
            MapFormat::Ot => {
                tree = OcTree::from_ot(data)?;
                apply_sensor_model(&mut tree, &self.config)?;
            }
        }
        if tree.resolution() != self.config.map_resolution {
            return Err(Error::invalid(format!(
                "resolution {} m, the configuration {} m",
                tree.resolution(),
                self.config.map_resolution
            )));
        }
        let held = tree.heap_bytes() as u64;
        check_load_budget("the loaded tree", held, &self.config)?;
        self.octree.replace(tree);
        Ok(())
    }
}

/// One scan's octree key sets with insertPointCloud semantics from the laser origin,
/// checked against the tree's budget: endpoints (beyond `max_range` they only clear), and the
/// no-return beams' clearing rays, which are placed at twice the clearing distance and cut
/// there by `max_range`, so they never hit. Both key sets are merged first: each cell is
/// updated once per scan and occupied wins.
fn prepare_octree(
    tree: &OcTree,
    beams: &StabilizedBeams,
    pose: &PlanarPose,
    z: f64,
    config: &MapConfig,
) -> Result<PreparedInsert> {
    let t = pose.with_trig();
    let to_map = |points: &[Vec3]| -> Vec<Point3f> {
        points.iter().map(|d| to_f32(t.apply(d, z))).collect()
    };
    let origin = to_f32(t.apply(&beams.laser_origin(), z));
    let hits = to_map(&beams.points);
    let opts = InsertOptions {
        max_range: config.max_range.unwrap_or(-1.0),
        lazy: false,
        discretize: config.discretize,
    };
    let clear_distance = config
        .no_return_clear_distance
        .filter(|_| !beams.no_return_directions.is_empty());
    let Some(distance) = clear_distance else {
        return tree.try_prepare_insert(&hits, origin, &opts, false);
    };
    let mut update = tree.try_compute_update(&hits, origin, &opts)?;
    let clear_opts = InsertOptions {
        max_range: distance,
        ..InsertOptions::default()
    };
    let beyond = to_map(&beams.clear_points(2.0 * distance));
    update
        .free
        .extend(tree.try_compute_update(&beyond, origin, &clear_opts)?.free);
    tree.try_prepare_update(&update)
}

/// A map file (or the tree read from it) of `bytes` must fit in `[map] max_memory_bytes`,
/// checked before reading and after parsing, so that a hostile file is refused whole.
fn check_load_budget(what: &str, bytes: u64, config: &MapConfig) -> Result<()> {
    let max = config.max_memory_bytes;
    if bytes > max {
        return Err(Error::OverBudget(format!(
            "{what}: {bytes} bytes, over [map] max_memory_bytes = {max}"
        )));
    }
    Ok(())
}

enum MapFormat {
    Bt,
    Ot,
}

fn map_format(path: &Path) -> Result<MapFormat> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    match ext.as_deref() {
        Some("bt") => Ok(MapFormat::Bt),
        Some("ot") => Ok(MapFormat::Ot),
        _ => Err(Error::invalid(format!(
            "map file {}: the extension must be .bt or .ot",
            path.display()
        ))),
    }
}
