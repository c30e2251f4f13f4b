//! [`octoslam_estimate`]: what `octoslam_slam_process()` returns for one scan, converted from
//! [`crate::slam::Estimate`]. This is the one flattening of an estimate: the C++ facade receives
//! the same struct through the cxx bridge (`crate::bridge`).

use super::slam_config::octoslam_planar_pose;
use crate::slam::Estimate;

/// The pose of the base at one scan, its uncertainty and what the pipeline did on the way.
///
/// `map_from_base` = Trans(x, y, z) · Rz(yaw) · Ry(pitch) · Rx(roll): (x, y, yaw) registered,
/// z from the altitude reading, roll and pitch from the attitude. It is given twice: as a
/// translation and a unit quaternion, and as a 4×4 homogeneous matrix.
///
/// Output structs keep their layout within a major version (`OCTOSLAM_VERSION_MAJOR`).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct octoslam_estimate {
    /// The scan's stamp (s).
    pub stamp: f64,
    /// Translation of `map_from_base`: x, y, z (m).
    pub map_from_base_xyz: [f64; 3],
    /// Rotation of `map_from_base` as a unit quaternion x, y, z, w.
    pub map_from_base_quat_xyzw: [f64; 4],
    /// `map_from_base` as a 4×4 homogeneous matrix, row-major: element (r, c) at `4 * r + c`;
    /// a point in the base frame p maps to `M · (p, 1)`.
    pub map_from_base_matrix: [f64; 16],
    /// The registered part T = (x, y, yaw) (m, m, rad; yaw in (−π, π]).
    pub pose: octoslam_planar_pose,
    /// Covariance of (x, y, yaw), row-major 3×3 (m², m·rad, rad²): σ²·H⁻¹ of the match.
    pub covariance: [f64; 9],
    /// Eigenvalues of the match's Hessian H, ascending; a near-zero one marks a direction the
    /// scan does not constrain (a corridor).
    pub hessian_eigenvalues: [f64; 3],
    /// Whether this scan was inserted into the map.
    pub mapped: bool,
    /// Endpoints given to the matcher.
    pub points_matched: usize,
    /// Endpoints that constrained the match (non-zero map gradient).
    pub points_used: usize,
    /// Beams that did not become endpoints (NaN, ±inf, outside the scan's or the configured
    /// limits, decimated), all reasons together.
    pub beams_skipped: usize,
    /// RMS of `1 − M(T ⊗ dᵢ)` at the returned pose on the finest level.
    pub final_residual: f64,
    /// Wall-clock time of beam filtering and projection (s).
    pub filter_seconds: f64,
    /// Wall-clock time of the scan match (s).
    pub matching_seconds: f64,
    /// Wall-clock time of the map insertion (s; 0 when not mapped).
    pub mapping_seconds: f64,
}

impl From<&Estimate> for octoslam_estimate {
    fn from(e: &Estimate) -> Self {
        let iso = &e.map_from_base;
        let t = iso.translation.vector;
        let q = iso.rotation.coords; // nalgebra stores (i, j, k, w)
        let m = iso.to_homogeneous();
        let d = &e.diagnostics;
        octoslam_estimate {
            stamp: e.stamp,
            map_from_base_xyz: [t.x, t.y, t.z],
            map_from_base_quat_xyzw: [q.x, q.y, q.z, q.w],
            map_from_base_matrix: std::array::from_fn(|i| m[(i / 4, i % 4)]),
            pose: e.pose.into(),
            covariance: std::array::from_fn(|i| e.covariance[(i / 3, i % 3)]),
            hessian_eigenvalues: [d.eigenvalues.x, d.eigenvalues.y, d.eigenvalues.z],
            mapped: d.mapped,
            points_matched: d.points_matched,
            points_used: d.points_used,
            beams_skipped: d.skipped.total(),
            final_residual: d.final_residual,
            filter_seconds: d.times.filter.as_secs_f64(),
            matching_seconds: d.times.matching.as_secs_f64(),
            mapping_seconds: d.times.mapping.as_secs_f64(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::{iso3_from_xyz_rpy, Mat3, Vec3};
    use crate::scan::PlanarPose;
    use crate::slam::Diagnostics;

    #[test]
    fn matrix_quaternion_and_covariance_are_row_major_and_agree() {
        let iso = iso3_from_xyz_rpy(1.0, 2.0, 0.5, 0.1, -0.2, 0.7);
        let cov = Mat3::new(1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0);
        let e = Estimate {
            stamp: 3.0,
            map_from_base: iso,
            pose: PlanarPose::new(1.0, 2.0, 0.7),
            covariance: cov,
            diagnostics: Diagnostics::default(),
        };
        let c = octoslam_estimate::from(&e);
        assert_eq!(c.covariance[1], 2.0);
        assert_eq!(c.covariance[3], 4.0);
        assert_eq!(&c.map_from_base_matrix[12..], &[0.0, 0.0, 0.0, 1.0]);
        assert_eq!(c.map_from_base_matrix[3], 1.0);
        assert_eq!(c.map_from_base_matrix[7], 2.0);
        assert_eq!(c.map_from_base_matrix[11], 0.5);
        let p = Vec3::new(0.3, -0.4, 0.9);
        let mapped = iso * nalgebra::Point3::from(p);
        let m = &c.map_from_base_matrix;
        for r in 0..3 {
            let v = m[4 * r] * p.x + m[4 * r + 1] * p.y + m[4 * r + 2] * p.z + m[4 * r + 3];
            assert!((v - mapped[r]).abs() < 1e-12);
        }
        let [x, y, z, w] = c.map_from_base_quat_xyzw;
        let q = nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(w, x, y, z));
        assert!(q.angle_to(&iso.rotation) < 1e-12);
    }
}
