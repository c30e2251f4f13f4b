//! Ultrasonic altitude sensor (PING class, docs/design.md §15.1): the range along the tilted body
//! −z axis from the sensor to the first surface below, 0.02–3 m, σ = 1 cm, 20 Hz. Over flat
//! ground it reads z / (cos roll · cos pitch). No echo within range reads `+inf` (REP 117, as
//! `sensor_msgs/Range` does); an echo closer than the minimum reads `−inf`.
//!
//! Entry points: [`AltimeterModel`], [`AltimeterModel::measure`], [`AltimeterModel::simulate`].

use super::geometry::Ray;
use super::{Trajectory, World};
use octoslam::math::{Iso3, Vec3};
use octoslam::scan::{Altitude, AltitudeKind};
use octoslam::{Error, Result};
use rand::Rng;
use rand_distr::StandardNormal;

/// Parameters of the simulated altimeter.
#[derive(Debug, Clone, PartialEq)]
pub struct AltimeterModel {
    /// Output rate (Hz).
    pub rate_hz: f64,
    /// Smallest range (m).
    pub range_min: f64,
    /// Largest range (m).
    pub range_max: f64,
    /// Range noise (m).
    pub sigma: f64,
    /// Sensor position in the base frame (m); it looks along the base −z axis.
    pub position_in_base: Vec3,
}

impl Default for AltimeterModel {
    fn default() -> Self {
        AltimeterModel {
            rate_hz: 20.0,
            range_min: 0.02,
            range_max: 3.0,
            sigma: 0.01,
            position_in_base: Vec3::zeros(),
        }
    }
}

impl AltimeterModel {
    /// Checks rate, range limits and noise.
    ///
    /// # Errors
    /// [`Error::Config`] naming the bad field.
    pub fn validate(&self) -> Result<()> {
        let ok = self.rate_hz > 0.0
            && self.rate_hz <= 10_000.0
            && self.range_min >= 0.0
            && self.range_min < self.range_max
            && self.range_max.is_finite()
            && (0.0..1.0).contains(&self.sigma)
            && self.position_in_base.iter().all(|v| v.is_finite());
        if ok {
            Ok(())
        } else {
            Err(Error::Config(format!("invalid altimeter model: {self:?}")))
        }
    }

    /// One reading at pose `map_from_base`, stamped `stamp` (s).
    pub fn measure(
        &self,
        world: &World,
        map_from_base: &Iso3,
        stamp: f64,
        rng: &mut impl Rng,
    ) -> Altitude {
        let origin = map_from_base * nalgebra::Point3::from(self.position_in_base);
        let ray = Ray {
            origin: origin.coords,
            dir: map_from_base.rotation * -Vec3::z(),
        };
        let noise: f64 = rng.sample(StandardNormal);
        let value = match world.cast(&ray, self.range_max) {
            None => f64::INFINITY,
            Some(hit) => {
                let r = hit.t + self.sigma * noise;
                if r < self.range_min {
                    f64::NEG_INFINITY
                } else {
                    r.min(self.range_max)
                }
            }
        };
        Altitude {
            stamp,
            value,
            kind: AltitudeKind::DownwardRange,
        }
    }

    /// Readings at `t0 + k / rate_hz` for every such time below `t_end` (s).
    pub fn simulate(
        &self,
        world: &World,
        trajectory: &Trajectory,
        t0: f64,
        t_end: f64,
        rng: &mut impl Rng,
    ) -> Vec<Altitude> {
        let count = ((t_end - t0) * self.rate_hz).ceil().max(0.0) as usize;
        (0..count)
            .map(|k| {
                let t = t0 + k as f64 / self.rate_hz;
                self.measure(world, &trajectory.map_from_base(t), t, rng)
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use octoslam::math::iso3_from_xyz_rpy;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    #[test]
    fn reads_z_over_cos_tilt_over_flat_floor() {
        let world = World::by_name("warehouse").unwrap();
        let alt = AltimeterModel::default();
        let mut rng = ChaCha8Rng::seed_from_u64(6);
        for (z, roll, pitch) in [
            (1.2, 0.0, 0.0),
            (1.2, 10f64.to_radians(), -5f64.to_radians()),
            (2.4, -0.2, 0.25),
        ] {
            let pose = iso3_from_xyz_rpy(2.0, 6.5, z, roll, pitch, 0.7);
            let expect = z / (roll.cos() * pitch.cos());
            let mean = (0..100)
                .map(|_| alt.measure(&world, &pose, 0.0, &mut rng).value)
                .sum::<f64>()
                / 100.0;
            assert!((mean - expect).abs() < 0.004, "z {z}: {mean} vs {expect}");
        }
    }

    #[test]
    fn out_of_range_and_obstacles_below() {
        let world = World::by_name("warehouse").unwrap();
        let alt = AltimeterModel::default();
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        // Above a 1.3 m pallet stack at 2 m: reads 0.7 m.
        let r = alt.measure(
            &world,
            &iso3_from_xyz_rpy(5.6, 0.8, 2.0, 0.0, 0.0, 0.0),
            1.0,
            &mut rng,
        );
        assert!(
            (r.value - 0.7).abs() < 0.05 && r.kind == AltitudeKind::DownwardRange && r.stamp == 1.0
        );
        // 3.5 m up: beyond range.
        let r = alt.measure(
            &world,
            &iso3_from_xyz_rpy(2.0, 6.5, 3.5, 0.0, 0.0, 0.0),
            0.0,
            &mut rng,
        );
        assert_eq!(r.value, f64::INFINITY);
        assert!(AltimeterModel {
            range_min: 5.0,
            ..alt
        }
        .validate()
        .is_err());
    }
}
