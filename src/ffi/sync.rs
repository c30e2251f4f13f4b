//! The [`octoslam_sensor_sync`] handle: the online stamp matching ([`SensorSync`], docs/design.md
//! §17.2) behind an opaque pointer, with its limits in [`octoslam_sync_config`].
//!
//! Entry points: [`octoslam_sync_config_default`], [`octoslam_sensor_sync_new`],
//! [`octoslam_sensor_sync_free`], [`octoslam_sensor_sync_clear`]. Readings go in and the values
//! for a scan come out through `sync_io`.
//!
//! ABI evolution of [`octoslam_sync_config`]: as `octoslam_slam_config`, `struct_size` is the
//! caller's `sizeof`; this first version accepts exactly its own size.

use super::boundary::{
    arg_mut, arg_ref, free_handle, into_handle, status_boundary, value_boundary, Failure,
    FfiResult, Guarded, Out,
};
use super::status::octoslam_status;
use crate::sync::{SensorSync, SyncConfig};

/// Limits of the stamp matching. Fill it with `octoslam_sync_config_default()`, change fields,
/// pass it to `octoslam_sensor_sync_new()`. Times are in s of the readings' stamps.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct octoslam_sync_config {
    /// `sizeof(octoslam_sync_config)`, set by `octoslam_sync_config_default()`.
    pub struct_size: usize,
    /// A scan just outside a stream's span takes the nearest reading this close (≥ 0). Default
    /// 0.1.
    pub nearest_tolerance_s: f64,
    /// Half-width of the IMU readings whose least-squares line gives roll and pitch at a scan
    /// (finite, ≥ 0; 0 = interpolate the two readings around it). Default 0.1.
    pub attitude_window_s: f64,
    /// How much newer a scan must be before an older one stops waiting for late readings
    /// (≥ 0, may be infinite). Default 0.1.
    pub wait_s: f64,
    /// A reading older than its stream's newest by more than this empties that stream (the
    /// clock jumped back; ≥ 0, may be infinite). Default 1.
    pub jump_back_s: f64,
    /// Readings kept per stream (values below 2 count as 2). Default 2000.
    pub capacity: usize,
    /// Whether IMU readings are expected (without: every scan is level). Default true.
    pub use_imu: bool,
    /// Whether altitude readings are expected (without: z = 0). Default true.
    pub use_altitude: bool,
    /// Whether odometry is expected (only `octoslam_sensor_sync_settled()` uses it). Default
    /// false.
    pub use_odometry: bool,
}

impl From<&SyncConfig> for octoslam_sync_config {
    fn from(c: &SyncConfig) -> Self {
        octoslam_sync_config {
            struct_size: std::mem::size_of::<octoslam_sync_config>(),
            nearest_tolerance_s: c.nearest_tolerance_s,
            attitude_window_s: c.attitude_window_s,
            wait_s: c.wait_s,
            jump_back_s: c.jump_back_s,
            capacity: c.capacity,
            use_imu: c.use_imu,
            use_altitude: c.use_altitude,
            use_odometry: c.use_odometry,
        }
    }
}

/// `INVALID_ARGUMENT` unless `struct_size` is one this version knows.
fn check_struct_size(struct_size: usize) -> FfiResult<()> {
    let known = std::mem::size_of::<octoslam_sync_config>();
    if struct_size != known {
        return Err(Failure::invalid(format!(
            "octoslam_sync_config.struct_size is {struct_size}, this library knows {known}: \
             fill the struct with octoslam_sync_config_default(sizeof(octoslam_sync_config), …)"
        )));
    }
    Ok(())
}

fn to_sync_config(c: &octoslam_sync_config) -> FfiResult<SyncConfig> {
    check_struct_size(c.struct_size)?;
    Ok(SyncConfig {
        nearest_tolerance_s: c.nearest_tolerance_s,
        attitude_window_s: c.attitude_window_s,
        wait_s: c.wait_s,
        jump_back_s: c.jump_back_s,
        capacity: c.capacity,
        use_imu: c.use_imu,
        use_altitude: c.use_altitude,
        use_odometry: c.use_odometry,
    })
}

/// Matches IMU, altitude and odometry readings to scan stamps with the rules of `octoslam run`
/// (opaque; only ever used through a pointer).
///
/// Created by `octoslam_sensor_sync_new()`, released by `octoslam_sensor_sync_free()`.
/// Functions that take `const octoslam_sensor_sync *` may run concurrently on one synchroniser;
/// a function that takes `octoslam_sensor_sync *` needs it alone.
#[derive(Debug)]
pub struct octoslam_sensor_sync {
    inner: Guarded<SensorSync>,
}

