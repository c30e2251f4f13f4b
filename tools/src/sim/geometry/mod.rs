//! Solid and flat primitives the simulated worlds are built from, with exact ray intersection
//! and exact Euclidean distance.
//!
//! Entry points: [`Primitive`] (one shape of any kind; its true surface:
//! [`Primitive::surface_distance`], [`Primitive::sample_surface`]), [`Ray`], [`Hit`], and the shapes
//! [`Rect`] (flat patch), [`InclinedWall`] (a wall leaning from vertical), [`Aabb`] (axis-aligned
//! box), [`Obb`] (oriented box), [`Cylinder`] (vertical, capped).
//!
//! Conventions (all primitives):
//! - A ray hit is the smallest `t` in `(T_EPS, t_max]` at which the ray meets the shape's
//!   surface. Solids are closed sets: a tangent ray hits. A ray that starts inside a solid hits
//!   its inside surface where it leaves. A ray lying in the plane of a flat patch does not hit it.
//! - [`Hit::normal`] is a unit vector facing the ray (`normal · dir ≤ 0`).
//! - `distance(p)` is the exact Euclidean distance from `p` to the shape (0 inside a solid), so
//!   it is 1-Lipschitz: the trajectory planner relies on that to certify clearance.

mod boxes;
mod cylinder;
mod rect;
mod surface;

pub use boxes::{Aabb, Obb};
pub use cylinder::Cylinder;
pub use rect::{InclinedWall, Rect};

use octoslam::math::Vec3;
use octoslam::{Error, Result};

/// Smallest ray parameter that counts as a hit (m): hits at the ray origin are ignored.
pub const T_EPS: f64 = 1e-9;

/// A half-line `origin + t · dir`, `t ≥ 0`, with a unit `dir`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ray {
    /// Start point (m).
    pub origin: Vec3,
    /// Unit direction.
    pub dir: Vec3,
}

impl Ray {
    /// A ray from `origin` along `dir` (normalized here).
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] if `dir` is (nearly) zero, [`Error::NonFinite`] on NaN/inf.
    pub fn new(origin: Vec3, dir: Vec3) -> Result<Ray> {
        if !origin.iter().chain(dir.iter()).all(|v| v.is_finite()) {
            return Err(Error::NonFinite(format!("ray {origin:?} {dir:?}")));
        }
        let n = dir.norm();
        if n < 1e-12 {
            return Err(Error::invalid("ray direction is zero"));
        }
        Ok(Ray {
            origin,
            dir: dir / n,
        })
    }

    /// The point at parameter `t` (m).
    pub fn at(&self, t: f64) -> Vec3 {
        self.origin + self.dir * t
    }
}

/// Where a ray meets a surface.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hit {
    /// Ray parameter = distance from the ray origin (m).
    pub t: f64,
    /// Unit surface normal facing the ray.
    pub normal: Vec3,
}

impl Hit {
    /// A hit at `t` with `normal` turned to face a ray along `dir`.
    pub(crate) fn facing(t: f64, normal: Vec3, dir: &Vec3) -> Hit {
        let normal = if normal.dot(dir) > 0.0 {
            -normal
        } else {
            normal
        };
        Hit { t, normal }
    }
}

/// One shape of a simulated world.
#[derive(Debug, Clone, PartialEq)]
pub enum Primitive {
    /// A flat rectangular patch (zero thickness, seen from both sides).
    Rect(Rect),
    /// A flat wall leaning from vertical.
    InclinedWall(InclinedWall),
    /// An axis-aligned solid box.
    Aabb(Aabb),
    /// An oriented solid box.
    Obb(Obb),
    /// A vertical solid cylinder with flat caps.
    Cylinder(Cylinder),
}

impl Primitive {
    /// The nearest hit of `ray` with parameter in `(T_EPS, t_max]`, if any.
    pub fn intersect(&self, ray: &Ray, t_max: f64) -> Option<Hit> {
        match self {
            Primitive::Rect(s) => s.intersect(ray, t_max),
            Primitive::InclinedWall(s) => s.rect().intersect(ray, t_max),
            Primitive::Aabb(s) => s.intersect(ray, t_max),
            Primitive::Obb(s) => s.intersect(ray, t_max),
            Primitive::Cylinder(s) => s.intersect(ray, t_max),
        }
    }

