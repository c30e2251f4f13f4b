//! Coarse-to-fine matching over the map's L levels (hector's pyramid; in the octree, depths
//! 16 − (L − 1), …, 16), each level starting from the previous result.
//!
//! Entry point: [`match_scan`]: the correlative start ([`super::correlative`]) when configured,
//! then Gauss–Newton coarse to fine.

use super::correlative::{correlative_search, SearchWindow};
use super::covariance::{covariance_from_hessian, hessian_eigenvalues, residual_variance};
use super::endpoint_sampler::{with_sampler, EndpointSampler};
use super::gauss_newton::{regularised_cost, sampled_normal_equations};
use super::gauss_newton::{sampled_refine_on_level, LevelOutcome};
use super::quality::sampled_occupancy_fit;
use super::CorrelativeStart;
use super::{InterpolatedMap, MatchResult, MatcherConfig, PlanarPose, StabilizedScan};
use crate::math::wrap_angle;
use crate::{Error, Result};

/// Registers `scan` against `map` starting from `initial` (the last pose, or a motion prior's
/// prediction): GN on levels L−1 … 0, then H, Σ and the residual at the returned pose.
///
/// # Errors
/// [`Error::Config`] if `config` does not validate; [`Error::Rejected`] if the scan has no
/// endpoints, `z` or `initial` is non-finite, or the map has no levels. A scan that the map
/// cannot constrain is *not* an error: the pose then stays put and `points_used` tells.
pub fn match_scan<M: InterpolatedMap + ?Sized>(
    map: &M,
    scan: &StabilizedScan<'_>,
    initial: &PlanarPose,
    config: &MatcherConfig,
) -> Result<MatchResult> {
    config.validate()?;
    check_input(map, scan, initial)?;
    let window = SearchWindow {
        translation: config.correlative_window_translation,
        rotation: config.correlative_window_rotation,
        candidates: config.correlative_candidates,
        tie: config.correlative_score_tie,
    };
    let search = || correlative_search(map, scan, initial, &window).map(|c| c.pose);
    let from = |start: &PlanarPose| {
        let mut result = gauss_newton_match(map, scan, start, config);
        result.started_from_search = start != initial;
        result
    };
    // The lower RMS residual 1 − M on the finest level (unknown endpoints count 0.5).
    let better = |a: MatchResult, b: MatchResult| {
        if b.final_residual < a.final_residual {
            b
        } else {
            a
        }
    };
    Ok(match config.correlative_start {
        CorrelativeStart::Off => from(initial),
        CorrelativeStart::Always => from(&search().unwrap_or(*initial)),
        CorrelativeStart::Both => match search().filter(|start| start != initial) {
            Some(start) => better(from(initial), from(&start)),
            None => from(initial),
        },
        CorrelativeStart::WhenPoor => {
            let first = from(initial);
            let poor = first
                .fit
                .is_poor(config.correlative_poor_fraction, config.quality_min_known);
            match search().filter(|start| poor && start != initial) {
                Some(start) => better(first, from(&start)),
                None => first,
            }
        }
    })
}

/// Gauss–Newton coarse to fine from `initial` (also the centre of the prior term).
fn gauss_newton_match<M: InterpolatedMap + ?Sized>(
    map: &M,
    scan: &StabilizedScan<'_>,
    initial: &PlanarPose,
    config: &MatcherConfig,
) -> MatchResult {
    with_sampler(map, scan, config.threads, |sampler| {
        sampled_match(sampler, initial, config)
    })
}

