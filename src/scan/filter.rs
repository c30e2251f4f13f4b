//! Beam filtering: which ranges of a [`LaserScan`] become endpoints `dᵢ = (r cos α, r sin α, 0)`
//! in the laser frame, which are no-return beams (kept as directions for free-space clearing),
//! and which are dropped, each with a counted reason.
//!
//! Entry points: [`filter_scan`], [`FilterConfig`], [`FilteredScan`], [`SkipCounts`].
//!
//! Classification of one beam (REP 117 and older drivers, docs/design.md §17.1), in this order:
//! 1. not a multiple of `beam_decimation` → `decimated`;
//! 2. NaN → `nan`; +∞ → `no_return` (a clearing direction); −∞ → `too_close_inf`;
//!    finite and < 0 → `negative`;
//! 3. below the scan's `range_min` → `below_range_min`;
//!    at or above the scan's `range_max` → `at_range_max` (a clearing direction, old-driver
//!    style "no return");
//! 4. outside the configured open interval (`laser_min_dist`, `laser_max_dist`) (hector_mapping's
//!    test) → `below_min_dist` / `beyond_max_dist`;
//! 5. otherwise an endpoint.

use crate::math::Vec3;
use crate::scan::LaserScan;
use crate::{Error, Result};
use serde::{Deserialize, Serialize};

/// Range limits, decimation and the 2D baseline's height band (hector_mapping names).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct FilterConfig {
    /// Endpoints at or below this range are dropped (m). Default 0.4, hector_mapping's.
    pub laser_min_dist: f64,
    /// Endpoints at or beyond this range are dropped (m). Default 30, hector_mapping's.
    pub laser_max_dist: f64,
    /// Lowest endpoint height relative to the laser kept by the 2D down-projection (m).
    /// Default −1, hector_mapping's.
    pub laser_z_min_value: f64,
    /// Highest endpoint height relative to the laser kept by the 2D down-projection (m).
    /// Default +1, hector_mapping's.
    pub laser_z_max_value: f64,
    /// Keep every n-th beam. Default 1: every beam, as the scanner gives them.
    pub beam_decimation: usize,
    /// Endpoints lower than this above the surface under the vehicle (m; a downward range
    /// sensor's reading) are floor hits: they are not registered (3D) and not down-projected
    /// (2D) (docs/design.md §3.4, eq. (50)). 0 = every endpoint is registered (hector).
    /// Default 0.2 m: a 1° roll/pitch error moves a floor hit 5 m away by 9 cm, and what
    /// stands on the floor lower than that carries little of a scan's information.
    pub floor_clearance: f64,
}

impl Default for FilterConfig {
    fn default() -> Self {
        Self {
            laser_min_dist: 0.4,
            laser_max_dist: 30.0,
            laser_z_min_value: -1.0,
            laser_z_max_value: 1.0,
            beam_decimation: 1,
            floor_clearance: 0.2,
        }
    }
}

impl FilterConfig {
    /// Checks the limits.
    ///
    /// # Errors
    /// [`Error::Config`] if a limit is non-finite, `laser_min_dist` is negative or not below
    /// `laser_max_dist`, the z band is empty, or the decimation is 0.
    pub fn validate(&self) -> Result<()> {
        let ok_min = self.laser_min_dist.is_finite() && self.laser_min_dist >= 0.0;
        let ok_max = self.laser_max_dist.is_finite() && self.laser_max_dist > self.laser_min_dist;
        if !ok_min || !ok_max {
            return Err(Error::Config(format!(
                "scan: need 0 <= laser_min_dist < laser_max_dist (finite), got {} / {}",
                self.laser_min_dist, self.laser_max_dist
            )));
        }
        let (lo, hi) = (self.laser_z_min_value, self.laser_z_max_value);
        if !(lo.is_finite() && hi.is_finite() && lo <= hi) {
            return Err(Error::Config(format!(
                "scan: need laser_z_min_value <= laser_z_max_value (finite), got {lo} / {hi}"
            )));
        }
        if !(self.floor_clearance.is_finite() && self.floor_clearance >= 0.0) {
            return Err(Error::Config(format!(
                "scan: floor_clearance must be finite and >= 0, got {}",
                self.floor_clearance
            )));
        }
        if self.beam_decimation == 0 {
            return Err(Error::Config("scan: beam_decimation must be >= 1".into()));
        }
        Ok(())
    }
}

