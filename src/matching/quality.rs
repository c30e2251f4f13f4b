//! How well a pose fits the map: the endpoints that land on known cells, and of those the ones
//! on occupied cells (M > 0.5), on the finest level (docs/design.md §8.5).
//!
//! Entry points: [`occupancy_fit`] → [`OccupancyFit`].
//!
//! A scan registered where it belongs puts most of its endpoints that fall on known cells on
//! occupied ones; a diverged match puts them in free space. Endpoints in unknown space (0.5,
//! newly seen parts of the world) are left out, so exploring does not read as a bad match.

use super::endpoint_sampler::{with_sampler, EndpointSampler};
use super::{InterpolatedMap, PlanarPose, StabilizedScan};

/// |M − 0.5| at or below this reads as unknown.
const UNKNOWN_BAND: f64 = 1e-6;

/// Endpoint counts at one pose.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct OccupancyFit {
    /// Endpoints whose M is not 0.5 (known cells around them).
    pub known: usize,
    /// Of those, the ones with M > 0.5.
    pub occupied: usize,
}

impl OccupancyFit {
    /// `occupied / known`; 1 without known endpoints (nothing contradicts the pose).
    pub fn fraction(&self) -> f64 {
        if self.known == 0 {
            1.0
        } else {
            self.occupied as f64 / self.known as f64
        }
    }

    /// Whether the fit is judged at all (at least `min_known` known endpoints) and then below
    /// `threshold`.
    pub fn is_poor(&self, threshold: f64, min_known: usize) -> bool {
        self.known >= min_known.max(1) && self.fraction() < threshold
    }
}

/// The fit of `scan` at `pose` on `level` (module docs). Reads through
/// [`InterpolatedMap::sample_endpoint`] (the same values as `sample`), so a map that keeps
/// per-endpoint state reuses the cells of the match's last evaluation at this pose.
pub fn occupancy_fit<M: InterpolatedMap + ?Sized>(
    map: &M,
    scan: &StabilizedScan<'_>,
    pose: &PlanarPose,
    level: usize,
) -> OccupancyFit {
    with_sampler(map, scan, 1, |sampler| {
        sampled_occupancy_fit(sampler, pose, level)
    })
}

/// [`occupancy_fit`] over the samples of `sampler` (one thread or two: the same counts).
pub(super) fn sampled_occupancy_fit<M: InterpolatedMap + ?Sized>(
    sampler: &EndpointSampler<'_, M>,
    pose: &PlanarPose,
    level: usize,
) -> OccupancyFit {
    let mut fit = OccupancyFit::default();
    sampler.for_each(pose, level, |_, m| {
        let Some(m) = m else {
            return;
        };
        if (m.value - 0.5).abs() > UNKNOWN_BAND {
            fit.known += 1;
            fit.occupied += usize::from(m.value > 0.5);
        }
    });
    fit
}
