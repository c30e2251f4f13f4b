//! computeRayKeys' DDA fused with the scan key sets' bitmap: the free cells of one ray go
//! straight into [`ScanKeySets`] without a key per cell.
//!
//! The generic path ([`RayWalk::run`] + [`ScanKeySets::insert_free_unless_occupied`]) keeps the
//! key in an array indexed by the stepped axis and finds the brick of every cell by three
//! subtractions, shifts and multiplications. Here every axis has its own copy of the step, so
//! the key and the border parameters stay in registers, and the brick index moves with the key:
//! it changes only when the stepped coordinate crosses a multiple of 4, and only then is the box
//! checked. A ray that leaves the box is handed back to the generic path at that step, so every
//! cell still gets exactly the generic treatment. The arithmetic (f64 border parameters, f32
//! length, ties to the higher axis, both stops) is computeRayKeys' own, operation for operation.
//!
//! Entry point: [`ScanKeySets::trace_free`].

use super::keyset::{brick_bit, ScanKeySets};
use crate::octree::key::OcTreeKey;
use crate::octree::ray::RayWalk;

/// What one step of the walk decided.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Flow {
    /// The cell was recorded; go on.
    Next,
    /// The ray is done (end cell reached or every border beyond the length).
    Done,
    /// The step left the box: the generic path takes over after this step.
    Left,
}

/// The walk's registers: border parameters and the current cell per axis, its brick.
struct Walk {
    t: [f64; 3],
    cur: [u32; 3],
    brick: usize,
}

/// Per-ray constants of the walk.
struct Ray {
    step: [u32; 3],
    t_delta: [f64; 3],
    end: [u32; 3],
    length: f64,
    /// Low two bits of a coordinate right after it entered a new brick (0 going up, 3 down).
    entry: [u32; 3],
    /// Brick index change when the axis enters a new brick (wrapping).
    brick_step: [usize; 3],
}

impl ScanKeySets {
    /// Records the free cells of `walk` after its first cell (computeRayKeys from the second
    /// cell on), exactly as `walk.run(|k| insert_free_unless_occupied(k))` would.
    pub fn trace_free(&mut self, mut walk: RayWalk) {
        let Some(brick) = self.locate(walk.cur).filter(|_| fast_walk_is_exact(&walk)) else {
            walk.run(|k| {
                self.insert_free_unless_occupied(k);
            });
            return;
        };
        let sign = |i: usize| walk.step[i] < 0;
        let stride = [1, self.bricks[0], self.bricks[0] * self.bricks[1]].map(|s| s as usize);
        let ray = Ray {
            step: walk.step.map(|s| s as u32),
            t_delta: walk.t_delta,
            end: walk.end.0.map(u32::from),
            length: walk.length,
            entry: std::array::from_fn(|i| if sign(i) { 3 } else { 0 }),
            brick_step: std::array::from_fn(|i| {
                if sign(i) {
                    stride[i].wrapping_neg()
                } else {
                    stride[i]
                }
            }),
        };
        let mut w = Walk {
            t: walk.t_max,
            cur: walk.cur.0.map(u32::from),
            brick,
        };
        loop {
            let flow = if w.t[0] < w.t[1] {
                if w.t[0] < w.t[2] {
                    self.advance::<0>(&mut w, &ray)
                } else {
                    self.advance::<2>(&mut w, &ray)
                }
            } else if w.t[1] < w.t[2] {
                self.advance::<1>(&mut w, &ray)
            } else {
                self.advance::<2>(&mut w, &ray)
            };
            match flow {
                Flow::Next => {}
                Flow::Done => return,
                Flow::Left => {
                    walk.t_max = w.t;
                    walk.cur = OcTreeKey(w.cur.map(|c| c as u16));
                    walk.resume_after_step(|k| {
                        self.insert_free_unless_occupied(k);
                    });
                    return;
                }
            }
        }
    }

