//! Where a flight's beams ended: every valid range of every scan placed at the scan's true
//! pose, the points a map of the flight can at best contain.
//!
//! Entry point: [`Flight::beam_endpoints`].

use super::Flight;
use octoslam::math::Vec3;

impl Flight {
    /// The endpoint of every beam with a finite range in `[range_min, range_max]`, in the map
    /// frame, placed with the true `map_from_base` of its scan and the laser mounting: the
    /// measured (noisy) range along the beam, from the laser origin (m).
    pub fn beam_endpoints(&self) -> Vec<Vec3> {
        let mut out = Vec::new();
        for (scan, (_, map_from_base)) in self.scans.iter().zip(&self.ground_truth) {
            let map_from_laser = map_from_base * self.base_from_laser;
            for (i, &r) in scan.ranges.iter().enumerate() {
                let r = f64::from(r);
                if !(r.is_finite() && r >= scan.range_min && r <= scan.range_max) {
                    continue;
                }
                let a = scan.beam_angle(i);
                let local = Vec3::new(r * a.cos(), r * a.sin(), 0.0);
                out.push((map_from_laser * nalgebra::Point3::from(local)).coords);
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use crate::sim::{simulate, SensorModel, SimConfig, World};

    #[test]
    fn endpoints_lie_on_the_true_surface() {
        let config = SimConfig {
            world: "tilted_wall".into(),
            seed: 3,
            sensor: SensorModel::Utm30lx,
            duration_s: 0.5,
            ..Default::default()
        };
        let flight = simulate(&config).unwrap();
        let world = World::by_name("tilted_wall").unwrap();
        let points = flight.beam_endpoints();
        assert!(points.len() > 20 * 900, "{}", points.len());
        // Range noise σ = 3 cm: nearly all within 4 σ of a surface.
        let near = points
            .iter()
            .filter(|p| world.distance_to_surface(p) < 0.12)
            .count();
        assert!(near as f64 > 0.999 * points.len() as f64, "{near}");
    }
}
