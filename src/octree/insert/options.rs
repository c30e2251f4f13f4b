//! [`InsertOptions`], and what a finite `max_range` does to a point: [`cut_at_range`], the end
//! point OctoMap's `computeUpdate` and `insertRay` trace instead of a point beyond the range
//! (docs/octomap-compat.md §7.1, §7.4).
//!
//! Entry points: [`InsertOptions`], [`cut_at_range`].

use crate::octree::octomath::{Point3f, Vector3};

/// Options of [`OcTree::insert_point_cloud`](crate::octree::OcTree::insert_point_cloud)
/// (OctoMap's `maxrange`, `lazy_eval`, `discretize`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InsertOptions {
    /// Maximum range (m): beyond it a point only clears free space up to this distance and
    /// marks nothing occupied. Negative = unlimited (OctoMap's -1); 0 = every point is beyond.
    pub max_range: f64,
    /// Skip the inner-node refresh (call `update_inner_occupancy` + `prune` afterwards).
    pub lazy: bool,
    /// Insert one ray per distinct endpoint cell, from the cell center (`computeDiscreteUpdate`).
    pub discretize: bool,
}

impl Default for InsertOptions {
    fn default() -> Self {
        InsertOptions {
            max_range: -1.0,
            lazy: false,
            discretize: false,
        }
    }
}

/// computeUpdate's cut end point: `origin + normalized(p - origin) * (f32) max_range`.
pub(super) fn cut_at_range(origin: Point3f, p: Point3f, max_range: f64) -> Point3f {
    let d = p.sub(origin).normalized();
    let r = max_range as f32;
    [
        origin[0] + d[0] * r,
        origin[1] + d[1] * r,
        origin[2] + d[2] * r,
    ]
}
