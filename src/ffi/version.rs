//! The library version: `OCTOSLAM_VERSION_*` macros for the preprocessor and
//! [`octoslam_version`] / [`octoslam_version_number`] for the library actually linked.
//!
//! cbindgen turns the constants below into `#define`s. Their values are literals (cbindgen
//! cannot evaluate `env!`), so a compile-time assertion ties each one to Cargo.toml's
//! `version`: bumping the version without updating them fails the build, and
//! `scripts/check-header` then asks for the header to be regenerated.

use std::ffi::c_char;

use super::boundary::value_boundary;

/// Major version (Cargo.toml `version`, first component).
pub const OCTOSLAM_VERSION_MAJOR: u32 = 0;
/// Minor version (second component).
pub const OCTOSLAM_VERSION_MINOR: u32 = 1;
/// Patch version (third component).
pub const OCTOSLAM_VERSION_PATCH: u32 = 0;
/// `major * 1000000 + minor * 1000 + patch`, for `#if OCTOSLAM_VERSION_NUMBER >= …`.
pub const OCTOSLAM_VERSION_NUMBER: u32 = 1000;

/// Decimal digits to a number, at compile time (non-digits make the assertion below fail).
const fn parse_u32(s: &str) -> u32 {
    let b = s.as_bytes();
    let mut i = 0;
    let mut v: u32 = 0;
    while i < b.len() {
        assert!(b[i].is_ascii_digit(), "version component is not a number");
        v = v * 10 + (b[i] - b'0') as u32;
        i += 1;
    }
    v
}

const _: () = {
    assert!(
        OCTOSLAM_VERSION_MAJOR == parse_u32(env!("CARGO_PKG_VERSION_MAJOR")),
        "update src/ffi/version.rs"
    );
    assert!(
        OCTOSLAM_VERSION_MINOR == parse_u32(env!("CARGO_PKG_VERSION_MINOR")),
        "update src/ffi/version.rs"
    );
    assert!(
        OCTOSLAM_VERSION_PATCH == parse_u32(env!("CARGO_PKG_VERSION_PATCH")),
        "update src/ffi/version.rs"
    );
    let n =
        OCTOSLAM_VERSION_MAJOR * 1_000_000 + OCTOSLAM_VERSION_MINOR * 1000 + OCTOSLAM_VERSION_PATCH;
    assert!(
        OCTOSLAM_VERSION_NUMBER == n,
        "update OCTOSLAM_VERSION_NUMBER"
    );
};

/// Cargo.toml's version, NUL-terminated.
const VERSION: &str = concat!(env!("CARGO_PKG_VERSION"), "\0");

/// The linked library's version as "MAJOR.MINOR.PATCH" (Cargo.toml's `version`), static and
/// NUL-terminated. Never returns NULL.
///
/// Ownership: the returned string is static; the caller must not free or modify it.
///
/// Thread safety: may be called from any thread at any time.
///
/// # Safety
/// None: the function takes no argument.
#[no_mangle]
pub unsafe extern "C" fn octoslam_version() -> *const c_char {
    value_boundary(VERSION.as_ptr().cast(), || VERSION.as_ptr().cast())
}

/// The linked library's `OCTOSLAM_VERSION_NUMBER` (compare with the header's macro to detect
/// a header/library mismatch).
///
/// Ownership: no pointers are involved.
///
/// Thread safety: may be called from any thread at any time.
///
/// # Safety
/// None: the function takes no argument.
#[no_mangle]
pub unsafe extern "C" fn octoslam_version_number() -> u32 {
    value_boundary(OCTOSLAM_VERSION_NUMBER, || OCTOSLAM_VERSION_NUMBER)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::ffi::CStr;

    #[test]
    fn version_matches_cargo() {
        // SAFETY: test code: live handles and valid pointers made above.
        let v = unsafe { CStr::from_ptr(octoslam_version()) };
        assert_eq!(v.to_str().unwrap(), env!("CARGO_PKG_VERSION"));
        let parts: Vec<u32> = env!("CARGO_PKG_VERSION")
            .split('.')
            .map(|p| p.parse().unwrap())
            .collect();
        assert_eq!(
            // SAFETY: test code: live handles and valid pointers made above.
            unsafe { octoslam_version_number() },
            parts[0] * 1_000_000 + parts[1] * 1000 + parts[2]
        );
    }
}
