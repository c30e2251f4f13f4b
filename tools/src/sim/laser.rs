//! 2D laser scanner models (docs/design.md §15.1): Hokuyo URG-04LX and UTM-30LX, or a custom one.
//! Each beam is an exact ray cast into the world; the range gets Gaussian noise of the model's
//! σ(r); beams without a return within `range_max` read `+inf` (REP 117), returns closer than
//! `range_min` read `−inf`; a few beams drop out (`+inf`), more at grazing incidence.
//!
//! Entry points: [`SensorModel`], [`LaserModel`] ([`LaserModel::scan`]), [`RangeNoise`].

use super::geometry::Ray;
use super::World;
use octoslam::math::{Iso3, Vec3};
use octoslam::scan::LaserScan;
use octoslam::{Error, Result};
use rand::Rng;
use rand_distr::StandardNormal;

/// Standard deviation of the range noise as a function of the true range r (m):
/// `near_sigma` for `r ≤ near_limit`, else `far_sigma + far_fraction · r`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RangeNoise {
    /// Range up to which `near_sigma` applies (m).
    pub near_limit: f64,
    /// σ at short range (m).
    pub near_sigma: f64,
    /// Constant part of σ beyond `near_limit` (m).
    pub far_sigma: f64,
    /// Part of σ proportional to the range beyond `near_limit`.
    pub far_fraction: f64,
}

impl RangeNoise {
    /// σ (m) at true range `r` (m).
    pub fn sigma(&self, r: f64) -> f64 {
        if r <= self.near_limit {
            self.near_sigma
        } else {
            self.far_sigma + self.far_fraction * r
        }
    }
}

/// A planar scanner: `beams` beams evenly over `fov` centred on the laser x axis.
#[derive(Debug, Clone, PartialEq)]
pub struct LaserModel {
    /// Field of view (rad).
    pub fov: f64,
    /// Number of beams (≥ 2), first at `−fov/2`, last at `+fov/2`.
    pub beams: usize,
    /// Smallest valid range (m).
    pub range_min: f64,
    /// Largest valid range (m).
    pub range_max: f64,
    /// Scans per second (Hz).
    pub rate_hz: f64,
    /// Range noise.
    pub noise: RangeNoise,
    /// Probability that any beam drops out (reads `+inf`).
    pub dropout_probability: f64,
    /// Incidence angle from the surface normal beyond which beams drop out more often (rad).
    pub grazing_angle: f64,
    /// Extra dropout probability beyond `grazing_angle`.
    pub grazing_dropout_probability: f64,
}

impl LaserModel {
    /// The same geometry with exact ranges: no range noise, no random or grazing dropouts
    /// (beams past the range or hitting nothing still return none).
    pub fn without_noise(mut self) -> LaserModel {
        self.noise = RangeNoise {
            near_limit: 0.0,
            near_sigma: 0.0,
            far_sigma: 0.0,
            far_fraction: 0.0,
        };
        self.dropout_probability = 0.0;
        self.grazing_dropout_probability = 0.0;
        self
    }

    /// Hokuyo URG-04LX: 240°, 683 beams (0.352°), 0.02–5.6 m, 10 Hz, σ = 1 cm below 1 m and
    /// 1 % of the range beyond.
    pub fn urg_04lx() -> LaserModel {
        LaserModel {
            fov: 240f64.to_radians(),
            beams: 683,
            range_min: 0.02,
            range_max: 5.6,
            rate_hz: 10.0,
            noise: RangeNoise {
                near_limit: 1.0,
                near_sigma: 0.01,
                far_sigma: 0.0,
                far_fraction: 0.01,
            },
            dropout_probability: 0.002,
            grazing_angle: 80f64.to_radians(),
            grazing_dropout_probability: 0.3,
        }
    }

    /// Hokuyo UTM-30LX: 270°, 1081 beams (0.25°), 0.1–30 m, 40 Hz, σ = 3 cm up to 10 m and 5 cm
    /// beyond.
    pub fn utm_30lx() -> LaserModel {
        LaserModel {
            fov: 270f64.to_radians(),
            beams: 1081,
            range_min: 0.1,
            range_max: 30.0,
            rate_hz: 40.0,
            noise: RangeNoise {
                near_limit: 10.0,
                near_sigma: 0.03,
                far_sigma: 0.05,
                far_fraction: 0.0,
            },
            ..LaserModel::urg_04lx()
        }
    }

