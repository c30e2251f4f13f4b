//! The two kinds of 8-child block of the node arenas ([`InnerBlock`], [`LeafBlock`]), the
//! child codes of inner blocks ([`ABSENT`], [`NONE`], a block index) and the arenas' append.
//!
//! Block indices 0 and 1 of both arenas are sentinels, never allocated: inner block [`ABSENT`]
//! has eight absent children and inner block [`NONE`] eight childless ones, so a search walk
//! that has left the tree reads a sentinel that names itself and goes on without a branch
//! (`query/search.rs`); leaf blocks 0 and 1 have no children.
//!
//! Entry points: [`InnerBlock`], [`LeafBlock`], [`ABSENT`], [`NONE`], [`FIRST_BLOCK`],
//! [`push_index`], [`push_inner`].

use super::chunked::Chunked;

/// Child code "no such child" (inner-block slots only); also the sentinel block of that name.
pub(crate) const ABSENT: u32 = 0;

/// "No block" marker for child-block indices: the node exists and has no children.
pub(crate) const NONE: u32 = 1;

/// The first index a real block can have (0 and 1 are the sentinels).
pub(crate) const FIRST_BLOCK: u32 = 2;

/// Eight children at depth < 16: values and per child [`ABSENT`], [`NONE`] or the index of its
/// own block. One cache line.
#[derive(Clone, Debug)]
#[repr(C, align(64))]
pub(crate) struct InnerBlock {
    pub value: [f32; 8],
    pub child: [u32; 8],
}

impl InnerBlock {
    /// Existence mask of the eight children (bit `i` = child `i`).
    #[inline]
    pub fn mask(&self) -> u8 {
        let mut m = 0;
        for (i, &c) in self.child.iter().enumerate() {
            m |= u8::from(c != ABSENT) << i;
        }
        m
    }

    /// True when child `i` exists.
    #[inline]
    pub fn exists(&self, i: usize) -> bool {
        self.child[i] != ABSENT
    }
}

/// Eight children at depth 16 (always leaves): values and existence mask.
#[derive(Clone, Debug)]
pub(crate) struct LeafBlock {
    pub value: [f32; 8],
    pub mask: u8,
}

/// Appends to a leaf arena and returns the index.
pub(crate) fn push_index<T>(v: &mut Chunked<T>, item: T) -> u32 {
    let i = v.len();
    assert!(
        i < u32::MAX as usize,
        "octree arena exceeds 2^32 - 1 blocks"
    );
    v.push(item);
    i as u32
}

/// Appends to the inner arena, one contiguous array (a search reads a block per level, and a
/// chunk table would add a dependent load to each). It grows by a quarter of its length, not
/// by doubling, so at most a fifth of it is unused (a large `realloc` moves pages, not bytes).
pub(crate) fn push_inner(v: &mut Vec<InnerBlock>, item: InnerBlock) -> u32 {
    let i = v.len();
    assert!(
        i < u32::MAX as usize,
        "octree arena exceeds 2^32 - 1 blocks"
    );
    if i == v.capacity() {
        v.reserve_exact((i / 4).max(64));
    }
    v.push(item);
    i as u32
}
