//! The pipeline's octree from C: [`octoslam_slam_map_copy`] (into a new `octoslam_octree`, so
//! every octree function applies to it), [`octoslam_slam_map_write_path`] /
//! [`octoslam_slam_map_write_buffer`] and [`octoslam_slam_map_read_path`] /
//! [`octoslam_slam_map_read_buffer`], with `octree_io`'s format values and buffer pattern.
//!
//! Loading replaces the octree only (the pose and, in mode 2d, the grid stay). `Slam` loads
//! maps from files only, so a buffer — or a file whose extension does not name its format —
//! reaches it through a temporary file in the system's temporary directory (`TMPDIR`), created
//! exclusively and removed afterwards.

use std::ffi::c_char;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

use super::boundary::{arg_mut, arg_path, arg_slice, status_boundary, Failure, FfiResult, Out};
use super::octree::octoslam_octree;
use super::octree_io::{
    decode, encode, fill_buffer, io_failure, octoslam_format, parse_format, Format,
};
use super::slam::{octoslam_slam, slam_ref, slam_update};
use super::status::octoslam_status;
use crate::slam::Slam;

fn extension(f: Format) -> &'static str {
    match f {
        Format::Bt => "bt",
        Format::Ot => "ot",
    }
}

/// Refuses data the pipeline could not load, with a message that names no temporary file:
/// malformed bytes (`FORMAT` / `UNSUPPORTED_TREE_TYPE`) or another resolution
/// (`INVALID_ARGUMENT`).
fn check_loadable(slam: &Slam, data: &[u8], f: Format) -> FfiResult<()> {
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

/// Hands `data` to [`Slam::load_map`] through an exclusively created temporary file.
fn load_through_temp_file(slam: &mut Slam, data: &[u8], f: Format) -> FfiResult<()> {
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    let n = COUNTER.fetch_add(1, Ordering::Relaxed);
    let name = format!("octoslam-map-{}-{n}.{}", std::process::id(), extension(f));
    let path: PathBuf = std::env::temp_dir().join(name);
    let written = std::fs::OpenOptions::new()
        .write(true)
        .create_new(true)
        .open(&path)
        .and_then(|mut file| std::io::Write::write_all(&mut file, data));
    let loaded = written
        .map_err(|e| io_failure(&path, e))
        .and_then(|()| Ok(slam.load_map(&path)?));
    let _ = std::fs::remove_file(&path);
    loaded
}

fn load(slam: &mut Slam, data: &[u8], f: Format, path: Option<&Path>) -> FfiResult<()> {
    check_loadable(slam, data, f)?;
    let ext = path.and_then(Path::extension).and_then(|e| e.to_str());
    match (path, ext) {
        (Some(p), Some(e)) if e.eq_ignore_ascii_case(extension(f)) => Ok(slam.load_map(p)?),
        _ => load_through_temp_file(slam, data, f),
    }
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
        let tree = slam_ref(slam)?.map_handle().read().clone();
        out.write(octoslam_octree::boxed(tree));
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
            slam_ref(slam)?,
            arg_path(path, "path")?,
            parse_format(format)?,
        );
        let bytes = encode(&s.map_handle().read(), f);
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
        let (s, len, f) = (slam_ref(slam)?, arg_mut(len, "len")?, parse_format(format)?);
        let bytes = encode(&s.map_handle().read(), f);
        fill_buffer(&bytes, buf, len)
    })
}

/// Replaces the pipeline's octree by a `.bt` / `.ot` file of the configured resolution. The
/// configured sensor model applies (files do not store it; `.bt` leaves take its clamping
/// values, as OctoMap's `readBinary` does); the pose and the 2D grid stay.
///
/// Returns `OCTOSLAM_STATUS_OK`; `OCTOSLAM_STATUS_IO`; `OCTOSLAM_STATUS_FORMAT`;
/// `OCTOSLAM_STATUS_UNSUPPORTED_TREE_TYPE`; `OCTOSLAM_STATUS_INVALID_ARGUMENT` (bad format
/// value, empty path, another resolution); `OCTOSLAM_STATUS_NULL_ARGUMENT`;
/// `OCTOSLAM_STATUS_POISONED`. On failure the map is unchanged.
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
        let (path, f) = (arg_path(path, "path")?, parse_format(format)?);
        let data = std::fs::read(&path).map_err(|e| io_failure(&path, e))?;
        slam_update(slam, |s| load(s, &data, f, Some(&path)))
    })
}

/// Replaces the pipeline's octree by `len` bytes of `.bt` / `.ot` data, like
/// `octoslam_slam_map_read_path()` (this version passes them through a temporary file).
///
/// Returns `OCTOSLAM_STATUS_OK`; `OCTOSLAM_STATUS_FORMAT`;
/// `OCTOSLAM_STATUS_UNSUPPORTED_TREE_TYPE`; `OCTOSLAM_STATUS_INVALID_ARGUMENT` (bad format
/// value, another resolution); `OCTOSLAM_STATUS_IO` (the temporary file);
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
        let (data, f) = (arg_slice(data, len, "data")?, parse_format(format)?);
        slam_update(slam, |s| load(s, data, f, None))
    })
}
