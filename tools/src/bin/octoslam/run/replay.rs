//! The replay loop shared by `run` and `demo`: for every scan, the attitude and altitude at its
//! stamp and a motion prior, one `Slam::process` call, and the bookkeeping for the end summary
//! (scans used and skipped by reason, beams skipped by reason, time per scan).

use std::collections::BTreeMap;
use std::time::{Duration, Instant};

use octoslam::scan::{Altitude, AltitudeKind, Attitude, LaserScan, MotionPrior, SkipCounts};
use octoslam::slam::{Estimate, Slam};
use octoslam::sync::{altitude_for_scan, attitude_for_scan};
use octoslam::Error;
use octoslam_tools::io::{odometry_increment, StampedPose};

/// A reading this far (s) from a scan stamp is used when no interpolation is possible (the scan
/// lies just before the first or after the last reading).
pub const NEAREST_TOLERANCE_S: f64 = 0.1;

/// Where each scan's motion prior comes from.
#[derive(Debug, Clone)]
pub enum Priors {
    /// No prior: every match starts from the last pose.
    None,
    /// One prior per scan (simulated IMU yaw rate, CARMEN odometry).
    PerScan(Vec<Option<MotionPrior>>),
    /// `odom_from_base` samples: the increment since the last used scan.
    Odometry(Vec<StampedPose>),
    /// The IMU's yaw rate at the scan stamp.
    ImuYawRate,
}

/// The sensor streams of one run, each sorted by stamp. An empty attitude stream means a level
/// vehicle; an empty altitude stream means z = 0.
pub struct Streams<'a> {
    /// Laser scans.
    pub scans: &'a [LaserScan],
    /// IMU attitudes.
    pub attitudes: &'a [Attitude],
    /// Altitude readings.
    pub altitudes: &'a [Altitude],
    /// Motion priors.
    pub priors: Priors,
    /// Half-width (s) of the window of IMU samples whose fitted line gives roll and pitch at a
    /// scan stamp (`octoslam::sync::attitude_fit_at`); 0 = linear interpolation between two samples.
    pub attitude_window: f64,
}

/// The default of `--attitude-window` (s): ±100 ms, eleven samples of a 50 Hz IMU (the demo's;
/// demo 3D-map RMSE over the four cells, seeds 11–20: 0.122 m at 0, 0.106 at 0.1, 0.121 at 0.2).
pub const DEFAULT_ATTITUDE_WINDOW_S: f64 = 0.1;

/// What happened during a replay.
#[derive(Debug, Clone, Default)]
pub struct ReplayStats {
    /// Scans offered.
    pub scans: usize,
    /// Scans registered.
    pub used: usize,
    /// Skipped scans by reason (numbers in messages replaced by `#`).
    pub skipped: BTreeMap<String, usize>,
    /// The first full message of every skip reason.
    pub examples: BTreeMap<String, String>,
    /// Beams of used scans that did not become endpoints, by reason.
    pub beams: SkipCounts,
    /// Beams of used scans.
    pub beams_total: usize,
    /// Scans inserted into the map.
    pub mapped: usize,
    /// Matches rejected by the quality check (pose = prediction, not mapped).
    pub rejected: usize,
    /// Matches that started Gauss–Newton from a correlative-search candidate.
    pub searched: usize,
    /// Wall-clock time of every used scan's `process` call.
    pub scan_times: Vec<Duration>,
    /// Stamp of the last scan minus the first (s).
    pub data_span_s: f64,
    /// Wall-clock time of the whole loop.
    pub wall: Duration,
}

/// The estimated trajectory and the statistics.
pub struct ReplayOutput {
    /// `map_from_base` at every used scan.
    pub trajectory: Vec<StampedPose>,
    /// The estimate of every used scan (for `run --diagnostics`).
    pub estimates: Vec<Estimate>,
    /// Counters and timings.
    pub stats: ReplayStats,
}

/// Attitude and altitude at `t` by the core's per-scan rules (the ones the ROS node applies
/// online through `octoslam::sync::SensorSync`), or the reason why there is none.
fn inputs_at(streams: &Streams<'_>, t: f64) -> Result<(Attitude, Altitude), String> {
    let attitude = if streams.attitudes.is_empty() {
        Attitude {
            stamp: t,
            ..Default::default()
        }
    } else {
        let (w, tol) = (streams.attitude_window, NEAREST_TOLERANCE_S);
        attitude_for_scan(streams.attitudes, t, w, tol)
            .ok_or_else(|| format!("no IMU reading within {NEAREST_TOLERANCE_S} s"))?
    };
    let altitude = if streams.altitudes.is_empty() {
        Altitude {
            stamp: t,
            value: 0.0,
            kind: AltitudeKind::Z,
        }
    } else {
        altitude_for_scan(streams.altitudes, t, NEAREST_TOLERANCE_S)
            .ok_or_else(|| format!("no altitude reading within {NEAREST_TOLERANCE_S} s"))?
    };
    Ok((attitude, altitude))
}

