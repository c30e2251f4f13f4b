//! Statistics over repeated trials, as the paper's Fig. 2 shows them: the mean (middle line), the
//! 95 % confidence interval of the mean (inner box), the standard deviation (outer box) and each
//! trial's value (points).
//!
//! Entry point: [`TrialSummary::new`].

use super::t_quantile_975;
use octoslam::{Error, Result};

/// Mean, spread and confidence interval of one value measured in several trials.
#[derive(Debug, Clone, PartialEq)]
pub struct TrialSummary {
    /// Each trial's value, in trial order.
    pub values: Vec<f64>,
    /// Arithmetic mean.
    pub mean: f64,
    /// Sample standard deviation (divisor n − 1); 0 for one trial.
    pub std: f64,
    /// Half-width of the two-sided 95 % confidence interval of the mean,
    /// `t₀.₉₇₅(n − 1) · std / √n`; `None` for one trial (no interval exists).
    pub ci95_half_width: Option<f64>,
}

impl TrialSummary {
    /// Summarizes trial values.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] for no values; [`Error::NonFinite`] if one is NaN or infinite.
    pub fn new(values: &[f64]) -> Result<Self> {
        if values.is_empty() {
            return Err(Error::invalid("trial summary of no trials"));
        }
        if let Some(v) = values.iter().find(|v| !v.is_finite()) {
            return Err(Error::NonFinite(format!("trial value {v}")));
        }
        let n = values.len() as f64;
        let mean = values.iter().sum::<f64>() / n;
        let (std, ci95_half_width) = if values.len() < 2 {
            (0.0, None)
        } else {
            let ss: f64 = values.iter().map(|v| (v - mean).powi(2)).sum();
            let std = (ss / (n - 1.0)).sqrt();
            let dof = u32::try_from(values.len() - 1).unwrap_or(u32::MAX);
            (std, Some(t_quantile_975(dof)? * std / n.sqrt()))
        };
        Ok(TrialSummary {
            values: values.to_vec(),
            mean,
            std,
            ci95_half_width,
        })
    }

    /// The 95 % confidence interval `(low, high)`; `None` for one trial.
    pub fn ci95(&self) -> Option<(f64, f64)> {
        self.ci95_half_width.map(|h| (self.mean - h, self.mean + h))
    }

    /// Whether the two 95 % intervals do not overlap (false when either does not exist).
    pub fn ci95_apart(&self, other: &TrialSummary) -> bool {
        match (self.ci95(), other.ci95()) {
            (Some((a_lo, a_hi)), Some((b_lo, b_hi))) => a_hi < b_lo || b_hi < a_lo,
            _ => false,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hand_computed_summary() {
        // values 1, 2, 3, 4: mean 2.5, sample variance 5/3, t(3) = 3.182446.
        let s = TrialSummary::new(&[1.0, 2.0, 3.0, 4.0]).unwrap();
        assert_eq!(s.mean, 2.5);
        assert!((s.std - (5.0f64 / 3.0).sqrt()).abs() < 1e-12);
        let half = 3.182_446_305 * (5.0f64 / 3.0).sqrt() / 2.0;
        assert!((s.ci95_half_width.unwrap() - half).abs() < 1e-6);
        let (lo, hi) = s.ci95().unwrap();
        assert!((lo - (2.5 - half)).abs() < 1e-6 && (hi - (2.5 + half)).abs() < 1e-6);
        assert_eq!(s.values, vec![1.0, 2.0, 3.0, 4.0]);
    }

    #[test]
    fn one_trial_and_bad_input() {
        let s = TrialSummary::new(&[0.3]).unwrap();
        assert_eq!((s.mean, s.std, s.ci95_half_width), (0.3, 0.0, None));
        assert!(TrialSummary::new(&[]).is_err());
        assert!(matches!(
            TrialSummary::new(&[1.0, f64::NAN]),
            Err(Error::NonFinite(_))
        ));
    }

    #[test]
    fn interval_separation() {
        let a = TrialSummary::new(&[0.01, 0.02, 0.015]).unwrap();
        let b = TrialSummary::new(&[0.10, 0.12, 0.11]).unwrap();
        let c = TrialSummary::new(&[0.0, 0.2, 0.1]).unwrap();
        assert!(a.ci95_apart(&b) && b.ci95_apart(&a));
        assert!(!a.ci95_apart(&c));
        assert!(!a.ci95_apart(&TrialSummary::new(&[5.0]).unwrap()));
    }
}
