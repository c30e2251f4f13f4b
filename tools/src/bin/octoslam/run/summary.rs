//! The end-of-run summary of `octoslam run`.

use std::time::Duration;

use octoslam::config::{MapMode, MappingPolicy, SlamConfig};
use octoslam::scan::SkipCounts;
use octoslam_tools::eval::{associate_poses, keyframe_error, position_rmse, DEFAULT_MAX_DIFF_S};
use octoslam_tools::io::StampedPose;

use super::replay::ReplayStats;
use crate::eval::keyframe_line;

/// "3D map, constant mapping" and the like.
pub fn describe(config: &SlamConfig) -> String {
    let mode = match config.map.mode {
        MapMode::ThreeD => "3D map",
        MapMode::TwoD => "2D map",
    };
    let mapping = match config.map.effective_mapping() {
        MappingPolicy::Constant | MappingPolicy::Auto => "constant mapping",
        MappingPolicy::Threshold => "threshold mapping",
        MappingPolicy::Off => "no mapping (localization in the loaded map)",
    };
    format!("{mode}, {mapping}")
}

fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

/// Non-zero beam skip counters as "reason count" pairs.
fn beam_reasons(s: &SkipCounts) -> Vec<String> {
    let all = [
        ("decimated", s.decimated),
        ("NaN", s.nan),
        ("no return (+inf)", s.no_return),
        ("too close (-inf)", s.too_close_inf),
        ("negative", s.negative),
        ("below range_min", s.below_range_min),
        ("at/above range_max", s.at_range_max),
        ("below laser_min_dist", s.below_min_dist),
        ("beyond laser_max_dist", s.beyond_max_dist),
    ];
    all.iter()
        .filter(|(_, n)| *n > 0)
        .map(|(what, n)| format!("{what} {n}"))
        .collect()
}

fn print_times(stats: &ReplayStats) {
    let mut times = stats.scan_times.clone();
    if times.is_empty() {
        return;
    }
    times.sort();
    let total: Duration = times.iter().sum();
    let mean = total / times.len() as u32;
    let p95 = times[(times.len() * 95 / 100).min(times.len() - 1)];
    println!(
        "time per scan: mean {:.2} ms, median {:.2} ms, 95 % {:.2} ms, max {:.2} ms",
        ms(mean),
        ms(times[times.len() / 2]),
        ms(p95),
        ms(times[times.len() - 1])
    );
    let wall = stats.wall.as_secs_f64();
    if wall > 0.0 && stats.data_span_s > 0.0 {
        println!(
            "real-time factor: {:.1}× ({:.1} s of data in {:.2} s)",
            stats.data_span_s / wall,
            stats.data_span_s,
            wall
        );
    }
}

/// Prints what the replay did.
pub fn print(config: &SlamConfig, stats: &ReplayStats, notes: &[String]) {
    println!("octoslam run: {}", describe(config));
    for note in notes {
        println!("  {note}");
    }
    let skipped = stats.scans - stats.used;
    println!(
        "scans: {} total, {} used, {} skipped; {} inserted into the map",
        stats.scans, stats.used, skipped, stats.mapped
    );
    println!(
        "matches: {} started from a correlative-search candidate, {} rejected by the quality check",
        stats.searched, stats.rejected
    );
    for (reason, n) in &stats.skipped {
        let example = stats.examples.get(reason).map_or("", String::as_str);
        println!("  skipped {n}: {example}");
    }
    let reasons = beam_reasons(&stats.beams);
    if !reasons.is_empty() {
        let dropped = stats.beams.total();
        println!(
            "beams: {} of {} not used as endpoints: {}",
            dropped,
            stats.beams_total,
            reasons.join(", ")
        );
    }
    print_times(stats);
}

/// Scores the trajectory when a reference exists: position RMSE against a ground truth, or the
/// keyframe error against CARMEN corrected poses.
pub fn print_score(trajectory: &[StampedPose], reference: &[StampedPose], carmen: bool) {
    if reference.is_empty() || trajectory.is_empty() {
        return;
    }
    let matched = match associate_poses(trajectory, reference, DEFAULT_MAX_DIFF_S) {
        Ok(m) => m,
        Err(e) => return println!("reference present but not comparable: {e}"),
    };
    if carmen {
        match keyframe_error(&matched) {
            Ok(e) => println!("against the corrected poses: {}", keyframe_line(&e)),
            Err(e) => println!("keyframe error: {e}"),
        }
    } else if let Ok(rmse) = position_rmse(&matched) {
        println!(
            "against the ground truth ({} poses): position RMSE {rmse:.4} m (unaligned; meaningful with --init-from-ground-truth)",
            matched.len()
        );
    }
}
