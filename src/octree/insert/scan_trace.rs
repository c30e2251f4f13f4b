//! The free and occupied key sets of one scan without a bounding box: endpoints first
//! ("occupied wins"), then every ray traced into a bitmap over the scan's key box
//! ([`ScanKeySets`]), read out in Morton order by [`for_each_sorted`].
//!
//! The parallel variant splits the rays into one chunk per rayon thread; each thread traces its
//! chunk into its own sets (holding all endpoints), and the read-out unites the free sets. Sets
//! do not depend on the order of insertion, so both variants give the same keys.
//!
//! Entry points: [`OcTree::trace_scan`], [`ScanTrace`].

use rayon::prelude::*;

use super::keyset::{count_keys, for_each_sorted, ScanKeySets};
use super::options::cut_at_range;
use crate::octree::key::OcTreeKey;
use crate::octree::octomath::{Point3f, Vector3};
use crate::octree::ray::RayWalk;
use crate::octree::tree::OcTree;

/// Fewest rays per thread worth a parallel split.
const MIN_RAYS_PER_THREAD: usize = 2048;

/// The traced key sets of one scan (one per tracing thread).
pub(crate) struct ScanTrace {
    sets: Vec<ScanKeySets>,
}

impl ScanTrace {
    /// Calls `emit(code, occupied)` for every key in ascending Morton order.
    pub fn for_each_sorted(&self, emit: impl FnMut(u64, bool)) {
        for_each_sorted(&self.sets, emit);
    }

    /// The number of keys [`ScanTrace::for_each_sorted`] emits, when cheap to count (one set).
    pub fn len(&self) -> Option<usize> {
        count_keys(&self.sets)
    }
}

/// The scan's rays (cut end point and its key), endpoint keys and the padded key box.
struct ScanRays {
    origin_key: Option<OcTreeKey>,
    rays: Vec<(Point3f, OcTreeKey)>,
    ends: Vec<OcTreeKey>,
    lo: OcTreeKey,
    hi: OcTreeKey,
}

impl OcTree {
    /// Endpoint keys and rays of `cloud` from `origin` (computeUpdate's loop without the DDA).
    fn scan_rays(&self, cloud: &[Point3f], origin: Point3f, max_range: f64) -> Option<ScanRays> {
        let ko = self.keys.point_to_key_checked(origin).ok();
        let mut rays: Vec<(Point3f, OcTreeKey)> = Vec::with_capacity(cloud.len());
        let mut ends: Vec<OcTreeKey> = Vec::with_capacity(cloud.len());
        let (mut lo, mut hi) = ko.map_or(([u16::MAX; 3], [0; 3]), |k| (k.0, k.0));
        let mut grow = |k: OcTreeKey| {
            for i in 0..3 {
                lo[i] = lo[i].min(k[i]);
                hi[i] = hi[i].max(k[i]);
            }
        };
        for &p in cloud {
            let in_range = max_range < 0.0 || p.sub(origin).norm() <= max_range;
            let end = if in_range {
                p
            } else {
                cut_at_range(origin, p, max_range)
            };
            if in_range {
                if let Ok(k) = self.keys.point_to_key_checked(p) {
                    ends.push(k);
                    grow(k);
                }
            }
            if let (Some(_), Ok(ke)) = (ko, self.keys.point_to_key_checked(end)) {
                rays.push((end, ke));
                grow(ke);
            }
        }
        if lo[0] > hi[0] {
            return None;
        }
        let pad = |v: u16, d: i32| (i32::from(v) + d).clamp(0, 65535) as u16;
        Some(ScanRays {
            origin_key: ko,
            rays,
            ends,
            lo: OcTreeKey(lo.map(|v| pad(v, -1))),
            hi: OcTreeKey(hi.map(|v| pad(v, 1))),
        })
    }

    /// Sets holding every endpoint, then the free cells of `rays`.
    fn trace_into_sets(
        &self,
        s: &ScanRays,
        rays: &[(Point3f, OcTreeKey)],
        origin: Point3f,
    ) -> ScanKeySets {
        let mut sets = ScanKeySets::new(s.lo, s.hi);
        for &k in &s.ends {
            sets.insert_occupied(k);
        }
        if let Some(ko) = s.origin_key {
            for &(end, ke) in rays {
                if let Some(walk) = RayWalk::start(&self.keys, origin, end, ko, ke) {
                    sets.insert_free_unless_occupied(ko);
                    sets.trace_free(walk);
                }
            }
        }
        sets
    }

    /// The no-bounding-box key sets of a scan; with `parallel`, the rays are traced on the
    /// current rayon pool's threads (identical sets).
    pub(crate) fn trace_scan(
        &self,
        cloud: &[Point3f],
        origin: Point3f,
        max_range: f64,
        parallel: bool,
    ) -> ScanTrace {
        let Some(s) = self.scan_rays(cloud, origin, max_range) else {
            return ScanTrace { sets: Vec::new() };
        };
        let threads = if parallel {
            rayon::current_num_threads().min(s.rays.len() / MIN_RAYS_PER_THREAD)
        } else {
            1
        };
        if threads < 2 {
            let sets = vec![self.trace_into_sets(&s, &s.rays, origin)];
            return ScanTrace { sets };
        }
        let chunk = s.rays.len().div_ceil(threads);
        let sets = s
            .rays
            .par_chunks(chunk)
            .map(|rays| self.trace_into_sets(&s, rays, origin))
            .collect();
        ScanTrace { sets }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::octree::InsertOptions;
    use rand::{Rng, SeedableRng};

    /// A cloud on a noisy sphere shell around `origin` (enough rays for a parallel split).
    fn shell(r: &mut rand::rngs::StdRng, n: usize, radius: f32) -> Vec<Point3f> {
        (0..n)
            .map(|_| {
                let d: Point3f = std::array::from_fn(|_| r.random_range(-1.0f32..1.0));
                let len = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt().max(1e-3);
                let s = radius * r.random_range(0.6f32..1.0) / len;
                [d[0] * s, d[1] * s, d[2] * s + 0.3]
            })
            .collect()
    }

    /// Parallel tracing (2 threads) and the serial path give byte-identical trees; so do the
    /// leaf fast path (no change detection) and the generic path (change detection on).
    #[test]
    fn parallel_and_serial_trees_are_identical() {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(2)
            .build()
            .unwrap();
        let mut r = rand::rngs::StdRng::seed_from_u64(11);
        let mut serial = OcTree::new(0.05).unwrap();
        let mut par = serial.clone();
        let mut tracked = serial.clone();
        tracked.enable_change_detection(true);
        for scan in 0..6 {
            let cloud = shell(&mut r, 6000, 3.0);
            let origin = [0.1 * scan as f32, 0.0, 0.2];
            let opts = InsertOptions {
                max_range: [-1.0, 2.5][scan % 2],
                ..Default::default()
            };
            let a = serial.insert_point_cloud(&cloud, origin, &opts);
            let b = pool.install(|| par.insert_point_cloud_parallel(&cloud, origin, &opts));
            tracked.insert_point_cloud(&cloud, origin, &opts);
            assert_eq!(a, b, "scan {scan}");
            assert_eq!(serial.write_ot(), par.write_ot(), "scan {scan}");
            assert_eq!(serial.write_ot(), tracked.write_ot(), "scan {scan}");
            assert_eq!(serial.size(), par.size());
        }
        assert_eq!(serial.write_bt_const(), par.write_bt_const());
    }
}
