//! The panic boundary both interfaces share, the C ABI (`src/ffi`) and the cxx bridge
//! (`src/bridge`): what a failed call reports, how a panic is caught, and how a handle that
//! panicked while being changed is refused afterwards.
//!
//! Entry points:
//! - [`Failure`]: the status of `include/octoslam.h` and a detail (built from an
//!   [`crate::Error`], or by [`Failure::new`], [`Failure::invalid`], [`Failure::null`]);
//! - [`catch_panic`]: runs a body under `catch_unwind`; a panic becomes a `PANIC` failure
//!   whose detail is `"internal panic: <payload>"`;
//! - [`Guarded`]: a handle's value with a poison flag. A mutation that panics leaves the flag
//!   set, so later calls get `POISONED` instead of a value whose invariants may be broken.
//!   That is why the `AssertUnwindSafe` in [`catch_panic`] is sound.
//!
//! Each interface adds only its own way of handing a failure over: the C ABI returns the
//! status and keeps the detail as the thread's last-error message (`boundary`), the bridge
//! encodes both into the text of a C++ exception (`crate::bridge::status`).

use std::any::Any;
use std::panic::{catch_unwind, AssertUnwindSafe};

use super::status::octoslam_status;
use crate::Error;

/// Why a call failed: the status the caller gets and a human-readable detail.
#[derive(Debug)]
pub(crate) struct Failure {
    /// The status returned to the caller.
    pub status: octoslam_status,
    /// Human-readable detail (names the argument or the underlying error).
    pub message: String,
}

/// The result of a body behind the boundary.
pub(crate) type FfiResult<T> = Result<T, Failure>;

impl Failure {
    /// A failure with `status` and `message`.
    pub fn new(status: octoslam_status, message: impl Into<String>) -> Self {
        Failure {
            status,
            message: message.into(),
        }
    }
    /// `OCTOSLAM_STATUS_INVALID_ARGUMENT` with `message`.
    pub fn invalid(message: impl Into<String>) -> Self {
        Self::new(octoslam_status::InvalidArgument, message)
    }
    /// `OCTOSLAM_STATUS_NULL_ARGUMENT` naming the argument.
    pub fn null(name: &str) -> Self {
        Self::new(octoslam_status::NullArgument, format!("`{name}` is NULL"))
    }
}

impl From<Error> for Failure {
    /// The status of the error's kind (one per [`Error`] variant) and its text.
    fn from(e: Error) -> Self {
        Failure {
            status: octoslam_status::from(&e),
            message: e.to_string(),
        }
    }
}

fn panic_message(payload: &(dyn Any + Send)) -> String {
    let text = payload
        .downcast_ref::<&str>()
        .copied()
        .or_else(|| payload.downcast_ref::<String>().map(String::as_str))
        .unwrap_or("(non-string payload)");
    format!("internal panic: {text}")
}

/// Runs `body`, turning a panic into a failure with status `OCTOSLAM_STATUS_PANIC`.
pub(crate) fn catch_panic<T>(body: impl FnOnce() -> FfiResult<T>) -> FfiResult<T> {
    // AssertUnwindSafe: a body that panics while mutating a handle leaves it poisoned
    // (see `Guarded::update`), so no broken state is observed after the panic.
    catch_unwind(AssertUnwindSafe(body)).unwrap_or_else(|payload| {
        Err(Failure::new(
            octoslam_status::Panic,
            panic_message(payload.as_ref()),
        ))
    })
}

/// A handle's value with a poison flag (see the module docs).
#[derive(Debug)]
pub(crate) struct Guarded<T> {
    value: T,
    poisoned: bool,
}

impl<T> Guarded<T> {
    /// A fresh, unpoisoned value.
    pub fn new(value: T) -> Self {
        Guarded {
            value,
            poisoned: false,
        }
    }

    fn check(&self) -> FfiResult<()> {
        if self.poisoned {
            return Err(Failure::new(
                octoslam_status::Poisoned,
                "handle poisoned by an earlier panic",
            ));
        }
        Ok(())
    }

    /// Shared access, refused when poisoned.
    pub fn get(&self) -> FfiResult<&T> {
        self.check()?;
        Ok(&self.value)
    }

    /// Runs `f` on the value; if `f` panics the handle stays poisoned.
    pub fn update<R>(&mut self, f: impl FnOnce(&mut T) -> FfiResult<R>) -> FfiResult<R> {
        self.check()?;
        self.poisoned = true;
        let r = f(&mut self.value);
        self.poisoned = false;
        r
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_panic_becomes_a_failure_with_its_payload() {
        let f = catch_panic(|| -> FfiResult<()> { panic!("boom") }).unwrap_err();
        assert_eq!(f.status, octoslam_status::Panic);
        assert_eq!(f.message, "internal panic: boom");
        let f = catch_panic(|| -> FfiResult<()> { std::panic::panic_any(7) }).unwrap_err();
        assert_eq!(f.message, "internal panic: (non-string payload)");
        assert_eq!(catch_panic(|| Ok(3)).unwrap(), 3);
    }

    #[test]
    fn errors_keep_their_status_and_text() {
        let f = catch_panic(|| -> FfiResult<()> { Err(Error::Rejected("late".into()).into()) });
        let f = f.unwrap_err();
        assert_eq!(f.status, octoslam_status::Rejected);
        assert_eq!(f.message, "input rejected: late");
    }

    #[test]
    fn a_panicking_update_poisons() {
        let mut g = Guarded::new(1);
        let f = catch_panic(|| g.update(|_| -> FfiResult<()> { panic!("mid-update") }));
        assert_eq!(f.unwrap_err().status, octoslam_status::Panic);
        assert_eq!(g.get().unwrap_err().status, octoslam_status::Poisoned);
        assert_eq!(
            g.update(|_| Ok(())).unwrap_err().status,
            octoslam_status::Poisoned
        );
        let mut fine = Guarded::new(1);
        let failed = fine.update(|v| -> FfiResult<()> {
            *v = 2;
            Err(Failure::invalid("no"))
        });
        assert!(
            failed.is_err() && *fine.get().unwrap() == 2,
            "an error does not poison"
        );
    }
}
