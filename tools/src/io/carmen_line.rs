//! Parsing of single CARMEN log lines (`FLASER`, `ROBOTLASER1`, `RAWLASER1`, `ODOM`, `PARAM`)
//! into plain records; `carmen` assembles them into a log.
//!
//! Entry points: [`parse_line`] → [`Line`].

use octoslam::math::Iso2;
use octoslam::scan::LaserScan;
use octoslam::{Error, Result};
use std::f64::consts::PI;

/// One laser line.
#[derive(Debug, Clone)]
pub(crate) struct LaserLine {
    /// The scan; `range_max` is the line's own max range (`None` for FLASER).
    pub scan: LaserScan,
    /// `max_range` field of ROBOTLASER1 / RAWLASER1.
    pub max_range: Option<f64>,
    /// Pose field (FLASER `x y theta`, ROBOTLASER1 `laser_x laser_y laser_theta`).
    pub pose: Option<Iso2>,
    /// Odometry field (FLASER `odom_*`, ROBOTLASER1 `robot_*`).
    pub odom: Option<Iso2>,
}

/// One parsed line.
#[derive(Debug, Clone)]
pub(crate) enum Line {
    /// A laser scan.
    Laser(LaserLine),
    /// `ODOM x y theta …`: the robot's odometry pose and the ipc timestamp.
    Odom { stamp: f64, odom_from_base: Iso2 },
    /// `PARAM name value …`.
    Param { name: String, value: String },
    /// Comments, empty lines and message types octoslam does not use.
    Other,
}

/// Whitespace-separated fields of one line with typed, error-reporting access.
struct Fields<'a> {
    it: std::str::SplitWhitespace<'a>,
    left: usize,
}

impl<'a> Fields<'a> {
    fn new(text: &'a str) -> Self {
        Fields {
            it: text.split_whitespace(),
            left: text.split_whitespace().count(),
        }
    }
    fn word(&mut self, what: &str) -> Result<&'a str> {
        self.left = self.left.saturating_sub(1);
        self.it
            .next()
            .ok_or_else(|| Error::format(format!("missing field {what}")))
    }
    fn f64(&mut self, what: &str) -> Result<f64> {
        let w = self.word(what)?;
        w.parse()
            .map_err(|_| Error::format(format!("{what}: not a number: {w:?}")))
    }
    fn count(&mut self, what: &str) -> Result<usize> {
        let w = self.word(what)?;
        let n: usize = w
            .parse()
            .map_err(|_| Error::format(format!("{what}: bad count {w:?}")))?;
        if n > self.left {
            return Err(Error::format(format!(
                "{what} = {n} but only {} fields follow",
                self.left
            )));
        }
        Ok(n)
    }
    fn f32s(&mut self, n: usize, what: &str) -> Result<Vec<f32>> {
        (0..n).map(|_| self.f64(what).map(|v| v as f32)).collect()
    }
    fn pose(&mut self, what: &str) -> Result<Iso2> {
        let (x, y, theta) = (self.f64(what)?, self.f64(what)?, self.f64(what)?);
        if !(x.is_finite() && y.is_finite() && theta.is_finite()) {
            return Err(Error::format(format!("{what}: non-finite pose")));
        }
        Ok(Iso2::new(nalgebra::Vector2::new(x, y), theta))
    }
}

/// Parses one line; unknown message types become [`Line::Other`].
///
/// # Errors
/// [`Error::Format`] when a known message is truncated or holds a non-number.
pub(crate) fn parse_line(text: &str) -> Result<Line> {
    let mut f = Fields::new(text);
    let Ok(kind) = f.word("type") else {
        return Ok(Line::Other);
    };
    match kind {
        "FLASER" => flaser(&mut f),
        "ROBOTLASER1" => robotlaser1(&mut f, true),
        "RAWLASER1" => robotlaser1(&mut f, false),
        "ODOM" => {
            let odom_from_base = f.pose("ODOM pose")?;
            for what in ["tv", "rv", "accel"] {
                f.f64(what)?;
            }
            Ok(Line::Odom {
                stamp: f.f64("ipc_timestamp")?,
                odom_from_base,
            })
        }
        "PARAM" => Ok(Line::Param {
            name: f.word("name")?.into(),
            value: f.word("value")?.into(),
        }),
        _ => Ok(Line::Other),
    }
}

/// `FLASER n r1 … rn x y theta odom_x odom_y odom_theta ipc_ts host logger_ts`: beams span 180°
/// from −90°; an odd count includes both ends (181, 361), an even one stops one step short.
fn flaser(f: &mut Fields<'_>) -> Result<Line> {
    let n = f.count("num_readings")?;
    let ranges = f.f32s(n, "range")?;
    let pose = f.pose("laser pose")?;
    let odom = f.pose("odometry pose")?;
    let stamp = f.f64("ipc_timestamp")?;
    let angle_increment = match n {
        0 | 1 => 0.0,
        n if n % 2 == 1 => PI / (n - 1) as f64,
        n => PI / n as f64,
    };
    let scan = LaserScan {
        stamp,
        angle_min: -PI / 2.0,
        angle_increment,
        range_min: 0.0,
        range_max: f64::INFINITY,
        ranges,
        intensities: Vec::new(),
    };
    Ok(Line::Laser(LaserLine {
        scan,
        max_range: None,
        pose: Some(pose),
        odom: Some(odom),
    }))
}

