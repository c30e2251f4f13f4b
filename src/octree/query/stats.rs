//! Statistics: metric extent, volume, node and leaf counts, OctoMap's `memoryUsage` formula beside
//! the bytes we really hold (docs/octomap-compat.md §9.3, eq. (6)).
//!
//! Entry points: [`OcTree::metric_bounds`] (`metric_min`, `metric_max`, `metric_size`,
//! `volume`), [`OcTree::calc_num_nodes`], [`OcTree::num_leaf_nodes`],
//! [`OcTree::memory_usage`], [`OcTree::heap_bytes`], [`OCTOMAP_TREE_SIZEOF`],
//! [`OCTOMAP_NODE_SIZEOF`].

use crate::octree::key::{OcTreeKey, TREE_MAX_VAL};
use crate::octree::storage::NodeRef;
use crate::octree::tree::OcTree;

/// OctoMap's `sizeof(OcTreeBaseImpl<OcTreeNode, AbstractOccupancyOcTree>)` on Debian x86-64,
/// the constant term of its `memoryUsage()`.
pub const OCTOMAP_TREE_SIZEOF: usize = 320;
/// OctoMap's `sizeof(OcTreeNode)` on 64-bit (pointer + float + padding).
pub const OCTOMAP_NODE_SIZEOF: usize = 16;
/// OctoMap's child-pointer array per inner node: 8 pointers of 8 bytes.
const OCTOMAP_CHILD_ARRAY_SIZEOF: usize = 8 * 8;

impl OcTree {
    /// Metric bounding box of all leaves, `(min, max)` in m, as OctoMap's cached `calcMinMax`
    /// computes it (`min = center - size/2`, `max = min + size`); `([0; 3], [0; 3])` when empty.
    pub fn metric_bounds(&self) -> ([f64; 3], [f64; 3]) {
        if self.is_empty() {
            return ([0.0; 3], [0.0; 3]);
        }
        let mut lo = [f64::MAX; 3];
        let mut hi = [-f64::MAX; 3];
        self.walk_leafs(|key, depth, leaf| {
            if !leaf {
                return self.may_extend(key, depth, &lo, &hi);
            }
            let size = self.keys.node_size(depth);
            let half = size / 2.0;
            for i in 0..3 {
                let c = self.keys.key_to_coord_at_depth(key[i], depth);
                let x = c - half;
                if x < lo[i] {
                    lo[i] = x;
                }
                let x = x + size;
                if x > hi[i] {
                    hi[i] = x;
                }
            }
            true
        });
        (lo, hi)
    }

    /// Whether a leaf below the node (`key`, `depth` ≥ 1) could lie outside the box `lo..hi`
    /// found so far. Its leaves' bounds, however rounded, are within a few ulps of the node's
    /// exact extent, so a node inside the box by a billionth of its size cannot change it.
    fn may_extend(&self, key: OcTreeKey, depth: u8, lo: &[f64; 3], hi: &[f64; 3]) -> bool {
        let size = self.keys.node_size(depth);
        (0..3).any(|i| {
            let cell = (i32::from(key[i]) - TREE_MAX_VAL as i32) >> (16 - u32::from(depth));
            let lower = f64::from(cell) * size;
            let margin = 1e-9 * (lower.abs() + size);
            lower - margin < lo[i] || lower + size + margin > hi[i]
        })
    }

    /// OctoMap `getMetricMin` (m).
    pub fn metric_min(&self) -> [f64; 3] {
        self.metric_bounds().0
    }

    /// OctoMap `getMetricMax` (m).
    pub fn metric_max(&self) -> [f64; 3] {
        self.metric_bounds().1
    }