    /// Angle of the first beam (rad).
    pub fn angle_min(&self) -> f64 {
        -self.fov / 2.0
    }

    /// Angle between beams (rad).
    pub fn angle_increment(&self) -> f64 {
        self.fov / (self.beams - 1) as f64
    }

    /// Checks ranges, counts and probabilities.
    ///
    /// # Errors
    /// [`Error::Config`] naming the bad field.
    pub fn validate(&self) -> Result<()> {
        let n = &self.noise;
        let ok = self.fov > 0.0
            && self.fov <= std::f64::consts::TAU
            && (2..=100_000).contains(&self.beams)
            && self.range_min >= 0.0
            && self.range_min < self.range_max
            && self.range_max.is_finite()
            && self.rate_hz > 0.0
            && self.rate_hz <= 10_000.0
            && [n.near_limit, n.near_sigma, n.far_sigma, n.far_fraction]
                .iter()
                .all(|v| (0.0..1e3).contains(v))
            && (0.0..=1.0).contains(&self.dropout_probability)
            && (0.0..=1.0).contains(&self.grazing_dropout_probability)
            && (0.0..=std::f64::consts::FRAC_PI_2).contains(&self.grazing_angle);
        if ok {
            Ok(())
        } else {
            Err(Error::Config(format!("invalid laser model: {self:?}")))
        }
    }

    /// One scan from the laser pose `map_from_laser`, stamped `stamp` (s). All beams are taken
    /// at that pose (no motion during the sweep).
    pub fn scan(
        &self,
        world: &World,
        map_from_laser: &Iso3,
        stamp: f64,
        rng: &mut impl Rng,
    ) -> LaserScan {
        let origin = map_from_laser.translation.vector;
        let ranges = (0..self.beams)
            .map(|i| {
                let a = self.angle_min() + i as f64 * self.angle_increment();
                let dir = map_from_laser.rotation * Vec3::new(a.cos(), a.sin(), 0.0);
                self.beam(world, &Ray { origin, dir }, rng) as f32
            })
            .collect();
        LaserScan {
            stamp,
            angle_min: self.angle_min(),
            angle_increment: self.angle_increment(),
            range_min: self.range_min,
            range_max: self.range_max,
            ranges,
            intensities: Vec::new(),
        }
    }

    /// One measured range (m) or ±inf.
    fn beam(&self, world: &World, ray: &Ray, rng: &mut impl Rng) -> f64 {
        let noise: f64 = rng.sample(StandardNormal);
        let drop: f64 = rng.random();
        let Some(hit) = world.cast(ray, self.range_max) else {
            return f64::INFINITY;
        };
        let grazing = hit.normal.dot(&ray.dir).abs() < self.grazing_angle.cos();
        let p_drop = self.dropout_probability
            + if grazing {
                self.grazing_dropout_probability
            } else {
                0.0
            };
        if drop < p_drop {
            return f64::INFINITY;
        }
        let r = hit.t + self.noise.sigma(hit.t) * noise;
        if r < self.range_min {
            f64::NEG_INFINITY
        } else if r > self.range_max {
            f64::INFINITY
        } else {
            r
        }
    }
}

/// The laser of a simulated flight.
#[derive(Debug, Clone, PartialEq, Default)]
pub enum SensorModel {
    /// [`LaserModel::urg_04lx`] (the paper's UAV).
    #[default]
    Urg04lx,
    /// [`LaserModel::utm_30lx`].
    Utm30lx,
    /// Any other model.
    Custom(LaserModel),
}