/// `ROBOTLASER1 type start_angle fov res max_range accuracy remission_mode n r… n_rem rem…
/// laser_x laser_y laser_theta robot_x robot_y robot_theta tv rv fwd_safety side_safety
/// turn_axis ipc_ts host logger_ts`; `RAWLASER1` is the same without the poses and velocities.
fn robotlaser1(f: &mut Fields<'_>, with_poses: bool) -> Result<Line> {
    let (angle_min, angle_increment, max_range) = laser_config(f)?;
    let n = f.count("num_readings")?;
    let ranges = f.f32s(n, "range")?;
    let n_rem = f.count("num_remissions")?;
    let remissions = f.f32s(n_rem, "remission")?;
    let (mut pose, mut odom) = (None, None);
    if with_poses {
        pose = Some(f.pose("laser pose")?);
        odom = Some(f.pose("robot pose")?);
        for what in [
            "tv",
            "rv",
            "forward_safety_dist",
            "side_safety_dist",
            "turn_axis",
        ] {
            f.f64(what)?;
        }
    }
    let scan = LaserScan {
        stamp: f.f64("ipc_timestamp")?,
        angle_min,
        angle_increment,
        range_min: 0.0,
        range_max: max_range,
        intensities: if n_rem == n { remissions } else { Vec::new() },
        ranges,
    };
    Ok(Line::Laser(LaserLine {
        scan,
        max_range: Some(max_range),
        pose,
        odom,
    }))
}

/// `type start_angle fov res max_range accuracy remission_mode` → (start angle, resolution,
/// max range).
fn laser_config(f: &mut Fields<'_>) -> Result<(f64, f64, f64)> {
    f.word("laser_type")?;
    let angle_min = f.f64("start_angle")?;
    f.f64("fov")?;
    let angle_increment = f.f64("angular_resolution")?;
    let max_range = f.f64("max_range")?;
    f.f64("accuracy")?;
    f.word("remission_mode")?;
    if !(angle_min.is_finite() && angle_increment.is_finite()) {
        return Err(Error::format("non-finite start angle or resolution"));
    }
    Ok((angle_min, angle_increment, max_range))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn laser(text: &str) -> LaserLine {
        match parse_line(text).unwrap() {
            Line::Laser(l) => l,
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn flaser_geometry() {
        let l = laser("FLASER 4 1 2 3 4 0.5 0.25 0.1 0.4 0.2 0.05 12.5 host 12.6");
        assert_eq!(l.scan.ranges, vec![1.0, 2.0, 3.0, 4.0]);
        assert_eq!(l.scan.stamp, 12.5);
        assert!((l.scan.angle_increment - PI / 4.0).abs() < 1e-15);
        assert_eq!(l.pose.unwrap().translation.x, 0.5);
        assert!((l.odom.unwrap().rotation.angle() - 0.05).abs() < 1e-15);
        let odd = laser("FLASER 3 1 2 3 0 0 0 0 0 0 1 h 1");
        assert!((odd.scan.beam_angle(2) - PI / 2.0).abs() < 1e-15);
    }

    #[test]
    fn robotlaser1_and_rawlaser1() {
        let r = "ROBOTLASER1 0 -1.5 3.0 1.0 20 0.01 0 3 1 2 25 3 7 8 9 \
                 1 2 0.3 0.9 2 0.2 0 0 0 0 0 33.5 host 33.6";
        let l = laser(r);
        assert_eq!(
            (l.scan.angle_min, l.scan.angle_increment, l.max_range),
            (-1.5, 1.0, Some(20.0))
        );
        assert_eq!(l.scan.intensities, vec![7.0, 8.0, 9.0]);
        assert_eq!(l.pose.unwrap().translation.y, 2.0);
        assert_eq!(l.odom.unwrap().translation.x, 0.9);
        assert_eq!(l.scan.stamp, 33.5);
        let raw = laser("RAWLASER1 0 -1.5 3.0 1.0 20 0.01 0 2 1 2 0 4.5 host 4.6");
        assert!(raw.pose.is_none() && raw.scan.intensities.is_empty());
        assert_eq!(raw.scan.stamp, 4.5);
    }

    #[test]
    fn other_lines_and_errors() {
        for t in ["", "# comment", "NEFF 15", "SYNC x"] {
            assert!(matches!(parse_line(t).unwrap(), Line::Other));
        }
        assert!(matches!(
            parse_line("ODOM 1 2 0.5 0 0 0 3.25 h 3.25").unwrap(),
            Line::Odom { stamp, .. } if stamp == 3.25
        ));
        for bad in [
            "FLASER 999999999 1 2",
            "FLASER 2 1 2 0 0 0 0 0",
            "FLASER 1 x 0 0 0 0 0 0 1 h 1",
            "FLASER -3 1",
            "ODOM 1 2",
            "ODOM 1 nan 0 0 0 0 1 h 1",
            "ROBOTLASER1 0 -1.5 3.0 1.0 20 0.01 0 3 1 2",
        ] {
            assert!(matches!(parse_line(bad), Err(Error::Format(_))), "{bad}");
        }
    }
}
