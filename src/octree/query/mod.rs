//! Reading the tree (docs/octomap-compat.md §9): lookups, 4×4×4 bricks, iterators, statistics
//! and the 2D slice. Ray casting (`castRay`) is with the ray traversal in `ray/`.
//!
//! Entry points: [`OcTree::search`](crate::octree::OcTree::search) with [`Found`] and the
//! in-crate [`PathCache`] (`search.rs`); [`OcTree::read_brick`](crate::octree::OcTree::read_brick)
//! with [`brick_index`], [`BRICK_CELLS`] (`brick.rs`); `iter_tree`, `iter_leafs`,
//! `iter_leafs_bbx` yielding [`NodeInfo`] through [`Iter`] (`iter.rs`); `metric_bounds`,
//! `memory_usage` and the other counts (`stats.rs`); `grid_slice` → [`GridSlice`] (`slice.rs`).

mod brick;
mod iter;
mod search;
mod slice;
mod stats;

pub use brick::{brick_index, BRICK_CELLS};
pub use iter::{Iter, NodeInfo};
pub use search::Found;
pub(crate) use search::PathCache;
pub use slice::GridSlice;
pub use stats::{OCTOMAP_NODE_SIZEOF, OCTOMAP_TREE_SIZEOF};
