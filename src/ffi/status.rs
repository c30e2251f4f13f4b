//! [`octoslam_status`]: the one status code every fallible C function returns (and every
//! error of the C++ facade carries), with its static description and the code of each
//! [`crate::Error`] variant. The C functions that give the text are in `status_text`.
//!
//! Numbers are part of the ABI and are never reused: codes 1–99 mirror [`crate::Error`]'s
//! variants in declaration order (a new variant gets the next free number), codes from 100 on
//! are failures of the C boundary; [`crate::Error::Poisoned`] (a map poisoned by a panic) is
//! the boundary's `POISONED`, the same condition. A retired code stays reserved in a comment.

use crate::Error;

/// The result of every fallible octoslam C function: `OCTOSLAM_STATUS_OK` (0) or a failure.
///
/// Values are stable across releases and never reused; compare with the named constants.
/// `octoslam_status_str()` gives a static description of each value.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum octoslam_status {
    /// Success.
    Ok = 0,
    /// An argument is out of its domain (zero resolution, unknown format, misaligned pointer …).
    InvalidArgument = 1,
    /// A coordinate or value is NaN or infinite.
    NonFinite = 2,
    /// A coordinate lies outside the octree's addressable extent (±32768 cells per axis).
    OutOfBounds = 3,
    /// An operating-system I/O error (file missing, permission, disk full …).
    Io = 4,
    /// A file or buffer is malformed or truncated.
    Format = 5,
    /// A `.ot` file holds a tree type other than `OcTree`.
    UnsupportedTreeType = 6,
    /// A configuration value is invalid.
    Config = 7,
    /// A sensor message was rejected (stamp going backwards, no usable beams …).
    Rejected = 8,
    /// Going on would exceed a configured memory budget (the map's `max_memory_bytes`); the
    /// call changed nothing.
    OverBudget = 9,
    /// A required pointer argument is NULL.
    NullArgument = 100,
    /// The caller's buffer is too small; the required length was stored in the length argument.
    BufferTooSmall = 101,
    /// octoslam panicked internally; the call had no effect other than possibly poisoning the
    /// handle it was mutating.
    Panic = 102,
    /// The handle was poisoned by an earlier panic while it was being changed; only its
    /// `_free` function may be called on it.
    Poisoned = 103,
}

impl octoslam_status {
    /// Every status, in numeric order (for tests and the message table).
    pub const ALL: [octoslam_status; 14] = [
        Self::Ok,
        Self::InvalidArgument,
        Self::NonFinite,
        Self::OutOfBounds,
        Self::Io,
        Self::Format,
        Self::UnsupportedTreeType,
        Self::Config,
        Self::Rejected,
        Self::OverBudget,
        Self::NullArgument,
        Self::BufferTooSmall,
        Self::Panic,
        Self::Poisoned,
    ];

    /// The static description of this status, NUL-terminated.
    pub fn message(self) -> &'static [u8] {
        match self {
            Self::Ok => b"success\0",
            Self::InvalidArgument => b"invalid argument\0",
            Self::NonFinite => b"non-finite value (NaN or infinity)\0",
            Self::OutOfBounds => b"coordinate outside the octree's extent\0",
            Self::Io => b"I/O error\0",
            Self::Format => b"malformed or truncated data\0",
            Self::UnsupportedTreeType => b"unsupported tree type (only OcTree is read)\0",
            Self::Config => b"invalid configuration\0",
            Self::Rejected => b"input rejected\0",
            Self::OverBudget => b"over the memory budget\0",
            Self::NullArgument => b"a required pointer argument is NULL\0",
            Self::BufferTooSmall => b"buffer too small (the required length was stored)\0",
            Self::Panic => b"internal panic caught at the C boundary\0",
            Self::Poisoned => b"handle poisoned by an earlier panic; free it\0",
        }
    }
}

impl From<&Error> for octoslam_status {
    /// One code per [`Error`] variant (exhaustive: a new variant needs a new code here).
    fn from(e: &Error) -> Self {
        match e {
            Error::InvalidArgument(_) => Self::InvalidArgument,
            Error::NonFinite(_) => Self::NonFinite,
            Error::OutOfBounds(_) => Self::OutOfBounds,
            Error::Io(_) => Self::Io,
            Error::Format(_) => Self::Format,
            Error::UnsupportedTreeType(_) => Self::UnsupportedTreeType,
            Error::Config(_) => Self::Config,
            Error::Rejected(_) => Self::Rejected,
            Error::OverBudget(_) => Self::OverBudget,
            Error::Poisoned(_) => Self::Poisoned,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::ffi::CStr;

    /// The numbers are ABI: this table may only grow.
    #[test]
    fn codes_are_pinned() {
        let codes: Vec<i32> = octoslam_status::ALL.iter().map(|s| *s as i32).collect();
        assert_eq!(codes, [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 100, 101, 102, 103]);
    }

    #[test]
    fn every_status_has_a_distinct_message() {
        let mut seen = std::collections::HashSet::new();
        for s in octoslam_status::ALL {
            let msg = CStr::from_bytes_with_nul(s.message()).expect("one NUL, at the end");
            assert!(!msg.to_bytes().is_empty());
            assert!(seen.insert(msg.to_owned()), "{s:?}");
        }
    }

    #[test]
    fn every_error_variant_has_its_own_code() {
        let errors = [
            Error::InvalidArgument(String::new()),
            Error::NonFinite(String::new()),
            Error::OutOfBounds(String::new()),
            Error::Io(std::io::Error::other("x")),
            Error::Format(String::new()),
            Error::UnsupportedTreeType(String::new()),
            Error::Config(String::new()),
            Error::Rejected(String::new()),
            Error::OverBudget(String::new()),
            Error::Poisoned(String::new()),
        ];
        let codes: Vec<i32> = errors
            .iter()
            .map(|e| octoslam_status::from(e) as i32)
            .collect();
        assert_eq!(codes, [1, 2, 3, 4, 5, 6, 7, 8, 9, 103]);
    }
}
