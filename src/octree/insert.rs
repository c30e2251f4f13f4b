//! Scan insertion: OctoMap's `computeUpdate` / `computeDiscreteUpdate` + `insertPointCloud`,
//! `insertPointCloudRays` and `insertRay` (spec §6), with the 1.9.7 bounding-box semantics.
//!
//! The free and occupied key *sets* are all that matters for the result (spec §6.2: each cell is
//! updated once per call and the final tree is independent of the update order), so we build
//! them as sorted, de-duplicated vectors instead of hash sets.
//!
//! Entry points: [`OcTree::insert_point_cloud`], [`OcTree::compute_update`],
//! [`OcTree::insert_point_cloud_rays`], [`OcTree::insert_ray`], [`InsertOptions`].

use super::batch::{morton, unmorton, BatchItem};
use super::key::{OcTreeKey, Point3f};
use super::ray::{norm, normalized, sub, trace_ray};
use super::scan_keys::ScanTrace;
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
        InsertOptions {
            max_range: -1.0,
            lazy: false,
            discretize: false,
        }
    }
}

/// What [`OcTree::insert_point_cloud`] did.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct InsertStats {
    /// Distinct free cells updated (misses).
    pub free: usize,
    /// Distinct endpoint cells updated (hits).
    pub occupied: usize,
    /// Points skipped because a coordinate was NaN or infinite.
    pub skipped_non_finite: usize,
}

/// The two disjoint key sets of one scan (OctoMap's `free_cells` / `occupied_cells`).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct KeyUpdate {
    /// Cells traversed by a ray and not an endpoint (distinct, in Morton order).
    pub free: Vec<OcTreeKey>,
    /// Endpoint cells (distinct, in Morton order).
    pub occupied: Vec<OcTreeKey>,
    /// Points skipped because a coordinate was NaN or infinite.
    pub skipped_non_finite: usize,
}

fn sort_dedup(codes: &mut Vec<u64>) {
    codes.sort_unstable();
    codes.dedup();
}

/// Removes from sorted `free` every code present in sorted `occupied` ("occupied wins").
fn remove_occupied(free: &mut Vec<u64>, occupied: &[u64]) {
    let mut j = 0;
    free.retain(|&c| {
        while j < occupied.len() && occupied[j] < c {
            j += 1;
        }
        !(j < occupied.len() && occupied[j] == c)
    });
}

/// Raw (unsorted, repeated) Morton codes of one scan.
#[derive(Default)]
struct RawCodes {
    free: Vec<u64>,
    occupied: Vec<u64>,
}

/// A scan's key sets: traced bitmaps (no bounding box) or sorted code vectors (bounding box).
enum Collected {
    Traced(ScanTrace),
    Sorted(RawCodes),
}

impl Collected {
    /// Calls `emit(code, occupied)` for every key of both sets in ascending Morton order.
    fn for_each_sorted(&self, mut emit: impl FnMut(u64, bool)) {
        match self {
            Collected::Traced(t) => t.for_each_sorted(emit),
            Collected::Sorted(raw) => {
                let (free, occupied) = (&raw.free, &raw.occupied);
                let (mut i, mut j) = (0, 0);
                while i < free.len() || j < occupied.len() {
                    if j == occupied.len() || (i < free.len() && free[i] < occupied[j]) {
                        emit(free[i], false);
                        i += 1;
                    } else {
                        emit(occupied[j], true);
                        j += 1;
                    }
                }
            }
        }
    }
}

/// computeUpdate's cut end point: `origin + normalized(p - origin) * (f32) max_range`.
pub(crate) fn cut_at_range(origin: Point3f, p: Point3f, max_range: f64) -> Point3f {
    let d = normalized(sub(p, origin));
    let r = max_range as f32;
    [
        origin[0] + d[0] * r,
        origin[1] + d[1] * r,
        origin[2] + d[2] * r,
    ]
}

fn is_finite(p: &Point3f) -> bool {
    p.iter().all(|c| c.is_finite())
}

