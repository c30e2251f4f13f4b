//! The [`octoslam_octree`] handle: create, free, resolution, node counts and memory figures.
//!
//! Entry points: [`octoslam_octree_new`], [`octoslam_octree_free`],
//! [`octoslam_octree_resolution`], [`octoslam_octree_counts`], [`octoslam_octree_memory`].
//! Updates are in `octree_update`, queries in `octree_query`, files and buffers in
//! `octree_io`, occupied-voxel export in `octree_voxels`.

use super::boundary::{
    arg_mut, arg_ref, free_handle, into_handle, status_boundary, value_boundary, FfiResult,
    Guarded, Out,
};
use super::status::octoslam_status;
use crate::octree::OcTree;

/// An OctoMap 1.9.7-compatible occupancy octree (opaque; only ever used through a pointer).
///
/// Created by `octoslam_octree_new()` or `octoslam_octree_read_*()`, released by
/// `octoslam_octree_free()`. Functions that take `const octoslam_octree *` may run
/// concurrently on one tree; a function that takes `octoslam_octree *` needs it alone.
#[derive(Debug)]
pub struct octoslam_octree {
    inner: Guarded<OcTree>,
}

impl octoslam_octree {
    /// A new handle owning `tree`, as a pointer for C.
    pub(crate) fn boxed(tree: OcTree) -> *mut octoslam_octree {
        into_handle(octoslam_octree {
            inner: Guarded::new(tree),
        })
    }
}

/// The tree behind `p` for reading: NULL → `NULL_ARGUMENT`, poisoned → `POISONED`.
///
/// # Safety
/// A non-NULL `p` must be a live handle that no call mutates for `'a`.
pub(crate) unsafe fn tree_ref<'a>(p: *const octoslam_octree) -> FfiResult<&'a OcTree> {
    // SAFETY: NULL or valid per `# Safety`; the callee checks NULL and alignment.
    unsafe { arg_ref(p, "tree") }?.inner.get()
}

/// Runs `f` on the tree behind `p` for changing it (poisoning it if `f` panics).
///
/// # Safety
/// A non-NULL `p` must be a live handle that nothing else uses during the call.
pub(crate) unsafe fn tree_update<R>(
    p: *mut octoslam_octree,
    f: impl FnOnce(&mut OcTree) -> FfiResult<R>,
) -> FfiResult<R> {
    // SAFETY: NULL or valid per `# Safety`; the callee checks NULL and alignment.
    unsafe { arg_mut(p, "tree") }?.inner.update(f)
}

/// Creates an empty octree with leaf edge `resolution` (m) and OctoMap's default occupancy
/// parameters (hit 0.7, miss 0.4, clamping 0.1192 / 0.971, threshold 0.5).
///
/// Returns `OCTOSLAM_STATUS_OK` with the tree in `*out`; `OCTOSLAM_STATUS_INVALID_ARGUMENT`
/// when `resolution` is not a finite number > 0; `OCTOSLAM_STATUS_NULL_ARGUMENT` when `out` is
/// NULL. On failure `*out` is left unchanged.
///
/// Ownership: on success the caller owns the new tree and must release it with `octoslam_octree_free()`; octoslam keeps no pointer argument after the call returns.
///
/// Thread safety: may be called from any thread at any time.
///
/// # Safety
/// `out` must be NULL or valid for writing one pointer.
#[no_mangle]
pub unsafe extern "C" fn octoslam_octree_new(
    resolution: f64,
    out: *mut *mut octoslam_octree,
) -> octoslam_status {
    status_boundary(|| {
        let out = Out::new(out, "out")?;
        let tree = OcTree::new(resolution)?;
        // SAFETY: `Out` checked it non-NULL and aligned; valid for one write per `# Safety`.
        unsafe { out.write(octoslam_octree::boxed(tree)) };
        Ok(())
    })
}

/// Releases a tree. NULL is a no-op; a poisoned tree is released too.
///
/// Ownership: takes back the tree the caller owned; `tree` is invalid afterwards and must not be freed twice.
///
/// Thread safety: needs exclusive access to `tree`: no other call may use it at the same time.
///
/// # Safety
/// `tree` must be NULL or a tree from this library that has not been freed.
#[no_mangle]
pub unsafe extern "C" fn octoslam_octree_free(tree: *mut octoslam_octree) {
    value_boundary((), || {
        // SAFETY: NULL or a handle from `into_handle` not freed before (`# Safety`).
        unsafe { free_handle(tree) }
    })
}

/// Stores the leaf edge length (m) in `*out`.
///
/// Returns `OCTOSLAM_STATUS_OK`, or `OCTOSLAM_STATUS_NULL_ARGUMENT` / `OCTOSLAM_STATUS_POISONED`;
/// on failure `*out` is left unchanged.
///
/// Ownership: the caller keeps ownership of every argument; octoslam keeps no pointer after the call returns.
///
/// Thread safety: calls taking `const octoslam_octree *` may run concurrently on the same tree; none may overlap a call taking `octoslam_octree *` on it.
///
/// # Safety
/// `tree` must be NULL or a live tree; `out` must be NULL or valid for one write.
#[no_mangle]
pub unsafe extern "C" fn octoslam_octree_resolution(
    tree: *const octoslam_octree,
    out: *mut f64,
) -> octoslam_status {
    status_boundary(|| {
        let out = Out::new(out, "out")?;
        // SAFETY: NULL or a live handle no other call uses meanwhile (`# Safety`).
        let t = unsafe { tree_ref(tree) }?;
        // SAFETY: `Out` checked it non-NULL and aligned; valid for one write per `# Safety`.
        unsafe { out.write(t.resolution()) };
        Ok(())
    })
}

