//! Endpoints from the laser frame to the map: `T ⊗ dᵢ` (docs/design.md §3.2, eq. (4); eq. (5)
//! for `∂(T ⊗ dᵢ)/∂T`) and the down-projection of the 2D baseline (§14.1, eq. (35)).
//!
//! Entry points: [`PlanarPose`] (T = (x, y, ψ), with [`PlanarPose::transform`] and
//! [`PlanarPose::jacobian`]), [`stabilized_from_laser`], [`points_in_stabilized`],
//! [`project_to_map`], [`down_project`].
//!
//! The *stabilized* frame is `base_link` with roll and pitch removed (hector's
//! `base_stabilized`): origin at the base, z up, x along the vehicle's heading. A laser point
//! there is `d'ᵢ = Ry(θ)·Rx(φ)·(base_from_laser·dᵢ) = (dxᵢ, dyᵢ, dzᵢ)`, and
//! `map_from_base = Trans(x, y, z) · Rz(ψ) · Ry(θ) · Rx(φ)` turns it into
//! `T ⊗ dᵢ = (x + cos ψ·dxᵢ − sin ψ·dyᵢ, y + sin ψ·dxᵢ + cos ψ·dyᵢ, z + dzᵢ)`.

use crate::math::{iso3_from_xyz_rpy, Iso3, Vec3};
use crate::scan::{Attitude, FilterConfig};
use nalgebra::{Matrix2x3, Point3};
use serde::{Deserialize, Serialize};

/// The registered part of the pose, T = (x, y, ψ): `map_from_base` without z, roll, pitch.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct PlanarPose {
    /// Base x in the map frame (m).
    pub x: f64,
    /// Base y in the map frame (m).
    pub y: f64,
    /// Yaw ψ about the map z axis (rad).
    pub yaw: f64,
}

impl PlanarPose {
    /// A pose from its parts (m, m, rad).
    pub fn new(x: f64, y: f64, yaw: f64) -> Self {
        Self { x, y, yaw }
    }

    /// `T ⊗ d` for a point in the stabilized frame, with the base at height `z` (m, map frame).
    pub fn transform(&self, point_in_stabilized: &Vec3, z: f64) -> Vec3 {
        self.with_trig().apply(point_in_stabilized, z)
    }

    /// `∂(T ⊗ d)/∂T`: the x and y rows of the derivative w.r.t. (x, y, ψ) (z does not depend on T).
    pub fn jacobian(&self, point_in_stabilized: &Vec3) -> Matrix2x3<f64> {
        let (dx_dyaw, dy_dyaw) = self.with_trig().yaw_partials(point_in_stabilized);
        Matrix2x3::new(1.0, 0.0, dx_dyaw, 0.0, 1.0, dy_dyaw)
    }

    /// T with sin ψ and cos ψ taken once, for transforming many points.
    #[inline]
    pub fn with_trig(&self) -> PlanarTransform {
        let (sin, cos) = self.yaw.sin_cos();
        PlanarTransform {
            x: self.x,
            y: self.y,
            sin,
            cos,
        }
    }

    /// The full `map_from_base` = Trans(x, y, z) · Rz(ψ) · Ry(θ) · Rx(φ).
    pub fn map_from_base(&self, z: f64, attitude: &Attitude) -> Iso3 {
        iso3_from_xyz_rpy(self.x, self.y, z, attitude.roll, attitude.pitch, self.yaw)
    }
}

/// A [`PlanarPose`] with its yaw's sine and cosine ([`PlanarPose::with_trig`]): `T ⊗ d` and
/// its ψ derivative without a `sin_cos` per point (the matcher's inner loop).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanarTransform {
    x: f64,
    y: f64,
    sin: f64,
    cos: f64,
}

impl PlanarTransform {
    /// `T ⊗ d = (x + cos ψ·dx − sin ψ·dy, y + sin ψ·dx + cos ψ·dy, z + dz)`.
    #[inline]
    pub fn apply(&self, d: &Vec3, z: f64) -> Vec3 {
        let (s, c) = (self.sin, self.cos);
        Vec3::new(
            self.x + c * d.x - s * d.y,
            self.y + s * d.x + c * d.y,
            z + d.z,
        )
    }

    /// `∂(T ⊗ d)/∂ψ`, x and y: `(−sin ψ·dx − cos ψ·dy, cos ψ·dx − sin ψ·dy)`.
    #[inline]
    pub fn yaw_partials(&self, d: &Vec3) -> (f64, f64) {
        let (s, c) = (self.sin, self.cos);
        (-s * d.x - c * d.y, c * d.x - s * d.y)
    }
}

