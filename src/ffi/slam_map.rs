//! The pipeline's octree from C: [`octoslam_slam_map_copy`] (into a new `octoslam_octree`, so
//! every octree function applies to it), [`octoslam_slam_map_write_path`] /
//! [`octoslam_slam_map_write_buffer`] and [`octoslam_slam_map_read_path`] /
//! [`octoslam_slam_map_read_buffer`], with `octree_io`'s format values and buffer pattern.
//!
//! Loading replaces the octree only (the pose and, in mode 2d, the grid stay); files and
//! buffers both reach [`Slam::load_map_bytes`] after their bytes were checked against the
//! format the caller named.

use std::ffi::c_char;

use super::boundary::{arg_mut, arg_path, arg_slice, status_boundary, Failure, FfiResult, Out};
use super::octree::octoslam_octree;
use super::octree_io::{
    decode, encode, fill_buffer, io_failure, octoslam_format, parse_format, Format,
};
use super::slam::{octoslam_slam, slam_ref, slam_update};
use super::status::octoslam_status;
use crate::slam::Slam;

/// Refuses data the pipeline could not load:
/// malformed bytes (`FORMAT` / `UNSUPPORTED_TREE_TYPE`) or another resolution
/// (`INVALID_ARGUMENT`).
fn check_loadable(slam: &Slam, data: &[u8], f: Format) -> FfiResult<()> {
    check_budget(slam, data.len() as u64)?;
    let tree = decode(data, f)?;
    let want = slam.config().map.map_resolution;
    if tree.resolution() != want {
        return Err(Failure::invalid(format!(
            "the map has resolution {} m, the pipeline {want} m",
            tree.resolution()
        )));
    }
    Ok(())
}

/// Map data of `bytes` must fit in the pipeline's `[map] max_memory_bytes` (`OVER_BUDGET`).
fn check_budget(slam: &Slam, bytes: u64) -> FfiResult<()> {
    let max = slam.config().map.max_memory_bytes;
    if bytes > max {
        return Err(crate::Error::OverBudget(format!(
            "map data: {bytes} bytes, over [map] max_memory_bytes = {max}"
        ))
        .into());
    }
    Ok(())
}

/// Checks `data` as format `f` and the pipeline's resolution, then replaces the octree.
fn load(slam: &mut Slam, data: &[u8], f: Format) -> FfiResult<()> {
    check_loadable(slam, data, f)?;
    Ok(slam.load_map_bytes(data)?)
}

/// Copies the pipeline's octree into a new tree (its log-odds and sensor model included); the
/// copy does not follow later scans and may outlive the pipeline.
///
/// Returns `OCTOSLAM_STATUS_OK` with the tree in `*out`; `OCTOSLAM_STATUS_NULL_ARGUMENT`;
/// `OCTOSLAM_STATUS_POISONED`. On failure `*out` is left unchanged.
///
/// Ownership: on success the caller owns the new tree and must release it with `octoslam_octree_free()`; octoslam keeps no pointer argument after the call returns.
///
/// Thread safety: calls taking `const octoslam_slam *` may run concurrently on the same pipeline; none may overlap a call taking `octoslam_slam *` on it.
///
/// # Safety
/// `slam` must be NULL or a live pipeline; `out` NULL or valid for one write.
#[no_mangle]
pub unsafe extern "C" fn octoslam_slam_map_copy(
    slam: *const octoslam_slam,
    out: *mut *mut octoslam_octree,
) -> octoslam_status {
    status_boundary(|| {
        let out = Out::new(out, "out")?;
        // SAFETY: NULL or a live handle no other call uses meanwhile (`# Safety`).
        let tree = unsafe { slam_ref(slam) }?.map_handle().read()?.clone();
        // SAFETY: `Out` checked it non-NULL and aligned; valid for one write per `# Safety`.
        unsafe { out.write(octoslam_octree::boxed(tree)) };
        Ok(())
    })
}

