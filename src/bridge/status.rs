//! The cxx bridge's side of the panic boundary: the catch, the failure and the poison flag are
//! the C ABI's (`crate::ffi::failure`); this module only encodes a failure for C++.
//!
//! Entry points: `guard` (a bridge function's body), `guard_read` / `guard_change`
//! (bodies on a handle's `Guarded` value: a poisoned handle is refused, a panic while
//! changing it poisons it), [`BridgeError`] (`"<status>|<text>"`, parsed back by
//! `cpp/facade/error.cc`), [`debug_force_panic`] (test hook).

use std::fmt;

use crate::ffi::failure::{catch_panic, Failure, FfiResult, Guarded};

/// An error on its way to C++: the `octoslam_status` number and the text.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct BridgeError {
    /// `octoslam_status` value (never 0).
    pub status: i32,
    /// What went wrong.
    pub message: String,
}

impl fmt::Display for BridgeError {
    /// `"<status>|<message>"`: the C++ side splits at the first `|`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}|{}", self.status, self.message)
    }
}

/// What a bridge function returns.
pub type BridgeResult<T> = Result<T, BridgeError>;

/// `body` behind the shared boundary, its failure encoded for C++.
fn boundary<T>(body: impl FnOnce() -> FfiResult<T>) -> BridgeResult<T> {
    catch_panic(body).map_err(|f: Failure| BridgeError {
        status: f.status as i32,
        message: f.message,
    })
}

/// Runs `body`: its [`crate::Error`] keeps the status of the C ABI for the same kind, a panic
/// becomes status `OCTOSLAM_STATUS_PANIC`.
pub(crate) fn guard<T>(body: impl FnOnce() -> crate::Result<T>) -> BridgeResult<T> {
    boundary(|| Ok(body()?))
}

/// `guard` for a body that reads a handle's value; a poisoned handle is refused
/// (`OCTOSLAM_STATUS_POISONED`).
pub(crate) fn guard_read<H, T>(
    handle: &Guarded<H>,
    body: impl FnOnce(&H) -> crate::Result<T>,
) -> BridgeResult<T> {
    boundary(|| Ok(body(handle.get()?)?))
}

/// `guard` for a body that changes a handle's value: a poisoned handle is refused, and a
/// panic in `body` poisons it (its state may be half changed).
pub(crate) fn guard_change<H, T>(
    handle: &mut Guarded<H>,
    body: impl FnOnce(&mut H) -> crate::Result<T>,
) -> BridgeResult<T> {
    boundary(|| handle.update(|value| Ok(body(value)?)))
}

/// Panics inside `guard` with `what` (for the tests that show a panic becomes a C++
/// exception; not part of the facade).
pub fn debug_force_panic(what: &[u8]) -> BridgeResult<()> {
    guard(|| -> crate::Result<()> {
        panic!("{}", String::from_utf8_lossy(what));
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ffi::octoslam_status;
    use crate::Error;

    #[test]
    fn errors_carry_the_c_status() {
        let e = guard(|| -> crate::Result<()> { Err(Error::Rejected("late".into())) });
        let e = e.unwrap_err();
        assert_eq!(e.status, octoslam_status::Rejected as i32);
        assert_eq!(e.to_string(), "8|input rejected: late");
        assert_eq!(guard(|| Ok(3)), Ok(3));
    }

    #[test]
    fn a_panic_becomes_an_error_and_poisons_a_changed_handle() {
        let e = debug_force_panic(b"boom").unwrap_err();
        assert_eq!(e.status, octoslam_status::Panic as i32);
        assert_eq!(e.message, "internal panic: boom");
        let mut handle = Guarded::new(1);
        let r = guard_change(&mut handle, |_| -> crate::Result<()> {
            panic!("half done")
        });
        assert_eq!(r.unwrap_err().status, octoslam_status::Panic as i32);
        let again = guard_change(&mut handle, |_| Ok(())).unwrap_err();
        assert_eq!(again.status, octoslam_status::Poisoned as i32);
        let read = guard_read(&handle, |v| Ok(*v)).unwrap_err();
        assert_eq!(read.status, octoslam_status::Poisoned as i32);
        assert_eq!(guard_read(&Guarded::new(4), |v| Ok(*v)), Ok(4));
    }
}