/// The synchroniser behind `p` for reading: NULL → `NULL_ARGUMENT`, poisoned → `POISONED`.
///
/// # Safety
/// A non-NULL `p` must be a live handle that no call mutates for `'a`.
pub(crate) unsafe fn sync_ref<'a>(p: *const octoslam_sensor_sync) -> FfiResult<&'a SensorSync> {
    // SAFETY: NULL or valid per `# Safety`; the callee checks NULL and alignment.
    unsafe { arg_ref(p, "sync") }?.inner.get()
}

/// Runs `f` on the synchroniser behind `p` for changing it (poisoning it if `f` panics).
///
/// # Safety
/// A non-NULL `p` must be a live handle that nothing else uses during the call.
pub(crate) unsafe fn sync_update<R>(
    p: *mut octoslam_sensor_sync,
    f: impl FnOnce(&mut SensorSync) -> FfiResult<R>,
) -> FfiResult<R> {
    // SAFETY: NULL or valid per `# Safety`; the callee checks NULL and alignment.
    unsafe { arg_mut(p, "sync") }?.inner.update(f)
}

/// Fills `*out` with the default limits (those of `octoslam run` and the ROS node) and
/// `out->struct_size = struct_size`. Pass `sizeof(octoslam_sync_config)` as `struct_size`.
///
/// Returns `OCTOSLAM_STATUS_OK`; `OCTOSLAM_STATUS_INVALID_ARGUMENT` when `struct_size` is not
/// a size this library knows (`*out` untouched); `OCTOSLAM_STATUS_NULL_ARGUMENT`.
///
/// Ownership: the caller keeps ownership of every argument; octoslam keeps no pointer after the call returns.
///
/// Thread safety: may be called from any thread at any time.
///
/// # Safety
/// `out` must be NULL or valid for writing `struct_size` bytes.
#[no_mangle]
pub unsafe extern "C" fn octoslam_sync_config_default(
    struct_size: usize,
    out: *mut octoslam_sync_config,
) -> octoslam_status {
    status_boundary(|| {
        let out = Out::new(out, "out")?;
        check_struct_size(struct_size)?;
        // SAFETY: `Out` checked it non-NULL and aligned; valid for one write per `# Safety`.
        unsafe { out.write(octoslam_sync_config::from(&SyncConfig::default())) };
        Ok(())
    })
}

/// Creates a synchroniser with empty buffers and `config`'s limits.
///
/// Returns `OCTOSLAM_STATUS_OK` with the synchroniser in `*out`; `OCTOSLAM_STATUS_CONFIG` when
/// a limit is out of range (the last-error message names it); `OCTOSLAM_STATUS_INVALID_ARGUMENT`
/// when `config->struct_size` is not a size this library knows; `OCTOSLAM_STATUS_NULL_ARGUMENT`.
/// On failure `*out` is left unchanged.
///
/// Ownership: on success the caller owns the new synchroniser and must release it with `octoslam_sensor_sync_free()`; octoslam keeps no pointer argument after the call returns.
///
/// Thread safety: may be called from any thread at any time.
///
/// # Safety
/// `config` must be NULL or point to a readable `octoslam_sync_config`; `out` NULL or valid
/// for one write.
#[no_mangle]
pub unsafe extern "C" fn octoslam_sensor_sync_new(
    config: *const octoslam_sync_config,
    out: *mut *mut octoslam_sensor_sync,
) -> octoslam_status {
    status_boundary(|| {
        // SAFETY: NULL or valid per `# Safety`; the callee checks NULL and alignment.
        let (out, config) = (Out::new(out, "out")?, unsafe { arg_ref(config, "config") }?);
        let sync = SensorSync::new(to_sync_config(config)?)?;
        // SAFETY: `Out` checked it non-NULL and aligned; valid for one write per `# Safety`.
        unsafe {
            out.write(into_handle(octoslam_sensor_sync {
                inner: Guarded::new(sync),
            }))
        };
        Ok(())
    })
}

