//! `octoslam demo [--trials N] [--out DIR] [--seed S] [--sensor M] [--scan-rate HZ]
//! [--maps occupancy,sdf]` — the paper's simulated experiment (Fig. 2) on built-in data, no
//! files needed: the corridor and tilted-wall worlds × {2D map, 3D map} × {threshold, constant
//! mapping} × N seeded trials of a UTM-30LX read at 10 Hz (by default), run in parallel; with
//! `--maps occupancy,sdf` the same flights also registered against signed-distance maps
//! (docs/design.md §18.9), with their rows, slices and height fields. Every trial's flight is
//! simulated once and fed to all four methods (as the paper records each trial's readings). Prints
//! the table (mean RMSE, 95 % CI, std, per-trial RMSEs, and the maps' mean precision / recall /
//! surface distance against the world's true surface) and writes the report folder: PNG plots,
//! the 3D maps as `.bt`, the trajectories as TUM, `summary.md`.

mod files;
mod sdf_rows;
pub mod surface;
pub mod trial;

use std::path::{Path, PathBuf};
use std::time::Instant;

use indicatif::{ProgressBar, ProgressStyle};
use octoslam::config::{MapKind, MapMode, MappingPolicy, SlamConfig};
use octoslam::{Error, Result};
use octoslam_tools::eval::TrialSummary;
use octoslam_tools::io::Outputs;
use octoslam_tools::report::{text_table, trial_row, TRIAL_COLUMNS};
use octoslam_tools::sim::{simulate, Flight, SensorModel, SimConfig, World};
use rayon::prelude::*;

use crate::run::Kind;
use crate::sim::Sensor;
use surface::{QualityMean, WorldSurface};
use trial::{map_name, mapping_name, run_trial, QualityInput, TrialOptions, TrialResult, METHODS};

/// Arguments of `octoslam demo`.
#[derive(clap::Args)]
pub struct Args {
    /// Seeded trials per world.
    #[arg(long, default_value_t = 10)]
    trials: usize,
    /// Report folder (created).
    #[arg(long, default_value = "octoslam-demo")]
    out: PathBuf,
    /// Seed of the first trial; trial k uses seed + k.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Length of each flight (s).
    #[arg(long, default_value_t = 60.0)]
    duration: f64,
    /// Worlds, comma separated (corridor, tilted_wall, office, atrium, warehouse).
    #[arg(long, value_delimiter = ',', default_value = "corridor,tilted_wall")]
    worlds: Vec<String>,
    /// Laser model. Default: the UTM-30LX of hector_quadrotor, the simulated quadrotor of the
    /// Hector stack the paper builds on.
    #[arg(long, value_enum, default_value_t = Sensor::Utm30lx)]
    sensor: Sensor,
    /// Scans kept per second (Hz), at most the laser's own rate: 10 keeps every 4th scan of
    /// the UTM-30LX (urg_node's `skip` = 3; the 3D-map RMSE is the same at 40, 20 and 10 Hz,
    /// README) and every scan of the URG-04LX.
    #[arg(long, default_value_t = 10.0)]
    scan_rate: f64,
    /// Most bytes the simulated flights may take in memory (all are held at once; e.g. 4G).
    #[arg(long, default_value = "2G", value_parser = octoslam_tools::io::parse_bytes)]
    max_memory: u64,
    /// Registration map kinds, comma separated (occupancy, sdf): every flight is run through
    /// the four methods on each.
    #[arg(long, value_enum, value_delimiter = ',', default_value = "occupancy")]
    maps: Vec<Kind>,
}

impl Args {
    /// The map kinds asked for, each once, occupancy first.
    pub fn kinds(&self) -> Vec<MapKind> {
        let mut kinds = Vec::new();
        for (arg, kind) in [
            (Kind::Occupancy, MapKind::Occupancy),
            (Kind::Sdf, MapKind::Sdf),
        ] {
            if self.maps.contains(&arg) {
                kinds.push(kind);
            }
        }
        kinds
    }
}

/// Most trials per world.
pub const MAX_TRIALS: usize = 1000;
/// Most worlds in one demo.
const MAX_WORLDS: usize = 16;

/// One row of the table: a world and a method over all trials.
pub struct Row {
    /// World name.
    pub world: String,
    /// Registration map.
    pub mode: MapMode,
    /// Mapping policy.
    pub mapping: MappingPolicy,
    /// Registration map kind.
    pub kind: MapKind,
    /// RMSE statistics over the trials.
    pub summary: TrialSummary,
    /// Map quality over the trials.
    pub quality: Option<QualityMean>,
}

/// The header of the map-quality column.
pub const QUALITY_COLUMN: &str = "map P / R / d̄ (m)";

/// What the map-quality column means.
pub const QUALITY_NOTE: &str = "map P / R / d̄: the octree (in a 2D-map run, built along its \
poses) against the world's true surface, mean over trials: precision = share of occupied voxels \
within half a voxel diagonal of a surface, recall = share of the surface samples the laser hit \
that have an occupied voxel that close, d̄ = mean distance of occupied voxels to the surface.";

