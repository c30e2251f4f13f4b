//! The OctoMap 1.9.7-exact occupancy octree.
//!
//! Entry points: [`OcTree`] (updates, queries, ray casting, scan insertion, iterators, statistics),
//! [`KeySpace`] (coordinate ↔ key arithmetic), [`OccupancyParams`] (the five log-odds parameters),
//! and the file formats in [`io`] (`.bt`, `.ot`, `.graph`, ASCII point clouds).
//!
//! Semantics follow OctoMap's `OccupancyOcTreeBase` / `OcTreeBaseImpl` bit for bit (see the
//! crate's differential tests against liboctomap); the storage is our own arena of 8-child blocks,
//! so no pointer-per-node layout leaks into the API.

pub mod batch;
mod blocks;
pub mod brick;
mod brick_walk;
mod chunked;
pub mod insert;
pub mod io;
pub mod iter;
pub mod key;
pub(crate) mod key_bits;
mod keyset;
pub mod params;
pub mod pose;
mod prune;
pub mod ray;
mod scan_keys;
pub mod search;
pub mod slice;
mod stats;
pub(crate) mod storage;
mod tree;
mod update;

pub use insert::{InsertOptions, InsertStats, KeyUpdate};
pub use iter::{Iter, NodeInfo};
pub use key::{KeySpace, OcTreeKey, Point3f, TREE_DEPTH, TREE_MAX_VAL};
pub use params::{logodds, probability, OccupancyParams};
pub use ray::{RayCast, RayStop};
pub use search::Found;
pub use stats::{OCTOMAP_NODE_SIZEOF, OCTOMAP_TREE_SIZEOF};
pub use tree::{BoundingBox, OcTree};
