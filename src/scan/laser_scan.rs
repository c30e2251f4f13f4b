//! One 2D laser scan, as `sensor_msgs/LaserScan` carries it.

/// A planar laser scan in the laser frame: beam `i` points at angle
/// `angle_min + i * angle_increment` (rad) about the laser's z axis and measured `ranges[i]` (m).
///
/// Ranges follow REP 117: `+inf` = no return within `range_max`, `-inf` = too close, NaN =
/// invalid; older drivers report values outside `[range_min, range_max]` instead.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct LaserScan {
    /// Acquisition time of the first beam (s).
    pub stamp: f64,
    /// Angle of the first beam (rad).
    pub angle_min: f64,
    /// Angle between consecutive beams (rad).
    pub angle_increment: f64,
    /// Smallest valid range (m).
    pub range_min: f64,
    /// Largest valid range (m).
    pub range_max: f64,
    /// Measured ranges (m), one per beam.
    pub ranges: Vec<f32>,
    /// Optional intensities, empty or one per beam.
    pub intensities: Vec<f32>,
}

impl LaserScan {
    /// Angle of beam `i` in the laser frame (rad).
    pub fn beam_angle(&self, i: usize) -> f64 {
        self.angle_min + i as f64 * self.angle_increment
    }
}
