//! Point and key lookup: OctoMap's `search(key, depth)` (spec §8.1).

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

impl OcTree {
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
