//! The crate's one error type. Each variant maps to one C status code (see `ffi`); numbers are
//! never reused, so add new variants at the end.

use std::fmt;

/// Everything that can go wrong in octoslam.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// An argument is out of its domain (zero resolution, negative range, wrong length …).
    #[error("invalid argument: {0}")]
    InvalidArgument(String),
    /// A coordinate or value is NaN or infinite.
    #[error("non-finite value: {0}")]
    NonFinite(String),
    /// A coordinate lies outside the octree's addressable extent (±32768 cells per axis).
    #[error("coordinate out of the octree's bounds: {0}")]
    OutOfBounds(String),
    /// An operating-system I/O error (file missing, permission, …).
    #[error("I/O error: {0}")]
    Io(#[from] std::io::Error),
    /// A file or buffer is malformed or truncated.
    #[error("malformed data: {0}")]
    Format(String),
    /// A `.ot` file holds a tree type this build cannot read.
    #[error("unsupported tree type: {0}")]
    UnsupportedTreeType(String),
    /// A configuration value is invalid.
    #[error("invalid configuration: {0}")]
    Config(String),
    /// A sensor message was rejected (stamp going backwards, no usable beams, …).
    #[error("input rejected: {0}")]
    Rejected(String),
    /// Going on would exceed a configured memory budget (the octree's `[map]
    /// max_memory_bytes`); the refused step changed nothing.
    #[error("over the memory budget: {0}")]
    OverBudget(String),
    /// A shared map was poisoned by a panic while it was being changed; it is refused until
    /// it is reset or reloaded (C status `OCTOSLAM_STATUS_POISONED`).
    #[error("map poisoned: {0}")]
    Poisoned(String),
}

/// `Result` with [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;

impl Error {
    /// Shorthand for [`Error::Format`] from anything printable.
    pub fn format(msg: impl fmt::Display) -> Self {
        Error::Format(msg.to_string())
    }
    /// Shorthand for [`Error::InvalidArgument`] from anything printable.
    pub fn invalid(msg: impl fmt::Display) -> Self {
        Error::InvalidArgument(msg.to_string())
    }
}
