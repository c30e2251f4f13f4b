//! Student's t distribution for integer degrees of freedom: the two-sided probability
//! `A(t | ν) = P(|T| ≤ t)` in closed form (Abramowitz & Stegun 26.7.3–26.7.4) and the 97.5 %
//! quantile used for 95 % confidence intervals.
//!
//! Entry point: [`t_quantile_975`].

use octoslam::{Error, Result};
use std::f64::consts::PI;

/// `P(|T| ≤ t)` for `ν ≥ 1` degrees of freedom and `t ≥ 0` (A&S 26.7.3 / 26.7.4).
fn two_sided_probability(t: f64, nu: u32) -> f64 {
    let theta = (t / f64::from(nu).sqrt()).atan();
    let (s, c) = theta.sin_cos();
    let c2 = c * c;
    if nu % 2 == 1 {
        // 2/π · [θ + sin θ · (cos θ + 2/3 cos³θ + … + (2·4⋯(ν−3))/(1·3⋯(ν−2)) cos^(ν−2) θ)]
        let mut term = c;
        let mut sum = if nu > 1 { c } else { 0.0 };
        let mut k = 3;
        while k < nu {
            term *= c2 * f64::from(k - 1) / f64::from(k);
            sum += term;
            k += 2;
        }
        2.0 / PI * (theta + s * sum)
    } else {
        // sin θ · (1 + 1/2 cos²θ + (1·3)/(2·4) cos⁴θ + … + (1·3⋯(ν−3))/(2·4⋯(ν−2)) cos^(ν−2) θ)
        let mut term = 1.0;
        let mut sum = 1.0;
        let mut k = 2;
        while k < nu {
            term *= c2 * f64::from(k - 1) / f64::from(k);
            sum += term;
            k += 2;
        }
        s * sum
    }
}

/// The 97.5 % quantile of Student's t with `dof` degrees of freedom: the half-width factor of a
/// two-sided 95 % confidence interval (12.706 for 1, 2.262 for 9, → 1.960 as `dof` grows).
///
/// # Errors
/// [`Error::InvalidArgument`] for `dof == 0`.
pub fn t_quantile_975(dof: u32) -> Result<f64> {
    if dof == 0 {
        return Err(Error::invalid(
            "t quantile needs at least 1 degree of freedom",
        ));
    }
    // Bisection on the monotone two-sided probability; [0, 1e3] holds every quantile (ν = 1: 12.7).
    let (mut lo, mut hi) = (0.0f64, 1e3f64);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if two_sided_probability(mid, dof) < 0.95 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok(0.5 * (lo + hi))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matches_published_table() {
        // Two-sided 95 % critical values of Student's t (any statistics table, 4 decimals).
        for (dof, value) in [
            (1, 12.7062),
            (2, 4.3027),
            (3, 3.1824),
            (4, 2.7764),
            (5, 2.5706),
            (9, 2.2622),
            (10, 2.2281),
            (19, 2.0930),
            (29, 2.0452),
            (30, 2.0423),
            (60, 2.0003),
            (120, 1.9799),
        ] {
            let t = t_quantile_975(dof).unwrap();
            assert!((t - value).abs() < 6e-5, "dof {dof}: {t} vs {value}");
        }
        let t = t_quantile_975(100_000).unwrap();
        assert!((t - 1.959_964).abs() < 1e-4, "{t}");
        assert!(t_quantile_975(0).is_err());
    }

    #[test]
    fn cauchy_case_is_closed_form() {
        // ν = 1 is the Cauchy distribution: P(|T| ≤ t) = 2/π atan t.
        let t = 0.7;
        assert!((two_sided_probability(t, 1) - 2.0 / PI * t.atan()).abs() < 1e-15);
        // ν = 2: P(|T| ≤ t) = t / sqrt(2 + t²).
        assert!((two_sided_probability(t, 2) - t / (2.0 + t * t).sqrt()).abs() < 1e-15);
    }
}