/// A progress bar over `len` steps of `what`.
pub fn bar(len: usize, what: &str) -> ProgressBar {
    let bar = ProgressBar::new(len as u64);
    let template = format!("{{spinner}} [{{elapsed_precise}}] {{bar:40.cyan/blue}} {{pos}}/{{len}} {what} (eta {{eta}})");
    if let Ok(style) = ProgressStyle::with_template(&template) {
        bar.set_style(style);
    }
    bar
}

/// Checks the arguments; the laser model at the requested scan rate.
fn check(a: &Args) -> Result<SensorModel> {
    if a.trials == 0 || a.trials > MAX_TRIALS {
        return Err(Error::invalid(format!(
            "--trials {}: give 1 to {MAX_TRIALS}",
            a.trials
        )));
    }
    if a.seed.checked_add(a.trials as u64).is_none() {
        return Err(Error::invalid(format!(
            "--seed {}: seeds up to seed + trials must stay below 2^64",
            a.seed
        )));
    }
    if a.kinds().is_empty() {
        return Err(Error::invalid("--maps: give occupancy, sdf or both"));
    }
    if a.worlds.is_empty() || a.worlds.len() > MAX_WORLDS {
        return Err(Error::invalid(format!(
            "--worlds: give 1 to {MAX_WORLDS} worlds"
        )));
    }
    if let Some(w) = a
        .worlds
        .iter()
        .find(|w| !World::NAMES.contains(&w.as_str()))
    {
        return Err(Error::invalid(format!(
            "unknown world {w:?}; choose from {}",
            World::NAMES.join(", ")
        )));
    }
    let sensor = a.sensor.model_at(Some(a.scan_rate))?;
    let flights = (a.worlds.len() * a.trials) as u64;
    crate::sim::check_flight_memory(&sensor, a.duration, flights, a.max_memory)?;
    check_out_dir(&a.out)?;
    Ok(sensor)
}

/// The report folder, or the nearest existing folder above it (the report's folders are
/// created), must be a writable directory.
fn check_out_dir(out: &Path) -> Result<()> {
    let mut dir = out.to_path_buf();
    while !dir.exists() {
        dir = match dir.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        };
    }
    if !dir.is_dir() {
        return Err(Error::invalid(format!(
            "--out {}: {} is not a directory",
            out.display(),
            dir.display()
        )));
    }
    Outputs::new::<&Path>(&[]).add(&dir.join("summary.md"), &[])
}

/// Simulates every (world, trial) flight in parallel.
fn simulate_all(a: &Args, sensor: &SensorModel) -> Result<Vec<(usize, u64, Flight)>> {
    let plan: Vec<(String, usize, u64)> = a
        .worlds
        .iter()
        .flat_map(|w| (0..a.trials).map(move |k| (w.clone(), k, a.seed + k as u64)))
        .collect();
    let progress = bar(plan.len(), "flights simulated");
    let flights = plan
        .par_iter()
        .map(|(world, k, seed)| {
            let config = SimConfig {
                world: world.clone(),
                seed: *seed,
                sensor: sensor.clone(),
                duration_s: a.duration,
                ..Default::default()
            };
            let flight = simulate(&config);
            progress.inc(1);
            flight.map(|f| (*k, *seed, f))
        })
        .collect();
    progress.finish_and_clear();
    flights
}

/// Runs all four methods on every flight in parallel; every map is scored against the true
/// surface (2D-map runs record their octree for that; their poses do not depend on it).
fn run_all(a: &Args, flights: &[(usize, u64, Flight)]) -> Result<Vec<TrialResult>> {
    let surfaces = a
        .worlds
        .par_iter()
        .map(|w| WorldSurface::new(w))
        .collect::<Result<Vec<_>>>()?;
    let surface_of = |f: &Flight| surfaces.iter().find(|s| s.world.name() == f.world);
    let references: Vec<_> = flights
        .par_iter()
        .map(|(_, _, f)| surface_of(f).map(|s| s.reference(f)))
        .collect();
    let kinds = a.kinds();
    let jobs: Vec<(MapKind, usize, usize)> = kinds
        .iter()
        .flat_map(|&k| (0..flights.len()).map(move |f| (k, f)))
        .flat_map(|(k, f)| (0..METHODS.len()).map(move |m| (k, f, m)))
        .collect();
    let scans: usize = flights
        .iter()
        .map(|(_, _, f)| f.scans.len() * METHODS.len() * kinds.len())
        .sum();
    let progress = bar(scans, "scans (all trials, all methods)");
    let base = SlamConfig::default();
    let results = jobs
        .par_iter()
        .map(|&(kind, f, m)| {
            let (trial, seed, flight) = &flights[f];
            let quality = surface_of(flight)
                .zip(references[f].as_ref())
                .map(|(s, reference)| QualityInput {
                    world: &s.world,
                    reference,
                });
            let options = TrialOptions {
                record_octree: true,
                keep_bt: *trial == 0,
                quality,
                base: &base,
                kind,
            };
            run_trial(flight, *trial, *seed, METHODS[m], &options, &|| {
                progress.inc(1)
            })
        })
        .collect();
    progress.finish_and_clear();
    results
}

