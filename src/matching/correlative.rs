//! The correlative start of a match (docs/design.md, "Correlative start"): a brute-force search
//! over (x, y, ψ) candidates around the prediction that scores each by the interpolated
//! occupancy at the transformed endpoints, Σ M(T ⊗ dᵢ), as real-time correlative scan matching
//! does; its best candidate starts Gauss–Newton, whose basin (about one coarse cell) it widens to
//! the search window.
//!
//! Entry points: [`correlative_search`] → [`Candidate`]; [`SearchWindow`].
//!
//! The search reads the map through [`InterpolatedMap::sample`], the same access the
//! Gauss–Newton residuals use. Two passes: on the coarsest level L−1 (spacing s) a grid of
//! translations at s and rotations at s / r (r = the 90th-percentile endpoint range, so that
//! far endpoints move by about one cell per step), then level by level down to the finest the
//! 3 × 3 × 3 neighbourhood of the last winner at half the last steps. Among the
//! candidates within [`SCORE_TIE`] of the best score the one nearest the prediction wins, so a
//! flat score (a corridor's axis) keeps the prediction.

use super::{InterpolatedMap, PlanarPose, StabilizedScan};
use crate::math::{wrap_angle, Vec3};

/// Endpoints scored per candidate at most (spread evenly over the scan).
pub const MAX_SEARCH_POINTS: usize = 120;
/// Candidates whose mean M is within this of the best tie; the one nearest the prediction wins.
pub const SCORE_TIE: f64 = 0.005;
/// Bounds of the rotation step (rad): 0.25° … 3°.
const ROTATION_STEP_BOUNDS: (f64, f64) = (0.004_363, 0.052_36);

/// Half-widths of the search around the prediction.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SearchWindow {
    /// ± translation in x and in y (m).
    pub translation: f64,
    /// ± rotation (rad).
    pub rotation: f64,
}

/// The best pose found and its score.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Candidate {
    /// The pose (ψ not wrapped: prediction + offset).
    pub pose: PlanarPose,
    /// Mean M over the scored endpoints at `pose` on the finest level.
    pub score: f64,
    /// The same score at the prediction.
    pub score_at_prediction: f64,
}

/// One pass: candidates on `level` at offsets `k·step` (k = −n … n per axis) around `center`.
struct Pass {
    level: usize,
    center: PlanarPose,
    steps: Vec3,
    counts: (i64, i64),
}

/// Searches `window` around `prediction` (module docs). `None` when the map cannot be sampled
/// there (no levels, or nothing sampleable at the prediction) or the window is empty.
pub fn correlative_search<M: InterpolatedMap + ?Sized>(
    map: &M,
    scan: &StabilizedScan<'_>,
    prediction: &PlanarPose,
    window: &SearchWindow,
) -> Option<Candidate> {
    let coarse = map.levels().checked_sub(1)?;
    let points = subsample(scan.points_in_stabilized);
    let here = Vec3::new(prediction.x, prediction.y, scan.z);
    let s = map.sample(&here, coarse)?.spacing;
    let step_t = s.min(window.translation.max(f64::MIN_POSITIVE));
    let step_r = (s / range_percentile(&points, 0.9)).clamp(
        ROTATION_STEP_BOUNDS.0,
        ROTATION_STEP_BOUNDS.1.min(window.rotation.max(f64::MIN_POSITIVE)),
    );
    let n_t = (window.translation / step_t).floor() as i64;
    let n_r = (window.rotation / step_r).floor() as i64;
    if !(step_t.is_finite() && step_r.is_finite()) {
        return None;
    }
    let first = Pass {
        level: coarse,
        center: *prediction,
        steps: Vec3::new(step_t, step_t, step_r),
        counts: (n_t, n_r),
    };
    let mut pose = run_pass(map, &points, scan.z, &first, prediction, window);
    let mut pass = first;
    // Halve the steps level by level down to the finest (once more on a one-level map).
    for level in (0..coarse.max(1)).rev() {
        pass = Pass {
            level,
            center: pose,
            steps: pass.steps * 0.5,
            counts: (1, 1),
        };
        pose = run_pass(map, &points, scan.z, &pass, prediction, window);
    }
    Some(Candidate {
        pose,
        score: mean_occupancy(map, &points, scan.z, &pose, pass.level),
        score_at_prediction: mean_occupancy(map, &points, scan.z, prediction, pass.level),
    })
}

