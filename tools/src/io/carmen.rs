//! CARMEN logs (docs/design.md §17.4; the logs used: docs/results.md §7): laser scans with the
//! log's poses, raw odometry, and the odometry motion prior between consecutive scans.
//!
//! Lines: `FLASER`, `ROBOTLASER1`, `RAWLASER1` (scans), `ODOM` (odometry), `PARAM
//! robot_frontlaser_offset` (laser mounting); everything else (`NEFF`, `SYNC`, `RLASER`, comments)
//! is skipped. Plain text or gzip (detected from the magic bytes). Stamps are the ipc timestamps.
//!
//! **Ranges.** Readings at or above the no-return value become `+inf` (REP 117) and the scan's
//! `range_max` is that value; readings ≤ 0 become NaN (invalid). The no-return value is
//! [`CarmenOptions::no_return_range`] if set, else the line's `max_range` (ROBOTLASER1/RAWLASER1),
//! else for FLASER the largest reading of the whole log if it occurs at least twice (SICK lasers
//! clamp "no return" to one value: 81.91 m, 81.83 m, 50 m in the shipped logs).
//!
//! **Motion prior.** Scan k gets `MotionPrior::OdometryIncrement` = `start_{k−1}⁻¹ · odom_k`,
//! the odometry motion expressed in the previous base frame. With [`OdometrySource::LaserLines`]
//! `odom_k` is the odometry field of the laser line and `start_k = odom_k`. With
//! [`OdometrySource::OdomLines`] `odom_k` is the last `ODOM` before the scan and `start_k` is the
//! same, except in logs whose odometry is rebased at each keyframe (the corrected Intel / ACES /
//! FR079 logs): there the `ODOM` right after a scan repeats the scan's pose with a stamp that does
//! not advance (0 or garbage), and that pose starts the next increment. Such rebase lines are not
//! part of [`CarmenLog::odometry`]. With [`OdometrySource::None`] no scan gets a prior.
//!
//! **Corrected logs without `ODOM` lines.** Their laser lines' odometry fields hold the corrected
//! poses (the reference), a raw log's (MIT CSAIL) its odometry, and the two cannot be told
//! apart: [`OdometrySource::Auto`] then falls back to [`OdometrySource::None`] with a
//! [`CarmenLog::warnings`] entry; [`OdometrySource::LaserLines`] asked for explicitly is used,
//! with a warning and [`CarmenLog::prior_is_reference`] set (the caller must not score against
//! those poses).
//!
//! **Memory.** The log is read line by line ([`super::line_reader`]): a line holds at most
//! 1 MiB and the decompressed text at most [`CarmenOptions::budget`] (`--max-memory`), so a
//! gzip bomb ends in an [`Error::Rejected`] naming the budget.
//!
//! Entry points: [`read_carmen`], [`read_carmen_file`], [`CarmenLog`], [`CarmenOptions`].

use super::budget::MemoryBudget;
use super::carmen_line::{parse_line, LaserLine, Line};
use super::line_reader::BoundedLines;
use super::StampedPose;
use nalgebra::{Translation3, UnitQuaternion, Vector2};
use octoslam::math::{wrap_angle, Iso2, Iso3};
use octoslam::scan::{LaserScan, MotionPrior};
use octoslam::{Error, Result};
use std::io::{BufRead, BufReader, Read};
use std::path::Path;

/// Where the odometry for the motion prior comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum OdometrySource {
    /// `OdomLines` when the log has rebase lines, else `LaserLines` when every scan line carries
    /// odometry (`None` when that odometry equals the lines' poses, see the module docs), else
    /// `OdomLines`.
    #[default]
    Auto,
    /// The `ODOM` lines (last one before each scan, honouring rebase lines).
    OdomLines,
    /// The odometry field of the laser lines (FLASER `odom_*`, ROBOTLASER1 `robot_*`).
    LaserLines,
    /// No odometry: no scan gets a prior (every match starts from the last pose).
    None,
}

/// Options for [`read_carmen`].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CarmenOptions {
    /// Readings ≥ this (m) mean "no return"; `None` = detect (see the module docs).
    pub no_return_range: Option<f64>,
    /// Odometry used for the motion prior.
    pub odometry_source: OdometrySource,
    /// Most bytes of (decompressed) text read.
    pub budget: MemoryBudget,
}

/// One scan of a CARMEN log.
#[derive(Debug, Clone, PartialEq)]
pub struct CarmenScan {
    /// The scan in the laser frame.
    pub scan: LaserScan,
    /// The pose written in the laser line (the laser's pose in the log's world frame; in the
    /// corrected logs the corrected, pseudo ground truth pose). `None` for RAWLASER1.
    pub world_from_laser: Option<Iso2>,
    /// The odometry pose used for this scan's prior (`None` when the chosen source has none yet).
    pub odom_from_base: Option<Iso2>,
    /// Motion since the previous scan (`None` for the first scan or without odometry).
    pub prior: Option<MotionPrior>,
}

