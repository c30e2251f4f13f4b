//! The true surfaces of the primitives, for judging maps against them: the distance from a
//! point to a shape's boundary (unlike [`Primitive::distance`], not 0 inside a solid) and
//! points spread evenly over the boundary.
//!
//! Entry points: [`Primitive::surface_distance`], [`Primitive::sample_surface`].

use super::{Aabb, Cylinder, Primitive, Rect};
use octoslam::math::{Vec2, Vec3};
use std::f64::consts::TAU;

impl Primitive {
    /// Exact Euclidean distance from `p` to the shape's boundary (m): for a flat patch the
    /// distance to it, for a solid the distance to its faces from outside or inside.
    pub fn surface_distance(&self, p: &Vec3) -> f64 {
        match self {
            Primitive::Rect(s) => s.distance(p),
            Primitive::InclinedWall(s) => s.rect().distance(p),
            Primitive::Aabb(s) => box_surface_distance(s, p),
            Primitive::Obb(s) => {
                let local = s.rotation.inverse() * (p - s.center);
                box_surface_distance(&Aabb::new(-s.half, s.half), &local)
            }
            Primitive::Cylinder(s) => cylinder_surface_distance(s, p),
        }
    }

    /// Appends points on the shape's boundary to `out`, about `spacing` (m) apart: the centres
    /// of a grid of cells no larger than `spacing` on every face (a cylinder's side is unrolled).
    pub fn sample_surface(&self, spacing: f64, out: &mut Vec<Vec3>) {
        let h = spacing.max(1e-3);
        match self {
            Primitive::Rect(s) => sample_rect(s, h, out),
            Primitive::InclinedWall(s) => sample_rect(s.rect(), h, out),
            Primitive::Aabb(s) => {
                for face in box_faces(s.center(), s.size() / 2.0) {
                    sample_rect(&face, h, out);
                }
            }
            Primitive::Obb(s) => {
                for face in box_faces(Vec3::zeros(), s.half) {
                    let moved = Rect::new(
                        s.center + s.rotation * face.center,
                        s.rotation * face.half_u,
                        s.rotation * face.half_v,
                    );
                    sample_rect(&moved, h, out);
                }
            }
            Primitive::Cylinder(s) => sample_cylinder(s, h, out),
        }
    }
}

fn box_surface_distance(b: &Aabb, p: &Vec3) -> f64 {
    if !b.contains(p) {
        return b.distance(p);
    }
    (0..3)
        .map(|k| (p[k] - b.min[k]).min(b.max[k] - p[k]))
        .fold(f64::INFINITY, f64::min)
}

fn cylinder_surface_distance(c: &Cylinder, p: &Vec3) -> f64 {
    let rho = (Vec2::new(p.x, p.y) - c.center).norm();
    let inside = rho <= c.radius && p.z >= c.z_min && p.z <= c.z_max;
    if !inside {
        return c.distance(p);
    }
    (c.radius - rho).min(p.z - c.z_min).min(c.z_max - p.z)
}

/// The six faces of the box `center ± half` as rectangles.
fn box_faces(center: Vec3, half: Vec3) -> Vec<Rect> {
    let axes = [Vec3::x(), Vec3::y(), Vec3::z()];
    let mut faces = Vec::with_capacity(6);
    for k in 0..3 {
        let (u, v) = (axes[(k + 1) % 3], axes[(k + 2) % 3]);
        for sign in [-1.0, 1.0] {
            faces.push(Rect::new(
                center + axes[k] * (sign * half[k]),
                u * half[(k + 1) % 3],
                v * half[(k + 2) % 3],
            ));
        }
    }
    faces
}

/// Cell centres of an `n_u × n_v` grid over the rectangle, cells at most `h` on a side.
fn sample_rect(r: &Rect, h: f64, out: &mut Vec<Vec3>) {
    let (lu, lv) = (r.half_u.norm(), r.half_v.norm());
    let (nu, nv) = (cells(2.0 * lu, h), cells(2.0 * lv, h));
    for i in 0..nu {
        let a = -1.0 + (2 * i + 1) as f64 / nu as f64;
        for j in 0..nv {
            let b = -1.0 + (2 * j + 1) as f64 / nv as f64;
            out.push(r.center + r.half_u * a + r.half_v * b);
        }
    }
}

