//! Flat rectangular patches: [`Rect`] and the wall leaning from vertical, [`InclinedWall`].

use super::{check_finite, Aabb, Hit, Ray, T_EPS};
use octoslam::math::{Vec2, Vec3};
use octoslam::{Error, Result};

/// A flat rectangle `center + a·half_u + b·half_v`, `a, b ∈ [−1, 1]`, with orthogonal half axes
/// (m). Zero thickness; seen from both sides.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rect {
    /// Centre (m).
    pub center: Vec3,
    /// First half axis (m): from the centre to the middle of one edge.
    pub half_u: Vec3,
    /// Second half axis (m), orthogonal to `half_u`.
    pub half_v: Vec3,
}

impl Rect {
    /// A rectangle from its centre and two orthogonal half axes (m).
    pub fn new(center: Vec3, half_u: Vec3, half_v: Vec3) -> Rect {
        Rect {
            center,
            half_u,
            half_v,
        }
    }

    /// A vertical wall standing on the floor segment `a → b` between heights `z0 < z1` (m).
    pub fn vertical(a: Vec2, b: Vec2, z0: f64, z1: f64) -> Rect {
        let mid = (a + b) / 2.0;
        let half = (b - a) / 2.0;
        Rect {
            center: Vec3::new(mid.x, mid.y, (z0 + z1) / 2.0),
            half_u: Vec3::new(half.x, half.y, 0.0),
            half_v: Vec3::new(0.0, 0.0, (z1 - z0) / 2.0),
        }
    }

    /// A horizontal rectangle `[x0, x1] × [y0, y1]` at height `z` (m).
    pub fn horizontal(x: (f64, f64), y: (f64, f64), z: f64) -> Rect {
        Rect {
            center: Vec3::new((x.0 + x.1) / 2.0, (y.0 + y.1) / 2.0, z),
            half_u: Vec3::new((x.1 - x.0) / 2.0, 0.0, 0.0),
            half_v: Vec3::new(0.0, (y.1 - y.0) / 2.0, 0.0),
        }
    }

    /// The unit normal `half_u × half_v / |…|`.
    pub fn normal(&self) -> Vec3 {
        self.half_u.cross(&self.half_v).normalize()
    }

    /// The nearest hit of `ray` in `(T_EPS, t_max]`; `None` for a ray parallel to the plane.
    pub fn intersect(&self, ray: &Ray, t_max: f64) -> Option<Hit> {
        let n = self.half_u.cross(&self.half_v);
        let denom = n.dot(&ray.dir);
        let n_norm = n.norm();
        if denom.abs() <= 1e-12 * n_norm {
            return None;
        }
        let t = n.dot(&(self.center - ray.origin)) / denom;
        if !(t > T_EPS && t <= t_max) {
            return None;
        }
        let q = ray.at(t) - self.center;
        let a = q.dot(&self.half_u) / self.half_u.norm_squared();
        let b = q.dot(&self.half_v) / self.half_v.norm_squared();
        if a.abs() > 1.0 + 1e-12 || b.abs() > 1.0 + 1e-12 {
            return None;
        }
        Some(Hit::facing(t, n / n_norm, &ray.dir))
    }

    /// Exact distance from `p` to the rectangle (m).
    pub fn distance(&self, p: &Vec3) -> f64 {
        let q = p - self.center;
        let (lu, lv) = (self.half_u.norm(), self.half_v.norm());
        let (eu, ev) = (self.half_u / lu, self.half_v / lv);
        let a = q.dot(&eu).clamp(-lu, lu);
        let b = q.dot(&ev).clamp(-lv, lv);
        (q - eu * a - ev * b).norm()
    }

    /// The axis-aligned bounding box of the four corners.
    pub fn bounding_box(&self) -> Aabb {
        let ext = self.half_u.abs() + self.half_v.abs();
        Aabb::new(self.center - ext, self.center + ext)
    }

