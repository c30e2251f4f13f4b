//! Ray traversal (docs/octomap-compat.md §6): OctoMap's `computeRayKeys`, the DDA that scan
//! insertion traces its free cells with, and `castRay`, the query that walks it until a hit.
//!
//! Entry points: [`OcTree::compute_ray_keys`](crate::octree::OcTree::compute_ray_keys),
//! `trace_ray` and `RayWalk` (`walk.rs`); [`OcTree::cast_ray`](crate::octree::OcTree::cast_ray),
//! [`RayCast`], [`RayStop`] (`cast.rs`).

mod cast;
mod walk;

pub use cast::{RayCast, RayStop};
pub(crate) use walk::{trace_ray, RayWalk};
