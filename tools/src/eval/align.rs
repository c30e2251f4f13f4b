//! Least-squares rigid alignment of two point sets (Umeyama 1991, the SVD form of Horn's
//! absolute orientation), as evo's `--align` does without scale: find `reference_from_estimate`
//! minimizing `Σ ‖yᵢ − (R xᵢ + t)‖²`.
//!
//! Entry points: [`align_se3`], [`apply_alignment`].

use super::Matched;
use nalgebra::{Rotation3, Translation3};
use octoslam::math::{Iso3, Mat3, UnitQuat, Vec3};
use octoslam::{Error, Result};

/// The rigid transform `reference_from_estimate` that best maps the estimated positions onto the
/// reference positions of `matched` (no scale).
///
/// The reflection case is handled (Umeyama's S matrix), so the result is always a rotation.
/// Planar trajectories (all points in one plane) are fine; collinear ones are not.
///
/// # Errors
/// [`Error::InvalidArgument`] for fewer than 3 pairs or when the points are (nearly) collinear,
/// so that the rotation about their line is undetermined.
pub fn align_se3(matched: &[Matched]) -> Result<Iso3> {
    if matched.len() < 3 {
        return Err(Error::invalid(format!(
            "SE(3) alignment needs at least 3 matched poses, got {}",
            matched.len()
        )));
    }
    let n = matched.len() as f64;
    let xs: Vec<Vec3> = matched
        .iter()
        .map(|m| m.estimate.translation.vector)
        .collect();
    let ys: Vec<Vec3> = matched
        .iter()
        .map(|m| m.reference.translation.vector)
        .collect();
    let mean_x = xs.iter().sum::<Vec3>() / n;
    let mean_y = ys.iter().sum::<Vec3>() / n;
    // Σ_xy = 1/n Σ (y − μy)(x − μx)ᵀ   (Umeyama eq. 38)
    let sigma: Mat3 = xs
        .iter()
        .zip(&ys)
        .map(|(x, y)| (y - mean_y) * (x - mean_x).transpose())
        .sum::<Mat3>()
        / n;
    let svd = sigma.svd(true, true);
    let (u, v_t) = match (svd.u, svd.v_t) {
        (Some(u), Some(v_t)) => (u, v_t),
        _ => return Err(Error::invalid("SVD of the alignment covariance failed")),
    };
    let d = svd.singular_values;
    let mut sorted = [d[0], d[1], d[2]];
    sorted.sort_by(|a, b| b.total_cmp(a));
    if !(sorted[0] > 0.0 && sorted[1] > 1e-12 * sorted[0]) {
        return Err(Error::invalid(
            "SE(3) alignment: the matched positions are collinear (rotation undetermined)",
        ));
    }
    let smallest_index = d.imin();
    // S = diag(1, 1, det(U)·det(V)) on the smallest singular value (eq. 39–43).
    let mut s = Mat3::identity();
    if u.determinant() * v_t.determinant() < 0.0 {
        s[(smallest_index, smallest_index)] = -1.0;
    }
    let r = u * s * v_t;
    let t = mean_y - r * mean_x;
    let rotation = UnitQuat::from_rotation_matrix(&Rotation3::from_matrix_unchecked(r));
    Ok(Iso3::from_parts(Translation3::from(t), rotation))
}

/// Applies `reference_from_estimate` to every estimated pose (the reference stays as it is).
pub fn apply_alignment(matched: &[Matched], reference_from_estimate: &Iso3) -> Vec<Matched> {
    matched
        .iter()
        .map(|m| Matched {
            estimate: reference_from_estimate * m.estimate,
            ..*m
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use octoslam::math::iso3_from_xyz_rpy;

    fn spiral(k: usize) -> Iso3 {
        let f = k as f64 * 0.3;
        iso3_from_xyz_rpy(2.0 * f.cos(), 1.5 * f.sin(), 0.1 * f, 0.0, 0.0, f)
    }

    #[test]
    fn recovers_a_known_se3() {
        let known = iso3_from_xyz_rpy(1.5, -2.0, 0.7, 0.2, -0.3, 2.5);
        let matched: Vec<Matched> = (0..40)
            .map(|k| Matched {
                stamp: k as f64,
                estimate: known.inverse() * spiral(k),
                reference: spiral(k),
            })
            .collect();
        let found = align_se3(&matched).unwrap();
        assert!((found.translation.vector - known.translation.vector).norm() < 1e-9);
        assert!(found.rotation.angle_to(&known.rotation) < 1e-9);
        for m in apply_alignment(&matched, &found) {
            assert!((m.estimate.translation.vector - m.reference.translation.vector).norm() < 1e-9);
        }
    }

    #[test]
    fn planar_trajectory_with_yaw_offset() {
        // z = 0 everywhere (a CARMEN log): rank-2 covariance, still a unique rotation about z.
        let known = iso3_from_xyz_rpy(3.0, 1.0, 0.0, 0.0, 0.0, -1.2);
        let matched: Vec<Matched> = (0..30)
            .map(|k| {
                let f = k as f64;
                let p = iso3_from_xyz_rpy(f * 0.2, (f * 0.4).sin(), 0.0, 0.0, 0.0, 0.0);
                Matched {
                    stamp: f,
                    estimate: p,
                    reference: known * p,
                }
            })
            .collect();
        let found = align_se3(&matched).unwrap();
        assert!((found.translation.vector - known.translation.vector).norm() < 1e-9);
        assert!(found.rotation.angle_to(&known.rotation) < 1e-9);
    }

    #[test]
    fn degenerate_inputs_are_errors() {
        let line: Vec<Matched> = (0..10)
            .map(|k| {
                let p = iso3_from_xyz_rpy(k as f64, 0.0, 0.0, 0.0, 0.0, 0.0);
                Matched {
                    stamp: 0.0,
                    estimate: p,
                    reference: p,
                }
            })
            .collect();
        assert!(align_se3(&line).is_err());
        assert!(align_se3(&line[..2]).is_err());
    }
}
