//! Solid boxes: axis-aligned [`Aabb`] (also used for regions) and oriented [`Obb`].

use super::{check_finite, Hit, Ray, T_EPS};
use octoslam::math::{UnitQuat, Vec3};
use octoslam::{Error, Result};

/// An axis-aligned box `[min, max]` (m): a solid, or a region of space.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Aabb {
    /// Lowest corner (m).
    pub min: Vec3,
    /// Highest corner (m).
    pub max: Vec3,
}

impl Aabb {
    /// The box between two corners (`min ≤ max` componentwise; see [`Aabb::validate`]).
    pub fn new(min: Vec3, max: Vec3) -> Aabb {
        Aabb { min, max }
    }

    /// The box `[x0, x1] × [y0, y1] × [z0, z1]` (m).
    pub fn from_ranges(x: (f64, f64), y: (f64, f64), z: (f64, f64)) -> Aabb {
        Aabb::new(Vec3::new(x.0, y.0, z.0), Vec3::new(x.1, y.1, z.1))
    }

    /// Edge lengths (m).
    pub fn size(&self) -> Vec3 {
        self.max - self.min
    }

    /// Centre (m).
    pub fn center(&self) -> Vec3 {
        (self.min + self.max) / 2.0
    }

    /// Whether `p` lies in the closed box.
    pub fn contains(&self, p: &Vec3) -> bool {
        (0..3).all(|k| p[k] >= self.min[k] && p[k] <= self.max[k])
    }

    /// The smallest box containing both.
    pub fn union(&self, other: &Aabb) -> Aabb {
        Aabb::new(self.min.inf(&other.min), self.max.sup(&other.max))
    }

    /// The nearest hit of `ray` in `(T_EPS, t_max]` (slab method). From inside, the exit point.
    pub fn intersect(&self, ray: &Ray, t_max: f64) -> Option<Hit> {
        let (mut t_near, mut t_far) = (f64::NEG_INFINITY, f64::INFINITY);
        let (mut near_axis, mut far_axis) = (0, 0);
        for k in 0..3 {
            let (o, d) = (ray.origin[k], ray.dir[k]);
            if d.abs() < 1e-15 {
                if o < self.min[k] || o > self.max[k] {
                    return None;
                }
                continue;
            }
            let (a, b) = ((self.min[k] - o) / d, (self.max[k] - o) / d);
            let (t0, t1) = if a <= b { (a, b) } else { (b, a) };
            if t0 > t_near {
                (t_near, near_axis) = (t0, k);
            }
            if t1 < t_far {
                (t_far, far_axis) = (t1, k);
            }
        }
        if t_near > t_far {
            return None;
        }
        let (t, axis) = if t_near > T_EPS {
            (t_near, near_axis)
        } else {
            (t_far, far_axis)
        };
        if !(t > T_EPS && t <= t_max) {
            return None;
        }
        let mut normal = Vec3::zeros();
        normal[axis] = -ray.dir[axis].signum();
        Some(Hit { t, normal })
    }

    /// Exact distance from `p` to the box (m); 0 inside.
    pub fn distance(&self, p: &Vec3) -> f64 {
        (self.min - p)
            .sup(&(p - self.max))
            .sup(&Vec3::zeros())
            .norm()
    }

    /// Checks finiteness and `min < max` on every axis.
    ///
    /// # Errors
    /// [`Error::NonFinite`] or [`Error::InvalidArgument`].
    pub fn validate(&self) -> Result<()> {
        check_finite("box", self.min.iter().chain(self.max.iter()))?;
        if (0..3).any(|k| self.min[k] >= self.max[k]) {
            return Err(Error::invalid(format!("empty box: {self:?}")));
        }
        Ok(())
    }
}

/// An oriented solid box: `center + rotation · q` for `q ∈ [−half, half]` (m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Obb {
    /// Centre (m).
    pub center: Vec3,
    /// `world_from_box` rotation.
    pub rotation: UnitQuat,
    /// Half edge lengths along the box axes (m).
    pub half: Vec3,
}

impl Obb {
    /// A box turned by `yaw` (rad) about the vertical through its centre.
    pub fn with_yaw(center: Vec3, half: Vec3, yaw: f64) -> Obb {
        Obb {
            center,
            rotation: UnitQuat::from_euler_angles(0.0, 0.0, yaw),
            half,
        }
    }

    fn local_box(&self) -> Aabb {
        Aabb::new(-self.half, self.half)
    }

    /// The nearest hit of `ray` in `(T_EPS, t_max]`; from inside, the exit point.
    pub fn intersect(&self, ray: &Ray, t_max: f64) -> Option<Hit> {
        let inv = self.rotation.inverse();
        let local = Ray {
            origin: inv * (ray.origin - self.center),
            dir: inv * ray.dir,
        };
        let hit = self.local_box().intersect(&local, t_max)?;
        Some(Hit {
            t: hit.t,
            normal: self.rotation * hit.normal,
        })
    }

    /// Exact distance from `p` to the box (m); 0 inside.
    pub fn distance(&self, p: &Vec3) -> f64 {
        self.local_box()
            .distance(&(self.rotation.inverse() * (p - self.center)))
    }

    /// The axis-aligned bounding box.
    pub fn bounding_box(&self) -> Aabb {
        let ext = self.rotation.to_rotation_matrix().matrix().abs() * self.half;
        Aabb::new(self.center - ext, self.center + ext)
    }

