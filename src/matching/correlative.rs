//! The correlative start of a match (docs/design.md §8.4): a brute-force search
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
//! far endpoints move by about one cell per step); the best [`SearchWindow::candidates`] of
//! those that are not neighbours of a better one are each refined level by level down to the
//! finest, in the 3 × 3 × 3 neighbourhood of the last winner at half the last steps (repeated
//! while the winner moves), and the best refined one wins. Among candidates within [`SearchWindow::tie`] of the best score the
//! one nearest the prediction wins, so a flat score (a corridor's axis) keeps the prediction.

use super::{InterpolatedMap, PlanarPose, StabilizedScan};
use crate::math::{wrap_angle, Vec3};

/// Endpoints scored per candidate at most (spread evenly over the scan).
pub const MAX_SEARCH_POINTS: usize = 120;
/// Passes per level of a refinement at most (module docs).
const MAX_CLIMBS: usize = 4;
/// Bounds of the rotation step (rad): 0.25° … 3°.
const ROTATION_STEP_BOUNDS: (f64, f64) = (0.004_363, 0.052_36);

/// The search's extent and decisions.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SearchWindow {
    /// ± translation in x and in y (m).
    pub translation: f64,
    /// ± rotation (rad).
    pub rotation: f64,
    /// Coarse candidates refined (the best ones, not neighbours of each other).
    pub candidates: usize,
    /// Scores (mean M) within this of the best tie; the one nearest the prediction wins.
    pub tie: f64,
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
#[derive(Debug, Clone, Copy)]
struct Pass {
    level: usize,
    center: PlanarPose,
    steps: Vec3,
    counts: (i64, i64),
}

/// A scored pose.
type Scored = (PlanarPose, f64);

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
        ROTATION_STEP_BOUNDS
            .1
            .min(window.rotation.max(f64::MIN_POSITIVE)),
    );
    if !(step_t.is_finite() && step_r.is_finite()) {
        return None;
    }
    let first = Pass {
        level: coarse,
        center: *prediction,
        steps: Vec3::new(step_t, step_t, step_r),
        counts: (
            (window.translation / step_t).floor() as i64,
            (window.rotation / step_r).floor() as i64,
        ),
    };
    let search = Search {
        map,
        points: &points,
        z: scan.z,
        prediction,
        window,
    };
    let coarse_scores = search.scores(&first);
    let winner = search.pick(&coarse_scores)?.0;
    let refined: Vec<Scored> =
        distinct_best(&coarse_scores, winner, &first.steps, window.candidates)
            .into_iter()
            .map(|start| search.refine(start, first))
            .collect();
    let (pose, score) = search
        .pick(&refined)
        .unwrap_or((*prediction, f64::NEG_INFINITY));
    Some(Candidate {
        pose,
        score,
        score_at_prediction: mean_occupancy(map, &points, scan.z, prediction, 0),
    })
}

/// What every pass of one search shares.
struct Search<'a, M: ?Sized> {
    map: &'a M,
    points: &'a [Vec3],
    z: f64,
    prediction: &'a PlanarPose,
    window: &'a SearchWindow,
}

impl<M: InterpolatedMap + ?Sized> Search<'_, M> {
    /// Every candidate of `pass` with its mean M.
    fn scores(&self, pass: &Pass) -> Vec<Scored> {
        let mut scored = Vec::new();
        let (n_t, n_r) = pass.counts;
        for k in -n_r..=n_r {
            let yaw = pass.center.yaw + k as f64 * pass.steps.z;
            let (sin, cos) = yaw.sin_cos();
            let turned: Vec<(f64, f64, f64)> = self
                .points
                .iter()
                .map(|d| (cos * d.x - sin * d.y, sin * d.x + cos * d.y, self.z + d.z))
                .collect();
            for i in -n_t..=n_t {
                for j in -n_t..=n_t {
                    let x = pass.center.x + i as f64 * pass.steps.x;
                    let y = pass.center.y + j as f64 * pass.steps.y;
                    let score = turned_score(self.map, &turned, x, y, pass.level);
                    scored.push((PlanarPose::new(x, y, yaw), score));
                }
            }
        }
        scored
    }

    /// From a coarse winner, level by level down to the finest at half the last steps (once
    /// more on a one-level map): the 3 × 3 × 3 neighbourhood of the last winner, again while
    /// the winner moves (up to [`MAX_CLIMBS`] times per level).
    fn refine(&self, start: PlanarPose, coarse: Pass) -> Scored {
        let mut best = (start, f64::NEG_INFINITY);
        let mut steps = coarse.steps;
        for level in (0..coarse.level.max(1)).rev() {
            steps *= 0.5;
            for _ in 0..MAX_CLIMBS {
                let pass = Pass {
                    level,
                    center: best.0,
                    steps,
                    counts: (1, 1),
                };
                let Some(next) = self.pick(&self.scores(&pass)) else {
                    break;
                };
                let moved = next.0 != best.0;
                best = next;
                if !moved {
                    break;
                }
            }
        }
        best
    }

    /// The best score; among those within the tie, the candidate nearest the prediction.
    fn pick(&self, scored: &[Scored]) -> Option<Scored> {
        let best = scored.iter().map(|c| c.1).fold(f64::NEG_INFINITY, f64::max);
        let (p, w) = (self.prediction, self.window);
        let distance = |c: &PlanarPose| {
            let dt = (c.x - p.x).hypot(c.y - p.y) / w.translation.max(1e-9);
            let dr = wrap_angle(c.yaw - p.yaw) / w.rotation.max(1e-9);
            dt * dt + dr * dr
        };
        scored
            .iter()
            .filter(|c| c.1 >= best - w.tie)
            .min_by(|a, b| distance(&a.0).total_cmp(&distance(&b.0)))
            .copied()
    }
}

/// `winner` and the next best-scoring candidates, `n` in all, none within one step (on every
/// axis) of one chosen before.
fn distinct_best(scored: &[Scored], winner: PlanarPose, steps: &Vec3, n: usize) -> Vec<PlanarPose> {
    let mut order: Vec<&Scored> = scored.iter().collect();
    order.sort_by(|a, b| b.1.total_cmp(&a.1));
    let near = |a: &PlanarPose, b: &PlanarPose| {
        (a.x - b.x).abs() <= steps.x * 1.01
            && (a.y - b.y).abs() <= steps.y * 1.01
            && (a.yaw - b.yaw).abs() <= steps.z * 1.01
    };
    let mut chosen = vec![winner];
    for (pose, _) in order {
        if chosen.len() >= n.max(1) {
            break;
        }
        if !chosen.iter().any(|c| near(c, pose)) {
            chosen.push(*pose);
        }
    }
    chosen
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
