//! Ray traversal: OctoMap's `computeRayKeys` (3-D DDA of Amanatides & Woo, with OctoMap's exact
//! f32/f64 mix, tie rule, exclusive end cell and overshoot guard) and `castRay` (spec §5).
//!
//! Entry points: [`OcTree::compute_ray_keys`], [`OcTree::cast_ray`], [`RayCast`].

use super::key::{KeySpace, OcTreeKey, Point3f};
use super::search::PathCache;
use super::tree::OcTree;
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

/// DDA state for one axis set.
struct Dda {
    step: [i32; 3],
    t_max: [f64; 3],
    t_delta: [f64; 3],
}

impl Dda {
    /// `half_cell_f32`: computeRayKeys rounds the half-cell offset to f32, castRay does not.
    fn new(
        keys: &KeySpace,
        origin: Point3f,
        dir: Point3f,
        start: OcTreeKey,
        half_cell_f32: bool,
    ) -> Self {
        let res = keys.resolution();
        let mut d = Dda {
            step: [0; 3],
            t_max: [f64::MAX; 3],
            t_delta: [f64::MAX; 3],
        };
        for i in 0..3 {
            d.step[i] = if dir[i] > 0.0 {
                1
            } else if dir[i] < 0.0 {
                -1
            } else {
                0
            };
            if d.step[i] != 0 {
                let half = f64::from(d.step[i]) * res * 0.5;
                let half = if half_cell_f32 {
                    f64::from(half as f32)
                } else {
                    half
                };
                let border = keys.key_to_coord(start[i]) + half;
                d.t_max[i] = (border - f64::from(origin[i])) / f64::from(dir[i]);
                d.t_delta[i] = res / f64::from(dir[i].abs());
            }
        }
        d
    }

    /// OctoMap's argmin with ties going to the higher axis.
    #[inline]
    fn next_dim(&self) -> usize {
        next_dim(&self.t_max)
    }
}

