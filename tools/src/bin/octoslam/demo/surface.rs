//! The true surface of a built-in world, for scoring maps (shared by `demo` and
//! `bench-accuracy`): the world with its surface samples, and the samples one flight observed.
//!
//! Entry points: [`WorldSurface::new`], [`WorldSurface::reference`], [`QualityMean`].

use octoslam::config::SlamConfig;
use octoslam::math::Vec3;
use octoslam::Result;
use octoslam_tools::eval::{voxel_tolerance, MapQuality, SurfaceReference};
use octoslam_tools::sim::{Flight, World};

/// Spacing of the true-surface samples (m): the default map resolution, so that every surface
/// voxel holds about four samples.
pub const SAMPLE_SPACING: f64 = 0.05;

/// A world and points spread over its true surface.
pub struct WorldSurface {
    /// The world.
    pub world: World,
    /// Its surface samples, [`SAMPLE_SPACING`] apart.
    pub samples: Vec<Vec3>,
}

impl WorldSurface {
    /// The built-in world `name` and its samples.
    ///
    /// # Errors
    /// An unknown world.
    pub fn new(name: &str) -> Result<WorldSurface> {
        let world = World::by_name(name)?;
        let samples = world.surface_samples(SAMPLE_SPACING);
        Ok(WorldSurface { world, samples })
    }

    /// The samples `flight`'s beams observed, at the tolerance of the default map resolution.
    pub fn reference(&self, flight: &Flight) -> SurfaceReference {
        let tolerance = voxel_tolerance(SlamConfig::default().map.map_resolution);
        SurfaceReference::new(&self.samples, &flight.beam_endpoints(), tolerance)
    }
}

/// Means of map-quality figures over trials.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QualityMean {
    /// Mean precision.
    pub precision: f64,
    /// Mean recall.
    pub recall: f64,
    /// Mean of the mean surface distances (m).
    pub mean_distance: f64,
}

impl QualityMean {
    /// The means over `qualities`; `None` for none.
    pub fn of<'a>(qualities: impl IntoIterator<Item = &'a MapQuality>) -> Option<QualityMean> {
        let all: Vec<&MapQuality> = qualities.into_iter().collect();
        let n = all.len() as f64;
        let mean = |f: fn(&MapQuality) -> f64| all.iter().map(|q| f(q)).sum::<f64>() / n;
        (!all.is_empty()).then(|| QualityMean {
            precision: mean(|q| q.precision),
            recall: mean(|q| q.recall),
            mean_distance: mean(|q| q.mean_distance),
        })
    }

    /// `P / R / d̄`, e.g. `0.91 / 0.74 / 0.024`.
    pub fn cell(&self) -> String {
        format!(
            "{:.2} / {:.2} / {:.3}",
            self.precision, self.recall, self.mean_distance
        )
    }
}
