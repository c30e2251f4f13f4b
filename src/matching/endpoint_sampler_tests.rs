//! Tests of [`super::with_sampler`]: the claims cover every endpoint once, and two threads give
//! the normal equations, the occupancy fit and the whole match of one thread bit for bit.

use super::*;
use crate::matching::gauss_newton::sampled_normal_equations;
use crate::matching::octree_map::OctreeMap;
use crate::matching::quality::sampled_occupancy_fit;
use crate::matching::{match_scan, MatcherConfig};
use crate::octree::{InsertOptions, OcTree, Point3f};

/// Claims from both ends, interleaved as two threads might, split `[0, n)` at one point: the
/// front's chunks are consecutive from 0, the back's from `n` down, and they meet there.
#[test]
fn claims_cover_every_endpoint_once() {
    for (n, fronts_per_back) in [(100, 1), (100, 3), (64, 0), (1000, 5), (17, 1)] {
        let helper = Helper::new(n);
        helper.worker.get_or_init(thread::current);
        let job = helper.post(PlanarPose::default(), 0);
        let (mut front, mut back) = (Vec::new(), Vec::new());
        'claiming: loop {
            for _ in 0..fronts_per_back {
                match helper.claim_front(job) {
                    Some(chunk) => front.push(chunk),
                    None => break 'claiming,
                }
            }
            match helper.claim_back(job) {
                Some(chunk) => back.push(chunk),
                None => break,
            }
        }
        while let Some(chunk) = helper.claim_front(job) {
            front.push(chunk);
        }
        let meet = helper.meeting_point();
        let mut next = 0;
        for &(from, to) in &front {
            assert_eq!((from, from < to), (next, true), "n {n}");
            next = to;
        }
        assert_eq!(next, meet, "n {n}");
        let mut next = n;
        for &(from, to) in &back {
            assert_eq!((to, from < to), (next, true), "n {n}");
            next = from;
        }
        assert_eq!(next, meet, "n {n}");
        // A stale request claims nothing.
        let later = helper.post(PlanarPose::default(), 0);
        assert!(helper.claim_back(job).is_none());
        assert!(helper.claim_front(later).is_some());
    }
}

/// A room of noisy walls, mapped from a few origins, and a scan of it from the first.
fn room() -> (OcTree, Vec<Vec3>) {
    let mut tree = OcTree::new(0.05).unwrap();
    let beam = |k: usize, noise: f64| {
        let a = k as f64 * 0.004 - 2.2;
        let (s, c) = a.sin_cos();
        let r = (3.0 / c.abs().max(1e-3)).min(4.0 / s.abs().max(1e-3)) + noise;
        Vec3::new(r * c, r * s, 0.02 * (k % 7) as f64)
    };
    for (i, origin) in [[0.0f32, 0.0, 0.3], [0.2, -0.1, 0.3], [-0.3, 0.2, 0.35]]
        .iter()
        .enumerate()
    {
        let cloud: Vec<Point3f> = (0..1100)
            .map(|k| {
                let p = beam(k, 0.01 * ((k * 7 + i) % 5) as f64);
                [p.x as f32, p.y as f32, p.z as f32 + 0.3]
            })
            .collect();
        tree.insert_point_cloud(&cloud, *origin, &InsertOptions::default());
    }
    let scan = (0..1081).map(|k| beam(k, 0.003 * (k % 3) as f64)).collect();
    (tree, scan)
}

fn map_of(tree: &OcTree) -> OctreeMap<'_> {
    OctreeMap::new(tree, 3).unwrap().with_z_interpolation(true)
}

/// Every evaluation of a match on two threads (whichever thread samples which endpoints) gives
/// the equations and fits of one thread, bit for bit, the caches of both maps warm or cold.
#[test]
fn two_threads_give_the_same_sums() {
    let (tree, points) = room();
    let scan = StabilizedScan {
        points_in_stabilized: &points,
        z: 0.3,
    };
    let poses: Vec<PlanarPose> = (0..40)
        .map(|i| {
            let f = i as f64;
            PlanarPose::new(
                0.01 * (f * 0.7).sin(),
                -0.02 * (f * 0.3).cos(),
                0.01 * f.sin(),
            )
        })
        .collect();
    let (serial_map, split_map) = (map_of(&tree), map_of(&tree));
    for round in 0..3 {
        SKIP_MATCHES.store(0, Ordering::Relaxed);
        with_sampler(&serial_map, &scan, 1, |serial| {
            with_sampler(&split_map, &scan, 2, |split| {
                assert!(split.helper.is_some(), "a helper is started");
                for (i, pose) in poses.iter().enumerate() {
                    let level = (i + round) % 3;
                    let one = sampled_normal_equations(serial, pose, level);
                    let two = sampled_normal_equations(split, pose, level);
                    assert_eq!(one, two, "round {round}, pose {i}");
                    assert!(one.points_informative > 100);
                    let fit = sampled_occupancy_fit(serial, pose, 0);
                    assert_eq!(fit, sampled_occupancy_fit(split, pose, 0));
                }
            })
        });
    }
}

/// A whole match from an offset start, on one thread and on two.
#[test]
fn two_threads_give_the_same_match() {
    let (tree, points) = room();
    let scan = StabilizedScan {
        points_in_stabilized: &points,
        z: 0.3,
    };
    let start = PlanarPose::new(0.06, -0.04, 0.03);
    let one = MatcherConfig {
        threads: 1,
        ..MatcherConfig::default()
    };
    let two = MatcherConfig {
        threads: 2,
        ..one.clone()
    };
    for _ in 0..5 {
        SKIP_MATCHES.store(0, Ordering::Relaxed);
        let a = match_scan(&map_of(&tree), &scan, &start, &one).unwrap();
        let b = match_scan(&map_of(&tree), &scan, &start, &two).unwrap();
        assert_eq!(a, b);
        // Registered towards the truth (the origin) from 7.2 cm off.
        assert!(a.pose.x.hypot(a.pose.y) < 0.036, "{:?}", a.pose);
    }
    let bad = MatcherConfig { threads: 3, ..one };
    assert!(bad.validate().is_err());
}
