//! The pipeline's signed-distance map from C (`map.kind = "sdf"`, docs/design.md §18.9): which
//! kind of map the pipeline registers against ([`octoslam_slam_map_kind`]; the kind is chosen by
//! the TOML configuration, `[map] kind = "sdf"`, through `octoslam_slam_new_from_toml()`), the
//! map in the file format of §18.6 to and from a path (written atomically) or a caller buffer,
//! and its zero crossing (§18.8) as an `octoslam_octree` or a `.bt` file.
//!
//! Entry points: [`octoslam_slam_map_kind`], [`octoslam_slam_sdf_write_path`],
//! [`octoslam_slam_sdf_read_path`], [`octoslam_slam_sdf_write_buffer`],
//! [`octoslam_slam_sdf_read_buffer`], [`octoslam_slam_sdf_surface_copy`],
//! [`octoslam_slam_sdf_surface_write_bt`].

use std::ffi::c_char;

use super::boundary::{arg_mut, arg_path, arg_slice, status_boundary, Failure, Out};
use super::octree::octoslam_octree;
use super::octree_io::fill_buffer;
use super::slam::{octoslam_slam, slam_ref, slam_update};
use super::status::octoslam_status;
use crate::config::MapKind;

/// The kind of map a pipeline registers against.
pub type octoslam_map_kind = u32;
/// The occupancy octree (mode 3d) or grid pyramid (mode 2d) (config `kind = "occupancy"`).
pub const OCTOSLAM_MAP_KIND_OCCUPANCY: octoslam_map_kind = 1;
/// A signed-distance map: a sparse 3D volume (mode 3d) or a 2D grid (mode 2d) (`kind = "sdf"`).
pub const OCTOSLAM_MAP_KIND_SDF: octoslam_map_kind = 2;

/// Stores the kind of map `slam` registers against in `*out`.
///
/// Returns `OCTOSLAM_STATUS_OK`; `OCTOSLAM_STATUS_NULL_ARGUMENT`; `OCTOSLAM_STATUS_POISONED`.
///
/// Ownership: the caller keeps ownership of every argument; octoslam keeps no pointer after the call returns.
///
/// Thread safety: calls taking `const octoslam_slam *` may run concurrently on the same pipeline; none may overlap a call taking `octoslam_slam *` on it.
///
/// # Safety
/// `slam` must be NULL or a live pipeline; `out` NULL or valid for one write.
#[no_mangle]
pub unsafe extern "C" fn octoslam_slam_map_kind(
    slam: *const octoslam_slam,
    out: *mut octoslam_map_kind,
) -> octoslam_status {
    status_boundary(|| {
        let out = Out::new(out, "out")?;
        // SAFETY: NULL or a live handle no other call uses meanwhile (`# Safety`).
        let kind = match unsafe { slam_ref(slam) }?.config().map.kind {
            MapKind::Occupancy => OCTOSLAM_MAP_KIND_OCCUPANCY,
            MapKind::Sdf => OCTOSLAM_MAP_KIND_SDF,
        };
        // SAFETY: `Out` checked it non-NULL and aligned; valid for one write per `# Safety`.
        unsafe { out.write(kind) };
        Ok(())
    })
}

/// Writes the signed-distance map to a file (docs/design.md §18.6) atomically: a temporary file
/// in the same directory, flushed, renamed over `path`.
///
/// Returns `OCTOSLAM_STATUS_OK`; `OCTOSLAM_STATUS_IO` (`path` is then untouched);
/// `OCTOSLAM_STATUS_INVALID_ARGUMENT` (no signed-distance map, empty path);
/// `OCTOSLAM_STATUS_NULL_ARGUMENT`; `OCTOSLAM_STATUS_POISONED`.
///
/// Ownership: the caller keeps ownership of every argument; octoslam keeps no pointer after the call returns.
///
/// Thread safety: calls taking `const octoslam_slam *` may run concurrently on the same pipeline; none may overlap a call taking `octoslam_slam *` on it.
///
/// # Safety
/// `slam` must be NULL or a live pipeline; `path` NULL or a NUL-terminated string.
#[no_mangle]
pub unsafe extern "C" fn octoslam_slam_sdf_write_path(
    slam: *const octoslam_slam,
    path: *const c_char,
) -> octoslam_status {
    status_boundary(|| {
        let (s, path) = (
            // SAFETY: NULL or a live handle no other call uses meanwhile (`# Safety`).
            unsafe { slam_ref(slam) }?,
            // SAFETY: NULL or valid per `# Safety`; the callee checks NULL and alignment.
            unsafe { arg_path(path, "path") }?,
        );
        Ok(s.save_sdf_map(&path)?)
    })
}

