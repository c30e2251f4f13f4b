//! The pose and vector types used everywhere (SI units: m, rad), and `floor_i64`, the
//! branch-free floor that both the octree's key arithmetic and the matcher's interpolation use.
//!
//! Poses are named after their frames: `map_from_base` maps a point in the base frame to the
//! map frame (`point_in_map = map_from_base * point_in_base`).

/// A 3D vector or point in f64 (m).
pub type Vec3 = nalgebra::Vector3<f64>;
/// A 2D vector or point in f64 (m).
pub type Vec2 = nalgebra::Vector2<f64>;
/// A 3×3 matrix in f64.
pub type Mat3 = nalgebra::Matrix3<f64>;
/// A rigid 3D transform (rotation + translation).
pub type Iso3 = nalgebra::Isometry3<f64>;
/// A 3D rotation as a unit quaternion.
pub type UnitQuat = nalgebra::UnitQuaternion<f64>;
/// A rigid 2D transform (rotation + translation).
pub type Iso2 = nalgebra::Isometry2<f64>;

/// Builds `Trans(x, y, z) · Rz(yaw) · Ry(pitch) · Rx(roll)` (REP 103 roll/pitch/yaw).
pub fn iso3_from_xyz_rpy(x: f64, y: f64, z: f64, roll: f64, pitch: f64, yaw: f64) -> Iso3 {
    Iso3::from_parts(
        nalgebra::Translation3::new(x, y, z),
        UnitQuat::from_euler_angles(roll, pitch, yaw),
    )
}

/// Wraps an angle to (-π, π].
pub fn wrap_angle(a: f64) -> f64 {
    let mut w = a.rem_euclid(std::f64::consts::TAU);
    if w > std::f64::consts::PI {
        w -= std::f64::consts::TAU;
    }
    w
}

/// `x.floor() as i64` without a call or a branch (the baseline x86-64 target has no rounding
/// instruction, so `f64::floor` calls libm, whose branches on the sign of `x` are mispredicted
/// for random points and stall the searches after them). Equal for every non-NaN `x`.
///
/// It lives here, not in the octree, because two layers need the same floor: the octree's
/// coordinate → key conversion (`octree::KeySpace`) and the matcher's lattice interpolation
/// (`matching::map_access`, `matching::octree_map`); neither should reach into the other.
#[inline]
pub(crate) fn floor_i64(x: f64) -> i64 {
    let t = x as i64; // toward zero, saturating
    t.saturating_sub(i64::from(t as f64 > x))
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    #[test]
    fn inline_floor_equals_libm_floor() {
        let mut r = rand::rngs::StdRng::seed_from_u64(3);
        let special = [
            0.0,
            -0.5,
            0.5,
            -1.0,
            1.0,
            -1e-300,
            4503599627370495.5,
            -4503599627370495.5,
        ];
        let special = special
            .into_iter()
            .chain([2f64.powi(52), -2f64.powi(60), 1e300, -1e300]);
        let random: Vec<f64> = (0..100_000).map(|_| f64::from_bits(r.random())).collect();
        let scaled: Vec<f64> = (0..100_000).map(|_| r.random_range(-1e6..1e6)).collect();
        for x in special.chain(random).chain(scaled).filter(|x| !x.is_nan()) {
            assert_eq!(floor_i64(x), x.floor() as i64, "{x:e}");
        }
        assert_eq!(floor_i64(f64::NEG_INFINITY), i64::MIN);
    }

    #[test]
    fn rpy_matches_rz_ry_rx() {
        let (r, p, y) = (0.1, -0.2, 0.7);
        let t = iso3_from_xyz_rpy(1.0, 2.0, 3.0, r, p, y);
        let rz = nalgebra::Rotation3::from_axis_angle(&Vec3::z_axis(), y);
        let ry = nalgebra::Rotation3::from_axis_angle(&Vec3::y_axis(), p);
        let rx = nalgebra::Rotation3::from_axis_angle(&Vec3::x_axis(), r);
        let d = Vec3::new(0.3, -0.4, 0.5);
        let expect = Vec3::new(1.0, 2.0, 3.0) + rz * ry * rx * d;
        assert!((t * nalgebra::Point3::from(d) - nalgebra::Point3::from(expect)).norm() < 1e-12);
    }

    #[test]
    fn wrap_angle_range() {
        assert!((wrap_angle(3.0 * std::f64::consts::PI) - std::f64::consts::PI).abs() < 1e-12);
        assert!((wrap_angle(-0.5) + 0.5).abs() < 1e-15);
    }
}
