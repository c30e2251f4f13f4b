//! OctoMap's `insertPointCloudRays` and `insertRay`: rays applied one at a time, key by key,
//! without the de-duplication of `insertPointCloud` (docs/octomap-compat.md §7.4).
//!
//! Entry points: [`OcTree::insert_point_cloud_rays`], [`OcTree::insert_ray`].

use super::options::cut_at_range;
use crate::octree::octomath::{Point3f, Vector3};
use crate::octree::tree::OcTree;
use crate::Result;

impl OcTree {
    /// OctoMap `insertPointCloudRays`: per point, a miss for every ray cell and a hit for the
    /// endpoint, without de-duplication (so later rays can clear earlier endpoints). OctoMap
    /// ignores `maxrange` here, so this takes none. Returns the number of rays that failed.
    pub fn insert_point_cloud_rays(
        &mut self,
        points: &[Point3f],
        origin: Point3f,
        lazy: bool,
    ) -> usize {
        let mut ray = Vec::new();
        let mut failed = 0;
        for &p in points {
            if self.compute_ray_keys(origin, p, &mut ray).is_err() {
                failed += 1;
                continue;
            }
            for &k in &ray {
                self.integrate(k, false, lazy);
            }
            if let Ok(k) = self.keys.point_to_key_checked(p) {
                self.integrate(k, true, lazy);
            }
        }
        failed
    }

    /// OctoMap `insertRay(origin, end, maxrange, lazy_eval)`: misses along the ray and a hit at
    /// `end`; beyond `max_range` (m, > 0 to take effect) the ray is cut and no hit is made.
    ///
    /// # Errors
    /// An endpoint that is non-finite or out of bounds (nothing is inserted).
    pub fn insert_ray(
        &mut self,
        origin: Point3f,
        end: Point3f,
        max_range: f64,
        lazy: bool,
    ) -> Result<()> {
        let mut ray = Vec::new();
        if max_range > 0.0 && end.sub(origin).norm() > max_range {
            let cut = cut_at_range(origin, end, max_range);
            self.compute_ray_keys(origin, cut, &mut ray)?;
            ray.iter().for_each(|&k| {
                self.integrate(k, false, lazy);
            });
            return Ok(());
        }
        self.compute_ray_keys(origin, end, &mut ray)?;
        for &k in &ray {
            self.integrate(k, false, lazy);
        }
        let k = self.keys.point_to_key_checked(end)?;
        self.integrate(k, true, lazy);
        Ok(())
    }
}
