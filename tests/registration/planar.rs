//! The matcher end to end on the 2D grid pyramid at its defaults (3 levels, 6 / 4 iterations)
//! in extruded floor plans: an L-shaped room with its walls on the 5 cm cell centres or off
//! the lattice, and a long corridor with or without a niche; plus a map that knows nothing and
//! an empty scan.

use crate::scans::{grid, scan, view, View};
use crate::worlds::{self, PLAN_SCAN_Z};
use octoslam::grid2d::{GridConfig, GridPyramid};
use octoslam::matching::{match_scan, MatchResult, MatcherConfig, StabilizedScan};
use octoslam::math::{Mat3, Vec2, Vec3};
use octoslam::scan::PlanarPose;
use octoslam_tools::sim::World;

/// A level view at `pose`, at the floor plans' scan height.
fn at(pose: &PlanarPose) -> View {
    view(pose.x, pose.y, pose.yaw, PLAN_SCAN_Z)
}

/// The perfect scan at `pose` (up to `max_range`, m).
fn planar_scan(world: &World, pose: &PlanarPose, max_range: f64) -> Vec<Vec3> {
    scan(world, &at(pose), max_range)
}

/// A default-config grid pyramid built from perfect scans at `poses`.
fn planar_grid(world: &World, poses: &[PlanarPose], max_range: f64) -> GridPyramid {
    let views: Vec<View> = poses.iter().map(at).collect();
    let levels = GridConfig::default().map_multi_res_levels;
    grid(world, &views, levels, max_range)
}

/// Matches the perfect scan at `truth` starting from `start`.
fn match_from(
    world: &World,
    grid: &GridPyramid,
    truth: &PlanarPose,
    start: &PlanarPose,
    max_range: f64,
) -> MatchResult {
    let points = planar_scan(world, truth, max_range);
    let scan = StabilizedScan {
        points_in_stabilized: &points,
        z: 0.0,
    };
    match_scan(grid, &scan, start, &MatcherConfig::hector()).unwrap()
}

/// Walls through 5 cm cell centres: the map's M peaks exactly on them (no quantization bias).
const ON_CELL_CENTRES: Vec2 = Vec2::new(-1.025, -1.025);
/// Walls off the lattice: the occupied cells' centres sit up to s/2 from the walls.
const OFF_LATTICE: Vec2 = Vec2::new(-1.013, -1.021);

fn room_map(offset: Vec2) -> (World, GridPyramid) {
    let world = worlds::l_room(offset);
    let poses = [
        PlanarPose::new(1.0, 1.0, 0.3),
        PlanarPose::new(4.0, 0.8, 2.0),
        PlanarPose::new(1.2, 4.0, -1.2),
        PlanarPose::new(0.5, 0.0, -2.5),
    ];
    let grid = planar_grid(&world, &poses, 10.0);
    (world, grid)
}

#[test]
fn converges_in_the_l_room_from_20_cm_and_0_1_rad() {
    let (world, grid) = room_map(ON_CELL_CENTRES);
    let truth = PlanarPose::new(1.8, 1.2, 0.5);
    let offsets = [
        (0.2, 0.0, 0.1),
        (-0.14, 0.14, -0.1),
        (0.0, -0.2, 0.1),
        (0.14, 0.14, -0.1),
    ];
    for (dx, dy, dyaw) in offsets {
        let start = PlanarPose::new(truth.x + dx, truth.y + dy, truth.yaw + dyaw);
        let r = match_from(&world, &grid, &truth, &start, 10.0);
        let err = ((r.pose.x - truth.x).powi(2) + (r.pose.y - truth.y).powi(2)).sqrt();
        let yaw_err = (r.pose.yaw - truth.yaw).abs();
        assert!(
            err < 0.01 && yaw_err < 0.005,
            "from {start:?}: {:?}, {err} m, {yaw_err} rad",
            r.pose
        );
        assert_eq!(r.iterations_per_level, vec![6, 4, 4]);
        assert!(r.points_used > 400 && r.final_residual < 0.3, "{r:?}");
    }
}

#[test]
fn off_lattice_walls_bias_by_less_than_half_a_cell_whatever_the_start() {
    // The occupancy grid cannot place a wall inside its cell: the optimum moves by ≤ s/2 = 2.5 cm,
    // but GN reaches that same optimum from every start.
    let (world, grid) = room_map(OFF_LATTICE);
    let truth = PlanarPose::new(1.8, 1.2, 0.5);
    let reference = match_from(&world, &grid, &truth, &truth, 10.0).pose;
    let bias = ((reference.x - truth.x).powi(2) + (reference.y - truth.y).powi(2)).sqrt();
    assert!(
        bias < 0.025 && (reference.yaw - truth.yaw).abs() < 0.005,
        "{reference:?}"
    );
    for (dx, dy, dyaw) in [(0.2, 0.0, 0.1), (-0.14, 0.14, -0.1), (0.0, -0.2, 0.1)] {
        let start = PlanarPose::new(truth.x + dx, truth.y + dy, truth.yaw + dyaw);
        let p = match_from(&world, &grid, &truth, &start, 10.0).pose;
        let d = ((p.x - reference.x).powi(2) + (p.y - reference.y).powi(2)).sqrt();
        assert!(
            d < 0.001 && (p.yaw - reference.yaw).abs() < 0.001,
            "from {start:?}: {p:?}"
        );
    }
}

