//! Key de-duplication for scan insertion: a dense bitmap over the scan's key box (with a hash
//! set for keys outside it) and an LSD radix sort of Morton codes.
//!
//! OctoMap de-duplicates with `unordered_set`s; a scan's rays are spatially coherent, so one bit
//! per cell of their bounding box is far cheaper. The radix sort is written here because the
//! codes are fixed 48-bit integers and three 16-bit passes beat a comparison sort by ~5×; no
//! dependency is needed for twenty lines.

use std::collections::HashSet;

use super::batch::morton;
use super::key::OcTreeKey;

/// Largest bitmap we allocate (64-bit words); larger boxes fall back to hash sets.
const MAX_WORDS: u64 = 1 << 26;

/// Two key sets over one box, "occupied" and "free", stored as 4×4×4-cell bricks: one 64-bit
/// word per brick and set, the two words side by side, so a ray's consecutive cells mostly hit
/// the same cache line. Keys outside the box go to hash sets.
pub(crate) struct ScanKeySets {
    lo: [u32; 3],
    bricks: [u64; 3],
    words: Vec<u64>,
    outside: [HashSet<u64>; 2],
}

/// Which of the two sets.
#[derive(Clone, Copy)]
pub(crate) enum Set {
    Occupied = 0,
    Free = 1,
}

impl ScanKeySets {
    /// Sets for keys in the inclusive box `[lo, hi]` (keys outside still work, more slowly).
    pub fn new(lo: OcTreeKey, hi: OcTreeKey) -> Self {
        let bricks: [u64; 3] =
            std::array::from_fn(|i| (u64::from(hi[i]) - u64::from(lo[i])) / 4 + 1);
        let n = bricks[0] * bricks[1] * bricks[2];
        let bricks = if n <= MAX_WORDS { bricks } else { [0; 3] };
        let words = vec![0; 2 * (bricks[0] * bricks[1] * bricks[2]) as usize];
        let lo = std::array::from_fn(|i| u32::from(lo[i]));
        ScanKeySets {
            lo,
            bricks,
            words,
            outside: [HashSet::new(), HashSet::new()],
        }
    }

    /// Word index (of the occupied word) and bit of `k`, if inside the box.
    #[inline]
    fn locate(&self, k: OcTreeKey) -> Option<(usize, u64)> {
        let rel: [u64; 3] =
            std::array::from_fn(|i| u64::from(u32::from(k[i]).wrapping_sub(self.lo[i])));
        let b: [u64; 3] = std::array::from_fn(|i| rel[i] >> 2);
        if b[0] < self.bricks[0] && b[1] < self.bricks[1] && b[2] < self.bricks[2] {
            let brick = (b[2] * self.bricks[1] + b[1]) * self.bricks[0] + b[0];
            let bit = (rel[0] & 3) | ((rel[1] & 3) << 2) | ((rel[2] & 3) << 4);
            Some((2 * brick as usize, 1u64 << bit))
        } else {
            None
        }
    }

    /// Inserts `k` into `set`; true when it was not there yet.
    #[inline]
    pub fn insert(&mut self, set: Set, k: OcTreeKey) -> bool {
        match self.locate(k) {
            Some((w, m)) => {
                let word = &mut self.words[w + set as usize];
                let new = *word & m == 0;
                *word |= m;
                new
            }
            None => self.outside[set as usize].insert(morton(k)),
        }
    }

    /// Inserts `k` into the free set unless it is occupied; true when newly free.
    #[inline]
    pub fn insert_free_unless_occupied(&mut self, k: OcTreeKey) -> bool {
        match self.locate(k) {
            Some((w, m)) => {
                let (occ, free) = (w + Set::Occupied as usize, w + Set::Free as usize);
                if self.words[occ] & m != 0 || self.words[free] & m != 0 {
                    return false;
                }
                self.words[free] |= m;
                true
            }
            None => {
                let c = morton(k);
                !self.outside[0].contains(&c) && self.outside[1].insert(c)
            }
        }
    }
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
        assert!(s.insert(Set::Occupied, OcTreeKey([10, 10, 10])));
        assert!(!s.insert(Set::Occupied, OcTreeKey([10, 10, 10])));
        assert!(!s.insert_free_unless_occupied(OcTreeKey([10, 10, 10])));
        assert!(s.insert_free_unless_occupied(OcTreeKey([20, 30, 40])));
        assert!(!s.insert_free_unless_occupied(OcTreeKey([20, 30, 40])));
        assert!(s.insert(Set::Occupied, OcTreeKey([9, 10, 10])));
        assert!(!s.insert_free_unless_occupied(OcTreeKey([9, 10, 10])));
        assert!(s.insert_free_unless_occupied(OcTreeKey([9, 11, 10])));
    }
}