/// Points on the side (an unrolled grid) and on both caps (a square grid clipped to the disc).
fn sample_cylinder(c: &Cylinder, h: f64, out: &mut Vec<Vec3>) {
    let (na, nz) = (cells(TAU * c.radius, h), cells(c.z_max - c.z_min, h));
    for i in 0..na {
        let angle = TAU * (i as f64 + 0.5) / na as f64;
        let xy = c.center + Vec2::new(angle.cos(), angle.sin()) * c.radius;
        for j in 0..nz {
            let z = c.z_min + (c.z_max - c.z_min) * (j as f64 + 0.5) / nz as f64;
            out.push(Vec3::new(xy.x, xy.y, z));
        }
    }
    let n = cells(2.0 * c.radius, h);
    for i in 0..n {
        for j in 0..n {
            let d = Vec2::new(i as f64 + 0.5, j as f64 + 0.5) * (2.0 * c.radius / n as f64)
                - Vec2::repeat(c.radius);
            if d.norm() <= c.radius {
                for z in [c.z_min, c.z_max] {
                    out.push(Vec3::new(c.center.x + d.x, c.center.y + d.y, z));
                }
            }
        }
    }
}

/// Number of cells of at most `h` covering `len` (at least 1).
fn cells(len: f64, h: f64) -> usize {
    ((len / h).ceil() as usize).max(1)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::geometry::Obb;

    fn shapes() -> Vec<Primitive> {
        vec![
            Rect::vertical(Vec2::new(0.0, 0.0), Vec2::new(2.0, 1.0), 0.0, 2.0).into(),
            Aabb::from_ranges((1.0, 2.0), (-1.0, 0.5), (0.0, 0.8)).into(),
            Obb::with_yaw(Vec3::new(3.0, 3.0, 1.0), Vec3::new(0.5, 0.2, 0.3), 0.6).into(),
            Cylinder::new(Vec2::new(-2.0, 1.0), 0.3, 0.5, 2.0).into(),
        ]
    }

    #[test]
    fn samples_lie_on_the_surface_and_cover_it() {
        for shape in shapes() {
            let mut points = Vec::new();
            shape.sample_surface(0.05, &mut points);
            assert!(points.len() > 100, "{shape:?}");
            for p in &points {
                assert!(shape.surface_distance(p) < 1e-9, "{shape:?} {p:?}");
            }
        }
        // A 1 m × 1 m face at 0.1 m: 100 cell centres; the box has six faces.
        let unit: Primitive = Aabb::from_ranges((0.0, 1.0), (0.0, 1.0), (0.0, 1.0)).into();
        let mut points = Vec::new();
        unit.sample_surface(0.1, &mut points);
        assert_eq!(points.len(), 600);
    }

    #[test]
    fn surface_distance_is_positive_inside_solids() {
        let b: Primitive = Aabb::from_ranges((0.0, 1.0), (0.0, 2.0), (0.0, 3.0)).into();
        assert!((b.surface_distance(&Vec3::new(0.3, 1.0, 1.5)) - 0.3).abs() < 1e-12);
        assert_eq!(b.distance(&Vec3::new(0.3, 1.0, 1.5)), 0.0);
        assert!((b.surface_distance(&Vec3::new(-0.5, 1.0, 1.5)) - 0.5).abs() < 1e-12);
        let c: Primitive = Cylinder::new(Vec2::new(0.0, 0.0), 1.0, 0.0, 4.0).into();
        assert!((c.surface_distance(&Vec3::new(0.6, 0.0, 2.0)) - 0.4).abs() < 1e-12);
        assert!((c.surface_distance(&Vec3::new(0.0, 0.0, 0.25)) - 0.25).abs() < 1e-12);
        assert!((c.surface_distance(&Vec3::new(3.0, 0.0, 2.0)) - 2.0).abs() < 1e-12);
        let o: Primitive = Obb::with_yaw(Vec3::zeros(), Vec3::new(1.0, 0.5, 0.5), 0.3).into();
        assert!((o.surface_distance(&Vec3::zeros()) - 0.5).abs() < 1e-12);
    }
}
