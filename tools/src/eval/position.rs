//! The paper's error measure (Fig. 2): per trial, the root mean squared Euclidean distance between
//! the true and the localized position over all scans.
//!
//! Entry points: [`position_errors`], [`position_rmse`].

use super::{ErrorStats, Matched};
use octoslam::Result;

/// `‖p_estimate − p_reference‖` (m) for every matched pose, in 3D (x, y and z). No alignment:
/// both trajectories are in the map frame, which the SLAM anchors at the first pose.
pub fn position_errors(matched: &[Matched]) -> Vec<f64> {
    matched
        .iter()
        .map(|m| (m.estimate.translation.vector - m.reference.translation.vector).norm())
        .collect()
}

/// RMSE (m) of [`position_errors`].
///
/// # Errors
/// [`octoslam::Error::InvalidArgument`] for no poses; [`octoslam::Error::NonFinite`] when a pose is
/// not finite.
pub fn position_rmse(matched: &[Matched]) -> Result<f64> {
    Ok(ErrorStats::new(&position_errors(matched))?.rmse)
}

#[cfg(test)]
mod tests {
    use super::*;
    use octoslam::math::iso3_from_xyz_rpy;

    #[test]
    fn hand_computed_rmse() {
        let at = |x: f64, y: f64, z: f64| iso3_from_xyz_rpy(x, y, z, 0.0, 0.0, 0.3);
        // errors 0.3-0.4-0 triangle → 0.5, then 0, then (0, 0, 1) → 1: RMSE √((0.25 + 0 + 1)/3).
        let matched = [
            Matched {
                stamp: 0.0,
                estimate: at(1.3, 2.4, 0.0),
                reference: at(1.0, 2.0, 0.0),
            },
            Matched {
                stamp: 1.0,
                estimate: at(5.0, 5.0, 1.0),
                reference: at(5.0, 5.0, 1.0),
            },
            Matched {
                stamp: 2.0,
                estimate: at(0.0, 0.0, 2.0),
                reference: at(0.0, 0.0, 1.0),
            },
        ];
        let e = position_errors(&matched);
        assert!((e[0] - 0.5).abs() < 1e-12 && e[1] == 0.0 && (e[2] - 1.0).abs() < 1e-12);
        let rmse = position_rmse(&matched).unwrap();
        assert!((rmse - (1.25f64 / 3.0).sqrt()).abs() < 1e-12);
        assert!(position_rmse(&[]).is_err());
    }
}
