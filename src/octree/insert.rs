//! Scan insertion: OctoMap's `computeUpdate` / `computeDiscreteUpdate` + `insertPointCloud`,
//! `insertPointCloudRays` and `insertRay` (spec §6), with the 1.9.7 bounding-box semantics.
//!
//! The free and occupied key *sets* are all that matters for the result (spec §6.2: each cell is
//! updated once per call and the final tree is independent of the update order), so we build
//! them as sorted, de-duplicated vectors instead of hash sets.
//!
//! Entry points: [`OcTree::insert_point_cloud`], [`OcTree::compute_update`],
//! [`OcTree::insert_point_cloud_rays`], [`OcTree::insert_ray`], [`InsertOptions`].

use super::key::{OcTreeKey, Point3f};
use super::ray::{normalized, norm, sub, trace_ray};
use super::tree::OcTree;
use crate::Result;

/// Options of [`OcTree::insert_point_cloud`] (OctoMap's `maxrange`, `lazy_eval`, `discretize`).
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
        InsertOptions { max_range: -1.0, lazy: false, discretize: false }
    }
}

/// The two disjoint key sets of one scan (OctoMap's `free_cells` / `occupied_cells`).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct KeyUpdate {
    /// Cells traversed by a ray and not an endpoint (sorted, distinct).
    pub free: Vec<OcTreeKey>,
    /// Endpoint cells (sorted, distinct).
    pub occupied: Vec<OcTreeKey>,
    /// Points skipped because a coordinate was NaN or infinite.
    pub skipped_non_finite: usize,
}

#[inline]
fn pack(k: OcTreeKey) -> u64 {
    // z-major so the sorted order walks the tree roughly along paths; any order is valid.
    (u64::from(k[2]) << 32) | (u64::from(k[1]) << 16) | u64::from(k[0])
}

fn sort_dedup(keys: &mut Vec<OcTreeKey>) {
    keys.sort_unstable_by_key(|&k| pack(k));
    keys.dedup();
}

/// Removes from sorted `free` every key present in sorted `occupied` ("occupied wins").
fn remove_occupied(free: &mut Vec<OcTreeKey>, occupied: &[OcTreeKey]) {
    let mut j = 0;
    free.retain(|&k| {
        let pk = pack(k);
        while j < occupied.len() && pack(occupied[j]) < pk {
            j += 1;
        }
        !(j < occupied.len() && occupied[j] == k)
    });
}

fn is_finite(p: &Point3f) -> bool {
    p.iter().all(|c| c.is_finite())
}

impl OcTree {
    /// OctoMap `computeUpdate` (or `computeDiscreteUpdate` with `discretize`): the free and
    /// occupied key sets of a scan from `origin` (m, map frame). Non-finite points are skipped
    /// and counted (OctoMap drops them too, except that its discretized path maps them to the
    /// origin cell through an undefined cast — we do not copy that).
    pub fn compute_update(&self, points: &[Point3f], origin: Point3f, opts: &InsertOptions) -> KeyUpdate {
        let mut up = KeyUpdate::default();
        let finite: Vec<Point3f>;
        let mut cloud: &[Point3f] = points;
        if points.iter().any(|p| !is_finite(p)) {
            finite = points.iter().copied().filter(is_finite).collect();
            up.skipped_non_finite = points.len() - finite.len();
            cloud = &finite;
        }
        let discrete: Vec<Point3f>;
        if opts.discretize {
            discrete = self.discretize(cloud);
            cloud = &discrete;
        }
        for &p in cloud {
            self.collect_point(p, origin, opts.max_range, &mut up);
        }
        sort_dedup(&mut up.occupied);
        sort_dedup(&mut up.free);
        remove_occupied(&mut up.free, &up.occupied);
        up
    }

    /// `computeDiscreteUpdate`'s cloud: centers of the distinct (unchecked) endpoint keys, in
    /// first-occurrence order.
    fn discretize(&self, cloud: &[Point3f]) -> Vec<Point3f> {
        let mut seen = std::collections::HashSet::with_capacity(cloud.len());
        cloud
            .iter()
            .map(|&p| self.keys.point_to_key(p))
            .filter(|&k| seen.insert(k))
            .map(|k| self.keys.key_to_point(k))
            .collect()
    }

    fn collect_point(&self, p: Point3f, origin: Point3f, max_range: f64, up: &mut KeyUpdate) {
        let in_range = max_range < 0.0 || norm(sub(p, origin)) <= max_range;
        if let Some(bbx) = self.bbx {
            if !(bbx.contains_point(p) && in_range) {
                return;
            }
            if let Ok(k) = self.keys.point_to_key_checked(p) {
                up.occupied.push(k);
            }
            let mut ray = Vec::new();
            if self.compute_ray_keys(origin, p, &mut ray).is_ok() {
                let inside = ray.iter().rev().take_while(|&&k| bbx.contains_key(k));
                up.free.extend(inside);
            }
            return;
        }
        if in_range {
            self.push_ray(origin, p, &mut up.free);
            if let Ok(k) = self.keys.point_to_key_checked(p) {
                up.occupied.push(k);
            }
        } else {
            let d = normalized(sub(p, origin));
            let r = max_range as f32;
            let end = [origin[0] + d[0] * r, origin[1] + d[1] * r, origin[2] + d[2] * r];
            self.push_ray(origin, end, &mut up.free);
        }
    }

    /// Appends computeRayKeys(origin, end) to `out`; nothing if either end is invalid.
    fn push_ray(&self, origin: Point3f, end: Point3f, out: &mut Vec<OcTreeKey>) {
        let (Ok(ko), Ok(ke)) = (self.keys.point_to_key_checked(origin), self.keys.point_to_key_checked(end)) else {
            return;
        };
        trace_ray(&self.keys, origin, end, ko, ke, |k| out.push(k));
    }

    /// OctoMap `insertPointCloud(scan, sensor_origin, maxrange, lazy_eval, discretize)`: every
    /// free cell gets one miss, every endpoint cell one hit. Returns the key sets used.
    pub fn insert_point_cloud(&mut self, points: &[Point3f], origin: Point3f, opts: &InsertOptions) -> KeyUpdate {
        let up = self.compute_update(points, origin, opts);
        self.apply_update(&up, opts.lazy);
        up
    }

    /// Applies a [`KeyUpdate`]: a miss per free key, then a hit per occupied key.
    pub fn apply_update(&mut self, up: &KeyUpdate, lazy: bool) {
        for &k in &up.free {
            self.integrate(k, false, lazy);
        }
        for &k in &up.occupied {
            self.integrate(k, true, lazy);
        }
    }

    /// OctoMap `insertPointCloudRays`: per point, a miss for every ray cell and a hit for the
    /// endpoint, without de-duplication (so later rays can clear earlier endpoints). OctoMap
    /// ignores `maxrange` here, so this takes none. Returns the number of rays that failed.
    pub fn insert_point_cloud_rays(&mut self, points: &[Point3f], origin: Point3f, lazy: bool) -> usize {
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
    pub fn insert_ray(&mut self, origin: Point3f, end: Point3f, max_range: f64, lazy: bool) -> Result<()> {
        let v = sub(end, origin);
        let mut ray = Vec::new();
        if max_range > 0.0 && norm(v) > max_range {
            let d = normalized(v);
            let r = max_range as f32;
            let cut = [origin[0] + d[0] * r, origin[1] + d[1] * r, origin[2] + d[2] * r];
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