/// `stabilized_from_laser` = Ry(θ) · Rx(φ) · `base_from_laser`.
pub fn stabilized_from_laser(attitude: &Attitude, base_from_laser: &Iso3) -> Iso3 {
    let tilt = iso3_from_xyz_rpy(0.0, 0.0, 0.0, attitude.roll, attitude.pitch, 0.0);
    tilt * base_from_laser
}

/// Laser-frame points `dᵢ` as `d'ᵢ` in the stabilized frame (the input of the matcher).
pub fn points_in_stabilized(
    points_in_laser: &[Vec3],
    attitude: &Attitude,
    base_from_laser: &Iso3,
) -> Vec<Vec3> {
    let t = stabilized_from_laser(attitude, base_from_laser);
    points_in_laser
        .iter()
        .map(|d| (t * Point3::from(*d)).coords)
        .collect()
}

/// `T ⊗ d'ᵢ` for every point: stabilized frame → map frame, base at height `z` (m).
pub fn project_to_map(points_in_stabilized: &[Vec3], pose: &PlanarPose, z: f64) -> Vec<Vec3> {
    let t = pose.with_trig();
    points_in_stabilized.iter().map(|d| t.apply(d, z)).collect()
}

/// The 2D baseline's down-projection (docs/design.md §14.1, eq. (35)): keeps the stabilized
/// points whose height relative to the laser origin lies in [`laser_z_min_value`,
/// `laser_z_max_value`] and flattens them (z = 0), so they can be matched and mapped in 2D.
///
/// [`laser_z_min_value`]: FilterConfig::laser_z_min_value
/// [`laser_z_max_value`]: FilterConfig::laser_z_max_value
pub fn down_project(
    points_in_stabilized: &[Vec3],
    stabilized_from_laser: &Iso3,
    config: &FilterConfig,
) -> Vec<Vec3> {
    let laser_z = stabilized_from_laser.translation.vector.z;
    let band = config.laser_z_min_value..=config.laser_z_max_value;
    points_in_stabilized
        .iter()
        .filter(|d| band.contains(&(d.z - laser_z)))
        .map(|d| Vec3::new(d.x, d.y, 0.0))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn attitude(roll: f64, pitch: f64) -> Attitude {
        Attitude {
            roll,
            pitch,
            ..Default::default()
        }
    }

    #[test]
    fn transform_equals_full_chain() {
        let att = attitude(0.12, -0.2);
        let base_from_laser = iso3_from_xyz_rpy(0.1, -0.05, 0.2, 0.0, 0.05, 0.3);
        let pose = PlanarPose::new(1.5, -2.0, 0.8);
        let z = 1.3;
        let d = Vec3::new(2.0, -0.7, 0.0);
        let chain = pose.map_from_base(z, &att) * base_from_laser * Point3::from(d);
        let stab = points_in_stabilized(&[d], &att, &base_from_laser);
        let ours = project_to_map(&stab, &pose, z)[0];
        assert!((ours - chain.coords).norm() < 1e-12, "{ours} vs {chain}");
    }

    #[test]
    fn jacobian_matches_finite_differences() {
        let pose = PlanarPose::new(0.3, 0.4, 2.1);
        let d = Vec3::new(1.7, -2.2, 0.4);
        let j = pose.jacobian(&d);
        let h = 1e-6;
        for k in 0..3 {
            let mut p = [pose.x, pose.y, pose.yaw];
            p[k] += h;
            let plus = PlanarPose::new(p[0], p[1], p[2]).transform(&d, 0.0);
            p[k] -= 2.0 * h;
            let minus = PlanarPose::new(p[0], p[1], p[2]).transform(&d, 0.0);
            let fd = (plus - minus) / (2.0 * h);
            assert!((fd.x - j[(0, k)]).abs() < 1e-8 && (fd.y - j[(1, k)]).abs() < 1e-8);
            assert!(fd.z.abs() < 1e-12);
        }
    }

    #[test]
    fn down_projection_keeps_the_z_band() {
        // Pitched 30° nose-down: beams ahead go down, beams behind go up.
        let att = attitude(0.0, 30f64.to_radians());
        let base_from_laser = iso3_from_xyz_rpy(0.0, 0.0, 0.5, 0.0, 0.0, 0.0);
        let laser = [
            Vec3::new(1.0, 0.0, 0.0),
            Vec3::new(4.0, 0.0, 0.0),
            Vec3::new(-3.0, 0.0, 0.0),
        ];
        let t = stabilized_from_laser(&att, &base_from_laser);
        let stab = points_in_stabilized(&laser, &att, &base_from_laser);
        assert!((stab[1].z - t.translation.vector.z + 2.0).abs() < 1e-12); // 4·sin 30° below
        let kept = down_project(&stab, &t, &FilterConfig::default());
        assert_eq!(kept.len(), 1);
        assert!((kept[0].x - stab[0].x).abs() < 1e-12 && kept[0].z == 0.0);
    }
}
