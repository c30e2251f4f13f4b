//! Point and key lookup: OctoMap's `search(key, depth)` (spec §8.1), and [`PathCache`], a
//! depth-16 search that resumes from the last search's path (for keys walked cell by cell).

use super::key::{adjust_key_at_depth, compute_child_idx, OcTreeKey, Point3f};
use super::storage::{NodeRef, NONE};
use super::tree::OcTree;
use crate::Result;

/// A node found by [`OcTree::search`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Found {
    /// The node's log-odds.
    pub value: f32,
    /// The node's depth (16 = leaf resolution; smaller for a pruned leaf or a depth-limited query).
    pub depth: u8,
    /// Whether the node has children (false for leaves and pruned nodes).
    pub has_children: bool,
}

/// The root-to-node path of the last [`OcTree::search_cached`]: `node[d]` and its children's
/// block `block[d]` for the `len` depths reached. A later key that agrees with the last one on
/// its top `c` bits shares the path down to depth `c`, so its search starts there.
pub(crate) struct PathCache {
    key: OcTreeKey,
    len: usize,
    node: [NodeRef; 17],
    block: [u32; 17],
}

impl PathCache {
    /// An empty cache (the first search starts at the root).
    pub fn new() -> Self {
        PathCache {
            key: OcTreeKey::default(),
            len: 0,
            node: [NodeRef::ROOT; 17],
            block: [NONE; 17],
        }
    }
}

impl OcTree {
    /// `search(key, 0)` resuming from `cache`'s path (same result as [`OcTree::search_node`]).
    pub(crate) fn search_cached(&self, key: OcTreeKey, cache: &mut PathCache) -> Option<NodeRef> {
        let st = &self.store;
        if !st.has_root {
            return None;
        }
        let diff = (key[0] ^ cache.key[0]) | (key[1] ^ cache.key[1]) | (key[2] ^ cache.key[2]);
        let common = diff.leading_zeros() as usize; // 16 when equal
        let (mut d, mut node, mut block) = if cache.len == 0 {
            (0, NodeRef::ROOT, st.root_children)
        } else {
            let d = common.min(cache.len - 1);
            (d, cache.node[d], cache.block[d])
        };
        cache.key = key;
        loop {
            cache.node[d] = node;
            cache.block[d] = block;
            cache.len = d + 1;
            if block == NONE {
                return Some(node); // a childless node covers the key (pruned leaf)
            }
            let i = compute_child_idx(key, 15 - d as u32);
            if d == 15 {
                let blk = &st.leaf[block as usize];
                return (blk.mask & (1 << i) != 0).then_some(NodeRef {
                    depth: 16,
                    slot: i as u8,
                    block,
                });
            }
            let blk = &st.inner[block as usize];
            if blk.mask & (1 << i) == 0 {
                return None;
            }
            node = NodeRef {
                depth: d as u8 + 1,
                slot: i as u8,
                block,
            };
            block = blk.child[i];
            d += 1;
        }
    }

    /// OctoMap `search(key, depth)`: the node at `depth` (0 = 16) on the key's path, a pruned
    /// leaf covering it, or `None` for unknown space.
    pub fn search(&self, key: OcTreeKey, depth: u8) -> Option<Found> {
        self.search_node(key, depth).map(|n| Found {
            value: self.store.value(n),
            depth: n.depth,
            has_children: self.store.has_children(n),
        })
    }

    /// [`OcTree::search`] by point (m, map frame).
    ///
    /// # Errors
    /// NaN/inf or out-of-bounds coordinates.
    pub fn search_point(&self, point: Point3f, depth: u8) -> Result<Option<Found>> {
        let key = self.keys.point_to_key_checked(point)?;
        Ok(self.search(key, depth))
    }

    /// True when the node covering `key` exists and is occupied (log-odds ≥ threshold).
    pub fn is_occupied(&self, key: OcTreeKey) -> Option<bool> {
        self.search(key, 0)
            .map(|f| self.params.is_occupied(f.value))
    }

    pub(crate) fn search_node(&self, key: OcTreeKey, depth: u8) -> Option<NodeRef> {
        let st = &self.store;
        if !st.has_root {
            return None;
        }
        let depth = if depth == 0 || depth > 16 { 16 } else { depth };
        let key = if depth < 16 {
            adjust_key_at_depth(key, depth)
        } else {
            key
        };
        // Walk block to block: `node` is the current node, `block` its children's block.
        let mut node = NodeRef::ROOT;
        let mut block = st.root_children;
        for bit in (16 - depth as u32..16).rev() {
            if block == NONE {
                return Some(node); // a childless node covers the key (pruned leaf)
            }
            let i = compute_child_idx(key, bit);
            let child_depth = node.depth + 1;
            if child_depth == 16 {
                let blk = &st.leaf[block as usize];
                return (blk.mask & (1 << i) != 0).then_some(NodeRef {
                    depth: 16,
                    slot: i as u8,
                    block,
                });
            }
            let blk = &st.inner[block as usize];
            if blk.mask & (1 << i) == 0 {
                return None;
            }
            node = NodeRef {
                depth: child_depth,
                slot: i as u8,
                block,
            };
            block = blk.child[i];
        }
        Some(node)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::octree::InsertOptions;
    use rand::{Rng, SeedableRng};

    /// The cached search equals the plain one along random walks (steps of one cell and jumps).
    #[test]
    fn cached_search_equals_search() {
        let mut r = rand::rngs::StdRng::seed_from_u64(5);
        let mut t = OcTree::new(0.1).unwrap();
        let cloud: Vec<Point3f> = (0..3000)
            .map(|_| std::array::from_fn(|_| r.random_range(-3.0f32..3.0)))
            .collect();
        t.insert_point_cloud(&cloud, [0.0; 3], &InsertOptions::default());
        let mut cache = PathCache::new();
        let mut key = OcTreeKey::ROOT;
        for step in 0..200_000 {
            if step % 500 == 0 {
                key = OcTreeKey(std::array::from_fn(|_| r.random_range(32700..32836)));
            } else {
                let dim = r.random_range(0..3);
                key[dim] = if r.random_bool(0.5) {
                    key[dim].wrapping_add(1)
                } else {
                    key[dim].wrapping_sub(1)
                };
            }
            assert_eq!(
                t.search_cached(key, &mut cache),
                t.search_node(key, 0),
                "{key:?}"
            );
        }
        let empty = OcTree::new(0.1).unwrap();
        assert_eq!(empty.search_cached(key, &mut PathCache::new()), None);
    }
}
