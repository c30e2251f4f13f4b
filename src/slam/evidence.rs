//! Evidence by novelty (docs/design.md §4.6, eq. (57)): how much of OctoMap's per-scan
//! log-odds a mapped scan adds, from how far its endpoints moved since the last mapped scan.
//!
//! OctoMap's update treats every scan as an independent observation of the cells it hits. A
//! 2D scanner at 40 Hz sees nearly the same cells from nearly the same pose forty times a
//! second, with the same pose error in each, so under constant mapping the walls saturate
//! within a few scans of where they were first seen and the map keeps that error; weighing a
//! scan by how much of it is new keeps the cells' log-odds a measure of how often a surface
//! was hit, over a stretch of the flight long enough to average the poses.
//!
//! Entry points: [`evidence_fraction`], [`weigh`].

use super::MappedAt;
use crate::config::MapConfig;
use crate::math::{wrap_angle, Vec3};
use crate::octree::{probability, OccupancyParams, PreparedInsert};
use crate::Result;

/// Eq. (57): the share k ∈ [`MapConfig::evidence_min_fraction`], 1] of the log-odds a scan
/// mapped `here` adds, after the scan mapped at `last` (`None`: the first, k = 1).
/// `points_in_stabilized` are the scan's endpoints relative to the base (m); their mean
/// horizontal range r̄ is the lever arm of a turn or tilt:
/// δ = ‖Δ(x, y)‖ + |Δz| + r̄·(|Δψ| + |Δφ| + |Δθ|),  k = δ / `evidence_distance`.
pub(super) fn evidence_fraction(
    here: &MappedAt,
    last: Option<&MappedAt>,
    points_in_stabilized: &[Vec3],
    config: &MapConfig,
) -> f64 {
    let reference = config.evidence_distance;
    let Some(last) = last.filter(|_| reference > 0.0) else {
        return 1.0;
    };
    let lever = mean_horizontal_range(points_in_stabilized);
    let turned = wrap_angle(here.pose.yaw - last.pose.yaw).abs()
        + wrap_angle(here.roll - last.roll).abs()
        + wrap_angle(here.pitch - last.pitch).abs();
    let moved = (here.pose.x - last.pose.x).hypot(here.pose.y - last.pose.y)
        + (here.z - last.z).abs()
        + lever * turned;
    let k = moved / reference;
    if k.is_finite() {
        k.clamp(config.evidence_min_fraction, 1.0)
    } else {
        1.0
    }
}

/// r̄ (m): the mean horizontal distance of the endpoints from the base, 0 without any.
fn mean_horizontal_range(points: &[Vec3]) -> f64 {
    if points.is_empty() {
        return 0.0;
    }
    let sum: f64 = points.iter().map(|p| p.x.hypot(p.y)).sum();
    sum / points.len() as f64
}

/// `prepared`, a batch made with the tree's `params`, re-weighted to add `fraction` of their
/// log-odds (eq. (57)); `fraction` = 1 returns it as it is.
pub(super) fn weigh(
    mut prepared: PreparedInsert,
    params: &OccupancyParams,
    fraction: f64,
) -> Result<PreparedInsert> {
    if fraction < 1.0 {
        let scaled = scaled_params(params, fraction)?;
        prepared.set_log_odds(scaled.prob_hit_log, scaled.prob_miss_log);
    }
    Ok(prepared)
}

/// `params` with the hit and miss log-odds scaled by `fraction` (eq. (57)), set through their
/// probabilities as OctoMap's `setProbHit` / `setProbMiss` take them, so that liboctomap
/// given the same probabilities builds the same tree. `fraction` = 1 returns `params`.
fn scaled_params(params: &OccupancyParams, fraction: f64) -> Result<OccupancyParams> {
    let mut scaled = *params;
    if fraction < 1.0 {
        scaled.set_prob_hit(probability(fraction * params.prob_hit_log as f64))?;
        scaled.set_prob_miss(probability(fraction * params.prob_miss_log as f64))?;
    }
    Ok(scaled)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::octree::logodds;
    use crate::scan::PlanarPose;

    fn log(p: f64) -> f64 {
        logodds(p) as f64
    }

    fn at(x: f64, yaw: f64, z: f64) -> MappedAt {
        MappedAt {
            pose: PlanarPose::new(x, 0.0, yaw),
            z,
            roll: 0.0,
            pitch: 0.0,
        }
    }

    fn config(distance: f64) -> MapConfig {
        MapConfig {
            evidence_distance: distance,
            evidence_min_fraction: 0.05,
            ..MapConfig::default()
        }
    }

    #[test]
    fn the_share_grows_with_the_motion_and_is_bounded() {
        let points = [Vec3::new(3.0, 4.0, 0.0), Vec3::new(0.0, 5.0, 0.0)];
        let c = config(0.2);
        let last = at(0.0, 0.0, 1.0);
        let k = |here: &MappedAt| evidence_fraction(here, Some(&last), &points, &c);
        assert!((k(&at(0.1, 0.0, 1.0)) - 0.5).abs() < 1e-12);
        assert!((k(&at(0.0, 0.0, 1.04)) - 0.2).abs() < 1e-12);
        // A turn moves the endpoints by r̄·Δψ, r̄ = 5 m here.
        assert!((k(&at(0.0, 0.01, 1.0)) - 0.25).abs() < 1e-12);
        assert_eq!(k(&at(0.0, 0.0, 1.0)), 0.05);
        assert_eq!(k(&at(1.0, 0.0, 1.0)), 1.0);
        assert_eq!(evidence_fraction(&last, None, &points, &c), 1.0);
        assert_eq!(
            evidence_fraction(&at(0.0, 0.0, 1.0), Some(&last), &points, &config(0.0)),
            1.0
        );
    }

    #[test]
    fn scaled_parameters_scale_the_log_odds_and_keep_the_rest() {
        let mut params = OccupancyParams::default();
        params.set_prob_miss(0.45).unwrap();
        let scaled = scaled_params(&params, 0.25).unwrap();
        assert!((scaled.prob_hit_log as f64 - 0.25 * log(0.7)).abs() < 1e-6);
        assert!((scaled.prob_miss_log as f64 - 0.25 * log(0.45)).abs() < 1e-6);
        assert_eq!(scaled.clamping_thres_max, params.clamping_thres_max);
        assert_eq!(scaled.occ_thres_log, params.occ_thres_log);
        assert_eq!(scaled_params(&params, 1.0).unwrap(), params);
    }
}
