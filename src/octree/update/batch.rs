//! Batched updates: many distinct keys applied in one depth-first traversal.
//!
//! OctoMap applies the keys of a scan one by one (a search for the early abort, then a descent
//! from the root with prune-or-max on every level). Because the keys of one scan are distinct,
//! the final tree does not depend on their order (docs/octomap-compat.md §5.3), and a node's
//! prune-or-max only needs to run after the last key below it. Sorting the keys by Morton code
//! (the path of child indices from the root) makes every subtree's keys contiguous, so one
//! traversal visits each touched node once and runs its prune-or-max once, after its whole
//! subtree: the same tree with far fewer node visits. The early abort at the clamping bounds is
//! decided on the node a search would stop at, exactly as `updateNode` does.
//!
//! Entry points: `OcTree::update_batch`, [`BatchItem`].

use crate::octree::key::unmorton;
use crate::octree::storage::NodeRef;
use crate::octree::tree::OcTree;

/// One update of a batch: a key's Morton code and its log-odds change.
#[derive(Clone, Copy, Debug)]
pub(crate) struct BatchItem {
    /// [`morton`](crate::octree::key::morton) of the depth-16 key: child-index path from the
    /// root, 3 bits per level.
    pub code: u64,
    /// Log-odds to add (clamped), as `updateNode(key, delta)`.
    pub delta: f32,
}

/// The open nodes of the batch walk: the path from the root to the deepest node whose items are
/// still being applied. A node is finalised (prune-or-max) when it is popped, i.e. right after
/// its last item, as the recursion over the sorted items would.
struct Path {
    node: [NodeRef; 16],
    /// Depth of the deepest open node (`node[..=top]` are open).
    top: usize,
}

impl OcTree {
    /// Applies `items` (sorted by `code`, distinct keys) as if each were `updateNode(key, delta,
    /// lazy)`, in one traversal. The result equals any sequential order of those calls.
    ///
    /// The traversal walks the items in order with the open path on a stack: an item shares
    /// its path with the previous one down to the depth of their first differing child index
    /// (the leading zeros of the two codes' xor), so only the rest of the path is closed and
    /// opened, instead of splitting the item range by child index on every level.
    pub(crate) fn update_batch(&mut self, items: &[BatchItem], lazy: bool) {
        if items.is_empty() {
            return;
        }
        debug_assert!(
            items.windows(2).all(|w| w[0].code < w[1].code),
            "batch must be sorted and distinct"
        );
        let mut root_is_new = false;
        if !self.store.has_root {
            self.store.create_root();
            root_is_new = true;
        }
        if self.skips(NodeRef::ROOT, root_is_new, items).is_some() {
            return;
        }
        let mut path = Path {
            node: [NodeRef::ROOT; 16],
            top: 0,
        };
        let mut i = 0;
        while i < items.len() {
            i = self.walk_item(&mut path, items, i);
            let keep = items.get(i).map_or(0, |next| {
                let differ = (items[i - 1].code ^ next.code).leading_zeros() - 16;
                (differ / 3) as usize
            });
            while path.top > keep {
                self.finalize(path.node[path.top], lazy);
                path.top -= 1;
            }
        }
        self.finalize(NodeRef::ROOT, lazy);
    }

    /// Opens the path of `items[i]` below the open path and applies the items of its depth-15
    /// node, or skips the items of a pruned node on the way that all stop early. Returns the
    /// index of the first item not handled.
    fn walk_item(&mut self, path: &mut Path, items: &[BatchItem], i: usize) -> usize {
        let code = items[i].code;
        while path.top < 15 {
            let parent = path.node[path.top];
            let idx = ((code >> (3 * (15 - path.top))) & 7) as usize;
            let (child, is_new) = match self.store.child(parent, idx) {
                Some(c) => (c, false),
                None => (self.store.create_child(parent, idx), true),
            };
            if let Some(end) = self.skips(child, is_new, &items[i..]) {
                return i + end;
            }
            path.top += 1;
            path.node[path.top] = child;
        }
        let run = items[i..]
            .iter()
            .position(|it| it.code >> 3 != code >> 3)
            .unwrap_or(items.len() - i);
        let node = path.node[15];
        if self.change_detection {
            self.leaves_tracked(node, &items[i..i + run]);
        } else {
            self.batch_leaves(node, &items[i..i + run]);
        }
        i + run
    }

    /// Prepares `node` (at the depth its `NodeRef` tells) for the leading items of `items`
    /// that lie below it. A pruned leaf (childless, not new) is where a search for each of
    /// those keys stops: if every one of them would stop early there, returns how many to skip;
    /// otherwise the node is expanded (OctoMap's `expandNode`) and `None` returned.
    fn skips(&mut self, node: NodeRef, is_new: bool, items: &[BatchItem]) -> Option<usize> {
        if is_new || self.store.has_children(node) {
            return None;
        }
        let shift = 3 * (16 - u32::from(node.depth));
        let prefix = items[0].code >> shift;
        let end = items
            .iter()
            .position(|it| it.code >> shift != prefix)
            .unwrap_or(items.len());
        let v = self.store.value(node);
        if items[..end].iter().all(|it| self.aborts(v, it.delta)) {
            return Some(end);
        }
        self.store.expand_node(node);
        None
    }

    /// `updateNodeRecurs`' work on the way up, once per node after its last item: prune, or
    /// else take the children's maximum (nothing with `lazy`).
    #[inline]
    fn finalize(&mut self, node: NodeRef, lazy: bool) {
        if !lazy {
            self.store.prune_or_max(node);
        }
    }

    /// True when `updateNode(_, delta)` would stop early on a node of log-odds `v`.
    #[inline]
    fn aborts(&self, v: f32, delta: f32) -> bool {
        (delta >= 0.0 && v >= self.params.clamping_thres_max)
            || (delta <= 0.0 && v <= self.params.clamping_thres_min)
    }

    /// The leaf level with change detection: each item's depth-16 child of `node`, created if
    /// absent, updated unless it stops early, and its change recorded.
    fn leaves_tracked(&mut self, node: NodeRef, items: &[BatchItem]) {
        for it in items {
            let idx = (it.code & 7) as usize;
            let (leaf, is_new) = match self.store.child(node, idx) {
                Some(c) => (c, false),
                None => (self.store.create_child(node, idx), true),
            };
            let v = self.store.value(leaf);
            if is_new || !self.aborts(v, it.delta) {
                let after = self.params.add_clamped(v, it.delta);
                self.store.set_value(leaf, after);
                self.track_change(unmorton(it.code), is_new, v, after);
            }
        }
    }

    /// The leaf level without change detection: `items` all fall in `node`'s (depth-16) child
    /// block, updated in place (`updateNodeRecurs` on each new or existing leaf).
    fn batch_leaves(&mut self, node: NodeRef, items: &[BatchItem]) {
        let p = self.params;
        let b = self.store.ensure_children_block(node);
        let st = &mut self.store;
        let blk = &mut st.leaf[b as usize];
        let mut created = 0;
        for it in items {
            let i = (it.code & 7) as usize;
            let m = 1u8 << i;
            let v = blk.value[i];
            if blk.mask & m == 0 {
                blk.mask |= m;
                blk.value[i] = p.add_clamped(0.0, it.delta);
                created += 1;
            } else if !((it.delta >= 0.0 && v >= p.clamping_thres_max)
                || (it.delta <= 0.0 && v <= p.clamping_thres_min))
            {
                blk.value[i] = p.add_clamped(v, it.delta);
            }
        }
        st.size += created;
    }
}
