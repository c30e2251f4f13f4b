//! Changing an octree: [`octoslam_octree_insert_point_cloud`] (OctoMap `insertPointCloud`,
//! within the tree's memory budget, [`octoslam_octree_set_max_memory_bytes`]) and
//! [`octoslam_octree_update_node`] (OctoMap `updateNode(point, occupied)`), with the
//! [`octoslam_point_cloud`], [`octoslam_insert_options`] and [`octoslam_insert_stats`] structs.

use std::ffi::c_float;

use super::boundary::{arg_ref, arg_slice, status_boundary, FfiResult, Out};
use super::octree::{octoslam_octree, tree_update};
use super::point::octoslam_point3f;
use super::status::octoslam_status;
use crate::octree::{InsertOptions, Point3f};

/// A scan to insert: `count` end points as `xyz[3 * i + 0..3]` (m, map frame) seen from
/// `sensor_origin` (m, map frame). `xyz` may be NULL only when `count` is 0.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct octoslam_point_cloud {
    /// `3 * count` floats: x0, y0, z0, x1, …
    pub xyz: *const c_float,
    /// Number of points (not floats).
    pub count: usize,
    /// Where the rays start (m, map frame).
    pub sensor_origin: octoslam_point3f,
}

/// Options of `octoslam_octree_insert_point_cloud()`; a NULL pointer means the defaults
/// (`max_range` -1, `discretize` false), which are OctoMap's.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct octoslam_insert_options {
    /// Maximum range (m): a farther point only clears free space up to this distance and marks
    /// nothing occupied. Negative = unlimited (OctoMap's -1). NaN is rejected.
    pub max_range: f64,
    /// Insert one ray per distinct end-point cell, from the cell center (OctoMap's
    /// `discretize`: faster on dense scans, slightly different free space).
    pub discretize: bool,
}

/// What `octoslam_octree_insert_point_cloud()` did.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct octoslam_insert_stats {
    /// Distinct cells updated as free (one miss each).
    pub free_cells: usize,
    /// Distinct cells updated as occupied (one hit each).
    pub occupied_cells: usize,
    /// Points skipped because a coordinate was NaN or infinite.
    pub skipped_non_finite: usize,
}

/// The cloud's points, checked: NULL with a count > 0 or a count whose float length overflows
/// is an error; the points themselves may be anything (non-finite ones are skipped).
unsafe fn cloud_points<'a>(cloud: &octoslam_point_cloud) -> FfiResult<&'a [Point3f]> {
    let floats = cloud.count.saturating_mul(3);
    // SAFETY: NULL or valid per `# Safety`; the callee checks NULL and alignment.
    let flat = unsafe { arg_slice(cloud.xyz, floats, "cloud->xyz") }?;
    // [f32; 3] has the size and alignment of 3 consecutive f32, so the cast keeps the layout.
    // SAFETY: non-NULL, aligned, ≤ `isize::MAX` bytes (checked); `len` elements per `# Safety`.
    Ok(unsafe { std::slice::from_raw_parts(flat.as_ptr().cast::<Point3f>(), cloud.count) })
}

unsafe fn insert_options(options: *const octoslam_insert_options) -> FfiResult<InsertOptions> {
    if options.is_null() {
        return Ok(InsertOptions::default());
    }
    // SAFETY: NULL or valid per `# Safety`; the callee checks NULL and alignment.
    let o = unsafe { arg_ref(options, "options") }?;
    if o.max_range.is_nan() {
        return Err(crate::Error::NonFinite("options->max_range is NaN".into()).into());
    }
    Ok(InsertOptions {
        max_range: o.max_range,
        lazy: false,
        discretize: o.discretize,
    })
}

