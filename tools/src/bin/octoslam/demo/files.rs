//! The demo's report folder: `plots/` (Fig. 2 box plots, top-view trajectories, error over time,
//! map slices), `maps/` (the first trial's octrees as `.bt`), `trajectories/` (every run and
//! every ground truth as TUM), `trials.csv` and `summary.md`.

use std::fmt::Write as _;
use std::io::Write as _;
use std::path::Path;
use std::time::Duration;

use octoslam::config::{MapKind, MapMode, MappingPolicy};
use octoslam::octree::OcTree;
use octoslam::Result;
use octoslam_tools::io::{replace_with, write_atomic, write_tum_file};
use octoslam_tools::report::{
    write_box_plot, write_line_plot, write_map_slice, write_map_view, BoxEntry, BoxGroup, BoxPlot,
    Camera, LinePlot, MapSlice, MapView, Markdown, Series,
};
use octoslam_tools::sim::Flight;

use super::trial::{map_name, mapping_name, method_tag, mode_name, run_tag, TrialResult, METHODS};
use super::{table_cells, Args, Row, QUALITY_NOTE};
use crate::eval::with_path;

/// Altitude band of the map slices (m).
const SLICE_BAND: (f64, f64) = (1.0, 1.1);

/// Everything the report is made of.
pub struct Context<'a> {
    /// The command line.
    pub args: &'a Args,
    /// `(trial, seed, flight)`.
    pub flights: &'a [(usize, u64, Flight)],
    /// Every run.
    pub results: &'a [TrialResult],
    /// The table.
    pub rows: &'a [Row],
    /// The 3D-vs-2D lines.
    pub verdicts: &'a [String],
    /// Time until the table was ready.
    pub elapsed: Duration,
}

fn find<'a>(
    c: &'a Context<'_>,
    world: &str,
    trial: usize,
    method: (MapMode, MappingPolicy),
) -> Option<&'a TrialResult> {
    c.results.iter().find(|r| {
        r.world == world
            && r.trial == trial
            && r.kind == MapKind::Occupancy
            && (r.mode, r.mapping) == method
    })
}

/// Fig. 2 of one world: groups (A) threshold and (B) constant, boxes 2D map and 3D map.
fn box_plot(c: &Context<'_>, world: &str, path: &Path) -> Result<()> {
    let group = |label: &str, mapping: MappingPolicy| BoxGroup {
        label: label.into(),
        entries: c
            .rows
            .iter()
            .filter(|r| r.world == world && r.mapping == mapping)
            .map(|r| BoxEntry {
                label: map_name(r.mode, r.kind).into(),
                summary: r.summary.clone(),
            })
            .collect(),
    };
    let mut plot = BoxPlot {
        title: format!("{world} world: position RMSE over {} trials", c.args.trials),
        y_label: "position RMSE (m)".into(),
        groups: vec![
            group("(A) threshold mapping", MappingPolicy::Threshold),
            group("(B) constant mapping", MappingPolicy::Constant),
        ],
        log_y: false,
    };
    if plot.spans_decades() {
        plot.log_y = true;
        plot.y_label = "position RMSE (m, log scale)".into();
    }
    replace_with(path, |tmp| write_box_plot(tmp, &plot, (900, 650)))
}

fn xy(poses: impl Iterator<Item = octoslam::math::Iso3>) -> Vec<(f64, f64)> {
    poses.map(|p| (p.translation.x, p.translation.y)).collect()
}

/// Ground truth, 2D-map and 3D-map trajectories of the first trial under `mapping`.
fn trajectories(c: &Context<'_>, flight: &Flight, mapping: MappingPolicy) -> Vec<Series> {
    let mut series = vec![Series {
        label: "ground truth".into(),
        points: xy(flight.ground_truth.iter().map(|g| g.1)),
    }];
    for mode in [MapMode::TwoD, MapMode::ThreeD] {
        if let Some(r) = find(c, &flight.world, 0, (mode, mapping)) {
            let label = format!("{} ({} mapping)", mode_name(mode), mapping_name(mapping));
            series.push(Series {
                label,
                points: xy(r.trajectory.iter().map(|p| p.pose)),
            });
        }
    }
    series
}

/// Position error over time of the first trial, all four methods.
fn error_plot(c: &Context<'_>, world: &str, seed: u64, path: &Path) -> Result<()> {
    let errors = METHODS
        .iter()
        .filter_map(|&m| find(c, world, 0, m))
        .map(|r| Series {
            label: format!("{}, {}", mode_name(r.mode), mapping_name(r.mapping)),
            points: r.errors.clone(),
        });
    let mut series = vec![Series::default()]; // palette colour 0 (black) stays for ground truth
    series.extend(errors);
    let plot = LinePlot {
        title: format!("{world}, seed {seed}: position error over time"),
        x_label: "time (s)".into(),
        y_label: "position error (m)".into(),
        series,
        equal_aspect: false,
    };
    replace_with(path, |tmp| write_line_plot(tmp, &plot, (1000, 500)))
}