/// Serialises the signed-distance map (§18.6) into the caller's buffer, with
/// `octoslam_octree_write_buffer()`'s length-in/out pattern: `*len` is the capacity on entry and
/// the byte count on success; a NULL `buf` stores the size needed only; a short buffer gives
/// `OCTOSLAM_STATUS_BUFFER_TOO_SMALL` with the size needed in `*len` and `buf` untouched.
///
/// Returns `OCTOSLAM_STATUS_OK`; `OCTOSLAM_STATUS_BUFFER_TOO_SMALL`;
/// `OCTOSLAM_STATUS_INVALID_ARGUMENT` (no signed-distance map); `OCTOSLAM_STATUS_NULL_ARGUMENT`
/// (`slam` or `len`); `OCTOSLAM_STATUS_POISONED`.
///
/// Ownership: the caller keeps ownership of every argument; octoslam keeps no pointer after the call returns.
///
/// Thread safety: calls taking `const octoslam_slam *` may run concurrently on the same pipeline; none may overlap a call taking `octoslam_slam *` on it.
///
/// # Safety
/// `slam` must be NULL or a live pipeline; `len` NULL or valid for reading and writing one
/// `size_t`; `buf` NULL or valid for writing `*len` bytes.
#[no_mangle]
pub unsafe extern "C" fn octoslam_slam_sdf_write_buffer(
    slam: *const octoslam_slam,
    buf: *mut u8,
    len: *mut usize,
) -> octoslam_status {
    status_boundary(|| {
        let (s, len) = (
            // SAFETY: NULL or a live handle no other call uses meanwhile (`# Safety`).
            unsafe { slam_ref(slam) }?,
            // SAFETY: NULL or valid per `# Safety`; the callee checks NULL and alignment.
            unsafe { arg_mut(len, "len") }?,
        );
        let map = s
            .sdf_map()
            .ok_or_else(|| Failure::invalid("the pipeline has no signed-distance map"))?;
        // SAFETY: `buf` / `len` valid per `# Safety`.
        unsafe { fill_buffer(&map.encode(), buf, len) }
    })
}

/// Replaces the signed-distance map by a file's (§18.6): it must hold the pipeline's dimension,
/// cell edge and number of levels. The pose, the octree and the 2D grid stay.
///
/// Returns `OCTOSLAM_STATUS_OK`; `OCTOSLAM_STATUS_IO`; `OCTOSLAM_STATUS_FORMAT` (a file the
/// reader refuses); `OCTOSLAM_STATUS_INVALID_ARGUMENT` (no signed-distance map, another
/// dimension, cell edge or number of levels, empty path); `OCTOSLAM_STATUS_NULL_ARGUMENT`;
/// `OCTOSLAM_STATUS_POISONED`. On failure the map is unchanged.
///
/// Ownership: the caller keeps ownership of every argument; octoslam keeps no pointer after the call returns.
///
/// Thread safety: needs exclusive access to `slam`: no other call may use it at the same time.
///
/// # Safety
/// `slam` must be NULL or a live pipeline; `path` NULL or a NUL-terminated string.
#[no_mangle]
pub unsafe extern "C" fn octoslam_slam_sdf_read_path(
    slam: *mut octoslam_slam,
    path: *const c_char,
) -> octoslam_status {
    status_boundary(|| {
        // SAFETY: NULL or valid per `# Safety`; the callee checks NULL and alignment.
        let path = unsafe { arg_path(path, "path") }?;
        // SAFETY: NULL or a live handle no other call uses meanwhile (`# Safety`).
        unsafe { slam_update(slam, |s| Ok(s.load_sdf_map(&path)?)) }
    })
}

