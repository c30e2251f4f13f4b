//! Flying the matrix: each job's flight is simulated once (and written as a bag on request),
//! the surface samples its beams observed are found, and the flight is replayed through each of
//! its world's methods with the demo's trial code — the replay path of `octoslam run`, default
//! configuration — in parallel.
//!
//! Entry points: [`run_jobs`], [`RunRecord`], [`DIVERGED_M`].

use std::io::{BufWriter, Write};
use std::path::Path;
use std::sync::Mutex;

use indicatif::ProgressBar;
use octoslam::config::{MapMode, MappingPolicy};
use octoslam::{Error, Result};
use octoslam_tools::eval::MapQuality;
use octoslam_tools::io::{write_sensor_log, write_tum_file};
use octoslam_tools::sim::{simulate_in, Flight, SimConfig};
use rayon::prelude::*;

use super::plan::{Job, Plan, SensorSetting};
use crate::demo::surface::WorldSurface;
use crate::demo::trial::{method_tag, run_trial, QualityInput, TrialOptions};
use crate::eval::with_path;
use crate::sim::{flight_to_log, path_length, sim_topics};

/// A run whose largest position error exceeds this (m) counts as diverged.
pub const DIVERGED_M: f64 = 0.5;

/// One flight through one method, scored.
#[derive(Debug, Clone)]
pub struct RunRecord {
    /// The flight.
    pub job: Job,
    /// Registration map.
    pub mode: MapMode,
    /// Mapping policy.
    pub mapping: MappingPolicy,
    /// The paper's position RMSE over all scans (m).
    pub rmse: f64,
    /// Largest position error (m).
    pub max_error: f64,
    /// The map against the true surface.
    pub quality: Option<MapQuality>,
    /// Scans offered, registered and mapped.
    pub scans: (usize, usize, usize),
    /// Wall-clock time of the replay (s).
    pub wall_s: f64,
    /// The flight's horizontal path (m), largest speed (m/s) and largest roll or pitch (rad).
    pub flight: (f64, f64, f64),
}

impl RunRecord {
    /// Whether the run lost its position ([`DIVERGED_M`]).
    pub fn diverged(&self) -> bool {
        self.max_error > DIVERGED_M
    }
}

/// Where finished flights' runs are appended as they complete (`runs.csv`'s format), so that an
/// interrupted matrix keeps what it measured.
pub struct PartialRuns {
    file: Mutex<BufWriter<std::fs::File>>,
    seed_set: &'static str,
}

impl PartialRuns {
    /// Creates `path` with the CSV header, or with `resume` appends to it as it is.
    ///
    /// # Errors
    /// The file cannot be written.
    pub fn open(path: &Path, plan: &Plan, resume: bool) -> Result<PartialRuns> {
        let file = std::fs::OpenOptions::new()
            .create(true)
            .append(resume)
            .write(true)
            .truncate(!resume)
            .open(path)
            .map_err(|e| with_path(path)(e.into()))?;
        let mut file = BufWriter::new(file);
        if !resume {
            file.write_all(super::report::RUNS_HEADER.as_bytes())?;
        }
        file.flush()?;
        Ok(PartialRuns {
            file: Mutex::new(file),
            seed_set: plan.seed_set,
        })
    }

    fn append(&self, records: &[RunRecord]) -> Result<()> {
        let mut file = self.file.lock().unwrap_or_else(|e| e.into_inner());
        for r in records {
            file.write_all(super::report::run_line(self.seed_set, r).as_bytes())?;
        }
        file.flush()?;
        Ok(())
    }
}

/// Runs `jobs` of `plan`, one laser setting after the other (the flights of a setting in
/// parallel); `surfaces` holds every world of the plan. Bags go to `bags`, each flight's runs
/// to `partial` as soon as they are done.
///
/// # Errors
/// The first failing flight or run.
pub fn run_jobs(
    plan: &Plan,
    jobs: &[Job],
    surfaces: &[WorldSurface],
    bags: Option<&Path>,
    partial: &PartialRuns,
    progress: &ProgressBar,
) -> Result<Vec<RunRecord>> {
    let mut out = Vec::new();
    for sensor in SensorSetting::ALL {
        let group: Vec<&Job> = jobs.iter().filter(|j| j.sensor == sensor).collect();
        out.extend(run_group(plan, &group, surfaces, bags, partial, progress)?);
    }
    Ok(out)
}

