//! Scan insertion: OctoMap's `computeUpdate` / `computeDiscreteUpdate` + `insertPointCloud`,
//! `insertPointCloudRays` and `insertRay` (docs/octomap-compat.md §7), with the 1.9.7
//! bounding-box semantics.
//!
//! The free and occupied key *sets* are all that matters for the result (docs/octomap-compat.md
//! §7.2: each cell is updated once per call; §5.3: the final tree is independent of the update
//! order), so they are built as bitmaps or sorted, de-duplicated vectors instead of hash sets
//! and applied as one Morton-ordered batch.
//!
//! Entry points: [`InsertOptions`] (`options.rs`); `OcTree::compute_update` → [`KeyUpdate`]
//! (`compute_update.rs`); `OcTree::insert_point_cloud`, `insert_point_cloud_parallel`,
//! `apply_update` → [`InsertStats`] (`point_cloud.rs`); `OcTree::insert_point_cloud_rays`,
//! `insert_ray` (`rays.rs`); their checked forms within the tree's memory budget,
//! `OcTree::try_insert_point_cloud` and the other `try_` calls (`budget.rs`). Below them, the no-bounding-box path: `OcTree::trace_scan`
//! (`scan_trace.rs`) traces every ray into `ScanKeySets`, a bitmap over the scan's key box read
//! out in Morton order (`keyset.rs`), with the DDA fused into the bitmap (`brick_walk.rs`).

mod brick_walk;
mod budget;
mod compute_update;
mod keyset;
mod options;
mod point_cloud;
mod rays;
mod scan_trace;

pub use budget::{PreparedInsert, BLOCK_BYTES, DEFAULT_MAX_MEMORY_BYTES};
pub use compute_update::KeyUpdate;
pub use options::InsertOptions;
pub use point_cloud::InsertStats;