/// Replaces the signed-distance map by `len` bytes of a §18.6 file, like
/// `octoslam_slam_sdf_read_path()`.
///
/// Returns `OCTOSLAM_STATUS_OK`; `OCTOSLAM_STATUS_FORMAT`; `OCTOSLAM_STATUS_INVALID_ARGUMENT`;
/// `OCTOSLAM_STATUS_NULL_ARGUMENT` (`slam`, or `data` with `len` > 0);
/// `OCTOSLAM_STATUS_POISONED`. On failure the map is unchanged.
///
/// Ownership: the caller keeps ownership of every argument; octoslam keeps no pointer after the call returns.
///
/// Thread safety: needs exclusive access to `slam`: no other call may use it at the same time.
///
/// # Safety
/// `slam` must be NULL or a live pipeline; `data` NULL or valid for reading `len` bytes.
#[no_mangle]
pub unsafe extern "C" fn octoslam_slam_sdf_read_buffer(
    slam: *mut octoslam_slam,
    data: *const u8,
    len: usize,
) -> octoslam_status {
    status_boundary(|| {
        // SAFETY: `data` NULL or valid for reading `len` bytes per `# Safety`.
        let data = unsafe { arg_slice(data, len, "data") }?;
        // SAFETY: NULL or a live handle no other call uses meanwhile (`# Safety`).
        unsafe { slam_update(slam, |s| Ok(s.load_sdf_map_bytes(data)?)) }
    })
}

/// The signed-distance map's zero crossing (§18.8: cells within half a cell of the surface
/// occupied, free space free, at the clamping bounds; a 2D map as one layer at z = 0) as a new
/// octree of the map's resolution.
///
/// Returns `OCTOSLAM_STATUS_OK` with the tree in `*out`; `OCTOSLAM_STATUS_INVALID_ARGUMENT` (no
/// signed-distance map); `OCTOSLAM_STATUS_OUT_OF_BOUNDS`; `OCTOSLAM_STATUS_NULL_ARGUMENT`;
/// `OCTOSLAM_STATUS_POISONED`. On failure `*out` is left unchanged.
///
/// Ownership: on success the caller owns the new tree and must release it with `octoslam_octree_free()`; octoslam keeps no pointer argument after the call returns.
///
/// Thread safety: calls taking `const octoslam_slam *` may run concurrently on the same pipeline; none may overlap a call taking `octoslam_slam *` on it.
///
/// # Safety
/// `slam` must be NULL or a live pipeline; `out` NULL or valid for one write.
#[no_mangle]
pub unsafe extern "C" fn octoslam_slam_sdf_surface_copy(
    slam: *const octoslam_slam,
    out: *mut *mut octoslam_octree,
) -> octoslam_status {
    status_boundary(|| {
        let out = Out::new(out, "out")?;
        // SAFETY: NULL or a live handle no other call uses meanwhile (`# Safety`).
        let tree = unsafe { slam_ref(slam) }?.sdf_surface_octree()?;
        // SAFETY: `Out` checked it non-NULL and aligned; valid for one write per `# Safety`.
        unsafe { out.write(octoslam_octree::boxed(tree)) };
        Ok(())
    })
}

/// Writes the zero crossing of `octoslam_slam_sdf_surface_copy()` to `path` as OctoMap `.bt`
/// (maximum likelihood, pruned), atomically as `octoslam_slam_sdf_write_path()`.
///
/// Returns `OCTOSLAM_STATUS_OK`; `OCTOSLAM_STATUS_IO`; `OCTOSLAM_STATUS_INVALID_ARGUMENT`;
/// `OCTOSLAM_STATUS_OUT_OF_BOUNDS`; `OCTOSLAM_STATUS_NULL_ARGUMENT`; `OCTOSLAM_STATUS_POISONED`.
///
/// Ownership: the caller keeps ownership of every argument; octoslam keeps no pointer after the call returns.
///
/// Thread safety: calls taking `const octoslam_slam *` may run concurrently on the same pipeline; none may overlap a call taking `octoslam_slam *` on it.
///
/// # Safety
/// `slam` must be NULL or a live pipeline; `path` NULL or a NUL-terminated string.
#[no_mangle]
pub unsafe extern "C" fn octoslam_slam_sdf_surface_write_bt(
    slam: *const octoslam_slam,
    path: *const c_char,
) -> octoslam_status {
    status_boundary(|| {
        let (s, path) = (
            // SAFETY: NULL or a live handle no other call uses meanwhile (`# Safety`).
            unsafe { slam_ref(slam) }?,
            // SAFETY: NULL or valid per `# Safety`; the callee checks NULL and alignment.
            unsafe { arg_path(path, "path") }?,
        );
        Ok(s.save_sdf_surface_bt(&path)?)
    })
}

#[cfg(test)]
#[path = "slam_sdf_tests.rs"]
mod tests;
