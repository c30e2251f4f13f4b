//! Scan-to-map registration: Gauss–Newton over T = (x, y, ψ) on an interpolated occupancy map,
//! coarse to fine (docs/design.md §6–§7: eqs. (16)–(20) for ΔT and H, eq. (5) for
//! `∂(T ⊗ dᵢ)/∂T`).
//!
//! Entry points: [`match_scan`] (the whole match), [`MatcherConfig`], [`MatchResult`],
//! [`StabilizedScan`]; maps plug in through [`InterpolatedMap`] (see [`map_access`] for the
//! lattice helpers); the pieces: [`gauss_newton`] (one level), [`covariance`], [`correlative`]
//! (the search that can start Gauss–Newton), [`quality`] (how well a pose fits the map). The
//! search, the residuals and the fit all read the map through [`InterpolatedMap::sample`].
//!
//! The octree and the 2D grid ([`crate::grid2d::GridPyramid`]) both implement
//! [`InterpolatedMap`]; the matcher never knows which one it is registering against.

mod brick_cache;
pub mod correlative;
pub mod covariance;
pub mod degeneracy;
mod endpoint_memo;
mod endpoint_sampler;
pub mod gauss_newton;
pub mod map_access;
mod multires;
pub mod octree_map;
pub mod quality;

pub use crate::scan::PlanarPose;
pub use map_access::{
    bilinear, bilinear_sample, sample_lattice, CellLattice, InterpolatedMap, MapSample,
};
pub use multires::match_scan;
pub use quality::OccupancyFit;

use crate::math::{Mat3, Vec3};
use crate::{Error, Result};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// One scan ready for matching: endpoints `d'ᵢ` in the stabilized frame (see
/// [`crate::scan::points_in_stabilized`]) and the base height z in the map frame.
#[derive(Debug, Clone, Copy)]
pub struct StabilizedScan<'a> {
    /// Endpoints in the stabilized frame (m).
    pub points_in_stabilized: &'a [Vec3],
    /// Height of the base origin in the map frame (m); ignored by 2D maps.
    pub z: f64,
}

