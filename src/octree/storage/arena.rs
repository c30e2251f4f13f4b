//! The arena itself: [`Storage`] (both block arenas, the root, the free lists, the node count)
//! and [`NodeRef`], the address of one node; OctoMap's node operations (`createNodeChild`,
//! `expandNode`, `pruneNode`, `deleteNode`'s deletions, `getMaxChildLogOdds`) on it.
//!
//! Entry points: [`Storage`], [`NodeRef`].

use super::blocks::{push_index, push_inner};
use super::blocks::{InnerBlock, LeafBlock, ABSENT, FIRST_BLOCK, NONE};
use super::chunked::Chunked;

/// One node: the root (`depth == 0`) or slot `slot` of block `block` at `depth` 1..=16.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct NodeRef {
    pub depth: u8,
    pub slot: u8,
    pub block: u32,
}

impl NodeRef {
    /// The root node.
    pub const ROOT: NodeRef = NodeRef {
        depth: 0,
        slot: 0,
        block: 0,
    };
}

/// The arena. `has_root == false` is OctoMap's `root == NULL`.
#[derive(Clone, Debug, Default)]
pub(crate) struct Storage {
    pub has_root: bool,
    pub root_value: f32,
    pub root_children: u32,
    pub inner: Vec<InnerBlock>,
    pub leaf: Chunked<LeafBlock>,
    inner_free: Vec<u32>,
    leaf_free: Vec<u32>,
    /// OctoMap's `tree_size`: number of existing nodes, root included.
    pub size: usize,
}

impl Storage {
    /// An empty tree (no root).
    pub fn new() -> Self {
        let mut st = Storage::default();
        st.clear();
        st
    }

    /// Drops every node (OctoMap `clear()`), keeping the arenas' capacity.
    pub fn clear(&mut self) {
        self.has_root = false;
        self.root_value = 0.0;
        self.root_children = NONE;
        self.inner.clear();
        self.leaf.clear();
        for code in [ABSENT, NONE] {
            self.inner.push(InnerBlock {
                value: [0.0; 8],
                child: [code; 8],
            });
            self.leaf.push(LeafBlock {
                value: [0.0; 8],
                mask: 0,
            });
        }
        self.inner_free.clear();
        self.leaf_free.clear();
        self.size = 0;
    }

    /// Creates the root with value 0 (no children).
    pub fn create_root(&mut self) {
        self.has_root = true;
        self.root_value = 0.0;
        self.root_children = NONE;
        self.size = 1;
    }

    /// The node's log-odds value.
    #[inline]
    pub fn value(&self, n: NodeRef) -> f32 {
        match n.depth {
            0 => self.root_value,
            16 => self.leaf[n.block as usize].value[n.slot as usize],
            _ => self.inner[n.block as usize].value[n.slot as usize],
        }
    }

    /// Sets the node's log-odds value.
    #[inline]
    pub fn set_value(&mut self, n: NodeRef, v: f32) {
        match n.depth {
            0 => self.root_value = v,
            16 => self.leaf[n.block as usize].value[n.slot as usize] = v,
            _ => self.inner[n.block as usize].value[n.slot as usize] = v,
        }
    }

    /// The block holding the node's children, or [`NONE`].
    #[inline]
    pub fn children(&self, n: NodeRef) -> u32 {
        match n.depth {
            0 => self.root_children,
            16 => NONE,
            _ => self.inner[n.block as usize].child[n.slot as usize],
        }
    }

    #[inline]
    fn set_children(&mut self, n: NodeRef, b: u32) {
        match n.depth {
            0 => self.root_children = b,
            16 => unreachable!("depth-16 nodes have no children"),
            _ => self.inner[n.block as usize].child[n.slot as usize] = b,
        }
    }

    /// OctoMap `nodeHasChildren`.
    #[inline]
    pub fn has_children(&self, n: NodeRef) -> bool {
        self.children(n) != NONE
    }

    /// Existence mask of the children of a node whose block is `b` (children at `child_depth`).
    #[inline]
    pub fn mask(&self, b: u32, child_depth: u8) -> u8 {
        if child_depth == 16 {
            self.leaf[b as usize].mask
        } else {
            self.inner[b as usize].mask()
        }
    }

    /// True when child `i` of the block `b` (children at `child_depth`) exists: one bit or one
    /// child code, without building the block's whole mask.
    #[inline]
    fn child_exists(&self, b: u32, child_depth: u8, i: usize) -> bool {
        if child_depth == 16 {
            self.leaf[b as usize].mask & (1 << i) != 0
        } else {
            self.inner[b as usize].exists(i)
        }
    }

    /// Child `i` of `n` if it exists.
    #[inline]
    pub fn child(&self, n: NodeRef, i: usize) -> Option<NodeRef> {
        let b = self.children(n);
        if b == NONE || !self.child_exists(b, n.depth + 1, i) {
            return None;
        }
        Some(NodeRef {
            depth: n.depth + 1,
            slot: i as u8,
            block: b,
        })
    }

