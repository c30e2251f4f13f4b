//! Gauss–Newton on one level (docs/design.md §6, eqs. (16)–(21):
//! ΔT = H⁻¹ Σ [∇M ∂(T⊗dᵢ)/∂T]ᵀ [1 − M]).
//!
//! Entry points: [`normal_equations`] (H, Σ Jᵀe at a pose), [`solve_step`] (ΔT with hector's
//! singularity skip and clamps), [`refine_on_level`] (the iteration loop, optionally with
//! step halving), [`LevelOutcome`].

use super::covariance::hessian_eigenvalues;
use super::degeneracy::remap_step;
use super::endpoint_sampler::{with_sampler, EndpointSampler};
use super::{InterpolatedMap, MatcherConfig, PlanarPose, StabilizedScan};
use crate::math::{wrap_angle, Mat3, Vec3};

/// H is treated as singular when λ_min ≤ this × λ_max (numerical garbage, not mere weakness).
const SINGULAR_RATIO: f64 = 1e-12;

/// The normal equations at one pose and level.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct NormalEquations {
    /// H = Σ Jᵢᵀ Jᵢ (3×3 over x, y, ψ; units 1/m², 1/m, 1).
    pub hessian: Mat3,
    /// Σ Jᵢᵀ eᵢ with eᵢ = 1 − M(T ⊗ dᵢ).
    pub gradient: Vec3,
    /// Σ eᵢ² over the sampled endpoints.
    pub sum_squared_residual: f64,
    /// Endpoints the map could sample.
    pub points_sampled: usize,
    /// Sampled endpoints with a non-zero map gradient (the ones that constrain T).
    pub points_informative: usize,
    /// All endpoints of the scan.
    pub points_total: usize,
}

impl NormalEquations {
    /// The GN cost Σ eᵢ², counting an endpoint the map cannot sample as e = 1 (hector reads 0
    /// outside its map).
    pub fn cost(&self) -> f64 {
        self.sum_squared_residual + (self.points_total - self.points_sampled) as f64
    }
}

/// Accumulates H and Σ Jᵀe over all endpoints at `pose` on `level`; endpoints the map cannot
/// sample are skipped.
pub fn normal_equations<M: InterpolatedMap + ?Sized>(
    map: &M,
    scan: &StabilizedScan<'_>,
    pose: &PlanarPose,
    level: usize,
) -> NormalEquations {
    with_sampler(map, scan, 1, |sampler| {
        sampled_normal_equations(sampler, pose, level)
    })
}

/// [`normal_equations`] over the samples of `sampler` (one thread or two: the same sums).
pub(super) fn sampled_normal_equations<M: InterpolatedMap + ?Sized>(
    sampler: &EndpointSampler<'_, M>,
    pose: &PlanarPose,
    level: usize,
) -> NormalEquations {
    // H is symmetric: its six distinct sums (xx, xy, xψ, yy, yψ, ψψ), each over the same terms
    // in the same order as the full 3×3 sum (jₐ·j_b = j_b·jₐ bit for bit), mirrored at the end.
    let mut h = [0.0f64; 6];
    let mut g = [0.0f64; 3];
    let mut sum_squared_residual = 0.0;
    let (mut points_sampled, mut points_informative) = (0, 0);
    // T ⊗ dᵢ and ∂(T ⊗ dᵢ)/∂T with sin ψ, cos ψ taken once for the scan.
    let t = pose.with_trig();
    sampler.for_each(pose, level, |d, m| {
        let Some(m) = m else {
            return;
        };
        let e = 1.0 - m.value;
        // Jᵢ = ∇Mᵀ · ∂(T ⊗ dᵢ)/∂T  (1×3): (∂M/∂x, ∂M/∂y, ∇M · ∂(T ⊗ dᵢ)/∂ψ).
        let (gx, gy) = (m.gradient.x, m.gradient.y);
        let (dx_dyaw, dy_dyaw) = t.yaw_partials(d);
        let j = [gx, gy, gx * dx_dyaw + gy * dy_dyaw];
        h[0] += j[0] * j[0];
        h[1] += j[0] * j[1];
        h[2] += j[0] * j[2];
        h[3] += j[1] * j[1];
        h[4] += j[1] * j[2];
        h[5] += j[2] * j[2];
        g[0] += j[0] * e;
        g[1] += j[1] * e;
        g[2] += j[2] * e;
        sum_squared_residual += e * e;
        points_sampled += 1;
        if m.gradient.x != 0.0 || m.gradient.y != 0.0 {
            points_informative += 1;
        }
    });
    NormalEquations {
        hessian: Mat3::new(h[0], h[1], h[2], h[1], h[3], h[4], h[2], h[4], h[5]),
        gradient: Vec3::new(g[0], g[1], g[2]),
        sum_squared_residual,
        points_sampled,
        points_informative,
        points_total: sampler.scan().points_in_stabilized.len(),
    }
}

