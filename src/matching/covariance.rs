//! The match's uncertainty: Σ = σ²·H⁻¹ in world units (m, rad) over (x, y, ψ) (docs/design.md §9,
//! eqs. (28)–(29); hector_slam publishes the raw H instead, its #35), and H's eigenvalues as a
//! degeneracy measure.
//!
//! Entry points: [`covariance_from_hessian`], [`residual_variance`], [`hessian_eigenvalues`].

use crate::math::{Mat3, Vec3};
use nalgebra::SymmetricEigen;

/// Eigenvalues of H below `RELATIVE_FLOOR · λ_max` (or [`ABSOLUTE_FLOOR`]) are raised to it
/// before inverting, so Σ stays finite and positive definite along degenerate directions.
const RELATIVE_FLOOR: f64 = 1e-9;
/// Lower bound on H's eigenvalues used for the inverse (units of H).
const ABSOLUTE_FLOOR: f64 = 1e-12;
/// Smallest σ² used, so a perfect fit still yields a positive definite Σ.
const MIN_VARIANCE: f64 = 1e-12;

/// The eigenvalues of a symmetric 3×3 matrix, ascending.
pub fn hessian_eigenvalues(h: &Mat3) -> Vec3 {
    let mut v: Vec<f64> = SymmetricEigen::new(*h)
        .eigenvalues
        .iter()
        .copied()
        .collect();
    v.sort_by(f64::total_cmp);
    Vec3::new(v[0], v[1], v[2])
}

/// σ² of a residual estimated from `n` sampled endpoints: Σeᵢ² / (n − 3) (3 = dimension of T),
/// or Σeᵢ² when n ≤ 3.
pub fn residual_variance(sum_squared_residual: f64, n: usize) -> f64 {
    sum_squared_residual / n.saturating_sub(3).max(1) as f64
}

/// Σ = σ²·H⁻¹ via H's eigen-decomposition with floored eigenvalues; symmetric positive definite
/// for any symmetric positive semi-definite H and finite σ² (σ² is floored at 10⁻¹²).
pub fn covariance_from_hessian(h: &Mat3, sigma2: f64) -> Mat3 {
    let eig = SymmetricEigen::new(*h);
    let max = eig.eigenvalues.iter().copied().fold(0.0, f64::max);
    let floor = (RELATIVE_FLOOR * max).max(ABSOLUTE_FLOOR);
    let inverse = eig.eigenvalues.map(|l| 1.0 / l.max(floor));
    let v = eig.eigenvectors;
    let sigma = v * Mat3::from_diagonal(&inverse) * v.transpose() * sigma2.max(MIN_VARIANCE);
    (sigma + sigma.transpose()) * 0.5
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inverse_of_a_well_conditioned_hessian() {
        let a = Mat3::new(2.0, 0.3, 0.1, 0.0, 1.0, -0.4, 0.5, 0.0, 3.0);
        let h = a * a.transpose();
        let s = covariance_from_hessian(&h, 0.25);
        let expect = h.try_inverse().unwrap() * 0.25;
        assert!((s - expect).norm() < 1e-9 * expect.norm());
        assert_eq!(s, s.transpose());
        let e = hessian_eigenvalues(&h);
        assert!(e.x <= e.y && e.y <= e.z && e.x > 0.0);
    }

    #[test]
    fn degenerate_hessian_gives_large_finite_pd_covariance() {
        let h = Mat3::from_diagonal(&Vec3::new(0.0, 100.0, 50.0));
        let s = covariance_from_hessian(&h, 0.01);
        let e = hessian_eigenvalues(&s);
        assert!(e.x > 0.0 && e.z.is_finite());
        assert!(s[(0, 0)] > 1e6 * s[(1, 1)]);
        assert!(covariance_from_hessian(&Mat3::zeros(), 0.0)
            .cholesky()
            .is_some());
    }

    #[test]
    fn residual_variance_uses_n_minus_3() {
        assert_eq!(residual_variance(10.0, 13), 1.0);
        assert_eq!(residual_variance(2.0, 2), 2.0);
        assert_eq!(residual_variance(0.0, 0), 0.0);
    }
}