#[test]
fn covariance_is_symmetric_positive_definite() {
    let (world, grid) = room_map(ON_CELL_CENTRES);
    let truth = PlanarPose::new(1.8, 1.2, 0.5);
    let r = match_from(&world, &grid, &truth, &truth, 10.0);
    let s = r.covariance;
    assert!((s - s.transpose()).norm() <= 1e-15 * s.norm());
    assert!(s.cholesky().is_some() && r.eigenvalues.x > 0.0);
    assert!(s[(0, 0)].sqrt() < 0.01 && s[(2, 2)].sqrt() < 0.01, "{s}");
}

#[test]
fn covariance_grows_along_a_corridor() {
    let world = worlds::long_corridor(true);
    let poses: Vec<PlanarPose> = (-2..=3)
        .map(|i| PlanarPose::new(1.5 * f64::from(i), 0.0, 0.0))
        .collect();
    let grid = planar_grid(&world, &poses, 6.0);
    let truth = PlanarPose::new(0.4, 0.1, 0.05);
    let r = match_from(&world, &grid, &truth, &truth, 6.0);
    let s = r.covariance;
    assert!(s.cholesky().is_some() && (s - s.transpose()).norm() <= 1e-15 * s.norm());
    assert!(s[(0, 0)] > 10.0 * s[(1, 1)], "corridor Σ:\n{s}");
    let (room_world, room_grid) = room_map(ON_CELL_CENTRES);
    let room_truth = PlanarPose::new(1.8, 1.2, 0.5);
    let room = match_from(&room_world, &room_grid, &room_truth, &room_truth, 10.0).covariance;
    let along = |m: &Mat3| m[(0, 0)] / m[(1, 1)];
    assert!(
        along(&s) > 5.0 * along(&room),
        "corridor {} vs room {}",
        along(&s),
        along(&room)
    );
    // The degeneracy shows in H's spectrum, too.
    assert!(
        r.eigenvalues.x < 0.05 * r.eigenvalues.y,
        "{:?}",
        r.eigenvalues
    );
}

#[test]
fn featureless_corridor_stays_finite_and_keeps_the_cross_track() {
    let world = worlds::long_corridor(false);
    let poses: Vec<PlanarPose> = (-2..=2)
        .map(|i| PlanarPose::new(2.0 * f64::from(i), 0.0, 0.0))
        .collect();
    let grid = planar_grid(&world, &poses, 6.0);
    let truth = PlanarPose::new(0.3, 0.0, 0.0);
    let start = PlanarPose::new(0.3, 0.08, 0.04);
    let r = match_from(&world, &grid, &truth, &start, 6.0);
    assert!(r.covariance.cholesky().is_some() && r.covariance.iter().all(|v| v.is_finite()));
    assert!(
        (r.pose.y - truth.y).abs() < 0.01 && (r.pose.yaw - truth.yaw).abs() < 0.005,
        "{:?}",
        r.pose
    );
    assert!(r.covariance[(0, 0)] > 10.0 * r.covariance[(1, 1)]);
}

#[test]
fn unknown_map_and_empty_scan() {
    let grid = GridPyramid::new(&GridConfig::default()).unwrap();
    let pts = [Vec3::new(1.0, 0.0, 0.0)];
    let scan = StabilizedScan {
        points_in_stabilized: &pts,
        z: 0.0,
    };
    let start = PlanarPose::new(0.1, 0.2, 0.3);
    let r = match_scan(&grid, &scan, &start, &MatcherConfig::hector()).unwrap();
    assert_eq!((r.pose, r.points_used), (start, 0));
    assert_eq!(r.iterations_per_level, vec![0, 0, 0]);
    let empty = StabilizedScan {
        points_in_stabilized: &[],
        z: 0.0,
    };
    assert!(match_scan(&grid, &empty, &start, &MatcherConfig::hector()).is_err());
    let nan = PlanarPose::new(f64::NAN, 0.0, 0.0);
    assert!(match_scan(&grid, &scan, &nan, &MatcherConfig::hector()).is_err());
}

#[test]
fn backtracking_lets_the_convergence_tolerance_stop_early() {
    let (world, grid) = room_map(ON_CELL_CENTRES);
    let truth = PlanarPose::new(1.8, 1.2, 0.5);
    let points = planar_scan(&world, &truth, 10.0);
    let scan = StabilizedScan {
        points_in_stabilized: &points,
        z: 0.0,
    };
    let start = PlanarPose::new(2.0, 1.2, 0.6);
    let tolerant = MatcherConfig {
        convergence_translation: 1e-3,
        convergence_rotation: 1e-3,
        ..MatcherConfig::hector()
    };
    // Undamped GN 2-cycles around the optimum, so the tolerance never fires (hector's behaviour).
    let plain = match_scan(&grid, &scan, &start, &tolerant).unwrap();
    assert_eq!(plain.iterations_per_level, vec![6, 4, 4]);
    let damped_config = MatcherConfig {
        backtracking: true,
        ..tolerant
    };
    let damped = match_scan(&grid, &scan, &start, &damped_config).unwrap();
    let steps: usize = damped.iterations_per_level.iter().sum();
    assert!(steps < 14, "{:?}", damped.iterations_per_level);
    let err = ((damped.pose.x - truth.x).powi(2) + (damped.pose.y - truth.y).powi(2)).sqrt();
    assert!(
        err < 0.01 && (damped.pose.yaw - truth.yaw).abs() < 0.005,
        "{:?}",
        damped.pose
    );
    assert!(damped.final_residual <= plain.final_residual + 1e-9);
}
