//! Scan-to-map registration: Gauss–Newton over T = (x, y, ψ) on an interpolated occupancy map,
//! coarse to fine (docs/design.md §6–§7: eqs. (16)–(20) for ΔT and H, eq. (5) for
//! `∂(T ⊗ dᵢ)/∂T`).
//!
//! Entry points: [`match_scan`] (the whole match), [`MatcherConfig`], [`MatchResult`],
//! [`StabilizedScan`]; maps plug in through [`InterpolatedMap`] (see [`map_access`] for the
//! lattice helpers); the pieces: [`gauss_newton`] (one level), [`covariance`].
//!
//! The octree and the 2D grid ([`crate::grid2d::GridPyramid`]) both implement
//! [`InterpolatedMap`]; the matcher never knows which one it is registering against.

mod brick_cache;
pub mod covariance;
pub mod degeneracy;
pub mod gauss_newton;
pub mod map_access;
mod multires;
pub mod octree_map;

pub use crate::scan::PlanarPose;
pub use map_access::{
    bilinear, bilinear_sample, sample_lattice, CellLattice, InterpolatedMap, MapSample,
};
pub use multires::match_scan;

use crate::math::{Mat3, Vec3};
use crate::{Error, Result};
use serde::{Deserialize, Serialize};

/// One scan ready for matching: endpoints `d'ᵢ` in the stabilized frame (see
/// [`crate::scan::points_in_stabilized`]) and the base height z in the map frame.
#[derive(Debug, Clone, Copy)]
pub struct StabilizedScan<'a> {
    /// Endpoints in the stabilized frame (m).
    pub points_in_stabilized: &'a [Vec3],
    /// Height of the base origin in the map frame (m); ignored by 2D maps.
    pub z: f64,
}

/// Gauss–Newton settings; defaults are hector_slam's behaviour.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MatcherConfig {
    /// GN steps at the finest level. hector: 6.
    pub fine_iterations: usize,
    /// GN steps at each coarser level. hector: 4.
    pub coarse_iterations: usize,
    /// Stop a level once a step moves less than this (m) … (0 = never stop early, as hector).
    pub convergence_translation: f64,
    /// … and turns less than this (rad). 0 = never stop early, as hector.
    pub convergence_rotation: f64,
    /// Clamp of |Δψ| per step (rad). hector: 0.2.
    pub max_rotation_step: f64,
    /// Clamp of |Δ(x, y)| per step (m); `None` = no clamp (hector).
    pub max_translation_step: Option<f64>,
    /// σ of a residual `1 − M` for Σ = σ²·H⁻¹; `None` = estimate σ² = Σeᵢ²/(n − 3).
    pub residual_sigma: Option<f64>,
    /// Halve a step that does not lower Σeᵢ² (up to 5 times) and stop a level when none does.
    /// Undamped GN (hector, `false`) ends in a ±few-mm 2-cycle around the optimum, because M
    /// has a kink at cell centres; turn this on for the convergence tolerances to bite.
    pub backtracking: bool,
    /// Weight λₜ (1/m²) of a Tikhonov term λₜ·‖(x, y) − (x, y)₀‖² added to Σeᵢ², pulling the
    /// match towards its start (the prediction). An endpoint on a wall adds |∇M|² ≈ 10–400 /m²
    /// to H, so a λₜ of tens is negligible where the scan constrains the pose and decides only
    /// along directions it does not constrain (a featureless corridor's axis), where
    /// unregularised GN slides on noise. 0 = off (hector).
    pub prior_weight_translation: f64,
    /// Weight λ_ψ (1/rad²) of the same term for the yaw: λ_ψ·(ψ − ψ₀)². 0 = off (hector).
    pub prior_weight_rotation: f64,
    /// Keep a level's result only if it ends with at least `min_points_per_level` informative
    /// endpoints and a cost (Σeᵢ² + prior) no higher than the level's start; and keep the
    /// coarse-to-fine result only if the finest level's cost there is no higher than at the
    /// start pose (otherwise the finest level alone, from the start). `false` = hector.
    pub level_checks: bool,
    /// The support a level needs with `level_checks` (endpoints with a non-zero gradient).
    pub min_points_per_level: usize,
    /// Used by [`crate::slam::Slam`], not by [`match_scan`]: without an odometry prior, start
    /// each match from the last pose moved by the last estimated velocity (x, y) over the time
    /// since the last scan (a constant-velocity model; the yaw still comes from the yaw-rate
    /// prior, if any). `false` = the last pose (hector).
    pub constant_velocity: bool,
    /// Degenerate directions (see [`degeneracy`]): a step's components along eigenvectors of
    /// the data Hessian H with eigenvalues below this ratio × H's largest (ψ counted at 1 m)
    /// are replaced by the pull to the prediction. 0 = off (hector, and the default: on the
    /// simulated 60 s flights, 3D constant mapping, corridor / tilted-wall seeds 1–4, RMSE (m)
    /// 0.76 0.29 0.25 0.87 / 0.47 0.26 0.45 0.87 off; 3.00 0.61 0.17 0.39 / 0.36 0.22 0.64
    /// 0.91 at 0.03; 0.08–0.10 lets corridors slide further. In a corridor's fresh slice the
    /// axis is not unconstrained but wrongly constrained by the last scans inserted, λ_min ≈
    /// 2–5 % of λ_max: the remedy is not this threshold alone.)
    pub degeneracy_ratio: f64,
}

impl Default for MatcherConfig {
    fn default() -> Self {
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
            degeneracy_ratio: 0.0,
        }
    }
}

impl MatcherConfig {
    /// The pipeline's matcher ([`crate::config::SlamConfig`]'s default): hector's iterations
    /// and clamps with step halving, a weak pull towards the prediction and per-level checks.
    pub fn robust() -> Self {
        Self {
            backtracking: true,
            prior_weight_translation: 40.0,
            prior_weight_rotation: 40.0,
            level_checks: true,
            min_points_per_level: 10,
            constant_velocity: true,
            ..Self::default()
        }
    }
}

impl MatcherConfig {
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
        if !nonneg(self.prior_weight_translation) || !nonneg(self.prior_weight_rotation) {
            return bad("prior weights must be finite and >= 0");
        }
        if !(self.degeneracy_ratio.is_finite() && (0.0..1.0).contains(&self.degeneracy_ratio)) {
            return bad("degeneracy_ratio must be in [0, 1)");
        }
        Ok(())
    }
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
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn config_defaults_and_validation() {
        let c = MatcherConfig::default();
        assert!(c.validate().is_ok());
        assert_eq!(
            (c.fine_iterations, c.coarse_iterations, c.max_rotation_step),
            (6, 4, 0.2)
        );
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
        let t: MatcherConfig = toml::from_str("max_translation_step = 0.3").unwrap();
        assert_eq!(t.max_translation_step, Some(0.3));
        assert_eq!(
            toml::from_str::<MatcherConfig>(&toml::to_string(&t).unwrap()).unwrap(),
            t
        );
    }
}
