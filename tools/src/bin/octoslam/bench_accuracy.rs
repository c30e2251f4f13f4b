//! `octoslam bench-accuracy [--quick] [--worlds a,b] [--sensors s,t] [--pilots p,q]
//! [--seeds tuning|held-out|LIST] [--trials N] [--duration S] [--bags DIR] [--out DIR]` — the
//! accuracy matrix: every world × laser setting (URG-04LX 10 Hz, UTM-30LX read at 10 Hz,
//! UTM-30LX 40 Hz) × pilot (gentle, normal, brisk) × seed, 60 s flights, each fed to the 3D map
//! with constant mapping and the 2D map with threshold mapping (all four methods on the demo's
//! worlds), with the demo's trial code: `octoslam run`'s replay path, default configuration,
//! one configuration for every world.
//!
//! Seeds: `--seeds tuning` = 1001–1005 may be looked at when choosing settings; the default
//! `held-out` = 2001–2005 gives the reported figures and must not be. Per run: position RMSE over
//! all scans, largest position error, diverged (largest error > 0.5 m), map precision / recall /
//! mean surface distance. Per cell: mean RMSE with 95 % CI, largest error, diverged runs, map
//! quality, 3D/2D ratio. Writes `summary.md`, `runs.csv`, `cells.csv` and `plots/` to `--out`;
//! `--bags DIR` also writes every flight as a ROS 1 bag with its ground truth as TUM.
//! `--quick`: tilted_wall, long_hall, mezzanine × URG 10 Hz + UTM 10 Hz × normal + brisk × 2
//! seeds × 30 s.

mod cells;
mod execute;
mod plan;
mod plots;
mod report;
mod runs_file;

use std::path::PathBuf;
use std::time::Instant;

use octoslam::Result;
use octoslam_tools::report::{text_table, Markdown};
use rayon::prelude::*;

use crate::demo::surface::WorldSurface;
use crate::eval::with_path;
use crate::sim::Pilot;
pub use plan::SensorSetting;

/// Arguments of `octoslam bench-accuracy`.
#[derive(clap::Args)]
pub struct Args {
    /// Output folder (created).
    #[arg(long, default_value = "bench-accuracy")]
    out: PathBuf,
    /// A slice that runs in about a minute: 3 worlds × 2 sensors × 2 pilots × 2 seeds × 30 s.
    #[arg(long)]
    quick: bool,
    /// Worlds, comma separated (default: all seven; with --quick three).
    #[arg(long, value_delimiter = ',')]
    worlds: Vec<String>,
    /// Laser settings, comma separated (default: all three).
    #[arg(long, value_enum, value_delimiter = ',')]
    sensors: Vec<SensorSetting>,
    /// Pilots, comma separated (default: all three).
    #[arg(long, value_enum, value_delimiter = ',')]
    pilots: Vec<Pilot>,
    /// Seeds: `held-out` (2001–2005, the reported figures), `tuning` (1001–1005) or a list.
    #[arg(long, default_value = "held-out")]
    seeds: String,
    /// Seeds per cell: the first N of the set (default: all; with --quick 2).
    #[arg(long)]
    trials: Option<usize>,
    /// Flight length (s; default 60, with --quick 30).
    #[arg(long)]
    duration: Option<f64>,
    /// Also write every flight as a ROS 1 bag (and its ground truth as TUM) into this folder.
    #[arg(long)]
    bags: Option<PathBuf>,
    /// Fly nothing: make the tables, cells and plots from this `runs.csv` (or an interrupted
    /// run's `runs.partial.csv`), the filters choosing the rows.
    #[arg(long, value_name = "RUNS.csv")]
    from_runs: Option<PathBuf>,
    /// Go on with an interrupted run: keep the flights in `--out`'s `runs.partial.csv`, fly
    /// the others (same command line otherwise).
    #[arg(long, conflicts_with = "from_runs")]
    resume: bool,
    /// The SLAM settings every run starts from (a TOML file as `octoslam run --config` reads;
    /// each method then sets its map mode and mapping policy; `[map] kind = "sdf"` flies the
    /// matrix on signed-distance maps). Default: the defaults.
    #[arg(long, value_name = "FILE.toml")]
    pub config: Option<PathBuf>,
    /// Only these methods, comma separated (`2d_threshold`, `3d_threshold`, `2d_constant`,
    /// `3d_constant`); default: every method the world is flown with.
    #[arg(long, value_delimiter = ',')]
    pub methods: Vec<String>,
}

/// Runs the subcommand.
pub fn run(a: &Args) -> Result<()> {
    let started = Instant::now();
    let mut plan = plan::Plan::from_args(a)?;
    for dir in [a.out.join("plots")].iter().chain(a.bags.iter()) {
        std::fs::create_dir_all(dir).map_err(|e| with_path(dir)(e.into()))?;
    }
    let records = match &a.from_runs {
        Some(path) => {
            let (records, seed_set) = runs_file::read_runs(path)?;
            let mut seeds: Vec<u64> = records.iter().map(|r| r.job.seed).collect();
            seeds.sort_unstable();
            seeds.dedup();
            (plan.seeds, plan.seed_set) = (seeds, seed_set);
            records
        }
        None => fly(a, &plan)?,
    };
    let cells = cells::cells(&plan, &records)?;
    let elapsed = started.elapsed().as_secs_f64();
    write_outputs(a, &plan, &records, &cells, elapsed)
}