/// The prior's diagonal weights (λₜ, λₜ, λ_ψ) from the config.
fn prior_weights(config: &MatcherConfig) -> Vec3 {
    let t = config.prior_weight_translation;
    Vec3::new(t, t, config.prior_weight_rotation)
}

/// `prior − pose` over (x, y, ψ), ψ wrapped.
fn to_prior(pose: &PlanarPose, prior: &PlanarPose) -> Vec3 {
    Vec3::new(
        prior.x - pose.x,
        prior.y - pose.y,
        wrap_angle(prior.yaw - pose.yaw),
    )
}

/// The regularised cost Σeᵢ² + Σ λⱼ·(T − T₀)ⱼ² at `pose` with equations `eq`.
pub fn regularised_cost(
    eq: &NormalEquations,
    pose: &PlanarPose,
    prior: &PlanarPose,
    config: &MatcherConfig,
) -> f64 {
    let d = to_prior(pose, prior);
    eq.cost() + prior_weights(config).dot(&d.component_mul(&d))
}

/// ΔT = H⁻¹ Σ Jᵀe, with |Δψ| clamped to `max_rotation_step` and |Δ(x, y)| to
/// `max_translation_step`; `None` if H is singular (the step is skipped, as in hector).
pub fn solve_step(eq: &NormalEquations, config: &MatcherConfig) -> Option<Vec3> {
    solve_regularised(eq, &Vec3::zeros(), config)
}

/// [`solve_step`] with the prior term: (H + Λ)·ΔT = Σ Jᵀe + Λ·(T₀ − T), Λ = diag(λₜ, λₜ, λ_ψ);
/// `to_prior` = T₀ − T.
pub fn solve_regularised(
    eq: &NormalEquations,
    to_prior: &Vec3,
    config: &MatcherConfig,
) -> Option<Vec3> {
    let weights = prior_weights(config);
    let hessian = eq.hessian + Mat3::from_diagonal(&weights);
    let eig = hessian_eigenvalues(&hessian);
    if !(eig.x > SINGULAR_RATIO * eig.z && eig.z.is_finite()) {
        return None;
    }
    let gradient = eq.gradient + weights.component_mul(to_prior);
    let step = hessian.cholesky()?.solve(&gradient);
    let mut step = remap_step(&eq.hessian, &step, to_prior, config.degeneracy_ratio);
    if !step.iter().all(|v| v.is_finite()) {
        return None;
    }
    step.z = step
        .z
        .clamp(-config.max_rotation_step, config.max_rotation_step);
    if let Some(max) = config.max_translation_step {
        let norm = step.xy().norm();
        if norm > max {
            let scale = max / norm;
            step.x *= scale;
            step.y *= scale;
        }
    }
    Some(step)
}

/// How many times a step that does not lower the cost is halved (with `backtracking`).
const MAX_HALVINGS: usize = 5;

/// The result of [`refine_on_level`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LevelOutcome {
    /// The refined pose.
    pub pose: PlanarPose,
    /// GN steps applied.
    pub steps: usize,
    /// The normal equations at `pose` (for the covariance after the finest level).
    pub equations: NormalEquations,
    /// The regularised cost at `start` and at `pose`.
    pub costs: (f64, f64),
}

/// Runs up to `fine_iterations` (level 0) or `coarse_iterations` GN steps from `start` on
/// `level`, regularised towards `prior` (see [`MatcherConfig::prior_weight_translation`]).
/// Stops early on a singular H, when a step is within both convergence tolerances, or (with
/// `backtracking`) when no halving of the step lowers the cost.
pub fn refine_on_level<M: InterpolatedMap + ?Sized>(
    map: &M,
    scan: &StabilizedScan<'_>,
    (start, prior): (PlanarPose, &PlanarPose),
    level: usize,
    config: &MatcherConfig,
) -> LevelOutcome {
    with_sampler(map, scan, 1, |sampler| {
        sampled_refine_on_level(sampler, (start, prior), level, config)
    })
}

