//! Key de-duplication for scan insertion: a dense bitmap over the scan's key box (with a hash
//! set for keys outside it) and an LSD radix sort of Morton codes.
//!
//! OctoMap de-duplicates with `unordered_set`s; a scan's rays are spatially coherent, so one bit
//! per cell of their bounding box is far cheaper. The box is cut into 4×4×4-cell *bricks* aligned
//! to the tree (a brick is one depth-14 node), the 64 cells of a brick numbered in Morton order.
//! The sets remember which bricks they touched, so reading them out in Morton order only sorts
//! the bricks (one code per brick, not per cell). The radix sort is written here because the
//! codes are fixed 48-bit integers and three 16-bit passes beat a comparison sort by ~5×; no
//! dependency is needed for twenty lines.
//!
//! Entry points: [`ScanKeySets`] (`new`, `insert_occupied`, `insert_free_unless_occupied`),
//! [`for_each_sorted`], [`radix_sort48`], [`brick_bit`].

use std::collections::HashSet;

use crate::octree::key::{morton, unmorton_fast, OcTreeKey};

/// Largest bitmap we allocate (64-bit words); larger boxes fall back to hash sets.
pub(super) const MAX_WORDS: u64 = 1 << 26;

/// Two key sets over one box, "occupied" and "free": one 64-bit word per brick and set, the two
/// words side by side (`[occupied, free]`), so a ray's consecutive cells mostly hit the same
/// cache line. Keys outside the box go to hash sets.
#[derive(Clone)]
pub(crate) struct ScanKeySets {
    /// First key of the box per axis (a multiple of 4).
    pub(super) lo: [u32; 3],
    /// Bricks per axis (all 0 when the box was too large for a bitmap).
    pub(super) bricks: [u64; 3],
    /// `[occupied, free]` words per brick, x fastest, then y, then z.
    pub(super) words: Vec<[u64; 2]>,
    /// Morton code of the first cell of every brick that holds a key, in first-touch order.
    pub(super) touched: Vec<u64>,
    outside: [HashSet<u64>; 2],
}

impl ScanKeySets {
    /// Sets for keys in the inclusive box `[lo, hi]` (keys outside still work, more slowly).
    pub fn new(lo: OcTreeKey, hi: OcTreeKey) -> Self {
        let lo: [u32; 3] = std::array::from_fn(|i| u32::from(lo[i]) & !3);
        let bricks: [u64; 3] =
            std::array::from_fn(|i| (u64::from(hi[i]) - u64::from(lo[i])) / 4 + 1);
        let n = bricks[0] * bricks[1] * bricks[2];
        let bricks = if n <= MAX_WORDS { bricks } else { [0; 3] };
        let words = vec![[0; 2]; (bricks[0] * bricks[1] * bricks[2]) as usize];
        ScanKeySets {
            lo,
            bricks,
            words,
            touched: Vec::new(),
            outside: [HashSet::new(), HashSet::new()],
        }
    }

    /// Index of `k`'s brick in `words`, if inside the box.
    #[inline]
    pub(super) fn locate(&self, k: OcTreeKey) -> Option<usize> {
        let b: [u64; 3] =
            std::array::from_fn(|i| u64::from(u32::from(k[i]).wrapping_sub(self.lo[i]) >> 2));
        if b[0] < self.bricks[0] && b[1] < self.bricks[1] && b[2] < self.bricks[2] {
            Some(((b[2] * self.bricks[1] + b[1]) * self.bricks[0] + b[0]) as usize)
        } else {
            None
        }
    }

    /// The bit of `k` in its brick's word: the low 6 bits of its Morton code.
    #[inline]
    fn bit(k: OcTreeKey) -> u64 {
        brick_bit(u32::from(k[0]), u32::from(k[1]), u32::from(k[2]))
    }

    /// Records `k`'s brick as touched when both of its words are still empty.
    #[inline]
    fn touch(&mut self, w: usize, k: OcTreeKey) {
        if self.words[w] == [0; 2] {
            self.touched.push(morton(OcTreeKey(k.0.map(|c| c & !3))));
        }
    }

