//! Box plots of the matrix, one per (sensor, pilot): a group per world, boxes for the 3D map
//! (constant mapping) and the 2D map (threshold mapping) in the paper's Fig. 2 style (mean,
//! 95 % CI, ± std, each seed's RMSE); a log axis when the values span decades (divergences).
//!
//! Entry point: [`write_plots`].

use std::path::Path;

use octoslam::config::{MapMode, MappingPolicy};
use octoslam::Result;
use octoslam_tools::report::{write_box_plot, BoxEntry, BoxGroup, BoxPlot};

use super::cells::{find, Cell};
use super::plan::{Plan, SensorSetting};
use crate::sim::Pilot;

const BOXES: [((MapMode, MappingPolicy), &str); 2] = [
    ((MapMode::TwoD, MappingPolicy::Threshold), "2D"),
    ((MapMode::ThreeD, MappingPolicy::Constant), "3D"),
];

/// Writes `plots/rmse_<sensor>_<pilot>.png` under `out`; returns the files (relative).
///
/// # Errors
/// Drawing or writing fails.
pub fn write_plots(out: &Path, plan: &Plan, cells: &[Cell]) -> Result<Vec<String>> {
    let mut written = Vec::new();
    for &sensor in &plan.sensors {
        for &pilot in &plan.pilots {
            let name = format!("plots/rmse_{}_{}.png", sensor.name(), pilot.style().name());
            if plot(&out.join(&name), plan, cells, sensor, pilot)? {
                written.push(name);
            }
        }
    }
    Ok(written)
}

/// One figure; `false` when no cell of it was run.
fn plot(
    path: &Path,
    plan: &Plan,
    cells: &[Cell],
    sensor: SensorSetting,
    pilot: Pilot,
) -> Result<bool> {
    let groups: Vec<BoxGroup> = plan
        .worlds
        .iter()
        .map(|world| BoxGroup {
            label: world.clone(),
            entries: BOXES
                .iter()
                .filter_map(|&(method, label)| {
                    find(cells, world, sensor, pilot, method).map(|c| BoxEntry {
                        label: label.into(),
                        summary: c.rmse.clone(),
                    })
                })
                .collect(),
        })
        .filter(|g| !g.entries.is_empty())
        .collect();
    if groups.is_empty() {
        return Ok(false);
    }
    let mut figure = BoxPlot {
        title: format!(
            "{}, {} pilot: position RMSE over {} {} seeds (2D map threshold, 3D map constant)",
            sensor.name(),
            pilot.style().name(),
            plan.seeds.len(),
            plan.seed_set
        ),
        y_label: "position RMSE (m)".into(),
        groups,
        log_y: false,
    };
    if figure.spans_decades() {
        figure.log_y = true;
        figure.y_label = "position RMSE (m, log scale)".into();
    }
    let width = 260 + 170 * figure.groups.len() as u32;
    let size = (width.max(700), 650);
    octoslam_tools::io::replace_with(path, |tmp| write_box_plot(tmp, &figure, size))?;
    Ok(true)
}
