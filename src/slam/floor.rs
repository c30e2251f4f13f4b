//! Steps of the surface under a downward range sensor: flying over a crate, a desk or a stair
//! the range drops (or rises) by the object's height within one scan while the vehicle's
//! height does not. A change between consecutive scans faster than the vehicle can climb is
//! taken as such a step and added to the floor height under the vehicle, so that
//! z = (r·cos φ·cos θ + offset) + floor stays continuous (docs/design.md §3.3, eq. (6) reads z
//! over flat ground; the steps: §12, eqs. (32)–(33)).
//!
//! Entry points: [`FloorTrack`], [`FloorTrack::height`].

use crate::config::AltitudeConfig;

/// The floor height under the vehicle (m above the map's z = 0) and the last reading it was
/// derived from.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct FloorTrack {
    /// Stamp (s) and height over the surface below (m) of the last downward-range reading.
    last: Option<(f64, f64)>,
    /// Height of the surface below above the floor the map starts on (m).
    floor: f64,
}

impl FloorTrack {
    /// z (m) for a reading at `stamp` (s) of height `over_surface` (m) above the surface
    /// below, and the track after it. A step larger than
    /// `floor_step_threshold + max_climb_rate·Δt` since the last reading is taken as the
    /// surface's (z held across it); a threshold of 0 turns the tracking off.
    pub(crate) fn height(&self, stamp: f64, over_surface: f64, c: &AltitudeConfig) -> (f64, Self) {
        let mut floor = self.floor;
        if let (Some((t0, h0)), true) = (self.last, c.floor_step_threshold > 0.0) {
            let allowed = c.floor_step_threshold + c.max_climb_rate * (stamp - t0).max(0.0);
            if (over_surface - h0).abs() > allowed {
                floor += h0 - over_surface;
            }
        }
        let next = Self {
            last: Some((stamp, over_surface)),
            floor,
        };
        (over_surface + floor, next)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(readings: &[(f64, f64)], c: &AltitudeConfig) -> Vec<f64> {
        let mut track = FloorTrack::default();
        readings
            .iter()
            .map(|&(t, h)| {
                let (z, next) = track.height(t, h, c);
                track = next;
                z
            })
            .collect()
    }

    #[test]
    fn a_crate_below_does_not_move_the_vehicle() {
        // Level at 1.5 m; a 0.8 m crate passes under the sensor for three scans.
        let readings = [
            (0.0, 1.5),
            (0.1, 1.5),
            (0.2, 0.7),
            (0.3, 0.7),
            (0.4, 0.7),
            (0.5, 1.5),
        ];
        let z = run(&readings, &AltitudeConfig::default());
        assert!(z.iter().all(|&z| (z - 1.5).abs() < 1e-12), "{z:?}");
    }

    #[test]
    fn climbs_within_the_rate_pass_through_and_off_means_off() {
        // 0.5 m/s climb at 10 Hz: 5 cm per scan, well within 0.2 + 1.0·0.1 m.
        let readings: Vec<(f64, f64)> = (0..20)
            .map(|k| (k as f64 * 0.1, 1.0 + 0.05 * k as f64))
            .collect();
        let z = run(&readings, &AltitudeConfig::default());
        for ((_, h), z) in readings.iter().zip(&z) {
            assert!((h - z).abs() < 1e-12);
        }
        let off = AltitudeConfig {
            floor_step_threshold: 0.0,
            ..AltitudeConfig::default()
        };
        let steps = [(0.0, 1.5), (0.1, 0.7)];
        assert_eq!(run(&steps, &off), vec![1.5, 0.7]);
        // A long gap between scans allows a larger change.
        assert_eq!(
            run(&[(0.0, 1.5), (1.0, 0.7)], &AltitudeConfig::default()),
            vec![1.5, 0.7]
        );
    }
}
