//! What [`super::Slam::process`] returns for one scan: the pose, its uncertainty and what the
//! pipeline did on the way.
//!
//! Entry points: [`Estimate`], [`Diagnostics`], [`StageTimes`].

use super::projection::PreparedScan;
use crate::matching::MatchResult;
use crate::math::{Iso3, Mat3, Vec3};
use crate::scan::{PlanarPose, SkipCounts};
use std::time::{Duration, Instant};

/// The pose of the base at one scan.
#[derive(Debug, Clone, PartialEq)]
pub struct Estimate {
    /// The scan's stamp (s).
    pub stamp: f64,
    /// The full 6-DoF pose: (x, y, ψ) registered, z from the altitude sensor, roll and pitch
    /// from the IMU: Trans(x, y, z) · Rz(ψ) · Ry(θ) · Rx(φ).
    pub map_from_base: Iso3,
    /// The registered part T = (x, y, ψ) (m, m, rad; ψ in (−π, π]).
    pub pose: PlanarPose,
    /// Σ = σ²·H⁻¹ over (x, y, ψ) in m², m·rad, rad² (docs/design.md §9, eq. (28)).
    pub covariance: Mat3,
    /// What happened on the way.
    pub diagnostics: Diagnostics,
}

/// Counters, matcher figures and timings of one [`super::Slam::process`] call.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Diagnostics {
    /// Endpoints given to the matcher (3D: all; 2D: those inside the z band).
    pub points_matched: usize,
    /// Endpoints that constrained the match (sampled with a non-zero map gradient).
    pub points_used: usize,
    /// Beams that did not become endpoints, by reason.
    pub skipped: SkipCounts,
    /// Endpoints outside the 2D down-projection's z band (dropped in mode "2d" only).
    pub outside_z_band: usize,
    /// Gauss–Newton steps per level (index 0 = finest).
    pub iterations_per_level: Vec<usize>,
    /// RMS of `1 − M(T ⊗ dᵢ)` at the returned pose on the finest level.
    pub final_residual: f64,
    /// Eigenvalues of H (ascending); a near-zero one marks a degenerate direction.
    pub eigenvalues: Vec3,
    /// Whether this scan was inserted into the map.
    pub mapped: bool,
    /// Whether the match was rejected by the quality check (the pose is the prediction).
    pub rejected: bool,
    /// Gauss–Newton started from a correlative-search candidate other than the prediction.
    pub started_from_search: bool,
    /// Fraction of the endpoints on known cells that land on occupied ones, at the match.
    pub occupied_fraction: f64,
    /// Wall-clock time per stage.
    pub times: StageTimes,
}

/// Wall-clock time of each pipeline stage.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct StageTimes {
    /// Beam filtering and projection with roll, pitch, z.
    pub filter: Duration,
    /// Scan matching.
    pub matching: Duration,
    /// Map insertion (zero when not mapped).
    pub mapping: Duration,
}

impl Diagnostics {
    /// The figures of one step.
    pub fn new(
        scan: &PreparedScan,
        matched: MatchResult,
        (mapped, rejected): (bool, bool),
        times: StageTimes,
    ) -> Self {
        let beams = &scan.beams;
        Self {
            points_matched: scan.matched().points_in_stabilized.len(),
            points_used: matched.points_used,
            skipped: scan.skipped,
            outside_z_band: beams.points.len() - beams.flat_points.len(),
            iterations_per_level: matched.iterations_per_level,
            final_residual: matched.final_residual,
            eigenvalues: matched.eigenvalues,
            mapped,
            rejected,
            started_from_search: matched.started_from_search,
            occupied_fraction: matched.fit.fraction(),
            times,
        }
    }
}

/// Wall-clock laps between pipeline stages.
pub(crate) struct Stopwatch(Instant);

impl Stopwatch {
    pub(crate) fn start() -> Self {
        Self(Instant::now())
    }
    /// Time since the start or the previous lap.
    pub(crate) fn lap(&mut self) -> Duration {
        let now = Instant::now();
        let lap = now - self.0;
        self.0 = now;
        lap
    }
}