    /// A block of children at `child_depth` with existence `mask`, every value `value` (and no
    /// grandchildren). The caller accounts for `size`.
    pub fn alloc_block(&mut self, child_depth: u8, mask: u8, value: f32) -> u32 {
        if child_depth == 16 {
            let blk = LeafBlock {
                value: [value; 8],
                mask,
            };
            match self.leaf_free.pop() {
                Some(b) => {
                    self.leaf[b as usize] = blk;
                    b
                }
                None => push_index(&mut self.leaf, blk),
            }
        } else {
            let blk = InnerBlock {
                value: [value; 8],
                child: std::array::from_fn(|i| if mask & (1 << i) != 0 { NONE } else { ABSENT }),
            };
            match self.inner_free.pop() {
                Some(b) => {
                    self.inner[b as usize] = blk;
                    b
                }
                None => push_inner(&mut self.inner, blk),
            }
        }
    }

    fn free_block(&mut self, b: u32, child_depth: u8) {
        if child_depth == 16 {
            self.leaf[b as usize].mask = 0;
            self.leaf_free.push(b);
        } else {
            self.inner[b as usize].child = [ABSENT; 8];
            self.inner_free.push(b);
        }
    }

    /// The block of `n`'s children, allocated empty (no child exists yet) when `n` has none.
    pub fn ensure_children_block(&mut self, n: NodeRef) -> u32 {
        let b = self.children(n);
        if b != NONE {
            return b;
        }
        let b = self.alloc_block(n.depth + 1, 0, 0.0);
        self.set_children(n, b);
        b
    }

    /// OctoMap `createNodeChild`: a new child `i` with value 0 (the node may be childless).
    pub fn create_child(&mut self, n: NodeRef, i: usize) -> NodeRef {
        let cd = n.depth + 1;
        let mut b = self.children(n);
        if b == NONE {
            b = self.alloc_block(cd, 0, 0.0);
            self.set_children(n, b);
        }
        if cd == 16 {
            let blk = &mut self.leaf[b as usize];
            blk.mask |= 1 << i;
            blk.value[i] = 0.0;
        } else {
            let blk = &mut self.inner[b as usize];
            blk.value[i] = 0.0;
            blk.child[i] = NONE;
        }
        self.size += 1;
        NodeRef {
            depth: cd,
            slot: i as u8,
            block: b,
        }
    }

    /// OctoMap `expandNode`: eight children copying the (childless) node's value.
    pub fn expand_node(&mut self, n: NodeRef) {
        debug_assert!(!self.has_children(n) && n.depth < 16);
        let b = self.alloc_block(n.depth + 1, 0xFF, self.value(n));
        self.set_children(n, b);
        self.size += 8;
    }

    /// OctoMap `isNodeCollapsible` + `pruneNode`: merges eight equal childless children.
    pub fn prune_node(&mut self, n: NodeRef) -> bool {
        let b = self.children(n);
        if b == NONE {
            return false;
        }
        let cd = n.depth + 1;
        match self.collapsible_value(b, cd) {
            Some(v0) => {
                self.collapse(n, b, cd, v0);
                true
            }
            None => false,
        }
    }

    /// OctoMap `getMaxChildLogOdds` (−FLT_MAX for a childless node).
    #[inline]
    pub fn max_child_value(&self, n: NodeRef) -> f32 {
        let b = self.children(n);
        if b == NONE {
            return f32::MIN;
        }
        self.max_in_block(b, n.depth + 1)
    }

    /// [`Storage::prune_node`], and where it does not prune, the node's value set to
    /// [`Storage::max_child_value`] (`updateNodeRecurs` on the way up), with the child block
    /// looked up once.
    #[inline]
    pub fn prune_or_max(&mut self, n: NodeRef) {
        let b = self.children(n);
        if b == NONE {
            self.set_value(n, f32::MIN);
            return;
        }
        let cd = n.depth + 1;
        match self.collapsible_value(b, cd) {
            Some(v0) => self.collapse(n, b, cd, v0),
            None => {
                let m = self.max_in_block(b, cd);
                self.set_value(n, m);
            }
        }
    }

    /// The common value of block `b`'s children (at `child_depth`) if the block can be pruned:
    /// all eight exist, none has children, all values equal (OctoMap `isNodeCollapsible`).
    #[inline]
    fn collapsible_value(&self, b: u32, child_depth: u8) -> Option<f32> {
        if child_depth == 16 {
            let blk = &self.leaf[b as usize];
            let equal = blk.value.iter().all(|&v| v == blk.value[0]);
            (blk.mask == 0xFF && equal).then_some(blk.value[0])
        } else {
            let blk = &self.inner[b as usize];
            // every child exists and is childless
            let equal = blk.value.iter().all(|&v| v == blk.value[0]);
            (equal && blk.child.iter().all(|&c| c == NONE)).then_some(blk.value[0])
        }
    }