    /// One DDA step along axis `A`, then the two stops and the free insertion of the new cell.
    #[inline(always)]
    fn advance<const A: usize>(&mut self, w: &mut Walk, ray: &Ray) -> Flow {
        debug_assert!(
            ray.step[A] != 0,
            "a zero-direction axis is never the argmin here"
        );
        w.cur[A] = w.cur[A].wrapping_add(ray.step[A]);
        w.t[A] += ray.t_delta[A];
        if w.cur[A] & 3 == ray.entry[A] {
            w.brick = w.brick.wrapping_add(ray.brick_step[A]);
            let b = w.cur[A].wrapping_sub(self.lo[A]) >> 2;
            if u64::from(b) >= self.bricks[A] {
                return Flow::Left;
            }
        }
        // Only the stepped axis changed, so the end cell can only just have been reached along
        // it, and the smallest border can only just have passed the length through it.
        if w.cur[A] == ray.end[A] && w.cur == ray.end {
            return Flow::Done;
        }
        if w.t[A] > ray.length && w.t.iter().all(|&t| t > ray.length) {
            return Flow::Done;
        }
        let m = brick_bit(w.cur[0], w.cur[1], w.cur[2]);
        self.mark_free(w.brick, m, OcTreeKey(w.cur.map(|c| c as u16)));
        Flow::Next
    }
}

/// True when the fused walk provably takes computeRayKeys' steps: finite length, no NaN among
/// the border parameters, and a zero-direction axis (parameter f64::MAX) can never be the argmin
/// before the overshoot guard stops the ray (some axis moves and starts below f64::MAX).
fn fast_walk_is_exact(w: &RayWalk) -> bool {
    let finite = w.length.is_finite() && w.t_delta.iter().all(|d| !d.is_nan());
    let moving = (0..3).filter(|&i| w.step[i] != 0);
    let starts_below_max = moving.clone().all(|i| w.t_max[i] < f64::MAX);
    let still = (0..3).filter(|&i| w.step[i] == 0);
    finite
        && moving.count() > 0
        && starts_below_max
        && still.clone().all(|i| w.t_max[i] == f64::MAX)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::octree::insert::keyset::for_each_sorted;
    use crate::octree::key::KeySpace;
    use crate::octree::octomath::Point3f;
    use rand::{Rng, SeedableRng};

    /// Every key of `sets` with its occupied flag, in Morton order.
    fn contents(sets: ScanKeySets) -> Vec<(u64, bool)> {
        let mut v = Vec::new();
        for_each_sorted(&[sets], |c, o| v.push((c, o)));
        v
    }

    /// A coordinate that is often exactly on a cell border or center (ties, zero components).
    fn coord(r: &mut rand::rngs::StdRng, res: f64) -> f32 {
        let cells = r.random_range(-40i32..40);
        match r.random_range(0..4) {
            0 => (f64::from(cells) * res) as f32,
            1 => ((f64::from(cells) + 0.5) * res) as f32,
            _ => r.random_range(-2.0f32..2.0),
        }
    }

    /// The fused walk records exactly the generic path's keys, also for rays that leave a small
    /// box (the generic path takes over) and rays along axes, diagonals and cell borders.
    #[test]
    fn fused_walk_equals_generic_walk() {
        let mut r = rand::rngs::StdRng::seed_from_u64(5);
        for case in 0..4000 {
            let res = [0.05, 0.1, 0.2, 0.3][case % 4];
            let keys = KeySpace::new(res).unwrap();
            let origin: Point3f = std::array::from_fn(|_| coord(&mut r, res));
            let mut end: Point3f = std::array::from_fn(|_| coord(&mut r, res));
            for i in 0..3 {
                if r.random_range(0..3) == 0 {
                    end[i] = origin[i];
                }
            }
            let ko = keys.point_to_key_checked(origin).unwrap();
            let ke = keys.point_to_key_checked(end).unwrap();
            let Some(walk) = RayWalk::start(&keys, origin, end, ko, ke) else {
                continue;
            };
            let pad = r.random_range(0..12);
            let lo = OcTreeKey(ko.0.map(|c| c - pad));
            let hi = OcTreeKey(ko.0.map(|c| c + r.random_range(0..12)));
            let mut fused = ScanKeySets::new(lo, hi);
            let occupied = OcTreeKey(ko.0.map(|c| c + r.random_range(0..3) - 1));
            fused.insert_occupied(occupied);
            let mut generic = fused.clone();
            fused.trace_free(walk);
            let mut w = walk;
            w.run(|k| {
                generic.insert_free_unless_occupied(k);
            });
            assert_eq!(contents(fused), contents(generic), "case {case}");
        }
    }
}