    /// Sets free bit `m` of brick word `w` (holding `k`) unless the cell is in either set; true
    /// when newly free. Records the brick as touched when both its words were empty.
    #[inline(always)]
    pub(super) fn mark_free(&mut self, w: usize, m: u64, k: OcTreeKey) -> bool {
        let [occ, free] = self.words[w];
        if (occ | free) & m != 0 {
            return false;
        }
        if occ | free == 0 {
            self.touched.push(morton(OcTreeKey(k.0.map(|c| c & !3))));
        }
        self.words[w][1] = free | m;
        true
    }

    /// Inserts `k` into the occupied set; true when it was not there yet.
    #[inline]
    pub fn insert_occupied(&mut self, k: OcTreeKey) -> bool {
        match self.locate(k) {
            Some(w) => {
                self.touch(w, k);
                let m = Self::bit(k);
                let new = self.words[w][0] & m == 0;
                self.words[w][0] |= m;
                new
            }
            None => self.outside[0].insert(morton(k)),
        }
    }

    /// Inserts `k` into the free set unless it is occupied; true when newly free.
    #[inline]
    pub fn insert_free_unless_occupied(&mut self, k: OcTreeKey) -> bool {
        match self.locate(k) {
            Some(w) => self.mark_free(w, Self::bit(k), k),
            None => {
                let c = morton(k);
                !self.outside[0].contains(&c) && self.outside[1].insert(c)
            }
        }
    }
}

/// The bit of cell (x, y, z) (low two bits of each used) in its brick's word: 1 << the low 6 bits
/// of the cell's Morton code, read from a 64-entry table.
#[inline]
pub(super) fn brick_bit(x: u32, y: u32, z: u32) -> u64 {
    BRICK_BIT[((x & 3) | (y & 3) << 2 | (z & 3) << 4) as usize]
}

/// `BRICK_BIT[x | y << 2 | z << 4]` for x, y, z in 0..4: the cell's bit in Morton order.
static BRICK_BIT: [u64; 64] = {
    let mut t = [0u64; 64];
    let mut i = 0;
    while i < 64 {
        let (x, y, z) = (i & 3, (i >> 2) & 3, (i >> 4) & 3);
        let m = (x & 1) | (y & 1) << 1 | (z & 1) << 2 | (x & 2) << 2 | (y & 2) << 3 | (z & 2) << 4;
        t[i] = 1 << m;
        i += 1;
    }
    t
};

/// Calls `emit(code, occupied)` for every key of the union of `sets` in ascending Morton order.
///
/// All `sets` must share one box and hold the same occupied keys (parallel tracers each start
/// from a copy of one set with the endpoints in it); their free keys are united. A key is in at
/// most one of the two sets of each, since free insertion skips occupied keys.
pub(crate) fn for_each_sorted(sets: &[ScanKeySets], mut emit: impl FnMut(u64, bool)) {
    let Some(first) = sets.first() else { return };
    let mut bricks: Vec<u64> = sets
        .iter()
        .flat_map(|s| s.touched.iter().copied())
        .collect();
    radix_sort48(&mut bricks);
    if sets.len() > 1 {
        bricks.dedup();
    }
    let mut outside: Vec<(u64, bool)> = Vec::new();
    for s in sets {
        outside.extend(s.outside[0].iter().map(|&c| (c, true)));
        outside.extend(s.outside[1].iter().map(|&c| (c, false)));
    }
    outside.sort_unstable();
    outside.dedup();
    let mut out_iter = outside.into_iter().peekable();
    for &b in &bricks {
        let w = first
            .locate(unmorton_fast(b))
            .expect("touched bricks lie in the box");
        let occ = first.words[w][0];
        let free = sets.iter().fold(0, |acc, s| acc | s.words[w][1]);
        while let Some(&(c, o)) = out_iter.peek().filter(|&&(c, _)| c < b) {
            emit(c, o);
            out_iter.next();
        }
        let mut u = occ | free;
        while u != 0 {
            let i = u.trailing_zeros();
            emit(b | u64::from(i), occ >> i & 1 != 0);
            u &= u - 1;
        }
    }
    out_iter.for_each(|(c, o)| emit(c, o));
}