/// f32 `a - b` per component.
#[inline]
pub(crate) fn sub(a: Point3f, b: Point3f) -> Point3f {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// OctoMap `Vector3::norm()`: squares summed in f32 (left to right), sqrt in f64.
#[inline]
pub(crate) fn norm(v: Point3f) -> f64 {
    f64::from(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

/// OctoMap `Vector3::normalized()`: divide by `(f32) norm()` when the norm is > 0.
#[inline]
pub(crate) fn normalized(v: Point3f) -> Point3f {
    let len = norm(v);
    if len > 0.0 {
        let l = len as f32;
        [v[0] / l, v[1] / l, v[2] / l]
    } else {
        v
    }
}

impl OcTree {
    /// OctoMap `computeRayKeys(origin, end)`: the keys of every cell the segment traverses,
    /// origin cell included, end cell excluded, appended to `ray` after clearing it. Same cell →
    /// empty ray.
    ///
    /// # Errors
    /// An endpoint that is non-finite or outside the map (`ray` is left empty).
    pub fn compute_ray_keys(
        &self,
        origin: Point3f,
        end: Point3f,
        ray: &mut Vec<OcTreeKey>,
    ) -> Result<()> {
        ray.clear();
        let ko = self.keys.point_to_key_checked(origin)?;
        let ke = self.keys.point_to_key_checked(end)?;
        trace_ray(&self.keys, origin, end, ko, ke, |k| ray.push(k));
        Ok(())
    }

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
        let dir = normalized(direction);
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

/// computeRayKeys' loop on already checked keys; calls `emit` for each key of the ray.
pub(crate) fn trace_ray(
    keys: &KeySpace,
    origin: Point3f,
    end: Point3f,
    ko: OcTreeKey,
    ke: OcTreeKey,
    mut emit: impl FnMut(OcTreeKey),
) {
    if let Some(mut walk) = RayWalk::start(keys, origin, end, ko, ke) {
        emit(ko);
        walk.run(emit);
    }
}

/// computeRayKeys' DDA state between two steps, so that a specialised tracer (the scan key sets'
/// brick walk) can run the same arithmetic itself and hand the rest of a ray back to [`RayWalk::run`].
#[derive(Clone, Copy, Debug)]
pub(crate) struct RayWalk {
    /// Sign of the direction per axis (0, ±1).
    pub step: [i32; 3],
    /// Ray parameter of the next cell border per axis (f64::MAX for a zero component).
    pub t_max: [f64; 3],
    /// Parameter advance per cell per axis.
    pub t_delta: [f64; 3],
    /// The current cell.
    pub cur: OcTreeKey,
    /// The end point's cell (never emitted).
    pub end: OcTreeKey,
    /// Segment length, f32 as in OctoMap, widened for the f64 comparison.
    pub length: f64,
}

impl RayWalk {
    /// computeRayKeys' setup; `None` when both ends share a cell (an empty ray).
    pub fn start(
        keys: &KeySpace,
        origin: Point3f,
        end: Point3f,
        ko: OcTreeKey,
        ke: OcTreeKey,
    ) -> Option<Self> {
        if ko == ke {
            return None;
        }
        let v = sub(end, origin);
        let length = norm(v) as f32;
        let dir = [v[0] / length, v[1] / length, v[2] / length];
        let dda = Dda::new(keys, origin, dir, ko, true);
        Some(RayWalk {
            step: dda.step,
            t_max: dda.t_max,
            t_delta: dda.t_delta,
            cur: ko,
            end: ke,
            length: f64::from(length),
        })
    }

    /// The rest of the ray: steps, emitting every cell up to the end cell (excluded) or the
    /// overshoot guard (the smallest border parameter beyond the length).
    pub fn run(&mut self, mut emit: impl FnMut(OcTreeKey)) {
        loop {
            let dim = self.next_dim();
            self.cur[dim] = self.cur[dim].wrapping_add(self.step[dim] as u16);
            self.t_max[dim] += self.t_delta[dim];
            if !self.emit_unless_done(&mut emit) {
                return;
            }
        }
    }

    /// The second half of a step, for a tracer that has just stepped `cur` and `t_max` itself:
    /// the termination tests and `emit`, then [`RayWalk::run`].
    pub fn resume_after_step(&mut self, mut emit: impl FnMut(OcTreeKey)) {
        if self.emit_unless_done(&mut emit) {
            self.run(emit);
        }
    }

    /// computeRayKeys' two stops (end cell reached, or every border beyond the length), else
    /// `emit(cur)`; false when the ray is done.
    #[inline]
    fn emit_unless_done(&self, emit: &mut impl FnMut(OcTreeKey)) -> bool {
        let t = &self.t_max;
        if self.cur == self.end || t[0].min(t[1]).min(t[2]) > self.length {
            return false;
        }
        emit(self.cur);
        true
    }

    /// OctoMap's argmin with ties going to the higher axis.
    #[inline]
    fn next_dim(&self) -> usize {
        next_dim(&self.t_max)
    }
}

/// OctoMap's argmin of the three border parameters, ties going to the higher axis.
#[inline]
pub(crate) fn next_dim(t: &[f64; 3]) -> usize {
    if t[0] < t[1] {
        if t[0] < t[2] {
            0
        } else {
            2
        }
    } else if t[1] < t[2] {
        1
    } else {
        2
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rel(keys: &[OcTreeKey]) -> Vec<[i32; 3]> {
        keys.iter()
            .map(|k| std::array::from_fn(|i| i32::from(k[i]) - 32768))
            .collect()
    }

    #[test]
    fn spec_ray_vectors() {
        let t = OcTree::new(0.1).unwrap();
        let mut ray = Vec::new();
        t.compute_ray_keys([0.05, 0.05, 0.05], [0.55, 0.25, 0.05], &mut ray)
            .unwrap();
        assert_eq!(
            rel(&ray),
            [
                [0, 0, 0],
                [1, 0, 0],
                [1, 1, 0],
                [2, 1, 0],
                [3, 1, 0],
                [4, 1, 0],
                [4, 2, 0]
            ]
        );
        t.compute_ray_keys([0.0, 0.0, 0.0], [0.3, 0.3, 0.0], &mut ray)
            .unwrap();
        assert_eq!(
            rel(&ray),
            [
                [0, 0, 0],
                [0, 1, 0],
                [1, 1, 0],
                [1, 2, 0],
                [2, 2, 0],
                [2, 3, 0]
            ]
        );
        t.compute_ray_keys([0.55, -0.25, 0.12], [-0.31, 0.44, -0.2], &mut ray)
            .unwrap();
        let expect = [
            [5, -3, 1],
            [4, -3, 1],
            [4, -3, 0],
            [4, -2, 0],
            [3, -2, 0],
            [3, -1, 0],
            [2, -1, 0],
            [2, 0, 0],
            [2, 0, -1],
            [1, 0, -1],
            [1, 1, -1],
            [0, 1, -1],
            [-1, 1, -1],
            [-1, 2, -1],
            [-1, 2, -2],
            [-2, 2, -2],
            [-2, 3, -2],
            [-3, 3, -2],
            [-3, 4, -2],
        ];
        assert_eq!(rel(&ray), expect);
        assert!(t
            .compute_ray_keys([f32::NAN, 0.0, 0.0], [1.0, 0.0, 0.0], &mut ray)
            .is_err());
        assert!(ray.is_empty());
        assert!(t
            .compute_ray_keys([0.0; 3], [1e6, 0.0, 0.0], &mut ray)
            .is_err());
    }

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
