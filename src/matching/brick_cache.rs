//! The cell cache of [`super::octree_map::OctreeMap`]: occupancy probabilities of the octree's
//! nodes per matching level, fetched 4×4×4 at a time ([`OcTree::read_brick`]) and kept for the
//! life of one match.
//!
//! A Gauss–Newton match reads the eight cells around every endpoint in every iteration
//! (bilinear in x, y, two slices in z): ≈10⁵ reads per scan, on a few thousand distinct cells.
//! Per-cell hashing made those reads the bulk of the matching time; a brick holds the 64 cells
//! around a point, so most reads of one endpoint (and of its neighbours along the scan) land in
//! the brick read last, found without hashing. Log-odds become probabilities on first read.
//!
//! Entry point: [`BrickCache`].

use crate::octree::{brick_index, probability, OcTree, OcTreeKey, BRICK_CELLS, TREE_DEPTH};
use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};

/// A multiplicative hash for packed brick keys (std's SipHash costs more than a tree search).
#[derive(Default)]
pub(crate) struct PackedKeyHasher(u64);

impl Hasher for PackedKeyHasher {
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.write_u64(u64::from(b) ^ self.0.rotate_left(8));
        }
    }
    fn write_u64(&mut self, v: u64) {
        self.0 = (v ^ (v >> 31)).wrapping_mul(0x9E37_79B9_7F4A_7C15);
    }
    fn finish(&self) -> u64 {
        self.0
    }
}

/// A hash map keyed by packed (level, key) integers.
pub(crate) type PackedMap<V> = HashMap<u64, V, BuildHasherDefault<PackedKeyHasher>>;

/// `level` and the three key components in one integer.
pub(crate) fn pack(level: usize, key: OcTreeKey) -> u64 {
    (level as u64) << 48 | u64::from(key[0]) << 32 | u64::from(key[1]) << 16 | u64::from(key[2])
}

/// One brick: log-odds (NaN = unknown space) and the probabilities computed so far (NaN = not
/// yet).
#[derive(Debug, Clone)]
struct Brick {
    log_odds: [f32; BRICK_CELLS],
    probability: [f64; BRICK_CELLS],
}

/// Levels whose bricks [`OcTree::read_brick`] can read (depth 16 − level ≥ 3).
const MAX_BRICK_LEVEL: usize = TREE_DEPTH as usize - 3;

/// Node probabilities by (level, key), read a brick at a time.
#[derive(Debug, Clone)]
pub(crate) struct BrickCache {
    index: PackedMap<u32>,
    bricks: Vec<Brick>,
    /// The bricks read last, by the parity of their coordinates: the eight cells around an
    /// endpoint lie in at most a 2×2×2 group of bricks, whose eight parities differ, so one
    /// endpoint's reads find their bricks here without hashing. (packed key, index).
    recent: [(u64, u32); 8],
    /// Levels too coarse for bricks (only the unknown-space widening reads them): per cell.
    coarse: PackedMap<Option<f64>>,
}

impl Default for BrickCache {
    fn default() -> Self {
        Self {
            index: PackedMap::default(),
            bricks: Vec::new(),
            recent: [(NO_BRICK, 0); 8],
            coarse: PackedMap::default(),
        }
    }
}

/// Bricks reserved on the first read (a UTM-30LX match reads ≈ 750).
const INITIAL_BRICKS: usize = 1024;

/// A packed key no brick has (level bits beyond any level).
const NO_BRICK: u64 = u64::MAX;

impl BrickCache {
    /// Occupancy probability of the node at `level` (depth 16 − level) holding `key`, as
    /// `tree.search(key, depth)` reads it; `None` for unknown space.
    pub fn probability(&mut self, tree: &OcTree, key: OcTreeKey, level: usize) -> Option<f64> {
        if level > MAX_BRICK_LEVEL {
            return self.coarse_probability(tree, key, level);
        }
        let depth = TREE_DEPTH - level as u8;
        let brick_key = key.0.map(|k| k >> (level + 2));
        let id = pack(level, OcTreeKey(brick_key));
        let slot = usize::from(brick_key[0] & 1)
            | usize::from(brick_key[1] & 1) << 1
            | usize::from(brick_key[2] & 1) << 2;
        let b = match self.recent[slot] {
            (recent, b) if recent == id => b,
            _ => {
                let b = self.brick(tree, id, key, depth);
                self.recent[slot] = (id, b);
                b
            }
        };
        let brick = &mut self.bricks[b as usize];
        let i = brick_index(key, depth);
        let l = brick.log_odds[i];
        if l.is_nan() {
            return None;
        }
        if brick.probability[i].is_nan() {
            brick.probability[i] = probability(f64::from(l));
        }
        Some(brick.probability[i])
    }

    /// Index of brick `id` (holding `key` at `depth`), read from the tree on first use.
    fn brick(&mut self, tree: &OcTree, id: u64, key: OcTreeKey, depth: u8) -> u32 {
        if let Some(&b) = self.index.get(&id) {
            return b;
        }
        let cells = tree.read_brick(key, depth).expect("brick depth checked");
        if self.bricks.is_empty() {
            // A match reads several hundred bricks (768 bytes each): no regrowth copies.
            self.bricks.reserve(INITIAL_BRICKS);
        }
        let b = self.bricks.len() as u32;
        self.bricks.push(Brick {
            log_odds: cells.map(|c| c.unwrap_or(f32::NAN)),
            probability: [f64::NAN; BRICK_CELLS],
        });
        self.index.insert(id, b);
        b
    }

    /// Per-cell reads of the levels above [`MAX_BRICK_LEVEL`].
    fn coarse_probability(&mut self, tree: &OcTree, key: OcTreeKey, level: usize) -> Option<f64> {
        let packed = pack(level, key);
        if let Some(&p) = self.coarse.get(&packed) {
            return p;
        }
        let p = tree
            .search(key, TREE_DEPTH - level as u8)
            .map(|found| probability(f64::from(found.value)));
        self.coarse.insert(packed, p);
        p
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::octree::InsertOptions;
    use rand::{Rng, SeedableRng};

    /// Cached reads equal direct searches at every level, in any order, repeated.
    #[test]
    fn cached_reads_equal_searches() {
        let mut t = OcTree::new(0.05).unwrap();
        let mut r = rand::rngs::StdRng::seed_from_u64(5);
        for _ in 0..10 {
            let cloud: Vec<[f32; 3]> = (0..500)
                .map(|_| std::array::from_fn(|_| r.random_range(-3.0f32..3.0)))
                .collect();
            t.insert_point_cloud(&cloud, [0.0; 3], &InsertOptions::default());
        }
        let mut cache = BrickCache::default();
        for _ in 0..20_000 {
            let key = OcTreeKey(std::array::from_fn(|_| {
                (32768 + r.random_range(-70i32..70)) as u16
            }));
            let level = r.random_range(0..16usize);
            let want = t
                .search(key, TREE_DEPTH - level as u8)
                .map(|f| probability(f64::from(f.value)));
            assert_eq!(
                cache.probability(&t, key, level),
                want,
                "{key:?} level {level}"
            );
        }
    }
}
