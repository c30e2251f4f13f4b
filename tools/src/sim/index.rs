//! A uniform horizontal grid over a world's primitives that speeds up ray casts and distance
//! queries: small primitives are listed in the cells their bounding boxes overlap, large ones
//! (floors, ceilings, long walls) in a global list tested every time.
//!
//! Entry point: [`PrimitiveIndex`] (crate-internal; [`super::World`] owns one).

use super::geometry::{Hit, Primitive, Ray};
use octoslam::math::{Vec2, Vec3};

/// A primitive whose bounding box covers more cells than this goes to the global list.
const GLOBAL_CELLS: usize = 32;
/// At most this many cells per axis.
const MAX_CELLS_PER_AXIS: usize = 1024;

/// Grid index over a slice of primitives (the slice is passed back in at every query).
#[derive(Debug, Clone)]
pub(crate) struct PrimitiveIndex {
    origin: Vec2,
    cell: f64,
    nx: usize,
    ny: usize,
    cells: Vec<Vec<u32>>,
    global: Vec<u32>,
}

impl PrimitiveIndex {
    /// Indexes `prims` with square cells of edge `cell` (m, > 0).
    pub(crate) fn build(prims: &[Primitive], cell: f64) -> PrimitiveIndex {
        let boxes: Vec<_> = prims.iter().map(|p| p.bounding_box()).collect();
        let extent = boxes.iter().copied().reduce(|a, b| a.union(&b));
        let (lo, hi) = extent.map_or((Vec3::zeros(), Vec3::zeros()), |e| (e.min, e.max));
        let origin = Vec2::new(lo.x, lo.y) - Vec2::repeat(1e-6);
        let cell = cell.max((hi.x - lo.x).max(hi.y - lo.y) / (MAX_CELLS_PER_AXIS - 1) as f64);
        let count = |len: f64| {
            ((len + 2e-6) / cell)
                .ceil()
                .clamp(1.0, MAX_CELLS_PER_AXIS as f64)
        };
        let (nx, ny) = (count(hi.x - lo.x) as usize, count(hi.y - lo.y) as usize);
        let mut index = PrimitiveIndex {
            origin,
            cell,
            nx,
            ny,
            cells: vec![Vec::new(); nx * ny],
            global: Vec::new(),
        };
        for (k, b) in boxes.iter().enumerate() {
            let (i0, j0) = index.cell_of(b.min.x - 1e-9, b.min.y - 1e-9);
            let (i1, j1) = index.cell_of(b.max.x + 1e-9, b.max.y + 1e-9);
            if (i1 - i0 + 1) * (j1 - j0 + 1) > GLOBAL_CELLS {
                index.global.push(k as u32);
                continue;
            }
            for j in j0..=j1 {
                for i in i0..=i1 {
                    index.cells[j * nx + i].push(k as u32);
                }
            }
        }
        index
    }

    /// The cell holding (x, y), clamped to the grid.
    fn cell_of(&self, x: f64, y: f64) -> (usize, usize) {
        let f =
            |v: f64, o: f64, n: usize| (((v - o) / self.cell).floor().max(0.0) as usize).min(n - 1);
        (f(x, self.origin.x, self.nx), f(y, self.origin.y, self.ny))
    }

    /// The nearest hit among `prims` (the slice this index was built from) in `(0, t_max]`.
    pub(crate) fn cast(&self, prims: &[Primitive], ray: &Ray, t_max: f64) -> Option<Hit> {
        let mut best: Option<Hit> = None;
        let test = |k: u32, best: &mut Option<Hit>| {
            let limit = best.map_or(t_max, |b| b.t);
            if let Some(h) = prims[k as usize].intersect(ray, limit) {
                *best = Some(h);
            }
        };
        for &k in &self.global {
            test(k, &mut best);
        }
        let Some((t_in, t_out)) = self.clip(ray, t_max) else {
            return best;
        };
        let p = ray.at(t_in);
        let (mut i, mut j) = self.cell_of(p.x, p.y);
        let (mut tx, dtx, sx) = self.axis_steps(ray.origin.x, ray.dir.x, i, self.origin.x);
        let (mut ty, dty, sy) = self.axis_steps(ray.origin.y, ray.dir.y, j, self.origin.y);
        loop {
            for &k in &self.cells[j * self.nx + i] {
                test(k, &mut best);
            }
            let t_exit = tx.min(ty);
            if best.is_some_and(|b| b.t <= t_exit) || t_exit > t_out {
                return best;
            }
            if tx <= ty {
                tx += dtx;
                i = match i.checked_add_signed(sx) {
                    Some(v) if v < self.nx => v,
                    _ => return best,
                };
            } else {
                ty += dty;
                j = match j.checked_add_signed(sy) {
                    Some(v) if v < self.ny => v,
                    _ => return best,
                };
            }
        }
    }

    /// For one axis: the ray parameter of the next cell boundary, the parameter step per cell
    /// and the cell step (±1, 0 when the ray does not move along the axis).
    fn axis_steps(&self, o: f64, d: f64, cell: usize, grid_origin: f64) -> (f64, f64, isize) {
        if d.abs() < 1e-15 {
            return (f64::INFINITY, f64::INFINITY, 0);
        }
        let lower = grid_origin + cell as f64 * self.cell;
        if d > 0.0 {
            ((lower + self.cell - o) / d, self.cell / d, 1)
        } else {
            ((lower - o) / d, -self.cell / d, -1)
        }
    }