/// The number of keys [`for_each_sorted`] emits for one set (the set of a single-threaded
/// trace), counted over its touched bricks; `None` for several sets.
pub(crate) fn count_keys(sets: &[ScanKeySets]) -> Option<usize> {
    let [set] = sets else { return None };
    let inside: usize = set
        .touched
        .iter()
        .map(|&b| {
            let w = set
                .locate(unmorton_fast(b))
                .expect("touched bricks lie in the box");
            let [occ, free] = set.words[w];
            (occ | free).count_ones() as usize
        })
        .sum();
    Some(inside + set.outside[0].len() + set.outside[1].len())
}

/// Sorts 48-bit codes ascending (LSD radix, three 16-bit digits).
pub(crate) fn radix_sort48(v: &mut Vec<u64>) {
    if v.len() < 4096 {
        v.sort_unstable();
        return;
    }
    let mut tmp = vec![0u64; v.len()];
    for pass in 0..3 {
        let shift = 16 * pass;
        let mut count = vec![0usize; 1 << 16];
        for &x in v.iter() {
            count[((x >> shift) & 0xFFFF) as usize] += 1;
        }
        let mut sum = 0;
        for c in count.iter_mut() {
            let n = *c;
            *c = sum;
            sum += n;
        }
        for &x in v.iter() {
            let d = ((x >> shift) & 0xFFFF) as usize;
            tmp[count[d]] = x;
            count[d] += 1;
        }
        std::mem::swap(v, &mut tmp);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    #[test]
    fn radix_sort_sorts() {
        let mut r = rand::rngs::StdRng::seed_from_u64(1);
        let mut v: Vec<u64> = (0..10_000)
            .map(|_| r.random::<u64>() & ((1 << 48) - 1))
            .collect();
        let mut w = v.clone();
        radix_sort48(&mut v);
        w.sort_unstable();
        assert_eq!(v, w);
    }

    #[test]
    fn sets_inside_and_outside() {
        let mut s = ScanKeySets::new(OcTreeKey([10, 10, 10]), OcTreeKey([20, 30, 40]));
        assert!(s.insert_occupied(OcTreeKey([10, 10, 10])));
        assert!(!s.insert_occupied(OcTreeKey([10, 10, 10])));
        assert!(!s.insert_free_unless_occupied(OcTreeKey([10, 10, 10])));
        assert!(s.insert_free_unless_occupied(OcTreeKey([20, 30, 40])));
        assert!(!s.insert_free_unless_occupied(OcTreeKey([20, 30, 40])));
        assert!(s.insert_occupied(OcTreeKey([9, 10, 10])));
        assert!(!s.insert_free_unless_occupied(OcTreeKey([9, 10, 10])));
        assert!(s.insert_free_unless_occupied(OcTreeKey([9, 11, 10])));
        // outside the (4-aligned) box: hash sets
        assert!(s.insert_occupied(OcTreeKey([3, 10, 10])));
        assert!(!s.insert_free_unless_occupied(OcTreeKey([3, 10, 10])));
        assert!(s.insert_free_unless_occupied(OcTreeKey([3, 11, 10])));
        let mut got = Vec::new();
        for_each_sorted(&[s.clone(), s], |c, o| got.push((c, o)));
        let mut want: Vec<(u64, bool)> = [
            ([10, 10, 10], true),
            ([20, 30, 40], false),
            ([9, 10, 10], true),
            ([9, 11, 10], false),
            ([3, 10, 10], true),
            ([3, 11, 10], false),
        ]
        .iter()
        .map(|&(k, o)| (morton(OcTreeKey(k)), o))
        .collect();
        want.sort_unstable();
        assert_eq!(got, want);
    }
}
