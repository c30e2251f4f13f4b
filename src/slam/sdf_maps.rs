//! The pipeline's signed-distance maps (`map.kind = "sdf"`, docs/design.md §18.9): a 2D grid
//! pyramid fused from the down-projected endpoints in mode "2d", a sparse 3D volume pyramid
//! fused from all endpoints in mode "3d"; scans are registered against them instead of the
//! occupancy maps.
//!
//! Entry point: the crate-internal `SdfMaps` (new, register, insert).

use super::projection::StabilizedBeams;
use crate::config::{MapKind, MapMode, SlamConfig};
use crate::matching::{MatchResult, MatcherConfig, StabilizedScan};
use crate::math::Vec3;
use crate::scan::PlanarPose;
use crate::sdf::{SdfMap2, SdfMap3, SdfMatchView};
use crate::Result;

/// The registration map of kind "sdf", of the mode's dimension.
#[derive(Debug, Clone)]
pub(crate) enum SdfMaps {
    TwoD(SdfMap2),
    ThreeD(SdfMap3),
}

impl SdfMaps {
    /// Empty maps for `config`, or `None` for `map.kind = "occupancy"`.
    pub(crate) fn new(config: &SlamConfig) -> Result<Option<Self>> {
        if config.map.kind != MapKind::Sdf {
            return Ok(None);
        }
        let sdf = config.map.sdf_config();
        Ok(Some(match config.map.mode {
            MapMode::TwoD => SdfMaps::TwoD(SdfMap2::new(&sdf)?),
            MapMode::ThreeD => SdfMaps::ThreeD(SdfMap3::new(&sdf)?),
        }))
    }

    /// Gauss–Newton from `predicted`; in 3D an endpoint between a swept and an unswept slice
    /// is read from the swept one.
    pub(crate) fn register(
        &self,
        scan: &StabilizedScan<'_>,
        predicted: &PlanarPose,
        matcher: &MatcherConfig,
    ) -> Result<MatchResult> {
        match self {
            SdfMaps::TwoD(map) => SdfMatchView::new(map).match_scan(scan, predicted, matcher),
            SdfMaps::ThreeD(map) => SdfMatchView::new(map)
                .with_slice_fallback(true)
                .match_scan(scan, predicted, matcher),
        }
    }

    /// Fuses the scan at `pose`, base height `z`: the flattened endpoints from the flattened
    /// laser origin in 2D, every endpoint from the laser origin in 3D.
    ///
    /// # Errors
    /// [`crate::Error::Rejected`] for a non-finite point; nothing is changed then.
    pub(crate) fn insert(
        &mut self,
        beams: &StabilizedBeams,
        pose: &PlanarPose,
        z: f64,
    ) -> Result<()> {
        let t = pose.with_trig();
        let to_map = |points: &[Vec3], z: f64| -> Vec<Vec3> {
            points.iter().map(|d| t.apply(d, z)).collect()
        };
        match self {
            SdfMaps::TwoD(map) => {
                let origin = t.apply(&beams.laser_origin(), 0.0);
                map.fuse_scan(
                    &Vec3::new(origin.x, origin.y, 0.0),
                    &to_map(&beams.flat_points, 0.0),
                )?;
            }
            SdfMaps::ThreeD(map) => {
                map.fuse_scan(
                    &t.apply(&beams.laser_origin(), z),
                    &to_map(&beams.points, z),
                )?;
            }
        }
        Ok(())
    }
}
