//! Reading the signed-distance file format with every length checked: a cursor over the bytes
//! that fails with a typed error instead of panicking (docs/design.md §18.6).
//!
//! Entry points: [`SdfFileError`], [`Reader`], [`Writer`].

use crate::Error;
use std::fmt;

/// Why a signed-distance file was refused.
#[derive(Debug, Clone, PartialEq)]
pub enum SdfFileError {
    /// The file ends before the field named.
    Truncated(&'static str),
    /// The first 8 bytes are not the format's magic.
    BadMagic,
    /// A version this build cannot read.
    UnsupportedVersion(u32),
    /// The stored CRC-32 differs from the bytes'.
    Checksum {
        /// CRC-32 stored in the trailer.
        stored: u32,
        /// CRC-32 of the bytes before it.
        computed: u32,
    },
    /// A size field exceeds a limit or what the rest of the file can hold.
    Limit(String),
    /// A field is out of its domain.
    Invalid(String),
    /// Bytes are left after the last level.
    TrailingBytes(usize),
}

impl fmt::Display for SdfFileError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Truncated(what) => write!(f, "sdf file: truncated at {what}"),
            Self::BadMagic => write!(f, "sdf file: not a signed-distance map (bad magic)"),
            Self::UnsupportedVersion(v) => write!(f, "sdf file: unsupported version {v}"),
            Self::Checksum { stored, computed } => write!(
                f,
                "sdf file: checksum {stored:#010x} stored, {computed:#010x} computed"
            ),
            Self::Limit(what) => write!(f, "sdf file: {what}"),
            Self::Invalid(what) => write!(f, "sdf file: {what}"),
            Self::TrailingBytes(n) => write!(f, "sdf file: {n} bytes after the last level"),
        }
    }
}

impl std::error::Error for SdfFileError {}

impl From<SdfFileError> for Error {
    fn from(e: SdfFileError) -> Self {
        Error::Format(e.to_string())
    }
}

/// A little-endian cursor over a byte slice.
pub struct Reader<'a> {
    rest: &'a [u8],
}

impl<'a> Reader<'a> {
    /// A cursor at the start of `data`.
    pub fn new(data: &'a [u8]) -> Self {
        Self { rest: data }
    }

    /// Bytes not read yet.
    pub fn remaining(&self) -> usize {
        self.rest.len()
    }

    /// The next `n` bytes.
    pub fn take(&mut self, n: usize, what: &'static str) -> Result<&'a [u8], SdfFileError> {
        if self.rest.len() < n {
            return Err(SdfFileError::Truncated(what));
        }
        let (head, tail) = self.rest.split_at(n);
        self.rest = tail;
        Ok(head)
    }

    fn array<const N: usize>(&mut self, what: &'static str) -> Result<[u8; N], SdfFileError> {
        let mut a = [0u8; N];
        a.copy_from_slice(self.take(N, what)?);
        Ok(a)
    }

    /// A u32.
    pub fn u32(&mut self, what: &'static str) -> Result<u32, SdfFileError> {
        Ok(u32::from_le_bytes(self.array(what)?))
    }

    /// A u64.
    pub fn u64(&mut self, what: &'static str) -> Result<u64, SdfFileError> {
        Ok(u64::from_le_bytes(self.array(what)?))
    }

    /// An i32.
    pub fn i32(&mut self, what: &'static str) -> Result<i32, SdfFileError> {
        Ok(i32::from_le_bytes(self.array(what)?))
    }

    /// An i64.
    pub fn i64(&mut self, what: &'static str) -> Result<i64, SdfFileError> {
        Ok(i64::from_le_bytes(self.array(what)?))
    }

    /// An f64.
    pub fn f64(&mut self, what: &'static str) -> Result<f64, SdfFileError> {
        Ok(f64::from_le_bytes(self.array(what)?))
    }
}

/// Little-endian appends to a byte vector.
pub struct Writer<'a>(pub &'a mut Vec<u8>);

impl Writer<'_> {
    /// A u32.
    pub fn u32(&mut self, v: u32) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    /// A u64.
    pub fn u64(&mut self, v: u64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    /// An i32.
    pub fn i32(&mut self, v: i32) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    /// An i64.
    pub fn i64(&mut self, v: i64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    /// An f64.
    pub fn f64(&mut self, v: f64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
}
