//! The [`octoslam_slam`] handle: the SLAM pipeline ([`crate::slam::Slam`]) behind an opaque
//! pointer.
//!
//! Entry points: [`octoslam_slam_new`] (from an [`octoslam_slam_config`]),
//! [`octoslam_slam_new_from_toml`] (the full configuration tree), [`octoslam_slam_free`],
//! [`octoslam_slam_reset`], [`octoslam_slam_pose`], [`octoslam_slam_set_initial_pose`]. Scans go
//! in through `slam_scan`, the map comes out through `slam_map`.

use std::ffi::{c_char, CStr};

use super::boundary::{
    arg_mut, arg_ref, free_handle, into_handle, status_boundary, value_boundary, Failure,
    FfiResult, Guarded, Out,
};
use super::slam_config::{octoslam_planar_pose, octoslam_slam_config, to_slam_config};
use super::status::octoslam_status;
use crate::config::SlamConfig;
use crate::slam::Slam;

/// An OctoSLAM pipeline: one laser scan in, one 6-DoF pose out, building an occupancy octree
/// (opaque; only ever used through a pointer).
///
/// Created by `octoslam_slam_new()` or `octoslam_slam_new_from_toml()`, released by
/// `octoslam_slam_free()`. Functions that take `const octoslam_slam *` may run concurrently
/// on one pipeline; a function that takes `octoslam_slam *` needs it alone. Its map is handed
/// out only as a copy (`octoslam_slam_map_copy()`), which is independent of the pipeline.
#[derive(Debug)]
pub struct octoslam_slam {
    inner: Guarded<Slam>,
}

/// The pipeline behind `p` for reading: NULL → `NULL_ARGUMENT`, poisoned → `POISONED`.
///
/// # Safety
/// A non-NULL `p` must be a live handle that no call mutates for `'a`.
pub(crate) unsafe fn slam_ref<'a>(p: *const octoslam_slam) -> FfiResult<&'a Slam> {
    // SAFETY: NULL or valid per `# Safety`; the callee checks NULL and alignment.
    unsafe { arg_ref(p, "slam") }?.inner.get()
}

/// Runs `f` on the pipeline behind `p` for changing it (poisoning it if `f` panics).
///
/// # Safety
/// A non-NULL `p` must be a live handle that nothing else uses during the call.
pub(crate) unsafe fn slam_update<R>(
    p: *mut octoslam_slam,
    f: impl FnOnce(&mut Slam) -> FfiResult<R>,
) -> FfiResult<R> {
    // SAFETY: NULL or valid per `# Safety`; the callee checks NULL and alignment.
    unsafe { arg_mut(p, "slam") }?.inner.update(f)
}

fn boxed(config: SlamConfig) -> FfiResult<*mut octoslam_slam> {
    let slam = Slam::new(config)?;
    Ok(into_handle(octoslam_slam {
        inner: Guarded::new(slam),
    }))
}

/// Creates a pipeline with empty maps at `config->initial_pose`.
///
/// Returns `OCTOSLAM_STATUS_OK` with the pipeline in `*out`; `OCTOSLAM_STATUS_CONFIG` when a
/// value is invalid (the last-error message names it); `OCTOSLAM_STATUS_INVALID_ARGUMENT` when
/// `config->struct_size` is not a size this library knows; `OCTOSLAM_STATUS_NULL_ARGUMENT`.
/// On failure `*out` is left unchanged.
///
/// Ownership: on success the caller owns the new pipeline and must release it with `octoslam_slam_free()`; octoslam keeps no pointer argument after the call returns.
///
/// Thread safety: may be called from any thread at any time.
///
/// # Safety
/// `config` must be NULL or point to a readable `octoslam_slam_config`; `out` NULL or valid
/// for one write.
#[no_mangle]
pub unsafe extern "C" fn octoslam_slam_new(
    config: *const octoslam_slam_config,
    out: *mut *mut octoslam_slam,
) -> octoslam_status {
    status_boundary(|| {
        // SAFETY: NULL or valid per `# Safety`; the callee checks NULL and alignment.
        let (out, config) = (Out::new(out, "out")?, unsafe { arg_ref(config, "config") }?);
        let handle = boxed(to_slam_config(config)?)?;
        // SAFETY: `Out` checked it non-NULL and aligned; valid for one write per `# Safety`.
        unsafe { out.write(handle) };
        Ok(())
    })
}