impl OcTree {
    /// OctoMap `computeUpdate` (or `computeDiscreteUpdate` with `discretize`): the free and
    /// occupied key sets of a scan from `origin` (m, map frame). Non-finite points are skipped
    /// and counted (OctoMap drops them too, except that its discretized path maps them to the
    /// origin cell through an undefined cast — we do not copy that).
    pub fn compute_update(
        &self,
        points: &[Point3f],
        origin: Point3f,
        opts: &InsertOptions,
    ) -> KeyUpdate {
        let (codes, skipped) = self.compute_codes(points, origin, opts, false);
        let mut up = KeyUpdate {
            skipped_non_finite: skipped,
            ..Default::default()
        };
        codes.for_each_sorted(|c, occupied| {
            if occupied {
                up.occupied.push(unmorton(c));
            } else {
                up.free.push(unmorton(c));
            }
        });
        up
    }

    /// The two sets, and the number of non-finite points skipped; with `parallel` the rays are
    /// traced on the current rayon pool (same sets).
    fn compute_codes(
        &self,
        points: &[Point3f],
        origin: Point3f,
        opts: &InsertOptions,
        parallel: bool,
    ) -> (Collected, usize) {
        let finite: Vec<Point3f>;
        let mut cloud: &[Point3f] = points;
        let mut skipped = 0;
        if points.iter().any(|p| !is_finite(p)) {
            finite = points.iter().copied().filter(is_finite).collect();
            skipped = points.len() - finite.len();
            cloud = &finite;
        }
        let discrete: Vec<Point3f>;
        if opts.discretize {
            discrete = self.discretize(cloud);
            cloud = &discrete;
        }
        if self.bbx.is_none() {
            let traced = self.trace_scan(cloud, origin, opts.max_range, parallel);
            return (Collected::Traced(traced), skipped);
        }
        let mut raw = RawCodes::default();
        for &p in cloud {
            self.collect_point(p, origin, opts.max_range, &mut raw);
        }
        sort_dedup(&mut raw.occupied);
        sort_dedup(&mut raw.free);
        remove_occupied(&mut raw.free, &raw.occupied);
        (Collected::Sorted(raw), skipped)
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

    fn collect_point(&self, p: Point3f, origin: Point3f, max_range: f64, up: &mut RawCodes) {
        let in_range = max_range < 0.0 || norm(sub(p, origin)) <= max_range;
        if let Some(bbx) = self.bbx {
            if !(bbx.contains_point(p) && in_range) {
                return;
            }
            if let Ok(k) = self.keys.point_to_key_checked(p) {
                up.occupied.push(morton(k));
            }
            let mut ray = Vec::new();
            if self.compute_ray_keys(origin, p, &mut ray).is_ok() {
                let inside = ray.iter().rev().take_while(|&&k| bbx.contains_key(k));
                up.free.extend(inside.map(|&k| morton(k)));
            }
            return;
        }
        if in_range {
            self.push_ray(origin, p, &mut up.free);
            if let Ok(k) = self.keys.point_to_key_checked(p) {
                up.occupied.push(morton(k));
            }
        } else {
            self.push_ray(origin, cut_at_range(origin, p, max_range), &mut up.free);
        }
    }

    /// Appends computeRayKeys(origin, end) to `out`; nothing if either end is invalid.
    fn push_ray(&self, origin: Point3f, end: Point3f, out: &mut Vec<u64>) {
        let (Ok(ko), Ok(ke)) = (
            self.keys.point_to_key_checked(origin),
            self.keys.point_to_key_checked(end),
        ) else {
            return;
        };
        trace_ray(&self.keys, origin, end, ko, ke, |k| out.push(morton(k)));
    }

    /// OctoMap `insertPointCloud(scan, sensor_origin, maxrange, lazy_eval, discretize)`: every
    /// free cell gets one miss, every endpoint cell one hit. Returns the key sets used.
    pub fn insert_point_cloud(
        &mut self,
        points: &[Point3f],
        origin: Point3f,
        opts: &InsertOptions,
    ) -> InsertStats {
        let (codes, skipped) = self.compute_codes(points, origin, opts, false);
        self.apply_collected(&codes, skipped, opts.lazy)
    }

    /// [`OcTree::insert_point_cloud`] with the rays traced on all threads of the current rayon
    /// pool (`rayon::ThreadPool::install` chooses the pool). The key sets are the same, so the
    /// tree is bit-identical to the single-threaded call's.
    pub fn insert_point_cloud_parallel(
        &mut self,
        points: &[Point3f],
        origin: Point3f,
        opts: &InsertOptions,
    ) -> InsertStats {
        let (codes, skipped) = self.compute_codes(points, origin, opts, true);
        self.apply_collected(&codes, skipped, opts.lazy)
    }

    /// A miss per free key and a hit per occupied key, in one Morton-ordered batch.
    fn apply_collected(&mut self, codes: &Collected, skipped: usize, lazy: bool) -> InsertStats {
        let (hit, miss) = (self.params.prob_hit_log, self.params.prob_miss_log);
        let mut stats = InsertStats {
            skipped_non_finite: skipped,
            ..Default::default()
        };
        let mut items = Vec::new();
        codes.for_each_sorted(|code, occupied| {
            let delta = if occupied {
                stats.occupied += 1;
                hit
            } else {
                stats.free += 1;
                miss
            };
            items.push(BatchItem { code, delta });
        });
        self.update_batch(&items, lazy);
        stats
    }

    /// Applies a [`KeyUpdate`]: a miss per free key and a hit per occupied key, in one
    /// Morton-ordered batch (the sets are disjoint, so this equals OctoMap's two loops).
    pub fn apply_update(&mut self, up: &KeyUpdate, lazy: bool) {
        let mut free: Vec<u64> = up.free.iter().map(|&k| morton(k)).collect();
        let mut occupied: Vec<u64> = up.occupied.iter().map(|&k| morton(k)).collect();
        sort_dedup(&mut free);
        sort_dedup(&mut occupied);
        remove_occupied(&mut free, &occupied);
        let codes = Collected::Sorted(RawCodes { free, occupied });
        self.apply_collected(&codes, 0, lazy);
    }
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
        let v = sub(end, origin);
        let mut ray = Vec::new();
        if max_range > 0.0 && norm(v) > max_range {
            let d = normalized(v);
            let r = max_range as f32;
            let cut = [
                origin[0] + d[0] * r,
                origin[1] + d[1] * r,
                origin[2] + d[2] * r,
            ];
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

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    /// The batched traversal must equal OctoMap's key-by-key loops on every tree.
    #[test]
    fn batch_equals_key_by_key() {
        let mut r = rand::rngs::StdRng::seed_from_u64(3);
        for case in 0..300 {
            let res = [0.1, 0.05, 0.2][case % 3];
            let mut a = OcTree::new(res).unwrap();
            a.enable_change_detection(true);
            let mut b = a.clone();
            for _ in 0..r.random_range(1..5) {
                let origin: Point3f = std::array::from_fn(|_| r.random_range(-0.5..0.5));
                let cloud: Vec<Point3f> = (0..r.random_range(1..80))
                    .map(|_| std::array::from_fn(|_| r.random_range(-2.0..2.0)))
                    .collect();
                let opts = InsertOptions {
                    max_range: [-1.0, 1.5][case % 2],
                    lazy: case % 7 == 0,
                    discretize: case % 5 == 0,
                };
                let up = a.compute_update(&cloud, origin, &opts);
                let stats = a.insert_point_cloud(&cloud, origin, &opts);
                assert_eq!(
                    (stats.free, stats.occupied),
                    (up.free.len(), up.occupied.len())
                );
                for &k in &up.free {
                    b.integrate(k, false, opts.lazy);
                }
                for &k in &up.occupied {
                    b.integrate(k, true, opts.lazy);
                }
                assert!(a == b, "case {case}");
                assert_eq!(a.changed_keys(), b.changed_keys(), "case {case}");
            }
        }
    }
}
