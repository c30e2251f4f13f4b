//! The text behind a status: [`octoslam_status_str`] (the static description of a code) and
//! [`octoslam_last_error_message`] (the detail of the last failure on the calling thread).

use std::ffi::c_char;
use std::os::raw::c_int;

use super::boundary::{last_error_ptr, value_boundary, EMPTY_C_STR};
use super::status::octoslam_status;

/// The message for an unknown status value.
const UNKNOWN_STATUS: &[u8] = b"unknown status code\0";

/// A static, NUL-terminated English description of `status` (any value; an unknown one gives
/// "unknown status code"). Never returns NULL.
///
/// Ownership: the returned string is static; the caller must not free or modify it.
///
/// Thread safety: may be called from any thread at any time.
///
/// # Safety
/// None: every argument value is valid.
#[no_mangle]
pub unsafe extern "C" fn octoslam_status_str(status: c_int) -> *const c_char {
    value_boundary(UNKNOWN_STATUS.as_ptr().cast(), || {
        let found = octoslam_status::ALL.iter().find(|s| **s as c_int == status);
        found
            .map_or(UNKNOWN_STATUS, |s| s.message())
            .as_ptr()
            .cast()
    })
}

/// The detail of the most recent failed octoslam call on the calling thread (for example
/// "malformed data: .bt payload truncated at byte 12"), NUL-terminated; "" when no call on
/// this thread has failed yet. Successful calls leave it unchanged. Never returns NULL.
///
/// Ownership: the string belongs to octoslam and stays valid until the next octoslam call on the same thread; copy it to keep it. The caller must not free or modify it.
///
/// Thread safety: may be called from any thread at any time; each thread has its own message.
///
/// # Safety
/// None: the function takes no argument.
#[no_mangle]
pub unsafe extern "C" fn octoslam_last_error_message() -> *const c_char {
    value_boundary(EMPTY_C_STR, last_error_ptr)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::ffi::CStr;

    #[test]
    fn every_status_has_its_message_through_c() {
        for s in octoslam_status::ALL {
            let msg = CStr::from_bytes_with_nul(s.message()).unwrap();
            // SAFETY: test code: live handles and valid pointers made above.
            let via_c = unsafe { CStr::from_ptr(octoslam_status_str(s as c_int)) };
            assert_eq!(via_c, msg);
        }
        for bad in [-1, 10, 99, 104, c_int::MAX, c_int::MIN] {
            // SAFETY: test code: live handles and valid pointers made above.
            let m = unsafe { CStr::from_ptr(octoslam_status_str(bad)) };
            assert_eq!(m.to_bytes(), b"unknown status code");
        }
    }

    #[test]
    fn the_last_error_message_is_never_null() {
        // SAFETY: test code: live handles and valid pointers made above.
        assert!(!unsafe { octoslam_last_error_message() }.is_null());
    }
}
