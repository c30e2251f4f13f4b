//! The five occupancy parameters and the log-odds conversions
//! (`AbstractOccupancyOcTree`, `octomap_utils.h`; docs/octomap-compat.md §4, eq. (4)).
//!
//! Entry points: [`OccupancyParams`], [`logodds`], [`probability`].

use crate::error::{Error, Result};

/// `logodds(p) = (float) log(p / (1 - p))`, evaluated in f64 and stored as f32.
pub fn logodds(probability: f64) -> f32 {
    (probability / (1.0 - probability)).ln() as f32
}

/// `probability(l) = 1 - 1 / (1 + exp(l))`, in f64.
pub fn probability(log_odds: f64) -> f64 {
    1.0 - 1.0 / (1.0 + log_odds.exp())
}

/// Sensor model and clamping, each stored as f32 log-odds exactly as OctoMap stores them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OccupancyParams {
    /// Log-odds at or above which a node counts as occupied (default logodds(0.5) = 0).
    pub occ_thres_log: f32,
    /// Log-odds added by a hit (default logodds(0.7)).
    pub prob_hit_log: f32,
    /// Log-odds added by a miss (default logodds(0.4)).
    pub prob_miss_log: f32,
    /// Lower clamp (default logodds(0.1192)).
    pub clamping_thres_min: f32,
    /// Upper clamp (default logodds(0.971)).
    pub clamping_thres_max: f32,
}

impl Default for OccupancyParams {
    fn default() -> Self {
        OccupancyParams {
            occ_thres_log: logodds(0.5),
            prob_hit_log: logodds(0.7),
            prob_miss_log: logodds(0.4),
            clamping_thres_min: logodds(0.1192),
            clamping_thres_max: logodds(0.971),
        }
    }
}

fn check_probability(name: &str, p: f64) -> Result<f64> {
    if p.is_finite() && p > 0.0 && p < 1.0 {
        Ok(p)
    } else {
        Err(Error::invalid(format!(
            "{name} must be a probability in (0, 1), got {p}"
        )))
    }
}

impl OccupancyParams {
    /// `setProbHit(p)`. # Errors: `p` outside (0, 1).
    pub fn set_prob_hit(&mut self, p: f64) -> Result<()> {
        self.prob_hit_log = logodds(check_probability("prob_hit", p)?);
        Ok(())
    }
    /// `setProbMiss(p)`. # Errors: `p` outside (0, 1).
    pub fn set_prob_miss(&mut self, p: f64) -> Result<()> {
        self.prob_miss_log = logodds(check_probability("prob_miss", p)?);
        Ok(())
    }
    /// `setClampingThresMin(p)`. # Errors: `p` outside (0, 1).
    pub fn set_clamping_thres_min(&mut self, p: f64) -> Result<()> {
        self.clamping_thres_min = logodds(check_probability("clamping_thres_min", p)?);
        Ok(())
    }
    /// `setClampingThresMax(p)`. # Errors: `p` outside (0, 1).
    pub fn set_clamping_thres_max(&mut self, p: f64) -> Result<()> {
        self.clamping_thres_max = logodds(check_probability("clamping_thres_max", p)?);
        Ok(())
    }
    /// `setOccupancyThres(p)`. # Errors: `p` outside (0, 1).
    pub fn set_occupancy_thres(&mut self, p: f64) -> Result<()> {
        self.occ_thres_log = logodds(check_probability("occupancy_thres", p)?);
        Ok(())
    }
    /// `getProbHit()`: probability of the stored f32.
    pub fn prob_hit(&self) -> f64 {
        probability(self.prob_hit_log as f64)
    }
    /// `getProbMiss()`.
    pub fn prob_miss(&self) -> f64 {
        probability(self.prob_miss_log as f64)
    }
    /// `getClampingThresMin()`.
    pub fn clamping_thres_min_prob(&self) -> f64 {
        probability(self.clamping_thres_min as f64)
    }
    /// `getClampingThresMax()`.
    pub fn clamping_thres_max_prob(&self) -> f64 {
        probability(self.clamping_thres_max as f64)
    }
    /// `getOccupancyThres()`.
    pub fn occupancy_thres(&self) -> f64 {
        probability(self.occ_thres_log as f64)
    }
    /// `isNodeOccupied`: `value >= occ_thres_log`.
    #[inline]
    pub fn is_occupied(&self, value: f32) -> bool {
        value >= self.occ_thres_log
    }
    /// `isNodeAtThreshold`: at or beyond either clamp.
    #[inline]
    pub fn is_at_threshold(&self, value: f32) -> bool {
        value >= self.clamping_thres_max || value <= self.clamping_thres_min
    }
    /// `updateNodeLogOdds`: f32 add, then clamp.
    #[inline]
    pub fn add_clamped(&self, value: f32, delta: f32) -> f32 {
        let v = value + delta;
        if v < self.clamping_thres_min {
            self.clamping_thres_min
        } else if v > self.clamping_thres_max {
            self.clamping_thres_max
        } else {
            v
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_bit_patterns() {
        let p = OccupancyParams::default();
        assert_eq!(p.occ_thres_log.to_bits(), 0);
        assert_eq!(p.prob_hit_log.to_bits(), 0x3F58E883);
        assert_eq!(p.prob_miss_log.to_bits(), 0xBECF991F);
        assert_eq!(p.clamping_thres_min.to_bits(), 0xC0000075);
        assert_eq!(p.clamping_thres_max.to_bits(), 0x4060B4BA);
    }

    #[test]
    fn resetting_getters_round_trips() {
        let mut p = OccupancyParams::default();
        let q = p;
        p.set_clamping_thres_min(q.clamping_thres_min_prob())
            .unwrap();
        p.set_clamping_thres_max(q.clamping_thres_max_prob())
            .unwrap();
        p.set_prob_hit(q.prob_hit()).unwrap();
        p.set_prob_miss(q.prob_miss()).unwrap();
        assert_eq!(p, q);
    }

    #[test]
    fn hit_sequence_clamps() {
        let mut p = OccupancyParams::default();
        let mut v = 0.0f32;
        for _ in 0..5 {
            v = p.add_clamped(v, p.prob_hit_log);
        }
        assert_eq!(v, p.clamping_thres_max);
        assert!(p.set_prob_hit(1.0).is_err());
        assert!(p.set_prob_miss(f64::NAN).is_err());
    }
}
