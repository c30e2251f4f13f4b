//! The matrix's outputs: `runs.csv` (one line per run), `cells.csv` (one line per cell and
//! method) and the Markdown tables of `summary.md` (also printed): the headline table, 3D map
//! with constant mapping against 2D map with threshold mapping in every cell; the demo worlds'
//! same-policy comparisons; the cells where a map diverges or the 3D map is worse.
//!
//! Entry points: [`runs_csv`], [`cells_csv`], [`headline_table`], [`policy_table`],
//! [`findings`].

use std::fmt::Write as _;

use octoslam::config::{MapMode, MappingPolicy};
use octoslam_tools::eval::TrialSummary;

use super::cells::{find, Cell};
use super::execute::{record_tag, RunRecord};
use super::plan::{Plan, DEMO_WORLDS};
use crate::demo::trial::{mapping_name, method_tag};

const THREE_C: (MapMode, MappingPolicy) = (MapMode::ThreeD, MappingPolicy::Constant);
const TWO_T: (MapMode, MappingPolicy) = (MapMode::TwoD, MappingPolicy::Threshold);

/// The header of `runs.csv`.
pub const RUNS_HEADER: &str =
    "world,sensor,pilot,seed_set,seed,method,rmse_m,max_error_m,diverged,\
map_precision,map_recall,map_mean_distance_m,occupied_voxels,observed_samples,scans,scans_used,\
scans_mapped,wall_s,path_m,max_speed_mps,max_tilt_rad\n";

/// One line of `runs.csv`.
pub fn run_line(seed_set: &str, r: &RunRecord) -> String {
    let q = r.quality.map_or(",,,,".to_string(), |q| {
        let (p, rc, d) = (q.precision, q.recall, q.mean_distance);
        format!("{p:.4},{rc:.4},{d:.4},{},{}", q.occupied, q.observed)
    });
    let (n, used, mapped) = r.scans;
    let (path, speed, tilt) = r.flight;
    format!(
        "{},{},{},{seed_set},{},{},{:.6},{:.6},{},{q},{n},{used},{mapped},{:.3},{path:.1},{speed:.2},{tilt:.3}\n",
        r.job.world,
        r.job.sensor.name(),
        r.job.pilot.style().name(),
        r.job.seed,
        record_tag(r),
        r.rmse,
        r.max_error,
        u8::from(r.diverged()),
        r.wall_s,
    )
}

/// One line per run.
pub fn runs_csv(plan: &Plan, records: &[RunRecord]) -> String {
    let mut csv = String::from(RUNS_HEADER);
    for r in records {
        csv.push_str(&run_line(plan.seed_set, r));
    }
    csv
}

/// One line per cell and method.
pub fn cells_csv(plan: &Plan, cells: &[Cell]) -> String {
    let mut csv = String::from(
        "world,sensor,pilot,seed_set,method,runs,rmse_mean_m,rmse_ci95_low_m,rmse_ci95_high_m,\
         rmse_std_m,max_error_m,diverged,map_precision,map_recall,map_mean_distance_m,\
         ratio_3d_2d,ratio_vs\n",
    );
    for c in cells {
        let (lo, hi) = c
            .rmse
            .ci95()
            .map_or((String::new(), String::new()), |(l, h)| {
                (format!("{l:.6}"), format!("{h:.6}"))
            });
        let q = c.quality.map_or(",,".to_string(), |q| {
            let (p, rc, d) = (q.precision, q.recall, q.mean_distance);
            format!("{p:.4},{rc:.4},{d:.4}")
        });
        let ratio = c.ratio.map_or(String::new(), |r| format!("{r:.3}"));
        let vs = c
            .ratio_vs
            .map_or(String::new(), |m| method_tag(MapMode::TwoD, m));
        let _ = writeln!(
            csv,
            "{},{},{},{},{},{},{:.6},{lo},{hi},{:.6},{:.6},{},{q},{ratio},{vs}",
            c.world,
            c.sensor.name(),
            c.pilot.style().name(),
            plan.seed_set,
            method_tag(c.mode, c.mapping),
            c.rmse.values.len(),
            c.rmse.mean,
            c.rmse.std,
            c.max_error,
            c.diverged,
        );
    }
    csv
}

/// `0.1234 [0.0800, 0.1668]`.
fn mean_ci(s: &TrialSummary) -> String {
    match s.ci95() {
        Some((lo, hi)) => format!("{:.4} [{lo:.4}, {hi:.4}]", s.mean),
        None => format!("{:.4}", s.mean),
    }
}

/// `max err / diverged of runs`, e.g. `1.83 / 3 of 5`.
fn worst(c: &Cell) -> String {
    format!(
        "{:.2} / {} of {}",
        c.max_error,
        c.diverged,
        c.rmse.values.len()
    )
}

