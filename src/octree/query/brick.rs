//! Reading 4×4×4 nodes at once: the 64 nodes of one depth under their common ancestor two levels
//! up, each exactly what [`OcTree::search`] returns for it. Readers that sample many nearby
//! cells (the matcher's interpolation, docs/design.md §5.2) fetch a brick with one walk and two
//! block reads instead of 64 walks from the root.
//!
//! Entry points: [`OcTree::read_brick`], [`brick_index`], [`BRICK_CELLS`].

use crate::octree::key::OcTreeKey;
use crate::octree::storage::{ABSENT, NONE};
use crate::octree::tree::OcTree;

/// Nodes in one brick (4 per axis).
pub const BRICK_CELLS: usize = 64;

/// The slot of the node at `depth` holding `key` in its brick: `x | y << 2 | z << 4` of the
/// node's position (0…3 per axis) inside the brick.
#[inline]
pub fn brick_index(key: OcTreeKey, depth: u8) -> usize {
    let shift = 16 - u32::from(depth);
    let local = |k: u16| (usize::from(k) >> shift) & 3;
    local(key[0]) | local(key[1]) << 2 | local(key[2]) << 4
}

/// The slot in a brick of grandchild `g` of child `c` of the brick's ancestor (OctoMap child
/// index: bit 0 = x, bit 1 = y, bit 2 = z).
fn slot_of(c: usize, g: usize) -> usize {
    let axis = |a: usize| ((c >> a) & 1) << 1 | ((g >> a) & 1);
    axis(0) | axis(1) << 2 | axis(2) << 4
}

impl OcTree {
    /// The log-odds of the 64 nodes at `depth` (3…16) that share `key`'s ancestor at
    /// `depth − 2`, slot [`brick_index`] of each: what `search(k, depth)` returns for a key `k`
    /// of that node (a pruned ancestor's value where the tree stops early), `None` for
    /// unknown space. `None` for the whole brick when `depth` is outside 3…16.
    pub fn read_brick(&self, key: OcTreeKey, depth: u8) -> Option<[Option<f32>; BRICK_CELLS]> {
        if !(3..=16).contains(&depth) {
            return None;
        }
        let mut out = [None; BRICK_CELLS];
        let Some(top) = self.search_node(key, depth - 2) else {
            return Some(out);
        };
        let st = &self.store;
        let block = st.children(top);
        if block == NONE {
            return Some([Some(st.value(top)); BRICK_CELLS]);
        }
        // `top` is at depth ≤ 14, so its children are inner nodes: their block is read once.
        let children = &st.inner[block as usize];
        for c in 0..8 {
            let code = children.child[c];
            if code == ABSENT {
                continue;
            }
            if code == NONE {
                for g in 0..8 {
                    out[slot_of(c, g)] = Some(children.value[c]);
                }
            } else if depth == 16 {
                let leaves = &st.leaf[code as usize];
                for g in 0..8 {
                    out[slot_of(c, g)] = (leaves.mask & (1 << g) != 0).then_some(leaves.value[g]);
                }
            } else {
                let grand = &st.inner[code as usize];
                for g in 0..8 {
                    out[slot_of(c, g)] = (grand.child[g] != ABSENT).then_some(grand.value[g]);
                }
            }
        }
        Some(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::octree::InsertOptions;
    use rand::{Rng, SeedableRng};

    /// Every brick of every readable depth equals 64 searches, on a tree with pruned regions,
    /// unknown gaps and inner nodes.
    #[test]
    fn brick_equals_searches() {
        let mut t = OcTree::new(0.1).unwrap();
        let mut r = rand::rngs::StdRng::seed_from_u64(3);
        for _ in 0..20 {
            let cloud: Vec<[f32; 3]> = (0..300)
                .map(|_| std::array::from_fn(|_| r.random_range(-2.0f32..2.0)))
                .collect();
            t.insert_point_cloud(&cloud, [0.0, 0.0, 0.1], &InsertOptions::default());
        }
        // a solid pruned block
        for x in 0..8 {
            for y in 0..8 {
                for z in 0..8 {
                    let p = [3.0 + 0.1 * x as f32, 0.1 * y as f32, 0.1 * z as f32];
                    for _ in 0..3 {
                        t.integrate_point(p, true, false).unwrap();
                    }
                }
            }
        }
        for _ in 0..400 {
            let key = OcTreeKey(std::array::from_fn(|_| {
                (32768 + r.random_range(-48i32..48)) as u16
            }));
            for depth in 3..=16u8 {
                let brick = t.read_brick(key, depth).unwrap();
                let shift = 16 - u32::from(depth);
                let base = key.0.map(|k| (k >> (shift + 2)) << (shift + 2));
                for (i, got) in brick.iter().enumerate() {
                    let k = OcTreeKey(std::array::from_fn(|a| {
                        base[a] + ((((i >> (2 * a)) & 3) as u16) << shift)
                    }));
                    assert_eq!(brick_index(k, depth), i);
                    let want = t.search(k, depth).map(|f| f.value);
                    assert_eq!(*got, want, "key {k:?} depth {depth}");
                }
            }
        }
        assert!(t.read_brick(OcTreeKey([0; 3]), 2).is_none());
    }
}