/// Creates a pipeline from a TOML configuration (the whole tree: `[map]`, `[filter]`,
/// `[matcher]`, `[grid]`, `[frames]`, `[initial_pose]`; missing keys take their defaults, so ""
/// is the default configuration).
///
/// Returns `OCTOSLAM_STATUS_OK` with the pipeline in `*out`; `OCTOSLAM_STATUS_CONFIG` for a
/// syntax error, an unknown key, a wrong type, an invalid value or text that is not UTF-8;
/// `OCTOSLAM_STATUS_NULL_ARGUMENT`. On failure `*out` is left unchanged.
///
/// Ownership: on success the caller owns the new pipeline and must release it with `octoslam_slam_free()`; octoslam keeps no pointer argument after the call returns.
///
/// Thread safety: may be called from any thread at any time.
///
/// # Safety
/// `toml` must be NULL or a NUL-terminated string; `out` NULL or valid for one write.
#[no_mangle]
pub unsafe extern "C" fn octoslam_slam_new_from_toml(
    toml: *const c_char,
    out: *mut *mut octoslam_slam,
) -> octoslam_status {
    status_boundary(|| {
        let out = Out::new(out, "out")?;
        if toml.is_null() {
            return Err(Failure::null("toml"));
        }
        // SAFETY: non-NULL (checked above) and NUL-terminated (`# Safety`).
        let text = unsafe { CStr::from_ptr(toml) }.to_str().map_err(|e| {
            Failure::new(octoslam_status::Config, format!("TOML is not UTF-8: {e}"))
        })?;
        let handle = boxed(SlamConfig::from_toml_str(text)?)?;
        // SAFETY: `Out` checked it non-NULL and aligned; valid for one write per `# Safety`.
        unsafe { out.write(handle) };
        Ok(())
    })
}

/// Releases a pipeline and its maps. NULL is a no-op; a poisoned pipeline is released too.
/// Map copies made with `octoslam_slam_map_copy()` stay valid.
///
/// Ownership: takes back the pipeline the caller owned; `slam` is invalid afterwards and must not be freed twice.
///
/// Thread safety: needs exclusive access to `slam`: no other call may use it at the same time.
///
/// # Safety
/// `slam` must be NULL or a pipeline from this library that has not been freed.
#[no_mangle]
pub unsafe extern "C" fn octoslam_slam_free(slam: *mut octoslam_slam) {
    value_boundary((), || {
        // SAFETY: NULL or a handle from `into_handle` not freed before (`# Safety`).
        unsafe { free_handle(slam) }
    })
}

/// Empties the maps and returns to the configured initial pose, forgetting the last stamp
/// (the next scan may have any stamp).
///
/// Returns `OCTOSLAM_STATUS_OK`, or `OCTOSLAM_STATUS_NULL_ARGUMENT` / `OCTOSLAM_STATUS_POISONED`.
///
/// Ownership: the caller keeps ownership of every argument; octoslam keeps no pointer after the call returns.
///
/// Thread safety: needs exclusive access to `slam`: no other call may use it at the same time.
///
/// # Safety
/// `slam` must be NULL or a live pipeline.
#[no_mangle]
pub unsafe extern "C" fn octoslam_slam_reset(slam: *mut octoslam_slam) -> octoslam_status {
    status_boundary(|| {
        // SAFETY: NULL or a live handle no other call uses meanwhile (`# Safety`).
        unsafe { slam_update(slam, |s| Ok(s.reset()?)) }
    })
}

/// Stores the current pose T = (x, y, yaw) (the last registered one, or the initial pose) in
/// `*out`.
///
/// Returns `OCTOSLAM_STATUS_OK`, or `OCTOSLAM_STATUS_NULL_ARGUMENT` / `OCTOSLAM_STATUS_POISONED`;
/// on failure `*out` is left unchanged.
///
/// Ownership: the caller keeps ownership of every argument; octoslam keeps no pointer after the call returns.
///
/// Thread safety: calls taking `const octoslam_slam *` may run concurrently on the same pipeline; none may overlap a call taking `octoslam_slam *` on it.
///
/// # Safety
/// `slam` must be NULL or a live pipeline; `out` NULL or valid for one write.
#[no_mangle]
pub unsafe extern "C" fn octoslam_slam_pose(
    slam: *const octoslam_slam,
    out: *mut octoslam_planar_pose,
) -> octoslam_status {
    status_boundary(|| {
        let out = Out::new(out, "out")?;
        // SAFETY: NULL or a live handle no other call uses meanwhile (`# Safety`).
        let pose = unsafe { slam_ref(slam) }?.pose();
        // SAFETY: `Out` checked it non-NULL and aligned; valid for one write per `# Safety`.
        unsafe { out.write(pose.into()) };
        Ok(())
    })
}

