//! Morton codes of keys: the child indices of a key's path from the root, 3 bits per level
//! (root level in the top 3 of 48 bits), so that sorting by code visits the tree depth-first.
//! The search reads a key's whole path from it, the batched update and the scan key sets sort
//! by it.
//!
//! Entry points: [`morton`], [`unmorton`], [`unmorton_fast`].

use super::tree_key::OcTreeKey;

/// The Morton code of a key: child index at the root in the top 3 of 48 bits.
#[inline]
pub(crate) fn morton(k: OcTreeKey) -> u64 {
    spread(k[0]) | (spread(k[1]) << 1) | (spread(k[2]) << 2)
}

/// Spreads 16 bits so that bit i lands at bit 3i (two lookups in a 256-entry table).
#[inline]
fn spread(v: u16) -> u64 {
    SPREAD8[usize::from(v & 0xFF)] | (SPREAD8[usize::from(v >> 8)] << 24)
}

/// `SPREAD8[b]`: the 8 bits of `b` at bit positions 0, 3, 6, …, 21.
static SPREAD8: [u64; 256] = {
    let mut t = [0u64; 256];
    let mut b = 0;
    while b < 256 {
        let mut i = 0;
        while i < 8 {
            t[b] |= (((b >> i) & 1) as u64) << (3 * i);
            i += 1;
        }
        b += 1;
    }
    t
};

/// The key of a Morton code (inverse of [`morton`]).
#[inline]
pub(crate) fn unmorton(code: u64) -> OcTreeKey {
    let mut k = [0u16; 3];
    for (axis, out) in k.iter_mut().enumerate() {
        let mut v = 0u16;
        for i in 0..16 {
            v |= (((code >> (3 * i + axis)) & 1) as u16) << i;
        }
        *out = v;
    }
    OcTreeKey(k)
}

/// Bits 0, 3, 6, … of `x` packed into bits 0, 1, 2, … (the inverse of [`spread`]).
#[inline]
fn compact(x: u64) -> u16 {
    let mut x = x & 0x1249_2492_4924_9249;
    x = (x | (x >> 2)) & 0x10c3_0c30_c30c_30c3;
    x = (x | (x >> 4)) & 0x100f_00f0_0f00_f00f;
    x = (x | (x >> 8)) & 0x001f_0000_ff00_00ff;
    x = (x | (x >> 16)) & 0x001f_0000_0000_ffff;
    x = (x | (x >> 32)) & 0x001f_ffff;
    x as u16
}

/// [`unmorton`] by bit compaction (a few shifts and masks per axis).
#[inline]
pub(crate) fn unmorton_fast(code: u64) -> OcTreeKey {
    OcTreeKey([compact(code), compact(code >> 1), compact(code >> 2)])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::octree::key::compute_child_idx;

    #[test]
    fn morton_orders_by_child_path() {
        let k = OcTreeKey([0x8000, 0, 0]);
        assert_eq!(morton(k) >> 45, 1); // root-level child index 1 = +x
        let k = OcTreeKey([0, 0x8000, 0x8000]);
        assert_eq!(morton(k) >> 45, 6);
        assert_eq!(morton(OcTreeKey([1, 0, 0])), 1);
        assert_eq!(morton(OcTreeKey([0, 0, 1])), 4);
        for k in [[0, 0, 0], [65535, 1, 32768], [12345, 54321, 7], [65535; 3]] {
            assert_eq!(unmorton(morton(OcTreeKey(k))), OcTreeKey(k));
            assert_eq!(unmorton_fast(morton(OcTreeKey(k))), OcTreeKey(k));
        }
    }

    /// The search reads a key's whole path from its Morton code.
    #[test]
    fn morton_holds_every_child_index() {
        let keys = [[0, 0, 0], [65535; 3], [32768, 1, 40000], [12345, 54321, 7]];
        for k in keys.map(OcTreeKey) {
            let p = morton(k);
            assert_eq!(p >> 48, 0);
            for bit in 0..16 {
                assert_eq!(
                    (p >> (3 * bit)) as usize & 7,
                    compute_child_idx(k, bit),
                    "{k:?}"
                );
            }
        }
    }
}