/// [`refine_on_level`] over the samples of `sampler` (one thread or two: the same outcome).
pub(super) fn sampled_refine_on_level<M: InterpolatedMap + ?Sized>(
    sampler: &EndpointSampler<'_, M>,
    (start, prior): (PlanarPose, &PlanarPose),
    level: usize,
    config: &MatcherConfig,
) -> LevelOutcome {
    let iterations = if level == 0 {
        config.fine_iterations
    } else {
        config.coarse_iterations
    };
    let cost = |eq: &NormalEquations, pose: &PlanarPose| regularised_cost(eq, pose, prior, config);
    let equations = sampled_normal_equations(sampler, &start, level);
    let start_cost = cost(&equations, &start);
    let mut now = LevelOutcome {
        pose: start,
        steps: 0,
        equations,
        costs: (start_cost, start_cost),
    };
    while now.steps < iterations {
        let Some(mut step) = solve_regularised(&now.equations, &to_prior(&now.pose, prior), config)
        else {
            break;
        };
        let mut next = apply(&now.pose, &step);
        let mut next_eq = sampled_normal_equations(sampler, &next, level);
        if config.backtracking {
            let start_cost = cost(&now.equations, &now.pose);
            let mut halvings = 0;
            while cost(&next_eq, &next) >= start_cost && halvings < MAX_HALVINGS {
                step *= 0.5;
                next = apply(&now.pose, &step);
                next_eq = sampled_normal_equations(sampler, &next, level);
                halvings += 1;
            }
            if cost(&next_eq, &next) >= start_cost {
                break; // no descent along the GN direction: at the optimum
            }
        }
        now = LevelOutcome {
            pose: next,
            steps: now.steps + 1,
            costs: (start_cost, cost(&next_eq, &next)),
            equations: next_eq,
        };
        if step.xy().norm() <= config.convergence_translation
            && step.z.abs() <= config.convergence_rotation
        {
            break;
        }
    }
    now
}

fn apply(pose: &PlanarPose, step: &Vec3) -> PlanarPose {
    PlanarPose::new(pose.x + step.x, pose.y + step.y, pose.yaw + step.z)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::matching::MapSample;
    use crate::math::Vec2;

    /// A map with M = a plane in x only: M = 0.5 + 0.1·x (no information in y or ψ).
    struct Ramp;
    impl InterpolatedMap for Ramp {
        fn levels(&self) -> usize {
            1
        }
        fn sample(&self, p: &Vec3, _level: usize) -> Option<MapSample> {
            Some(MapSample {
                value: 0.5 + 0.1 * p.x,
                gradient: Vec2::new(0.1, 0.0),
                spacing: 1.0,
            })
        }
    }

    #[test]
    fn singular_hessian_skips_the_step() {
        let pts = [Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0)];
        let scan = StabilizedScan {
            points_in_stabilized: &pts,
            z: 0.0,
        };
        let eq = normal_equations(&Ramp, &scan, &PlanarPose::default(), 0);
        assert_eq!((eq.points_sampled, eq.points_informative), (2, 2));
        assert_eq!(eq.hessian[(1, 1)], 0.0);
        assert!(solve_step(&eq, &MatcherConfig::hector()).is_none());
        let start = PlanarPose::new(1.0, 2.0, 0.3);
        let out = refine_on_level(&Ramp, &scan, (start, &start), 0, &MatcherConfig::hector());
        assert_eq!((out.pose, out.steps), (PlanarPose::new(1.0, 2.0, 0.3), 0));
    }

    #[test]
    fn steps_are_clamped() {
        let eq = NormalEquations {
            hessian: Mat3::identity(),
            gradient: Vec3::new(3.0, 4.0, -1.0),
            ..Default::default()
        };
        let config = MatcherConfig {
            max_translation_step: Some(0.5),
            ..MatcherConfig::hector()
        };
        let step = solve_step(&eq, &config).unwrap();
        assert!((step - Vec3::new(0.3, 0.4, -0.2)).norm() < 1e-12);
        let free = solve_step(&eq, &MatcherConfig::hector()).unwrap();
        assert!((free - Vec3::new(3.0, 4.0, -0.2)).norm() < 1e-12);
    }
}
