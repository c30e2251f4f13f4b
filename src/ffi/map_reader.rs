//! The [`octoslam_map_reader`] handle: read access to a pipeline's octree from other threads
//! while the pipeline keeps mapping (what a map publisher needs), the C side of
//! [`crate::slam::MapHandle`].
//!
//! Entry points: [`octoslam_slam_map_reader`] (a reader on a pipeline's map),
//! [`octoslam_map_reader_copy`] (the map as it is now, into a new `octoslam_octree`),
//! [`octoslam_map_reader_size`], [`octoslam_map_reader_free`]. Each call holds the map's read
//! lock only while it copies; a scan being inserted makes it wait. After a panic during an
//! insertion the map is poisoned: every reader call returns `OCTOSLAM_STATUS_POISONED`
//! instead of a half-updated tree, until the pipeline is reset or its map reloaded.

use super::boundary::{arg_ref, free_handle, into_handle, status_boundary, value_boundary, Out};
use super::octree::octoslam_octree;
use super::slam::{octoslam_slam, slam_ref};
use super::status::octoslam_status;
use crate::slam::MapHandle;

/// A shared handle on a pipeline's octree (opaque; only ever used through a pointer). It stays
/// valid after the pipeline is freed (it then reads the last map).
#[derive(Debug)]
pub struct octoslam_map_reader {
    handle: MapHandle,
}

/// Creates a reader on the pipeline's octree, for use on any thread while the pipeline maps.
///
/// Returns `OCTOSLAM_STATUS_OK` with the reader in `*out`; `OCTOSLAM_STATUS_NULL_ARGUMENT`;
/// `OCTOSLAM_STATUS_POISONED`. On failure `*out` is left unchanged.
///
/// Ownership: on success the caller owns the new map reader and must release it with `octoslam_map_reader_free()`; octoslam keeps no pointer argument after the call returns.
///
/// Thread safety: calls taking `const octoslam_slam *` may run concurrently on the same pipeline; none may overlap a call taking `octoslam_slam *` on it.
///
/// # Safety
/// `slam` must be NULL or a live pipeline; `out` NULL or valid for one write.
#[no_mangle]
pub unsafe extern "C" fn octoslam_slam_map_reader(
    slam: *const octoslam_slam,
    out: *mut *mut octoslam_map_reader,
) -> octoslam_status {
    status_boundary(|| {
        let out = Out::new(out, "out")?;
        // SAFETY: `slam` is NULL or a live pipeline that no call mutates meanwhile (contract).
        let handle = unsafe { slam_ref(slam) }?.map_handle();
        // SAFETY: `out` was checked non-NULL and aligned; the caller made it writable.
        unsafe { out.write(into_handle(octoslam_map_reader { handle })) };
        Ok(())
    })
}

/// Copies the map as it is now into a new tree (log-odds and sensor model included), under a
/// short read lock.
///
/// Returns `OCTOSLAM_STATUS_OK` with the tree in `*out`; `OCTOSLAM_STATUS_NULL_ARGUMENT`;
/// `OCTOSLAM_STATUS_POISONED` when a panic interrupted an insertion into the map. On failure
/// `*out` is left unchanged.
///
/// Ownership: on success the caller owns the new tree and must release it with `octoslam_octree_free()`; octoslam keeps no pointer argument after the call returns.
///
/// Thread safety: may be called from any thread at any time.
///
/// # Safety
/// `reader` must be NULL or a live reader; `out` NULL or valid for one write.
#[no_mangle]
pub unsafe extern "C" fn octoslam_map_reader_copy(
    reader: *const octoslam_map_reader,
    out: *mut *mut octoslam_octree,
) -> octoslam_status {
    status_boundary(|| {
        let out = Out::new(out, "out")?;
        // SAFETY: `reader` is NULL or a live reader; readers are only read (contract).
        let reader = unsafe { arg_ref(reader, "reader") }?;
        let tree = reader.handle.read()?.clone();
        // SAFETY: `out` was checked non-NULL and aligned; the caller made it writable.
        unsafe { out.write(octoslam_octree::boxed(tree)) };
        Ok(())
    })
}

/// Stores the map's node count (OctoMap `size()`) in `*out_nodes`.
///
/// Returns `OCTOSLAM_STATUS_OK`; `OCTOSLAM_STATUS_NULL_ARGUMENT`; `OCTOSLAM_STATUS_POISONED`.
///
/// Ownership: the caller keeps ownership of every argument; octoslam keeps no pointer after the call returns.
///
/// Thread safety: may be called from any thread at any time.
///
/// # Safety
/// `reader` must be NULL or a live reader; `out_nodes` NULL or valid for one write.
#[no_mangle]
pub unsafe extern "C" fn octoslam_map_reader_size(
    reader: *const octoslam_map_reader,
    out_nodes: *mut usize,
) -> octoslam_status {
    status_boundary(|| {
        let out = Out::new(out_nodes, "out_nodes")?;
        // SAFETY: `reader` is NULL or a live reader; readers are only read (contract).
        let reader = unsafe { arg_ref(reader, "reader") }?;
        let nodes = reader.handle.read()?.size();
        // SAFETY: `out_nodes` was checked non-NULL and aligned; the caller made it writable.
        unsafe { out.write(nodes) };
        Ok(())
    })
}

/// Releases a reader (the pipeline and its map are not affected). NULL is a no-op.
///
/// Ownership: takes back the map reader the caller owned; `reader` is invalid afterwards and must not be freed twice.
///
/// Thread safety: may be called from any thread at any time.
///
/// # Safety
/// `reader` must be NULL or a reader from `octoslam_slam_map_reader()` not freed before, and no
/// other call may use it during or after this one.
#[no_mangle]
pub unsafe extern "C" fn octoslam_map_reader_free(reader: *mut octoslam_map_reader) {
    value_boundary((), || {
        // SAFETY: `reader` is NULL or an unfreed pointer from `into_handle` (contract).
        unsafe { free_handle(reader) }
    })
}

#[cfg(test)]
#[path = "map_reader_tests.rs"]
mod tests;
