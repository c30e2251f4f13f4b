//! The C ABI (`include/octoslam.h`, generated from this module by cbindgen 0.24.3).
//!
//! Entry points, one file per concept:
//! - `status`: [`octoslam_status`] (OK = 0); `status_text`: [`octoslam_status_str`],
//!   [`octoslam_last_error_message`].
//! - `version`: `OCTOSLAM_VERSION_*` macros, [`octoslam_version`], [`octoslam_version_number`].
//! - `octree`: the [`octoslam_octree`] handle — [`octoslam_octree_new`],
//!   [`octoslam_octree_free`], [`octoslam_octree_resolution`], [`octoslam_octree_counts`],
//!   [`octoslam_octree_memory`].
//! - `octree_update`: [`octoslam_octree_insert_point_cloud`], [`octoslam_octree_update_node`],
//!   [`octoslam_octree_set_max_memory_bytes`].
//! - `octree_query`: [`octoslam_octree_occupancy`], [`octoslam_octree_cast_ray`].
//! - `octree_io`: `.bt` / `.ot` from and to a path or a caller buffer.
//! - `octree_voxels`: occupied voxel centers into a buffer or through a callback.
//! - `slam`: the [`octoslam_slam`] pipeline handle — [`octoslam_slam_new`],
//!   [`octoslam_slam_new_from_toml`], [`octoslam_slam_free`], [`octoslam_slam_reset`],
//!   [`octoslam_slam_pose`], [`octoslam_slam_set_initial_pose`].
//! - `slam_config`: [`octoslam_slam_config`] and [`octoslam_slam_config_default`] (with
//!   `struct_size` for ABI evolution), [`octoslam_planar_pose`], [`octoslam_mount_pose`].
//! - `slam_scan`: [`octoslam_slam_process`] — an [`octoslam_slam_input`] (scan, attitude,
//!   altitude, optional motion prior) in; `slam_estimate`: the [`octoslam_estimate`] out.
//! - `slam_map`: [`octoslam_slam_map_copy`] (into a new `octoslam_octree`), `.bt` / `.ot` to and
//!   from a path or a caller buffer ([`octoslam_slam_map_write_buffer`] …).
//! - `slam_sdf`: the signed-distance map (`map.kind = "sdf"`): [`octoslam_slam_map_kind`], the
//!   map to and from a path or a buffer ([`octoslam_slam_sdf_write_path`] …), its zero crossing
//!   as a tree or `.bt` ([`octoslam_slam_sdf_surface_copy`], [`octoslam_slam_sdf_surface_write_bt`]).
//! - `map_reader`: the [`octoslam_map_reader`] handle — [`octoslam_slam_map_reader`],
//!   [`octoslam_map_reader_copy`], [`octoslam_map_reader_size`], [`octoslam_map_reader_free`]:
//!   the map read from other threads while the pipeline maps, refused once poisoned.
//! - `sync`: the [`octoslam_sensor_sync`] stamp-matching handle — [`octoslam_sync_config`] and
//!   [`octoslam_sync_config_default`], [`octoslam_sensor_sync_new`], [`octoslam_sensor_sync_free`],
//!   [`octoslam_sensor_sync_clear`]; `sync_io`: readings in (`_push_imu`, `_push_altitude`,
//!   `_push_odometry`), a scan's values out (`_settled`, `_attitude`, `_altitude`, `_odometry`,
//!   `_odometry_increment`).
//! - `failure` (internal): the panic boundary shared with the cxx bridge (`Failure`, the catch,
//!   the poison flag); `boundary` (internal): its C side (status and last-error message) and
//!   the argument checks. Dependencies go one way: `status` ← `failure` ← `boundary` ← the
//!   exported functions.
//!
//! Conventions (the same for every handle):
//! - Every fallible function returns an [`octoslam_status`]; outputs go through pointer
//!   arguments named `out*` and are written only on success. The one exception is the
//!   length-in/out pattern (`*len` / `*count`), which receives the size needed together with
//!   `OCTOSLAM_STATUS_BUFFER_TOO_SMALL`.
//! - Every body runs inside `catch_unwind`: a Rust panic never crosses into C. A panic while a
//!   handle is being changed poisons it (`OCTOSLAM_STATUS_POISONED` afterwards; `_free` still
//!   works). The crate must be built with `panic = "unwind"` (the default).
//! - NULL, misaligned or oversized pointer arguments are reported, never dereferenced.
//! - Every exported function's doc carries one sentence of each kind below, verbatim, and a
//!   `# Safety` section (`tests/ffi_boundary.rs` checks this and the boundary):
//!   - Ownership: the caller keeps ownership of every argument; octoslam keeps no pointer after the call returns.
//!   - Ownership: on success the caller owns the new tree and must release it with `octoslam_octree_free()`; octoslam keeps no pointer argument after the call returns.
//!   - Ownership: takes back the tree the caller owned; `tree` is invalid afterwards and must not be freed twice.
//!   - Ownership: on success the caller owns the new pipeline and must release it with `octoslam_slam_free()`; octoslam keeps no pointer argument after the call returns.
//!   - Ownership: takes back the pipeline the caller owned; `slam` is invalid afterwards and must not be freed twice.
//!   - Ownership: on success the caller owns the new synchroniser and must release it with `octoslam_sensor_sync_free()`; octoslam keeps no pointer argument after the call returns.
//!   - Ownership: takes back the synchroniser the caller owned; `sync` is invalid afterwards and must not be freed twice.
//!   - Ownership: on success the caller owns the new map reader and must release it with `octoslam_map_reader_free()`; octoslam keeps no pointer argument after the call returns.
//!   - Ownership: takes back the map reader the caller owned; `reader` is invalid afterwards and must not be freed twice.
//!   - Ownership: the returned string is static; the caller must not free or modify it.
//!   - Ownership: the string belongs to octoslam and stays valid until the next octoslam call on the same thread; copy it to keep it. The caller must not free or modify it.
//!   - Ownership: no pointers are involved.
//!   - Thread safety: calls taking `const octoslam_octree *` may run concurrently on the same tree; none may overlap a call taking `octoslam_octree *` on it.
//!   - Thread safety: needs exclusive access to `tree`: no other call may use it at the same time.
//!   - Thread safety: calls taking `const octoslam_slam *` may run concurrently on the same pipeline; none may overlap a call taking `octoslam_slam *` on it.
//!   - Thread safety: needs exclusive access to `slam`: no other call may use it at the same time.
//!   - Thread safety: calls taking `const octoslam_sensor_sync *` may run concurrently on the same synchroniser; none may overlap a call taking `octoslam_sensor_sync *` on it.
//!   - Thread safety: needs exclusive access to `sync`: no other call may use it at the same time.
//!   - Thread safety: may be called from any thread at any time.
//!   - Thread safety: may be called from any thread at any time; each thread has its own message.
//!
//! Different handles are independent: any calls on different trees or pipelines may run
//! concurrently. A pipeline's map leaves it as a copy (`octoslam_slam_map_copy()` into a
//! new `octoslam_octree`, or serialised bytes), or through an `octoslam_map_reader`, whose
//! calls take the map's own read lock: a publisher thread can copy the map through a reader
//! while another thread keeps calling `octoslam_slam_process()`.
//!
//! The SLAM handle is an opaque struct around `Guarded<Slam>` with `slam_ref` / `slam_update`
//! helpers like [`octree`]'s. Input enumerations (`octoslam_format`, `octoslam_map_mode`,
//! `octoslam_mapping_policy`, `octoslam_altitude_kind`, `octoslam_motion_prior_kind`) are
//! `uint32_t` typedefs with `#define`d values starting at 1, so an unknown or zeroed value is
//! reported instead of being undefined behaviour; output enumerations are C enums.
// C type names follow `octoslam_<noun>`, exactly as in the header.
#![allow(non_camel_case_types)]

