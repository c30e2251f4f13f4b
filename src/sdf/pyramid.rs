//! A signed-distance map at L resolutions (cells s, 2s, …, 2^(L−1)·s), each level fused from
//! the same beams with its own truncation, for coarse-to-fine registration (docs/design.md
//! §18.5).
//!
//! Entry points: [`SdfPyramid`] ([`SdfPyramid::new`], [`SdfPyramid::fuse_scan`],
//! [`SdfPyramid::sample`]), [`SdfMap2`], [`SdfMap3`], [`FuseStats`].

use super::config::SdfConfig;
use super::grid2::SdfGrid2;
use super::level::SdfLevel;
use super::normals::scan_normals;
use super::volume::SdfVolume;
use super::SdfSample;
use crate::math::Vec3;
use crate::{Error, Result};

/// The 2D signed-distance map: a pyramid of dense grids.
pub type SdfMap2 = SdfPyramid<SdfGrid2>;
/// The 3D signed-distance map: a pyramid of sparse voxel volumes.
pub type SdfMap3 = SdfPyramid<SdfVolume>;

/// What a fused scan did, summed over the levels.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct FuseStats {
    /// Beams fused (per level).
    pub beams: usize,
    /// Beams with a surface normal for the correction.
    pub beams_with_normal: usize,
    /// Cell updates over all levels.
    pub cells_updated: usize,
    /// Cells on the rays that a level could not hold (a grid at its size bound).
    pub cells_outside: usize,
}

/// L levels of one kind (level 0 = finest), all fused from every scan.
#[derive(Debug, Clone, PartialEq)]
pub struct SdfPyramid<L> {
    config: SdfConfig,
    levels: Vec<L>,
}

impl<L: SdfLevel> SdfPyramid<L> {
    /// An empty map.
    ///
    /// # Errors
    /// [`Error::Config`] if `config` does not validate.
    pub fn new(config: &SdfConfig) -> Result<Self> {
        config.validate()?;
        let levels = (0..config.levels)
            .map(|l| L::create(config.level(l), config, l))
            .collect::<Result<_>>()?;
        Ok(Self {
            config: config.clone(),
            levels,
        })
    }

    /// A map from levels read elsewhere (the file reader); `levels` must match `config`.
    pub(crate) fn from_parts(config: SdfConfig, levels: Vec<L>) -> Self {
        Self { config, levels }
    }

    /// The settings the map was made with.
    pub fn config(&self) -> &SdfConfig {
        &self.config
    }

    /// Number of levels.
    pub fn level_count(&self) -> usize {
        self.levels.len()
    }

    /// Level `k` (0 = finest).
    pub fn level(&self, k: usize) -> Option<&L> {
        self.levels.get(k)
    }

    /// Distance and gradient at `point_in_map` on level `k`; `None` where unknown.
    pub fn sample(&self, point_in_map: &Vec3, k: usize) -> Option<SdfSample> {
        self.levels.get(k)?.sample_at(point_in_map)
    }

    /// Fuses one scan: beams from `origin` (the laser's origin in the map frame) to each of
    /// `endpoints_in_map`, with normals from the neighbouring endpoints when the configuration
    /// asks for the correction.
    ///
    /// # Errors
    /// [`Error::Rejected`] if the origin or an endpoint is non-finite; the map is unchanged.
    pub fn fuse_scan(&mut self, origin: &Vec3, endpoints_in_map: &[Vec3]) -> Result<FuseStats> {
        check_finite(origin, endpoints_in_map)?;
        let normals = if self.config.normal_correction {
            scan_normals(origin, endpoints_in_map, 4.0 * self.config.resolution)
        } else {
            vec![None; endpoints_in_map.len()]
        };
        Ok(self.fuse_checked(origin, endpoints_in_map, &normals))
    }

    /// [`SdfPyramid::fuse_scan`] with the caller's unit normals (`None` = no correction for
    /// that beam).
    ///
    /// # Errors
    /// [`Error::Rejected`] for a non-finite input, a normal that is not a unit vector, or a
    /// length mismatch; the map is unchanged.
    pub fn fuse_scan_with_normals(
        &mut self,
        origin: &Vec3,
        endpoints_in_map: &[Vec3],
        normals: &[Option<Vec3>],
    ) -> Result<FuseStats> {
        check_finite(origin, endpoints_in_map)?;
        if normals.len() != endpoints_in_map.len() {
            return Err(Error::Rejected(format!(
                "sdf: {} normals for {} endpoints",
                normals.len(),
                endpoints_in_map.len()
            )));
        }
        let unit = |n: &Vec3| n.iter().all(|v| v.is_finite()) && (n.norm() - 1.0).abs() < 1e-6;
        if !normals.iter().flatten().all(unit) {
            return Err(Error::Rejected("sdf: a normal is not a unit vector".into()));
        }
        Ok(self.fuse_checked(origin, endpoints_in_map, normals))
    }

    fn fuse_checked(
        &mut self,
        origin: &Vec3,
        ends: &[Vec3],
        normals: &[Option<Vec3>],
    ) -> FuseStats {
        let mut stats = FuseStats {
            beams: ends.len(),
            beams_with_normal: normals.iter().flatten().count(),
            ..FuseStats::default()
        };
        for level in &mut self.levels {
            let out = level.fuse(origin, ends, normals);
            stats.cells_updated += out.cells_updated;
            stats.cells_outside += out.cells_outside;
        }
        stats
    }
}

fn check_finite(origin: &Vec3, endpoints: &[Vec3]) -> Result<()> {
    if !origin.iter().all(|v| v.is_finite()) {
        return Err(Error::Rejected(format!(
            "sdf: non-finite origin {origin:?}"
        )));
    }
    if let Some(i) = endpoints
        .iter()
        .position(|p| !p.iter().all(|v| v.is_finite()))
    {
        return Err(Error::Rejected(format!("sdf: endpoint {i} is non-finite")));
    }
    Ok(())
}
