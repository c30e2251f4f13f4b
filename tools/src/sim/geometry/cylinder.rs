//! A vertical solid cylinder with flat caps (pillars, pipes, tree trunks).

use super::{check_finite, Aabb, Hit, Ray, T_EPS};
use octoslam::math::{Vec2, Vec3};
use octoslam::{Error, Result};

/// The solid `{ p : |p_xy − center| ≤ radius, z_min ≤ p_z ≤ z_max }` (m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cylinder {
    /// Axis position in the horizontal plane (m).
    pub center: Vec2,
    /// Radius (m).
    pub radius: f64,
    /// Bottom cap height (m).
    pub z_min: f64,
    /// Top cap height (m).
    pub z_max: f64,
}

impl Cylinder {
    /// A vertical cylinder on `center` of `radius` between `z_min` and `z_max` (m).
    pub fn new(center: Vec2, radius: f64, z_min: f64, z_max: f64) -> Cylinder {
        Cylinder {
            center,
            radius,
            z_min,
            z_max,
        }
    }

    /// The nearest hit of `ray` in `(T_EPS, t_max]` on the side or a cap; from inside, the exit.
    pub fn intersect(&self, ray: &Ray, t_max: f64) -> Option<Hit> {
        let o = ray.origin - Vec3::new(self.center.x, self.center.y, 0.0);
        let d = ray.dir;
        let mut best: Option<Hit> = None;
        let mut consider = |t: f64, normal: Vec3| {
            if t > T_EPS && t <= t_max && best.map_or(true, |b| t < b.t) {
                best = Some(Hit::facing(t, normal, &d));
            }
        };
        let a = d.x * d.x + d.y * d.y;
        if a > 1e-18 {
            let half_b = o.x * d.x + o.y * d.y;
            let c = o.x * o.x + o.y * o.y - self.radius * self.radius;
            let disc = half_b * half_b - a * c;
            if disc >= 0.0 {
                let sq = disc.sqrt();
                for t in [(-half_b - sq) / a, (-half_b + sq) / a] {
                    let p = o + d * t;
                    if p.z >= self.z_min && p.z <= self.z_max {
                        consider(t, Vec3::new(p.x, p.y, 0.0) / self.radius);
                    }
                }
            }
        }
        if d.z.abs() > 1e-15 {
            for z_cap in [self.z_min, self.z_max] {
                let t = (z_cap - o.z) / d.z;
                let p = o + d * t;
                if p.x * p.x + p.y * p.y <= self.radius * self.radius {
                    consider(t, Vec3::z());
                }
            }
        }
        best
    }

    /// Exact distance from `p` to the solid (m); 0 inside.
    pub fn distance(&self, p: &Vec3) -> f64 {
        let rho = (Vec2::new(p.x, p.y) - self.center).norm();
        let dr = (rho - self.radius).max(0.0);
        let dz = (self.z_min - p.z).max(p.z - self.z_max).max(0.0);
        dr.hypot(dz)
    }

    /// The axis-aligned bounding box.
    pub fn bounding_box(&self) -> Aabb {
        let r = self.radius;
        Aabb::from_ranges(
            (self.center.x - r, self.center.x + r),
            (self.center.y - r, self.center.y + r),
            (self.z_min, self.z_max),
        )
    }

