//! Degenerate directions of a match (Zhang, Kaess & Singh, "On degeneracy of optimization-based
//! state estimation problems", ICRA 2016): where the scan does not constrain T — a featureless
//! corridor's axis — Gauss–Newton slides on noise and small mis-associations, and metres of
//! error accumulate. Such directions are found from the data Hessian H's eigen-decomposition
//! and the step along them is replaced by the pull to the prediction, so the pose follows the
//! motion model there and the scan everywhere else.
//!
//! Entry point: [`remap_step`].

use crate::math::{Mat3, Vec3};
use nalgebra::SymmetricEigen;

/// Length (m) that turns a yaw into a displacement when H's eigenvalues are compared: an
/// endpoint 1 m away moves 1 m per radian, so H's ψ row and column are divided by it.
const YAW_LENGTH_M: f64 = 1.0;

/// `step` (over x, y, ψ) with its components along the eigenvectors of the data Hessian
/// `hessian` whose eigenvalues (ψ scaled by `YAW_LENGTH_M`) are below `ratio` × the largest
/// replaced by those of `to_prior` (T₀ − T): along a direction the scan constrains much less
/// than the best one the pose moves to the prediction. `ratio` ≤ 0 returns `step` unchanged.
pub fn remap_step(hessian: &Mat3, step: &Vec3, to_prior: &Vec3, ratio: f64) -> Vec3 {
    if ratio <= 0.0 {
        return *step;
    }
    let scale = Vec3::new(1.0, 1.0, 1.0 / YAW_LENGTH_M);
    let scaled = Mat3::from_diagonal(&scale) * hessian * Mat3::from_diagonal(&scale);
    let eig = SymmetricEigen::new(scaled);
    // In scaled coordinates u = S⁻¹·Δ, H_s = S·H·S, so uᵀ·H_s·u = Δᵀ·H·Δ.
    let (s, p) = (step.component_div(&scale), to_prior.component_div(&scale));
    let threshold = ratio * eig.eigenvalues.max();
    let mut out = s;
    for (k, lambda) in eig.eigenvalues.iter().enumerate() {
        if *lambda < threshold {
            let v = eig.eigenvectors.column(k);
            out += v * (v.dot(&p) - v.dot(&s));
        }
    }
    out.component_mul(&scale)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_corridor_axis_follows_the_prior() {
        // Strong in y and ψ, nothing along x (a corridor along x).
        let h = Mat3::from_diagonal(&Vec3::new(0.5, 4000.0, 900.0));
        let step = Vec3::new(0.8, 0.01, -0.002);
        let to_prior = Vec3::new(0.1, 0.3, 0.05);
        let out = remap_step(&h, &step, &to_prior, 0.01);
        assert!((out - Vec3::new(0.1, 0.01, -0.002)).norm() < 1e-12, "{out}");
        assert_eq!(remap_step(&h, &step, &to_prior, 0.0), step);
    }

    #[test]
    fn a_well_constrained_step_is_kept() {
        let a = Mat3::new(30.0, 2.0, 1.0, -4.0, 50.0, 3.0, 0.5, 0.0, 20.0);
        let h = a * a.transpose();
        let step = Vec3::new(0.02, -0.03, 0.01);
        let out = remap_step(&h, &step, &Vec3::new(1.0, 1.0, 1.0), 0.01);
        assert!((out - step).norm() < 1e-12);
    }

    #[test]
    fn an_oblique_weak_direction_is_projected() {
        // Weak along (1, 1)/√2: only that component of the step is replaced.
        let v = Vec3::new(1.0, 1.0, 0.0) / 2f64.sqrt();
        let w = Vec3::new(1.0, -1.0, 0.0) / 2f64.sqrt();
        let z = Vec3::new(0.0, 0.0, 1.0);
        let h = v * v.transpose() * 1.0 + w * w.transpose() * 5000.0 + z * z.transpose() * 800.0;
        let step = Vec3::new(0.4, 0.2, 0.0);
        let out = remap_step(&h, &step, &Vec3::zeros(), 0.01);
        assert!(out.dot(&v).abs() < 1e-12 && (out.dot(&w) - step.dot(&w)).abs() < 1e-12);
    }
}
