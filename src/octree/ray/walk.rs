//! OctoMap's `computeRayKeys`: the 3-D DDA of Amanatides & Woo with OctoMap's exact f32/f64
//! mix, tie rule, exclusive end cell and overshoot guard (docs/octomap-compat.md §6.1, eq. (5)),
//! as a method, as a loop over checked keys, and as a resumable walk for specialised tracers.
//!
//! Entry points: [`OcTree::compute_ray_keys`], [`trace_ray`], [`RayWalk`] (`start`, `run`,
//! `resume_after_step`); [`Dda`], the setup `castRay` shares.

use crate::octree::key::{KeySpace, OcTreeKey};
use crate::octree::octomath::{Point3f, Vector3};
use crate::octree::tree::OcTree;
use crate::Result;

/// DDA state for one axis set.
pub(super) struct Dda {
    pub step: [i32; 3],
    pub t_max: [f64; 3],
    pub t_delta: [f64; 3],
}

impl Dda {
    /// `half_cell_f32`: computeRayKeys rounds the half-cell offset to f32, castRay does not.
    pub fn new(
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
    pub fn next_dim(&self) -> usize {
        next_dim(&self.t_max)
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

/// The most steps of one ray: each of the three axes crosses at most the 2¹⁶ keys of the key
/// space once.
pub(crate) const MAX_RAY_STEPS: usize = 3 << 16;

/// computeRayKeys' DDA state between two steps, so that a specialised tracer (the scan key sets'
/// brick walk) can run the same arithmetic itself and hand the rest of a ray back to
/// [`RayWalk::run`].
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
        let v = end.sub(origin);
        let length = v.norm() as f32;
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
    ///
    /// At most [`MAX_RAY_STEPS`] steps: a ray between two keys of the 2¹⁶-cell key space
    /// changes one axis by one cell per step, monotonically, so no ray needs more; only
    /// arithmetic that degenerated (NaN border parameters, e.g. from a resolution of 1e151 m
    /// in f32 coordinates) would walk on, forever, where OctoMap's loop would grow its key ray
    /// until memory runs out.
    pub fn run(&mut self, mut emit: impl FnMut(OcTreeKey)) {
        for _ in 0..MAX_RAY_STEPS {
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
}
