//! What one level of a signed-distance pyramid is, for the 2D grid and the 3D volume alike:
//! made from its parameters, fused with a scan, sampled at a point.
//!
//! Entry point: [`SdfLevel`] (implemented by [`SdfGrid2`] and [`SdfVolume`]).

use super::beam::BeamOutcome;
use super::config::{LevelParams, SdfConfig};
use super::grid2::SdfGrid2;
use super::interp::SdfSample;
use super::volume::SdfVolume;
use crate::math::{Vec2, Vec3};
use crate::Result;

/// One resolution of a signed-distance map.
pub trait SdfLevel: Sized {
    /// 2 for the grid, 3 for the volume (the file format's kind, docs/design.md §18.6).
    const DIMENSIONS: u32;

    /// An empty level with `params`, sized from `config` (level `level`, 0 = finest).
    ///
    /// # Errors
    /// [`crate::Error::Config`] for bad parameters.
    fn create(params: LevelParams, config: &SdfConfig, level: usize) -> Result<Self>;

    /// The level's parameters.
    fn params(&self) -> &LevelParams;

    /// Fuses the beams `origin → endpoints[i]` with optional unit normals (all finite; the
    /// grid uses x and y only).
    fn fuse(&mut self, origin: &Vec3, endpoints: &[Vec3], normals: &[Option<Vec3>]) -> BeamOutcome;

    /// Distance and gradient at `point_in_map`; `None` where unknown (the grid ignores z).
    fn sample_at(&self, point_in_map: &Vec3) -> Option<SdfSample>;

    /// [`SdfLevel::sample_at`], falling back to one slice where the 3D read is unknown
    /// ([`SdfVolume::sample_or_slice`]); the grid has nothing to fall back to.
    fn sample_or_slice(&self, point_in_map: &Vec3) -> Option<SdfSample> {
        self.sample_at(point_in_map)
    }
}

impl SdfLevel for SdfGrid2 {
    const DIMENSIONS: u32 = 2;

    fn create(params: LevelParams, config: &SdfConfig, level: usize) -> Result<Self> {
        let shrink = |n: usize| (n >> level).max(2);
        SdfGrid2::new(
            params,
            shrink(config.grid_size),
            shrink(config.grid_max_size),
        )
    }

    fn params(&self) -> &LevelParams {
        SdfGrid2::params(self)
    }

    fn fuse(&mut self, origin: &Vec3, endpoints: &[Vec3], normals: &[Option<Vec3>]) -> BeamOutcome {
        let flat: Vec<Vec2> = endpoints.iter().map(|p| p.xy()).collect();
        let flat_normals: Vec<Option<Vec2>> = normals
            .iter()
            .map(|n| n.and_then(|n| n.xy().try_normalize(1e-6)))
            .collect();
        self.fuse_scan(&origin.xy(), &flat, &flat_normals)
    }

    fn sample_at(&self, point_in_map: &Vec3) -> Option<SdfSample> {
        self.sample(point_in_map.x, point_in_map.y)
    }
}

impl SdfLevel for SdfVolume {
    const DIMENSIONS: u32 = 3;

    fn create(params: LevelParams, _config: &SdfConfig, _level: usize) -> Result<Self> {
        SdfVolume::new(params)
    }

    fn params(&self) -> &LevelParams {
        SdfVolume::params(self)
    }

    fn fuse(&mut self, origin: &Vec3, endpoints: &[Vec3], normals: &[Option<Vec3>]) -> BeamOutcome {
        self.fuse_scan(origin, endpoints, normals)
    }

    fn sample_at(&self, point_in_map: &Vec3) -> Option<SdfSample> {
        self.sample(point_in_map)
    }

    fn sample_or_slice(&self, point_in_map: &Vec3) -> Option<SdfSample> {
        SdfVolume::sample_or_slice(self, point_in_map)
    }
}
