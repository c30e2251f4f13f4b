//! IMU model (MinIMU-9 class, docs/design.md §15.1): roll and pitch with white noise (σ = 0.5°)
//! plus a slowly drifting bias (|bias| ≤ 1°, periods of minutes), and a yaw rate about the map z
//! axis with white noise (σ = 0.5°/s). No absolute yaw (no magnetometer).
//!
//! Entry points: [`ImuModel`], [`ImuModel::simulate`].

use super::Trajectory;
use octoslam::scan::Attitude;
use octoslam::{Error, Result};
use rand::Rng;
use rand_distr::StandardNormal;
use std::f64::consts::TAU;

/// Parameters of the simulated IMU.
#[derive(Debug, Clone, PartialEq)]
pub struct ImuModel {
    /// Output rate (Hz).
    pub rate_hz: f64,
    /// White noise of roll and pitch (rad).
    pub roll_pitch_sigma: f64,
    /// Largest absolute bias of roll and pitch (rad).
    pub bias_max: f64,
    /// Range of the periods of the bias drift (s).
    pub bias_period_s: (f64, f64),
    /// White noise of the yaw rate (rad/s).
    pub yaw_rate_sigma: f64,
    /// Constant yaw-rate bias (rad/s).
    pub yaw_rate_bias: f64,
}

impl Default for ImuModel {
    fn default() -> Self {
        ImuModel {
            rate_hz: 50.0,
            roll_pitch_sigma: 0.5f64.to_radians(),
            bias_max: 1f64.to_radians(),
            bias_period_s: (60.0, 300.0),
            yaw_rate_sigma: 0.5f64.to_radians(),
            yaw_rate_bias: 0.0,
        }
    }
}

/// A smooth bias bounded by `bias_max`: two sinusoids whose amplitudes sum to at most it.
#[derive(Debug, Clone, PartialEq)]
struct DriftingBias {
    terms: [(f64, f64, f64); 2],
}

impl DriftingBias {
    fn new(model: &ImuModel, rng: &mut impl Rng) -> DriftingBias {
        let share: f64 = rng.random_range(0.2..0.8);
        let total = model.bias_max * rng.random_range(0.5..=1.0);
        let (lo, hi) = model.bias_period_s;
        let mut term = |amp: f64| {
            (
                amp,
                TAU / rng.random_range(lo..=hi),
                TAU * rng.random::<f64>(),
            )
        };
        DriftingBias {
            terms: [term(total * share), term(total * (1.0 - share))],
        }
    }

    fn at(&self, t: f64) -> f64 {
        self.terms
            .iter()
            .map(|(a, w, p)| a * (w * t + p).sin())
            .sum()
    }
}

impl ImuModel {
    /// Checks rates, noise levels and the bias periods.
    ///
    /// # Errors
    /// [`Error::Config`] naming the bad field.
    pub fn validate(&self) -> Result<()> {
        let (lo, hi) = self.bias_period_s;
        let ok = self.rate_hz > 0.0
            && self.rate_hz <= 10_000.0
            && (0.0..1.0).contains(&self.roll_pitch_sigma)
            && (0.0..0.5).contains(&self.bias_max)
            && lo > 0.0
            && lo <= hi
            && hi.is_finite()
            && (0.0..10.0).contains(&self.yaw_rate_sigma)
            && self.yaw_rate_bias.is_finite();
        if ok {
            Ok(())
        } else {
            Err(Error::Config(format!("invalid IMU model: {self:?}")))
        }
    }

    /// Readings at `t0 + k / rate_hz` for every such time below `t_end` (s).
    pub fn simulate(
        &self,
        trajectory: &Trajectory,
        t0: f64,
        t_end: f64,
        rng: &mut impl Rng,
    ) -> Vec<Attitude> {
        let roll_bias = DriftingBias::new(self, rng);
        let pitch_bias = DriftingBias::new(self, rng);
        let count = ((t_end - t0) * self.rate_hz).ceil().max(0.0) as usize;
        (0..count)
            .map(|k| {
                let t = t0 + k as f64 / self.rate_hz;
                let s = trajectory.state(t);
                let mut noise = || rng.sample::<f64, _>(StandardNormal);
                Attitude {
                    stamp: t,
                    roll: s.roll + roll_bias.at(t) + self.roll_pitch_sigma * noise(),
                    pitch: s.pitch + pitch_bias.at(t) + self.roll_pitch_sigma * noise(),
                    yaw: None,
                    yaw_rate: Some(s.yaw_rate + self.yaw_rate_bias + self.yaw_rate_sigma * noise()),
                }
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::{TrajectoryConfig, World};
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    #[test]
    fn errors_have_the_modelled_size() {
        let world = World::by_name("office").unwrap();
        let traj = Trajectory::generate(&world, &TrajectoryConfig::default(), 4, 120.0).unwrap();
        let imu = ImuModel::default();
        let readings = imu.simulate(&traj, 0.01, 120.0, &mut ChaCha8Rng::seed_from_u64(4));
        assert_eq!(readings.len(), 6000);
        assert!((readings[1].stamp - 0.03).abs() < 1e-12);
        let mut roll_err = Vec::new();
        let mut rate_err = Vec::new();
        for a in &readings {
            let s = traj.state(a.stamp);
            roll_err.push(a.roll - s.roll);
            rate_err.push(a.yaw_rate.unwrap() - s.yaw_rate);
            assert!((a.pitch - s.pitch).abs() < 1f64.to_radians() + 5.0 * imu.roll_pitch_sigma);
            assert!(a.yaw.is_none());
        }
        let sd = |v: &[f64]| {
            let m = v.iter().sum::<f64>() / v.len() as f64;
            (v.iter().map(|e| (e - m).powi(2)).sum::<f64>() / v.len() as f64).sqrt()
        };
        // Yaw rate: white noise only.
        assert!((sd(&rate_err) - imu.yaw_rate_sigma).abs() < 0.05 * imu.yaw_rate_sigma);
        // Roll: noise plus a bias that moves slowly; consecutive differences see only noise.
        let diffs: Vec<f64> = roll_err.windows(2).map(|w| w[1] - w[0]).collect();
        assert!(
            (sd(&diffs) / 2f64.sqrt() - imu.roll_pitch_sigma).abs() < 0.05 * imu.roll_pitch_sigma
        );
        let mean = roll_err.iter().sum::<f64>() / roll_err.len() as f64;
        assert!(mean.abs() <= imu.bias_max);
    }

    #[test]
    fn bias_stays_bounded_and_drifts_slowly() {
        let imu = ImuModel::default();
        let b = DriftingBias::new(&imu, &mut ChaCha8Rng::seed_from_u64(5));
        let values: Vec<f64> = (0..3600).map(|k| b.at(k as f64)).collect();
        assert!(values.iter().all(|v| v.abs() <= imu.bias_max));
        assert!(
            values.windows(2).all(|w| (w[1] - w[0]).abs() < 2e-3),
            "< 0.12° per second"
        );
        assert!(ImuModel {
            bias_period_s: (0.0, 1.0),
            ..imu
        }
        .validate()
        .is_err());
    }
}
