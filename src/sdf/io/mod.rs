//! Saving and loading signed-distance maps in the versioned binary format of docs/design.md
//! §18.6: a 96-byte header, one record per level, a CRC-32 trailer. The reader checks magic,
//! version and checksum first, then every size against the bytes left before allocating, and
//! every value against its domain; it returns a typed [`SdfFileError`] and never panics.
//! Files are written atomically: a temporary file in the same directory, then a rename.
//!
//! Entry points: [`save_sdf`], [`load_sdf`], [`encode_sdf`], [`decode_sdf`], [`AnySdfMap`],
//! [`SdfFileError`], [`SdfCodec`].

mod crc32;
mod header;
mod levels;
mod reader;
#[cfg(test)]
mod tests;

pub use header::{MAGIC, VERSION};
pub use levels::SdfCodec;
pub use reader::SdfFileError;

use super::grid2::SdfGrid2;
use super::pyramid::{SdfMap2, SdfMap3, SdfPyramid};
use super::volume::SdfVolume;
use crate::{Error, Result};
use crc32::crc32;
use header::{read_header, write_header};
use reader::Reader;
use std::io::Write;
use std::path::Path;

/// Largest file [`load_sdf`] reads (bytes).
pub const MAX_FILE_BYTES: u64 = 1 << 33;
/// Bytes of the fixed header.
pub const HEADER_BYTES: usize = 96;
/// Bytes of the trailer (the CRC-32).
const TRAILER_BYTES: usize = 4;

/// A map read from a file: 2D or 3D, as the header says.
#[derive(Debug, Clone, PartialEq)]
pub enum AnySdfMap {
    /// A pyramid of 2D grids.
    TwoD(SdfMap2),
    /// A pyramid of 3D volumes.
    ThreeD(SdfMap3),
}

/// The file's bytes for `map`.
pub fn encode_sdf<L: SdfCodec>(map: &SdfPyramid<L>) -> Vec<u8> {
    let mut out = Vec::new();
    write_header(&mut out, L::DIMENSIONS, map.config());
    for k in 0..map.level_count() {
        if let Some(level) = map.level(k) {
            level.encode_level(&mut out);
        }
    }
    let crc = crc32(&out);
    out.extend_from_slice(&crc.to_le_bytes());
    out
}

/// Reads a map from the file's bytes.
///
/// # Errors
/// [`SdfFileError`]: bad magic, another version, a checksum mismatch, a truncation, a size over
/// a limit or the rest of the file, a value out of its domain, bytes after the last level.
pub fn decode_sdf(data: &[u8]) -> Result<AnySdfMap, SdfFileError> {
    let mut peek = Reader::new(data);
    if peek.take(8, "magic")? != MAGIC {
        return Err(SdfFileError::BadMagic);
    }
    let version = peek.u32("version")?;
    if version != VERSION {
        return Err(SdfFileError::UnsupportedVersion(version));
    }
    if data.len() < HEADER_BYTES + TRAILER_BYTES {
        return Err(SdfFileError::Truncated("header"));
    }
    let (body, trailer) = data.split_at(data.len() - TRAILER_BYTES);
    let mut stored = [0u8; 4];
    stored.copy_from_slice(trailer);
    let (stored, computed) = (u32::from_le_bytes(stored), crc32(body));
    if stored != computed {
        return Err(SdfFileError::Checksum { stored, computed });
    }
    let mut r = Reader::new(body);
    let (dimensions, config) = read_header(&mut r)?;
    let map = if dimensions == 2 {
        AnySdfMap::TwoD(read_levels::<SdfGrid2>(&mut r, config)?)
    } else {
        AnySdfMap::ThreeD(read_levels::<SdfVolume>(&mut r, config)?)
    };
    match r.remaining() {
        0 => Ok(map),
        n => Err(SdfFileError::TrailingBytes(n)),
    }
}

fn read_levels<L: SdfCodec>(
    r: &mut Reader<'_>,
    config: super::SdfConfig,
) -> Result<SdfPyramid<L>, SdfFileError> {
    let mut levels = Vec::new();
    levels
        .try_reserve_exact(config.levels)
        .map_err(|_| SdfFileError::Limit("levels".into()))?;
    for k in 0..config.levels {
        let max_size = (config.grid_max_size >> k).max(2);
        levels.push(L::decode_level(r, config.level(k), max_size, 0)?);
    }
    Ok(SdfPyramid::from_parts(config, levels))
}

/// Writes `map` to `path` atomically: the bytes go to a temporary file in the same directory,
/// are flushed to disk, and the file is renamed over `path`.
///
/// # Errors
/// [`Error::Io`] if the directory cannot be written; `path` is then untouched.
pub fn save_sdf<L: SdfCodec>(map: &SdfPyramid<L>, path: impl AsRef<Path>) -> Result<()> {
    write_atomically(path.as_ref(), &encode_sdf(map))
}

/// Writes `bytes` to `path` through a temporary file in the same directory, flushed to disk and
/// renamed over `path`.
///
/// # Errors
/// [`Error::Io`] if the directory cannot be written; `path` is then untouched.
pub(crate) fn write_atomically(path: &Path, bytes: &[u8]) -> Result<()> {
    let name = path
        .file_name()
        .ok_or_else(|| Error::invalid(format!("sdf: {} names no file", path.display())))?;
    let mut tmp_name = std::ffi::OsString::from(".");
    tmp_name.push(name);
    // Unique per process and call, so concurrent saves never share a temporary file.
    static SAVES: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
    let n = SAVES.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    tmp_name.push(format!(".{}-{n}.tmp", std::process::id()));
    let tmp = path.with_file_name(tmp_name);
    let written = (|| -> std::io::Result<()> {
        let mut file = std::fs::File::create(&tmp)?;
        file.write_all(bytes)?;
        file.sync_all()?;
        std::fs::rename(&tmp, path)
    })();
    if written.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    Ok(written?)
}

/// Reads a map from `path` (at most [`MAX_FILE_BYTES`]).
///
/// # Errors
/// [`Error::Io`] if the file cannot be read, [`Error::Format`] with the [`SdfFileError`]'s
/// message if it is refused.
pub fn load_sdf(path: impl AsRef<Path>) -> Result<AnySdfMap> {
    let path = path.as_ref();
    let len = std::fs::metadata(path)?.len();
    if len > MAX_FILE_BYTES {
        return Err(SdfFileError::Limit(format!("{len} bytes (at most {MAX_FILE_BYTES})")).into());
    }
    let data = std::fs::read(path)?;
    Ok(decode_sdf(&data)?)
}
