//! The octree as an [`InterpolatedMap`]: OctoSLAM's registration target (docs/design.md §5.2,
//! eq. (13); z interpolation §5.3, eq. (14); widening §5.4, eq. (15)).
//!
//! Entry points: [`OctreeMap`] (borrow an [`OcTree`] for one match), [`OctreeMap::new`],
//! [`OctreeMap::with_widening`], [`OctreeMap::with_z_interpolation`],
//! [`OctreeMap::deepest_existing_depth`].
//!
//! Level ℓ of the L matched levels is octree depth 16 − ℓ: an inner node stores the max of its
//! children (OctoMap semantics), so the pyramid costs nothing. The cell value is
//! `probability(log-odds)` of the node at that depth containing the cell, 0.5 for unknown space,
//! interpolated bilinearly in x, y on the horizontal slice of nodes containing the endpoint's
//! height, with the formulas of docs/design.md §5.1, eqs. (9)–(12) ([`super::bilinear_sample`]
//! through [`sample_lattice`]).
//!
//! **Unknown space (the paper).** With [`OctreeMap::with_widening`], an endpoint is sampled at
//! spacing `s = 2ⁿ·resolution`, the edge of the deepest existing node that contains it, whenever
//! that is coarser than the level's own spacing (up to a cap): an endpoint in unknown space (or
//! in a pruned node) sees the max-aggregated occupancy of a larger neighbourhood, a wider basin
//! of attraction, at no extra memory. [`MapSample::spacing`] reports the spacing used. The
//! widening stops at depth 1 (ℓ = 15): the root (depth 0) is centred on the origin and does not
//! sit on the cell lattice. Measured (tests here and in `tests/slam_pipeline.rs`): starts 0.6 m
//! off converge 8/8 instead of 6/8, but while mapping from a 2D scanner the coarse cells pull
//! endpoints towards their centres (and adjacent heights can share only a very coarse ancestor),
//! so the tracking error grows; `SlamConfig` leaves it off by default.
//!
//! The cells read are cached for the life of the `OctreeMap`, fetched from the tree 64 at a
//! time (`super::brick_cache`).

use super::brick_cache::{pack, BrickCache, PackedMap};
use super::endpoint_memo::{ColumnReads, EndpointMemo, Place};
use super::map_access::{bilinear, bilinear_cell, bilinear_sample, sample_lattice};
use super::map_access::{CellLattice, InterpolatedMap, MapSample};
use crate::math::{floor_i64, Vec3};
use crate::octree::{OcTree, OcTreeKey, TREE_DEPTH, TREE_MAX_VAL};
use crate::{Error, Result};
use std::cell::RefCell;

/// Coarsest lattice level whose nodes (depth 1) sit on the cell lattice.
pub const MAX_LATTICE_LEVEL: usize = TREE_DEPTH as usize - 1;

/// An [`OcTree`] seen as L interpolated maps (level ℓ = depth 16 − ℓ), optionally with the
/// paper's unknown-space widening. Borrows the tree and caches the cells it reads (a match
/// revisits the same cells in every Gauss–Newton step): make one per match, on one thread.
#[derive(Debug, Clone)]
pub struct OctreeMap<'a> {
    tree: &'a OcTree,
    levels: usize,
    widen_to: Option<usize>,
    vertical_search: u16,
    interpolate_z: bool,
    cache: RefCell<Cache>,
    endpoints: RefCell<EndpointMemo>,
}

/// Cell probabilities by level and key (read a brick at a time) and deepest existing depths by
/// key.
#[derive(Debug, Clone, Default)]
struct Cache {
    cells: BrickCache,
    deepest: PackedMap<Option<u8>>,
}

