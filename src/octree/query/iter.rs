//! Tree, leaf and leaf-in-box iterators in OctoMap's order: depth-first pre-order with children
//! visited 0..7 (docs/octomap-compat.md §9.2).
//!
//! Entry points: [`OcTree::iter_tree`], [`OcTree::iter_leafs`], [`OcTree::iter_leafs_bbx`],
//! yielding [`NodeInfo`]; `OcTree::for_each_leaf`, the leaf iterator as a plain recursion (for
//! whole-tree statistics).

use crate::octree::key::{compute_child_key, compute_index_key, KeySpace, OcTreeKey};
use crate::octree::octomath::Point3f;
use crate::octree::storage::{NodeRef, ABSENT, NONE};
use crate::octree::tree::OcTree;
use crate::Result;

/// One node visited by an iterator.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NodeInfo {
    /// Center key of the node at its depth (OctoMap `getKey()`).
    pub key: OcTreeKey,
    /// Depth, 0 = root, 16 = finest.
    pub depth: u8,
    /// Log-odds.
    pub value: f32,
    /// Childless, or at the iterator's maximum depth.
    pub is_leaf: bool,
}

impl NodeInfo {
    /// OctoMap `getIndexKey()`: the key with the low `16 - depth` bits cleared.
    pub fn index_key(&self) -> OcTreeKey {
        compute_index_key(16 - self.depth, self.key)
    }
    /// Edge length (m), OctoMap `getSize()`.
    pub fn size(&self, keys: &KeySpace) -> f64 {
        keys.node_size(self.depth)
    }
    /// Center (m, f64), OctoMap `getX/Y/Z()`.
    pub fn center(&self, keys: &KeySpace) -> [f64; 3] {
        std::array::from_fn(|i| keys.key_to_coord_at_depth(self.key[i], self.depth))
    }
    /// Center as OctoMap's f32 `getCoordinate()`.
    pub fn coordinate(&self, keys: &KeySpace) -> Point3f {
        keys.key_to_point_at_depth(self.key, self.depth)
    }
}

#[derive(Clone, Copy)]
struct Entry {
    node: NodeRef,
    key: OcTreeKey,
}

/// What an iterator yields and how far it descends.
#[derive(Clone, Copy)]
enum Mode {
    Tree,
    Leafs,
    LeafsBbx(OcTreeKey, OcTreeKey),
}

/// A pre-order iterator over an [`OcTree`] (see the module docs).
pub struct Iter<'a> {
    tree: &'a OcTree,
    stack: Vec<Entry>,
    max_depth: u8,
    mode: Mode,
}

impl OcTree {
    /// OctoMap `begin_tree(max_depth)`: every node, inner and leaf (max_depth 0 = 16).
    pub fn iter_tree(&self, max_depth: u8) -> Iter<'_> {
        Iter::new(self, max_depth, Mode::Tree)
    }

    /// OctoMap `begin_leafs(max_depth)`: nodes without children or at `max_depth`.
    pub fn iter_leafs(&self, max_depth: u8) -> Iter<'_> {
        Iter::new(self, max_depth, Mode::Leafs)
    }

    /// OctoMap `begin_leafs_bbx(min_key, max_key, max_depth)`: leafs whose key range overlaps
    /// the inclusive key box.
    pub fn iter_leafs_bbx(&self, min: OcTreeKey, max: OcTreeKey, max_depth: u8) -> Iter<'_> {
        Iter::new(self, max_depth, Mode::LeafsBbx(min, max))
    }

    /// [`OcTree::iter_leafs_bbx`] with metric corners (m).
    ///
    /// # Errors
    /// A corner that is non-finite or out of bounds (OctoMap returns an end iterator).
    pub fn iter_leafs_bbx_points(
        &self,
        min: Point3f,
        max: Point3f,
        max_depth: u8,
    ) -> Result<Iter<'_>> {
        let lo = self.keys.point_to_key_checked(min)?;
        let hi = self.keys.point_to_key_checked(max)?;
        Ok(self.iter_leafs_bbx(lo, hi, max_depth))
    }
}