/// The prior of a scan at `t`, given the stamp of the last used scan; for per-scan priors
/// `per_scan`, the scan's own with what skipped scans carried over (see [`replay`]).
fn prior_for(
    priors: &Priors,
    per_scan: Option<MotionPrior>,
    t: f64,
    last: Option<f64>,
    attitude: &Attitude,
) -> Option<MotionPrior> {
    match priors {
        Priors::None => None,
        Priors::PerScan(_) => per_scan,
        Priors::Odometry(odom) => last.and_then(|t0| odometry_increment(odom, t0, t)),
        Priors::ImuYawRate => attitude.yaw_rate.map(MotionPrior::YawRate),
    }
}

/// A scan's own per-scan prior preceded by the motion `carried` over from skipped scans.
fn with_carried(carried: Option<MotionPrior>, own: Option<MotionPrior>) -> Option<MotionPrior> {
    match (carried, own) {
        (Some(c), Some(own)) => Some(c.then(own)),
        (c, own) => own.or(c),
    }
}

/// A skip reason without the numbers that differ from scan to scan.
fn reason_of(message: &str) -> String {
    let mut out = String::new();
    let mut in_number = false;
    for c in message.chars() {
        let numeric = c.is_ascii_digit() || (in_number && (c == '.' || c == 'e' || c == '-'));
        if numeric && !in_number {
            out.push('#');
        } else if !numeric {
            out.push(c);
        }
        in_number = numeric;
    }
    out
}

fn skip(stats: &mut ReplayStats, message: String) {
    let reason = reason_of(&message);
    *stats.skipped.entry(reason.clone()).or_default() += 1;
    stats.examples.entry(reason).or_insert(message);
}

/// Runs every scan through `slam`; `on_scan` is called after each (for a progress bar).
pub fn replay(slam: &mut Slam, streams: &Streams<'_>, on_scan: &dyn Fn()) -> ReplayOutput {
    let started = Instant::now();
    let mut stats = ReplayStats {
        scans: streams.scans.len(),
        ..Default::default()
    };
    let mut trajectory = Vec::with_capacity(streams.scans.len());
    let mut estimates = Vec::with_capacity(streams.scans.len());
    let mut last_used: Option<f64> = None;
    // The motion of per-scan priors whose scans were skipped, carried to the next used scan
    // (otherwise a skipped CARMEN keyframe's odometry, up to 1 m and 30°, would be lost).
    let mut carried: Option<MotionPrior> = None;
    for (k, scan) in streams.scans.iter().enumerate() {
        on_scan();
        let own = match &streams.priors {
            Priors::PerScan(v) => v.get(k).copied().flatten(),
            _ => None,
        };
        let pending = with_carried(carried.take(), own);
        // Kept for the next scan unless this one is registered.
        carried = pending;
        let (attitude, altitude) = match inputs_at(streams, scan.stamp) {
            Ok(v) => v,
            Err(reason) => {
                skip(&mut stats, reason);
                continue;
            }
        };
        let prior = prior_for(&streams.priors, pending, scan.stamp, last_used, &attitude);
        let t0 = Instant::now();
        match slam.process(scan, &attitude, &altitude, prior) {
            Ok(estimate) => {
                carried = None;
                stats.scan_times.push(t0.elapsed());
                stats.used += 1;
                stats.mapped += usize::from(estimate.diagnostics.mapped);
                stats.rejected += usize::from(estimate.diagnostics.rejected);
                stats.searched += usize::from(estimate.diagnostics.started_from_search);
                add_skips(&mut stats.beams, &estimate.diagnostics.skipped);
                stats.beams_total += scan.ranges.len();
                trajectory.push(StampedPose::new(scan.stamp, estimate.map_from_base));
                last_used = Some(scan.stamp);
                estimates.push(estimate);
            }
            Err(e @ Error::Rejected(_)) | Err(e @ Error::NonFinite(_)) => {
                skip(&mut stats, e.to_string())
            }
            Err(e) => skip(&mut stats, format!("pipeline error: {e}")),
        }
    }
    if let (Some(a), Some(b)) = (streams.scans.first(), streams.scans.last()) {
        stats.data_span_s = b.stamp - a.stamp;
    }
    stats.wall = started.elapsed();
    ReplayOutput {
        trajectory,
        estimates,
        stats,
    }
}

fn add_skips(total: &mut SkipCounts, s: &SkipCounts) {
    total.decimated += s.decimated;
    total.nan += s.nan;
    total.no_return += s.no_return;
    total.too_close_inf += s.too_close_inf;
    total.negative += s.negative;
    total.below_range_min += s.below_range_min;
    total.at_range_max += s.at_range_max;
    total.below_min_dist += s.below_min_dist;
    total.beyond_max_dist += s.beyond_max_dist;
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn skipped_motion_is_carried_to_the_next_scan() {
        let step = |dx| MotionPrior::OdometryIncrement {
            dx,
            dy: 0.0,
            dyaw: 0.0,
        };
        assert_eq!(with_carried(None, Some(step(0.5))), Some(step(0.5)));
        assert_eq!(with_carried(Some(step(0.5)), None), Some(step(0.5)));
        assert_eq!(with_carried(None, None), None);
        // Two straight steps of a skipped and a used scan add up.
        assert_eq!(
            with_carried(Some(step(0.5)), Some(step(0.25))),
            Some(step(0.75))
        );
    }

    #[test]
    fn reasons_drop_numbers() {
        assert_eq!(
            reason_of("input rejected: scan at 12.5 s has no usable beams (3 of 683)"),
            "input rejected: scan at # s has no usable beams (# of #)"
        );
    }
}
