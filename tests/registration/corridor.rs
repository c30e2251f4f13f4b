//! The covariance of a featureless corridor is large along it and small across, in the 2D grid
//! and in the octree mapped without grazing rays; the octree mapped with grazing rays is
//! textured along its walls.

use crate::matchers::{lv, matcher_2d, matcher_3d, mc, register, MAX_RANGE};
use crate::scans::{grid, octree_from, scan, survey_scan, view, View};
use crate::worlds;
use octoslam::matching::MatchResult;
use octoslam::math::Vec3;

/// Survey positions every 0.1 m along the corridor's axis, so that the ±10° beams of
/// [`survey_scan`] (±0.18 m along each wall) cover the walls without gaps.
fn survey_views() -> Vec<View> {
    (0..=190)
        .map(|i| view(-8.5 + 0.1 * i as f64, 0.0, 0.0, 1.2))
        .collect()
}

/// Views every metre along the corridor, turning round at every other one.
pub fn corridor_views() -> Vec<View> {
    // Dense along the corridor: sparse views leave the far walls sampled with gaps (unknown
    // cells between hits), a texture along x that a real featureless corridor does not have.
    (0..19)
        .map(|i| {
            view(
                -8.0 + i as f64,
                0.0,
                if i % 2 == 0 { 0.0 } else { 3.1 },
                1.2,
            )
        })
        .collect()
}

/// σ along x and across (y) of the match at the truth.
fn sigmas(r: &MatchResult) -> (f64, f64) {
    (r.covariance[(0, 0)].sqrt(), r.covariance[(1, 1)].sqrt())
}

/// (σ along, σ across, H's eigenvalues) of the match at the truth in the plain and the
/// featured corridor: mode "2D" (the grid from the views' scans), "3D" (the octree from the
/// same scans) or "3D survey" (the octree from [`survey_scan`]s at the same views).
fn corridor_covariances(mode: &str) -> [(f64, f64, Vec3); 2] {
    let truth = view(0.8, -0.2, 0.2, 1.2);
    let views = corridor_views();
    [worlds::corridor(false), worlds::corridor(true)].map(|world| {
        let r = if mode == "2D" {
            let g = grid(&world, &views, lv(), MAX_RANGE);
            let m = matcher_2d(&g, mc());
            register(&m, &world, &truth, &truth.pose)
        } else {
            let tree = if mode == "3D survey" {
                octree_from(&world, &survey_views(), MAX_RANGE, survey_scan)
            } else {
                octree_from(&world, &views, MAX_RANGE, scan)
            };
            let m = matcher_3d(&tree, lv(), mc());
            register(&m, &world, &truth, &truth.pose)
        };
        let (along, across) = sigmas(&r);
        eprintln!(
            "{mode}: sigma along {along:.3e} across {across:.3e} eig {:?}",
            r.eigenvalues
        );
        (along, across, r.eigenvalues)
    })
}

fn assert_corridor_covariance(mode: &str) {
    let [(along, across, ev), (f_along, f_across, _)] = corridor_covariances(mode);
    assert!(
        across < 0.01 && f_across < 0.01,
        "{mode}: across {across} / {f_across}"
    );
    assert!(
        along > 100.0 * across,
        "{mode} plain: along {along} across {across}"
    );
    assert!(
        ev.min() < 1e-3 * ev.max(),
        "{mode} plain: not degenerate, {ev:?}"
    );
    assert!(
        along > 10.0 * f_along,
        "{mode}: pillars do not fix x: {along} vs {f_along}"
    );
}

#[test]
fn featureless_corridor_covariance_2d_is_large_along_and_small_across() {
    assert_corridor_covariance("2D");
}

/// The registration's covariance on a featureless octree: the corridor mapped by beams that
/// meet its walls within 10° of the normal ([`survey_views`], [`survey_scan`]), matched with
/// the full 270° scan. Measured: plain σ along 5.2 m (H's smallest eigenvalue 0), across
/// 0.33 mm; with the pillars σ along 3.5 mm.
#[test]
fn featureless_corridor_covariance_3d_is_large_along_and_small_across() {
    assert_corridor_covariance("3D survey");
}

/// The octree built from the same grazing 270° scans as the 2D grid is not featureless
/// along the walls, so its covariance ratio stays far below the survey's. A ray that meets a
/// wall at a grazing angle crosses the wall's own row of cells for (distance to the cell edge)
/// / tan(angle) before its endpoint and marks those cells free; the wall row ends up 0.6–0.97
/// in a pattern that depends on where the views were (hector's grid has the same rays but no
/// clamping, so its walls saturate). Measured with the SLAM's sensor model (miss 0.45): σ
/// along 5.1 mm, across 0.39 mm (ratio 13), H's smallest eigenvalue 3.8·10² of 2.4·10⁵;
/// OctoMap's (miss 0.4): ratio 6. Tried: views every 0.1–0.25 m and off the
/// lattice (ratio 13–16), clamping max 0.99 / 0.999 (11), free space stopped `0.025 m /
/// sin(incidence)` before each endpoint (32), 0.05 m / sin (31). This is the texture that
/// lets the SLAM slide along featureless corridor walls (README, "What still falls short").
/// The check: along still exceeds across several times, the survey's ratio is more than twice
/// as high, and so is its eigenvalue spread.
#[test]
fn corridor_covariance_3d_from_grazing_scans_is_textured() {
    let [(along, across, ev), _] = corridor_covariances("3D");
    let [(s_along, s_across, s_ev), _] = corridor_covariances("3D survey");
    assert!(along > 5.0 * across, "along {along} across {across}");
    assert!(
        s_along / s_across > 2.0 * along / across,
        "survey ratio {} vs scans {}",
        s_along / s_across,
        along / across
    );
    assert!(ev.min() / ev.max() > s_ev.min() / s_ev.max());
}
