//! The OctoMap 1.9.7-exact occupancy octree.
//!
//! Entry points: [`OcTree`] (updates, queries, ray casting, scan insertion, iterators, statistics),
//! [`KeySpace`] (coordinate ↔ key arithmetic), [`OccupancyParams`] (the five log-odds parameters),
//! [`octomath`] (OctoMap's f32 point, vector, quaternion and pose arithmetic) and the file formats
//! in [`io`] (`.bt`, `.ot`, `.graph`, ASCII point clouds).
//!
//! Semantics follow OctoMap's `OccupancyOcTreeBase` / `OcTreeBaseImpl` bit for bit (see the
//! crate's differential tests against liboctomap and docs/octomap-compat.md); the storage is our
//! own arena of 8-child blocks, so no pointer-per-node layout leaks into the API.
//!
//! Layout, in the order of docs/octomap-compat.md: `key/` (keys, coordinate ↔ key, Morton codes;
//! §2), `tree.rs` ([`OcTree`] and its accessors; §3), `params.rs` (§4), `update/` (single-cell
//! and batched updates, pruning; §5), `ray/` (computeRayKeys, castRay; §6), `insert/` (scan
//! insertion; §7), `octomath.rs` (§8, §11.3), `query/` (search, bricks, iterators, statistics,
//! the 2D slice; §9), `io/` (§10–§11) and `storage/` (the node arena; §15). Only this file and
//! the public modules [`octomath`] and [`io`] make up the API; everything else is internal.

mod insert;
pub mod io;
mod key;
pub mod octomath;
mod params;
mod query;
mod ray;
mod storage;
mod tree;
mod update;

pub use insert::{InsertOptions, InsertStats, KeyUpdate, PreparedInsert};
pub use insert::{BLOCK_BYTES, DEFAULT_MAX_MEMORY_BYTES};
pub use key::{KeySpace, OcTreeKey, TREE_DEPTH, TREE_MAX_VAL};
pub use octomath::Point3f;
pub use params::{logodds, probability, OccupancyParams};
pub use query::{brick_index, Found, GridSlice, Iter, NodeInfo, BRICK_CELLS};
pub use query::{OCTOMAP_NODE_SIZEOF, OCTOMAP_TREE_SIZEOF};
pub use ray::{RayCast, RayStop};
pub use tree::{BoundingBox, OcTree};