impl<'a> OctreeMap<'a> {
    /// Views `tree` with `levels` matching levels (depths 16 … 17 − `levels`), no widening.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] unless `1 <= levels <= 16`.
    pub fn new(tree: &'a OcTree, levels: usize) -> Result<Self> {
        if !(1..=MAX_LATTICE_LEVEL + 1).contains(&levels) {
            return Err(Error::invalid(format!(
                "octree map: levels must be in 1..=16, got {levels}"
            )));
        }
        Ok(Self {
            tree,
            levels,
            widen_to: None,
            vertical_search: 0,
            interpolate_z: false,
            cache: RefCell::default(),
            endpoints: RefCell::default(),
        })
    }

    /// Turns the unknown-space widening on, up to lattice level `max_level` (cells of
    /// 2^`max_level`·resolution; [`MAX_LATTICE_LEVEL`] or more = the deepest existing node,
    /// however coarse, as the paper reads).
    pub fn with_widening(mut self, max_level: usize) -> Self {
        self.widen_to = Some(max_level.min(MAX_LATTICE_LEVEL));
        self
    }

    /// Fills unknown cells from the nearest known cells of the same column (same x, y) up to
    /// `cells` cells of the level above and below: the value is interpolated linearly in z
    /// between the nearest known cell below and above, or taken from the one side found
    /// (module docs, "Unknown slices"). 0 = off.
    pub fn with_vertical_search(mut self, cells: usize) -> Self {
        self.vertical_search = cells.min(usize::from(u16::MAX)) as u16;
        self
    }

    /// Interpolates each cell linearly in z between the two slices whose centres enclose the
    /// endpoint's height (trilinear M; the gradient stays ∂M/∂x, ∂M/∂y), instead of reading
    /// the one slice containing it; an unknown cell takes the other slice's value. A tilted wall
    /// then moves smoothly with z instead of in steps of one cell.
    pub fn with_z_interpolation(mut self, on: bool) -> Self {
        self.interpolate_z = on;
        self
    }

    /// The tree being viewed.
    pub fn tree(&self) -> &OcTree {
        self.tree
    }