    /// Exact Euclidean distance from `p` to the shape (m); 0 inside a solid.
    pub fn distance(&self, p: &Vec3) -> f64 {
        match self {
            Primitive::Rect(s) => s.distance(p),
            Primitive::InclinedWall(s) => s.rect().distance(p),
            Primitive::Aabb(s) => s.distance(p),
            Primitive::Obb(s) => s.distance(p),
            Primitive::Cylinder(s) => s.distance(p),
        }
    }

    /// The smallest axis-aligned box that contains the shape.
    pub fn bounding_box(&self) -> Aabb {
        match self {
            Primitive::Rect(s) => s.bounding_box(),
            Primitive::InclinedWall(s) => s.rect().bounding_box(),
            Primitive::Aabb(s) => *s,
            Primitive::Obb(s) => s.bounding_box(),
            Primitive::Cylinder(s) => s.bounding_box(),
        }
    }

    /// Checks that the shape is well formed (finite, positive extents, orthogonal axes).
    ///
    /// # Errors
    /// [`Error::NonFinite`] or [`Error::InvalidArgument`] naming the defect.
    pub fn validate(&self) -> Result<()> {
        match self {
            Primitive::Rect(s) => s.validate(),
            Primitive::InclinedWall(s) => s.validate(),
            Primitive::Aabb(s) => s.validate(),
            Primitive::Obb(s) => s.validate(),
            Primitive::Cylinder(s) => s.validate(),
        }
    }
}

impl From<Rect> for Primitive {
    fn from(s: Rect) -> Self {
        Primitive::Rect(s)
    }
}
impl From<InclinedWall> for Primitive {
    fn from(s: InclinedWall) -> Self {
        Primitive::InclinedWall(s)
    }
}
impl From<Aabb> for Primitive {
    fn from(s: Aabb) -> Self {
        Primitive::Aabb(s)
    }
}
impl From<Obb> for Primitive {
    fn from(s: Obb) -> Self {
        Primitive::Obb(s)
    }
}
impl From<Cylinder> for Primitive {
    fn from(s: Cylinder) -> Self {
        Primitive::Cylinder(s)
    }
}

/// `Err(NonFinite)` unless every value is finite.
pub(crate) fn check_finite<'a>(
    what: &str,
    values: impl IntoIterator<Item = &'a f64>,
) -> Result<()> {
    if values.into_iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(Error::NonFinite(what.to_string()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ray_normalizes_and_rejects_bad_input() {
        let r = Ray::new(Vec3::zeros(), Vec3::new(0.0, 3.0, 4.0)).unwrap();
        assert!((r.dir - Vec3::new(0.0, 0.6, 0.8)).norm() < 1e-15);
        assert!((r.at(5.0) - Vec3::new(0.0, 3.0, 4.0)).norm() < 1e-12);
        assert!(Ray::new(Vec3::zeros(), Vec3::zeros()).is_err());
        assert!(Ray::new(Vec3::new(f64::NAN, 0.0, 0.0), Vec3::x()).is_err());
    }

    #[test]
    fn primitive_dispatch_and_validation() {
        let b: Primitive = Aabb::new(Vec3::new(1.0, -1.0, -1.0), Vec3::new(2.0, 1.0, 1.0)).into();
        let ray = Ray::new(Vec3::zeros(), Vec3::x()).unwrap();
        assert!((b.intersect(&ray, 10.0).unwrap().t - 1.0).abs() < 1e-12);
        assert!(b.intersect(&ray, 0.5).is_none());
        assert!((b.distance(&Vec3::new(-1.0, 0.0, 0.0)) - 2.0).abs() < 1e-12);
        assert!(b.validate().is_ok());
        let bad: Primitive = Aabb::new(Vec3::new(1.0, 0.0, 0.0), Vec3::zeros()).into();
        assert!(bad.validate().is_err());
    }
}
