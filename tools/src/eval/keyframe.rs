//! Relative pose error between consecutive keyframes against a corrected log (Kümmerle et al.
//! 2009, "On measuring the accuracy of SLAM algorithms"): for every pair of consecutive matched
//! poses `(i, i+1)`, the relation `δ = x_i⁻¹ x_{i+1}` of the estimate is compared with that of the
//! corrected poses, `ε = δ_ref⁻¹ δ_est`; translational error `‖t(ε)‖` (m), rotational `∠ε` (deg),
//! each reported as mean ± std.
//!
//! Entry points: [`keyframe_error`], [`KeyframeError`].

use super::{ErrorStats, Matched};
use octoslam::{Error, Result};

/// The keyframe relative error of a trajectory.
#[derive(Debug, Clone, PartialEq)]
pub struct KeyframeError {
    /// Translational error (m): mean, std (population) and the rest of [`ErrorStats`].
    pub translation: ErrorStats,
    /// Rotational error (deg).
    pub rotation_deg: ErrorStats,
}

/// The error over consecutive pairs of `matched` (in stamp order; estimate vs corrected poses).
///
/// # Errors
/// [`Error::InvalidArgument`] for fewer than 2 poses; [`Error::NonFinite`] for non-finite poses.
pub fn keyframe_error(matched: &[Matched]) -> Result<KeyframeError> {
    if matched.len() < 2 {
        return Err(Error::invalid(format!(
            "keyframe error needs at least 2 matched poses, got {}",
            matched.len()
        )));
    }
    let (mut trans, mut rot) = (Vec::new(), Vec::new());
    for w in matched.windows(2) {
        let reference = w[0].reference.inverse() * w[1].reference;
        let estimate = w[0].estimate.inverse() * w[1].estimate;
        let e = reference.inverse() * estimate;
        trans.push(e.translation.vector.norm());
        rot.push(e.rotation.angle().to_degrees());
    }
    Ok(KeyframeError {
        translation: ErrorStats::new(&trans)?,
        rotation_deg: ErrorStats::new(&rot)?,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use octoslam::math::iso3_from_xyz_rpy;

    #[test]
    fn hand_computed_pairs() {
        let planar =
            |x: f64, y: f64, deg: f64| iso3_from_xyz_rpy(x, y, 0.0, 0.0, 0.0, deg.to_radians());
        // Reference: 1 m forward per step, no turn. Estimate: a global offset (ignored by a
        // relative measure), step 1 is 1.02 m, step 2 turns an extra 2°.
        let offset = planar(10.0, -3.0, 30.0);
        let reference = [
            planar(0.0, 0.0, 0.0),
            planar(1.0, 0.0, 0.0),
            planar(2.0, 0.0, 0.0),
        ];
        let estimate = [
            offset * planar(0.0, 0.0, 0.0),
            offset * planar(1.02, 0.0, 0.0),
            offset * planar(2.02, 0.0, 2.0),
        ];
        let matched: Vec<Matched> = (0..3)
            .map(|k| Matched {
                stamp: k as f64,
                estimate: estimate[k],
                reference: reference[k],
            })
            .collect();
        let e = keyframe_error(&matched).unwrap();
        assert_eq!(e.translation.count, 2);
        assert!(
            (e.translation.mean - 0.01).abs() < 1e-9,
            "{:?}",
            e.translation
        ); // (0.02 + 0)/2
        assert!((e.translation.std - 0.01).abs() < 1e-9);
        assert!(
            (e.rotation_deg.mean - 1.0).abs() < 1e-9 && (e.rotation_deg.std - 1.0).abs() < 1e-9
        );
        assert!(keyframe_error(&matched[..1]).is_err());
    }
}