/// Gauss–Newton settings. The default is the pipeline's matcher ([`crate::config::SlamConfig`]
/// uses it): hector_slam's iterations and clamps with step halving, a weak pull towards the
/// prediction, per-level checks and a constant-velocity start; [`MatcherConfig::hector`] is
/// hector_slam's own. Each field's doc says why its default is what it is; the measurements
/// are in `docs/experiments.md`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MatcherConfig {
    /// GN steps at the finest level. Default 6, hector's.
    pub fine_iterations: usize,
    /// GN steps at each coarser level. Default 4, hector's.
    pub coarse_iterations: usize,
    /// Stop a level once a step moves less than this (m) … Default 0 (never stop early, as
    /// hector): with `backtracking` a level already stops when no step lowers the cost.
    pub convergence_translation: f64,
    /// … and turns less than this (rad). Default 0, as `convergence_translation`.
    pub convergence_rotation: f64,
    /// Clamp of |Δψ| per step (rad). Default 0.2, hector's.
    pub max_rotation_step: f64,
    /// Clamp of |Δ(x, y)| per step (m). Default `None` (no clamp, as hector): step halving
    /// already refuses a step that raises the cost.
    pub max_translation_step: Option<f64>,
    /// σ of a residual `1 − M` for Σ = σ²·H⁻¹. Default `None`: σ² = Σeᵢ²/(n − 3) is estimated
    /// from the match, so Σ grows when the scan fits the map badly.
    pub residual_sigma: Option<f64>,
    /// Halve a step that does not lower Σeᵢ² (up to 5 times) and stop a level when none does.
    /// Default true: on OctoMap's log-odds the residuals stay large at the optimum and M has a
    /// kink at cell centres, so undamped GN (hector's, `false`) 2-cycles by centimetres or
    /// diverges there.
    pub backtracking: bool,
    /// Weight λₜ (1/m²) of a Tikhonov term λₜ·‖(x, y) − (x, y)₀‖² added to Σeᵢ², pulling the
    /// match towards its start (the prediction); 0 = off (hector). Default 40: an endpoint on
    /// a wall adds |∇M|² ≈ 10–400 /m² to H, so the term is negligible where the scan constrains
    /// the pose and decides only along directions it does not (a featureless corridor's
    /// axis), where unregularised GN slides on noise.
    pub prior_weight_translation: f64,
    /// Weight λ_ψ (1/rad²) of the same term for the yaw: λ_ψ·(ψ − ψ₀)²; 0 = off (hector).
    /// Default 40, for the same reason as `prior_weight_translation`.
    pub prior_weight_rotation: f64,
    /// Keep a level's result only if it ends with at least `min_points_per_level` informative
    /// endpoints and a cost (Σeᵢ² + prior) no higher than the level's start; and keep the
    /// coarse-to-fine result only if the finest level's cost there is no higher than at the
    /// start pose (otherwise the finest level alone, from the start); `false` = hector.
    /// Default true: early scans fall in slices of the octree no scan has filled, where a
    /// level without support lets the coarse levels slide the pose by metres.
    pub level_checks: bool,
    /// The support a level needs with `level_checks` (endpoints with a non-zero gradient).
    /// Default 10, a few times the three unknowns of a step.
    pub min_points_per_level: usize,
    /// Used by [`crate::slam::Slam`], not by [`match_scan`]: without an odometry prior, start
    /// each match from the last pose moved by the last estimated velocity (x, y) over the time
    /// since the last scan (a constant-velocity model; the yaw still comes from the yaw-rate
    /// prior, if any); `false` = the last pose (hector). Default true: a vehicle flying at
    /// 1 m/s has moved 10 cm between scans at 10 Hz, which the prediction takes out of the
    /// match.
    pub constant_velocity: bool,
    /// Used by [`crate::slam::Slam`] with `constant_velocity`: the prediction also applies the
    /// horizontal acceleration a multirotor's tilt implies, `g·Rz(ψ)·(tan θ, −tan φ/cos θ)`
    /// (docs/design.md §8.1, eqs. (47)–(49)); `false` = constant velocity (a ground robot, a
    /// handheld box: their tilt is not an acceleration; the planar-log preset). Default true,
    /// the vehicle octoslam is made for: a brisk pilot's 15° of tilt is 2.6 m/s², 2.6 cm per
    /// 10 Hz scan that the constant-velocity start misses (docs/experiments.md §9).
    pub tilt_acceleration: bool,
    /// Used by [`crate::slam::Slam`]: λ_ψ (1/rad²) in place of `prior_weight_rotation` when the
    /// predicted yaw comes from an integrated yaw rate (a gyro), eq. (51). Default 1e6: a
    /// MEMS gyro's yaw over a 10 Hz scan interval is good to about 0.02°, the residual variance
    /// of a match about 0.15, and 0.15 / (0.02°)² ≈ 1e6 (docs/design.md §8.2).
    pub yaw_rate_prior_weight: f64,
    /// Used by [`crate::slam::Slam`]: λₜ (1/m²) in place of `prior_weight_translation` when the
    /// prediction applies the multirotor model (`tilt_acceleration`), eq. (51). Default 4000:
    /// 0.15 / (6 mm)², the model's error over a 10 Hz interval with a 1° tilt error and the
    /// velocity re-estimated from every match (docs/design.md §8.2).
    pub tilt_prior_weight: f64,
    /// Degenerate directions (see [`degeneracy`]): a step's components along eigenvectors of
    /// the data Hessian H with eigenvalues below this ratio × H's largest (ψ counted at 1 m)
    /// are replaced by the pull to the prediction; 0 = off (hector). Default 0: on the
    /// simulated flights it fixes some corridor flights and breaks others (docs/design.md §10).
    pub degeneracy_ratio: f64,

    // Correlative start and match-quality check ([`correlative`], [`quality`]); figures in
    // docs/experiments.md §8.
    /// When a correlative search over (x, y, ψ) around the prediction picks the start of
    /// Gauss–Newton ([`CorrelativeStart`]). `Off` by default because no mode helped across the
    /// test beds: it lowers the Intel log's error without odometry (first 150 keyframes 0.669 →
    /// 0.124 m) but raises it with odometry (0.0286 → 0.0715 m) and on the brisk URG flights.
    pub correlative_start: CorrelativeStart,
    /// ± translation of that search in x and in y (m); 0.5 m covers a 10 Hz scanner's motion at
    /// 5 m/s (the CARMEN keyframes without odometry need 1 m: their steps reach 1.16 m).
    pub correlative_window_translation: f64,
    /// ± rotation of that search (rad); 20° covers a 10 Hz scanner turning at 3.5 rad/s (the
    /// CARMEN keyframes without odometry need 35°: their turns reach 35.5°).
    pub correlative_window_rotation: f64,
    /// The best coarse candidates of that search refined down to the finest level; 4 lets the
    /// true basin win where the coarsest level ranks a wrong one first (the synthetic room's
    /// starts 0.5 m / 20° off: 32 of 32 recovered).
    pub correlative_candidates: usize,
    /// Candidates whose mean occupancy is within this of the best tie, and the one nearest the
    /// prediction wins; 0.005 (Intel without odometry, first 150 keyframes: 0.124 m at 0.005,
    /// 0.145 at 0, 0.166 at 0.001, 0.180 at 0.02).
    pub correlative_score_tie: f64,
    /// With [`CorrelativeStart::WhenPoor`]: search when the match from the prediction ends with
    /// fewer than this fraction of its known endpoints on occupied cells ([`quality`]); 0.5, the
    /// occupancy threshold's own midpoint (0.7 was no better: Intel without odometry, first 150
    /// keyframes 0.286 against 0.319 m, both far from `Both`'s 0.124 m).
    pub correlative_poor_fraction: f64,
    /// Used by [`crate::slam::Slam`]: a match that ends with fewer than this fraction of its
    /// known endpoints on occupied cells is rejected (the predicted pose is kept and the scan
    /// is not mapped). 0 = off (hector), the default: at 0.3 the brisk URG flights read 3.14 m
    /// against 2.90 m off (3D, tilted wall, seeds 11–15), and no CARMEN match was rejected.
    pub reject_below_fraction: f64,
    /// The known endpoints a match needs before [`MatcherConfig::reject_below_fraction`] or
    /// [`MatcherConfig::correlative_poor_fraction`] judges it (fewer: never poor); 20, so that
    /// the first scans on a nearly empty map are not judged on a handful of cells.
    pub quality_min_known: usize,

    // The prediction without odometry and gyro (docs/design.md §8.6, eqs. (55)–(56)).
    /// Used by [`crate::slam::Slam`] in place of `correlative_start` when the prediction has no
    /// prior behind it (no odometry increment, no yaw rate: the last pose moved by the
    /// constant-velocity model), whose error between a planar log's keyframes is ~1 m / 35°.
    /// `Off` by default (the flights have a gyro and fly at 10–40 Hz); the planar-log preset
    /// uses `Both` (docs/experiments.md §8).
    pub unaided_correlative_start: CorrelativeStart,
    /// Used by [`crate::slam::Slam`]: λₜ (1/m²) in place of `prior_weight_translation` for such
    /// a prediction, where set (> 0), eq. (51). Default 0 (the general weight); the planar-log
    /// preset uses 0.6: σₑ² ≈ 0.15 over a prediction good to ~0.5 m.
    pub unaided_prior_weight_translation: f64,
    /// Used by [`crate::slam::Slam`] with `constant_velocity`: the velocity is extrapolated over
    /// at most this time (s) since the last scan, eq. (55); 0 = no limit, the default (a
    /// flight's scans are 25–100 ms apart). The planar-log preset uses 1 s: a corrected log's
    /// keyframes are up to 38 s apart (the robot waited), and a velocity carried over such a
    /// gap throws the prediction metres off.
    pub constant_velocity_horizon: f64,
    /// Used by [`crate::slam::Slam`] with `constant_velocity`: τ (s), how fast a registered
    /// move corrects the carried velocity, eq. (58): each scan takes the share min(1, Δt/τ) of
    /// the difference between the measured and the modelled velocity; 0 = the fixed half of
    /// eq. (49) at any scan rate. Default 0.2 s: that half at 10 Hz, an eighth per scan at
    /// 40 Hz, so the velocity follows the registered moves at the same rate in time whatever
    /// the scanner's rate (docs/experiments.md §12). The planar-log preset uses 0.
    pub velocity_time_constant: f64,
    /// Threads that sample the endpoints in each Gauss–Newton evaluation: 1, or 2 for a helper
    /// thread that samples half of them for the match's duration (maps that offer
    /// [`InterpolatedMap::fork`]: the octree; the 2D grid and the signed-distance maps stay on
    /// one thread). The sums, and so the poses, are the same bit for bit either way
    /// (docs/design.md §6). Default 1: the helper buys 9–15 % of a step's wall clock only
    /// while the process has a second core to itself, for 16–46 % more CPU, and a robot's
    /// process should not get a thread it did not ask for (docs/performance.md §4.4); 2 with
    /// `octoslam run --threads 2` or `[matcher] threads = 2`.
    pub threads: usize,
}