    /// Checks finiteness and positive half extents.
    ///
    /// # Errors
    /// [`Error::NonFinite`] or [`Error::InvalidArgument`].
    pub fn validate(&self) -> Result<()> {
        let q = self.rotation.coords;
        check_finite(
            "oriented box",
            self.center.iter().chain(self.half.iter()).chain(q.iter()),
        )?;
        if self.half.iter().any(|h| *h <= 0.0) {
            return Err(Error::invalid(format!(
                "oriented box with a zero extent: {self:?}"
            )));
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

    fn unit_box() -> Aabb {
        Aabb::from_ranges((1.0, 2.0), (-0.5, 0.5), (0.0, 1.0))
    }

    #[test]
    fn aabb_entry_exit_and_miss() {
        let b = unit_box();
        let h = b
            .intersect(&ray([0.0, 0.0, 0.5], [1.0, 0.0, 0.0]), 10.0)
            .unwrap();
        assert!((h.t - 1.0).abs() < 1e-12 && h.normal == Vec3::new(-1.0, 0.0, 0.0));
        // Diagonal into the top face: z = 2 − t/√2 reaches 1 at t = √2 where x = 1.5.
        let h = b
            .intersect(&ray([0.5, 0.0, 2.0], [1.0, 0.0, -1.0]), 10.0)
            .unwrap();
        assert!((h.t - 2f64.sqrt()).abs() < 1e-12 && h.normal == Vec3::z());
        assert!(b
            .intersect(&ray([0.0, 2.0, 0.5], [1.0, 0.0, 0.0]), 10.0)
            .is_none());
        assert!(b
            .intersect(&ray([3.0, 0.0, 0.5], [1.0, 0.0, 0.0]), 10.0)
            .is_none());
    }

    #[test]
    fn aabb_inside_hits_exit_face() {
        let b = unit_box();
        let h = b
            .intersect(&ray([1.25, 0.0, 0.5], [1.0, 0.0, 0.0]), 10.0)
            .unwrap();
        assert!((h.t - 0.75).abs() < 1e-12);
        assert_eq!(h.normal, Vec3::new(-1.0, 0.0, 0.0), "faces the ray");
        let h = b
            .intersect(&ray([1.5, 0.0, 0.25], [0.0, 0.0, -1.0]), 10.0)
            .unwrap();
        assert!((h.t - 0.25).abs() < 1e-12 && h.normal == Vec3::z());
        assert_eq!(b.distance(&Vec3::new(1.5, 0.0, 0.5)), 0.0);
    }

    #[test]
    fn aabb_grazing_face_and_edge() {
        let b = unit_box();
        // Along the top face plane z = 1: the closed box is touched from x = 1.
        let h = b
            .intersect(&ray([0.0, 0.0, 1.0], [1.0, 0.0, 0.0]), 10.0)
            .unwrap();
        assert!((h.t - 1.0).abs() < 1e-12);
        // Just above the top face: miss.
        assert!(b
            .intersect(&ray([0.0, 0.0, 1.0 + 1e-9], [1.0, 0.0, 0.0]), 10.0)
            .is_none());
        // Diagonally in through the edge (x = 1, z = 1).
        let h = b
            .intersect(&ray([0.0, 0.0, 2.0], [1.0, 0.0, -1.0]), 10.0)
            .unwrap();
        assert!((h.t - 2f64.sqrt()).abs() < 1e-12);
        // Touching only the edge (x = 1, z = 1): t_near = t_far.
        let h = b
            .intersect(&ray([0.0, 0.0, 0.0], [1.0, 0.0, 1.0]), 10.0)
            .unwrap();
        assert!((h.t - 2f64.sqrt()).abs() < 1e-12);
    }

    #[test]
    fn aabb_distance_and_validate() {
        let b = unit_box();
        assert!((b.distance(&Vec3::new(0.0, 0.0, 0.5)) - 1.0).abs() < 1e-12);
        assert!((b.distance(&Vec3::new(3.0, 1.5, 2.0)) - 3f64.sqrt()).abs() < 1e-12);
        assert!(b.validate().is_ok());
        assert!(Aabb::from_ranges((0.0, 1.0), (0.0, 0.0), (0.0, 1.0))
            .validate()
            .is_err());
        assert!(b.contains(&Vec3::new(1.0, 0.5, 1.0)) && !b.contains(&Vec3::new(0.9, 0.0, 0.5)));
    }

    #[test]
    fn obb_rotated_45_degrees() {
        // A 2 × 2 × 2 cube at (5, 0, 1) turned 45°: its corner points at −x, at x = 5 − √2.
        let b = Obb::with_yaw(
            Vec3::new(5.0, 0.0, 1.0),
            Vec3::new(1.0, 1.0, 1.0),
            45f64.to_radians(),
        );
        let h = b
            .intersect(&ray([0.0, 0.0, 1.0], [1.0, 0.0, 0.0]), 10.0)
            .unwrap();
        assert!((h.t - (5.0 - 2f64.sqrt())).abs() < 1e-12);
        // A beam at y = 0.5 meets the face from the corner (5 − √2, 0) to (5, √2).
        let h = b
            .intersect(&ray([0.0, 0.5, 1.0], [1.0, 0.0, 0.0]), 10.0)
            .unwrap();
        assert!((h.t - (5.0 - 2f64.sqrt() + 0.5)).abs() < 1e-12);
        let s = 0.5f64.sqrt();
        assert!((h.normal - Vec3::new(-s, s, 0.0)).norm() < 1e-12);
        // From inside it exits through the far face.
        let h = b
            .intersect(&ray([5.0, 0.0, 1.0], [1.0, 0.0, 0.0]), 10.0)
            .unwrap();
        assert!((h.t - 2f64.sqrt()).abs() < 1e-12);
        assert!((b.distance(&Vec3::new(0.0, 0.0, 1.0)) - (5.0 - 2f64.sqrt())).abs() < 1e-12);
        let bb = b.bounding_box();
        assert!((bb.max.x - (5.0 + 2f64.sqrt())).abs() < 1e-12 && (bb.max.z - 2.0).abs() < 1e-12);
    }
}
