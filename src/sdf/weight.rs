//! The weight function w(d) of one measurement at a position whose projective signed distance to
//! the measured surface is d (docs/design.md §18.2, eq. (41)): full weight in front of the
//! surface, falling to zero behind it at −τ, tapering towards the sensor beyond the band.
//!
//! Entry points: [`WeightFunction`] ([`WeightFunction::weight`]), [`Falloff`].

use crate::{Error, Result};
use serde::{Deserialize, Serialize};

/// How the weight falls behind the surface, between −ε and −τ.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Falloff {
    /// Full weight down to −τ, zero beyond (objects seen from several sides grow by τ).
    Constant,
    /// Linear from 1 at −ε to 0 at −τ.
    #[default]
    Linear,
    /// exp(−4·u²) with u = (|d| − ε)/(τ − ε): 1 at −ε, e⁻⁴ ≈ 0.018 just before −τ, 0 beyond.
    Exponential,
}

impl Falloff {
    /// The file format's code of the family (docs/design.md §18.6).
    pub fn code(self) -> u32 {
        match self {
            Falloff::Constant => 0,
            Falloff::Linear => 1,
            Falloff::Exponential => 2,
        }
    }

    /// The family of a file code; `None` for an unknown code.
    pub fn from_code(code: u32) -> Option<Self> {
        match code {
            0 => Some(Falloff::Constant),
            1 => Some(Falloff::Linear),
            2 => Some(Falloff::Exponential),
            _ => None,
        }
    }
}

/// w(d) for one level: truncation τ, fall-off start ε behind the surface, taper start D in
/// front of it (all m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WeightFunction {
    /// Shape behind the surface.
    pub falloff: Falloff,
    /// Truncation distance τ (m): no weight at d ≤ −τ, distances stored as min(d, τ).
    pub truncation: f64,
    /// ε (m): full weight for d ≥ −ε; 0 ≤ ε < τ.
    pub falloff_start: f64,
    /// D (m): full weight up to d = D in front of the surface, D/d beyond; D ≥ τ.
    pub taper_start: f64,
}

impl WeightFunction {
    /// Checks 0 ≤ ε < τ ≤ D, all finite.
    ///
    /// # Errors
    /// [`Error::Config`] naming the bad value.
    pub fn validate(&self) -> Result<()> {
        let (t, e, d) = (self.truncation, self.falloff_start, self.taper_start);
        if !(t.is_finite() && t > 0.0) {
            return Err(Error::Config(format!("sdf: truncation {t} must be > 0")));
        }
        if !(e.is_finite() && (0.0..t).contains(&e)) {
            return Err(Error::Config(format!(
                "sdf: falloff_start {e} must be in [0, truncation {t})"
            )));
        }
        if !(d.is_finite() && d >= t) {
            return Err(Error::Config(format!(
                "sdf: taper_start {d} must be finite and >= truncation {t}"
            )));
        }
        Ok(())
    }

    /// w(d) ∈ [0, 1], eq. (41); 0 for d ≤ −τ and for a non-finite d.
    pub fn weight(&self, d: f64) -> f64 {
        let (tau, eps) = (self.truncation, self.falloff_start);
        if !d.is_finite() || d <= -tau {
            return 0.0;
        }
        if d > self.taper_start {
            return self.taper_start / d;
        }
        if d >= -eps {
            return 1.0;
        }
        let u = (-d - eps) / (tau - eps);
        match self.falloff {
            Falloff::Constant => 1.0,
            Falloff::Linear => 1.0 - u,
            Falloff::Exponential => (-4.0 * u * u).exp(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn function(falloff: Falloff) -> WeightFunction {
        WeightFunction {
            falloff,
            truncation: 0.1,
            falloff_start: 0.02,
            taper_start: 0.1,
        }
    }

    #[test]
    fn zero_beyond_the_truncation_behind_the_surface() {
        for f in [Falloff::Constant, Falloff::Linear, Falloff::Exponential] {
            let w = function(f);
            assert!(w.validate().is_ok());
            for d in [-0.1, -0.1000001, -0.5, -1e9, f64::NEG_INFINITY, f64::NAN] {
                assert_eq!(w.weight(d), 0.0, "{f:?} at {d}");
            }
            // Full weight between −ε and the taper start.
            for d in [-0.02, -0.01, 0.0, 0.05, 0.1] {
                assert_eq!(w.weight(d), 1.0, "{f:?} at {d}");
            }
        }
    }

    #[test]
    fn falls_monotonically_behind_the_surface() {
        for f in [Falloff::Linear, Falloff::Exponential] {
            let w = function(f);
            let mut last = 1.0;
            for i in 0..=80 {
                let d = -0.02 - 0.001 * i as f64;
                let now = w.weight(d);
                assert!(now <= last && now >= 0.0, "{f:?} at {d}");
                last = now;
            }
            assert!(w.weight(-0.0999) < 0.02, "{f:?}");
        }
        assert!((function(Falloff::Linear).weight(-0.06) - 0.5).abs() < 1e-12);
    }

    #[test]
    fn tapers_towards_the_sensor() {
        let w = function(Falloff::Linear);
        let mut last = 1.0;
        for i in 0..100 {
            let d = 0.1 + 0.05 * i as f64;
            let now = w.weight(d);
            assert!(now <= last && now > 0.0);
            last = now;
        }
        assert!((w.weight(1.0) - 0.1).abs() < 1e-12);
        assert!(w.weight(30.0) < 0.004);
    }

    #[test]
    fn rejects_bad_parameters() {
        let bad = |f: fn(&mut WeightFunction)| {
            let mut w = function(Falloff::Linear);
            f(&mut w);
            w.validate().is_err()
        };
        assert!(bad(|w| w.truncation = 0.0));
        assert!(bad(|w| w.falloff_start = 0.1));
        assert!(bad(|w| w.falloff_start = -0.01));
        assert!(bad(|w| w.taper_start = 0.05));
        assert!(bad(|w| w.taper_start = f64::INFINITY));
        assert_eq!(
            Falloff::from_code(Falloff::Exponential.code()),
            Some(Falloff::Exponential)
        );
        assert_eq!(Falloff::from_code(7), None);
    }
}
