//! OctoMap's `castRay`: walks cell by cell from the origin until an occupied cell, unknown
//! space, the range limit or the map border (docs/octomap-compat.md §6.2).
//!
//! Entry points: [`OcTree::cast_ray`], [`RayCast`], [`RayStop`].

use super::walk::Dda;
use crate::octree::octomath::{Point3f, Vector3};
use crate::octree::query::PathCache;
use crate::octree::tree::OcTree;
use crate::{Error, Result};

/// Why [`OcTree::cast_ray`] stopped.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RayStop {
    /// An occupied cell was reached (`hit == true`).
    Occupied,
    /// An unknown cell was reached while `ignore_unknown` was false.
    Unknown,
    /// The next cell center lies beyond `max_range`.
    MaxRange,
    /// The ray reached the border of the addressable map.
    MapBorder,
}

/// Result of [`OcTree::cast_ray`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RayCast {
    /// OctoMap's return value: true iff an occupied cell was hit.
    pub hit: bool,
    /// OctoMap's `end`: center (f32) of the cell where the ray stopped.
    pub end: Point3f,
    /// Why the ray stopped.
    pub stop: RayStop,
}

impl OcTree {
    /// OctoMap `castRay(origin, direction, end, ignoreUnknown, maxRange)`: walks cell by cell
    /// from the origin's cell until an occupied cell (hit), unknown space (unless
    /// `ignore_unknown`), `max_range` (m; ≤ 0 = unlimited) or the map border.
    ///
    /// # Errors
    /// Non-finite/out-of-bounds origin, non-finite or zero direction.
    pub fn cast_ray(
        &self,
        origin: Point3f,
        direction: Point3f,
        ignore_unknown: bool,
        max_range: f64,
    ) -> Result<RayCast> {
        let mut key = self.keys.point_to_key_checked(origin)?;
        if direction.iter().any(|c| !c.is_finite()) {
            return Err(Error::NonFinite(format!("castRay direction {direction:?}")));
        }
        let here = |key| RayCast {
            hit: false,
            end: self.keys.key_to_point(key),
            stop: RayStop::Unknown,
        };
        match self.search(key, 0) {
            Some(n) if self.params.is_occupied(n.value) => {
                return Ok(RayCast {
                    hit: true,
                    stop: RayStop::Occupied,
                    ..here(key)
                });
            }
            None if !ignore_unknown => return Ok(here(key)),
            _ => {}
        }
        let dir = direction.normalized();
        let mut dda = Dda::new(&self.keys, origin, dir, key, false);
        if dda.step == [0; 3] {
            return Err(Error::invalid("castRay direction is (0, 0, 0)"));
        }
        let limited = max_range > 0.0;
        let max_range_sq = max_range * max_range;
        let mut cache = PathCache::new();
        loop {
            let dim = dda.next_dim();
            let s = dda.step[dim];
            if (s < 0 && key[dim] == 0) || (s > 0 && key[dim] == 65535) {
                return Ok(RayCast {
                    stop: RayStop::MapBorder,
                    ..here(key)
                });
            }
            key[dim] = key[dim].wrapping_add(s as u16);
            dda.t_max[dim] += dda.t_delta[dim];
            if limited && dist_sq(self.keys.key_to_point(key), origin) > max_range_sq {
                return Ok(RayCast {
                    stop: RayStop::MaxRange,
                    ..here(key)
                });
            }
            match self.search_cached(key, &mut cache) {
                Some(n) if self.params.is_occupied(self.store.value(n)) => {
                    return Ok(RayCast {
                        hit: true,
                        stop: RayStop::Occupied,
                        ..here(key)
                    });
                }
                None if !ignore_unknown => return Ok(here(key)),
                _ => {}
            }
        }
    }
}

/// castRay's distance test: f32 differences squared in f32, summed in f64.
fn dist_sq(a: Point3f, b: Point3f) -> f64 {
    (0..3)
        .map(|j| f64::from((a[j] - b[j]) * (a[j] - b[j])))
        .fold(0.0, |acc, x| acc + x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spec_cast_ray_example() {
        let mut t = OcTree::new(0.1).unwrap();
        for x in 0..9 {
            t.integrate_point([x as f32 * 0.1 + 0.05, 0.05, 0.05], false, false)
                .unwrap();
        }
        t.integrate_point([0.95, 0.05, 0.05], true, false).unwrap();
        let o = [0.05, 0.05, 0.05];
        let r = t.cast_ray(o, [1.0, 0.0, 0.0], false, -1.0).unwrap();
        assert!(r.hit);
        assert_eq!(r.end, [0.95, 0.05, 0.05]);
        let r = t.cast_ray(o, [1.0, 0.0, 0.0], false, 0.5).unwrap();
        assert_eq!(
            (r.hit, r.stop, r.end),
            (false, RayStop::MaxRange, [0.65, 0.05, 0.05])
        );
        let r = t.cast_ray(o, [0.0, 1.0, 0.0], false, -1.0).unwrap();
        assert_eq!(
            (r.hit, r.stop, r.end),
            (false, RayStop::Unknown, [0.05, 0.15, 0.05])
        );
        assert!(t.cast_ray(o, [0.0; 3], true, -1.0).is_err());
        assert!(t.cast_ray(o, [f32::NAN, 0.0, 0.0], true, -1.0).is_err());
    }
}