/// Flies the plan, appending to `runs.partial.csv` as flights finish; with `--resume` the
/// flights already there are kept and not flown again.
fn fly(a: &Args, plan: &plan::Plan) -> Result<Vec<execute::RunRecord>> {
    let partial_path = a.out.join("runs.partial.csv");
    let done = if a.resume {
        runs_file::read_runs(&partial_path)?.0
    } else {
        Vec::new()
    };
    let flown = |j: &plan::Job| {
        let n = done.iter().filter(|r| &r.job == j).count();
        n == plan.methods_for(&j.world).len()
    };
    let jobs: Vec<plan::Job> = plan.jobs().into_iter().filter(|j| !flown(j)).collect();
    let scans: usize = jobs.iter().map(|j| plan.scans(j)).sum();
    println!(
        "octoslam bench-accuracy: {} worlds × {} sensors × {} pilots × {} {} seeds ({:?}); {} flights of {} s to fly ({} kept from {}), {} scans, on {} threads",
        plan.worlds.len(), plan.sensors.len(), plan.pilots.len(), plan.seeds.len(), plan.seed_set,
        plan.seeds, jobs.len(), plan.duration_s, plan.jobs().len() - jobs.len(),
        partial_path.display(), scans, rayon::current_num_threads()
    );
    let surfaces = plan
        .worlds
        .par_iter()
        .map(|w| WorldSurface::new(w))
        .collect::<Result<Vec<_>>>()?;
    let partial = execute::PartialRuns::open(&partial_path, plan, a.resume)?;
    let progress = crate::demo::bar(scans, "scans (all flights, all methods)");
    let bags = a.bags.as_deref();
    let records = execute::run_jobs(plan, &jobs, &surfaces, bags, &partial, &progress)?;
    progress.finish_and_clear();
    let kept: Vec<execute::RunRecord> = done.iter().filter(|r| flown(&r.job)).cloned().collect();
    Ok(kept.into_iter().chain(records).collect())
}

/// Prints the tables and writes the folder.
fn write_outputs(
    a: &Args,
    plan: &plan::Plan,
    records: &[execute::RunRecord],
    cells: &[cells::Cell],
    elapsed_s: f64,
) -> Result<()> {
    let (header, rows) = report::headline_table(plan, cells);
    println!("\n3D map (constant mapping) vs 2D map (threshold mapping), position RMSE over all scans:\n");
    print!("{}", text_table(&header, &rows));
    let (p_header, p_rows) = report::policy_table(plan, cells);
    if !p_rows.is_empty() {
        println!("\nthe demo's worlds, same policy:\n");
        print!("{}", text_table(&p_header, &p_rows));
    }
    let findings = report::findings(cells);
    println!();
    for f in &findings {
        println!("{f}");
    }
    let write = |name: &str, text: String| {
        let path = a.out.join(name);
        octoslam_tools::io::write_atomic(&path, |w| {
            Ok(std::io::Write::write_all(w, text.as_bytes())?)
        })
        .map_err(with_path(&path))
    };
    write("runs.csv", report::runs_csv(plan, records))?;
    write("cells.csv", report::cells_csv(plan, cells))?;
    let plots = plots::write_plots(&a.out, plan, cells)?;
    let mut md = Markdown::new("OctoSLAM accuracy matrix");
    md.paragraph(&format!(
        "{} flights ({} seeds {:?}, {} s each) in {:.0} s on {} threads. {} {}",
        records
            .iter()
            .filter(|r| r.mode == octoslam::config::MapMode::ThreeD
                && r.mapping == octoslam::config::MappingPolicy::Constant)
            .count(),
        plan.seed_set,
        plan.seeds,
        plan.duration_s,
        elapsed_s,
        rayon::current_num_threads(),
        "Diverged: largest position error above 0.5 m.",
        crate::demo::QUALITY_NOTE
    ));
    md.table(&header, &rows);
    if !p_rows.is_empty() {
        md.heading(2, "The demo's worlds, same policy");
        md.table(&p_header, &p_rows);
    }
    md.heading(2, "Divergences and cells where the 3D map is worse");
    md.bullets(&findings);
    md.heading(2, "Plots");
    for p in &plots {
        md.image(p, p);
    }
    octoslam_tools::io::replace_with(&a.out.join("summary.md"), |tmp| md.write(tmp))?;
    println!(
        "\n{}: summary.md, runs.csv, cells.csv, {} plots; table ready after {elapsed_s:.1} s",
        a.out.display(),
        plots.len()
    );
    Ok(())
}
