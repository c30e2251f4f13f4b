//! Reading `runs.csv` (or an interrupted run's `runs.partial.csv`) back, so that the tables,
//! CSV of cells and plots can be made again without flying (`--from-runs`).
//!
//! Entry point: [`read_runs`].

use std::path::Path;

use octoslam::config::{MapMode, MappingPolicy};
use octoslam::{Error, Result};
use octoslam_tools::eval::MapQuality;

use super::execute::RunRecord;
use super::plan::{Job, SensorSetting};
use crate::demo::trial::method_tag;
use crate::eval::with_path;
use crate::sim::Pilot;

/// The records of a runs file and its seed set (`tuning`, `held-out`, `custom`).
///
/// # Errors
/// The file cannot be read, or a line does not parse.
pub fn read_runs(path: &Path) -> Result<(Vec<RunRecord>, &'static str)> {
    let text = std::fs::read_to_string(path).map_err(|e| with_path(path)(e.into()))?;
    let mut seed_set = "custom";
    let mut records = Vec::new();
    for (k, line) in text.lines().enumerate().skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        let bad = || Error::format(format!("{}:{}: {line:?}", path.display(), k + 1));
        let (record, set) = parse(&f).ok_or_else(bad)?;
        seed_set = set;
        records.push(record);
    }
    Ok((records, seed_set))
}

fn parse(f: &[&str]) -> Option<(RunRecord, &'static str)> {
    if f.len() != 21 {
        return None;
    }
    let num = |i: usize| f[i].parse::<f64>().ok();
    let count = |i: usize| f[i].parse::<usize>().ok();
    let sensor = SensorSetting::ALL.into_iter().find(|s| s.name() == f[1])?;
    let pilot = [Pilot::Gentle, Pilot::Normal, Pilot::Brisk]
        .into_iter()
        .find(|p| p.style().name() == f[2])?;
    let set = ["tuning", "held-out", "custom"]
        .into_iter()
        .find(|s| *s == f[3])?;
    let methods = [MapMode::TwoD, MapMode::ThreeD]
        .into_iter()
        .flat_map(|m| [MappingPolicy::Threshold, MappingPolicy::Constant].map(|p| (m, p)));
    let (mode, mapping) = methods
        .into_iter()
        .find(|&(m, p)| method_tag(m, p) == f[5])?;
    let quality = match (num(9), num(10), num(11), count(12), count(13)) {
        (Some(precision), Some(recall), Some(mean_distance), Some(occupied), Some(observed)) => {
            Some(MapQuality {
                precision,
                recall,
                mean_distance,
                occupied,
                observed,
            })
        }
        _ => None,
    };
    let job = Job {
        world: f[0].to_string(),
        sensor,
        pilot,
        seed: f[4].parse().ok()?,
    };
    let record = RunRecord {
        job,
        mode,
        mapping,
        rmse: num(6)?,
        max_error: num(7)?,
        quality,
        scans: (count(14)?, count(15)?, count(16)?),
        wall_s: num(17)?,
        flight: (num(18)?, num(19)?, num(20)?),
    };
    Some((record, set))
}
