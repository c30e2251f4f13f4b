//! What the unknown-space widening of [`OctreeMap`] buys: convergence from far starts in an
//! extruded L-shaped room (walls off the 5 cm lattice), with and without widening.

use crate::scans::{scan, view};
use crate::worlds::{self, PLAN_SCAN_Z};
use octoslam::matching::octree_map::{OctreeMap, MAX_LATTICE_LEVEL};
use octoslam::matching::{match_scan, MatcherConfig, PlanarPose, StabilizedScan};
use octoslam::math::{Vec2, Vec3};
use octoslam::octree::{InsertOptions, OcTree, Point3f};
use octoslam_tools::sim::World;

/// The perfect planar scan at `pose` (up to 10 m).
fn planar_scan(world: &World, pose: &PlanarPose) -> Vec<Vec3> {
    scan(world, &view(pose.x, pose.y, pose.yaw, PLAN_SCAN_Z), 10.0)
}

/// A default-parameter 5 cm octree with the scans at `poses` inserted at 0.8 … 1.2 m.
fn room_tree(world: &World, poses: &[PlanarPose]) -> OcTree {
    let mut tree = OcTree::new(0.05).unwrap();
    for pose in poses {
        for z in [0.8, 0.9, 1.0, 1.1, 1.2] {
            let cloud: Vec<Point3f> = planar_scan(world, pose)
                .iter()
                .map(|d| pose.transform(d, z))
                .map(|p| [p.x as f32, p.y as f32, p.z as f32])
                .collect();
            let origin = [pose.x as f32, pose.y as f32, z as f32];
            tree.insert_point_cloud(&cloud, origin, &InsertOptions::default());
        }
    }
    tree
}

const STARTS: u32 = 8;

/// Damped GN: hector's undamped steps 2-cycle by centimetres on the octree
/// (`MatcherConfig::backtracking`).
fn config() -> MatcherConfig {
    MatcherConfig {
        backtracking: true,
        fine_iterations: 10,
        coarse_iterations: 6,
        ..MatcherConfig::hector()
    }
}

/// Successful matches (< 2 cm, < 0.01 rad) out of starts on rings of growing radius.
fn successes(tree: &OcTree, world: &World, widen: bool, radius: f64) -> usize {
    let map = OctreeMap::new(tree, 3).unwrap();
    let map = if widen {
        map.with_widening(MAX_LATTICE_LEVEL)
    } else {
        map
    };
    let truth = PlanarPose::new(1.8, 1.2, 0.5);
    let points = planar_scan(world, &truth);
    let scan = StabilizedScan {
        points_in_stabilized: &points,
        z: 1.0,
    };
    (0..STARTS)
        .filter(|i| {
            let a = f64::from(*i) * std::f64::consts::TAU / f64::from(STARTS);
            let dyaw = if i % 2 == 0 { 0.15 } else { -0.15 };
            let start = PlanarPose::new(
                truth.x + radius * a.cos(),
                truth.y + radius * a.sin(),
                truth.yaw + dyaw,
            );
            let r = match_scan(&map, &scan, &start, &config()).unwrap();
            let err = (r.pose.x - truth.x).hypot(r.pose.y - truth.y);
            err < 0.025 && (r.pose.yaw - truth.yaw).abs() < 0.005
        })
        .count()
}

#[test]
fn widening_widens_the_basin_of_attraction() {
    let world = worlds::l_room(Vec2::new(-1.013, -1.021));
    let poses = [
        PlanarPose::new(1.0, 1.0, 0.3),
        PlanarPose::new(4.0, 0.8, 2.0),
        PlanarPose::new(1.2, 4.0, -1.2),
    ];
    let tree = room_tree(&world, &poses);
    let mut table = String::new();
    let (mut plain_total, mut wide_total) = (0, 0);
    for radius in [0.3, 0.6, 0.8] {
        let (plain, wide) = (
            successes(&tree, &world, false, radius),
            successes(&tree, &world, true, radius),
        );
        table += &format!("start offset {radius:.1} m, yaw ±0.15: plain {plain}/{STARTS}, widened {wide}/{STARTS}\n");
        if radius <= 0.3 {
            assert_eq!((plain, wide), (STARTS as usize, STARTS as usize), "{table}");
        }
        (plain_total, wide_total) = (plain_total + plain, wide_total + wide);
    }
    println!("{table}");
    assert!(wide_total > plain_total, "{table}");
}