    /// Checks finiteness, non-zero and orthogonal half axes.
    ///
    /// # Errors
    /// [`Error::NonFinite`] or [`Error::InvalidArgument`].
    pub fn validate(&self) -> Result<()> {
        let all = self
            .center
            .iter()
            .chain(self.half_u.iter())
            .chain(self.half_v.iter());
        check_finite("rect", all)?;
        let (lu, lv) = (self.half_u.norm(), self.half_v.norm());
        if lu < 1e-9 || lv < 1e-9 {
            return Err(Error::invalid(format!("rect with a zero axis: {self:?}")));
        }
        if self.half_u.dot(&self.half_v).abs() > 1e-9 * lu * lv {
            return Err(Error::invalid(format!(
                "rect axes not orthogonal: {self:?}"
            )));
        }
        Ok(())
    }
}

/// A flat wall whose bottom edge is the floor segment `base_a → base_b` at height `z0` and
/// which rises `height` (m, measured vertically) while leaning `lean` (rad) from vertical.
/// A positive lean tilts the top edge towards the left of `base_a → base_b` seen from above:
/// for a room whose walls run counter-clockwise, a positive lean overhangs the room.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InclinedWall {
    base_a: Vec2,
    base_b: Vec2,
    z0: f64,
    height: f64,
    lean: f64,
    rect: Rect,
}

impl InclinedWall {
    /// A wall on `base_a → base_b` at height `z0`, rising `height` and leaning `lean` (rad).
    pub fn new(base_a: Vec2, base_b: Vec2, z0: f64, height: f64, lean: f64) -> InclinedWall {
        let along = base_b - base_a;
        let len = along.norm();
        let left = if len > 0.0 {
            Vec2::new(-along.y, along.x) / len
        } else {
            Vec2::zeros()
        };
        let top_shift = left * (height * lean.tan());
        let half_v = Vec3::new(top_shift.x, top_shift.y, height) / 2.0;
        let mid = (base_a + base_b) / 2.0;
        let rect = Rect {
            center: Vec3::new(mid.x, mid.y, z0) + half_v,
            half_u: Vec3::new(along.x, along.y, 0.0) / 2.0,
            half_v,
        };
        InclinedWall {
            base_a,
            base_b,
            z0,
            height,
            lean,
            rect,
        }
    }

    /// The wall as a rectangle.
    pub fn rect(&self) -> &Rect {
        &self.rect
    }

    /// Start and end of the bottom edge (m).
    pub fn base(&self) -> (Vec2, Vec2) {
        (self.base_a, self.base_b)
    }

    /// Height of the bottom edge (m).
    pub fn z0(&self) -> f64 {
        self.z0
    }

    /// Vertical rise (m).
    pub fn height(&self) -> f64 {
        self.height
    }

    /// Angle from vertical (rad), positive towards the left of the base edge's direction.
    pub fn lean(&self) -> f64 {
        self.lean
    }

    /// Checks the lean (|lean| < 80°) and the rectangle.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] or [`Error::NonFinite`].
    pub fn validate(&self) -> Result<()> {
        if self.lean.is_nan() || self.lean.abs() >= 80f64.to_radians() {
            return Err(Error::invalid(format!("wall lean {} rad", self.lean)));
        }
        self.rect.validate()
    }