/// Why beams did not become endpoints: one counter per reason.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct SkipCounts {
    /// Skipped by decimation.
    pub decimated: usize,
    /// NaN range (invalid reading).
    pub nan: usize,
    /// +∞ range: no return within `range_max` (listed in the clearing directions).
    pub no_return: usize,
    /// −∞ range: too close to measure (REP 117).
    pub too_close_inf: usize,
    /// Finite negative range.
    pub negative: usize,
    /// Finite, below the scan's `range_min`.
    pub below_range_min: usize,
    /// Finite, at or above the scan's `range_max` (listed in the clearing directions).
    pub at_range_max: usize,
    /// Valid, but at or below the configured `laser_min_dist`.
    pub below_min_dist: usize,
    /// Valid, but at or beyond the configured `laser_max_dist`.
    pub beyond_max_dist: usize,
}

impl SkipCounts {
    /// All skipped beams.
    pub fn total(&self) -> usize {
        self.decimated
            + self.nan
            + self.no_return
            + self.too_close_inf
            + self.negative
            + self.below_range_min
            + self.at_range_max
            + self.below_min_dist
            + self.beyond_max_dist
    }
}

/// The beams of one scan after filtering, in the laser frame.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct FilteredScan {
    /// Endpoints `dᵢ = (r cos α, r sin α, 0)` (m), laser frame, in beam order.
    pub points_in_laser: Vec<Vec3>,
    /// Unit directions (laser frame) of beams without a return (+∞ or ≥ `range_max`): they may
    /// clear free space up to a configured distance but never mark a hit.
    pub no_return_directions: Vec<Vec3>,
    /// Beams that did not become endpoints, by reason.
    pub skipped: SkipCounts,
    /// Beams in the scan (`points_in_laser.len() + skipped.total()`).
    pub beams_total: usize,
}

/// What happens to one beam.
enum BeamClass {
    Endpoint,
    NoReturn,
    Skip,
}

/// Classifies a range of a non-decimated beam and counts a skip reason.
fn classify(r: f64, scan: &LaserScan, config: &FilterConfig, s: &mut SkipCounts) -> BeamClass {
    let counter = if r.is_nan() {
        &mut s.nan
    } else if r == f64::INFINITY {
        s.no_return += 1;
        return BeamClass::NoReturn;
    } else if r == f64::NEG_INFINITY {
        &mut s.too_close_inf
    } else if r < 0.0 {
        &mut s.negative
    } else if r < scan.range_min {
        &mut s.below_range_min
    } else if r >= scan.range_max {
        s.at_range_max += 1;
        return BeamClass::NoReturn;
    } else if r <= config.laser_min_dist {
        &mut s.below_min_dist
    } else if r >= config.laser_max_dist {
        &mut s.beyond_max_dist
    } else {
        return BeamClass::Endpoint;
    };
    *counter += 1;
    BeamClass::Skip
}

/// Checks the scan header (angles and limits), not the ranges.
fn check_header(scan: &LaserScan) -> Result<()> {
    let ok = scan.angle_min.is_finite()
        && scan.angle_increment.is_finite()
        && scan.range_min.is_finite()
        && scan.range_max.is_finite()
        && scan.range_max > 0.0;
    if ok {
        return Ok(());
    }
    Err(Error::Rejected(format!(
        "laser scan header: angle_min {}, angle_increment {}, range_min {}, range_max {}",
        scan.angle_min, scan.angle_increment, scan.range_min, scan.range_max
    )))
}

