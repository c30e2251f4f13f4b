//! The signed-distance maps' settings and the defaults derived from the laser's range accuracy σ
//! (docs/design.md §18.3).
//!
//! Entry points: [`SdfConfig`] ([`SdfConfig::level`] resolves one pyramid level),
//! [`LevelParams`].

use super::weight::{Falloff, WeightFunction};
use crate::{Error, Result};
use serde::{Deserialize, Serialize};

/// Most pyramid levels a map may have.
pub const MAX_LEVELS: usize = 12;

/// Settings of a signed-distance map pyramid. `None` fields take the defaults of
/// docs/design.md §18.3, derived from `range_sigma` and `resolution`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SdfConfig {
    /// Cell (2D) or voxel (3D) edge s of the finest level (m). Default 0.05.
    pub resolution: f64,
    /// σ of the laser's range noise (m). Default 0.03 (a UTM-30LX up to 10 m).
    pub range_sigma: f64,
    /// Levels L (cells s … 2^(L−1)·s). Default 3.
    pub levels: usize,
    /// τ at the finest level (m); `None` = max(3σ, 2s). Level ℓ uses max(τ, 2·2^ℓ·s).
    pub truncation: Option<f64>,
    /// ε (m): full weight down to −ε behind the surface; `None` = min(2σ, τ/2).
    pub falloff_start: Option<f64>,
    /// The weight's shape between −ε and −τ. Default linear.
    pub falloff: Falloff,
    /// W_max, the cap on a cell's accumulated weight; `None` = no cap. Default 100.
    pub max_weight: Option<f64>,
    /// Also fuse the free space from the sensor up to the band (distance τ, weight tapering as
    /// D/d); `false` = only the band [−τ, +τ] around each endpoint. Default false.
    pub carve_free_space: bool,
    /// Scale each projective distance by |n·r̂|, n the surface normal estimated from the
    /// neighbouring endpoints (eq. (42)). Default true.
    pub normal_correction: bool,
    /// Smallest |n·r̂| used by the correction (grazing beams are not shrunk further). Default 0.2.
    pub min_normal_cosine: f64,
    /// Cells per side of a 2D level at start (the finest; coarser levels halve it). Default 1024.
    pub grid_size: usize,
    /// Upper bound on cells per side of a 2D level when it grows. Default 16384.
    pub grid_max_size: usize,
}

impl Default for SdfConfig {
    fn default() -> Self {
        Self {
            resolution: 0.05,
            range_sigma: 0.03,
            levels: 3,
            truncation: None,
            falloff_start: None,
            falloff: Falloff::Linear,
            max_weight: Some(100.0),
            carve_free_space: false,
            normal_correction: true,
            min_normal_cosine: 0.2,
            grid_size: 1024,
            grid_max_size: 16384,
        }
    }
}

/// One level's resolved parameters: what the map needs to fuse a beam and what a file stores.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LevelParams {
    /// Cell edge s (m).
    pub resolution: f64,
    /// w(d) with this level's τ.
    pub weight: WeightFunction,
    /// W_max (`f64::INFINITY` = no cap).
    pub max_weight: f64,
    /// See [`SdfConfig::carve_free_space`].
    pub carve_free_space: bool,
    /// See [`SdfConfig::normal_correction`].
    pub normal_correction: bool,
    /// See [`SdfConfig::min_normal_cosine`].
    pub min_normal_cosine: f64,
}

impl LevelParams {
    /// τ (m).
    pub fn truncation(&self) -> f64 {
        self.weight.truncation
    }

    /// Checks every value.
    ///
    /// # Errors
    /// [`Error::Config`] naming the first bad value.
    pub fn validate(&self) -> Result<()> {
        let bad = |what: String| Err(Error::Config(format!("sdf: {what}")));
        if !(self.resolution.is_finite() && self.resolution > 0.0 && self.resolution < 1e3) {
            return bad(format!(
                "resolution {} must be in (0, 1000) m",
                self.resolution
            ));
        }
        self.weight.validate()?;
        if self.max_weight.is_nan() || self.max_weight <= 0.0 {
            return bad(format!("max_weight {} must be > 0", self.max_weight));
        }
        if !(self.min_normal_cosine > 0.0 && self.min_normal_cosine <= 1.0) {
            return bad(format!(
                "min_normal_cosine {} must be in (0, 1]",
                self.min_normal_cosine
            ));
        }
        Ok(())
    }
}