/// [`gauss_newton_match`] over the samples of `sampler`.
fn sampled_match<M: InterpolatedMap + ?Sized>(
    sampler: &EndpointSampler<'_, M>,
    initial: &PlanarPose,
    config: &MatcherConfig,
) -> MatchResult {
    let levels = sampler.map().levels();
    let mut iterations_per_level = vec![0; levels];
    let mut pose = *initial;
    for level in (1..levels).rev() {
        let out = sampled_refine_on_level(sampler, (pose, initial), level, config);
        if accepted(&out, config) {
            pose = out.pose;
            iterations_per_level[level] = out.steps;
        }
    }
    let fine = finest_level(sampler, (pose, initial), config);
    if fine.from_start {
        iterations_per_level.iter_mut().for_each(|n| *n = 0);
    }
    iterations_per_level[0] = fine.outcome.steps;
    let (mut pose, eq) = (fine.outcome.pose, fine.outcome.equations);
    pose.yaw = wrap_angle(pose.yaw);
    let sigma2 = match config.residual_sigma {
        Some(sigma) => sigma * sigma,
        None => residual_variance(eq.sum_squared_residual, eq.points_sampled),
    };
    let final_residual = if eq.points_sampled == 0 {
        0.0
    } else {
        (eq.sum_squared_residual / eq.points_sampled as f64).sqrt()
    };
    MatchResult {
        pose,
        covariance: covariance_from_hessian(&eq.hessian, sigma2),
        iterations_per_level,
        final_residual,
        eigenvalues: hessian_eigenvalues(&eq.hessian),
        points_used: eq.points_informative,
        fit: sampled_occupancy_fit(sampler, &pose, 0),
        started_from_search: false,
    }
}

/// A level's result is kept unless `level_checks` finds too little support or a higher cost.
fn accepted(out: &LevelOutcome, config: &MatcherConfig) -> bool {
    !config.level_checks
        || (out.equations.points_informative >= config.min_points_per_level
            && out.costs.1 <= out.costs.0)
}

/// The finest level's outcome and whether it was restarted from the prediction.
struct Finest {
    outcome: LevelOutcome,
    from_start: bool,
}

/// The finest level from the coarse result; with `level_checks`, also from the prediction
/// when the coarse result ends worse there (the coarse levels slid the pose), and the
/// prediction itself when neither has enough support.
fn finest_level<M: InterpolatedMap + ?Sized>(
    sampler: &EndpointSampler<'_, M>,
    (coarse, initial): (PlanarPose, &PlanarPose),
    config: &MatcherConfig,
) -> Finest {
    let out = sampled_refine_on_level(sampler, (coarse, initial), 0, config);
    if !config.level_checks {
        return Finest {
            outcome: out,
            from_start: false,
        };
    }
    // The prediction's own level-0 outcome, evaluated at most once (both checks may need it).
    let stay_outcome = std::cell::OnceCell::new();
    let stay = || {
        *stay_outcome.get_or_init(|| {
            let equations = sampled_normal_equations(sampler, initial, 0);
            let cost = regularised_cost(&equations, initial, initial, config);
            LevelOutcome {
                pose: *initial,
                steps: 0,
                equations,
                costs: (cost, cost),
            }
        })
    };
    let mut best = Finest {
        outcome: out,
        from_start: false,
    };
    if coarse != *initial && best.outcome.costs.1 > stay().costs.0 {
        best = Finest {
            outcome: sampled_refine_on_level(sampler, (*initial, initial), 0, config),
            from_start: true,
        };
    }
    if best.outcome.equations.points_informative < config.min_points_per_level {
        best = Finest {
            outcome: stay(),
            from_start: true,
        };
    }
    best
}

fn check_input<M: InterpolatedMap + ?Sized>(
    map: &M,
    scan: &StabilizedScan<'_>,
    initial: &PlanarPose,
) -> Result<()> {
    if scan.points_in_stabilized.is_empty() {
        return Err(Error::Rejected("matching: scan has no endpoints".into()));
    }
    let finite = [scan.z, initial.x, initial.y, initial.yaw];
    if !finite.iter().all(|v| v.is_finite()) {
        return Err(Error::Rejected(format!(
            "matching: non-finite start (x {}, y {}, yaw {}, z {})",
            initial.x, initial.y, initial.yaw, scan.z
        )));
    }
    if map.levels() == 0 {
        return Err(Error::Rejected("matching: map has no levels".into()));
    }
    Ok(())
}
