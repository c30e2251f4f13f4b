//! The sparse 3D signed-distance map: blocks of 8³ voxels in a hash map keyed by block index,
//! allocated where a beam's band reaches, so only the space near surfaces (or, when carving,
//! along the rays) costs memory (docs/design.md §18.5).
//!
//! Entry points: [`SdfVolume`] ([`SdfVolume::new`], [`SdfVolume::fuse_scan`],
//! [`SdfVolume::sample`], [`SdfVolume::voxel`], [`SdfVolume::blocks`]).

use super::beam::{fuse_beam, BeamOutcome, CellStore};
use super::block::BLOCK_VOXELS;
use super::block::{join_index, split_index, BlockHashing, BlockIndex, VoxelBlock, BLOCK_EDGE};
use super::config::LevelParams;
use super::interp::{bilinear_distance, trilinear_distance, SdfSample};
use super::voxel::SdfVoxel;
use crate::matching::map_access::bilinear_cell;
use crate::math::Vec3;
use crate::Result;
use std::collections::HashMap;

/// A sparse voxel map: voxel (i, j, k) covers [i·s, (i+1)·s) × [j·s, (j+1)·s) × [k·s, (k+1)·s).
#[derive(Debug, Clone, PartialEq)]
pub struct SdfVolume {
    params: LevelParams,
    blocks: HashMap<BlockIndex, Box<VoxelBlock>, BlockHashing>,
}

impl SdfVolume {
    /// An empty (all unknown) volume.
    ///
    /// # Errors
    /// [`crate::Error::Config`] for bad parameters.
    pub fn new(params: LevelParams) -> Result<Self> {
        params.validate()?;
        Ok(Self {
            params,
            blocks: HashMap::default(),
        })
    }

    /// The level's parameters.
    pub fn params(&self) -> &LevelParams {
        &self.params
    }

    /// The allocated blocks (any order).
    pub fn blocks(&self) -> impl Iterator<Item = (&BlockIndex, &VoxelBlock)> {
        self.blocks.iter().map(|(k, b)| (k, b.as_ref()))
    }

    /// Number of allocated blocks.
    pub fn block_count(&self) -> usize {
        self.blocks.len()
    }

    /// Puts a block in (the file reader's way in), replacing one at the same index; returns
    /// whether there was one.
    pub fn insert_block(&mut self, index: BlockIndex, block: Box<VoxelBlock>) -> bool {
        self.blocks.insert(index, block).is_some()
    }

    /// Reserves room for `additional` more blocks in the index without aborting on failure.
    ///
    /// # Errors
    /// [`crate::Error::InvalidArgument`] if the allocation fails.
    pub fn try_reserve_blocks(&mut self, additional: usize) -> Result<()> {
        self.blocks
            .try_reserve(additional)
            .map_err(|_| crate::Error::invalid(format!("sdf: cannot index {additional} blocks")))
    }

    /// Every known voxel with its lattice index (any order).
    pub fn known_voxels(&self) -> impl Iterator<Item = ([i64; 3], SdfVoxel)> + '_ {
        self.blocks.iter().flat_map(|(b, block)| {
            (0..BLOCK_VOXELS)
                .filter(|&o| block.voxels[o].is_known())
                .map(|o| (join_index(*b, o), block.voxels[o]))
        })
    }

    /// The voxel at lattice index `index` (unknown where no block is allocated).
    pub fn voxel(&self, index: [i64; 3]) -> SdfVoxel {
        split_index(index)
            .and_then(|(b, o)| self.blocks.get(&b).map(|block| block.voxels[o]))
            .unwrap_or(SdfVoxel::UNKNOWN)
    }

    /// Distance and 3D gradient at `p` (trilinear, eqs. (43)–(44)); `None` where unknown.
    pub fn sample(&self, p: &Vec3) -> Option<SdfSample> {
        let s = self.params.resolution;
        // The block of the lowest corner holds all eight corners 67 % of the time and most of
        // them otherwise: read those without hashing, look the others up.
        let (i0, j0, _, _) = bilinear_cell(p.x, p.y, s)?;
        let (k0, _, _, _) = bilinear_cell(p.z, 0.0, s)?;
        let (b0, _) = split_index([i0, j0, k0])?;
        let first = self.blocks.get(&b0).map(Box::as_ref);
        let e = BLOCK_EDGE as i64;
        let origin = b0.map(|b| i64::from(b) * e);
        trilinear_distance(p, s, |i, j, k| {
            let l = [i - origin[0], j - origin[1], k - origin[2]];
            let voxel = if l.iter().all(|&v| v < e) {
                first.map(|b| b.voxels[(l[0] + e * (l[1] + e * l[2])) as usize])
            } else {
                Some(self.voxel([i, j, k]))
            };
            voxel.map_or((0.0, 0.0), |v| (v.distance, v.weight))
        })
    }

    /// [`SdfVolume::sample`], or where that is unknown, the bilinear read of the lower slice
    /// around `p` (then the upper) if its four cells are known, with ∂d/∂z = 0: for matching
    /// scans whose heights fall between a swept slice and an unswept one (docs/design.md §18.9).
    pub fn sample_or_slice(&self, p: &Vec3) -> Option<SdfSample> {
        if let Some(m) = self.sample(p) {
            return Some(m);
        }
        let s = self.params.resolution;
        let (k, _, _, _) = bilinear_cell(p.z, 0.0, s)?;
        [k, k + 1].into_iter().find_map(|k| {
            bilinear_distance(p.x, p.y, s, |i, j| {
                let v = self.voxel([i, j, k]);
                (v.distance, v.weight)
            })
        })
    }

    /// Fuses the beams `origin → endpoints[i]` (map frame; `normals[i]` unit or `None`). The
    /// caller checks that everything is finite ([`super::SdfPyramid`] does).
    pub fn fuse_scan(
        &mut self,
        origin: &Vec3,
        endpoints: &[Vec3],
        normals: &[Option<Vec3>],
    ) -> BeamOutcome {
        let mut total = BeamOutcome::default();
        let params = self.params;
        let o = [origin.x, origin.y, origin.z];
        for (i, p) in endpoints.iter().enumerate() {
            let n = normals.get(i).copied().flatten().map(|n| [n.x, n.y, n.z]);
            let out = fuse_beam(self, &params, &o, &[p.x, p.y, p.z], n.as_ref());
            total.cells_updated += out.cells_updated;
            total.cells_outside += out.cells_outside;
        }
        total
    }
}

impl CellStore<3> for SdfVolume {
    fn cell_mut(&mut self, index: [i64; 3]) -> Option<&mut SdfVoxel> {
        let (b, o) = split_index(index)?;
        Some(&mut self.blocks.entry(b).or_default().voxels[o])
    }
}