/// The octree of the first trial's constant-mapping run in `mode` at [`SLICE_BAND`], with the
/// ground truth and the estimate; `false` when that run kept no map.
fn map_slice_plot(c: &Context<'_>, flight: &Flight, mode: MapMode, path: &Path) -> Result<bool> {
    let Some(run) = find(c, &flight.world, 0, (mode, MappingPolicy::Constant)) else {
        return Ok(false);
    };
    let Some(bytes) = run.map_bt.as_ref() else {
        return Ok(false);
    };
    let tree = OcTree::from_bt(bytes)?;
    let (lo, hi) = SLICE_BAND;
    let slice = MapSlice {
        title: format!(
            "{}: octree from {} SLAM, occupied at z {lo:.2}–{hi:.2} m",
            flight.world,
            mode_name(mode)
        ),
        tree: &tree,
        z_band: SLICE_BAND,
        overlay: vec![
            Series {
                label: "ground truth".into(),
                points: xy(flight.ground_truth.iter().map(|g| g.1)),
            },
            Series {
                label: format!("{} estimate", mode_name(mode)),
                points: xy(run.trajectory.iter().map(|p| p.pose)),
            },
        ],
    };
    replace_with(path, |tmp| {
        write_map_slice(tmp, &slice, (1000, 800)).map(drop)
    })?;
    Ok(true)
}

/// The whole octree of the first trial's constant-mapping run in `mode` in 3D (isometric,
/// coloured by height) with the estimate on top; `false` when that run kept no map.
fn map_view_plot(c: &Context<'_>, flight: &Flight, mode: MapMode, path: &Path) -> Result<bool> {
    let Some(run) = find(c, &flight.world, 0, (mode, MappingPolicy::Constant)) else {
        return Ok(false);
    };
    let Some(bytes) = run.map_bt.as_ref() else {
        return Ok(false);
    };
    let tree = OcTree::from_bt(bytes)?;
    let estimate = run.trajectory.iter();
    let view = MapView {
        title: format!(
            "{}: octree from {} SLAM (3D view)",
            flight.world,
            mode_name(mode)
        ),
        tree: &tree,
        camera: Camera::ISOMETRIC,
        trajectories: vec![estimate.map(|p| p.pose.translation.vector.into()).collect()],
    };
    replace_with(path, |tmp| {
        write_map_view(tmp, &view, (1000, 800)).map(drop)
    })?;
    Ok(true)
}

/// The plots of one world; returns the files written (relative to the report folder).
fn world_plots(c: &Context<'_>, flight: &Flight, seed: u64) -> Result<Vec<String>> {
    let (out, world) = (&c.args.out, flight.world.as_str());
    let fig2 = format!("plots/fig2_{world}.png");
    box_plot(c, world, &out.join(&fig2))?;
    let top = LinePlot {
        title: format!("{world}, seed {seed}: top view, constant mapping"),
        x_label: "x (m)".into(),
        y_label: "y (m)".into(),
        series: trajectories(c, flight, MappingPolicy::Constant),
        equal_aspect: true,
    };
    let traj = format!("plots/trajectories_{world}.png");
    replace_with(&out.join(&traj), |tmp| {
        write_line_plot(tmp, &top, (1000, 800))
    })?;
    let errors = format!("plots/error_{world}.png");
    error_plot(c, world, seed, &out.join(&errors))?;
    let mut written = vec![fig2, traj, errors];
    for mode in [MapMode::ThreeD, MapMode::TwoD] {
        let name = format!(
            "plots/map_slice_{world}_{}.png",
            method_tag(mode, MappingPolicy::Constant)
        );
        if map_slice_plot(c, flight, mode, &out.join(&name))? {
            written.push(name);
        }
        let view = format!(
            "plots/map_view_{world}_{}.png",
            method_tag(mode, MappingPolicy::Constant)
        );
        if map_view_plot(c, flight, mode, &out.join(&view))? {
            written.push(view);
        }
    }
    written.extend(super::sdf_rows::sdf_plots(out, c.results, flight)?);
    Ok(written)
}