/// Releases a synchroniser and its readings. NULL is a no-op; a poisoned one is released too.
///
/// Ownership: takes back the synchroniser the caller owned; `sync` is invalid afterwards and must not be freed twice.
///
/// Thread safety: needs exclusive access to `sync`: no other call may use it at the same time.
///
/// # Safety
/// `sync` must be NULL or a synchroniser from this library that has not been freed.
#[no_mangle]
pub unsafe extern "C" fn octoslam_sensor_sync_free(sync: *mut octoslam_sensor_sync) {
    value_boundary((), || {
        // SAFETY: NULL or a handle from `into_handle` not freed before (`# Safety`).
        unsafe { free_handle(sync) }
    })
}

/// Drops every buffered reading (after a reset or a stamp jump). A stream that has sent
/// readings still counts as present: its scans wait for and need new readings.
///
/// Returns `OCTOSLAM_STATUS_OK`, or `OCTOSLAM_STATUS_NULL_ARGUMENT` / `OCTOSLAM_STATUS_POISONED`.
///
/// Ownership: the caller keeps ownership of every argument; octoslam keeps no pointer after the call returns.
///
/// Thread safety: needs exclusive access to `sync`: no other call may use it at the same time.
///
/// # Safety
/// `sync` must be NULL or a live synchroniser.
#[no_mangle]
pub unsafe extern "C" fn octoslam_sensor_sync_clear(
    sync: *mut octoslam_sensor_sync,
) -> octoslam_status {
    status_boundary(|| {
        // SAFETY: NULL or a live handle no other call uses meanwhile (`# Safety`).
        unsafe {
            sync_update(sync, |s| {
                s.clear();
                Ok(())
            })
        }
    })
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use std::ptr::{null, null_mut};

    pub(crate) fn default_config() -> octoslam_sync_config {
        let mut c = std::mem::MaybeUninit::<octoslam_sync_config>::uninit();
        let size = std::mem::size_of::<octoslam_sync_config>();
        // SAFETY: test code: live handles and valid pointers made above.
        let s = unsafe { octoslam_sync_config_default(size, c.as_mut_ptr()) };
        assert_eq!(s, octoslam_status::Ok);
        // SAFETY: test code: live handles and valid pointers made above.
        unsafe { c.assume_init() }
    }

    #[test]
    fn defaults_round_trip_and_bad_limits_are_refused() {
        let c = default_config();
        assert_eq!(to_sync_config(&c).unwrap(), SyncConfig::default());
        let marker = 0x5a5a_usize as *mut octoslam_sensor_sync;
        let mut s = marker;
        // SAFETY: test code: live handles and valid pointers made above.
        unsafe {
            let bad = octoslam_sync_config { wait_s: -1.0, ..c };
            assert_eq!(
                octoslam_sensor_sync_new(&bad, &mut s),
                octoslam_status::Config
            );
            let small = octoslam_sync_config {
                struct_size: 8,
                ..c
            };
            let st = octoslam_sensor_sync_new(&small, &mut s);
            assert_eq!(st, octoslam_status::InvalidArgument);
            assert_eq!(
                octoslam_sensor_sync_new(null(), &mut s),
                octoslam_status::NullArgument
            );
            assert_eq!(s, marker);
            let mut out = c;
            let st = octoslam_sync_config_default(4, &mut out);
            assert_eq!(st, octoslam_status::InvalidArgument);
            assert_eq!(octoslam_sensor_sync_new(&c, &mut s), octoslam_status::Ok);
            assert_eq!(octoslam_sensor_sync_clear(s), octoslam_status::Ok);
            octoslam_sensor_sync_free(s);
            octoslam_sensor_sync_free(null_mut());
            assert_eq!(
                octoslam_sensor_sync_clear(null_mut()),
                octoslam_status::NullArgument
            );
        }
    }

    #[test]
    fn a_panic_while_updating_poisons_the_synchroniser() {
        let c = default_config();
        let mut s = null_mut();
        // SAFETY: test code: live handles and valid pointers made above.
        unsafe {
            assert_eq!(octoslam_sensor_sync_new(&c, &mut s), octoslam_status::Ok);
            let st =
                status_boundary(|| sync_update(s, |_| -> FfiResult<()> { panic!("injected") }));
            assert_eq!(st, octoslam_status::Panic);
            assert_eq!(octoslam_sensor_sync_clear(s), octoslam_status::Poisoned);
            assert_eq!(sync_ref(s).unwrap_err().status, octoslam_status::Poisoned);
            octoslam_sensor_sync_free(s);
        }
    }
}
