//! Coarse-to-fine matching over the map's L levels (hector's pyramid; in the octree, depths
//! 16 − (L − 1), …, 16), each level starting from the previous result.
//!
//! Entry point: [`match_scan`].

use super::covariance::{covariance_from_hessian, hessian_eigenvalues, residual_variance};
use super::gauss_newton::refine_on_level;
use super::{InterpolatedMap, MatchResult, MatcherConfig, PlanarPose, StabilizedScan};
use crate::math::wrap_angle;
use crate::{Error, Result};

/// Registers `scan` against `map` starting from `initial` (the last pose, or a motion prior's
/// prediction): GN on levels L−1 … 0, then H, Σ and the residual at the returned pose.
///
/// # Errors
/// [`Error::Config`] if `config` does not validate; [`Error::Rejected`] if the scan has no
/// endpoints, `z` or `initial` is non-finite, or the map has no levels. A scan that the map
/// cannot constrain is *not* an error: the pose then stays put and `points_used` tells.
pub fn match_scan<M: InterpolatedMap + ?Sized>(
    map: &M,
    scan: &StabilizedScan<'_>,
    initial: &PlanarPose,
    config: &MatcherConfig,
) -> Result<MatchResult> {
    config.validate()?;
    check_input(map, scan, initial)?;
    let levels = map.levels();
    let mut iterations_per_level = vec![0; levels];
    let mut pose = *initial;
    let mut finest = None;
    for level in (0..levels).rev() {
        let out = refine_on_level(map, scan, pose, level, config);
        pose = out.pose;
        iterations_per_level[level] = out.steps;
        finest = Some(out.equations);
    }
    let eq = finest.expect("levels >= 1 was checked");
    pose.yaw = wrap_angle(pose.yaw);
    let sigma2 = match config.residual_sigma {
        Some(sigma) => sigma * sigma,
        None => residual_variance(eq.sum_squared_residual, eq.points_sampled),
    };
    let final_residual = if eq.points_sampled == 0 {
        0.0
    } else {
        (eq.sum_squared_residual / eq.points_sampled as f64).sqrt()
    };
    Ok(MatchResult {
        pose,
        covariance: covariance_from_hessian(&eq.hessian, sigma2),
        iterations_per_level,
        final_residual,
        eigenvalues: hessian_eigenvalues(&eq.hessian),
        points_used: eq.points_informative,
    })
}

fn check_input<M: InterpolatedMap + ?Sized>(
    map: &M,
    scan: &StabilizedScan<'_>,
    initial: &PlanarPose,
) -> Result<()> {
    if scan.points_in_stabilized.is_empty() {
        return Err(Error::Rejected("matching: scan has no endpoints".into()));
    }
    let finite = [scan.z, initial.x, initial.y, initial.yaw];
    if !finite.iter().all(|v| v.is_finite()) {
        return Err(Error::Rejected(format!(
            "matching: non-finite start (x {}, y {}, yaw {}, z {})",
            initial.x, initial.y, initial.yaw, scan.z
        )));
    }
    if map.levels() == 0 {
        return Err(Error::Rejected("matching: map has no levels".into()));
    }
    Ok(())
}
