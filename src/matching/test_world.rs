//! Test-only synthetic 2D worlds (wall segments), perfect ray-cast scans, maps drawn from them
//! into a [`GridPyramid`], and the matcher's end-to-end tests on them.

use super::{match_scan, MatchResult, MatcherConfig, PlanarPose, StabilizedScan};
use crate::grid2d::{GridConfig, GridPyramid};
use crate::math::{Vec2, Vec3};

/// A world of wall segments (m, map frame).
pub(crate) struct World {
    pub(crate) walls: Vec<(Vec2, Vec2)>,
}

impl World {
    /// A closed polygon of walls through `corners`, shifted by `offset`.
    fn polygon(corners: &[(f64, f64)], offset: Vec2) -> Vec<(Vec2, Vec2)> {
        let p: Vec<Vec2> = corners
            .iter()
            .map(|&(x, y)| Vec2::new(x, y) + offset)
            .collect();
        (0..p.len()).map(|i| (p[i], p[(i + 1) % p.len()])).collect()
    }

    /// An 8 m × 7 m L-shaped room with its corner (0, 0) moved to `offset`.
    pub(crate) fn l_room(offset: Vec2) -> Self {
        let corners = [
            (0.0, 0.0),
            (8.0, 0.0),
            (8.0, 3.0),
            (3.0, 3.0),
            (3.0, 7.0),
            (0.0, 7.0),
        ];
        Self {
            walls: Self::polygon(&corners, offset),
        }
    }

    /// A 60 m corridor along x, 2.02 m wide, optionally with a 1 m × 0.3 m niche at x ∈ [2, 3].
    pub(crate) fn corridor(niche: bool) -> Self {
        let (lo, hi) = (-1.013, 1.007);
        let mut walls = vec![(Vec2::new(-30.0, lo), Vec2::new(30.0, lo))];
        if niche {
            let top = [
                (-30.0, hi),
                (2.0, hi),
                (2.0, hi + 0.3),
                (3.0, hi + 0.3),
                (3.0, hi),
                (30.0, hi),
            ];
            walls.extend(
                top.windows(2)
                    .map(|w| (Vec2::new(w[0].0, w[0].1), Vec2::new(w[1].0, w[1].1))),
            );
        } else {
            walls.push((Vec2::new(-30.0, hi), Vec2::new(30.0, hi)));
        }
        Self { walls }
    }

    /// Distance from `origin` along unit `dir` to the nearest wall, if within `max_range`.
    fn cast(&self, origin: &Vec2, dir: &Vec2, max_range: f64) -> Option<f64> {
        let cross = |a: &Vec2, b: &Vec2| a.x * b.y - a.y * b.x;
        let mut best: Option<f64> = None;
        for (a, b) in &self.walls {
            let e = b - a;
            let denom = cross(dir, &e);
            if denom.abs() < 1e-12 {
                continue;
            }
            let w = a - origin;
            let (t, u) = (cross(&w, &e) / denom, cross(&w, dir) / denom);
            if t > 1e-9 && (0.0..=1.0).contains(&u) && t <= max_range {
                best = Some(best.map_or(t, |b| b.min(t)));
            }
        }
        best
    }

    /// A perfect 270° scan (541 beams) at `pose`: endpoints in the laser = stabilized frame.
    pub(crate) fn scan(&self, pose: &PlanarPose, max_range: f64) -> Vec<Vec3> {
        let origin = Vec2::new(pose.x, pose.y);
        (0..541)
            .filter_map(|i| {
                let a = (-135.0 + 0.5 * i as f64).to_radians();
                let world = Vec2::new((a + pose.yaw).cos(), (a + pose.yaw).sin());
                let r = self.cast(&origin, &world, max_range)?;
                Some(Vec3::new(r * a.cos(), r * a.sin(), 0.0))
            })
            .collect()
    }

    /// A default-config grid pyramid built from perfect scans at `poses`.
    pub(crate) fn grid(&self, poses: &[PlanarPose], max_range: f64) -> GridPyramid {
        let mut grid = GridPyramid::new(&GridConfig::default()).unwrap();
        for pose in poses {
            let hits: Vec<Vec2> = self
                .scan(pose, max_range)
                .iter()
                .map(|d| pose.transform(d, 0.0).xy())
                .collect();
            grid.insert_scan(&Vec2::new(pose.x, pose.y), &hits, &[])
                .unwrap();
        }
        grid
    }
}

/// Matches the perfect scan at `truth` starting from `start`.
fn match_from(
    world: &World,
    grid: &GridPyramid,
    truth: &PlanarPose,
    start: &PlanarPose,
    max_range: f64,
) -> MatchResult {
    let points = world.scan(truth, max_range);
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
    let world = World::l_room(offset);
    let poses = [
        PlanarPose::new(1.0, 1.0, 0.3),
        PlanarPose::new(4.0, 0.8, 2.0),
        PlanarPose::new(1.2, 4.0, -1.2),
        PlanarPose::new(0.5, 0.0, -2.5),
    ];
    let grid = world.grid(&poses, 10.0);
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
    let world = World::corridor(true);
    let poses: Vec<PlanarPose> = (-2..=3)
        .map(|i| PlanarPose::new(1.5 * f64::from(i), 0.0, 0.0))
        .collect();
    let grid = world.grid(&poses, 6.0);
    let truth = PlanarPose::new(0.4, 0.1, 0.05);
    let r = match_from(&world, &grid, &truth, &truth, 6.0);
    let s = r.covariance;
    assert!(s.cholesky().is_some() && (s - s.transpose()).norm() <= 1e-15 * s.norm());
    assert!(s[(0, 0)] > 10.0 * s[(1, 1)], "corridor Σ:\n{s}");
    let (room_world, room_grid) = room_map(ON_CELL_CENTRES);
    let room_truth = PlanarPose::new(1.8, 1.2, 0.5);
    let room = match_from(&room_world, &room_grid, &room_truth, &room_truth, 10.0).covariance;
    let along = |m: &crate::math::Mat3| m[(0, 0)] / m[(1, 1)];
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
    let world = World::corridor(false);
    let poses: Vec<PlanarPose> = (-2..=2)
        .map(|i| PlanarPose::new(2.0 * f64::from(i), 0.0, 0.0))
        .collect();
    let grid = world.grid(&poses, 6.0);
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
    let points = world.scan(&truth, 10.0);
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