impl SdfConfig {
    /// τ of the finest level: the setting, or max(3σ, 2s).
    pub fn truncation(&self) -> f64 {
        self.truncation
            .unwrap_or((3.0 * self.range_sigma).max(2.0 * self.resolution))
    }

    /// The parameters of level `level` (0 = finest): s_ℓ = 2^ℓ·s, τ_ℓ = max(τ, 2·s_ℓ), ε and W_max
    /// as at the finest level, D = τ_ℓ.
    pub fn level(&self, level: usize) -> LevelParams {
        let resolution = self.resolution * (1u64 << level.min(62)) as f64;
        let truncation = self.truncation().max(2.0 * resolution);
        let falloff_start = self
            .falloff_start
            .unwrap_or((2.0 * self.range_sigma).min(0.5 * self.truncation()));
        LevelParams {
            resolution,
            weight: WeightFunction {
                falloff: self.falloff,
                truncation,
                falloff_start,
                taper_start: truncation,
            },
            max_weight: self.max_weight.unwrap_or(f64::INFINITY),
            carve_free_space: self.carve_free_space,
            normal_correction: self.normal_correction,
            min_normal_cosine: self.min_normal_cosine,
        }
    }

    /// Checks the settings and every level they resolve to.
    ///
    /// # Errors
    /// [`Error::Config`] naming the first bad field.
    pub fn validate(&self) -> Result<()> {
        let bad = |what: String| Err(Error::Config(format!("sdf: {what}")));
        if !(self.range_sigma.is_finite() && self.range_sigma >= 0.0) {
            return bad(format!("range_sigma {} must be >= 0", self.range_sigma));
        }
        if !(1..=MAX_LEVELS).contains(&self.levels) {
            return bad(format!(
                "levels {} must be in 1..={MAX_LEVELS}",
                self.levels
            ));
        }
        if self.max_weight.is_some_and(|w| !(w.is_finite() && w > 0.0)) {
            return bad("max_weight must be finite and > 0".into());
        }
        let sizes = 2..=(1usize << 20);
        if !sizes.contains(&self.grid_size) || !sizes.contains(&self.grid_max_size) {
            return bad("grid_size and grid_max_size must be in 2..=2^20".into());
        }
        if self.grid_max_size < self.grid_size {
            return bad("grid_max_size must be >= grid_size".into());
        }
        (0..self.levels).try_for_each(|l| self.level(l).validate())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_follow_sigma_and_resolution() {
        let c = SdfConfig::default();
        assert!(c.validate().is_ok());
        // σ = 3 cm, s = 5 cm: τ = max(9, 10) cm, ε = min(6, 5) cm.
        let l0 = c.level(0);
        assert!((l0.truncation() - 0.1).abs() < 1e-12);
        assert!((l0.weight.falloff_start - 0.05).abs() < 1e-12);
        let l2 = c.level(2);
        assert!((l2.resolution - 0.2).abs() < 1e-12 && (l2.truncation() - 0.4).abs() < 1e-12);
        let noisy = SdfConfig {
            range_sigma: 0.1,
            ..c.clone()
        };
        assert!((noisy.truncation() - 0.3).abs() < 1e-12);
        assert!((noisy.level(0).weight.falloff_start - 0.15).abs() < 1e-12);
    }

    #[test]
    fn rejects_bad_settings() {
        let with = |f: fn(&mut SdfConfig)| {
            let mut c = SdfConfig::default();
            f(&mut c);
            c.validate()
        };
        assert!(with(|c| c.resolution = 0.0).is_err());
        assert!(with(|c| c.levels = 0).is_err());
        assert!(with(|c| c.levels = 40).is_err());
        assert!(with(|c| c.truncation = Some(-1.0)).is_err());
        assert!(with(|c| c.falloff_start = Some(0.5)).is_err());
        assert!(with(|c| c.max_weight = Some(0.0)).is_err());
        assert!(with(|c| c.range_sigma = f64::NAN).is_err());
        assert!(with(|c| c.grid_max_size = 10).is_err());
        let t: SdfConfig = toml::from_str("falloff = \"exponential\"\nlevels = 4").unwrap();
        assert_eq!((t.falloff, t.levels), (Falloff::Exponential, 4));
    }
}