/// When [`match_scan`] runs the correlative search ([`correlative`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CorrelativeStart {
    /// Never: Gauss–Newton starts from the prediction.
    #[default]
    Off,
    /// Before every match: the search's best candidate starts Gauss–Newton.
    Always,
    /// Only when the match from the prediction fits poorly (its occupied fraction is below
    /// `correlative_poor_fraction`); the result with the lower RMS residual is kept.
    WhenPoor,
    /// Before every match, Gauss–Newton from both the candidate and the prediction; the result
    /// with the lower RMS residual is kept.
    Both,
}

impl Default for MatcherConfig {
    /// The pipeline's matcher (the type's docs).
    fn default() -> Self {
        Self {
            backtracking: true,
            prior_weight_translation: 40.0,
            prior_weight_rotation: 40.0,
            level_checks: true,
            min_points_per_level: 10,
            constant_velocity: true,
            tilt_acceleration: true,
            yaw_rate_prior_weight: 1e6,
            tilt_prior_weight: 4000.0,
            ..Self::hector()
        }
    }
}

impl MatcherConfig {
    /// hector_slam's matcher: undamped Gauss–Newton with 6 fine / 4 coarse steps, the 0.2 rad
    /// yaw clamp, no pull towards the prediction, no per-level checks, each match started
    /// from the last pose.
    pub fn hector() -> Self {
        Self {
            fine_iterations: 6,
            coarse_iterations: 4,
            convergence_translation: 0.0,
            convergence_rotation: 0.0,
            max_rotation_step: 0.2,
            max_translation_step: None,
            residual_sigma: None,
            backtracking: false,
            prior_weight_translation: 0.0,
            prior_weight_rotation: 0.0,
            level_checks: false,
            min_points_per_level: 0,
            constant_velocity: false,
            tilt_acceleration: false,
            yaw_rate_prior_weight: 0.0,
            tilt_prior_weight: 0.0,
            degeneracy_ratio: 0.0,
            correlative_start: CorrelativeStart::Off,
            correlative_window_translation: 0.5,
            correlative_window_rotation: 20f64.to_radians(),
            correlative_candidates: 4,
            correlative_score_tie: 0.005,
            correlative_poor_fraction: 0.5,
            reject_below_fraction: 0.0,
            quality_min_known: 20,
            unaided_correlative_start: CorrelativeStart::Off,
            unaided_prior_weight_translation: 0.0,
            constant_velocity_horizon: 0.0,
            velocity_time_constant: 0.2,
            threads: 1,
        }
    }
}

