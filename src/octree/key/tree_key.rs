//! [`OcTreeKey`], the address of a cell, and the key arithmetic of the tree's levels
//! (OctoMap 1.9.7 `OcTreeKey.h`; docs/octomap-compat.md §2, eq. (2) and the child index).
//!
//! Entry points: [`OcTreeKey`], [`TREE_DEPTH`], [`TREE_MAX_VAL`], [`adjust_key_at_depth`],
//! [`compute_child_idx`], [`compute_child_key`], [`compute_index_key`].

/// Depth of every tree: 16 levels below the root.
pub const TREE_DEPTH: u8 = 16;
/// Key of the map origin on each axis (`tree_max_val`).
pub const TREE_MAX_VAL: u32 = 32768;

/// The address of a cell: one 16-bit key per axis; key 32768 holds the cell `[0, res)`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Default)]
pub struct OcTreeKey(pub [u16; 3]);

impl OcTreeKey {
    /// A key from its three components.
    pub const fn new(x: u16, y: u16, z: u16) -> Self {
        OcTreeKey([x, y, z])
    }
    /// The root's key (32768, 32768, 32768).
    pub const ROOT: OcTreeKey = OcTreeKey([32768, 32768, 32768]);
}

impl std::ops::Index<usize> for OcTreeKey {
    type Output = u16;
    fn index(&self, i: usize) -> &u16 {
        &self.0[i]
    }
}

impl std::ops::IndexMut<usize> for OcTreeKey {
    fn index_mut(&mut self, i: usize) -> &mut u16 {
        &mut self.0[i]
    }
}

/// `adjustKeyAtDepth`: the center key of the depth-`depth` node that contains depth-16 key `key`
/// (clear the low `16 - depth` bits, set bit `15 - depth`). Depth 16 (or more) returns `key`.
pub(crate) fn adjust_key_at_depth(key: OcTreeKey, depth: u8) -> OcTreeKey {
    if depth >= 16 {
        return key;
    }
    let diff = 16 - depth as u32;
    let adjust = |k: u16| -> u16 {
        let v = ((k as i32 - TREE_MAX_VAL as i32) >> diff << diff) + (1 << (diff - 1));
        (v + TREE_MAX_VAL as i32) as u16
    };
    OcTreeKey([adjust(key[0]), adjust(key[1]), adjust(key[2])])
}

/// `computeIndexKey(level, key)`: clear the low `level` bits of every component.
pub(crate) fn compute_index_key(level: u8, key: OcTreeKey) -> OcTreeKey {
    if level == 0 {
        return key;
    }
    let mask = (0xFFFFu32 << level) as u16;
    OcTreeKey([key[0] & mask, key[1] & mask, key[2] & mask])
}

/// `computeChildIdx(key, bit)`: which of the 8 children (bit0 = x, bit1 = y, bit2 = z) holds
/// `key` when descending through the level that tests `bit` (15 at the root).
#[inline]
pub(crate) fn compute_child_idx(key: OcTreeKey, bit: u32) -> usize {
    (((key[0] >> bit) & 1) | (((key[1] >> bit) & 1) << 1) | (((key[2] >> bit) & 1) << 2)) as usize
}

/// `computeChildKey(pos, center_offset_key, parent_key)`: center key of child `pos` of the node
/// with center key `parent`, where `center_offset = 32768 >> child_depth`.
#[inline]
pub(crate) fn compute_child_key(pos: usize, center_offset: u16, parent: OcTreeKey) -> OcTreeKey {
    let mut child = parent;
    for axis in 0..3 {
        child[axis] = if pos & (1 << axis) != 0 {
            parent[axis].wrapping_add(center_offset)
        } else {
            parent[axis]
                .wrapping_sub(center_offset)
                .wrapping_sub((center_offset == 0) as u16)
        };
    }
    child
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn child_keys_and_adjust() {
        let d1 = compute_child_key(0, 32768 >> 1, OcTreeKey::ROOT);
        assert_eq!(d1, OcTreeKey([16384; 3]));
        let d1 = compute_child_key(7, 32768 >> 1, OcTreeKey::ROOT);
        assert_eq!(d1, OcTreeKey([49152; 3]));
        let k15 = OcTreeKey([101, 101, 101]);
        assert_eq!(compute_child_key(0, 0, k15), OcTreeKey([100; 3]));
        assert_eq!(compute_child_key(7, 0, k15), k15);
        assert_eq!(
            adjust_key_at_depth(OcTreeKey([100, 101, 32768]), 15).0,
            [101, 101, 32769]
        );
        assert_eq!(
            compute_index_key(1, OcTreeKey([101, 100, 7])).0,
            [100, 100, 6]
        );
    }
}