fn run_group(
    plan: &Plan,
    jobs: &[&Job],
    surfaces: &[WorldSurface],
    bags: Option<&Path>,
    partial: &PartialRuns,
    progress: &ProgressBar,
) -> Result<Vec<RunRecord>> {
    let per_job = jobs
        .par_iter()
        .map(|job| {
            let surface = surfaces
                .iter()
                .find(|s| s.world.name() == job.world)
                .ok_or_else(|| Error::invalid(format!("world {} not prepared", job.world)))?;
            let records = run_job(plan, job, surface, bags, progress)?;
            partial.append(&records)?;
            Ok(records)
        })
        .collect::<Result<Vec<_>>>()?;
    Ok(per_job.into_iter().flatten().collect())
}

/// One flight through all its methods.
fn run_job(
    plan: &Plan,
    job: &Job,
    surface: &WorldSurface,
    bags: Option<&Path>,
    progress: &ProgressBar,
) -> Result<Vec<RunRecord>> {
    let config = SimConfig {
        world: job.world.clone(),
        seed: job.seed,
        sensor: job.sensor.model()?,
        duration_s: plan.duration_s,
        trajectory: job.pilot.style().trajectory_config(),
        ..Default::default()
    };
    let flight = simulate_in(&surface.world, &config)?;
    if let Some(dir) = bags {
        write_bag(dir, job, &flight)?;
    }
    let reference = surface.reference(&flight);
    let options = TrialOptions {
        record_octree: true,
        keep_bt: false,
        quality: Some(QualityInput {
            world: &surface.world,
            reference: &reference,
        }),
        base: &plan.config,
        kind: plan.config.map.kind,
    };
    let stats = flight_stats(&flight);
    plan.methods_for(&job.world)
        .par_iter()
        .map(|&method| {
            let r = run_trial(&flight, 0, job.seed, method, &options, &|| progress.inc(1))?;
            Ok(RunRecord {
                job: job.clone(),
                mode: r.mode,
                mapping: r.mapping,
                rmse: r.rmse,
                max_error: r.max_error,
                quality: r.quality,
                scans: r.scans,
                wall_s: r.wall.as_secs_f64(),
                flight: stats,
            })
        })
        .collect()
}

/// Horizontal path (m), largest speed (m/s) and largest |roll| or |pitch| (rad) at the scans.
fn flight_stats(flight: &Flight) -> (f64, f64, f64) {
    let (mut speed, mut tilt) = (0.0f64, 0.0f64);
    for (t, _) in &flight.ground_truth {
        let s = flight.trajectory.state(*t);
        speed = speed.max(s.velocity.norm());
        tilt = tilt.max(s.roll.abs()).max(s.pitch.abs());
    }
    (path_length(flight), speed, tilt)
}

/// The file stem of a job's outputs, e.g. `long_hall_urg04lx-10hz_brisk_seed2001`.
pub fn job_stem(job: &Job) -> String {
    format!(
        "{}_{}_{}_seed{}",
        job.world,
        job.sensor.name(),
        job.pilot.style().name(),
        job.seed
    )
}

/// The flight as `octoslam sim` writes it (stamps from 1 s) plus its ground truth as TUM.
fn write_bag(dir: &Path, job: &Job, flight: &Flight) -> Result<()> {
    let stem = job_stem(job);
    let path = dir.join(format!("{stem}.bag"));
    let mut log = flight_to_log(flight);
    log.shift_stamps(1.0);
    let bag = |w: &mut BufWriter<std::fs::File>| write_sensor_log(w, &log, &sim_topics()).map(drop);
    octoslam_tools::io::write_atomic(&path, bag).map_err(with_path(&path))?;
    let tum = dir.join(format!("{stem}_ground_truth.tum"));
    write_tum_file(&tum, &log.ground_truth).map_err(with_path(&tum))
}

/// `3d_constant` etc., for the CSV.
pub fn record_tag(r: &RunRecord) -> String {
    method_tag(r.mode, r.mapping)
}