/// Sets the pose the next scan is matched from (for example a relocalisation); the maps, the
/// last stamp and the threshold-mapping reference stay. With a map loaded by
/// `octoslam_slam_map_read_path()` / `_buffer()` (mode 3d) the next scan starts with the
/// localization search around `pose` (TOML `[localization]`; defaults cover 0.5 m and 20°).
///
/// Returns `OCTOSLAM_STATUS_OK`; `OCTOSLAM_STATUS_INVALID_ARGUMENT` for a non-finite value
/// (nothing changes); `OCTOSLAM_STATUS_NULL_ARGUMENT`; `OCTOSLAM_STATUS_POISONED`.
///
/// Ownership: the caller keeps ownership of every argument; octoslam keeps no pointer after the call returns.
///
/// Thread safety: needs exclusive access to `slam`: no other call may use it at the same time.
///
/// # Safety
/// `slam` must be NULL or a live pipeline.
#[no_mangle]
pub unsafe extern "C" fn octoslam_slam_set_initial_pose(
    slam: *mut octoslam_slam,
    pose: octoslam_planar_pose,
) -> octoslam_status {
    status_boundary(|| {
        // SAFETY: NULL or a live handle no other call uses meanwhile (`# Safety`).
        unsafe { slam_update(slam, |s| Ok(s.set_initial_pose(pose.into())?)) }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::ptr::{null, null_mut};

    #[test]
    fn create_from_toml_pose_and_reset() {
        // SAFETY: test code: live handles and valid pointers made above.
        unsafe {
            let mut s = null_mut();
            let toml = b"[initial_pose]\nx = 1.5\nyaw = 0.25\n\0";
            let st = octoslam_slam_new_from_toml(toml.as_ptr().cast(), &mut s);
            assert_eq!(st, octoslam_status::Ok);
            let mut p = octoslam_planar_pose::default();
            assert_eq!(octoslam_slam_pose(s, &mut p), octoslam_status::Ok);
            assert_eq!((p.x, p.y, p.yaw), (1.5, 0.0, 0.25));
            let moved = octoslam_planar_pose {
                x: -1.0,
                y: 2.0,
                yaw: 0.0,
            };
            assert_eq!(
                octoslam_slam_set_initial_pose(s, moved),
                octoslam_status::Ok
            );
            octoslam_slam_pose(s, &mut p);
            assert_eq!(p, moved);
            let nan = octoslam_planar_pose {
                x: f64::NAN,
                ..moved
            };
            let st = octoslam_slam_set_initial_pose(s, nan);
            assert_eq!(st, octoslam_status::InvalidArgument);
            assert_eq!(octoslam_slam_reset(s), octoslam_status::Ok);
            octoslam_slam_pose(s, &mut p);
            assert_eq!((p.x, p.yaw), (1.5, 0.25));
            octoslam_slam_free(s);
            octoslam_slam_free(null_mut());
        }
    }

    #[test]
    fn bad_configurations_leave_out_untouched() {
        // SAFETY: test code: live handles and valid pointers made above.
        unsafe {
            let marker = 0x5a5a_usize as *mut octoslam_slam;
            let mut s = marker;
            for toml in [
                &b"[map]\nmap_resolution = 0.0\n\0"[..],
                b"[nope]\n\0",
                b"x = \xff\n\0",
            ] {
                let st = octoslam_slam_new_from_toml(toml.as_ptr().cast(), &mut s);
                assert_eq!(st, octoslam_status::Config);
            }
            assert_eq!(
                octoslam_slam_new_from_toml(null(), &mut s),
                octoslam_status::NullArgument
            );
            assert_eq!(
                octoslam_slam_new(null(), &mut s),
                octoslam_status::NullArgument
            );
            assert_eq!(s, marker);
            let mut p = octoslam_planar_pose::default();
            assert_eq!(
                octoslam_slam_pose(null(), &mut p),
                octoslam_status::NullArgument
            );
            assert_eq!(
                octoslam_slam_reset(null_mut()),
                octoslam_status::NullArgument
            );
        }
    }

    #[test]
    fn a_panic_while_updating_poisons_the_pipeline() {
        // SAFETY: test code: live handles and valid pointers made above.
        unsafe {
            let mut s = null_mut();
            assert_eq!(
                octoslam_slam_new_from_toml(crate::ffi::boundary::EMPTY_C_STR, &mut s),
                octoslam_status::Ok
            );
            let st =
                status_boundary(|| slam_update(s, |_| -> FfiResult<()> { panic!("injected") }));
            assert_eq!(st, octoslam_status::Panic);
            let mut p = octoslam_planar_pose::default();
            assert_eq!(octoslam_slam_pose(s, &mut p), octoslam_status::Poisoned);
            assert_eq!(octoslam_slam_reset(s), octoslam_status::Poisoned);
            octoslam_slam_free(s);
        }
    }
}
