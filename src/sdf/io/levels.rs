//! The level records of a signed-distance file: a 2D grid's extent and dense cells, a 3D
//! volume's blocks (docs/design.md §18.6). Every count is checked against the bytes left before
//! anything is allocated, and every cell against its level's domain.
//!
//! Entry point: [`SdfCodec`] (implemented by [`SdfGrid2`] and [`SdfVolume`]).

use super::reader::{Reader, SdfFileError, Writer};
use crate::sdf::block::{VoxelBlock, BLOCK_VOXELS};
use crate::sdf::config::LevelParams;
use crate::sdf::grid2::SdfGrid2;
use crate::sdf::level::SdfLevel;
use crate::sdf::volume::SdfVolume;
use crate::sdf::voxel::SdfVoxel;

/// Bytes of one stored cell: distance and weight, f64 each.
pub const CELL_BYTES: usize = 16;
/// Bytes of one stored block: its index (3 × i32) and its voxels.
pub const BLOCK_BYTES: usize = 12 + BLOCK_VOXELS * CELL_BYTES;
/// Most cells per side of a stored 2D level.
pub const MAX_GRID_SIDE: u64 = 1 << 20;

/// A level that can be written to and read from the file format.
pub trait SdfCodec: SdfLevel {
    /// Appends the level's record.
    fn encode_level(&self, out: &mut Vec<u8>);
    /// Reads a level record made with `params`; `trailer` bytes at the end are not the level's.
    fn decode_level(
        r: &mut Reader<'_>,
        params: LevelParams,
        max_size: usize,
        trailer: usize,
    ) -> Result<Self, SdfFileError>;
}

fn write_cell(w: &mut Writer<'_>, c: &SdfVoxel) {
    w.f64(c.distance);
    w.f64(c.weight);
}

/// A cell, checked: finite, 0 ≤ W ≤ W_max, |M| ≤ τ; an unknown cell reads as exactly unknown.
fn read_cell(r: &mut Reader<'_>, params: &LevelParams) -> Result<SdfVoxel, SdfFileError> {
    let (distance, weight) = (r.f64("cell distance")?, r.f64("cell weight")?);
    let tau = params.truncation() * (1.0 + 1e-12);
    let ok = distance.is_finite()
        && distance.abs() <= tau
        && weight.is_finite()
        && weight >= 0.0
        && weight <= params.max_weight;
    if !ok {
        return Err(SdfFileError::Invalid(format!(
            "cell distance {distance} / weight {weight} out of range"
        )));
    }
    Ok(if weight == 0.0 {
        SdfVoxel::UNKNOWN
    } else {
        SdfVoxel { distance, weight }
    })
}

/// Refuses `n` records of `item_bytes` each unless they fit in what is left before the
/// trailer; the count, so checked, is then safe to allocate for.
fn check_fits(
    r: &Reader<'_>,
    n: u64,
    item_bytes: usize,
    trailer: usize,
) -> Result<usize, SdfFileError> {
    let left = r.remaining().saturating_sub(trailer) as u64;
    if n.checked_mul(item_bytes as u64).map_or(true, |b| b > left) {
        return Err(SdfFileError::Limit(format!(
            "{n} records of {item_bytes} bytes, {left} bytes left"
        )));
    }
    usize::try_from(n).map_err(|_| SdfFileError::Limit(format!("{n} records")))
}

fn no_memory(n: usize) -> SdfFileError {
    SdfFileError::Limit(format!("cannot allocate {n} records"))
}

impl SdfCodec for SdfGrid2 {
    fn encode_level(&self, out: &mut Vec<u8>) {
        let (origin, size) = self.extent();
        let mut w = Writer(out);
        w.i64(origin[0]);
        w.i64(origin[1]);
        w.u64(size[0] as u64);
        w.u64(size[1] as u64);
        self.cells().iter().for_each(|c| write_cell(&mut w, c));
    }

    fn decode_level(
        r: &mut Reader<'_>,
        params: LevelParams,
        max_size: usize,
        trailer: usize,
    ) -> Result<Self, SdfFileError> {
        let origin = [r.i64("grid origin x")?, r.i64("grid origin y")?];
        let size = [r.u64("grid size x")?, r.u64("grid size y")?];
        if size.iter().any(|n| !(1..=MAX_GRID_SIDE).contains(n)) {
            return Err(SdfFileError::Limit(format!("grid size {size:?}")));
        }
        let reach = 1i64 << 40;
        if origin.iter().any(|o| o.abs() > reach) {
            return Err(SdfFileError::Invalid(format!("grid origin {origin:?}")));
        }
        let n = check_fits(r, size[0] * size[1], CELL_BYTES, trailer)?;
        let mut cells = Vec::new();
        cells.try_reserve_exact(n).map_err(|_| no_memory(n))?;
        for _ in 0..n {
            cells.push(read_cell(r, &params)?);
        }
        let size = size.map(|n| n as usize);
        SdfGrid2::from_cells(params, origin, size, max_size, Some(cells))
            .map_err(|e| SdfFileError::Invalid(e.to_string()))
    }
}

impl SdfCodec for SdfVolume {
    fn encode_level(&self, out: &mut Vec<u8>) {
        let mut blocks: Vec<_> = self.blocks().collect();
        blocks.sort_unstable_by_key(|(index, _)| **index);
        let mut w = Writer(out);
        w.u64(blocks.len() as u64);
        for (index, block) in blocks {
            index.iter().for_each(|&i| w.i32(i));
            block.voxels.iter().for_each(|c| write_cell(&mut w, c));
        }
    }

    fn decode_level(
        r: &mut Reader<'_>,
        params: LevelParams,
        _max_size: usize,
        trailer: usize,
    ) -> Result<Self, SdfFileError> {
        let count = r.u64("block count")?;
        let count = check_fits(r, count, BLOCK_BYTES, trailer)?;
        let mut volume =
            SdfVolume::new(params).map_err(|e| SdfFileError::Invalid(e.to_string()))?;
        volume
            .try_reserve_blocks(count)
            .map_err(|_| no_memory(count))?;
        for _ in 0..count {
            let index = [r.i32("block x")?, r.i32("block y")?, r.i32("block z")?];
            let mut block = Box::<VoxelBlock>::default();
            for v in block.voxels.iter_mut() {
                *v = read_cell(r, &params)?;
            }
            if volume.insert_block(index, block) {
                return Err(SdfFileError::Invalid(format!("block {index:?} twice")));
            }
        }
        Ok(volume)
    }
}