/// Writes the pipeline's octree to a file in `format` (replacing an existing file), as
/// `octoslam_octree_write_path()` writes a tree: `.bt` is liboctomap's `writeBinary` of it
/// (on a copy: the live map keeps its log-odds), `.ot` the full tree.
///
/// Returns `OCTOSLAM_STATUS_OK`; `OCTOSLAM_STATUS_IO`; `OCTOSLAM_STATUS_INVALID_ARGUMENT` (bad
/// format value, empty path); `OCTOSLAM_STATUS_NULL_ARGUMENT`; `OCTOSLAM_STATUS_POISONED`.
///
/// Ownership: the caller keeps ownership of every argument; octoslam keeps no pointer after the call returns.
///
/// Thread safety: calls taking `const octoslam_slam *` may run concurrently on the same pipeline; none may overlap a call taking `octoslam_slam *` on it.
///
/// # Safety
/// `slam` must be NULL or a live pipeline; `path` NULL or a NUL-terminated string.
#[no_mangle]
pub unsafe extern "C" fn octoslam_slam_map_write_path(
    slam: *const octoslam_slam,
    path: *const c_char,
    format: octoslam_format,
) -> octoslam_status {
    status_boundary(|| {
        let (s, path, f) = (
            // SAFETY: NULL or a live handle no other call uses meanwhile (`# Safety`).
            unsafe { slam_ref(slam) }?,
            // SAFETY: NULL or valid per `# Safety`; the callee checks NULL and alignment.
            unsafe { arg_path(path, "path") }?,
            parse_format(format)?,
        );
        let bytes = encode(&*s.map_handle().read()?, f);
        std::fs::write(&path, bytes).map_err(|e| io_failure(&path, e))
    })
}

/// Serialises the pipeline's octree in `format` into the caller's buffer, with
/// `octoslam_octree_write_buffer()`'s length-in/out pattern: `*len` is the capacity on entry
/// and the byte count on success; a NULL `buf` stores the size needed only (status OK); a
/// short buffer gives `OCTOSLAM_STATUS_BUFFER_TOO_SMALL` with the size needed in `*len` and
/// `buf` untouched. The bytes do not change while no scan is mapped.
///
/// Returns `OCTOSLAM_STATUS_OK`; `OCTOSLAM_STATUS_BUFFER_TOO_SMALL`;
/// `OCTOSLAM_STATUS_INVALID_ARGUMENT` (bad format value); `OCTOSLAM_STATUS_NULL_ARGUMENT`
/// (`slam` or `len`); `OCTOSLAM_STATUS_POISONED`. On other failures nothing is written.
///
/// Ownership: the caller keeps ownership of every argument; octoslam keeps no pointer after the call returns.
///
/// Thread safety: calls taking `const octoslam_slam *` may run concurrently on the same pipeline; none may overlap a call taking `octoslam_slam *` on it.
///
/// # Safety
/// `slam` must be NULL or a live pipeline; `len` NULL or valid for reading and writing one
/// `size_t`; `buf` NULL or valid for writing `*len` bytes.
#[no_mangle]
pub unsafe extern "C" fn octoslam_slam_map_write_buffer(
    slam: *const octoslam_slam,
    format: octoslam_format,
    buf: *mut u8,
    len: *mut usize,
) -> octoslam_status {
    status_boundary(|| {
        // SAFETY: NULL or a live handle no other call uses meanwhile (`# Safety`).
        // SAFETY: NULL or valid per `# Safety`; the callee checks NULL and alignment.
        let (s, len, f) = (
            unsafe { slam_ref(slam) }?,
            unsafe { arg_mut(len, "len") }?,
            parse_format(format)?,
        );
        let bytes = encode(&*s.map_handle().read()?, f);
        // SAFETY: `buf` / `len` valid per `# Safety`.
        unsafe { fill_buffer(&bytes, buf, len) }
    })
}

