//! [`OcTree`]: the occupancy octree (OctoMap's `OcTree`) and its small accessors.
//!
//! The operations live in the sibling modules by concept: `update` (updateNode, setNodeValue,
//! updateInnerOccupancy, the batched update; prune, expand, toMaxLikelihood, deleteNode), `ray`
//! (computeRayKeys, castRay), `insert` (point clouds, rays, bounding box), `query` (search,
//! bricks, iterators, statistics, the 2D slice) and `io` (file formats), on the arena of
//! `storage`.
//!
//! Entry points: [`OcTree`] (`new`, `resolution`, `key_space`, `params`, `size`, `clear`,
//! change detection, `set_bbx`), [`BoundingBox`].

use std::collections::HashMap;

use super::key::{KeySpace, OcTreeKey};
use super::octomath::Point3f;
use super::params::OccupancyParams;
use super::storage::Storage;
use crate::Result;

/// An OctoMap 1.9.7-compatible occupancy octree (depth 16, f32 log-odds per node).
///
/// Not internally synchronised: `&self` methods (search, cast_ray, iterators, writers of
/// `_const` files) may run concurrently from many threads; `&mut self` methods need exclusive
/// access, which the borrow checker enforces.
#[derive(Clone, Debug)]
pub struct OcTree {
    pub(crate) keys: KeySpace,
    pub(crate) params: OccupancyParams,
    pub(crate) store: Storage,
    pub(crate) change_detection: bool,
    pub(crate) changed: HashMap<OcTreeKey, bool>,
    pub(crate) bbx: Option<BoundingBox>,
    /// The insertion budget (`insert/budget.rs`).
    pub(crate) max_memory_bytes: u64,
}

/// OctoMap's update bounding box (`setBBXMin/Max`, `useBBXLimit`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoundingBox {
    /// Minimum corner (m, map frame), compared inclusively as f32.
    pub min: Point3f,
    /// Maximum corner (m, map frame), compared inclusively as f32.
    pub max: Point3f,
    /// Checked key of `min`.
    pub min_key: OcTreeKey,
    /// Checked key of `max`.
    pub max_key: OcTreeKey,
}

impl BoundingBox {
    /// OctoMap `inBBX(point)`.
    pub fn contains_point(&self, p: Point3f) -> bool {
        (0..3).all(|i| p[i] >= self.min[i] && p[i] <= self.max[i])
    }
    /// OctoMap `inBBX(key)`.
    pub fn contains_key(&self, k: OcTreeKey) -> bool {
        (0..3).all(|i| k[i] >= self.min_key[i] && k[i] <= self.max_key[i])
    }
}

impl OcTree {
    /// An empty tree with leaf edge `resolution` (m) and OctoMap's default parameters.
    ///
    /// # Errors
    /// [`crate::Error::InvalidArgument`] when `resolution` is not a finite number > 0.
    pub fn new(resolution: f64) -> Result<Self> {
        Ok(OcTree {
            keys: KeySpace::new(resolution)?,
            params: OccupancyParams::default(),
            store: Storage::new(),
            change_detection: false,
            changed: HashMap::new(),
            bbx: None,
            max_memory_bytes: super::insert::DEFAULT_MAX_MEMORY_BYTES,
        })
    }

    /// Leaf edge length (m).
    pub fn resolution(&self) -> f64 {
        self.keys.resolution()
    }

    /// OctoMap `setResolution`: changes the key space (the nodes stay, their meaning scales).
    ///
    /// # Errors
    /// [`crate::Error::InvalidArgument`] when `resolution` is not a finite number > 0.
    pub fn set_resolution(&mut self, resolution: f64) -> Result<()> {
        self.keys = KeySpace::new(resolution)?;
        Ok(())
    }

    /// Coordinate ↔ key arithmetic of this tree.
    pub fn key_space(&self) -> &KeySpace {
        &self.keys
    }

    /// The occupancy parameters (hit, miss, clamping, threshold).
    pub fn params(&self) -> &OccupancyParams {
        &self.params
    }

    /// Mutable access to the occupancy parameters.
    pub fn params_mut(&mut self) -> &mut OccupancyParams {
        &mut self.params
    }

    /// OctoMap `size()`: number of nodes, root included (0 for an empty tree).
    pub fn size(&self) -> usize {
        self.store.size
    }

    /// True when the tree has no root.
    pub fn is_empty(&self) -> bool {
        !self.store.has_root
    }

    /// OctoMap `clear()`: deletes every node.
    pub fn clear(&mut self) {
        self.store.clear();
    }

    /// Log-odds of the root, if any.
    pub fn root_value(&self) -> Option<f32> {
        self.store.has_root.then_some(self.store.root_value)
    }

    /// OctoMap `enableChangeDetection`.
    pub fn enable_change_detection(&mut self, enable: bool) {
        self.change_detection = enable;
    }

    /// OctoMap `resetChangeDetection`.
    pub fn reset_change_detection(&mut self) {
        self.changed.clear();
    }

    /// OctoMap `changedKeys`: depth-16 keys touched since the last reset; `true` = newly created.
    pub fn changed_keys(&self) -> &HashMap<OcTreeKey, bool> {
        &self.changed
    }

    /// OctoMap `useBBXLimit(false)`.
    pub fn clear_bbx(&mut self) {
        self.bbx = None;
    }

    /// OctoMap `setBBXMin/Max` + `useBBXLimit(true)` (1.9.7 semantics in `insert_point_cloud`).
    ///
    /// # Errors
    /// Non-finite or out-of-bounds corners.
    pub fn set_bbx(&mut self, min: Point3f, max: Point3f) -> Result<()> {
        let min_key = self.keys.point_to_key_checked(min)?;
        let max_key = self.keys.point_to_key_checked(max)?;
        self.bbx = Some(BoundingBox {
            min,
            max,
            min_key,
            max_key,
        });
        Ok(())
    }

    /// The active update bounding box.
    pub fn bbx(&self) -> Option<&BoundingBox> {
        self.bbx.as_ref()
    }
}

impl PartialEq for OcTree {
    /// OctoMap `operator==`: same resolution and size, and identical pre-order node sequences
    /// (depth, key, value with float `==`).
    fn eq(&self, other: &Self) -> bool {
        if self.resolution() != other.resolution() || self.size() != other.size() {
            return false;
        }
        let mut a = self.iter_tree(0);
        let mut b = other.iter_tree(0);
        loop {
            match (a.next(), b.next()) {
                (None, None) => return true,
                (Some(x), Some(y)) => {
                    if x.depth != y.depth || x.key != y.key || x.value != y.value {
                        return false;
                    }
                }
                _ => return false,
            }
        }
    }
}