impl SensorModel {
    /// The model's parameters.
    pub fn model(&self) -> LaserModel {
        match self {
            SensorModel::Urg04lx => LaserModel::urg_04lx(),
            SensorModel::Utm30lx => LaserModel::utm_30lx(),
            SensorModel::Custom(m) => m.clone(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use octoslam::math::iso3_from_xyz_rpy;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    #[test]
    fn models_match_the_spec_table() {
        let urg = LaserModel::urg_04lx();
        assert_eq!(urg.beams, 683);
        assert!((urg.angle_increment().to_degrees() - 0.352).abs() < 1e-3);
        assert!(
            (urg.noise.sigma(0.5) - 0.01).abs() < 1e-12
                && (urg.noise.sigma(4.0) - 0.04).abs() < 1e-12
        );
        let utm = SensorModel::Utm30lx.model();
        assert_eq!(utm.beams, 1081);
        assert!((utm.angle_increment().to_degrees() - 0.25).abs() < 1e-12);
        assert!((utm.angle_min().to_degrees() + 135.0).abs() < 1e-12);
        assert!(
            (utm.noise.sigma(9.0) - 0.03).abs() < 1e-12
                && (utm.noise.sigma(12.0) - 0.05).abs() < 1e-12
        );
        assert!(urg.validate().is_ok() && utm.validate().is_ok());
        assert!(LaserModel { beams: 1, ..urg }.validate().is_err());
    }

    #[test]
    fn tilted_wall_seen_at_two_altitudes() {
        let w = World::by_name("tilted_wall").unwrap();
        let m = LaserModel::utm_30lx().without_noise();
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let centre = (m.beams - 1) / 2; // the beam along the laser x axis
        let range_at = |z: f64, rng: &mut ChaCha8Rng| {
            let pose = iso3_from_xyz_rpy(5.0, 4.0, z, 0.0, 0.0, 0.0);
            m.scan(&w, &pose, 0.0, rng).ranges[centre] as f64
        };
        let (low, high) = (range_at(0.8, &mut rng), range_at(2.2, &mut rng));
        let tan = 25f64.to_radians().tan();
        assert!((low - (5.0 - 0.8 * tan)).abs() < 1e-5 && (high - (5.0 - 2.2 * tan)).abs() < 1e-5);
        assert!(low - high > 0.6, "the east wall overhangs: {low} vs {high}");
    }

    #[test]
    fn no_return_too_close_and_noise() {
        let w = World::by_name("corridor").unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(2);
        // Looking down the corridor through the end window: +inf; sideways the walls.
        let m = LaserModel::utm_30lx().without_noise();
        let s = m.scan(
            &w,
            &iso3_from_xyz_rpy(2.0, 0.0, 1.7, 0.0, 0.0, 0.0),
            0.0,
            &mut rng,
        );
        assert_eq!(s.ranges[540], f32::INFINITY);
        assert!((s.ranges[540 + 360] - 1.3).abs() < 1e-5, "left wall at 90°");
        let near = LaserModel {
            range_min: 2.0,
            ..m.clone()
        };
        let s = near.scan(
            &w,
            &iso3_from_xyz_rpy(2.0, 0.0, 1.7, 0.0, 0.0, 0.0),
            0.0,
            &mut rng,
        );
        assert_eq!(s.ranges[540 + 360], f32::NEG_INFINITY);
        // Noise: σ = 3 cm on a wall 1.3 m away.
        let m = LaserModel {
            dropout_probability: 0.0,
            grazing_dropout_probability: 0.0,
            ..LaserModel::utm_30lx()
        };
        let ray = Ray {
            origin: Vec3::new(14.7, 0.0, 1.0),
            dir: Vec3::y(),
        };
        let err: Vec<f64> = (0..400).map(|_| m.beam(&w, &ray, &mut rng) - 1.3).collect();
        let mean = err.iter().sum::<f64>() / 400.0;
        let sd = (err.iter().map(|e| (e - mean).powi(2)).sum::<f64>() / 399.0).sqrt();
        assert!(
            mean.abs() < 0.006 && (sd - 0.03).abs() < 0.005,
            "mean {mean} sd {sd}"
        );
    }

    #[test]
    fn dropouts_are_rare_and_infinite() {
        let w = World::by_name("office").unwrap();
        let m = LaserModel {
            dropout_probability: 0.05,
            ..LaserModel::urg_04lx().without_noise()
        };
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let pose = iso3_from_xyz_rpy(7.0, 6.0, 1.0, 0.0, 0.0, 0.3);
        let clean = LaserModel::urg_04lx()
            .without_noise()
            .scan(&w, &pose, 0.0, &mut rng);
        let dropped = m.scan(&w, &pose, 0.0, &mut rng);
        let lost = clean
            .ranges
            .iter()
            .zip(&dropped.ranges)
            .filter(|(a, b)| a.is_finite() && b.is_infinite())
            .count();
        let finite = clean.ranges.iter().filter(|r| r.is_finite()).count();
        assert!(
            lost > 0 && (lost as f64) < 0.1 * finite as f64,
            "{lost} of {finite}"
        );
    }
}