/// Maps of the first trials and every trajectory; returns the files written.
fn data_files(c: &Context<'_>) -> Result<Vec<String>> {
    let out = &c.args.out;
    let mut written = Vec::new();
    for r in c.results {
        if let Some(bytes) = &r.map_bt {
            let name = format!(
                "maps/{}_seed{}_{}.bt",
                r.world,
                r.seed,
                run_tag(r.mode, r.mapping, r.kind)
            );
            write_atomic(&out.join(&name), |w| Ok(w.write_all(bytes)?))?;
            written.push(name);
        }
        let name = format!(
            "trajectories/{}_seed{}_{}.tum",
            r.world,
            r.seed,
            run_tag(r.mode, r.mapping, r.kind)
        );
        write_tum_file(out.join(&name), &r.trajectory)?;
        written.push(name);
    }
    for (_, seed, flight) in c.flights {
        let name = format!(
            "trajectories/{}_seed{}_ground_truth.tum",
            flight.world, seed
        );
        write_tum_file(out.join(&name), &crate::sim::ground_truth(flight))?;
        written.push(name);
    }
    let mut csv = String::from(
        "world,trial,seed,map,mapping,rmse_m,scans,scans_used,scans_mapped,wall_s,\
         max_error_m,map_precision,map_recall,map_mean_distance_m\n",
    );
    for r in c.results {
        let (n, used, mapped) = r.scans;
        let quality = r.quality.map_or(",,".to_string(), |q| {
            format!("{:.4},{:.4},{:.4}", q.precision, q.recall, q.mean_distance)
        });
        let _ = writeln!(
            csv,
            "{},{},{},{},{},{:.6},{n},{used},{mapped},{:.3},{:.6},{quality}",
            r.world,
            r.trial,
            r.seed,
            match (r.mode, r.kind) {
                (MapMode::ThreeD, MapKind::Occupancy) => "3d",
                (MapMode::TwoD, MapKind::Occupancy) => "2d",
                (MapMode::ThreeD, MapKind::Sdf) => "3d_sdf",
                (MapMode::TwoD, MapKind::Sdf) => "2d_sdf",
            },
            mapping_name(r.mapping),
            r.rmse,
            r.wall.as_secs_f64(),
            r.max_error
        );
    }
    write_atomic(
        &out.join("trials.csv"),
        |w| Ok(w.write_all(csv.as_bytes())?),
    )?;
    written.push("trials.csv".into());
    Ok(written)
}

fn summary(c: &Context<'_>, plots: &[String]) -> Markdown {
    let a = c.args;
    let mut md = Markdown::new("OctoSLAM demo: the paper's simulated experiment (Fig. 2)");
    md.paragraph(&format!(
        "Command: `octoslam demo --trials {} --seed {} --duration {} --worlds {} --sensor {} --scan-rate {}{}`. \
         {} worlds × {} methods × {} trials of {} s flights ({:?} laser read at {} Hz, IMU, ultrasonic altimeter), \
         seeds {}..{}; every flight is fed to all four methods. Table ready after {:.1} s on {} threads.",
        a.trials, a.seed, a.duration, a.worlds.join(","), a.sensor.cli_name(), a.scan_rate,
        super::sdf_rows::maps_option(&a.kinds()),
        a.worlds.len(), METHODS.len() * a.kinds().len(), a.trials, a.duration,
        a.sensor, a.scan_rate, a.seed, a.seed + a.trials as u64 - 1, c.elapsed.as_secs_f64(), rayon::current_num_threads()
    ));
    md.paragraph(
        "Measure (paper): per trial, the RMSE over all scans of the Euclidean distance between the true and the \
         localized position (m); over trials the mean, the 95 % confidence interval of the mean (Student's t), the \
         sample standard deviation and each trial's value. Both methods start at the true first pose.",
    );
    md.paragraph(QUALITY_NOTE);
    if c.args.kinds().contains(&MapKind::Sdf) {
        md.paragraph(super::sdf_rows::SDF_QUALITY_NOTE);
    }
    let (header, cells) = table_cells(c.rows);
    md.table(&header, &cells);
    md.bullets(c.verdicts);
    md.heading(2, "Plots");
    for p in plots {
        md.image(p, p);
    }
    md.heading(2, "Files");
    md.bullets(&[
        "`maps/*.bt`: the first trial's octrees (open with octovis); `*_2d_*` is the 3D map built along the 2D-map SLAM poses (the paper's Fig. 3 comparison)",
        "`trajectories/*.tum`: every estimate and every ground truth (`octoslam eval --estimate A --ground-truth B`)",
        "`trials.csv`: one line per run (RMSE, scans, wall time, largest position error, map precision / recall / mean surface distance)",
    ]);
    md
}

/// Writes the whole folder; returns the number of files written.
pub fn write_report(c: &Context<'_>) -> Result<usize> {
    let out = &c.args.out;
    for dir in ["plots", "maps", "trajectories"] {
        let dir = out.join(dir);
        std::fs::create_dir_all(&dir).map_err(|e| with_path(&dir)(e.into()))?;
    }
    let mut plots = Vec::new();
    for (trial, seed, flight) in c.flights.iter().filter(|f| f.0 == 0) {
        debug_assert_eq!(*trial, 0);
        plots.extend(world_plots(c, flight, *seed)?);
    }
    let data = data_files(c)?;
    let md = summary(c, &plots);
    replace_with(&out.join("summary.md"), |tmp| md.write(tmp))?;
    Ok(plots.len() + data.len() + 1)
}