impl MatcherConfig {
    /// The settings for one match (eq. (51)): the prior weights of the prediction's sources —
    /// `yaw_rate_prior_weight` for a yaw integrated from a gyro, `tilt_prior_weight` for the
    /// multirotor model's translation, `unaided_prior_weight_translation` for a prediction
    /// without a prior — where they are set (> 0), the general ones otherwise; and for a
    /// prediction without a prior, `unaided_correlative_start` in place of `correlative_start`
    /// (eq. (56)).
    pub fn for_prediction(&self, source: PredictionSource) -> MatcherConfig {
        let mut m = self.clone();
        if source.yaw_from_gyro && self.yaw_rate_prior_weight > 0.0 {
            m.prior_weight_rotation = self.yaw_rate_prior_weight;
        }
        if source.tilt_model && self.tilt_prior_weight > 0.0 {
            m.prior_weight_translation = self.tilt_prior_weight;
        }
        if source.unaided {
            if self.unaided_prior_weight_translation > 0.0 {
                m.prior_weight_translation = self.unaided_prior_weight_translation;
            }
            m.correlative_start = self.unaided_correlative_start;
        }
        m
    }

    /// Checks the settings.
    ///
    /// # Errors
    /// [`Error::Config`] naming the first bad field.
    pub fn validate(&self) -> Result<()> {
        let bad = |what: &str| Err(Error::Config(format!("matching: {what}")));
        if self.fine_iterations == 0 {
            return bad("fine_iterations must be >= 1");
        }
        let nonneg = |v: f64| v.is_finite() && v >= 0.0;
        if !nonneg(self.convergence_translation) || !nonneg(self.convergence_rotation) {
            return bad("convergence tolerances must be finite and >= 0");
        }
        if !(self.max_rotation_step.is_finite() && self.max_rotation_step > 0.0) {
            return bad("max_rotation_step must be finite and > 0");
        }
        let positive = |v: Option<f64>| v.map_or(true, |v| v.is_finite() && v > 0.0);
        if !positive(self.max_translation_step) || !positive(self.residual_sigma) {
            return bad("max_translation_step and residual_sigma must be finite and > 0");
        }
        let weights = [
            self.prior_weight_translation,
            self.prior_weight_rotation,
            self.yaw_rate_prior_weight,
            self.tilt_prior_weight,
        ];
        if !weights.iter().all(|&w| nonneg(w)) {
            return bad("prior weights must be finite and >= 0");
        }
        if !(self.degeneracy_ratio.is_finite() && (0.0..1.0).contains(&self.degeneracy_ratio)) {
            return bad("degeneracy_ratio must be in [0, 1)");
        }
        let window = [
            self.correlative_window_translation,
            self.correlative_window_rotation,
        ];
        if !window.iter().all(|&v| v.is_finite() && v >= 0.0) || window[1] > PI {
            return bad("correlative windows must be finite, >= 0 and the rotation <= pi");
        }
        let fraction = |v: f64| v.is_finite() && (0.0..=1.0).contains(&v);
        if self.correlative_candidates == 0 || !fraction(self.correlative_score_tie) {
            return bad("correlative_candidates must be >= 1 and correlative_score_tie in [0, 1]");
        }
        if !fraction(self.correlative_poor_fraction) || !fraction(self.reject_below_fraction) {
            return bad("correlative_poor_fraction and reject_below_fraction must be in [0, 1]");
        }
        if !nonneg(self.unaided_prior_weight_translation)
            || !nonneg(self.constant_velocity_horizon)
            || !nonneg(self.velocity_time_constant)
        {
            return bad(
                "unaided_prior_weight_translation, constant_velocity_horizon and velocity_time_constant must be finite and >= 0",
            );
        }
        if !(1..=2).contains(&self.threads) {
            return bad("threads must be 1 or 2");
        }
        Ok(())
    }
}

