//! Writing the tree (docs/octomap-compat.md §5): single-cell updates with change detection,
//! batched updates of many distinct keys in one traversal, and the whole-tree structure edits.
//!
//! Entry points: [`OcTree::update_node`](crate::octree::OcTree::update_node),
//! `integrate`, `set_node_value`, `update_inner_occupancy` (`node.rs`);
//! `OcTree::update_batch` with [`BatchItem`] (`batch.rs`, what scan insertion applies);
//! [`OcTree::prune`](crate::octree::OcTree::prune), `expand`, `to_max_likelihood`,
//! `delete_node` (`prune.rs`).

mod batch;
mod node;
mod prune;

pub(crate) use batch::BatchItem;