    /// Depth of the deepest existing node on `key`'s path (16 = a leaf at full resolution, less
    /// for a pruned leaf or where the path ends in unknown space); `None` for an empty tree.
    pub fn deepest_existing_depth(&self, key: OcTreeKey) -> Option<u8> {
        if let Some(found) = self.tree.search(key, TREE_DEPTH) {
            return Some(found.depth);
        }
        if self.tree.is_empty() {
            return None;
        }
        // Existence is monotone along the path: the root exists, depth 16 does not.
        let (mut lo, mut hi) = (0u8, TREE_DEPTH);
        while hi - lo > 1 {
            let mid = (lo + hi) / 2;
            if self.tree.search(key, mid).is_some() {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        Some(lo)
    }

    /// The lattice level an endpoint is sampled on: `level`, or with widening the level of the
    /// deepest existing node containing the endpoint when that is coarser (up to the cap).
    /// `None` for a point outside the tree's extent (or non-finite).
    #[inline]
    fn sampling_level(&self, point_in_map: &Vec3, level: usize) -> Option<usize> {
        let keys = self.tree.key_space();
        let Some(cap) = self.widen_to else {
            let inside = point_in_map.iter().all(|&c| keys.contains_coord(c));
            return inside.then_some(level);
        };
        let key = OcTreeKey([
            keys.coord_to_key_checked(point_in_map.x).ok()?,
            keys.coord_to_key_checked(point_in_map.y).ok()?,
            keys.coord_to_key_checked(point_in_map.z).ok()?,
        ]);
        let cached = self.cache.borrow().deepest.get(&pack(0, key)).copied();
        let deepest = cached.unwrap_or_else(|| {
            let depth = self.deepest_existing_depth(key);
            self.cache.borrow_mut().deepest.insert(pack(0, key), depth);
            depth
        });
        let widened = deepest.map_or(level, |depth| usize::from(TREE_DEPTH - depth));
        Some(level.max(widened.min(cap)))
    }

    /// Occupancy probability of the node at `level` holding depth-16 key `key` (`None` if
    /// unknown).
    fn node_probability(&self, key: OcTreeKey, level: usize) -> Option<f64> {
        self.cache
            .borrow_mut()
            .cells
            .probability(self.tree, key, level)
    }

    /// The cell's value, or for an unknown cell the column's nearest known values below and
    /// above (up to `vertical_search` cells of the level), interpolated in z; 0.5 if none.
    fn column_probability(&self, key: OcTreeKey, level: usize) -> f64 {
        if let Some(p) = self.node_probability(key, level) {
            return p;
        }
        let step = 1i32 << level;
        let find = |dir: i32| {
            (1..=i32::from(self.vertical_search)).find_map(|n| {
                let kz = u16::try_from(i32::from(key[2]) + dir * n * step).ok()?;
                let p = self.node_probability(OcTreeKey([key[0], key[1], kz]), level)?;
                Some((f64::from(n), p))
            })
        };
        match (find(-1), find(1)) {
            (Some((nb, pb)), Some((na, pa))) => (na * pb + nb * pa) / (na + nb),
            (Some((_, p)), None) | (None, Some((_, p))) => p,
            (None, None) => 0.5,
        }
    }
}

impl OctreeMap<'_> {
    /// Cell `(ix, iy)` at `level` interpolated in z between the slices centred below and above
    /// `z` (see [`OctreeMap::with_z_interpolation`]).
    fn z_interpolated(&self, ix: i64, iy: i64, level: usize, z: f64) -> f64 {
        let slices = ZSlices::around(z, self.cell_spacing(level), level);
        blend_column(ix, iy, level, slices.as_ref(), |key| {
            if self.vertical_search == 0 {
                self.node_probability(key, level)
            } else {
                Some(self.column_probability(key, level))
            }
        })
    }

    /// [`sample_lattice`] with z interpolation and no vertical search (the pipeline's default),
    /// the cache borrowed once for the eight cells and the slices found once: same values.
    fn sample_z_interpolated(&self, point_in_map: &Vec3, level: usize) -> Option<MapSample> {
        if level >= self.lattice_levels() {
            return None;
        }
        let s = self.cell_spacing(level);
        let slices = ZSlices::around(point_in_map.z, s, level);
        let mut cache = self.cache.borrow_mut();
        bilinear_sample(point_in_map.x, point_in_map.y, s, |ix, iy| {
            blend_column(ix, iy, level, slices.as_ref(), |key| {
                cache.cells.probability(self.tree, key, level)
            })
        })
    }
}

impl OctreeMap<'_> {
    /// The four blended cells around `(ix, iy)` (bilinear order) at `level` and height `z`,
    /// from endpoint `index`'s last sample when it was read at the same place.
    #[inline]
    fn endpoint_cells(&self, index: usize, ix: i64, iy: i64, level: usize, z: f64) -> [f64; 4] {
        let place = Place {
            level,
            ix,
            iy,
            z_bits: z.to_bits(),
        };
        let mut memo = self.endpoints.borrow_mut();
        if memo.places.get(index) == Some(&place) {
            return memo.cells[index];
        }
        self.read_endpoint_cells(&mut memo, index, place, z)
    }

