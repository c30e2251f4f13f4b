//! `octoslam run --carmen F [--odometry …]`: a CARMEN log as the replay's input, with the
//! odometry source chosen on the command line (the reader's warnings printed to stderr).

use std::path::Path;

use octoslam::Result;
use octoslam_tools::io::{read_carmen_file, CarmenOptions, MemoryBudget, OdometrySource};

use super::replay::Priors;
use super::Input;
use crate::eval::{carmen_reference, with_path};

/// `--odometry` (CARMEN logs).
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Odometry {
    /// The ODOM lines, else the laser lines' odometry unless it is the log's own poses.
    Auto,
    /// The ODOM lines.
    OdomLines,
    /// The laser lines' odometry fields.
    LaserLines,
    /// No odometry prior.
    None,
}

impl Odometry {
    /// The reader's source.
    pub fn source(self) -> OdometrySource {
        match self {
            Self::Auto => OdometrySource::Auto,
            Self::OdomLines => OdometrySource::OdomLines,
            Self::LaserLines => OdometrySource::LaserLines,
            Self::None => OdometrySource::None,
        }
    }
}

/// Reads the log at `path` with the odometry source `odometry`, at most `budget` bytes of text.
pub fn read_carmen_input(path: &Path, odometry: Odometry, budget: MemoryBudget) -> Result<Input> {
    let options = CarmenOptions {
        odometry_source: odometry.source(),
        budget,
        ..CarmenOptions::default()
    };
    let carmen = read_carmen_file(path, &options).map_err(with_path(path))?;
    for warning in &carmen.warnings {
        eprintln!("WARNING: {}: {warning}", path.display());
    }
    let t = carmen.base_from_laser.translation.vector;
    let log = octoslam_tools::io::SensorLog {
        scans: carmen.scans.iter().map(|s| s.scan.clone()).collect(),
        base_from_laser: Some(crate::eval::iso2_to_iso3(&carmen.base_from_laser)),
        laser_frame: "laser".into(),
        ..Default::default()
    };
    let mut notes = vec![format!(
        "CARMEN: {} scans, {} odometry readings, prior from {:?}, laser at x = {:.3} m, y = {:.3} m",
        carmen.scans.len(),
        carmen.odometry.len(),
        carmen.odometry_source,
        t.x,
        t.y
    )];
    notes.extend(carmen.warnings.iter().map(|w| format!("WARNING: {w}")));
    let priors = Priors::PerScan(carmen.scans.iter().map(|s| s.prior).collect());
    let reference = if carmen.prior_is_reference {
        notes.push("no score: the log's poses are the odometry prior".into());
        Vec::new()
    } else {
        carmen_reference(&carmen)
    };
    Ok(Input {
        log,
        priors,
        reference,
        notes,
        carmen: true,
    })
}
