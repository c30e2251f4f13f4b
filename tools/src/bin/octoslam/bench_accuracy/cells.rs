//! The matrix's cells: per (world, sensor, pilot, method), the runs of all seeds summarised —
//! mean RMSE with its 95 % confidence interval (Student's t), the largest of the runs' maximum
//! errors, the number of diverged runs, the mean map quality, and on 3D-map rows the ratio of
//! the 3D-map mean RMSE to the 2D map's.
//!
//! Entry points: [`cells`], [`Cell`], [`find`].

use octoslam::config::{MapMode, MappingPolicy};
use octoslam::Result;
use octoslam_tools::eval::TrialSummary;

use super::execute::RunRecord;
use super::plan::{Plan, SensorSetting};
use crate::demo::surface::QualityMean;
use crate::sim::Pilot;

/// One row of the matrix.
#[derive(Debug, Clone)]
pub struct Cell {
    /// World.
    pub world: String,
    /// Laser setting.
    pub sensor: SensorSetting,
    /// Pilot.
    pub pilot: Pilot,
    /// Registration map.
    pub mode: MapMode,
    /// Mapping policy.
    pub mapping: MappingPolicy,
    /// RMSE over the seeds (values in seed order).
    pub rmse: TrialSummary,
    /// Largest of the runs' maximum position errors (m).
    pub max_error: f64,
    /// Runs whose maximum error exceeds the divergence threshold.
    pub diverged: usize,
    /// Mean map quality.
    pub quality: Option<QualityMean>,
    /// On 3D-map rows: 3D-map mean RMSE / the mean RMSE of the 2D map with [`Cell::ratio_vs`].
    pub ratio: Option<f64>,
    /// The 2D map's mapping policy the ratio compares with: the same policy where the world has
    /// both, else threshold (hector_mapping's).
    pub ratio_vs: Option<MappingPolicy>,
}

/// The cell of `(world, sensor, pilot, mode, mapping)`, if it was run.
pub fn find<'a>(
    cells: &'a [Cell],
    world: &str,
    sensor: SensorSetting,
    pilot: Pilot,
    method: (MapMode, MappingPolicy),
) -> Option<&'a Cell> {
    cells.iter().find(|c| {
        c.world == world && c.sensor == sensor && c.pilot == pilot && (c.mode, c.mapping) == method
    })
}

/// Every cell of `plan` with runs in `records`, in table order (world, sensor, pilot, method).
///
/// # Errors
/// A non-finite RMSE.
pub fn cells(plan: &Plan, records: &[RunRecord]) -> Result<Vec<Cell>> {
    let mut out = Vec::new();
    for world in &plan.worlds {
        for &sensor in &plan.sensors {
            for &pilot in &plan.pilots {
                for (mode, mapping) in plan.methods_for(world) {
                    let mut runs: Vec<&RunRecord> = records
                        .iter()
                        .filter(|r| {
                            &r.job.world == world
                                && r.job.sensor == sensor
                                && r.job.pilot == pilot
                                && (r.mode, r.mapping) == (mode, mapping)
                        })
                        .collect();
                    runs.sort_by_key(|r| r.job.seed);
                    if runs.is_empty() {
                        continue;
                    }
                    out.push(cell(world, sensor, pilot, (mode, mapping), &runs)?);
                }
            }
        }
    }
    let snapshot = out.clone();
    for c in out.iter_mut().filter(|c| c.mode == MapMode::ThreeD) {
        let same = find(
            &snapshot,
            &c.world,
            c.sensor,
            c.pilot,
            (MapMode::TwoD, c.mapping),
        );
        let threshold = (MapMode::TwoD, MappingPolicy::Threshold);
        let two = same.or_else(|| find(&snapshot, &c.world, c.sensor, c.pilot, threshold));
        if let Some(two) = two {
            c.ratio = Some(c.rmse.mean / two.rmse.mean);
            c.ratio_vs = Some(two.mapping);
        }
    }
    Ok(out)
}

fn cell(
    world: &str,
    sensor: SensorSetting,
    pilot: Pilot,
    (mode, mapping): (MapMode, MappingPolicy),
    runs: &[&RunRecord],
) -> Result<Cell> {
    let values: Vec<f64> = runs.iter().map(|r| r.rmse).collect();
    Ok(Cell {
        world: world.to_string(),
        sensor,
        pilot,
        mode,
        mapping,
        rmse: TrialSummary::new(&values)?,
        max_error: runs.iter().map(|r| r.max_error).fold(0.0, f64::max),
        diverged: runs.iter().filter(|r| r.diverged()).count(),
        quality: QualityMean::of(runs.iter().filter_map(|r| r.quality.as_ref())),
        ratio: None,
        ratio_vs: None,
    })
}
