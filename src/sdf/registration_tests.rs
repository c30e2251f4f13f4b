//! Registration against signed-distance maps fused from perfect scans of a synthetic room:
//! known offsets (±0.3 m, ±15°) recovered in 2D and 3D, the covariance convention, rejected
//! starts.

use super::test_scenes::{fused_map, Scene, Shot};
use super::*;
use crate::matching::{MatchResult, MatcherConfig, StabilizedScan};
use crate::scan::PlanarPose;

/// The start offsets tried (m, m, rad).
const OFFSETS: [(f64, f64, f64); 6] = [
    (0.3, 0.0, 0.0),
    (0.0, -0.3, 0.0),
    (0.0, 0.0, 0.2618),
    (0.0, 0.0, -0.2618),
    (0.3, -0.3, 0.2618),
    (-0.3, 0.3, -0.2618),
];

/// Map-building shots: three places, heights 0.6–1.79 m every centimetre.
fn shots() -> Vec<Shot> {
    (0..120)
        .map(|k| {
            let (x, y) = [(0.0, 0.0), (2.5, -1.5), (-2.0, 2.0)][k % 3];
            Shot::level(x, y, 0.3 * (k % 7) as f64, 0.6 + 0.01 * k as f64)
        })
        .collect()
}

fn recover<L: SdfLevel>(map: &SdfPyramid<L>, scene: &Scene, truth: &Shot) -> Vec<MatchResult> {
    let pts = scene.scan(truth, 1081, 0.0, 99);
    let scan = StabilizedScan {
        points_in_stabilized: &pts,
        z: truth.z,
    };
    let config = MatcherConfig::default();
    OFFSETS
        .iter()
        .map(|&(dx, dy, dyaw)| {
            let t = truth.pose;
            let start = PlanarPose::new(t.x + dx, t.y + dy, t.yaw + dyaw);
            let r = match_scan_sdf(map, &scan, &start, &config).unwrap();
            let err = (
                (r.pose.x - t.x).hypot(r.pose.y - t.y),
                (r.pose.yaw - t.yaw).abs(),
            );
            assert!(
                err.0 < 0.02 && err.1 < 0.5f64.to_radians(),
                "start {start:?}: {:?}, error {err:?}",
                r.pose
            );
            r
        })
        .collect()
}

fn check_result(r: &MatchResult) {
    let c = r.covariance;
    assert!((c - c.transpose()).norm() < 1e-15 && c.cholesky().is_some());
    assert!(r.final_residual < 0.02 && r.points_used > 300, "{r:?}");
}

#[test]
fn recovers_known_offsets_in_2d() {
    let scene = Scene::room(0.0);
    let map: SdfMap2 = fused_map(&scene, &shots()[..9], &SdfConfig::default());
    let truth = Shot::level(0.5, 0.3, 0.2, 1.0);
    recover(&map, &scene, &truth).iter().for_each(check_result);
}

#[test]
fn recovers_known_offsets_in_3d_with_a_leaning_wall_and_a_tilted_scan() {
    let scene = Scene::room(0.25);
    let map: SdfMap3 = fused_map(&scene, &shots(), &SdfConfig::default());
    let truth = Shot {
        roll: 0.04,
        pitch: -0.03,
        ..Shot::level(0.5, 0.3, 0.2, 1.234)
    };
    recover(&map, &scene, &truth).iter().for_each(check_result);
}

#[test]
fn rejected_starts_change_neither_pose_nor_map() {
    let scene = Scene::room(0.0);
    let map: SdfMap2 = fused_map(&scene, &shots()[..3], &SdfConfig::default());
    let before = map.clone();
    let pts = scene.scan(&Shot::level(0.5, 0.3, 0.2, 1.0), 541, 0.0, 1);
    let scan = StabilizedScan {
        points_in_stabilized: &pts,
        z: 1.0,
    };
    let config = MatcherConfig::default();
    let nan = PlanarPose::new(f64::NAN, 0.0, 0.0);
    assert!(match_scan_sdf(&map, &scan, &nan, &config).is_err());
    let empty = StabilizedScan {
        points_in_stabilized: &[],
        z: 1.0,
    };
    assert!(match_scan_sdf(&map, &empty, &PlanarPose::default(), &config).is_err());
    let bad = MatcherConfig {
        residual_sigma: Some(-1.0),
        ..config
    };
    assert!(match_scan_sdf(&map, &scan, &PlanarPose::default(), &bad).is_err());
    assert_eq!(map, before);
    // A scan far from anything the map knows leaves the start where it was.
    let far = PlanarPose::new(500.0, 500.0, 0.0);
    let r = match_scan_sdf(&map, &scan, &far, &MatcherConfig::default()).unwrap();
    assert_eq!((r.pose, r.points_used), (far, 0));
}
