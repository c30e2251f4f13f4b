//! Keys: discrete cell addresses and their conversion to and from metric coordinates
//! (docs/octomap-compat.md §2, eqs. (1)–(3)).
//!
//! Entry points: [`OcTreeKey`] with the key arithmetic of the tree's levels
//! ([`adjust_key_at_depth`], [`compute_child_idx`], [`compute_child_key`],
//! [`compute_index_key`]; `tree_key.rs`), [`KeySpace`] (coordinate ↔ key; `space.rs`) and the
//! keys' Morton codes ([`morton()`], [`unmorton`], [`unmorton_fast`]; `morton.rs`).

mod morton;
mod space;
mod tree_key;

pub(crate) use morton::{morton, unmorton, unmorton_fast};
pub use space::KeySpace;
pub(crate) use tree_key::{
    adjust_key_at_depth, compute_child_idx, compute_child_key, compute_index_key,
};
pub use tree_key::{OcTreeKey, TREE_DEPTH, TREE_MAX_VAL};