    /// `pruneNode`'s merge: `n` takes value `v0` and loses its child block `b`.
    fn collapse(&mut self, n: NodeRef, b: u32, child_depth: u8, v0: f32) {
        self.set_value(n, v0);
        self.free_block(b, child_depth);
        self.set_children(n, NONE);
        self.size -= 8;
    }

    /// The largest value among the existing children of block `b` (at `child_depth`), in child
    /// order; −FLT_MAX if none exists.
    #[inline]
    fn max_in_block(&self, b: u32, child_depth: u8) -> f32 {
        let mut m = f32::MIN;
        if child_depth == 16 {
            let blk = &self.leaf[b as usize];
            for (i, &v) in blk.value.iter().enumerate() {
                if blk.mask & (1 << i) != 0 && v > m {
                    m = v;
                }
            }
        } else {
            // The children in the same order, existence read from the child codes directly.
            let blk = &self.inner[b as usize];
            for (&v, &c) in blk.value.iter().zip(&blk.child) {
                if c != ABSENT && v > m {
                    m = v;
                }
            }
        }
        m
    }

    /// Deletes child `i` of `n` with everything below it; frees `n`'s block when it empties.
    pub fn delete_child(&mut self, n: NodeRef, i: usize) {
        let Some(c) = self.child(n, i) else { return };
        self.delete_descendants(c);
        let b = c.block;
        let cd = c.depth;
        let mask = if cd == 16 {
            let blk = &mut self.leaf[b as usize];
            blk.mask &= !(1 << i);
            blk.mask
        } else {
            let blk = &mut self.inner[b as usize];
            blk.child[i] = ABSENT;
            blk.mask()
        };
        self.size -= 1;
        if mask == 0 {
            self.free_block(b, cd);
            self.set_children(n, NONE);
        }
    }

    /// Deletes all descendants of `n` (not `n` itself).
    pub fn delete_descendants(&mut self, n: NodeRef) {
        let b = self.children(n);
        if b == NONE {
            return;
        }
        let cd = n.depth + 1;
        let mask = self.mask(b, cd);
        for i in 0..8 {
            if mask & (1 << i) != 0 {
                self.delete_descendants(NodeRef {
                    depth: cd,
                    slot: i as u8,
                    block: b,
                });
                self.size -= 1;
            }
        }
        self.free_block(b, cd);
        self.set_children(n, NONE);
    }

    /// Number of existing nodes with `pred(value, has_children)`, in one pass over the arenas.
    /// `pred` also sees the slots of absent children (with whatever value they hold) and its
    /// answer there is dropped: no branch on existence, which is random from slot to slot.
    pub fn count_nodes(&self, pred: impl Fn(f32, bool) -> bool) -> usize {
        if !self.has_root {
            return 0;
        }
        let mut n = usize::from(pred(self.root_value, self.root_children != NONE));
        for blk in self.inner.iter().skip(FIRST_BLOCK as usize) {
            for (&v, &c) in blk.value.iter().zip(&blk.child) {
                n += usize::from((c != ABSENT) & pred(v, c != NONE));
            }
        }
        for blk in self.leaf.iter().skip(FIRST_BLOCK as usize) {
            for (i, &v) in blk.value.iter().enumerate() {
                n += usize::from((blk.mask >> i) & 1 != 0) & usize::from(pred(v, false));
            }
        }
        n
    }

    /// Number of existing nodes without children (OctoMap `getNumLeafNodes`).
    pub fn num_childless(&self) -> usize {
        if !self.has_root || self.root_children == NONE {
            return usize::from(self.has_root);
        }
        let skip = FIRST_BLOCK as usize;
        let inner = self.inner.iter().skip(skip);
        let childless = inner.map(|b| b.child.iter().filter(|&&c| c == NONE).count());
        let leafs = self
            .leaf
            .iter()
            .skip(skip)
            .map(|b| b.mask.count_ones() as usize);
        childless.sum::<usize>() + leafs.sum::<usize>()
    }

    /// Replaces every value (of existing and freed slots alike) by `f(value)`.
    pub fn map_values(&mut self, f: impl Fn(f32) -> f32) {
        self.root_value = f(self.root_value);
        self.inner
            .iter_mut()
            .for_each(|b| b.value = b.value.map(&f));
        self.leaf.iter_mut().for_each(|b| b.value = b.value.map(&f));
    }

    /// Bytes held by the arenas (capacity, i.e. what is really allocated).
    pub fn heap_bytes(&self) -> usize {
        self.inner.capacity() * std::mem::size_of::<InnerBlock>()
            + self.leaf.heap_bytes()
            + (self.inner_free.capacity() + self.leaf_free.capacity()) * 4
    }
}