/// Replaces the pipeline's octree by a `.bt` / `.ot` file of the configured resolution. The
/// configured sensor model applies (files do not store it; `.bt` leaves take its clamping
/// values, as OctoMap's `readBinary` does); the pose and the 2D grid stay.
///
/// Returns `OCTOSLAM_STATUS_OK`; `OCTOSLAM_STATUS_IO`; `OCTOSLAM_STATUS_FORMAT`;
/// `OCTOSLAM_STATUS_UNSUPPORTED_TREE_TYPE`; `OCTOSLAM_STATUS_INVALID_ARGUMENT` (bad format
/// value, empty path, another resolution); `OCTOSLAM_STATUS_OVER_BUDGET` (a file or tree larger
/// than `[map] max_memory_bytes`); `OCTOSLAM_STATUS_NULL_ARGUMENT`;
/// `OCTOSLAM_STATUS_POISONED`. On failure the map is unchanged.
///
/// Localization: in mode 3d the loaded map is the registration target; the next
/// `octoslam_slam_process()` starts with a correlative search around the current pose (TOML
/// `[localization] search_radius`, `search_yaw`), and with `mapping = OCTOSLAM_MAPPING_OFF`
/// the map stays as loaded.
///
/// Ownership: the caller keeps ownership of every argument; octoslam keeps no pointer after the call returns.
///
/// Thread safety: needs exclusive access to `slam`: no other call may use it at the same time.
///
/// # Safety
/// `slam` must be NULL or a live pipeline; `path` NULL or a NUL-terminated string.
#[no_mangle]
pub unsafe extern "C" fn octoslam_slam_map_read_path(
    slam: *mut octoslam_slam,
    path: *const c_char,
    format: octoslam_format,
) -> octoslam_status {
    status_boundary(|| {
        // SAFETY: NULL or valid per `# Safety`; the callee checks NULL and alignment.
        let (path, f) = (unsafe { arg_path(path, "path") }?, parse_format(format)?);
        // SAFETY: NULL or a live handle no other call uses meanwhile (`# Safety`).
        unsafe {
            slam_update(slam, |s| {
                let size = std::fs::metadata(&path).map_err(|e| io_failure(&path, e))?;
                check_budget(s, size.len())?;
                let data = std::fs::read(&path).map_err(|e| io_failure(&path, e))?;
                load(s, &data, f)
            })
        }
    })
}

