//! [`octoslam_point3f`]: the 3-D point / direction passed by value across the C ABI.

use crate::octree::Point3f;

/// A point or a direction in the map frame (m), OctoMap's `point3d` (three `float`s).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct octoslam_point3f {
    /// x (m).
    pub x: f32,
    /// y (m).
    pub y: f32,
    /// z (m).
    pub z: f32,
}

impl From<octoslam_point3f> for Point3f {
    fn from(p: octoslam_point3f) -> Self {
        [p.x, p.y, p.z]
    }
}

impl From<Point3f> for octoslam_point3f {
    fn from(p: Point3f) -> Self {
        octoslam_point3f {
            x: p[0],
            y: p[1],
            z: p[2],
        }
    }
}
