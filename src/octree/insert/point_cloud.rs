//! OctoMap's `insertPointCloud(points, origin, maxrange, lazy, discretize)`: every free cell of
//! the scan gets one miss and every endpoint cell one hit, applied as one Morton-ordered batch
//! (docs/octomap-compat.md §7.2), single-threaded or with the rays traced in parallel.
//!
//! Entry points: [`OcTree::insert_point_cloud`], [`OcTree::insert_point_cloud_parallel`],
//! [`OcTree::apply_update`], [`InsertStats`].

use super::compute_update::{Collected, KeyUpdate};
use super::options::InsertOptions;
use crate::octree::octomath::Point3f;
use crate::octree::tree::OcTree;
use crate::octree::update::BatchItem;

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

impl OcTree {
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
    pub(super) fn apply_collected(
        &mut self,
        codes: &Collected,
        skipped: usize,
        lazy: bool,
    ) -> InsertStats {
        let (items, stats) = self.batch_items(codes, skipped);
        self.update_batch(&items, lazy);
        stats
    }

    /// The batch of [`OcTree::apply_collected`] (a miss per free key, a hit per occupied key,
    /// in Morton order) and its counts, read out of the sets once.
    pub(super) fn batch_items(
        &self,
        codes: &Collected,
        skipped: usize,
    ) -> (Vec<BatchItem>, InsertStats) {
        let (hit, miss) = (self.params.prob_hit_log, self.params.prob_miss_log);
        let mut stats = InsertStats {
            skipped_non_finite: skipped,
            ..Default::default()
        };
        let mut items = Vec::with_capacity(codes.len().unwrap_or(0));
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
        (items, stats)
    }

    /// Applies a [`KeyUpdate`]: a miss per free key and a hit per occupied key, in one
    /// Morton-ordered batch (the sets are disjoint, so this equals OctoMap's two loops).
    pub fn apply_update(&mut self, up: &KeyUpdate, lazy: bool) {
        let codes = Collected::from_key_update(up);
        self.apply_collected(&codes, 0, lazy);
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