/// Turns a scan into laser-frame endpoints and no-return directions (rules: module docs).
///
/// # Errors
/// [`Error::Rejected`] if the scan's angles or range limits are non-finite, or `range_max` is
/// not positive. Bad individual ranges are never an error: they are counted in [`SkipCounts`].
pub fn filter_scan(scan: &LaserScan, config: &FilterConfig) -> Result<FilteredScan> {
    check_header(scan)?;
    let step = config.beam_decimation.max(1);
    let mut out = FilteredScan {
        beams_total: scan.ranges.len(),
        ..Default::default()
    };
    for (i, &r32) in scan.ranges.iter().enumerate() {
        if i % step != 0 {
            out.skipped.decimated += 1;
            continue;
        }
        let r = f64::from(r32);
        let (sin, cos) = scan.beam_angle(i).sin_cos();
        match classify(r, scan, config, &mut out.skipped) {
            BeamClass::Endpoint => out.points_in_laser.push(Vec3::new(r * cos, r * sin, 0.0)),
            BeamClass::NoReturn => out.no_return_directions.push(Vec3::new(cos, sin, 0.0)),
            BeamClass::Skip => {}
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scan(ranges: Vec<f32>) -> LaserScan {
        LaserScan {
            angle_min: -1.0,
            angle_increment: 0.1,
            range_min: 0.1,
            range_max: 10.0,
            ranges,
            ..Default::default()
        }
    }

    fn cfg(min: f64, max: f64) -> FilterConfig {
        FilterConfig {
            laser_min_dist: min,
            laser_max_dist: max,
            ..Default::default()
        }
    }

    #[test]
    fn counts_every_reason() {
        let ranges = vec![
            1.0,
            f32::NAN,
            f32::INFINITY,
            f32::NEG_INFINITY,
            -0.5,
            0.05, // below the scan's range_min
            0.15, // below the config's min (0.2), above the scan's 0.1
            9.0,  // beyond laser_max_dist, below range_max
            10.0, // == range_max: no return
            12.0, // > range_max: no return
            3.0,
        ];
        let f = filter_scan(&scan(ranges), &cfg(0.2, 8.0)).unwrap();
        let s = f.skipped;
        assert_eq!(
            (s.nan, s.no_return, s.too_close_inf, s.negative),
            (1, 1, 1, 1)
        );
        assert_eq!((s.below_range_min, s.at_range_max), (1, 2));
        assert_eq!(
            (s.below_min_dist, s.beyond_max_dist, s.decimated),
            (1, 1, 0)
        );
        assert_eq!(f.points_in_laser.len(), 2);
        assert_eq!(f.points_in_laser.len() + s.total(), f.beams_total);
        let a: f64 = -1.0 + 1.0; // beam 10
        let p = f.points_in_laser[1];
        assert!((p - Vec3::new(3.0 * a.cos(), 3.0 * a.sin(), 0.0)).norm() < 1e-12);
        assert_eq!(f.no_return_directions.len(), 3);
        for d in &f.no_return_directions {
            assert!((d.norm() - 1.0).abs() < 1e-12 && d.z == 0.0);
        }
        let a2: f64 = -1.0 + 0.2;
        assert!((f.no_return_directions[0] - Vec3::new(a2.cos(), a2.sin(), 0.0)).norm() < 1e-12);
    }

    #[test]
    fn config_limits_are_open_interval() {
        let f = filter_scan(&scan(vec![0.25, 0.26, 7.99, 8.0]), &cfg(0.25, 8.0)).unwrap();
        assert_eq!(f.points_in_laser.len(), 2);
        assert_eq!(
            (f.skipped.below_min_dist, f.skipped.beyond_max_dist),
            (1, 1)
        );
    }

    #[test]
    fn decimation_keeps_every_nth() {
        let c = FilterConfig {
            beam_decimation: 3,
            ..Default::default()
        };
        let f = filter_scan(&scan(vec![1.0; 10]), &c).unwrap();
        assert_eq!((f.points_in_laser.len(), f.skipped.decimated), (4, 6));
        let a: f64 = -1.0 + 0.3;
        assert!((f.points_in_laser[1].y - a.sin()).abs() < 1e-12);
    }

    #[test]
    fn bad_header_is_rejected_and_empty_scan_is_fine() {
        let mut s = scan(vec![1.0]);
        s.angle_increment = f64::NAN;
        let c = FilterConfig::default();
        assert!(matches!(filter_scan(&s, &c), Err(Error::Rejected(_))));
        s = scan(vec![1.0]);
        s.range_max = 0.0;
        assert!(matches!(filter_scan(&s, &c), Err(Error::Rejected(_))));
        let f = filter_scan(&scan(vec![]), &c).unwrap();
        assert_eq!(f, FilteredScan::default());
    }

    #[test]
    fn validate_rejects_bad_limits() {
        assert!(FilterConfig::default().validate().is_ok());
        assert!(cfg(50.0, 30.0).validate().is_err());
        assert!(cfg(-0.1, 30.0).validate().is_err());
        assert!(cfg(0.1, f64::NAN).validate().is_err());
        let mut c = FilterConfig {
            beam_decimation: 0,
            ..Default::default()
        };
        assert!(c.validate().is_err());
        c = FilterConfig {
            laser_z_min_value: 1.0,
            laser_z_max_value: -1.0,
            ..Default::default()
        };
        assert!(c.validate().is_err());
    }

    #[test]
    fn config_uses_hector_names_in_toml() {
        let c: FilterConfig =
            toml::from_str("laser_min_dist = 0.1\nlaser_z_max_value = 0.5").unwrap();
        assert_eq!((c.laser_min_dist, c.laser_z_max_value), (0.1, 0.5));
        assert_eq!(c.laser_max_dist, 30.0);
        assert!(toml::from_str::<FilterConfig>("laser_min = 0.1").is_err());
    }
}