    /// [`OctreeMap::endpoint_cells`] for a sample at a new place: each of the four columns is
    /// taken from the endpoint's own last reads or the previous endpoint's where those lie
    /// between the same slices and include it (same key, same value), else read through the
    /// brick cache.
    #[inline(never)]
    fn read_endpoint_cells(
        &self,
        memo: &mut EndpointMemo,
        index: usize,
        place: Place,
        z: f64,
    ) -> [f64; 4] {
        memo.reserve_for(index);
        let Place { level, ix, iy, .. } = place;
        let slices = ZSlices::around(z, self.cell_spacing(level), level);
        let slice_keys = slices.as_ref().map(|s| (s.below, s.above));
        let mut columns = [[f64::NAN; 2]; 4];
        let mut missing = memo.take_shared_columns(index, place, slice_keys, &mut columns, 0b1111);
        if missing != 0 && index > 0 {
            missing = memo.take_shared_columns(index - 1, place, slice_keys, &mut columns, missing);
        }
        if let (Some(slices), true) = (&slices, missing != 0) {
            // read_column's reads, with the four cells' keys found once.
            let kx = [cell_key(ix, level), cell_key(ix + 1, level)];
            let ky = [cell_key(iy, level), cell_key(iy + 1, level)];
            let mut cache = self.cache.borrow_mut();
            for (k, column) in columns.iter_mut().enumerate() {
                let (Some(x), Some(y)) = (kx[k & 1], ky[k >> 1]) else {
                    continue;
                };
                if missing & (1 << k) != 0 {
                    let mut slice = |kz: Option<u16>| {
                        kz.and_then(|z| {
                            cache
                                .cells
                                .probability(self.tree, OcTreeKey([x, y, z]), level)
                        })
                        .unwrap_or(f64::NAN)
                    };
                    let below = slice(slices.below);
                    *column = [below, slice(slices.above)];
                }
            }
        }
        let cells = columns.map(|column| blend_read(slices.as_ref(), column));
        memo.places[index] = place;
        memo.cells[index] = cells;
        memo.reads[index] = ColumnReads {
            slice_keys,
            columns,
        };
        cells
    }
}

/// Cell `(ix, iy)` at `level` blended in z between `slices`, each slice's node read by `read`
/// (`None` = unknown); 0.5 beyond the tree or without slices.
fn blend_column(
    ix: i64,
    iy: i64,
    level: usize,
    slices: Option<&ZSlices>,
    read: impl FnMut(OcTreeKey) -> Option<f64>,
) -> f64 {
    blend_read(slices, read_column(ix, iy, level, slices, read))
}

/// A column read by [`read_column`] blended in z; 0.5 without slices.
fn blend_read(slices: Option<&ZSlices>, [below, above]: [f64; 2]) -> f64 {
    slices.map_or(0.5, |s| s.blend(known(below), known(above)))
}

/// The reads of [`blend_column`] before blending: the column's slice below and above (NaN =
/// unknown, or the column beyond the tree or without slices, which blends to 0.5 alike).
fn read_column(
    ix: i64,
    iy: i64,
    level: usize,
    slices: Option<&ZSlices>,
    mut read: impl FnMut(OcTreeKey) -> Option<f64>,
) -> [f64; 2] {
    let (Some(kx), Some(ky), Some(slices)) = (cell_key(ix, level), cell_key(iy, level), slices)
    else {
        return [f64::NAN; 2];
    };
    let mut slice = |kz: Option<u16>| {
        kz.and_then(|kz| read(OcTreeKey([kx, ky, kz])))
            .unwrap_or(f64::NAN)
    };
    let below = slice(slices.below);
    [below, slice(slices.above)]
}

/// A slice value read by [`read_column`]: `None` for unknown.
fn known(p: f64) -> Option<f64> {
    (!p.is_nan()).then_some(p)
}

/// The two slices of cells at one level whose centres enclose a height: their z keys (`None`
/// beyond the tree) and the weight of the upper one.
struct ZSlices {
    below: Option<u16>,
    above: Option<u16>,
    above_weight: f64,
}

impl ZSlices {
    /// The slices around height `z` (m) at spacing `s`; `None` for a non-finite or absurd `z`.
    fn around(z: f64, s: f64, level: usize) -> Option<Self> {
        let w = z / s - 0.5;
        if !w.is_finite() {
            return None;
        }
        let w0 = floor_i64(w);
        if w0.unsigned_abs() > u64::from(TREE_MAX_VAL) {
            return None;
        }
        Some(Self {
            below: cell_key(w0, level),
            above: cell_key(w0 + 1, level),
            above_weight: w - w0 as f64,
        })
    }

