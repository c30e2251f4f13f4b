//! Summary statistics of a list of errors, the set the evo tool prints for APE and RPE.
//!
//! Entry point: [`ErrorStats::new`].

use octoslam::{Error, Result};

/// rmse, mean, median, std, min, max of non-negative errors (units of the errors).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ErrorStats {
    /// Number of errors.
    pub count: usize,
    /// Root mean square.
    pub rmse: f64,
    /// Arithmetic mean.
    pub mean: f64,
    /// Median (mean of the two middle values for an even count).
    pub median: f64,
    /// Population standard deviation (divisor n, as numpy's `std` in evo).
    pub std: f64,
    /// Smallest error.
    pub min: f64,
    /// Largest error.
    pub max: f64,
}

impl ErrorStats {
    /// Statistics of `errors`.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] for an empty list; [`Error::NonFinite`] for NaN or ±∞.
    pub fn new(errors: &[f64]) -> Result<Self> {
        if errors.is_empty() {
            return Err(Error::invalid("error statistics of an empty list"));
        }
        if let Some(e) = errors.iter().find(|e| !e.is_finite()) {
            return Err(Error::NonFinite(format!("error value {e}")));
        }
        let n = errors.len() as f64;
        let mean = errors.iter().sum::<f64>() / n;
        let rmse = (errors.iter().map(|e| e * e).sum::<f64>() / n).sqrt();
        let std = (errors.iter().map(|e| (e - mean).powi(2)).sum::<f64>() / n).sqrt();
        let mut sorted = errors.to_vec();
        sorted.sort_by(f64::total_cmp);
        let mid = sorted.len() / 2;
        let median = if sorted.len() % 2 == 1 {
            sorted[mid]
        } else {
            0.5 * (sorted[mid - 1] + sorted[mid])
        };
        Ok(ErrorStats {
            count: errors.len(),
            rmse,
            mean,
            median,
            std,
            min: sorted[0],
            max: sorted[sorted.len() - 1],
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hand_computed() {
        let s = ErrorStats::new(&[3.0, 1.0, 2.0, 4.0]).unwrap();
        assert_eq!(
            (s.count, s.mean, s.median, s.min, s.max),
            (4, 2.5, 2.5, 1.0, 4.0)
        );
        assert!((s.rmse - 7.5f64.sqrt()).abs() < 1e-12); // (9+1+4+16)/4
        assert!((s.std - 1.25f64.sqrt()).abs() < 1e-12);
        let odd = ErrorStats::new(&[5.0, 1.0, 2.0]).unwrap();
        assert_eq!(odd.median, 2.0);
        assert!(ErrorStats::new(&[]).is_err());
        assert!(ErrorStats::new(&[f64::INFINITY]).is_err());
    }
}
