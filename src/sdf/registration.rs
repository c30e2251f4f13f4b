//! Scan registration against a signed-distance map: the residual of endpoint i is the
//! interpolated distance at T ⊗ d′ᵢ (target 0), its Jacobian the distance gradient times
//! ∂(T ⊗ d′ᵢ)/∂T, solved by the occupancy matcher's Gauss–Newton coarse to fine with the same
//! safeguards, priors and covariance (docs/design.md §18.7, eqs. (45)–(46)).
//!
//! Entry points: [`match_scan_sdf`], [`SdfMatchView`] (the map as an [`InterpolatedMap`];
//! [`SdfMatchView::match_scan`] with the slice fallback of §18.9).
//!
//! The matcher minimises Σ(1 − M)² with gradient ∇M; the view hands it M = 1 − d/τ_ℓ and
//! ∇M = −∇d/τ_ℓ, so its residual is the distance in units of the level's truncation. The
//! normalisation keeps a residual's scale, and so the priors' weights, comparable to the
//! occupancy maps' (an endpoint on a surface adds about 1/τ² to H, 100 /m² at τ = 0.1 m), and
//! an endpoint in unknown space costs what one at the truncation does (e = 1).

use super::level::SdfLevel;
use super::pyramid::SdfPyramid;
use crate::matching::{
    match_scan, InterpolatedMap, MapSample, MatchResult, MatcherConfig, PlanarPose, StabilizedScan,
};
use crate::math::{Vec2, Vec3};
use crate::Result;

/// A signed-distance pyramid seen by the Gauss–Newton matcher.
#[derive(Debug, Clone, Copy)]
pub struct SdfMatchView<'a, L> {
    map: &'a SdfPyramid<L>,
    slice_fallback: bool,
}

impl<'a, L: SdfLevel> SdfMatchView<'a, L> {
    /// The view of `map`: a point is unknown when any corner is (§18.4).
    pub fn new(map: &'a SdfPyramid<L>) -> Self {
        Self {
            map,
            slice_fallback: false,
        }
    }

    /// With `on`, a 3D point whose trilinear read is unknown is read from one known slice
    /// ([`SdfLevel::sample_or_slice`]).
    pub fn with_slice_fallback(self, on: bool) -> Self {
        Self {
            slice_fallback: on,
            ..self
        }
    }

    /// Registers `scan` from `initial` (eqs. (45)–(46)); [`match_scan`]'s behaviour and
    /// errors. In the result `final_residual` is the RMS distance (m) at the finest level, and
    /// `config.residual_sigma`, if set, is read as the σ of a distance (m), so Σ = σ²·H⁻¹ is in
    /// m², m·rad, rad² as for the occupancy maps.
    ///
    /// # Errors
    /// [`crate::Error::Config`] / [`crate::Error::Rejected`] as [`match_scan`]; the map is
    /// never changed.
    pub fn match_scan(
        &self,
        scan: &StabilizedScan<'_>,
        initial: &PlanarPose,
        config: &MatcherConfig,
    ) -> Result<MatchResult> {
        let tau = self.map.level(0).map_or(1.0, |l| l.params().truncation());
        let config = MatcherConfig {
            residual_sigma: config.residual_sigma.map(|s| s / tau),
            ..config.clone()
        };
        let mut result = match_scan(self, scan, initial, &config)?;
        result.final_residual *= tau;
        Ok(result)
    }
}

impl<L: SdfLevel> InterpolatedMap for SdfMatchView<'_, L> {
    fn levels(&self) -> usize {
        self.map.level_count()
    }

    fn sample(&self, point_in_map: &Vec3, level: usize) -> Option<MapSample> {
        let l = self.map.level(level)?;
        let m = if self.slice_fallback {
            l.sample_or_slice(point_in_map)
        } else {
            l.sample_at(point_in_map)
        }?;
        let (tau, s) = (l.params().truncation(), l.params().resolution);
        Some(MapSample {
            value: 1.0 - m.distance / tau,
            gradient: Vec2::new(-m.gradient.x / tau, -m.gradient.y / tau),
            spacing: s,
        })
    }
}

/// Registers `scan` against `map` from `initial` with the strict reads of §18.4
/// ([`SdfMatchView::match_scan`]).
///
/// # Errors
/// As [`SdfMatchView::match_scan`].
pub fn match_scan_sdf<L: SdfLevel>(
    map: &SdfPyramid<L>,
    scan: &StabilizedScan<'_>,
    initial: &PlanarPose,
    config: &MatcherConfig,
) -> Result<MatchResult> {
    SdfMatchView::new(map).match_scan(scan, initial, config)
}
