//! Node storage: an arena of 8-child blocks instead of OctoMap's pointer-per-node layout.
//!
//! A node that has children owns one *block* holding its eight child slots (value + existence).
//! Blocks whose children sit at depth 16 can never have grandchildren, so they live in a
//! separate, smaller arena ([`LeafBlock`](blocks::LeafBlock): values and mask only); all other
//! blocks are [`InnerBlock`]s that hold, per child, one *code* telling existence and the child's
//! own block at once: [`ABSENT`], [`NONE`] (exists, childless) or a block index. An inner block
//! is one 64-byte cache line, so a search touches one line per level.
//!
//! Block indices 0 and 1 of both arenas are sentinels that are never allocated (`blocks.rs`).
//!
//! OctoMap semantics carried over exactly: a node "has children" iff at least one child exists
//! (we free a block the moment its mask becomes empty, which is OctoMap's all-NULL array);
//! new nodes start at log-odds 0; `expand` copies the parent's value into eight children; `prune`
//! merges eight childless children with bit-equal (`==`) values.
//!
//! Entry points: [`Storage`], [`NodeRef`] (`arena.rs`); [`InnerBlock`],
//! [`LeafBlock`](blocks::LeafBlock) and the child codes [`ABSENT`], [`NONE`], [`FIRST_BLOCK`]
//! (`blocks.rs`); [`Chunked`](chunked::Chunked), the leaf arena's chunked array (`chunked.rs`).

mod arena;
mod blocks;
mod chunked;

pub(crate) use arena::{NodeRef, Storage};
pub(crate) use blocks::{InnerBlock, ABSENT, FIRST_BLOCK, NONE};