/// A parsed CARMEN log.
#[derive(Debug, Clone, PartialEq)]
pub struct CarmenLog {
    /// Scans in file order.
    pub scans: Vec<CarmenScan>,
    /// `ODOM` lines in file order as `odom_from_base` (z = 0), rebase lines left out.
    pub odometry: Vec<StampedPose>,
    /// Laser mounting from `PARAM robot_frontlaser_offset` (x offset, m); identity without it.
    pub base_from_laser: Iso2,
    /// The odometry source that was used (never `Auto`).
    pub odometry_source: OdometrySource,
    /// What the reader decided on the caller's behalf (e.g. a fallback to no odometry).
    pub warnings: Vec<String>,
    /// The prior comes from the laser lines' odometry and that equals their poses: the poses are
    /// then no independent reference (a raw log's odometry, or a corrected log's poses fed back).
    pub prior_is_reference: bool,
}

/// Reads a CARMEN log from a file (plain or gzip).
///
/// # Errors
/// As [`read_carmen`], plus [`Error::Io`] when the file cannot be opened.
pub fn read_carmen_file(path: impl AsRef<Path>, options: &CarmenOptions) -> Result<CarmenLog> {
    read_carmen(std::fs::File::open(path)?, options)
}

/// Reads a CARMEN log (plain or gzip, detected from the first two bytes).
///
/// # Errors
/// [`Error::Io`] on read or decompression failure; [`Error::Format`] with the line number when
/// a known line is malformed, longer than 1 MiB or not UTF-8; [`Error::Format`] when the log
/// holds no scan; [`Error::Rejected`] when the decompressed text exceeds
/// [`CarmenOptions::budget`].
pub fn read_carmen(reader: impl Read, options: &CarmenOptions) -> Result<CarmenLog> {
    let mut buffered = BufReader::new(reader);
    let gz = buffered.fill_buf()?.starts_with(&[0x1f, 0x8b]);
    let lines: Box<dyn BufRead> = if gz {
        Box::new(BufReader::new(flate2::bufread::MultiGzDecoder::new(
            buffered,
        )))
    } else {
        Box::new(buffered)
    };
    let mut lines = BoundedLines::new(lines, options.budget, "CARMEN log");
    let mut parsed = Parsed::default();
    while let Some((number, line)) = lines.next_line()? {
        let line =
            parse_line(line).map_err(|e| Error::format(format!("CARMEN line {number}: {e}")))?;
        parsed.push(line);
    }
    parsed.finish(options)
}

/// A laser line with what the file said around it.
#[derive(Debug)]
struct ScanEntry {
    line: LaserLine,
    /// The last ODOM pose before the scan.
    odom_before: Option<Iso2>,
    /// The rebase pose that follows the scan, if any.
    rebase: Option<Iso2>,
}

#[derive(Debug, Default)]
struct Parsed {
    scans: Vec<ScanEntry>,
    odometry: Vec<StampedPose>,
    last_odom: Option<Iso2>,
    /// True right after a laser line, until the next ODOM or laser line.
    after_scan: bool,
    laser_offset: Option<f64>,
}

impl Parsed {
    fn push(&mut self, line: Line) {
        match line {
            Line::Laser(line) => {
                self.scans.push(ScanEntry {
                    line,
                    odom_before: self.last_odom,
                    rebase: None,
                });
                self.after_scan = true;
            }
            Line::Odom {
                stamp,
                odom_from_base,
            } => {
                self.last_odom = Some(odom_from_base);
                let rebased = self.after_scan && self.mark_rebase(stamp, &odom_from_base);
                self.after_scan = false;
                if !rebased {
                    self.odometry
                        .push(StampedPose::new(stamp, iso3_from_iso2(&odom_from_base)));
                }
            }
            Line::Param { name, value } if name == "robot_frontlaser_offset" => {
                self.laser_offset = value.parse().ok().filter(|v: &f64| v.is_finite());
            }
            Line::Param { .. } | Line::Other => {}
        }
    }

    /// Marks the last scan as rebased when this ODOM repeats its pose without advancing time.
    fn mark_rebase(&mut self, stamp: f64, odom: &Iso2) -> bool {
        let Some(entry) = self.scans.last_mut() else {
            return false;
        };
        let Some(pose) = entry.line.pose else {
            return false;
        };
        let rebase = same_pose(&pose, odom) && (stamp < entry.line.scan.stamp || stamp.is_nan());
        if rebase {
            entry.rebase = Some(*odom);
        }
        rebase
    }

