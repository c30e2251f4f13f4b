//! The C side of the panic boundary every exported function goes through, and the argument
//! checks it offers. The catch itself, [`Failure`] and the poison flag [`Guarded`] are shared
//! with the cxx bridge (`super::failure`).
//!
//! - [`status_boundary`] runs a body returning [`FfiResult`] behind [`catch_panic`]: `Ok` →
//!   `OCTOSLAM_STATUS_OK`, a failure (an error or a caught panic) → its status, with the detail
//!   kept as the thread's last-error message ([`last_error_ptr`]). [`value_boundary`] does the
//!   same for the few functions that return a plain value (status strings, version, `_free`).
//! - Argument checks turn raw pointers into references only after a NULL and alignment check:
//!   [`arg_ref`], [`arg_mut`], [`arg_slice`], [`arg_path`], and [`Out`] for out-parameters,
//!   which bodies write last, after everything that can fail (outputs only on success).
//! - Handles are the Rust structs themselves behind `Box::into_raw` ([`into_handle`],
//!   [`free_handle`]), their values in a [`Guarded`]: a `*const octoslam_octree` can only become
//!   an `&octoslam_octree`, never another type, so no cast is needed anywhere.
//!
//! `tests/ffi_boundary.rs` fails the build's tests if an exported body skips the boundary.

use std::cell::RefCell;
use std::ffi::{c_char, CStr, CString};
use std::path::PathBuf;

use super::failure::catch_panic;
pub(crate) use super::failure::{Failure, FfiResult, Guarded};
use super::status::octoslam_status;

thread_local! {
    /// The detail of the last failed call on this thread.
    static LAST_ERROR: RefCell<CString> = RefCell::new(CString::default());
}

fn record(message: &str) {
    let clean: Vec<u8> = message
        .bytes()
        .map(|b| if b == 0 { b' ' } else { b })
        .collect();
    let c = CString::new(clean).unwrap_or_default();
    // `try_with`: during thread teardown the slot may be gone; the status still reports.
    let _ = LAST_ERROR.try_with(|slot| *slot.borrow_mut() = c);
}

/// An empty C string. (No `c""` literals in `src/ffi`: cbindgen 0.24.3 cannot parse them.)
#[allow(clippy::manual_c_str_literals)]
pub(crate) const EMPTY_C_STR: *const c_char = b"\0".as_ptr().cast();

/// Pointer to this thread's last-error message ("" if none); valid until it is replaced.
pub(crate) fn last_error_ptr() -> *const c_char {
    LAST_ERROR
        .try_with(|slot| slot.borrow().as_ptr())
        .unwrap_or(EMPTY_C_STR)
}

/// Runs `body` behind the panic boundary and turns its result into a status.
pub(crate) fn status_boundary(body: impl FnOnce() -> FfiResult<()>) -> octoslam_status {
    match catch_panic(body) {
        Ok(()) => octoslam_status::Ok,
        Err(failure) => {
            record(&failure.message);
            failure.status
        }
    }
}

/// Runs `body` behind the panic boundary; a panic returns `on_panic`.
pub(crate) fn value_boundary<T>(on_panic: T, body: impl FnOnce() -> T) -> T {
    match catch_panic(|| Ok(body())) {
        Ok(v) => v,
        Err(failure) => {
            record(&failure.message);
            on_panic
        }
    }
}

fn check_aligned<T>(p: *const T, name: &str) -> FfiResult<()> {
    if p.align_offset(std::mem::align_of::<T>()) != 0 {
        return Err(Failure::invalid(format!(
            "`{name}` is not aligned for its type"
        )));
    }
    Ok(())
}

/// `&T` from a caller pointer: NULL → `NULL_ARGUMENT`, misaligned → `INVALID_ARGUMENT`.
///
/// # Safety
/// A non-NULL `p` must point to a live `T` that nothing mutates for `'a`.
pub(crate) unsafe fn arg_ref<'a, T>(p: *const T, name: &str) -> FfiResult<&'a T> {
    check_aligned(p, name)?;
    // SAFETY: NULL or valid per `# Safety`; the callee checks NULL and alignment.
    unsafe { p.as_ref() }.ok_or_else(|| Failure::null(name))
}

/// `&mut T` from a caller pointer, checked like [`arg_ref`].
///
/// # Safety
/// A non-NULL `p` must point to a live `T` that nothing else accesses for `'a`.
pub(crate) unsafe fn arg_mut<'a, T>(p: *mut T, name: &str) -> FfiResult<&'a mut T> {
    check_aligned(p, name)?;
    // SAFETY: NULL or valid per `# Safety`; the callee checks NULL and alignment.
    unsafe { p.as_mut() }.ok_or_else(|| Failure::null(name))
}

/// A slice of `len` elements at `p`; NULL is allowed only with `len == 0`.
///
/// # Safety
/// A non-NULL `p` must point to `len` initialised `T`s that nothing mutates for `'a`.
pub(crate) unsafe fn arg_slice<'a, T>(p: *const T, len: usize, name: &str) -> FfiResult<&'a [T]> {
    if p.is_null() {
        return if len == 0 {
            Ok(&[])
        } else {
            Err(Failure::null(name))
        };
    }
    check_aligned(p, name)?;
    if len
        .checked_mul(std::mem::size_of::<T>())
        .map_or(true, |b| b > isize::MAX as usize)
    {
        return Err(Failure::invalid(format!(
            "`{name}`: length {len} is too large"
        )));
    }
    // SAFETY: non-NULL, aligned, ≤ `isize::MAX` bytes (checked); `len` elements per `# Safety`.
    Ok(unsafe { std::slice::from_raw_parts(p, len) })
}

