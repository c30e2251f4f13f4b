//! Octree files and buffers in OctoMap's formats: [`octoslam_octree_read_path`],
//! [`octoslam_octree_read_buffer`], [`octoslam_octree_write_path`],
//! [`octoslam_octree_write_buffer`]; the format is chosen by an [`octoslam_format`] value.
//!
//! `.bt` output equals liboctomap's `writeBinary` (maximum-likelihood values, pruned) byte for
//! byte, computed on a copy so the caller's tree keeps its probabilities; `.ot` output equals
//! `write` (the full tree). Buffers use the length-in/out pattern: `*len` holds the capacity
//! on entry and the byte count on return; a NULL buffer asks for the size only.

use std::ffi::c_char;
use std::path::Path;

use super::boundary::{arg_mut, arg_path, arg_slice, status_boundary, Failure, FfiResult, Out};
use super::octree::{octoslam_octree, tree_ref};
use super::status::octoslam_status;
use crate::octree::OcTree;

/// A file format: `OCTOSLAM_FORMAT_BT` or `OCTOSLAM_FORMAT_OT` (other values are rejected
/// with `OCTOSLAM_STATUS_INVALID_ARGUMENT`).
pub type octoslam_format = u32;
/// OctoMap's `.bt` "bonsai tree": maximum-likelihood occupancy, 2 bits per node.
pub const OCTOSLAM_FORMAT_BT: octoslam_format = 1;
/// OctoMap's `.ot` full tree: every node's log-odds (`OcTree` type only).
pub const OCTOSLAM_FORMAT_OT: octoslam_format = 2;

/// A checked [`octoslam_format`].
#[derive(Clone, Copy)]
pub(crate) enum Format {
    /// `.bt`.
    Bt,
    /// `.ot`.
    Ot,
}

/// The format behind a C value; an unknown value is `INVALID_ARGUMENT`.
pub(crate) fn parse_format(f: octoslam_format) -> FfiResult<Format> {
    match f {
        OCTOSLAM_FORMAT_BT => Ok(Format::Bt),
        OCTOSLAM_FORMAT_OT => Ok(Format::Ot),
        other => Err(Failure::invalid(format!(
            "unknown octoslam_format {other} (1 = .bt, 2 = .ot)"
        ))),
    }
}

/// A tree from `.bt` / `.ot` bytes (OctoMap's default occupancy parameters).
pub(crate) fn decode(data: &[u8], f: Format) -> FfiResult<OcTree> {
    Ok(match f {
        Format::Bt => OcTree::from_bt(data)?,
        Format::Ot => OcTree::from_ot(data)?,
    })
}

/// `.bt` (`writeBinary`, on a copy) or `.ot` (`write`) bytes of `tree`.
pub(crate) fn encode(tree: &OcTree, f: Format) -> Vec<u8> {
    match f {
        Format::Bt => tree.clone().write_bt(),
        Format::Ot => tree.write_ot(),
    }
}

/// `IO` naming the path.
pub(crate) fn io_failure(path: &Path, e: std::io::Error) -> Failure {
    Failure::new(octoslam_status::Io, format!("{}: {e}", path.display()))
}

/// Reads a `.bt` or `.ot` file into a new tree (OctoMap `readBinary` / `read`, with
/// OctoMap's default occupancy parameters).
///
/// Returns `OCTOSLAM_STATUS_OK` with the tree in `*out`; `OCTOSLAM_STATUS_IO` (cannot read);
/// `OCTOSLAM_STATUS_FORMAT` (malformed or truncated); `OCTOSLAM_STATUS_UNSUPPORTED_TREE_TYPE`
/// (a `.ot` of another tree type); `OCTOSLAM_STATUS_INVALID_ARGUMENT` (bad format value, empty
/// path); `OCTOSLAM_STATUS_NULL_ARGUMENT`. On failure `*out` is left unchanged.
///
/// Ownership: on success the caller owns the new tree and must release it with `octoslam_octree_free()`; octoslam keeps no pointer argument after the call returns.
///
/// Thread safety: may be called from any thread at any time.
///
/// # Safety
/// `path` must be NULL or a NUL-terminated string; `out` NULL or valid for one write.
#[no_mangle]
pub unsafe extern "C" fn octoslam_octree_read_path(
    path: *const c_char,
    format: octoslam_format,
    out: *mut *mut octoslam_octree,
) -> octoslam_status {
    status_boundary(|| {
        let (out, path, f) = (
            Out::new(out, "out")?,
            // SAFETY: NULL or valid per `# Safety`; the callee checks NULL and alignment.
            unsafe { arg_path(path, "path") }?,
            parse_format(format)?,
        );
        let data = std::fs::read(&path).map_err(|e| io_failure(&path, e))?;
        let tree = decode(&data, f)?;
        // SAFETY: `Out` checked it non-NULL and aligned; valid for one write per `# Safety`.
        unsafe { out.write(octoslam_octree::boxed(tree)) };
        Ok(())
    })
}

