//! Single-cell updates: OctoMap's `updateNode`, `setNodeValue`, `updateInnerOccupancy`, and the
//! change detection they maintain (docs/octomap-compat.md §5.2, §5.4, §5.8).
//!
//! Entry points: [`OcTree::update_node`], [`OcTree::integrate`], [`OcTree::integrate_point`],
//! [`OcTree::set_node_value`], [`OcTree::update_inner_occupancy`]; `OcTree::track_change` (the
//! change record, shared with the batched update).

use crate::octree::key::{compute_child_idx, OcTreeKey};
use crate::octree::octomath::Point3f;
use crate::octree::storage::NodeRef;
use crate::octree::tree::OcTree;
use crate::{Error, Result};

/// What happens at the depth-16 leaf.
#[derive(Clone, Copy)]
enum LeafOp {
    /// `updateNodeLogOdds`: add, then clamp.
    Add(f32),
    /// `setLogOdds` with an already clamped value.
    Set(f32),
}

impl OcTree {
    /// OctoMap `updateNode(key, log_odds_update, lazy_eval)`.
    ///
    /// Returns the log-odds of the node OctoMap would return (the updated leaf, the merged
    /// parent after pruning, or the untouched node on an early abort at the clamping bounds).
    /// With `lazy == true` inner nodes are not refreshed: call [`OcTree::update_inner_occupancy`].
    pub fn update_node(&mut self, key: OcTreeKey, log_odds_delta: f32, lazy: bool) -> f32 {
        if let Some(found) = self.search(key, 0) {
            let p = &self.params;
            let at_max = log_odds_delta >= 0.0 && found.value >= p.clamping_thres_max;
            let at_min = log_odds_delta <= 0.0 && found.value <= p.clamping_thres_min;
            if at_max || at_min {
                return found.value;
            }
        }
        self.descend_and_apply(key, LeafOp::Add(log_odds_delta), lazy)
    }

    /// OctoMap `updateNode(key, occupied, lazy_eval)`: a hit (`prob_hit`) or a miss (`prob_miss`).
    pub fn integrate(&mut self, key: OcTreeKey, occupied: bool, lazy: bool) -> f32 {
        let d = if occupied {
            self.params.prob_hit_log
        } else {
            self.params.prob_miss_log
        };
        self.update_node(key, d, lazy)
    }

    /// OctoMap `updateNode(point, occupied)`, with the point's key checked.
    ///
    /// # Errors
    /// NaN/inf coordinates or a point outside the tree's extent; the tree is unchanged.
    pub fn integrate_point(&mut self, point: Point3f, occupied: bool, lazy: bool) -> Result<f32> {
        let key = self.keys.point_to_key_checked(point)?;
        Ok(self.integrate(key, occupied, lazy))
    }

    /// OctoMap `setNodeValue(key, log_odds, lazy_eval)`: the leaf is set to the value clamped to
    /// the clamping bounds (no early abort).
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a NaN value (OctoMap would store it); the tree is unchanged.
    pub fn set_node_value(&mut self, key: OcTreeKey, log_odds: f32, lazy: bool) -> Result<f32> {
        if log_odds.is_nan() {
            return Err(Error::NonFinite("setNodeValue log-odds is NaN".into()));
        }
        let p = &self.params;
        let v = cpp_min(
            cpp_max(log_odds, p.clamping_thres_min),
            p.clamping_thres_max,
        );
        Ok(self.descend_and_apply(key, LeafOp::Set(v), lazy))
    }

    fn descend_and_apply(&mut self, key: OcTreeKey, op: LeafOp, lazy: bool) -> f32 {
        let mut root_is_new = false;
        if !self.store.has_root {
            self.store.create_root();
            root_is_new = true;
        }
        self.update_recurs(NodeRef::ROOT, root_is_new, key, op, lazy)
    }

    /// `updateNodeRecurs` / `setNodeValueRecurs`: one-child creation under a fresh branch, 8-way
    /// expansion of a pruned leaf, then prune-or-max on the way up unless `lazy`.
    fn update_recurs(
        &mut self,
        node: NodeRef,
        node_is_new: bool,
        key: OcTreeKey,
        op: LeafOp,
        lazy: bool,
    ) -> f32 {
        if node.depth == 16 {
            return self.apply_leaf(node, node_is_new, key, op);
        }
        let i = compute_child_idx(key, 15 - node.depth as u32);
        let (child, child_is_new) = match self.store.child(node, i) {
            Some(c) => (c, false),
            None if !self.store.has_children(node) && !node_is_new => {
                self.store.expand_node(node);
                (
                    self.store
                        .child(node, i)
                        .expect("expanded node has all children"),
                    false,
                )
            }
            None => (self.store.create_child(node, i), true),
        };
        let r = self.update_recurs(child, child_is_new, key, op, lazy);
        if lazy {
            return r;
        }
        if self.store.prune_node(node) {
            return self.store.value(node);
        }
        let m = self.store.max_child_value(node);
        self.store.set_value(node, m);
        r
    }

