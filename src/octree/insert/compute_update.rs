//! A scan's two key sets, OctoMap's `computeUpdate` / `computeDiscreteUpdate`
//! (docs/octomap-compat.md §7.1–§7.3, §7.5, §7.6): traced into bitmaps without a bounding box
//! (`scan_trace.rs`), or collected ray by ray, sorted and de-duplicated with one ("occupied
//! wins"), and read out in Morton order either way.
//!
//! Entry points: [`OcTree::compute_update`] → [`KeyUpdate`]; `OcTree::compute_codes` →
//! [`Collected`] (the sets insertion applies).

use super::options::{cut_at_range, InsertOptions};
use super::scan_trace::ScanTrace;
use crate::octree::key::{morton, unmorton, OcTreeKey};
use crate::octree::octomath::{Point3f, Vector3};
use crate::octree::ray::trace_ray;
use crate::octree::tree::OcTree;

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
pub(super) struct RawCodes {
    free: Vec<u64>,
    occupied: Vec<u64>,
}

/// A scan's key sets: traced bitmaps (no bounding box) or sorted code vectors (bounding box).
pub(super) enum Collected {
    Traced(ScanTrace),
    Sorted(RawCodes),
}

impl Collected {
    /// The sets of a [`KeyUpdate`], each sorted and de-duplicated, occupied keys removed from
    /// the free set.
    pub(super) fn from_key_update(up: &KeyUpdate) -> Self {
        let mut free: Vec<u64> = up.free.iter().map(|&k| morton(k)).collect();
        let mut occupied: Vec<u64> = up.occupied.iter().map(|&k| morton(k)).collect();
        sort_dedup(&mut free);
        sort_dedup(&mut occupied);
        remove_occupied(&mut free, &occupied);
        Collected::Sorted(RawCodes { free, occupied })
    }

    /// The number of keys [`Collected::for_each_sorted`] emits, when cheap to count.
    pub(super) fn len(&self) -> Option<usize> {
        match self {
            Collected::Traced(t) => t.len(),
            Collected::Sorted(raw) => Some(raw.free.len() + raw.occupied.len()),
        }
    }

    /// Calls `emit(code, occupied)` for every key of both sets in ascending Morton order.
    pub(super) fn for_each_sorted(&self, mut emit: impl FnMut(u64, bool)) {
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
    pub(super) fn compute_codes(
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
        let in_range = max_range < 0.0 || p.sub(origin).norm() <= max_range;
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
}
