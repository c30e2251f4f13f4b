//! One scan's beams in the stabilized frame (base_link without roll and pitch, docs/design.md
//! §3.1, eq. (3)): `d'ᵢ = Ry(θ)·Rx(φ)·base_from_laser·dᵢ`, the 2D baseline's down-projection
//! (§14.1, eq. (35)) and the clearing rays of beams without a return (§4.3).
//!
//! Entry points: [`StabilizedBeams`], [`PreparedScan`] (the beams with z, ready to match).

use crate::config::MapMode;
use crate::matching::StabilizedScan;
use crate::math::{Iso3, Vec3};
use crate::scan::{down_project, points_in_stabilized, stabilized_from_laser};
use crate::scan::{Attitude, FilterConfig, FilteredScan, SkipCounts};

/// One scan ready for matching and mapping.
#[derive(Debug, Clone, PartialEq)]
pub struct PreparedScan {
    /// The beams in the stabilized frame.
    pub beams: StabilizedBeams,
    /// Height of the base origin in the map frame (m).
    pub z: f64,
    /// Beams the filter dropped, by reason.
    pub skipped: SkipCounts,
    /// Which map the scan is registered against.
    pub mode: MapMode,
}

impl PreparedScan {
    /// The matcher's input: the mode's endpoints at height `z`.
    pub fn matched(&self) -> StabilizedScan<'_> {
        StabilizedScan {
            points_in_stabilized: self.beams.matched_points(self.mode),
            z: self.z,
        }
    }
}

/// The beams of one scan in the stabilized frame (m).
#[derive(Debug, Clone, PartialEq)]
pub struct StabilizedBeams {
    /// Ry(θ) · Rx(φ) · base_from_laser.
    pub stabilized_from_laser: Iso3,
    /// Every endpoint d'ᵢ (all of them are mapped in 3D).
    pub points: Vec<Vec3>,
    /// The endpoints registered in 3D: `points` without the floor hits
    /// ([`FilterConfig::floor_clearance`]).
    pub registered_points: Vec<Vec3>,
    /// The endpoints inside the z band and above the floor clearance, flattened to z = 0 (the
    /// 2D baseline's points).
    pub flat_points: Vec<Vec3>,
    /// Unit directions of the beams without a return.
    pub no_return_directions: Vec<Vec3>,
}

impl StabilizedBeams {
    /// Rotates the filtered beams by roll and pitch and moves them by the laser's mounting;
    /// `surface_below` is the height (m) of the surface under the vehicle relative to the base
    /// (−h for a downward range h; `None` when unknown), below which the floor hits lie.
    pub fn new(
        beams: &FilteredScan,
        attitude: &Attitude,
        base_from_laser: &Iso3,
        filter: &FilterConfig,
        surface_below: Option<f64>,
    ) -> Self {
        let stabilized_from_laser = stabilized_from_laser(attitude, base_from_laser);
        let points = points_in_stabilized(&beams.points_in_laser, attitude, base_from_laser);
        let registered_points = above_floor(&points, surface_below, filter.floor_clearance);
        let flat_points = down_project(&registered_points, &stabilized_from_laser, filter);
        let no_return_directions = beams
            .no_return_directions
            .iter()
            .map(|d| stabilized_from_laser.rotation * d)
            .collect();
        Self {
            stabilized_from_laser,
            points,
            registered_points,
            flat_points,
            no_return_directions,
        }
    }

    /// The endpoints registered in `mode`: all but the floor hits in 3D, the flattened band in
    /// 2D.
    pub fn matched_points(&self, mode: MapMode) -> &[Vec3] {
        match mode {
            MapMode::ThreeD => &self.registered_points,
            MapMode::TwoD => &self.flat_points,
        }
    }

    /// The laser origin in the stabilized frame.
    pub fn laser_origin(&self) -> Vec3 {
        self.stabilized_from_laser.translation.vector
    }

    /// The points `distance` (m) from the laser origin along each no-return beam.
    pub fn clear_points(&self, distance: f64) -> Vec<Vec3> {
        let origin = self.laser_origin();
        self.no_return_directions
            .iter()
            .map(|d| origin + d * distance)
            .collect()
    }

    /// [`StabilizedBeams::clear_points`] inside the z band, flattened (the 2D map's clearing).
    pub fn flat_clear_points(&self, distance: f64, filter: &FilterConfig) -> Vec<Vec3> {
        down_project(
            &self.clear_points(distance),
            &self.stabilized_from_laser,
            filter,
        )
    }
}

/// The points more than `clearance` above `surface_below` (all of them when the surface is
/// unknown or the clearance is 0). A horizontal floor is the same under every (x, y, ψ): its
/// hits constrain nothing the match solves for, yet where the floor is mapped only in patches
/// (a tilted scanner sweeps it ahead of the vehicle) the patch edges pull them back to where
/// the floor was seen before (docs/design.md §3.4, eq. (50)).
fn above_floor(points: &[Vec3], surface_below: Option<f64>, clearance: f64) -> Vec<Vec3> {
    match surface_below {
        Some(floor) if clearance > 0.0 => points
            .iter()
            .filter(|d| d.z > floor + clearance)
            .copied()
            .collect(),
        _ => points.to_vec(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::iso3_from_xyz_rpy;

    #[test]
    fn clearing_rays_start_at_the_laser_and_follow_the_tilt() {
        let beams = FilteredScan {
            points_in_laser: vec![Vec3::new(2.0, 0.0, 0.0), Vec3::new(0.0, 3.0, 0.0)],
            no_return_directions: vec![Vec3::new(1.0, 0.0, 0.0)],
            ..Default::default()
        };
        let pitch = 0.3;
        let attitude = Attitude {
            pitch,
            ..Default::default()
        };
        let mount = iso3_from_xyz_rpy(0.1, 0.0, 0.2, 0.0, 0.0, 0.0);
        let s = StabilizedBeams::new(&beams, &attitude, &mount, &FilterConfig::default(), None);
        assert_eq!(s.points.len(), 2);
        assert_eq!(s.matched_points(MapMode::TwoD).len(), 2);
        let clear = s.clear_points(4.0);
        let expect = s.laser_origin() + 4.0 * Vec3::new(pitch.cos(), 0.0, -pitch.sin());
        assert!((clear[0] - expect).norm() < 1e-12, "{clear:?}");
        // 4·sin 0.3 = 1.18 m below the laser: outside the ±1 m band.
        assert!(s
            .flat_clear_points(4.0, &FilterConfig::default())
            .is_empty());
        assert_eq!(s.flat_clear_points(2.0, &FilterConfig::default()).len(), 1);
    }
}
