//! [`KeySpace`]: the resolution-dependent conversion between metric coordinates and keys,
//! checked and unchecked, at depth 16 and at any depth (OctoMap 1.9.7 `OcTreeBaseImpl`;
//! docs/octomap-compat.md §2, eqs. (1)–(3)).
//!
//! Entry points: [`KeySpace`] (`coord_to_key_checked`, `point_to_key_checked`, `coord_to_key`,
//! `key_to_coord`, `key_to_coord_at_depth`, `key_to_point`, …).

use super::tree_key::{OcTreeKey, TREE_MAX_VAL};
use crate::error::{Error, Result};
use crate::math::floor_i64;
use crate::octree::octomath::Point3f;

/// The resolution-dependent key arithmetic of one tree (`resolution`, `resolution_factor`,
/// `sizeLookupTable`), all in f64 exactly as OctoMap computes them.
#[derive(Debug, Clone, PartialEq)]
pub struct KeySpace {
    resolution: f64,
    resolution_factor: f64,
    size_lookup: [f64; 17],
}

impl KeySpace {
    /// Key arithmetic for cells of edge `resolution` (m).
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] if `resolution` is not finite and > 0.
    pub fn new(resolution: f64) -> Result<Self> {
        if !(resolution.is_finite() && resolution > 0.0) {
            return Err(Error::invalid(format!(
                "resolution must be finite and > 0, got {resolution}"
            )));
        }
        let mut size_lookup = [0.0; 17];
        for (d, s) in size_lookup.iter_mut().enumerate() {
            *s = resolution * (1u32 << (16 - d)) as f64;
        }
        Ok(KeySpace {
            resolution,
            resolution_factor: 1.0 / resolution,
            size_lookup,
        })
    }

    /// Edge of a depth-16 cell (m).
    pub fn resolution(&self) -> f64 {
        self.resolution
    }

    /// Edge of a node at `depth` (0 = root … 16 = leaf), `sizeLookupTable[depth]` (m).
    pub fn node_size(&self, depth: u8) -> f64 {
        self.size_lookup[depth.min(16) as usize]
    }

    /// `floor(c / res)` as OctoMap computes it (multiplication by `1/res` in f64), widened to i64
    /// so that huge values cannot wrap. NaN stays NaN-derived garbage: callers check finiteness.
    #[inline]
    fn cell_index(&self, c: f64) -> i64 {
        floor_i64(self.resolution_factor * c)
    }

    /// `coordToKeyChecked(double)`: the key of coordinate `c` (m) on one axis.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for NaN/inf, [`Error::OutOfBounds`] outside `[-32768·res, 32768·res)`.
    #[inline]
    pub fn coord_to_key_checked(&self, c: f64) -> Result<u16> {
        if !c.is_finite() {
            return Err(Error::NonFinite(format!("coordinate {c}")));
        }
        let s = self.cell_index(c).saturating_add(TREE_MAX_VAL as i64);
        if (0..65536).contains(&s) {
            Ok(s as u16)
        } else {
            Err(Error::OutOfBounds(format!(
                "coordinate {c} m at resolution {}",
                self.resolution
            )))
        }
    }

    /// Whether `coord_to_key_checked(c)` succeeds, without making the key or the error:
    /// `floor(c / res) ∈ [−32768, 32767]` exactly when `c / res ∈ [−32768, 32768)` (NaN and
    /// infinities fail the range test).
    #[inline]
    pub fn contains_coord(&self, c: f64) -> bool {
        let limit = f64::from(TREE_MAX_VAL);
        (-limit..limit).contains(&(self.resolution_factor * c))
    }

    /// `coordToKeyChecked(point3d)`: checks x, y, z in that order.
    ///
    /// # Errors
    /// As [`KeySpace::coord_to_key_checked`] for the first failing axis.
    #[inline]
    pub fn point_to_key_checked(&self, p: Point3f) -> Result<OcTreeKey> {
        Ok(OcTreeKey([
            self.coord_to_key_checked(p[0] as f64)?,
            self.coord_to_key_checked(p[1] as f64)?,
            self.coord_to_key_checked(p[2] as f64)?,
        ]))
    }

    /// `coordToKey(double)` (unchecked): wraps to 16 bits like OctoMap's. Non-finite input gives
    /// the key OctoMap's x86-64 build gives (`(int)NaN == INT_MIN` → 32768 after wrapping).
    pub fn coord_to_key(&self, c: f64) -> u16 {
        self.cpp_int_floor(c).wrapping_add(TREE_MAX_VAL as i32) as u16
    }

    /// `coordToKey(point3d)` (unchecked, wrapping).
    pub fn point_to_key(&self, p: Point3f) -> OcTreeKey {
        OcTreeKey([
            self.coord_to_key(p[0] as f64),
            self.coord_to_key(p[1] as f64),
            self.coord_to_key(p[2] as f64),
        ])
    }

    /// `(int)floor(rf * c)` with x86-64's cvttsd2si semantics (INT_MIN for NaN and overflow).
    fn cpp_int_floor(&self, c: f64) -> i32 {
        // floor(x) is out of i32's range exactly when x is (NaN is in no range)
        let x = self.resolution_factor * c;
        if !(-2147483648.0..2147483648.0).contains(&x) {
            i32::MIN
        } else {
            floor_i64(x) as i32
        }
    }

    /// `coordToKey(double, depth)`: the center key of the depth-`depth` node containing `c`.
    pub fn coord_to_key_at_depth(&self, c: f64, depth: u8) -> u16 {
        let kv = self.cpp_int_floor(c);
        if depth >= 16 {
            return kv.wrapping_add(TREE_MAX_VAL as i32) as u16;
        }
        let diff = 16 - depth as u32;
        let centered = ((kv >> diff) << diff).wrapping_add(1 << (diff - 1));
        centered.wrapping_add(TREE_MAX_VAL as i32) as u16
    }

    /// `keyToCoord(key)`: center of the depth-16 cell `key` on one axis (m, f64).
    pub fn key_to_coord(&self, key: u16) -> f64 {
        ((key as i32 - TREE_MAX_VAL as i32) as f64 + 0.5) * self.resolution
    }

    /// `keyToCoord(key, depth)`: center of the depth-`depth` node with (center) key `key`.
    pub fn key_to_coord_at_depth(&self, key: u16, depth: u8) -> f64 {
        match depth {
            0 => 0.0,
            d if d >= 16 => self.key_to_coord(key),
            d => {
                // OctoMap's floor((key - 32768) / 2^(16-d)): the quotient is exact in f64, so
                // its floor is the arithmetic shift (and no libm call)
                let cell = (i32::from(key) - TREE_MAX_VAL as i32) >> (16 - u32::from(d));
                (f64::from(cell) + 0.5) * self.size_lookup[d as usize]
            }
        }
    }

    /// Center of the depth-16 cell `key` as an f32 point (`keyToCoord(OcTreeKey)`).
    pub fn key_to_point(&self, key: OcTreeKey) -> Point3f {
        [
            self.key_to_coord(key[0]) as f32,
            self.key_to_coord(key[1]) as f32,
            self.key_to_coord(key[2]) as f32,
        ]
    }

    /// Center of the node at `depth` with center key `key`, as an f32 point.
    pub fn key_to_point_at_depth(&self, key: OcTreeKey, depth: u8) -> Point3f {
        [
            self.key_to_coord_at_depth(key[0], depth) as f32,
            self.key_to_coord_at_depth(key[1], depth) as f32,
            self.key_to_coord_at_depth(key[2], depth) as f32,
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::octree::key::adjust_key_at_depth;

    /// `contains_coord` agrees with `coord_to_key_checked` at the edges of the key range, on
    /// huge, non-finite and random coordinates.
    #[test]
    fn contains_coord_equals_checked_conversion() {
        use rand::{Rng, SeedableRng};
        let mut r = rand::rngs::StdRng::seed_from_u64(9);
        for res in [0.05, 0.1, 0.3, 1.0 / 3.0] {
            let ks = KeySpace::new(res).unwrap();
            let edge = 32768.0 * res;
            let mut coords = vec![0.0, -0.0, edge, -edge, 1e300, -1e300, f64::NAN];
            coords.extend([f64::INFINITY, f64::NEG_INFINITY]);
            for e in [edge, -edge] {
                // The neighbouring f64s on both sides of the edge.
                let bits = e.to_bits();
                coords.extend((1..4).flat_map(|k| [bits + k, bits - k].map(f64::from_bits)));
            }
            coords.extend((0..20_000).map(|_| r.random_range(-1.2 * edge..1.2 * edge)));
            for c in coords {
                assert_eq!(
                    ks.contains_coord(c),
                    ks.coord_to_key_checked(c).is_ok(),
                    "{c:e} at {res}"
                );
            }
        }
    }

    #[test]
    fn spec_examples_at_0_1() {
        let ks = KeySpace::new(0.1).unwrap();
        let k = |c: f32| ks.coord_to_key_checked(c as f64).ok();
        assert_eq!(k(0.0), Some(32768));
        assert_eq!(k(-0.0), Some(32768));
        assert_eq!(k(-1e-7), Some(32767));
        assert_eq!(k(0.3), Some(32771));
        assert_eq!(k(0.7), Some(32774));
        assert_eq!(k(-0.1), Some(32766));
        assert_eq!(k(3276.7), Some(65534));
        assert_eq!(k(-3276.8), None);
        assert!(ks.coord_to_key_checked(f64::NAN).is_err());
        assert!(ks.coord_to_key_checked(f64::INFINITY).is_err());
    }

    #[test]
    fn spec_examples_at_0_05() {
        let ks = KeySpace::new(0.05).unwrap();
        let k = |c: f32| ks.coord_to_key_checked(c as f64).unwrap();
        assert_eq!(
            [k(0.05), k(0.15), k(0.35), k(-0.05)],
            [32769, 32771, 32774, 32766]
        );
        assert_eq!(ks.key_to_coord(32768), 0.025);
    }

    #[test]
    fn bad_resolutions_are_errors() {
        for r in [0.0, -0.1, f64::NAN, f64::INFINITY] {
            assert!(KeySpace::new(r).is_err());
        }
    }

    #[test]
    fn unchecked_keys_of_bad_coordinates() {
        let ks = KeySpace::new(0.1).unwrap();
        for c in [
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            1e300,
            -1e300,
            214748364.8,
        ] {
            assert_eq!(ks.coord_to_key(c), 32768, "{c}");
        }
        assert_eq!(ks.coord_to_key(-214748364.8), 32768);
        assert_eq!(ks.coord_to_key(-0.05), 32767);
        assert_eq!(ks.coord_to_key(3276.75), 65535);
        assert_eq!(ks.coord_to_key(3276.85), 0);
    }

    #[test]
    fn key_to_coord_at_depth_is_octomaps_formula() {
        let ks = KeySpace::new(0.05).unwrap();
        for key in (0..=u16::MAX).step_by(7).chain([0, 32767, 32768, 65535]) {
            for d in 1..16u8 {
                let cells = f64::from(1u32 << (16 - d));
                let c = (((f64::from(key) - 32768.0) / cells).floor() + 0.5) * ks.node_size(d);
                assert_eq!(ks.key_to_coord_at_depth(key, d).to_bits(), c.to_bits());
            }
        }
    }

    #[test]
    fn depth_keys_match_adjust() {
        let ks = KeySpace::new(0.1).unwrap();
        for c in [-3.7f64, -0.05, 0.0, 0.04, 12.3] {
            let k = ks.coord_to_key_checked(c).unwrap();
            for d in 1..=16u8 {
                let a = adjust_key_at_depth(OcTreeKey([k; 3]), d)[0];
                assert_eq!(ks.coord_to_key_at_depth(c, d), a, "c={c} d={d}");
            }
        }
    }
}