impl OcTree {
    /// `f(key, depth, true)` for every leaf in [`OcTree::iter_leafs`]`(0)`'s order, by
    /// recursion over the blocks (no stack of entries, no value reads); before descending into
    /// a node with children, `f(key, depth, false)`, and its subtree is skipped if that is false.
    pub(crate) fn walk_leafs(&self, mut f: impl FnMut(OcTreeKey, u8, bool) -> bool) {
        let st = &self.store;
        if !st.has_root {
            return;
        }
        if st.root_children == NONE {
            f(OcTreeKey::ROOT, 0, true);
            return;
        }
        self.leafs_below(st.root_children, 1, OcTreeKey::ROOT, &mut f);
    }

    /// [`OcTree::walk_leafs`] under the node with key `parent` whose children (at
    /// `child_depth`) are block `b`.
    fn leafs_below<F>(&self, b: u32, child_depth: u8, parent: OcTreeKey, f: &mut F)
    where
        F: FnMut(OcTreeKey, u8, bool) -> bool,
    {
        let offset = (32768u32 >> child_depth) as u16;
        if child_depth == 16 {
            let mask = self.store.leaf[b as usize].mask;
            for i in (0..8).filter(|i| mask & (1 << i) != 0) {
                f(compute_child_key(i, offset, parent), 16, true);
            }
            return;
        }
        let codes = self.store.inner[b as usize].child;
        for (i, &c) in codes.iter().enumerate().filter(|(_, &c)| c != ABSENT) {
            let key = compute_child_key(i, offset, parent);
            if c == NONE {
                f(key, child_depth, true);
            } else if f(key, child_depth, false) {
                self.leafs_below(c, child_depth + 1, key, f);
            }
        }
    }
}

impl<'a> Iter<'a> {
    fn new(tree: &'a OcTree, max_depth: u8, mode: Mode) -> Self {
        let max_depth = if max_depth == 0 || max_depth > 16 {
            16
        } else {
            max_depth
        };
        let mut stack = Vec::with_capacity(8 * 17);
        if tree.store.has_root {
            stack.push(Entry {
                node: NodeRef::ROOT,
                key: OcTreeKey::ROOT,
            });
        }
        Iter {
            tree,
            stack,
            max_depth,
            mode,
        }
    }

    fn is_leaf(&self, e: &Entry) -> bool {
        e.node.depth >= self.max_depth || !self.tree.store.has_children(e.node)
    }

    /// Pushes `e`'s (box-overlapping) children in reverse index order, so 0 pops first.
    fn push_children(&mut self, e: Entry) {
        if e.node.depth >= self.max_depth {
            return;
        }
        let store = &self.tree.store;
        let b = store.children(e.node);
        let child_depth = e.node.depth + 1;
        let mask = store.mask(b, child_depth);
        let offset = (32768u32 >> child_depth) as u16;
        for i in (0..8).rev() {
            if mask & (1 << i) == 0 {
                continue;
            }
            let key = compute_child_key(i, offset, e.key);
            if let Mode::LeafsBbx(lo, hi) = self.mode {
                if !overlaps(key, offset, lo, hi) {
                    continue;
                }
            }
            let node = NodeRef {
                depth: child_depth,
                slot: i as u8,
                block: b,
            };
            self.stack.push(Entry { node, key });
        }
    }

    fn info(&self, e: &Entry) -> NodeInfo {
        NodeInfo {
            key: e.key,
            depth: e.node.depth,
            value: self.tree.store.value(e.node),
            is_leaf: self.is_leaf(e),
        }
    }
}

/// OctoMap's integer box test: `[key - off, key + off]` overlaps `[lo, hi]` on every axis.
fn overlaps(key: OcTreeKey, off: u16, lo: OcTreeKey, hi: OcTreeKey) -> bool {
    (0..3).all(|i| {
        let k = i32::from(key[i]);
        let o = i32::from(off);
        i32::from(lo[i]) <= k + o && i32::from(hi[i]) >= k - o
    })
}

impl Iterator for Iter<'_> {
    type Item = NodeInfo;

    fn next(&mut self) -> Option<NodeInfo> {
        loop {
            let e = self.stack.pop()?;
            let leaf = self.is_leaf(&e);
            if !leaf {
                self.push_children(e);
            }
            if leaf || matches!(self.mode, Mode::Tree) {
                return Some(self.info(&e));
            }
        }
    }
}
