//! OctoMap's file formats (docs/octomap-compat.md §10–§11): `.bt` and `.ot` (`bt.rs`, `ot.rs`,
//! methods of [`OcTree`](crate::octree::OcTree)) and their shared text header (`header.rs`); the
//! ScanGraph `.graph` (`graph.rs`), `log2graph`'s text log (`ascii_log.rs`, methods of
//! [`ScanGraph`]) and `x y z` point clouds, plain or bzip2 (`pointcloud.rs`).
//!
//! Entry points: `OcTree::write_bt`, `write_bt_const`, `from_bt`, `read_bt_into`, `write_ot`,
//! `from_ot`; [`ScanGraph`] with [`ScanNode`], [`ScanEdge`] (`from_bytes`, `to_bytes`,
//! `from_plain_ascii`, …); [`parse_points`], [`read_points`], [`read_points_bz2`],
//! [`load_points`]; [`BT_MAGIC`], [`OT_MAGIC`], [`format_g`] (C's `%g`).

mod ascii_log;
mod bt;
mod graph;
mod header;
mod ot;
mod pointcloud;

pub use graph::{ScanEdge, ScanGraph, ScanNode};
pub use header::{format_g, BT_MAGIC, OT_MAGIC};
pub use pointcloud::{load_points, parse_points, read_points, read_points_bz2};
