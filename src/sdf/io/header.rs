//! The fixed 96-byte header of a signed-distance file: magic, version, kind, levels and the
//! settings the levels were fused with (docs/design.md §18.6, table of the header).
//!
//! Entry points: [`write_header`], [`read_header`], [`MAGIC`], [`VERSION`].

use super::reader::{Reader, SdfFileError, Writer};
use crate::sdf::config::{SdfConfig, MAX_LEVELS};
use crate::sdf::weight::Falloff;

/// The first 8 bytes of every signed-distance file.
pub const MAGIC: [u8; 8] = *b"OSLSDF\r\n";
/// The format version this build writes and reads.
pub const VERSION: u32 = 1;
/// Flag bit: free space is carved ([`SdfConfig::carve_free_space`]).
const FLAG_CARVE: u32 = 1;
/// Flag bit: projective distances are corrected by the normal.
const FLAG_NORMALS: u32 = 2;

/// Appends the header of a map with `dimensions` (2 or 3) and `config`.
pub fn write_header(out: &mut Vec<u8>, dimensions: u32, config: &SdfConfig) {
    out.extend_from_slice(&MAGIC);
    let mut w = Writer(out);
    w.u32(VERSION);
    w.u32(dimensions);
    w.u32(config.levels as u32);
    w.u32(config.falloff.code());
    w.f64(config.resolution);
    w.f64(config.range_sigma);
    w.f64(config.truncation());
    w.f64(config.level(0).weight.falloff_start);
    w.f64(config.max_weight.unwrap_or(f64::INFINITY));
    let flags = u32::from(config.carve_free_space) * FLAG_CARVE
        + u32::from(config.normal_correction) * FLAG_NORMALS;
    w.u32(flags);
    w.u32(0);
    w.f64(config.min_normal_cosine);
    w.u64(config.grid_size as u64);
    w.u64(config.grid_max_size as u64);
}

/// Reads and checks the header: (dimensions, settings).
pub fn read_header(r: &mut Reader<'_>) -> Result<(u32, SdfConfig), SdfFileError> {
    if r.take(8, "magic")? != MAGIC {
        return Err(SdfFileError::BadMagic);
    }
    let version = r.u32("version")?;
    if version != VERSION {
        return Err(SdfFileError::UnsupportedVersion(version));
    }
    let dimensions = r.u32("dimensions")?;
    if dimensions != 2 && dimensions != 3 {
        return Err(SdfFileError::Invalid(format!("dimensions {dimensions}")));
    }
    let levels = r.u32("levels")? as usize;
    if !(1..=MAX_LEVELS).contains(&levels) {
        return Err(SdfFileError::Limit(format!(
            "{levels} levels (1..={MAX_LEVELS})"
        )));
    }
    let code = r.u32("falloff")?;
    let falloff = Falloff::from_code(code)
        .ok_or_else(|| SdfFileError::Invalid(format!("falloff code {code}")))?;
    let (resolution, range_sigma) = (r.f64("resolution")?, r.f64("range_sigma")?);
    let (truncation, falloff_start) = (r.f64("truncation")?, r.f64("falloff_start")?);
    let max_weight = r.f64("max_weight")?;
    let flags = r.u32("flags")?;
    if flags & !(FLAG_CARVE | FLAG_NORMALS) != 0 || r.u32("reserved")? != 0 {
        return Err(SdfFileError::Invalid(format!("flags {flags:#x}")));
    }
    let min_normal_cosine = r.f64("min_normal_cosine")?;
    let size = |v: u64| usize::try_from(v).unwrap_or(usize::MAX);
    let (grid_size, grid_max_size) = (size(r.u64("grid_size")?), size(r.u64("grid_max_size")?));
    let config = SdfConfig {
        resolution,
        range_sigma,
        levels,
        truncation: Some(truncation),
        falloff_start: Some(falloff_start),
        falloff,
        max_weight: (max_weight != f64::INFINITY).then_some(max_weight),
        carve_free_space: flags & FLAG_CARVE != 0,
        normal_correction: flags & FLAG_NORMALS != 0,
        min_normal_cosine,
        grid_size,
        grid_max_size,
    };
    config
        .validate()
        .map_err(|e| SdfFileError::Invalid(e.to_string()))?;
    Ok((dimensions, config))
}