/// Node counts of a tree (OctoMap's `size()`, `getNumLeafNodes()` and the leaf split by the
/// occupancy threshold).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct octoslam_node_counts {
    /// All nodes, root included (OctoMap `size()`; 0 for an empty tree).
    pub nodes: usize,
    /// Nodes without children (OctoMap `getNumLeafNodes()`).
    pub leafs: usize,
    /// Leaves with log-odds ≥ the occupancy threshold.
    pub occupied_leafs: usize,
    /// The other leaves.
    pub free_leafs: usize,
}

/// Stores the tree's node counts in `*out`.
///
/// Returns `OCTOSLAM_STATUS_OK`, or `OCTOSLAM_STATUS_NULL_ARGUMENT` / `OCTOSLAM_STATUS_POISONED`;
/// on failure `*out` is left unchanged.
///
/// Ownership: the caller keeps ownership of every argument; octoslam keeps no pointer after the call returns.
///
/// Thread safety: calls taking `const octoslam_octree *` may run concurrently on the same tree; none may overlap a call taking `octoslam_octree *` on it.
///
/// # Safety
/// `tree` must be NULL or a live tree; `out` must be NULL or valid for one write.
#[no_mangle]
pub unsafe extern "C" fn octoslam_octree_counts(
    tree: *const octoslam_octree,
    out: *mut octoslam_node_counts,
) -> octoslam_status {
    status_boundary(|| {
        let out = Out::new(out, "out")?;
        // SAFETY: NULL or a live handle no other call uses meanwhile (`# Safety`).
        let t = unsafe { tree_ref(tree) }?;
        let (occupied_leafs, free_leafs) = t.occupied_free_leafs();
        let leafs = occupied_leafs + free_leafs;
        // SAFETY: `Out` checked it non-NULL and aligned; valid for one write per `# Safety`.
        unsafe {
            out.write(octoslam_node_counts {
                nodes: t.size(),
                leafs,
                occupied_leafs,
                free_leafs,
            })
        };
        Ok(())
    })
}

/// Memory figures of a tree (bytes).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct octoslam_memory_figures {
    /// What liboctomap would use for this tree on 64-bit Linux (its `memoryUsage()`, the figure
    /// octomap-tools print).
    pub octomap_memory_usage: usize,
    /// What this tree really holds on the heap (node arenas by capacity, change detection).
    pub heap_bytes: usize,
    /// A dense `float` grid over the tree's extent (OctoMap `memoryFullGrid()`; 0 when empty).
    pub full_grid_bytes: u64,
}

/// Stores the tree's memory figures in `*out`.
///
/// Returns `OCTOSLAM_STATUS_OK`, or `OCTOSLAM_STATUS_NULL_ARGUMENT` / `OCTOSLAM_STATUS_POISONED`;
/// on failure `*out` is left unchanged.
///
/// Ownership: the caller keeps ownership of every argument; octoslam keeps no pointer after the call returns.
///
/// Thread safety: calls taking `const octoslam_octree *` may run concurrently on the same tree; none may overlap a call taking `octoslam_octree *` on it.
///
/// # Safety
/// `tree` must be NULL or a live tree; `out` must be NULL or valid for one write.
#[no_mangle]
pub unsafe extern "C" fn octoslam_octree_memory(
    tree: *const octoslam_octree,
    out: *mut octoslam_memory_figures,
) -> octoslam_status {
    status_boundary(|| {
        let out = Out::new(out, "out")?;
        // SAFETY: NULL or a live handle no other call uses meanwhile (`# Safety`).
        let t = unsafe { tree_ref(tree) }?;
        let (octomap_memory_usage, heap_bytes) = (t.memory_usage(), t.heap_bytes());
        // SAFETY: `Out` checked it non-NULL and aligned; valid for one write per `# Safety`.
        unsafe {
            out.write(octoslam_memory_figures {
                octomap_memory_usage,
                heap_bytes,
                full_grid_bytes: t.memory_full_grid(),
            })
        };
        Ok(())
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ffi::boundary::FfiResult;
    use crate::ffi::{octoslam_octree_update_node, octoslam_point3f};

    #[test]
    fn a_panic_while_updating_poisons_the_handle() {
        // SAFETY: test code: live handles and valid pointers made above.
        unsafe {
            let mut t = std::ptr::null_mut();
            assert_eq!(octoslam_octree_new(0.1, &mut t), octoslam_status::Ok);
            let s = status_boundary(|| tree_update(t, |_| -> FfiResult<()> { panic!("injected") }));
            assert_eq!(s, octoslam_status::Panic);
            let mut counts = octoslam_node_counts::default();
            assert_eq!(
                octoslam_octree_counts(t, &mut counts),
                octoslam_status::Poisoned
            );
            let p = octoslam_point3f::default();
            assert_eq!(
                octoslam_octree_update_node(t, p, true, std::ptr::null_mut()),
                octoslam_status::Poisoned
            );
            octoslam_octree_free(t);
        }
    }

    #[test]
    fn outputs_are_untouched_on_failure() {
        // SAFETY: test code: live handles and valid pointers made above.
        unsafe {
            let marker = 0x5a5a_usize as *mut octoslam_octree;
            let mut t = marker;
            assert_eq!(
                octoslam_octree_new(f64::INFINITY, &mut t),
                octoslam_status::InvalidArgument
            );
            assert_eq!(t, marker);
            let mut res = -1.0;
            assert_eq!(
                octoslam_octree_resolution(std::ptr::null(), &mut res),
                octoslam_status::NullArgument
            );
            assert_eq!(res, -1.0);
        }
    }
}