    /// The part `[t_in, t_out]` of `[0, t_max]` where the ray is over the grid, if any.
    fn clip(&self, ray: &Ray, t_max: f64) -> Option<(f64, f64)> {
        let hi = self.origin + Vec2::new(self.nx as f64, self.ny as f64) * self.cell;
        let (mut t_in, mut t_out) = (0.0f64, t_max);
        for (o, d, lo, hi) in [
            (ray.origin.x, ray.dir.x, self.origin.x, hi.x),
            (ray.origin.y, ray.dir.y, self.origin.y, hi.y),
        ] {
            if d.abs() < 1e-15 {
                if o < lo || o > hi {
                    return None;
                }
                continue;
            }
            let (a, b) = ((lo - o) / d, (hi - o) / d);
            t_in = t_in.max(a.min(b));
            t_out = t_out.min(a.max(b));
        }
        (t_in <= t_out).then_some((t_in, t_out))
    }

    /// `min(distance(p), cap)` over `prims` (m), looking only at cells within `cap` of `p`.
    pub(crate) fn distance_capped(&self, prims: &[Primitive], p: &Vec3, cap: f64) -> f64 {
        self.min_capped(prims, p, cap, Primitive::distance)
    }

    /// `min(surface_distance(p), cap)` over `prims` (m): the distance to the nearest boundary,
    /// looking only at cells within `cap` of `p` (a boundary within `cap` lies in a primitive
    /// whose bounding box does).
    pub(crate) fn surface_distance_capped(&self, prims: &[Primitive], p: &Vec3, cap: f64) -> f64 {
        self.min_capped(prims, p, cap, Primitive::surface_distance)
    }

    /// `min(cap, min over the primitives near p of f(prim, p))`.
    fn min_capped(
        &self,
        prims: &[Primitive],
        p: &Vec3,
        cap: f64,
        f: impl Fn(&Primitive, &Vec3) -> f64,
    ) -> f64 {
        let mut best = cap;
        for &k in &self.global {
            best = best.min(f(&prims[k as usize], p));
        }
        let (i0, j0) = self.cell_of(p.x - cap, p.y - cap);
        let (i1, j1) = self.cell_of(p.x + cap, p.y + cap);
        for j in j0..=j1 {
            for i in i0..=i1 {
                for &k in &self.cells[j * self.nx + i] {
                    best = best.min(f(&prims[k as usize], p));
                }
            }
        }
        best
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::geometry::{Aabb, Cylinder, Rect};

    fn scene() -> Vec<Primitive> {
        let mut v: Vec<Primitive> =
            vec![Rect::horizontal((-20.0, 20.0), (-20.0, 20.0), 0.0).into()];
        for k in 0..40 {
            let x = -15.0 + k as f64 * 0.77;
            let y = ((k * 7919) % 23) as f64 - 11.0;
            v.push(
                Aabb::from_ranges((x, x + 0.4), (y, y + 0.3), (0.0, 1.0 + (k % 3) as f64)).into(),
            );
            v.push(Cylinder::new(Vec2::new(y, x), 0.2, 0.0, 2.0).into());
        }
        v
    }

    fn brute_cast(prims: &[Primitive], ray: &Ray, t_max: f64) -> Option<f64> {
        prims
            .iter()
            .filter_map(|p| p.intersect(ray, t_max))
            .map(|h| h.t)
            .reduce(f64::min)
    }

    #[test]
    fn cast_and_distance_match_brute_force() {
        let prims = scene();
        let index = PrimitiveIndex::build(&prims, 1.0);
        for k in 0..2000 {
            let a = k as f64 * 0.0137;
            let o = Vec3::new(
                (a * 3.1).sin() * 12.0,
                (a * 1.7).cos() * 12.0,
                0.2 + (a * 0.3).sin().abs(),
            );
            let d = Vec3::new(a.cos(), a.sin(), 0.3 * (a * 5.0).sin());
            let ray = Ray::new(o, d).unwrap();
            let got = index.cast(&prims, &ray, 30.0).map(|h| h.t);
            assert_eq!(got, brute_cast(&prims, &ray, 30.0), "ray {k}");
            let brute = prims.iter().map(|p| p.distance(&o)).fold(1.5, f64::min);
            assert_eq!(index.distance_capped(&prims, &o, 1.5), brute, "point {k}");
        }
    }

    #[test]
    fn vertical_ray_and_ray_from_outside() {
        let prims = scene();
        let index = PrimitiveIndex::build(&prims, 1.0);
        let down = Ray::new(Vec3::new(0.1, 0.1, 5.0), -Vec3::z()).unwrap();
        assert_eq!(
            index.cast(&prims, &down, 30.0).map(|h| h.t),
            brute_cast(&prims, &down, 30.0)
        );
        let outside = Ray::new(Vec3::new(-40.0, 0.5, 0.5), Vec3::x()).unwrap();
        let got = index.cast(&prims, &outside, 100.0).map(|h| h.t);
        assert_eq!(got, brute_cast(&prims, &outside, 100.0));
        assert!(got.is_some());
    }
}