/// Replaces the pipeline's octree by `len` bytes of `.bt` / `.ot` data, like
/// `octoslam_slam_map_read_path()`.
///
/// Returns `OCTOSLAM_STATUS_OK`; `OCTOSLAM_STATUS_FORMAT`;
/// `OCTOSLAM_STATUS_UNSUPPORTED_TREE_TYPE`; `OCTOSLAM_STATUS_INVALID_ARGUMENT` (bad format
/// value, another resolution); `OCTOSLAM_STATUS_OVER_BUDGET`;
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
pub unsafe extern "C" fn octoslam_slam_map_read_buffer(
    slam: *mut octoslam_slam,
    data: *const u8,
    len: usize,
    format: octoslam_format,
) -> octoslam_status {
    status_boundary(|| {
        // SAFETY: NULL or valid per `# Safety`; the callee checks NULL and alignment.
        let (data, f) = (
            unsafe { arg_slice(data, len, "data") }?,
            parse_format(format)?,
        );
        // SAFETY: NULL or a live handle no other call uses meanwhile (`# Safety`).
        unsafe { slam_update(slam, |s| load(s, data, f)) }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ffi::octree::octoslam_octree_free;
    use crate::ffi::octree_io::{
        octoslam_octree_write_buffer, OCTOSLAM_FORMAT_BT, OCTOSLAM_FORMAT_OT,
    };
    use crate::ffi::slam::{octoslam_slam_free, octoslam_slam_reset};
    use crate::ffi::slam_scan::tests::{drive, new_slam};
    use std::ptr::null_mut;

    unsafe fn bytes(s: *const octoslam_slam, format: octoslam_format) -> Vec<u8> {
        let mut len = 0;
        // SAFETY: `s` is a live pipeline (the caller's contract); `len` is a local.
        let st = unsafe { octoslam_slam_map_write_buffer(s, format, null_mut(), &mut len) };
        assert_eq!(st, octoslam_status::Ok);
        let mut buf = vec![0u8; len];
        let mut short = len - 1;
        // SAFETY: as above; `buf` holds `len` > `short` bytes.
        let st = unsafe { octoslam_slam_map_write_buffer(s, format, buf.as_mut_ptr(), &mut short) };
        assert_eq!((st, short), (octoslam_status::BufferTooSmall, len));
        // SAFETY: as above; `buf` holds `len` bytes.
        let st = unsafe { octoslam_slam_map_write_buffer(s, format, buf.as_mut_ptr(), &mut len) };
        assert_eq!(st, octoslam_status::Ok);
        buf
    }

    #[test]
    fn buffers_copies_and_reloads_agree() {
        // SAFETY: test code: live handles and valid pointers made above.
        unsafe {
            let s = new_slam();
            drive(s, 3);
            for format in [OCTOSLAM_FORMAT_BT, OCTOSLAM_FORMAT_OT] {
                let live = bytes(s, format);
                let mut copy = null_mut();
                assert_eq!(octoslam_slam_map_copy(s, &mut copy), octoslam_status::Ok);
                let mut len = live.len();
                let mut from_copy = vec![0u8; len];
                octoslam_octree_write_buffer(copy, format, from_copy.as_mut_ptr(), &mut len);
                assert_eq!(from_copy, live);
                octoslam_octree_free(copy);
                assert_eq!(octoslam_slam_reset(s), octoslam_status::Ok);
                assert_ne!(bytes(s, format), live);
                let st = octoslam_slam_map_read_buffer(s, live.as_ptr(), live.len(), format);
                assert_eq!(st, octoslam_status::Ok);
                if format == OCTOSLAM_FORMAT_OT {
                    assert_eq!(bytes(s, format), live);
                }
                let st = octoslam_slam_map_read_buffer(s, live.as_ptr(), live.len() / 2, format);
                assert_eq!(st, octoslam_status::Format);
            }
            octoslam_slam_free(s);
        }
    }

    #[test]
    fn files_and_a_foreign_resolution() {
        // SAFETY: test code: live handles and valid pointers made above.
        unsafe {
            let s = new_slam();
            drive(s, 2);
            let dir =
                std::env::temp_dir().join(format!("octoslam-ffi-slam-map-{}", std::process::id()));
            std::fs::create_dir_all(&dir).unwrap();
            let before = bytes(s, OCTOSLAM_FORMAT_OT);
            for name in ["m.ot\0", "m.bin\0"] {
                let path = dir.join(name.trim_end_matches('\0'));
                let c = format!("{}\0", path.display());
                assert_eq!(
                    octoslam_slam_map_write_path(s, c.as_ptr().cast(), OCTOSLAM_FORMAT_OT),
                    octoslam_status::Ok
                );
                assert_eq!(std::fs::read(&path).unwrap(), before);
                assert_eq!(
                    octoslam_slam_map_read_path(s, c.as_ptr().cast(), OCTOSLAM_FORMAT_OT),
                    octoslam_status::Ok
                );
                assert_eq!(bytes(s, OCTOSLAM_FORMAT_OT), before);
                let st = octoslam_slam_map_read_path(s, c.as_ptr().cast(), OCTOSLAM_FORMAT_BT);
                assert_eq!(st, octoslam_status::Format);
            }
            let coarse = crate::octree::OcTree::new(0.1).unwrap().write_ot();
            let st =
                octoslam_slam_map_read_buffer(s, coarse.as_ptr(), coarse.len(), OCTOSLAM_FORMAT_OT);
            assert_eq!(st, octoslam_status::InvalidArgument);
            assert_eq!(bytes(s, OCTOSLAM_FORMAT_OT), before);
            std::fs::remove_dir_all(&dir).ok();
            octoslam_slam_free(s);
        }
    }
}
