//! A block of 8 × 8 × 8 voxels, the unit in which the sparse 3D map allocates space, and the
//! split of a voxel's lattice index into its block's index and its place in the block
//! (docs/design.md §18.5).
//!
//! Entry points: [`VoxelBlock`], [`BlockIndex`], [`BLOCK_EDGE`], [`split_index`],
//! [`join_index`], [`BlockHashing`] (the block map's hash).

use super::voxel::SdfVoxel;
use std::hash::{BuildHasher, Hasher};

/// Voxels per block edge.
pub const BLOCK_EDGE: usize = 8;
/// Voxels per block.
pub const BLOCK_VOXELS: usize = BLOCK_EDGE * BLOCK_EDGE * BLOCK_EDGE;

/// A block's index: voxel index ⌊i / 8⌋ per axis.
pub type BlockIndex = [i32; 3];

/// 512 voxels, x fastest, then y, then z.
#[derive(Debug, Clone, PartialEq)]
pub struct VoxelBlock {
    /// The voxels, at `x + 8·y + 64·z`.
    pub voxels: [SdfVoxel; BLOCK_VOXELS],
}

impl Default for VoxelBlock {
    fn default() -> Self {
        Self {
            voxels: [SdfVoxel::UNKNOWN; BLOCK_VOXELS],
        }
    }
}

impl VoxelBlock {
    /// Whether any voxel has weight.
    pub fn any_known(&self) -> bool {
        self.voxels.iter().any(SdfVoxel::is_known)
    }
}

/// (block index, offset in the block) of voxel `index`; `None` if the block index leaves i32.
#[inline]
pub fn split_index(index: [i64; 3]) -> Option<(BlockIndex, usize)> {
    let e = BLOCK_EDGE as i64;
    let b = index.map(|i| i.div_euclid(e));
    let l = index.map(|i| i.rem_euclid(e) as usize);
    let block = [
        i32::try_from(b[0]).ok()?,
        i32::try_from(b[1]).ok()?,
        i32::try_from(b[2]).ok()?,
    ];
    Some((block, l[0] + BLOCK_EDGE * (l[1] + BLOCK_EDGE * l[2])))
}

/// The voxel index of `offset` in `block` (the inverse of [`split_index`]).
#[inline]
pub fn join_index(block: BlockIndex, offset: usize) -> [i64; 3] {
    let e = BLOCK_EDGE;
    let l = [offset % e, (offset / e) % e, offset / (e * e)];
    std::array::from_fn(|a| i64::from(block[a]) * e as i64 + l[a] as i64)
}

/// The hash of the block map: a multiply–rotate mix of the index's words, seeded from the
/// standard library's random state when the map is made, so that indices chosen to collide
/// cannot be prepared in advance. Several times cheaper than SipHash on 12-byte keys, which
/// dominated reading the map.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct BlockHashing {
    seed: u64,
}

impl Default for BlockHashing {
    fn default() -> Self {
        Self {
            seed: std::collections::hash_map::RandomState::new().hash_one(0x5DF_u64) | 1,
        }
    }
}

impl BuildHasher for BlockHashing {
    type Hasher = BlockHasher;
    fn build_hasher(&self) -> BlockHasher {
        BlockHasher { state: self.seed }
    }
}

/// The hasher of [`BlockHashing`].
#[derive(Debug, Clone, Copy)]
pub struct BlockHasher {
    state: u64,
}

impl BlockHasher {
    #[inline]
    fn mix(&mut self, word: u64) {
        self.state = (self.state ^ word)
            .wrapping_mul(0x9E37_79B9_7F4A_7C15)
            .rotate_left(29);
    }
}

impl Hasher for BlockHasher {
    fn write(&mut self, bytes: &[u8]) {
        for chunk in bytes.chunks(4) {
            let mut word = [0u8; 4];
            word[..chunk.len()].copy_from_slice(chunk);
            self.mix(u64::from(u32::from_le_bytes(word)));
        }
    }

    fn write_usize(&mut self, n: usize) {
        self.mix(n as u64);
    }

    fn finish(&self) -> u64 {
        let mut x = self.state;
        x ^= x >> 33;
        x = x.wrapping_mul(0xFF51_AFD7_ED55_8CCD);
        x ^ (x >> 33)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn split_and_join_are_inverse() {
        for index in [
            [0, 0, 0],
            [7, 8, -1],
            [-9, 123, -64],
            [1 << 33, -(1 << 33), 5],
        ] {
            let (b, o) = split_index(index).unwrap();
            assert!(o < BLOCK_VOXELS);
            assert_eq!(join_index(b, o), index);
        }
        assert_eq!(split_index([-1, 0, 0]).unwrap().0, [-1, 0, 0]);
        assert!(split_index([1 << 40, 0, 0]).is_none());
    }
}
