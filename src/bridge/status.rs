//! The panic boundary of the cxx bridge and the error that crosses it.
//!
//! Entry points: [`guard`] (every bridge function's body), [`guard_mut`] (bodies that change a
//! handle: a panic there poisons it), [`BridgeError`] (`"<status>|<text>"`, parsed back by
//! `cpp/facade/error.cc`), [`debug_force_panic`] (test hook).

use std::fmt;
use std::panic::{catch_unwind, AssertUnwindSafe};

use crate::ffi::octoslam_status;
use crate::Error;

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

impl BridgeError {
    /// An error with a status of the C ABI.
    pub fn new(status: octoslam_status, message: impl Into<String>) -> Self {
        Self {
            status: status as i32,
            message: message.into(),
        }
    }
}

impl From<Error> for BridgeError {
    /// The status of the C ABI for the same error kind (`crate::ffi::status`'s mapping).
    fn from(e: Error) -> Self {
        Self::new(octoslam_status::from(&e), e.to_string())
    }
}

/// What a bridge function returns.
pub type BridgeResult<T> = Result<T, BridgeError>;

/// The text of a caught panic payload.
fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    let text = payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "non-string payload".into());
    format!("internal panic caught at the C++ boundary: {text}")
}

/// Runs `body`, turning its [`Error`] into a [`BridgeError`] and a panic into status
/// `OCTOSLAM_STATUS_PANIC`.
pub fn guard<T>(body: impl FnOnce() -> crate::Result<T>) -> BridgeResult<T> {
    match catch_unwind(AssertUnwindSafe(body)) {
        Ok(result) => result.map_err(BridgeError::from),
        Err(payload) => Err(BridgeError::new(
            octoslam_status::Panic,
            panic_text(payload.as_ref()),
        )),
    }
}

/// [`guard`] for a body that changes a handle: refuses a poisoned handle
/// (`OCTOSLAM_STATUS_POISONED`) and poisons it when `body` panics (its state may be half
/// changed).
pub fn guard_mut<T>(
    poisoned: &mut bool,
    body: impl FnOnce() -> crate::Result<T>,
) -> BridgeResult<T> {
    if *poisoned {
        return Err(BridgeError::new(
            octoslam_status::Poisoned,
            "the object was poisoned by an earlier internal panic; destroy it",
        ));
    }
    let result = guard(body);
    if matches!(&result, Err(e) if e.status == octoslam_status::Panic as i32) {
        *poisoned = true;
    }
    result
}

/// [`guard`] for a read-only body of a handle that may be poisoned.
pub fn guard_ref<T>(poisoned: bool, body: impl FnOnce() -> crate::Result<T>) -> BridgeResult<T> {
    let mut flag = poisoned;
    guard_mut(&mut flag, body)
}

/// Panics inside [`guard`] with `what` (for the tests that show a panic becomes a C++
/// exception; not part of the facade).
pub fn debug_force_panic(what: &[u8]) -> BridgeResult<()> {
    guard(|| -> crate::Result<()> {
        panic!("{}", String::from_utf8_lossy(what));
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn errors_carry_the_c_status() {
        let e = guard(|| -> crate::Result<()> { Err(Error::Rejected("late".into())) });
        let e = e.unwrap_err();
        assert_eq!(e.status, octoslam_status::Rejected as i32);
        assert_eq!(e.to_string(), "8|input rejected: late");
        assert_eq!(guard(|| Ok(3)), Ok(3));
    }

    #[test]
    fn a_panic_becomes_an_error_and_poisons_a_mutated_handle() {
        let e = debug_force_panic(b"boom").unwrap_err();
        assert_eq!(e.status, octoslam_status::Panic as i32);
        assert!(e.message.contains("boom"), "{}", e.message);
        let mut poisoned = false;
        let r = guard_mut(&mut poisoned, || -> crate::Result<()> {
            panic!("half done")
        });
        assert!(r.is_err() && poisoned);
        let again = guard_mut(&mut poisoned, || Ok(())).unwrap_err();
        assert_eq!(again.status, octoslam_status::Poisoned as i32);
        assert_eq!(
            guard_ref(true, || Ok(())).unwrap_err().status,
            octoslam_status::Poisoned as i32
        );
    }
}