    /// Checks finiteness, a positive radius and `z_min < z_max`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] or [`Error::InvalidArgument`].
    pub fn validate(&self) -> Result<()> {
        let v = [
            self.center.x,
            self.center.y,
            self.radius,
            self.z_min,
            self.z_max,
        ];
        check_finite("cylinder", v.iter())?;
        if self.radius <= 0.0 || self.z_min >= self.z_max {
            return Err(Error::invalid(format!("degenerate cylinder: {self:?}")));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ray(o: [f64; 3], d: [f64; 3]) -> Ray {
        Ray::new(Vec3::from(o), Vec3::from(d)).unwrap()
    }

    fn pillar() -> Cylinder {
        Cylinder::new(Vec2::new(0.0, 0.0), 1.0, 0.0, 2.0)
    }

    #[test]
    fn side_hits_hand_computed() {
        let c = pillar();
        let h = c
            .intersect(&ray([-5.0, 0.0, 1.0], [1.0, 0.0, 0.0]), 10.0)
            .unwrap();
        assert!((h.t - 4.0).abs() < 1e-12 && (h.normal - Vec3::new(-1.0, 0.0, 0.0)).norm() < 1e-12);
        // Offset chord at y = 0.6: x = −0.8 → t = 4.2.
        let h = c
            .intersect(&ray([-5.0, 0.6, 1.0], [1.0, 0.0, 0.0]), 10.0)
            .unwrap();
        assert!((h.t - 4.2).abs() < 1e-12);
        assert!((h.normal - Vec3::new(-0.8, 0.6, 0.0)).norm() < 1e-12);
        // Above the top cap and beside it: misses.
        assert!(c
            .intersect(&ray([-5.0, 0.0, 2.5], [1.0, 0.0, 0.0]), 10.0)
            .is_none());
        assert!(c
            .intersect(&ray([-5.0, 1.5, 1.0], [1.0, 0.0, 0.0]), 10.0)
            .is_none());
    }

    #[test]
    fn tangent_ray_grazes() {
        let h = pillar()
            .intersect(&ray([-5.0, 1.0, 0.5], [1.0, 0.0, 0.0]), 10.0)
            .unwrap();
        assert!((h.t - 5.0).abs() < 1e-12);
        assert!(pillar()
            .intersect(&ray([-5.0, 1.0 + 1e-9, 0.5], [1.0, 0.0, 0.0]), 10.0)
            .is_none());
    }

    #[test]
    fn caps_and_inside() {
        let c = pillar();
        // Straight down onto the top cap.
        let h = c
            .intersect(&ray([0.3, 0.2, 5.0], [0.0, 0.0, -1.0]), 10.0)
            .unwrap();
        assert!((h.t - 3.0).abs() < 1e-12 && h.normal == Vec3::z());
        // Slanted onto the top cap: from (−3, 0, 5) along (1, 0, −1): z = 2 at x = 0.
        let h = c
            .intersect(&ray([-3.0, 0.0, 5.0], [1.0, 0.0, -1.0]), 10.0)
            .unwrap();
        assert!((h.t - 3.0 * 2f64.sqrt()).abs() < 1e-12);
        // From the axis, leaving through the side.
        let h = c
            .intersect(&ray([0.0, 0.0, 1.0], [0.0, 1.0, 0.0]), 10.0)
            .unwrap();
        assert!((h.t - 1.0).abs() < 1e-12 && (h.normal - Vec3::new(0.0, -1.0, 0.0)).norm() < 1e-12);
        // From inside, leaving through the bottom cap.
        let h = c
            .intersect(&ray([0.0, 0.0, 0.5], [0.0, 0.0, -1.0]), 10.0)
            .unwrap();
        assert!((h.t - 0.5).abs() < 1e-12);
    }

    #[test]
    fn distance_and_box() {
        let c = pillar();
        assert!((c.distance(&Vec3::new(3.0, 0.0, 1.0)) - 2.0).abs() < 1e-12);
        assert!((c.distance(&Vec3::new(0.0, 0.5, 3.0)) - 1.0).abs() < 1e-12);
        assert!((c.distance(&Vec3::new(4.0, 0.0, 6.0)) - 5.0).abs() < 1e-12);
        assert_eq!(c.distance(&Vec3::new(0.5, 0.0, 1.0)), 0.0);
        let b = c.bounding_box();
        assert_eq!(b.min, Vec3::new(-1.0, -1.0, 0.0));
        assert!(c.validate().is_ok());
        assert!(Cylinder::new(Vec2::zeros(), 0.0, 0.0, 1.0)
            .validate()
            .is_err());
    }
}