    /// Horizontal offset of the wall at height `z`, towards the left of `base_a → base_b`,
    /// relative to the base line (m): `(z − z0)·tan(lean)`.
    pub fn offset_at(&self, z: f64) -> f64 {
        (z - self.z0) * self.lean.tan()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ray(o: [f64; 3], d: [f64; 3]) -> Ray {
        Ray::new(Vec3::from(o), Vec3::from(d)).unwrap()
    }

    #[test]
    fn rect_hit_inside_outside_and_parallel() {
        // Wall x = 2, y ∈ [−1, 1], z ∈ [0, 3].
        let r = Rect::vertical(Vec2::new(2.0, -1.0), Vec2::new(2.0, 1.0), 0.0, 3.0);
        let h = r
            .intersect(&ray([0.0, 0.0, 1.0], [1.0, 0.0, 0.0]), 10.0)
            .unwrap();
        assert!((h.t - 2.0).abs() < 1e-12);
        assert!((h.normal - Vec3::new(-1.0, 0.0, 0.0)).norm() < 1e-12);
        // From behind, the normal flips to face the ray.
        let h = r
            .intersect(&ray([5.0, 0.0, 1.0], [-1.0, 0.0, 0.0]), 10.0)
            .unwrap();
        assert!((h.t - 3.0).abs() < 1e-12 && h.normal.x > 0.0);
        // 45° beam: hits at y = 2 → outside the patch.
        assert!(r
            .intersect(&ray([0.0, 0.0, 1.0], [1.0, 1.0, 0.0]), 10.0)
            .is_none());
        // 45° beam hitting at y = 1 − exactly the edge.
        let h = r
            .intersect(&ray([1.0, 0.0, 1.0], [1.0, 1.0, 0.0]), 10.0)
            .unwrap();
        assert!((h.t - 2f64.sqrt()).abs() < 1e-12);
        // Grazing: in the plane of the patch.
        assert!(r
            .intersect(&ray([2.0, -5.0, 1.0], [0.0, 1.0, 0.0]), 10.0)
            .is_none());
        // Behind the origin / beyond t_max.
        assert!(r
            .intersect(&ray([3.0, 0.0, 1.0], [1.0, 0.0, 0.0]), 10.0)
            .is_none());
        assert!(r
            .intersect(&ray([0.0, 0.0, 1.0], [1.0, 0.0, 0.0]), 1.9)
            .is_none());
    }

    #[test]
    fn rect_distance_and_box() {
        let r = Rect::horizontal((0.0, 2.0), (0.0, 1.0), 0.0);
        assert!((r.distance(&Vec3::new(1.0, 0.5, 0.7)) - 0.7).abs() < 1e-12);
        assert!((r.distance(&Vec3::new(3.0, 0.5, 0.0)) - 1.0).abs() < 1e-12);
        assert!((r.distance(&Vec3::new(3.0, 2.0, 1.0)) - 3f64.sqrt()).abs() < 1e-12);
        let b = r.bounding_box();
        assert_eq!((b.min, b.max), (Vec3::zeros(), Vec3::new(2.0, 1.0, 0.0)));
        assert!(r.validate().is_ok());
        let skew = Rect::new(Vec3::zeros(), Vec3::x(), Vec3::new(1.0, 1.0, 0.0));
        assert!(skew.validate().is_err());
    }

    #[test]
    fn inclined_wall_hand_computed() {
        // Base along +y at x = 3 (left of a→b is −x), 3 m high, leaning 30° towards −x:
        // the wall is the plane x = 3 − z·tan30°.
        let w = InclinedWall::new(
            Vec2::new(3.0, -2.0),
            Vec2::new(3.0, 2.0),
            0.0,
            3.0,
            30f64.to_radians(),
        );
        let tan = 30f64.to_radians().tan();
        for z in [0.5, 1.0, 2.0] {
            let h = w
                .rect()
                .intersect(&ray([0.0, 0.0, z], [1.0, 0.0, 0.0]), 10.0)
                .unwrap();
            assert!((h.t - (3.0 - z * tan)).abs() < 1e-12, "z = {z}");
            // Normal tilted 30° from horizontal, facing the ray.
            let expect = Vec3::new(-30f64.to_radians().cos(), 0.0, -30f64.to_radians().sin());
            assert!((h.normal - expect).norm() < 1e-12);
        }
        assert!((w.offset_at(2.0) - 2.0 * tan).abs() < 1e-12);
        // Above the top edge (z > 3) the beam passes.
        assert!(w
            .rect()
            .intersect(&ray([0.0, 0.0, 3.2], [1.0, 0.0, 0.0]), 10.0)
            .is_none());
        // A downward beam: x = 1 + t·cos45, z = 2.5 − t·sin45 meets x = 3 − z·tan30.
        let s = 0.5f64.sqrt();
        let t = (2.0 - 2.5 * tan) / (s * (1.0 - tan));
        let h = w
            .rect()
            .intersect(&ray([1.0, 0.0, 2.5], [s, 0.0, -s]), 10.0)
            .unwrap();
        assert!((h.t - t).abs() < 1e-12);
        // Distance from a point in front of the wall: perpendicular to the plane.
        let d = w.rect().distance(&Vec3::new(0.0, 0.0, 1.0));
        assert!((d - (3.0 - tan) * 30f64.to_radians().cos()).abs() < 1e-12);
        assert!(w.rect().validate().is_ok());
    }
}
