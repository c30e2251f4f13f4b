//! Point and key lookup: OctoMap's `search(key, depth)` (docs/octomap-compat.md §9.1), and
//! [`PathCache`], a depth-16 search that resumes from the last search's path (for keys walked
//! cell by cell).
//!
//! Entry points: [`OcTree::search`], [`OcTree::search_point`], [`OcTree::is_occupied`],
//! [`Found`]; `OcTree::search_node` and `OcTree::search_cached` with [`PathCache`] (in-crate).

use crate::octree::key::{adjust_key_at_depth, compute_child_idx, morton, OcTreeKey};
use crate::octree::octomath::Point3f;
use crate::octree::storage::{InnerBlock, NodeRef, ABSENT, FIRST_BLOCK, NONE};
use crate::octree::tree::OcTree;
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
            if !blk.exists(i) {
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
    #[inline]
    pub fn search(&self, key: OcTreeKey, depth: u8) -> Option<Found> {
        let w = self.walk(key, depth);
        w.found.then_some(Found {
            value: w.value,
            depth: w.node.depth,
            has_children: w.has_children,
        })
    }

    /// [`OcTree::search`] by point (m, map frame).
    ///
    /// # Errors
    /// NaN/inf or out-of-bounds coordinates.
    #[inline]
    pub fn search_point(&self, point: Point3f, depth: u8) -> Result<Option<Found>> {
        let key = self.keys.point_to_key_checked(point)?;
        Ok(self.search(key, depth))
    }

    /// True when the node covering `key` exists and is occupied (log-odds ≥ threshold).
    pub fn is_occupied(&self, key: OcTreeKey) -> Option<bool> {
        self.search(key, 0)
            .map(|f| self.params.is_occupied(f.value))
    }

    /// [`OcTree::search`]'s node.
    pub(crate) fn search_node(&self, key: OcTreeKey, depth: u8) -> Option<NodeRef> {
        let w = self.walk(key, depth);
        w.found.then_some(w.node)
    }

    /// The search itself, without a data-dependent branch: where a walk ends is random, so a
    /// branch there would be mispredicted and would hold up the next (independent) search.
    /// A walk that leaves the tree reads the sentinel block its last code names, which leads
    /// back to itself, so every level is one load.
    #[inline]
    fn walk(&self, key: OcTreeKey, depth: u8) -> Walk {
        let st = &self.store;
        if !st.has_root || st.root_children == NONE {
            let node = NodeRef::ROOT;
            let (value, has_children) = (st.root_value, false);
            let found = st.has_root;
            return Walk {
                found,
                node,
                value,
                has_children,
            };
        }
        let depth = if depth == 0 || depth > 16 { 16 } else { depth };
        let key = if depth < 16 {
            adjust_key_at_depth(key, depth)
        } else {
            key
        };
        let path = morton(key); // every child index of the path: 3 bits per depth
        let slot = |d: u8| ((path >> (3 * (16 - u32::from(d)))) & 7) as usize;
        // (the common full-depth walk gets its own copy, unrolled)
        let (code, block, reached) = if depth == 16 {
            descend(&st.inner, st.root_children, path, 15)
        } else {
            descend(&st.inner, st.root_children, path, depth)
        };
        let (s, inner) = (slot(reached), &st.inner[block as usize]);
        let node = NodeRef {
            depth: reached,
            slot: s as u8,
            block,
        };
        if depth < 16 {
            let (found, has_children) = (code != ABSENT, code >= FIRST_BLOCK);
            return Walk {
                found,
                node,
                value: inner.value[s],
                has_children,
            };
        }
        // the leaf level (the sentinel codes index the leaf arena's two empty blocks)
        let (i, leaf) = (slot(16), &st.leaf[code as usize]);
        let in_leaf = code >= FIRST_BLOCK;
        let leaf_node = NodeRef {
            depth: 16,
            slot: i as u8,
            block: code,
        };
        Walk {
            found: (code == NONE) | (leaf.mask & (1 << i) != 0),
            node: if in_leaf { leaf_node } else { node },
            value: if in_leaf {
                leaf.value[i]
            } else {
                inner.value[s]
            },
            has_children: false,
        }
    }
}

/// The inner levels of [`OcTree::walk`]: from the root's children block `root`, `levels`
/// blocks along `path` (the key's [`morton`] code). Returns `code`, the block the walk is in
/// after them (its last child code once it has left the tree), and `block`, the last real
/// block, the `reached`-th one read.
#[inline(always)]
fn descend(inner: &[InnerBlock], root: u32, path: u64, levels: u8) -> (u32, u32, u8) {
    let (mut code, mut block, mut reached) = (root, NONE, 0u8);
    for d in 1..levels + 1 {
        let real = code >= FIRST_BLOCK;
        block = if real { code } else { block };
        reached += u8::from(real);
        let slot = (path >> (3 * (16 - u32::from(d)))) & 7;
        code = inner[code as usize].child[slot as usize];
    }
    (code, block, reached)
}

/// Where [`OcTree::walk`] ended: the node found (meaningless when `!found`) and its value.
struct Walk {
    found: bool,
    node: NodeRef,
    value: f32,
    has_children: bool,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::octree::InsertOptions;
    use rand::{Rng, SeedableRng};

    /// OctoMap's `search` written plainly on the storage API, node by node.
    fn search_by_steps(t: &OcTree, key: OcTreeKey, depth: u8) -> Option<Found> {
        let st = &t.store;
        if !st.has_root {
            return None;
        }
        let depth = if depth == 0 || depth > 16 { 16 } else { depth };
        let key = adjust_key_at_depth(key, depth);
        let mut n = NodeRef::ROOT;
        for bit in (16 - u32::from(depth)..16).rev() {
            if !st.has_children(n) {
                break;
            }
            n = st.child(n, compute_child_idx(key, bit))?;
        }
        let (value, has_children) = (st.value(n), st.has_children(n));
        Some(Found {
            value,
            depth: n.depth,
            has_children,
        })
    }

    /// The branch-free search equals the plain one at every depth, on a tree with pruned
    /// parts, unknown space and deleted nodes; and on empty and root-only trees.
    #[test]
    fn search_equals_search_by_steps() {
        let mut r = rand::rngs::StdRng::seed_from_u64(9);
        let mut t = OcTree::new(0.1).unwrap();
        let mut keys = vec![OcTreeKey::ROOT];
        assert_eq!(t.search(OcTreeKey::ROOT, 0), None);
        for round in 0..3 {
            let cloud: Vec<Point3f> = (0..2000)
                .map(|_| std::array::from_fn(|_| r.random_range(-2.0f32..2.0)))
                .collect();
            t.insert_point_cloud(&cloud, [0.0; 3], &InsertOptions::default());
            for _ in 0..20_000 {
                let k = OcTreeKey(std::array::from_fn(|_| r.random_range(32700..32836)));
                keys.push(k);
                let d = r.random_range(0..=17);
                assert_eq!(t.search(k, d), search_by_steps(&t, k, d), "{k:?} {d}");
            }
            if round == 1 {
                for &k in keys.iter().step_by(7) {
                    t.delete_node(k, r.random_range(1..=16));
                }
            }
        }
        let mut root_only = OcTree::new(0.1).unwrap();
        root_only.store.create_root();
        let found = root_only.search(OcTreeKey::ROOT, 3);
        assert_eq!(found.map(|f| (f.depth, f.has_children)), Some((0, false)));
    }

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