    fn finish(self, options: &CarmenOptions) -> Result<CarmenLog> {
        if self.scans.is_empty() {
            return Err(Error::format("CARMEN log holds no laser scan"));
        }
        let (source, warnings) = self.checked_source(options.odometry_source);
        let prior_is_reference =
            source == OdometrySource::LaserLines && self.laser_odometry_is_pose();
        let no_return = options
            .no_return_range
            .or_else(|| detect_no_return(&self.scans));
        let mut scans = Vec::with_capacity(self.scans.len());
        let mut start: Option<Iso2> = None;
        for entry in self.scans {
            let (odom, next_start) = match source {
                OdometrySource::LaserLines => (entry.line.odom, entry.line.odom),
                OdometrySource::None => (None, None),
                _ => (entry.odom_before, entry.rebase.or(entry.odom_before)),
            };
            let prior = start.zip(odom).map(|(a, b)| increment(&a, &b));
            start = next_start;
            let threshold = no_return.or(entry.line.max_range);
            let scan = clean_ranges(entry.line.scan, threshold);
            let world_from_laser = entry.line.pose;
            scans.push(CarmenScan {
                scan,
                world_from_laser,
                odom_from_base: odom,
                prior,
            });
        }
        let offset = self.laser_offset.unwrap_or(0.0);
        let base_from_laser = Iso2::new(Vector2::new(offset, 0.0), 0.0);
        Ok(CarmenLog {
            scans,
            odometry: self.odometry,
            base_from_laser,
            odometry_source: source,
            warnings,
            prior_is_reference,
        })
    }

    /// The resolved source and the warnings about it. Laser-line odometry equal to the lines'
    /// poses is either a raw log's odometry (the poses are odometry) or a corrected log's
    /// reference: `Auto` does not pick it (no odometry then), asked for explicitly it is used and
    /// [`CarmenLog::prior_is_reference`] is set.
    fn checked_source(&self, wanted: OdometrySource) -> (OdometrySource, Vec<String>) {
        let source = self.resolve_source(wanted);
        if source != OdometrySource::LaserLines || !self.laser_odometry_is_pose() {
            return (source, Vec::new());
        }
        let what = "the laser lines' odometry fields equal their poses";
        if wanted == OdometrySource::LaserLines {
            let warning = format!(
                "{what}: used as odometry as asked; the poses are then no reference to score against"
            );
            return (source, vec![warning]);
        }
        let warning = format!(
            "{what} (in a corrected log they are the reference): replaying WITHOUT a motion prior; \
             for a raw log whose poses are odometry, ask for them with --odometry laser-lines"
        );
        (OdometrySource::None, vec![warning])
    }

    /// Whether every laser line has a pose and an odometry field, and they are equal.
    fn laser_odometry_is_pose(&self) -> bool {
        self.scans.iter().all(|s| match (s.line.pose, s.line.odom) {
            (Some(pose), Some(odom)) => same_pose(&pose, &odom),
            _ => false,
        })
    }

    fn resolve_source(&self, wanted: OdometrySource) -> OdometrySource {
        if wanted != OdometrySource::Auto {
            return wanted;
        }
        if self.scans.iter().any(|s| s.rebase.is_some()) {
            OdometrySource::OdomLines
        } else if self.scans.iter().all(|s| s.line.odom.is_some()) {
            OdometrySource::LaserLines
        } else {
            OdometrySource::OdomLines
        }
    }
}

/// Equal to 1e-9 m and rad.
fn same_pose(a: &Iso2, b: &Iso2) -> bool {
    (a.translation.vector - b.translation.vector).norm() < 1e-9
        && wrap_angle(a.rotation.angle() - b.rotation.angle()).abs() < 1e-9
}

/// The largest FLASER reading if it occurs at least twice (a clamp value), else `None`.
fn detect_no_return(scans: &[ScanEntry]) -> Option<f64> {
    let flaser = scans.iter().filter(|s| s.line.max_range.is_none());
    let readings = || {
        flaser
            .clone()
            .flat_map(|s| s.line.scan.ranges.iter().copied())
    };
    let max = readings()
        .filter(|r| r.is_finite())
        .fold(f32::NEG_INFINITY, f32::max);
    // Through the shortest decimal form, so 81.91f32 becomes 81.91, not 81.910003….
    let decimal = max.to_string().parse::<f64>().ok()?;
    (readings().filter(|&r| r == max).count() >= 2).then_some(decimal)
}

/// Applies the no-return threshold and marks non-positive readings invalid.
fn clean_ranges(mut scan: LaserScan, no_return: Option<f64>) -> LaserScan {
    let threshold = no_return.unwrap_or(f64::INFINITY);
    for r in scan.ranges.iter_mut() {
        if *r as f64 >= threshold {
            *r = f32::INFINITY;
        } else if *r <= 0.0 {
            *r = f32::NAN;
        }
    }
    scan.range_max = match no_return {
        Some(t) => t,
        None => scan
            .ranges
            .iter()
            .copied()
            .filter(|r| r.is_finite())
            .fold(0.0f32, f32::max) as f64,
    };
    scan
}

/// `a⁻¹ · b` as an odometry increment in the frame of `a`.
fn increment(a: &Iso2, b: &Iso2) -> MotionPrior {
    let d = a.inverse() * b;
    MotionPrior::OdometryIncrement {
        dx: d.translation.x,
        dy: d.translation.y,
        dyaw: wrap_angle(b.rotation.angle() - a.rotation.angle()),
    }
}

fn iso3_from_iso2(p: &Iso2) -> Iso3 {
    let t = Translation3::new(p.translation.x, p.translation.y, 0.0);
    Iso3::from_parts(
        t,
        UnitQuaternion::from_euler_angles(0.0, 0.0, p.rotation.angle()),
    )
}

#[cfg(test)]
#[path = "carmen_tests.rs"]
mod tests;