/// Inserts a scan: every cell a ray crosses gets one miss, every end-point cell one hit, each
/// cell at most once per call (OctoMap 1.9.7 `insertPointCloud(scan, origin, max_range, false,
/// discretize)`; the resulting tree is identical to liboctomap's). Points that are NaN/infinite
/// or outside the map are skipped, as OctoMap does; `*out_stats` counts them.
///
/// Returns `OCTOSLAM_STATUS_OK`; `OCTOSLAM_STATUS_NULL_ARGUMENT` (`tree`, `cloud`, or
/// `cloud->xyz` with a count > 0); `OCTOSLAM_STATUS_NON_FINITE` (NaN `options->max_range`);
/// `OCTOSLAM_STATUS_INVALID_ARGUMENT` (misaligned pointer, count too large);
/// `OCTOSLAM_STATUS_OVER_BUDGET` when the rays' key sets or the tree's growth could exceed
/// the tree's memory budget (`octoslam_octree_set_max_memory_bytes()`, 8 GiB by default; e.g.
/// many end points kilometres away); `OCTOSLAM_STATUS_POISONED`. On failure the tree and
/// `*out_stats` are unchanged.
/// `options` and `out_stats` may be NULL.
///
/// Ownership: the caller keeps ownership of every argument; octoslam keeps no pointer after the call returns.
///
/// Thread safety: needs exclusive access to `tree`: no other call may use it at the same time.
///
/// # Safety
/// `tree` must be NULL or a live tree; `cloud` NULL or a valid struct whose `xyz` points to
/// `3 * count` floats; `options` NULL or valid; `out_stats` NULL or valid for one write.
#[no_mangle]
pub unsafe extern "C" fn octoslam_octree_insert_point_cloud(
    tree: *mut octoslam_octree,
    cloud: *const octoslam_point_cloud,
    options: *const octoslam_insert_options,
    out_stats: *mut octoslam_insert_stats,
) -> octoslam_status {
    status_boundary(|| {
        let out = Out::optional(out_stats, "out_stats")?;
        // SAFETY: NULL or valid per `# Safety`; the callee checks NULL and alignment.
        let cloud = unsafe { arg_ref(cloud, "cloud") }?;
        // SAFETY: the struct's pointers are NULL or valid per `# Safety`.
        let (points, opts) = (unsafe { cloud_points(cloud) }?, unsafe {
            insert_options(options)
        }?);
        let origin = Point3f::from(cloud.sensor_origin);
        // SAFETY: NULL or a live handle no other call uses meanwhile (`# Safety`).
        let s = unsafe {
            tree_update(tree, |t| {
                Ok(t.try_insert_point_cloud(points, origin, &opts)?)
            })
        }?;
        let stats = octoslam_insert_stats {
            free_cells: s.free,
            occupied_cells: s.occupied,
            skipped_non_finite: s.skipped_non_finite,
        };
        if let Some(out) = out {
            // SAFETY: `Out` checked it non-NULL and aligned; valid for one write per `# Safety`.
            unsafe { out.write(stats) };
        }
        Ok(())
    })
}

/// Integrates one measurement at `point` (m, map frame): a hit when `occupied`, else a miss
/// (OctoMap `updateNode(point, occupied)`), and stores the node's new log-odds in
/// `*out_log_odds` (may be NULL).
///
/// Returns `OCTOSLAM_STATUS_OK`; `OCTOSLAM_STATUS_NON_FINITE` / `OCTOSLAM_STATUS_OUT_OF_BOUNDS`
/// for a bad point; `OCTOSLAM_STATUS_NULL_ARGUMENT`; `OCTOSLAM_STATUS_POISONED`. On failure the
/// tree and `*out_log_odds` are unchanged.
///
/// Ownership: the caller keeps ownership of every argument; octoslam keeps no pointer after the call returns.
///
/// Thread safety: needs exclusive access to `tree`: no other call may use it at the same time.
///
/// # Safety
/// `tree` must be NULL or a live tree; `out_log_odds` NULL or valid for one write.
#[no_mangle]
pub unsafe extern "C" fn octoslam_octree_update_node(
    tree: *mut octoslam_octree,
    point: octoslam_point3f,
    occupied: bool,
    out_log_odds: *mut c_float,
) -> octoslam_status {
    status_boundary(|| {
        let out = Out::optional(out_log_odds, "out_log_odds")?;
        // SAFETY: NULL or a live handle no other call uses meanwhile (`# Safety`).
        let v = unsafe {
            tree_update(tree, |t| {
                Ok(t.integrate_point(point.into(), occupied, false)?)
            })
        }?;
        if let Some(out) = out {
            // SAFETY: `Out` checked it non-NULL and aligned; valid for one write per `# Safety`.
            unsafe { out.write(v) };
        }
        Ok(())
    })
}

/// Sets the most bytes `octoslam_octree_insert_point_cloud()` may let the tree and one cloud's
/// key sets take (8 GiB for a new tree; the tree already held is kept).
///
/// Returns `OCTOSLAM_STATUS_OK`; `OCTOSLAM_STATUS_NULL_ARGUMENT`; `OCTOSLAM_STATUS_POISONED`.
///
/// Ownership: the caller keeps ownership of every argument; octoslam keeps no pointer after the call returns.
///
/// Thread safety: needs exclusive access to `tree`: no other call may use it at the same time.
///
/// # Safety
/// `tree` must be NULL or a live tree.
#[no_mangle]
pub unsafe extern "C" fn octoslam_octree_set_max_memory_bytes(
    tree: *mut octoslam_octree,
    max_bytes: u64,
) -> octoslam_status {
    status_boundary(|| {
        // SAFETY: `tree` is NULL or a live tree used by this call alone (the caller's contract).
        unsafe {
            tree_update(tree, |t| {
                t.set_max_memory_bytes(max_bytes);
                Ok(())
            })
        }
    })
}
