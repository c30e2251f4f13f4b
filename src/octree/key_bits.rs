//! Bit tricks behind the keys and the search: [`floor_i64`] (`floor` without libm) and
//! [`child_path`] (every child index of a key's path in one word).

use super::key::OcTreeKey;

/// `x.floor() as i64` without a call or a branch (the baseline x86-64 target has no rounding
/// instruction, so `f64::floor` calls libm, whose branches on the sign of `x` are mispredicted
/// for random points and stall the searches after them). Equal for every non-NaN `x`.
#[inline]
pub(crate) fn floor_i64(x: f64) -> i64 {
    let t = x as i64; // toward zero, saturating
    t.saturating_sub(i64::from(t as f64 > x))
}

/// Every [`compute_child_idx`] of `key`'s root-to-leaf path at once: the child index at depth
/// `d` (1..=16, i.e. `bit = 16 - d`) is `(child_path(key) >> (3 * (16 - d))) & 7`.
#[inline]
pub(crate) fn child_path(key: OcTreeKey) -> u64 {
    // a byte of each axis at a time: SPREAD[b] has bit j of b at bit 3j
    let spread = |k: u16, shift: u32| u64::from(SPREAD[usize::from((k >> shift) as u8)]);
    let byte =
        |shift| spread(key[0], shift) | spread(key[1], shift) << 1 | spread(key[2], shift) << 2;
    byte(8) << 24 | byte(0)
}

/// `SPREAD[b]`: the bits of byte `b` moved to every third bit (bit j to bit 3j).
static SPREAD: [u32; 256] = {
    let mut t = [0u32; 256];
    let mut b = 0;
    while b < 256 {
        let mut j = 0;
        while j < 8 {
            t[b] |= ((b as u32 >> j) & 1) << (3 * j);
            j += 1;
        }
        b += 1;
    }
    t
};

#[cfg(test)]
mod tests {
    use super::*;
    use crate::octree::key::compute_child_idx;
    use rand::{Rng, SeedableRng};

    #[test]
    fn inline_floor_equals_libm_floor() {
        let mut r = rand::rngs::StdRng::seed_from_u64(3);
        let special = [
            0.0,
            -0.5,
            0.5,
            -1.0,
            1.0,
            -1e-300,
            4503599627370495.5,
            -4503599627370495.5,
        ];
        let special = special
            .into_iter()
            .chain([2f64.powi(52), -2f64.powi(60), 1e300, -1e300]);
        let random: Vec<f64> = (0..100_000).map(|_| f64::from_bits(r.random())).collect();
        let scaled: Vec<f64> = (0..100_000).map(|_| r.random_range(-1e6..1e6)).collect();
        for x in special.chain(random).chain(scaled).filter(|x| !x.is_nan()) {
            assert_eq!(floor_i64(x), x.floor() as i64, "{x:e}");
        }
        assert_eq!(floor_i64(f64::NEG_INFINITY), i64::MIN);
    }

    /// Unchecked keys wrap like OctoMap's x86-64 build: INT_MIN (NaN, overflow) → 32768.
    #[test]
    fn child_path_holds_every_child_index() {
        let keys = [[0, 0, 0], [65535; 3], [32768, 1, 40000], [12345, 54321, 7]];
        for k in keys.map(OcTreeKey) {
            let p = child_path(k);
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