    /// Linear in z between the two slices' values; one known slice gives its value, none 0.5.
    fn blend(&self, below: Option<f64>, above: Option<f64>) -> f64 {
        let f = self.above_weight;
        match (below, above) {
            (Some(below), Some(above)) => (1.0 - f) * below + f * above,
            (Some(p), None) | (None, Some(p)) => p,
            (None, None) => 0.5,
        }
    }
}

/// Key of lattice cell `index` at `level` on one axis, if inside the tree's extent.
fn cell_key(index: i64, level: usize) -> Option<u16> {
    let key = index.checked_mul(1i64 << level)? + i64::from(TREE_MAX_VAL);
    u16::try_from(key).ok()
}

impl CellLattice for OctreeMap<'_> {
    /// Levels 0 … 15 (depths 16 … 1): what the unknown-space widening may reach.
    fn lattice_levels(&self) -> usize {
        MAX_LATTICE_LEVEL + 1
    }

    fn cell_spacing(&self, level: usize) -> f64 {
        if level > MAX_LATTICE_LEVEL {
            return f64::NAN;
        }
        self.tree.key_space().node_size(TREE_DEPTH - level as u8)
    }

    fn cell_probability(&self, ix: i64, iy: i64, level: usize, z: f64) -> f64 {
        if level > MAX_LATTICE_LEVEL {
            return 0.5;
        }
        if self.interpolate_z {
            return self.z_interpolated(ix, iy, level, z);
        }
        let Ok(kz) = self.tree.key_space().coord_to_key_checked(z) else {
            return 0.5;
        };
        let (Some(kx), Some(ky)) = (cell_key(ix, level), cell_key(iy, level)) else {
            return 0.5;
        };
        // The z key is not aligned to the level: search() finds the node containing it.
        let key = OcTreeKey([kx, ky, kz]);
        if self.vertical_search == 0 {
            return self.node_probability(key, level).unwrap_or(0.5);
        }
        self.column_probability(key, level)
    }
}

impl InterpolatedMap for OctreeMap<'_> {
    fn levels(&self) -> usize {
        self.levels
    }

    /// `None` for a level ≥ L, a non-finite point or one beyond the tree's extent.
    fn sample(&self, point_in_map: &Vec3, level: usize) -> Option<MapSample> {
        if level >= self.levels {
            return None;
        }
        let used = self.sampling_level(point_in_map, level)?;
        if self.interpolate_z && self.vertical_search == 0 {
            return self.sample_z_interpolated(point_in_map, used);
        }
        sample_lattice(self, point_in_map, used)
    }

    /// [`OctreeMap::sample`]; on the default path (z interpolation, no vertical search) the
    /// four cells are kept per endpoint and reused while the endpoint stays between the same
    /// cell centres: same values, without the cell reads.
    #[inline]
    fn sample_endpoint(
        &self,
        index: usize,
        point_in_map: &Vec3,
        level: usize,
    ) -> Option<MapSample> {
        if level >= self.levels {
            return None;
        }
        let used = self.sampling_level(point_in_map, level)?;
        if !(self.interpolate_z && self.vertical_search == 0) {
            return sample_lattice(self, point_in_map, used);
        }
        if used >= self.lattice_levels() {
            return None;
        }
        let s = self.cell_spacing(used);
        let (ix, iy, fx, fy) = bilinear_cell(point_in_map.x, point_in_map.y, s)?;
        let cells = self.endpoint_cells(index, ix, iy, used, point_in_map.z);
        Some(bilinear(fx, fy, cells, s))
    }

    /// The same view of the same tree with empty caches (they only save reads).
    fn fork(&self) -> Option<Box<dyn InterpolatedMap + Send + '_>> {
        Some(Box::new(OctreeMap {
            cache: RefCell::default(),
            endpoints: RefCell::default(),
            ..*self
        }))
    }
}

#[cfg(test)]
#[path = "octree_map_tests.rs"]
mod tests;
