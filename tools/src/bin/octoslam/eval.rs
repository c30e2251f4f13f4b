//! `octoslam eval --estimate A.tum (--ground-truth B.tum | --carmen-corrected LOG)` — scores a
//! trajectory: against a ground truth, the paper's position RMSE, the ATE (raw and after SE(3)
//! alignment) and the RPE over a fixed distance (evo conventions); against a CARMEN corrected log,
//! the relative error between consecutive keyframes (Kümmerle et al. 2009). With `--map M
//! --world W` also the map's quality against the built-in world's true surface (`eval_map`;
//! a signed-distance `.sdf` map by its zero crossing).

use std::path::{Path, PathBuf};

use octoslam::math::{Iso2, Iso3, UnitQuat};
use octoslam::{Error, Result};
use octoslam_tools::eval::{
    associate_poses, ate, keyframe_error, position_rmse, rpe, AteOptions, ErrorStats,
    KeyframeError, Matched, RpeOptions, DEFAULT_MAX_DIFF_S,
};
use octoslam_tools::io::{read_carmen_file, read_tum_file, CarmenLog, CarmenOptions, StampedPose};

/// Arguments of `octoslam eval`.
#[derive(clap::Args)]
#[command(group(clap::ArgGroup::new("reference").required(true).args(["ground_truth", "carmen_corrected"])))]
pub struct Args {
    /// The estimated trajectory (TUM: `t x y z qx qy qz qw`).
    #[arg(long)]
    estimate: PathBuf,
    /// The ground-truth trajectory (TUM).
    #[arg(long)]
    ground_truth: Option<PathBuf>,
    /// A CARMEN corrected log (plain or .gz) whose laser poses are the reference keyframes.
    #[arg(long)]
    carmen_corrected: Option<PathBuf>,
    /// Largest stamp difference for matching poses (s).
    #[arg(long, default_value_t = DEFAULT_MAX_DIFF_S)]
    max_diff: f64,
    /// Path distance of the RPE pairs (m).
    #[arg(long, default_value_t = 1.0)]
    rpe_delta: f64,
    /// A map to score against `--world`'s true surface: `.bt` / `.ot`, or `.sdf` (its zero
    /// crossing).
    #[arg(long, requires = "world", value_name = "M.bt|M.ot|M.sdf")]
    map: Option<PathBuf>,
    /// The built-in world the map was made in (corridor, tilted_wall, …).
    #[arg(long, requires = "map")]
    world: Option<String>,
}

/// Names the file in an I/O error ("x.bag: No such file or directory") unless the error names
/// it already; other errors pass.
pub fn with_path(path: &Path) -> impl Fn(Error) -> Error + '_ {
    move |e| match e {
        Error::Io(io) if !io.to_string().contains(&path.display().to_string()) => Error::Io(
            std::io::Error::new(io.kind(), format!("{}: {io}", path.display())),
        ),
        other => other,
    }
}

/// A planar pose as a 3D one (z = 0, yaw about z).
pub fn iso2_to_iso3(p: &Iso2) -> Iso3 {
    let t = p.translation.vector;
    Iso3::from_parts(
        nalgebra::Translation3::new(t.x, t.y, 0.0),
        UnitQuat::from_euler_angles(0.0, 0.0, p.rotation.angle()),
    )
}

/// The corrected `world_from_base` of every scan that carries a pose (the log's laser pose
/// moved back to the base with the log's laser offset).
pub fn carmen_reference(log: &CarmenLog) -> Vec<StampedPose> {
    let laser_from_base = log.base_from_laser.inverse();
    log.scans
        .iter()
        .filter_map(|s| {
            let world_from_laser = s.world_from_laser?;
            Some(StampedPose::new(
                s.scan.stamp,
                iso2_to_iso3(&(world_from_laser * laser_from_base)),
            ))
        })
        .collect()
}

/// Reads the reference keyframes of a corrected log.
///
/// # Errors
/// As [`read_carmen_file`]; [`Error::Format`] if no laser line carries a pose.
pub fn read_carmen_reference(path: &Path) -> Result<Vec<StampedPose>> {
    let log = read_carmen_file(path, &CarmenOptions::default()).map_err(with_path(path))?;
    let reference = carmen_reference(&log);
    if reference.is_empty() {
        return Err(Error::format(format!(
            "{}: no laser line carries a pose",
            path.display()
        )));
    }
    Ok(reference)
}

fn stats_line(name: &str, unit: &str, s: &ErrorStats) -> String {
    format!(
        "{name:<22} rmse {:.4}  mean {:.4}  median {:.4}  std {:.4}  min {:.4}  max {:.4} {unit}",
        s.rmse, s.mean, s.median, s.std, s.min, s.max
    )
}

/// One line: keyframe error as mean ± std.
pub fn keyframe_line(e: &KeyframeError) -> String {
    format!(
        "keyframe relative error over {} pairs: {:.4} ± {:.4} m, {:.3} ± {:.3}°",
        e.translation.count,
        e.translation.mean,
        e.translation.std,
        e.rotation_deg.mean,
        e.rotation_deg.std
    )
}

/// Prints RMSE, ATE and RPE of matched poses.
fn print_trajectory_metrics(matched: &[Matched], rpe_delta: f64) -> Result<()> {
    println!(
        "position RMSE (paper, no alignment): {:.4} m",
        position_rmse(matched)?
    );
    let raw = ate(matched, AteOptions { align: false })?;
    println!("{}", stats_line("ATE translation", "m", &raw.translation));
    println!("{}", stats_line("ATE rotation", "deg", &raw.rotation_deg));
    match ate(matched, AteOptions { align: true }) {
        Ok(aligned) => println!(
            "{}",
            stats_line("ATE aligned (SE(3))", "m", &aligned.translation)
        ),
        Err(e) => println!("ATE aligned (SE(3)): not available ({e})"),
    }
    let options = RpeOptions {
        delta_m: rpe_delta,
        ..Default::default()
    };
    match rpe(matched, options) {
        Ok(r) => {
            println!(
                "{}",
                stats_line(
                    &format!("RPE {rpe_delta} m translation"),
                    "m",
                    &r.translation
                )
            );
            println!(
                "{}",
                stats_line(
                    &format!("RPE {rpe_delta} m rotation"),
                    "deg",
                    &r.rotation_deg
                )
            );
        }
        Err(e) => println!("RPE: not available ({e})"),
    }
    Ok(())
}

/// Runs the subcommand.
pub fn run(a: &Args) -> Result<()> {
    let estimate = read_tum_file(&a.estimate).map_err(with_path(&a.estimate))?;
    let (reference, name) = match (&a.ground_truth, &a.carmen_corrected) {
        (Some(gt), _) => (read_tum_file(gt).map_err(with_path(gt))?, gt),
        (None, Some(log)) => (read_carmen_reference(log)?, log),
        (None, None) => return Err(Error::invalid("give --ground-truth or --carmen-corrected")),
    };
    let matched = associate_poses(&estimate, &reference, a.max_diff)?;
    println!(
        "{} vs {}: {} of {} estimated poses matched to {} reference poses (within {} s)",
        a.estimate.display(),
        name.display(),
        matched.len(),
        estimate.len(),
        reference.len(),
        a.max_diff
    );
    if a.carmen_corrected.is_some() {
        println!("{}", keyframe_line(&keyframe_error(&matched)?));
    } else {
        print_trajectory_metrics(&matched, a.rpe_delta)?;
    }
    if let (Some(map), Some(world)) = (&a.map, &a.world) {
        crate::eval_map::print_map_quality(map, world)?;
    }
    Ok(())
}