/// A file path from a NUL-terminated string (any bytes on Unix; UTF-8 elsewhere).
///
/// # Safety
/// A non-NULL `p` must point to a NUL-terminated string.
pub(crate) unsafe fn arg_path(p: *const c_char, name: &str) -> FfiResult<PathBuf> {
    if p.is_null() {
        return Err(Failure::null(name));
    }
    // SAFETY: non-NULL (checked above) and NUL-terminated (`# Safety`).
    let bytes = unsafe { CStr::from_ptr(p) }.to_bytes();
    if bytes.is_empty() {
        return Err(Failure::invalid(format!("`{name}` is an empty path")));
    }
    #[cfg(unix)]
    let path = PathBuf::from(<std::ffi::OsStr as std::os::unix::ffi::OsStrExt>::from_bytes(bytes));
    #[cfg(not(unix))]
    let path = PathBuf::from(
        std::str::from_utf8(bytes)
            .map_err(|_| Failure::invalid(format!("`{name}` is not UTF-8")))?,
    );
    Ok(path)
}

/// A checked out-parameter: written once, at the end of a successful body.
pub(crate) struct Out<T>(*mut T);

impl<T> Out<T> {
    /// Checks `p` (NULL → `NULL_ARGUMENT`, misaligned → `INVALID_ARGUMENT`).
    pub fn new(p: *mut T, name: &str) -> FfiResult<Self> {
        if p.is_null() {
            return Err(Failure::null(name));
        }
        check_aligned(p, name)?;
        Ok(Out(p))
    }

    /// Like [`Out::new`], but NULL means "the caller does not want this output".
    pub fn optional(p: *mut T, name: &str) -> FfiResult<Option<Self>> {
        if p.is_null() {
            return Ok(None);
        }
        Self::new(p, name).map(Some)
    }

    /// Stores `value` without reading or dropping what was there (C memory may be garbage).
    ///
    /// # Safety
    /// The pointer given to [`Out::new`] must be valid for one write of `T`.
    pub unsafe fn write(self, value: T) {
        // SAFETY: the pointer given to `Out::new` is valid for one write (contract).
        unsafe { self.0.write(value) };
    }
}

/// Moves `handle` to the heap and gives its pointer to C.
pub(crate) fn into_handle<H>(handle: H) -> *mut H {
    Box::into_raw(Box::new(handle))
}

/// Drops a handle made by [`into_handle`]; NULL is a no-op.
///
/// # Safety
/// `p` must be NULL or a pointer from [`into_handle`] not freed before.
pub(crate) unsafe fn free_handle<H>(p: *mut H) {
    if !p.is_null() {
        // SAFETY: from `Box::into_raw`, freed once (this function's contract).
        drop(unsafe { Box::from_raw(p) });
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Error;

    #[test]
    fn panics_become_a_status_and_a_message() {
        let s = status_boundary(|| panic!("boom"));
        assert_eq!(s, octoslam_status::Panic);
        // SAFETY: test code: live handles and valid pointers made above.
        let msg = unsafe { CStr::from_ptr(last_error_ptr()) };
        assert_eq!(msg.to_str().unwrap(), "internal panic: boom");
        assert_eq!(value_boundary(7, || panic!("again")), 7);
    }

    #[test]
    fn failures_keep_their_status_and_detail() {
        let s = status_boundary(|| Err(Error::format("bad \0 byte").into()));
        assert_eq!(s, octoslam_status::Format);
        // SAFETY: test code: live handles and valid pointers made above.
        let msg = unsafe { CStr::from_ptr(last_error_ptr()) };
        assert_eq!(msg.to_str().unwrap(), "malformed data: bad   byte");
        assert_eq!(status_boundary(|| Ok(())), octoslam_status::Ok);
        // SAFETY: test code: live handles and valid pointers made above.
        let still = unsafe { CStr::from_ptr(last_error_ptr()) };
        assert_eq!(still, msg, "success leaves the message");
    }

    #[test]
    fn a_panicking_update_poisons_and_reports() {
        let mut g = Guarded::new(1);
        let s = status_boundary(|| g.update(|_| -> FfiResult<()> { panic!("mid-update") }));
        assert_eq!(s, octoslam_status::Panic);
        let s = status_boundary(|| g.get().map(|_| ()));
        assert_eq!(s, octoslam_status::Poisoned);
        // SAFETY: test code: live handles and valid pointers made above.
        let msg = unsafe { CStr::from_ptr(last_error_ptr()) };
        assert_eq!(msg.to_str().unwrap(), "handle poisoned by an earlier panic");
    }

    #[test]
    fn argument_checks() {
        // SAFETY: test code: live handles and valid pointers made above.
        unsafe {
            assert_eq!(
                arg_ref::<f32>(std::ptr::null(), "x").unwrap_err().status,
                octoslam_status::NullArgument
            );
            let v = [1.0f32, 2.0];
            let mis = (v.as_ptr() as *const u8).add(1) as *const f32;
            assert_eq!(
                arg_ref(mis, "x").unwrap_err().status,
                octoslam_status::InvalidArgument
            );
            assert_eq!(arg_slice::<f32>(std::ptr::null(), 0, "x").unwrap().len(), 0);
            assert!(arg_slice::<f32>(std::ptr::null(), 1, "x").is_err());
            assert_eq!(
                arg_slice(v.as_ptr(), usize::MAX / 2, "x")
                    .unwrap_err()
                    .status,
                octoslam_status::InvalidArgument
            );
            assert_eq!(
                arg_path(EMPTY_C_STR, "p").unwrap_err().status,
                octoslam_status::InvalidArgument
            );
            assert!(Out::<u8>::optional(std::ptr::null_mut(), "o")
                .unwrap()
                .is_none());
        }
    }
}
