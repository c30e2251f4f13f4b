//! Whole-tree structure edits: OctoMap's `prune` (with its early exit), `expand`,
//! `toMaxLikelihood` and `deleteNode` (docs/octomap-compat.md §5.5–§5.7).
//!
//! Entry points: [`OcTree::prune`], [`OcTree::expand`], [`OcTree::to_max_likelihood`],
//! [`OcTree::delete_node`].

use crate::octree::key::{compute_child_idx, OcTreeKey};
use crate::octree::storage::NodeRef;
use crate::octree::tree::OcTree;

impl OcTree {
    /// OctoMap `prune()`: for depth 15 down to 1, merge collapsible nodes at exactly that depth;
    /// stop at the first depth where nothing merged (OctoMap's early exit, kept on purpose).
    pub fn prune(&mut self) {
        if !self.store.has_root {
            return;
        }
        for depth in (1..=15u8).rev() {
            if self.prune_at_depth(NodeRef::ROOT, depth) == 0 {
                break;
            }
        }
    }

    fn prune_at_depth(&mut self, node: NodeRef, depth: u8) -> usize {
        if node.depth == depth {
            return usize::from(self.store.prune_node(node));
        }
        let mut merged = 0;
        for i in 0..8 {
            if let Some(c) = self.store.child(node, i) {
                merged += self.prune_at_depth(c, depth);
            }
        }
        merged
    }

    /// OctoMap `expand()`: every childless node above depth 16 gets eight copies of itself.
    pub fn expand(&mut self) {
        if self.store.has_root {
            self.expand_recurs(NodeRef::ROOT);
        }
    }

    fn expand_recurs(&mut self, node: NodeRef) {
        if node.depth >= 16 {
            return;
        }
        if !self.store.has_children(node) {
            self.store.expand_node(node);
        }
        for i in 0..8 {
            if let Some(c) = self.store.child(node, i) {
                self.expand_recurs(c);
            }
        }
    }

    /// OctoMap `toMaxLikelihood()`: every node becomes `clamping_thres_max` if occupied, else
    /// `clamping_thres_min`. No pruning. (Each node is judged on its own value, so one pass in
    /// any order equals OctoMap's depth-by-depth passes: here, straight over the arenas.)
    pub fn to_max_likelihood(&mut self) {
        if self.store.has_root {
            let p = self.params;
            self.store.map_values(|v| {
                if p.is_occupied(v) {
                    p.clamping_thres_max
                } else {
                    p.clamping_thres_min
                }
            });
        }
    }

    /// OctoMap `deleteNode(key, depth)` (depth 0 = 16). Returns OctoMap's flag: `true` when the
    /// tree is empty or the root lost its last child.
    ///
    /// A pruned leaf on the way is expanded first; going up, a parent left without children is
    /// deleted too (never the root) and the first ancestor that keeps children takes the max of
    /// its children (ancestors above it are not refreshed, as in OctoMap). Deleting an inner
    /// node deletes its whole subtree. (Debian's OctoMap, built with asserts, aborts whenever the
    /// node it deletes has or had children, which includes every parent the cascade removes;
    /// where it does not abort, the result here is the same.)
    pub fn delete_node(&mut self, key: OcTreeKey, depth: u8) -> bool {
        if !self.store.has_root {
            return true;
        }
        let depth = if depth == 0 || depth > 16 { 16 } else { depth };
        self.delete_recurs(NodeRef::ROOT, depth, key)
    }

    fn delete_recurs(&mut self, node: NodeRef, max_depth: u8, key: OcTreeKey) -> bool {
        if node.depth >= max_depth {
            return true;
        }
        let pos = compute_child_idx(key, 15 - node.depth as u32);
        if self.store.child(node, pos).is_none() {
            if !self.store.has_children(node) && node.depth != 0 {
                self.store.expand_node(node);
            } else {
                return false;
            }
        }
        let child = self
            .store
            .child(node, pos)
            .expect("child exists or was expanded");
        if self.delete_recurs(child, max_depth, key) {
            self.store.delete_child(node, pos);
            if !self.store.has_children(node) {
                return true;
            }
            let m = self.store.max_child_value(node);
            self.store.set_value(node, m);
        }
        false
    }
}