/// Reads `len` bytes of `.bt` or `.ot` data into a new tree, like `octoslam_octree_read_path()`.
///
/// Returns `OCTOSLAM_STATUS_OK` with the tree in `*out`; `OCTOSLAM_STATUS_FORMAT`;
/// `OCTOSLAM_STATUS_UNSUPPORTED_TREE_TYPE`; `OCTOSLAM_STATUS_INVALID_ARGUMENT` (bad format
/// value); `OCTOSLAM_STATUS_NULL_ARGUMENT` (`out`, or `data` with `len` > 0). On failure
/// `*out` is left unchanged.
///
/// Ownership: on success the caller owns the new tree and must release it with `octoslam_octree_free()`; octoslam keeps no pointer argument after the call returns.
///
/// Thread safety: may be called from any thread at any time.
///
/// # Safety
/// `data` must be NULL or point to `len` readable bytes; `out` NULL or valid for one write.
#[no_mangle]
pub unsafe extern "C" fn octoslam_octree_read_buffer(
    data: *const u8,
    len: usize,
    format: octoslam_format,
    out: *mut *mut octoslam_octree,
) -> octoslam_status {
    status_boundary(|| {
        let (out, data, f) = (
            Out::new(out, "out")?,
            // SAFETY: NULL or valid per `# Safety`; the callee checks NULL and alignment.
            unsafe { arg_slice(data, len, "data") }?,
            parse_format(format)?,
        );
        let tree = decode(data, f)?;
        // SAFETY: `Out` checked it non-NULL and aligned; valid for one write per `# Safety`.
        unsafe { out.write(octoslam_octree::boxed(tree)) };
        Ok(())
    })
}

/// Writes the tree to a file in `format` (replacing an existing file). `.bt` output is
/// liboctomap's `writeBinary` of this tree; the tree itself is not changed.
///
/// Returns `OCTOSLAM_STATUS_OK`; `OCTOSLAM_STATUS_IO`; `OCTOSLAM_STATUS_INVALID_ARGUMENT` (bad
/// format value, empty path); `OCTOSLAM_STATUS_NULL_ARGUMENT`; `OCTOSLAM_STATUS_POISONED`.
///
/// Ownership: the caller keeps ownership of every argument; octoslam keeps no pointer after the call returns.
///
/// Thread safety: calls taking `const octoslam_octree *` may run concurrently on the same tree; none may overlap a call taking `octoslam_octree *` on it.
///
/// # Safety
/// `tree` must be NULL or a live tree; `path` NULL or a NUL-terminated string.
#[no_mangle]
pub unsafe extern "C" fn octoslam_octree_write_path(
    tree: *const octoslam_octree,
    path: *const c_char,
    format: octoslam_format,
) -> octoslam_status {
    status_boundary(|| {
        let (t, path, f) = (
            // SAFETY: NULL or a live handle no other call uses meanwhile (`# Safety`).
            unsafe { tree_ref(tree) }?,
            // SAFETY: NULL or valid per `# Safety`; the callee checks NULL and alignment.
            unsafe { arg_path(path, "path") }?,
            parse_format(format)?,
        );
        std::fs::write(&path, encode(t, f)).map_err(|e| io_failure(&path, e))
    })
}

/// Serialises the tree in `format` into the caller's buffer. On entry `*len` is the capacity
/// of `buf` (bytes); on success it is the number of bytes written. With `buf` NULL nothing is
/// written but `*len` receives the size needed (status OK). When `*len` is too small the
/// status is `OCTOSLAM_STATUS_BUFFER_TOO_SMALL`, `buf` is untouched and `*len` receives the
/// size needed; the bytes do not change while the tree does not.
///
/// Returns `OCTOSLAM_STATUS_OK`; `OCTOSLAM_STATUS_BUFFER_TOO_SMALL`;
/// `OCTOSLAM_STATUS_INVALID_ARGUMENT` (bad format value); `OCTOSLAM_STATUS_NULL_ARGUMENT`
/// (`tree` or `len`); `OCTOSLAM_STATUS_POISONED`. On other failures nothing is written.
///
/// Ownership: the caller keeps ownership of every argument; octoslam keeps no pointer after the call returns.
///
/// Thread safety: calls taking `const octoslam_octree *` may run concurrently on the same tree; none may overlap a call taking `octoslam_octree *` on it.
///
/// # Safety
/// `tree` must be NULL or a live tree; `len` NULL or valid for reading and writing one
/// `size_t`; `buf` NULL or valid for writing `*len` bytes.
#[no_mangle]
pub unsafe extern "C" fn octoslam_octree_write_buffer(
    tree: *const octoslam_octree,
    format: octoslam_format,
    buf: *mut u8,
    len: *mut usize,
) -> octoslam_status {
    status_boundary(|| {
        // SAFETY: NULL or a live handle no other call uses meanwhile (`# Safety`).
        // SAFETY: NULL or valid per `# Safety`; the callee checks NULL and alignment.
        let (t, len, f) = (
            unsafe { tree_ref(tree) }?,
            unsafe { arg_mut(len, "len") }?,
            parse_format(format)?,
        );
        // SAFETY: `buf` / `len` valid per `# Safety`.
        unsafe { fill_buffer(&encode(t, f), buf, len) }
    })
}

/// The length-in/out pattern: copies `bytes` to `buf` when `*len` is large enough, stores the
/// byte count in `*len`; a NULL `buf` only stores the size; a short one is `BUFFER_TOO_SMALL`
/// with the size stored and `buf` untouched.
///
/// # Safety
/// A non-NULL `buf` must be valid for writing `*len` bytes.
pub(crate) unsafe fn fill_buffer(bytes: &[u8], buf: *mut u8, len: &mut usize) -> FfiResult<()> {
    if !buf.is_null() && *len < bytes.len() {
        let msg = format!("buffer holds {} bytes, the map needs {}", *len, bytes.len());
        *len = bytes.len();
        return Err(Failure::new(octoslam_status::BufferTooSmall, msg));
    }
    if !buf.is_null() {
        // SAFETY: `buf` holds at least `len` bytes (checked above) and is not our memory.
        unsafe { std::ptr::copy_nonoverlapping(bytes.as_ptr(), buf, bytes.len()) };
    }
    *len = bytes.len();
    Ok(())
}