    /// OctoMap `getMetricSize`: `max - min` per axis (m).
    pub fn metric_size(&self) -> [f64; 3] {
        let (lo, hi) = self.metric_bounds();
        [hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]]
    }

    /// OctoMap `volume()`: product of the metric size (m³).
    pub fn volume(&self) -> f64 {
        let s = self.metric_size();
        s[0] * s[1] * s[2]
    }

    /// OctoMap `calcNumNodes()`: nodes counted by traversal (equals [`OcTree::size`]).
    pub fn calc_num_nodes(&self) -> usize {
        if self.is_empty() {
            return 0;
        }
        1 + self.count_below(NodeRef::ROOT, &mut |_| true)
    }

    /// OctoMap `getNumLeafNodes()`: nodes without children.
    pub fn num_leaf_nodes(&self) -> usize {
        self.store.num_childless()
    }

    /// Nodes at or beyond a clamping bound (`isNodeAtThreshold`), inner nodes included, as
    /// graph2tree's statistics count them.
    pub fn num_thresholded_nodes(&self) -> usize {
        let p = self.params;
        self.store.count_nodes(|v, _| p.is_at_threshold(v))
    }

    /// Leaves per depth (index = depth 0..=16).
    pub fn leaf_depth_histogram(&self) -> [usize; 17] {
        let mut h = [0; 17];
        for leaf in self.iter_leafs(0) {
            h[leaf.depth as usize] += 1;
        }
        h
    }

    /// `(occupied, free)` leaf counts under the tree's occupancy threshold.
    pub fn occupied_free_leafs(&self) -> (usize, usize) {
        let occ = self
            .iter_leafs(0)
            .filter(|l| self.params.is_occupied(l.value))
            .count();
        (occ, self.num_leaf_nodes() - occ)
    }

    fn count_below(&self, n: NodeRef, f: &mut impl FnMut(NodeRef) -> bool) -> usize {
        let mut c = 0;
        for i in 0..8 {
            if let Some(ch) = self.store.child(n, i) {
                c += usize::from(f(ch)) + self.count_below(ch, f);
            }
        }
        c
    }

    /// OctoMap `memoryUsage()` on Debian x86-64: `320 + 16·size + 64·(size − leafs)` bytes —
    /// what OctoMap *would* use for this tree (its tools print this figure).
    pub fn memory_usage(&self) -> usize {
        let n = self.size();
        let inner = n - self.num_leaf_nodes().min(n);
        OCTOMAP_TREE_SIZEOF + OCTOMAP_NODE_SIZEOF * n + OCTOMAP_CHILD_ARRAY_SIZEOF * inner
    }

    /// OctoMap `memoryUsageNode()`.
    pub fn memory_usage_node(&self) -> usize {
        OCTOMAP_NODE_SIZEOF
    }

    /// OctoMap `memoryFullGrid()`: bytes of a dense f32 grid over the metric size (0 if empty).
    /// Uses the const-path extent (`center ± size/2`), as OctoMap's const method does.
    pub fn memory_full_grid(&self) -> u64 {
        if self.is_empty() {
            return 0;
        }
        let mut lo = [f64::MAX; 3];
        let mut hi = [-f64::MAX; 3];
        self.walk_leafs(|key, depth, leaf| {
            if !leaf {
                return self.may_extend(key, depth, &lo, &hi);
            }
            let half = self.keys.node_size(depth) / 2.0;
            for i in 0..3 {
                let c = self.keys.key_to_coord_at_depth(key[i], depth);
                lo[i] = lo[i].min(c - half);
                hi[i] = hi[i].max(c + half);
            }
            true
        });
        let r = self.resolution();
        let cells = ((hi[0] - lo[0]) / r) * ((hi[1] - lo[1]) / r) * ((hi[2] - lo[2]) / r);
        (cells * 4.0) as u64
    }

    /// Bytes this tree really holds: the struct, the node arenas (allocated capacity) and the
    /// change-detection map's entries.
    pub fn heap_bytes(&self) -> usize {
        std::mem::size_of::<OcTree>()
            + self.store.heap_bytes()
            + self.changed.capacity() * (std::mem::size_of::<OcTreeKey>() + 1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::octree::{InsertOptions, Point3f};
    use rand::{Rng, SeedableRng};

    /// The arena scans count what the traversals count, and the arena-wide max-likelihood
    /// pass gives every node the clamp its own value asks for.
    /// The pruned walks give the bounds of a walk over every leaf, bit for bit.
    #[test]
    fn pruned_bounds_equal_full_scans() {
        let mut r = rand::rngs::StdRng::seed_from_u64(4);
        for res in [0.05, 0.1, 0.3] {
            let mut t = OcTree::new(res).unwrap();
            for _ in 0..3 {
                let o: Point3f = std::array::from_fn(|_| r.random_range(-5.0f32..5.0));
                let cloud: Vec<Point3f> = (0..1500)
                    .map(|_| std::array::from_fn(|i| o[i] + r.random_range(-4.0f32..4.0)))
                    .collect();
                t.insert_point_cloud(&cloud, o, &InsertOptions::default());
                let (mut lo, mut hi) = ([f64::MAX; 3], [-f64::MAX; 3]);
                let (mut glo, mut ghi) = ([f64::MAX; 3], [-f64::MAX; 3]);
                for l in t.iter_leafs(0) {
                    let (size, c) = (l.size(&t.keys), l.center(&t.keys));
                    for i in 0..3 {
                        lo[i] = lo[i].min(c[i] - size / 2.0);
                        hi[i] = hi[i].max(c[i] - size / 2.0 + size);
                        glo[i] = glo[i].min(c[i] - size / 2.0);
                        ghi[i] = ghi[i].max(c[i] + size / 2.0);
                    }
                }
                let bits = |v: [f64; 3]| v.map(f64::to_bits);
                let (a, b) = t.metric_bounds();
                assert_eq!((bits(a), bits(b)), (bits(lo), bits(hi)));
                let r = t.resolution();
                let cells = (0..3).map(|i| (ghi[i] - glo[i]) / r).product::<f64>();
                assert_eq!(t.memory_full_grid(), (cells * 4.0) as u64);
            }
        }
    }

    #[test]
    fn arena_scans_equal_traversals() {
        let mut r = rand::rngs::StdRng::seed_from_u64(9);
        let mut t = OcTree::new(0.1).unwrap();
        for _ in 0..4 {
            let cloud: Vec<Point3f> = (0..2000)
                .map(|_| std::array::from_fn(|_| r.random_range(-2.0f32..2.0)))
                .collect();
            t.insert_point_cloud(&cloud, [0.0; 3], &InsertOptions::default());
        }
        assert_eq!(t.num_leaf_nodes(), t.iter_leafs(0).count());
        let leafs: Vec<_> = t.iter_leafs(0).map(|l| (l.key, l.depth)).collect();
        let mut walked = Vec::new();
        t.walk_leafs(|key, depth, leaf| {
            if leaf {
                walked.push((key, depth));
            }
            true
        });
        assert_eq!(walked, leafs);
        let p = *t.params();
        let at = t
            .iter_tree(0)
            .filter(|n| p.is_at_threshold(n.value))
            .count();
        assert_eq!(t.num_thresholded_nodes(), at);
        let before: Vec<f32> = t.iter_tree(0).map(|n| n.value).collect();
        t.to_max_likelihood();
        for (n, v) in t.iter_tree(0).zip(before) {
            let want = if p.is_occupied(v) {
                p.clamping_thres_max
            } else {
                p.clamping_thres_min
            };
            assert_eq!(n.value, want);
        }
    }
}