    fn apply_leaf(&mut self, node: NodeRef, is_new: bool, key: OcTreeKey, op: LeafOp) -> f32 {
        let before = self.store.value(node);
        let after = match op {
            LeafOp::Add(d) => self.params.add_clamped(before, d),
            LeafOp::Set(v) => v,
        };
        self.store.set_value(node, after);
        if self.change_detection {
            self.track_change(key, is_new, before, after);
        }
        after
    }

    pub(crate) fn track_change(&mut self, key: OcTreeKey, is_new: bool, before: f32, after: f32) {
        if is_new {
            self.changed.entry(key).or_insert(true);
        } else if self.params.is_occupied(before) != self.params.is_occupied(after) {
            match self.changed.get(&key) {
                None => {
                    self.changed.insert(key, false);
                }
                Some(false) => {
                    self.changed.remove(&key);
                }
                Some(true) => {}
            }
        }
    }

    /// OctoMap `updateInnerOccupancy`: every inner node becomes the max of its children
    /// (post-order). Does not prune.
    pub fn update_inner_occupancy(&mut self) {
        if self.store.has_root {
            self.update_inner_recurs(NodeRef::ROOT);
        }
    }

    fn update_inner_recurs(&mut self, node: NodeRef) {
        if !self.store.has_children(node) {
            return;
        }
        if node.depth < 16 {
            for i in 0..8 {
                if let Some(c) = self.store.child(node, i) {
                    self.update_inner_recurs(c);
                }
            }
        }
        let m = self.store.max_child_value(node);
        self.store.set_value(node, m);
    }
}

/// `std::max(a, b)` = `a < b ? b : a`.
fn cpp_max(a: f32, b: f32) -> f32 {
    if a < b {
        b
    } else {
        a
    }
}

/// `std::min(a, b)` = `b < a ? b : a`.
fn cpp_min(a: f32, b: f32) -> f32 {
    if b < a {
        b
    } else {
        a
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pruning_counts_of_octomap_test_pruning() {
        let mut t = OcTree::new(0.1).unwrap();
        t.integrate_point([0.05, 0.05, 0.05], true, false).unwrap();
        assert_eq!(t.size(), 17);
        t.integrate_point([0.05, 0.05, 0.15], true, false).unwrap();
        assert_eq!(t.size(), 18);
        // fill the other siblings of the depth-15 node holding (0.05,0.05,0.05)
        let k = t
            .key_space()
            .point_to_key_checked([0.05, 0.05, 0.05])
            .unwrap();
        let base = OcTreeKey([k[0] & !1, k[1] & !1, k[2] & !1]);
        for i in 0..8u16 {
            let key = OcTreeKey([
                base[0] + (i & 1),
                base[1] + ((i >> 1) & 1),
                base[2] + ((i >> 2) & 1),
            ]);
            if t.search(key, 0).is_none() {
                t.integrate(key, true, false);
            }
        }
        // eight equal hit leaves at depth 16 collapse into their parent
        let found = t.search(base, 0).unwrap();
        assert_eq!(found.depth, 15);
        assert_eq!(t.size(), t.calc_num_nodes());
    }

    #[test]
    fn early_abort_and_clamping() {
        let mut t = OcTree::new(0.05).unwrap();
        let k = OcTreeKey::ROOT;
        let seq: Vec<f32> = (0..6).map(|_| t.integrate(k, true, false)).collect();
        assert_eq!(seq[4], t.params().clamping_thres_max);
        assert_eq!(seq[5], t.params().clamping_thres_max);
        assert_eq!(
            t.set_node_value(k, 100.0, false).unwrap(),
            t.params().clamping_thres_max
        );
        assert!(t.set_node_value(k, f32::NAN, false).is_err());
        t.enable_change_detection(true);
        let k2 = OcTreeKey([1, 2, 3]);
        t.integrate(k2, false, false);
        assert_eq!(t.changed_keys().get(&k2), Some(&true));
    }
}
