//! The attitude and altitude of one scan from sorted readings, with the fallback for a scan
//! just outside the readings' span (docs/design.md §17.2): fitted or interpolated at the scan's
//! stamp, else the nearest reading within a tolerance, else none (the scan cannot be used).
//! `octoslam run` applies these to whole streams and [`super::SensorSync`] to its buffers, so
//! the offline replay and the ROS node give every scan the same inputs.
//!
//! Entry points: [`attitude_for_scan`], [`altitude_for_scan`].

use super::attitude_fit::attitude_fit_at;
use super::interpolate::{altitude_at, nearest};
use crate::scan::{Altitude, Attitude};

/// The attitude at `t`: [`attitude_fit_at`] with `half_window` (s; 0 = interpolation only), or
/// the nearest reading within `tolerance_s` (s) as it was measured (its own stamp); `None` when
/// there is neither.
pub fn attitude_for_scan(
    samples: &[Attitude],
    t: f64,
    half_window: f64,
    tolerance_s: f64,
) -> Option<Attitude> {
    attitude_fit_at(samples, t, half_window).or_else(|| nearest(samples, t, tolerance_s).copied())
}

/// The altitude at `t`: [`altitude_at`], or the nearest reading within `tolerance_s` (s) as it
/// was measured; `None` when there is neither.
pub fn altitude_for_scan(samples: &[Altitude], t: f64, tolerance_s: f64) -> Option<Altitude> {
    altitude_at(samples, t).or_else(|| nearest(samples, t, tolerance_s).copied())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scan::AltitudeKind;

    #[test]
    fn inside_the_span_interpolated_outside_the_nearest_within_the_tolerance() {
        let a = |stamp, roll| Attitude {
            stamp,
            roll,
            ..Default::default()
        };
        let s = [a(1.0, 0.1), a(2.0, 0.3)];
        let mid = attitude_for_scan(&s, 1.5, 0.1, 0.1).unwrap();
        assert!((mid.roll - 0.2).abs() < 1e-12 && mid.stamp == 1.5);
        assert_eq!(attitude_for_scan(&s, 2.05, 0.1, 0.1), Some(s[1]));
        assert_eq!(attitude_for_scan(&s, 0.95, 0.1, 0.1), Some(s[0]));
        assert!(attitude_for_scan(&s, 2.2, 0.1, 0.1).is_none());
        let h = |stamp, value| Altitude {
            stamp,
            value,
            kind: AltitudeKind::DownwardRange,
        };
        let r = [h(1.0, 1.0), h(2.0, 2.0)];
        assert!((altitude_for_scan(&r, 1.25, 0.1).unwrap().value - 1.25).abs() < 1e-12);
        assert_eq!(altitude_for_scan(&r, 2.09, 0.1), Some(r[1]));
        assert!(altitude_for_scan(&r, 2.11, 0.1).is_none());
    }
}