/// Groups the trial RMSEs into table rows (world order, then map kind, then [`METHODS`] order).
fn rows(worlds: &[String], kinds: &[MapKind], results: &[TrialResult]) -> Result<Vec<Row>> {
    let mut rows = Vec::new();
    let methods = kinds.iter().flat_map(|&k| {
        METHODS
            .iter()
            .map(move |&(mode, mapping)| (k, mode, mapping))
    });
    let methods: Vec<_> = methods.collect();
    for world in worlds {
        for &(kind, mode, mapping) in &methods {
            let mut trials: Vec<&TrialResult> = results
                .iter()
                .filter(|r| {
                    &r.world == world && (r.kind, r.mode, r.mapping) == (kind, mode, mapping)
                })
                .collect();
            trials.sort_by_key(|r| r.trial);
            let values: Vec<f64> = trials.iter().map(|r| r.rmse).collect();
            rows.push(Row {
                world: world.clone(),
                mode,
                mapping,
                kind,
                summary: TrialSummary::new(&values)?,
                quality: QualityMean::of(trials.iter().filter_map(|r| r.quality.as_ref())),
            });
        }
    }
    Ok(rows)
}

/// The table as text (the same cells as in `summary.md`).
pub fn table_cells(rows: &[Row]) -> (Vec<String>, Vec<Vec<String>>) {
    let mut header: Vec<String> = ["world", "map", "mapping"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    header.extend(TRIAL_COLUMNS.iter().map(|s| s.to_string()));
    header.push(QUALITY_COLUMN.to_string());
    let cells = rows
        .iter()
        .map(|r| {
            let mut row = trial_row(
                &[&r.world, map_name(r.mode, r.kind), mapping_name(r.mapping)],
                &r.summary,
            );
            row.push(r.quality.map_or("–".into(), |q| q.cell()));
            row
        })
        .collect();
    (header, cells)
}

/// Per world, map kind and mapping policy: the 3D/2D ratio of the mean RMSE and whether the CIs
/// are apart; with signed-distance rows also the SDF/occupancy ratio per method.
pub fn verdicts(rows: &[Row]) -> Vec<String> {
    let mut out = Vec::new();
    for pair in rows.chunks(2) {
        if let [two, three] = pair {
            let ratio = three.summary.mean / two.summary.mean;
            let name = |r: &Row| map_name(r.mode, r.kind).replace(' ', "-");
            out.push(format!(
                "{} world, {} mapping: {} RMSE {:.4} m vs {} {:.4} m (3D/2D = {:.2}); 95 % CIs {}",
                three.world,
                mapping_name(three.mapping),
                name(three),
                three.summary.mean,
                name(two),
                two.summary.mean,
                ratio,
                if three.summary.ci95_apart(&two.summary) {
                    "apart"
                } else {
                    "overlap"
                }
            ));
        }
    }
    out
}

/// Runs the subcommand.
pub fn run(a: &Args) -> Result<()> {
    let sensor = check(a)?;
    let started = Instant::now();
    println!(
        "octoslam demo: {} × {} methods × {} trials of {} s ({:?} at {} Hz), seeds {}..{}, on {} threads",
        a.worlds.join(" + "),
        METHODS.len() * a.kinds().len(),
        a.trials,
        a.duration,
        a.sensor,
        a.scan_rate,
        a.seed,
        a.seed + a.trials as u64 - 1,
        rayon::current_num_threads()
    );
    let flights = simulate_all(a, &sensor)?;
    let results = run_all(a, &flights)?;
    let rows = rows(&a.worlds, &a.kinds(), &results)?;
    let (header, cells) = table_cells(&rows);
    println!("\nposition RMSE per trial (m), the paper's Fig. 2 measure:\n");
    print!("{}", text_table(&header, &cells));
    println!("\n{QUALITY_NOTE}");
    if a.kinds().contains(&MapKind::Sdf) {
        println!("{}", sdf_rows::SDF_QUALITY_NOTE);
    }
    println!();
    let mut verdicts = verdicts(&rows);
    verdicts.extend(sdf_rows::sdf_verdicts(&rows));
    for v in &verdicts {
        println!("{v}");
    }
    let elapsed = started.elapsed();
    let context = files::Context {
        args: a,
        flights: &flights,
        results: &results,
        rows: &rows,
        verdicts: &verdicts,
        elapsed,
    };
    let written = files::write_report(&context)?;
    println!(
        "\nreport: {} ({} files) in {:.1} s",
        a.out.display(),
        written,
        started.elapsed().as_secs_f64()
    );
    Ok(())
}
