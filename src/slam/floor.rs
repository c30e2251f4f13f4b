//! Steps of the surface under a downward range sensor: flying over a crate, a desk or a stair
//! the range drops (or rises) by the object's height within one scan while the vehicle's
//! height does not. A change between consecutive scans that departs from the climb the
//! vehicle was flying by more than it can change within a scan is taken as such a step and
//! added to the floor height under the vehicle, so that
//! z = (r·cos φ·cos θ + offset) + floor stays continuous (docs/design.md §3.3, eq. (6) reads z
//! over flat ground; the steps: §12, eqs. (32)–(34)).
//!
//! Entry points: [`FloorTrack`], [`FloorTrack::height`].

use crate::config::AltitudeConfig;

/// The floor height under the vehicle (m above the map's z = 0), the climb rate and the last
/// reading they were derived from.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct FloorTrack {
    /// Stamp (s) and height over the surface below (m) of the last downward-range reading.
    last: Option<(f64, f64)>,
    /// Height of the surface below above the floor the map starts on (m).
    floor: f64,
    /// Estimated dz/dt (m/s), bounded by `max_climb_rate`.
    climb: f64,
}

impl FloorTrack {
    /// z (m) for a reading at `stamp` (s) of height `over_surface` (m) above the surface
    /// below, and the track after it. A reading whose z departs from the expected one by more
    /// than the allowance (eqs. (32)–(33)) is a step (eq. (34)) of the surface: z follows the expected
    /// height across it. A threshold of 0 turns the tracking off.
    pub(crate) fn height(&self, stamp: f64, over_surface: f64, c: &AltitudeConfig) -> (f64, Self) {
        let mut next = Self {
            last: Some((stamp, over_surface)),
            ..*self
        };
        let Some((t0, h0)) = self.last.filter(|_| c.floor_step_threshold > 0.0) else {
            return (over_surface + self.floor, next);
        };
        let dt = (stamp - t0).max(0.0);
        let z0 = h0 + self.floor;
        let (expected, allowed) = if c.climb_prediction {
            let allowed = c.max_climb_acceleration * dt * dt;
            (z0 + self.climb * dt, c.floor_step_threshold + allowed)
        } else {
            (z0, c.floor_step_threshold + c.max_climb_rate * dt)
        };
        let raw = over_surface + self.floor;
        if (raw - expected).abs() > allowed {
            next.floor += expected - raw;
        }
        let z = over_surface + next.floor;
        if c.climb_prediction && dt > 0.0 {
            let rate = 0.5 * (self.climb + (z - z0) / dt);
            next.climb = rate.clamp(-c.max_climb_rate, c.max_climb_rate);
        }
        (z, next)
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
        // 0.5 m/s climb at 10 Hz: 5 cm per scan, as the climb rate predicts.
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

    #[test]
    fn stair_risers_during_a_climb_are_steps() {
        // Climbing at 0.5 m/s over a stair whose 0.2 m risers pass under the sensor every
        // 0.8 s: the range grows by the climb and drops by each riser.
        let readings: Vec<(f64, f64)> = (0..40)
            .map(|k| {
                let t = k as f64 * 0.1;
                let risers = (t / 0.8).floor().min(4.0);
                (t, 1.0 + 0.5 * t - 0.2 * risers)
            })
            .collect();
        let z = run(&readings, &AltitudeConfig::default());
        for ((t, _), z) in readings.iter().zip(&z) {
            assert!((z - (1.0 + 0.5 * t)).abs() < 0.03, "t {t}: z {z}");
        }
        // The rule without the climb prediction takes every riser for a descent.
        let old = AltitudeConfig {
            climb_prediction: false,
            floor_step_threshold: 0.2,
            ..AltitudeConfig::default()
        };
        let z_old = run(&readings, &old);
        assert!((z_old[39] - (1.0 + 0.5 * 3.9)).abs() > 0.7, "{}", z_old[39]);
    }
}