/// The winner of one pass (module docs: best score, ties to the nearest to the prediction).
fn run_pass<M: InterpolatedMap + ?Sized>(
    map: &M,
    points: &[Vec3],
    z: f64,
    pass: &Pass,
    prediction: &PlanarPose,
    window: &SearchWindow,
) -> PlanarPose {
    let mut scored = Vec::new();
    let (n_t, n_r) = pass.counts;
    for k in -n_r..=n_r {
        let yaw = pass.center.yaw + k as f64 * pass.steps.z;
        let (sin, cos) = yaw.sin_cos();
        let turned: Vec<(f64, f64, f64)> = points
            .iter()
            .map(|d| (cos * d.x - sin * d.y, sin * d.x + cos * d.y, z + d.z))
            .collect();
        for i in -n_t..=n_t {
            for j in -n_t..=n_t {
                let x = pass.center.x + i as f64 * pass.steps.x;
                let y = pass.center.y + j as f64 * pass.steps.y;
                let score = turned_score(map, &turned, x, y, pass.level);
                scored.push((PlanarPose::new(x, y, yaw), score));
            }
        }
    }
    let best = scored.iter().map(|c| c.1).fold(f64::NEG_INFINITY, f64::max);
    let distance = |p: &PlanarPose| {
        let dt = (p.x - prediction.x).hypot(p.y - prediction.y) / window.translation.max(1e-9);
        let dr = wrap_angle(p.yaw - prediction.yaw) / window.rotation.max(1e-9);
        dt * dt + dr * dr
    };
    scored
        .iter()
        .filter(|c| c.1 >= best - SCORE_TIE)
        .min_by(|a, b| distance(&a.0).total_cmp(&distance(&b.0)))
        .map_or(pass.center, |c| c.0)
}

/// Mean M of endpoints already turned by the candidate's yaw, moved by (x, y); an endpoint the
/// map cannot sample counts as unknown (0.5).
fn turned_score<M: InterpolatedMap + ?Sized>(
    map: &M,
    turned: &[(f64, f64, f64)],
    x: f64,
    y: f64,
    level: usize,
) -> f64 {
    let sum: f64 = turned
        .iter()
        .map(|&(dx, dy, z)| {
            map.sample(&Vec3::new(x + dx, y + dy, z), level)
                .map_or(0.5, |m| m.value)
        })
        .sum();
    sum / turned.len().max(1) as f64
}

/// Mean M of `points` at `pose` on `level` (unsampleable endpoints count 0.5).
pub fn mean_occupancy<M: InterpolatedMap + ?Sized>(
    map: &M,
    points: &[Vec3],
    z: f64,
    pose: &PlanarPose,
    level: usize,
) -> f64 {
    let t = pose.with_trig();
    let sum: f64 = points
        .iter()
        .map(|d| map.sample(&t.apply(d, z), level).map_or(0.5, |m| m.value))
        .sum();
    sum / points.len().max(1) as f64
}

/// At most [`MAX_SEARCH_POINTS`] endpoints, evenly spread over the scan's order.
fn subsample(points: &[Vec3]) -> Vec<Vec3> {
    if points.len() <= MAX_SEARCH_POINTS {
        return points.to_vec();
    }
    (0..MAX_SEARCH_POINTS)
        .map(|k| points[k * points.len() / MAX_SEARCH_POINTS])
        .collect()
}

/// The `q` quantile of the endpoints' horizontal ranges (m), at least 1 m.
fn range_percentile(points: &[Vec3], q: f64) -> f64 {
    let mut ranges: Vec<f64> = points.iter().map(|d| d.x.hypot(d.y)).collect();
    ranges.sort_by(f64::total_cmp);
    let i = ((ranges.len() as f64 * q) as usize).min(ranges.len().saturating_sub(1));
    ranges.get(i).copied().unwrap_or(1.0).max(1.0)
}

#[cfg(test)]
#[path = "correlative_tests.rs"]
mod tests;