fn quality(c: &Cell) -> String {
    c.quality.map_or("–".into(), |q| q.cell())
}

/// The headline table: per cell, 3D map (constant) against 2D map (threshold).
pub fn headline_table(plan: &Plan, cells: &[Cell]) -> (Vec<String>, Vec<Vec<String>>) {
    let header = [
        "world".to_string(),
        "sensor".into(),
        "pilot".into(),
        "3D RMSE mean [95 % CI] (m)".into(),
        "3D max err (m) / diverged".into(),
        "2D RMSE mean [95 % CI] (m)".into(),
        "2D max err (m) / diverged".into(),
        "3D/2D".into(),
        "3D map P / R / d̄ (m)".into(),
        "2D map P / R / d̄ (m)".into(),
    ];
    let mut rows = Vec::new();
    for world in &plan.worlds {
        for &sensor in &plan.sensors {
            for &pilot in &plan.pilots {
                let three = find(cells, world, sensor, pilot, THREE_C);
                let two = find(cells, world, sensor, pilot, TWO_T);
                let (Some(three), Some(two)) = (three, two) else {
                    continue;
                };
                rows.push(vec![
                    world.clone(),
                    sensor.name().into(),
                    pilot.style().name().into(),
                    mean_ci(&three.rmse),
                    worst(three),
                    mean_ci(&two.rmse),
                    worst(two),
                    format!("{:.2}", three.rmse.mean / two.rmse.mean),
                    quality(three),
                    quality(two),
                ]);
            }
        }
    }
    (header.to_vec(), rows)
}

/// On the demo's worlds: 3D map against 2D map under the same policy.
pub fn policy_table(plan: &Plan, cells: &[Cell]) -> (Vec<String>, Vec<Vec<String>>) {
    let header = [
        "world",
        "sensor",
        "pilot",
        "mapping",
        "2D RMSE mean [95 % CI] (m)",
        "3D RMSE mean [95 % CI] (m)",
        "3D/2D",
        "diverged 2D / 3D",
    ]
    .map(String::from);
    let mut rows = Vec::new();
    let worlds = plan
        .worlds
        .iter()
        .filter(|w| DEMO_WORLDS.contains(&w.as_str()));
    for world in worlds {
        for &sensor in &plan.sensors {
            for &pilot in &plan.pilots {
                for mapping in [MappingPolicy::Threshold, MappingPolicy::Constant] {
                    let two = find(cells, world, sensor, pilot, (MapMode::TwoD, mapping));
                    let three = find(cells, world, sensor, pilot, (MapMode::ThreeD, mapping));
                    let (Some(two), Some(three)) = (two, three) else {
                        continue;
                    };
                    rows.push(vec![
                        world.clone(),
                        sensor.name().into(),
                        pilot.style().name().into(),
                        mapping_name(mapping).into(),
                        mean_ci(&two.rmse),
                        mean_ci(&three.rmse),
                        format!("{:.2}", three.rmse.mean / two.rmse.mean),
                        format!("{} / {}", two.diverged, three.diverged),
                    ]);
                }
            }
        }
    }
    (header.to_vec(), rows)
}

/// Lines naming the cells where a map diverges, and where the 3D map's mean RMSE is above the
/// 2D map's (3D constant against 2D threshold).
pub fn findings(cells: &[Cell]) -> Vec<String> {
    let name = |c: &Cell| {
        format!(
            "{} / {} / {}",
            c.world,
            c.sensor.name(),
            c.pilot.style().name()
        )
    };
    let mut out = Vec::new();
    for c in cells.iter().filter(|c| c.diverged > 0) {
        let what = format!(
            "{}, {} mapping",
            crate::demo::trial::mode_name(c.mode),
            mapping_name(c.mapping)
        );
        out.push(format!(
            "diverged: {}: {what}: {} of {} runs (max error {:.2} m)",
            name(c),
            c.diverged,
            c.rmse.values.len(),
            c.max_error
        ));
    }
    for three in cells.iter().filter(|c| (c.mode, c.mapping) == THREE_C) {
        let Some(two) = find(cells, &three.world, three.sensor, three.pilot, TWO_T) else {
            continue;
        };
        if three.rmse.mean > two.rmse.mean {
            let apart = if three.rmse.ci95_apart(&two.rmse) {
                "CIs apart"
            } else {
                "CIs overlap"
            };
            out.push(format!(
                "3D worse than 2D: {}: 3D constant {:.4} m vs 2D threshold {:.4} m ({:.2}×, {apart})",
                name(three),
                three.rmse.mean,
                two.rmse.mean,
                three.rmse.mean / two.rmse.mean
            ));
        }
    }
    out
}
