//! Exporting occupied voxels: into a caller buffer ([`octoslam_octree_occupied_voxels`]) or
//! through a callback ([`octoslam_octree_for_each_occupied`]).
//!
//! Both visit the occupied leaves (log-odds ≥ the occupancy threshold) in OctoMap's leaf
//! iterator order (depth-first, children 0–7); a pruned leaf is one voxel of its larger size.

use std::ffi::c_void;

use super::boundary::{arg_mut, status_boundary, Failure, Out};
use super::octree::{octoslam_octree, tree_ref};
use super::status::octoslam_status;
use crate::octree::OcTree;

/// One occupied voxel: its center (m, map frame; OctoMap's `float` `getCoordinate()`) and edge
/// length (m; the resolution, or more for a pruned leaf).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct octoslam_voxel {
    /// Center x (m).
    pub x: f32,
    /// Center y (m).
    pub y: f32,
    /// Center z (m).
    pub z: f32,
    /// Edge length (m).
    pub size: f64,
}

/// Called once per occupied voxel with the caller's `user` pointer, the center (m) and the
/// edge length (m). It must return normally: no C++ exception or `longjmp` may leave it.
pub type octoslam_voxel_callback =
    Option<unsafe extern "C" fn(user: *mut c_void, x: f32, y: f32, z: f32, size: f64)>;

fn occupied(tree: &OcTree) -> impl Iterator<Item = octoslam_voxel> + '_ {
    let keys = tree.key_space();
    tree.iter_leafs(0)
        .filter(|l| tree.params().is_occupied(l.value))
        .map(move |l| {
            let c = l.coordinate(keys);
            octoslam_voxel {
                x: c[0],
                y: c[1],
                z: c[2],
                size: l.size(keys),
            }
        })
}

/// Copies the occupied voxels into `buf`. On entry `*count` is the capacity of `buf` in
/// voxels; on success it is the number written. With `buf` NULL only `*count` is set, to the
/// number of occupied voxels (status OK). When the capacity is too small the status is
/// `OCTOSLAM_STATUS_BUFFER_TOO_SMALL`, `buf` is untouched and `*count` receives the number
/// needed.
///
/// Returns `OCTOSLAM_STATUS_OK`; `OCTOSLAM_STATUS_BUFFER_TOO_SMALL`;
/// `OCTOSLAM_STATUS_NULL_ARGUMENT` (`tree` or `count`); `OCTOSLAM_STATUS_INVALID_ARGUMENT`
/// (misaligned `buf`); `OCTOSLAM_STATUS_POISONED`. On other failures nothing is written.
///
/// Ownership: the caller keeps ownership of every argument; octoslam keeps no pointer after the call returns.
///
/// Thread safety: calls taking `const octoslam_octree *` may run concurrently on the same tree; none may overlap a call taking `octoslam_octree *` on it.
///
/// # Safety
/// `tree` must be NULL or a live tree; `count` NULL or valid for reading and writing one
/// `size_t`; `buf` NULL or valid for writing `*count` voxels.
#[no_mangle]
pub unsafe extern "C" fn octoslam_octree_occupied_voxels(
    tree: *const octoslam_octree,
    buf: *mut octoslam_voxel,
    count: *mut usize,
) -> octoslam_status {
    status_boundary(|| {
        // SAFETY: NULL or a live handle no other call uses meanwhile (`# Safety`).
        // SAFETY: NULL or valid per `# Safety`; the callee checks NULL and alignment.
        let (t, count) = (unsafe { tree_ref(tree) }?, unsafe {
            arg_mut(count, "count")
        }?);
        let out = Out::optional(buf, "buf")?;
        let voxels: Vec<octoslam_voxel> = occupied(t).collect();
        let capacity = std::mem::replace(count, voxels.len());
        if out.is_some() && capacity < voxels.len() {
            let msg = format!(
                "buffer holds {capacity} voxels, the tree has {}",
                voxels.len()
            );
            return Err(Failure::new(octoslam_status::BufferTooSmall, msg));
        }
        if out.is_some() {
            // SAFETY: `buf` holds at least `len` bytes (checked above) and is not our memory.
            unsafe { std::ptr::copy_nonoverlapping(voxels.as_ptr(), buf, voxels.len()) };
        }
        Ok(())
    })
}

/// Calls `callback(user, x, y, z, size)` once per occupied voxel, in order. The callback may
/// call functions taking `const octoslam_octree *` on the same tree, but none taking
/// `octoslam_octree *`.
///
/// Returns `OCTOSLAM_STATUS_OK`; `OCTOSLAM_STATUS_NULL_ARGUMENT` (`tree` or `callback`);
/// `OCTOSLAM_STATUS_POISONED`.
///
/// Ownership: the caller keeps ownership of every argument; octoslam keeps no pointer after the call returns.
///
/// Thread safety: calls taking `const octoslam_octree *` may run concurrently on the same tree; none may overlap a call taking `octoslam_octree *` on it.
///
/// # Safety
/// `tree` must be NULL or a live tree; `callback` NULL or a function safe to call with
/// `user` (which octoslam passes through untouched, so it may be NULL).
#[no_mangle]
pub unsafe extern "C" fn octoslam_octree_for_each_occupied(
    tree: *const octoslam_octree,
    callback: octoslam_voxel_callback,
    user: *mut c_void,
) -> octoslam_status {
    status_boundary(|| {
        // SAFETY: NULL or a live handle no other call uses meanwhile (`# Safety`).
        let t = unsafe { tree_ref(tree) }?;
        let callback = callback.ok_or_else(|| Failure::null("callback"))?;
        // SAFETY: the caller's callback is valid for `user_data` (`# Safety`).
        occupied(t).for_each(|v| unsafe { callback(user, v.x, v.y, v.z, v.size) });
        Ok(())
    })
}