/// What a match's prediction is made of ([`MatcherConfig::for_prediction`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct PredictionSource {
    /// The yaw integrates a gyro's yaw rate.
    pub yaw_from_gyro: bool,
    /// The translation applies the multirotor model (`tilt_acceleration`).
    pub tilt_model: bool,
    /// No prior at all (no odometry increment, no yaw rate): the last pose, moved by the
    /// constant-velocity model when it is on.
    pub unaided: bool,
}

/// The outcome of [`match_scan`].
#[derive(Debug, Clone, PartialEq)]
pub struct MatchResult {
    /// The registered T = (x, y, ψ) (`map_from_base` without z, roll, pitch); ψ in (−π, π].
    pub pose: PlanarPose,
    /// Σ = σ²·H⁻¹ over (x, y, ψ) in m², m·rad, rad², from H at the returned pose on the finest
    /// level; symmetric positive definite (degenerate directions get a large, finite variance).
    pub covariance: Mat3,
    /// GN steps taken per level; index = level (0 = finest).
    pub iterations_per_level: Vec<usize>,
    /// RMS of the residuals `1 − M(T ⊗ dᵢ)` over the sampled endpoints at the returned pose.
    pub final_residual: f64,
    /// Eigenvalues of H at the returned pose (ascending): a near-zero one marks a degenerate
    /// direction (a corridor's axis).
    pub eigenvalues: Vec3,
    /// Endpoints that carried information (sampled, non-zero gradient) at the returned pose.
    pub points_used: usize,
    /// How many endpoints land on known and on occupied cells at the returned pose.
    pub fit: OccupancyFit,
    /// Whether Gauss–Newton started from a correlative-search candidate other than the
    /// prediction (and that result was kept).
    pub started_from_search: bool,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_settings_follow_the_prediction_source() {
        let mut c = MatcherConfig {
            unaided_correlative_start: CorrelativeStart::Both,
            unaided_prior_weight_translation: 0.6,
            ..MatcherConfig::default()
        };
        let unaided = PredictionSource {
            unaided: true,
            ..PredictionSource::default()
        };
        let m = c.for_prediction(unaided);
        assert_eq!(m.correlative_start, CorrelativeStart::Both);
        assert_eq!(m.prior_weight_translation, 0.6);
        // With a prior (odometry: no flag set; a gyro) the general settings stay.
        assert_eq!(c.for_prediction(PredictionSource::default()), c);
        let gyro = PredictionSource {
            yaw_from_gyro: true,
            ..PredictionSource::default()
        };
        let g = c.for_prediction(gyro);
        assert_eq!(
            (g.correlative_start, g.prior_weight_translation),
            (CorrelativeStart::Off, 40.0)
        );
        assert_eq!(g.prior_weight_rotation, c.yaw_rate_prior_weight);
        // Unset (0), the unaided weight leaves the general one.
        c.unaided_prior_weight_translation = 0.0;
        assert_eq!(c.for_prediction(unaided).prior_weight_translation, 40.0);
    }