mod boundary;
pub(crate) mod failure;
pub mod map_reader;
pub mod octree;
pub mod octree_io;
pub mod octree_query;
pub mod octree_update;
pub mod octree_voxels;
pub mod point;
pub mod slam;
pub mod slam_config;
pub mod slam_estimate;
pub mod slam_map;
pub mod slam_scan;
pub mod slam_sdf;
pub mod status;
pub mod status_text;
pub mod sync;
pub mod sync_io;
pub mod version;

pub use map_reader::*;
pub use octree::*;
pub use octree_io::*;
pub use octree_query::*;
pub use octree_update::*;
pub use octree_voxels::*;
pub use point::*;
pub use slam::*;
pub use slam_config::*;
pub use slam_estimate::*;
pub use slam_map::*;
pub use slam_scan::*;
pub use slam_sdf::*;
pub use status::*;
pub use status_text::*;
pub use sync::*;
pub use sync_io::*;
pub use version::*;

/// Handles cross threads as the docs promise: trees and pipelines must be `Send` (created on one
/// thread, used or freed on another) and `Sync` (concurrent `const` calls).
const _: fn() = || {
    fn assert_send_sync<T: Send + Sync>() {}
    assert_send_sync::<octree::octoslam_octree>();
    assert_send_sync::<slam::octoslam_slam>();
    assert_send_sync::<sync::octoslam_sensor_sync>();
    assert_send_sync::<map_reader::octoslam_map_reader>();
};