    #[test]
    fn config_defaults_and_validation() {
        let (c, h) = (MatcherConfig::default(), MatcherConfig::hector());
        assert!(c.validate().is_ok() && h.validate().is_ok());
        assert_eq!(
            (c.fine_iterations, c.coarse_iterations, c.max_rotation_step),
            (h.fine_iterations, h.coarse_iterations, h.max_rotation_step)
        );
        assert_eq!(
            (h.fine_iterations, h.coarse_iterations, h.max_rotation_step),
            (6, 4, 0.2)
        );
        assert!(c.backtracking && c.level_checks && c.constant_velocity);
        assert!(!h.backtracking && !h.level_checks && !h.constant_velocity);
        let with = |f: fn(&mut MatcherConfig)| {
            let mut c = MatcherConfig::default();
            f(&mut c);
            c.validate()
        };
        assert!(with(|c| c.fine_iterations = 0).is_err());
        assert!(with(|c| c.convergence_rotation = -1.0).is_err());
        assert!(with(|c| c.max_rotation_step = 0.0).is_err());
        assert!(with(|c| c.max_translation_step = Some(f64::NAN)).is_err());
        assert!(with(|c| c.residual_sigma = Some(0.0)).is_err());
        assert!(with(|c| c.correlative_window_rotation = 4.0).is_err());
        assert!(with(|c| c.correlative_window_translation = -0.1).is_err());
        assert!(with(|c| c.correlative_candidates = 0).is_err());
        assert!(with(|c| c.reject_below_fraction = 1.5).is_err());
        assert!(with(|c| c.correlative_poor_fraction = f64::NAN).is_err());
        assert!(with(|c| c.constant_velocity_horizon = -1.0).is_err());
        assert!(with(|c| c.unaided_prior_weight_translation = f64::INFINITY).is_err());
        let cs: MatcherConfig =
            toml::from_str("correlative_start = \"when_poor\"\nreject_below_fraction = 0.3")
                .unwrap();
        assert_eq!(
            (cs.correlative_start, cs.reject_below_fraction),
            (CorrelativeStart::WhenPoor, 0.3)
        );
        assert_eq!(
            MatcherConfig::default().correlative_start,
            CorrelativeStart::Off
        );
        let t: MatcherConfig = toml::from_str("max_translation_step = 0.3").unwrap();
        assert_eq!(t.constant_velocity_horizon, 0.0);
        assert_eq!(t.max_translation_step, Some(0.3));
        assert_eq!(
            toml::from_str::<MatcherConfig>(&toml::to_string(&t).unwrap()).unwrap(),
            t
        );
    }
}
