//! insertPointCloud (maxrange, discretize, lazy, BBX, change detection), insertPointCloudRays
//! and insertRay on random clouds.

use octomap_ref::RefOcTree;
use octoslam::octree::{probability, InsertOptions, OcTree, Point3f};
use rand::rngs::StdRng;
use rand::Rng;

use crate::compare::{assert_same, assert_same_nodes};
use crate::gen;

fn pair(res: f64, r: &mut StdRng) -> (OcTree, RefOcTree) {
    let mut ours = OcTree::new(res).unwrap();
    let mut theirs = RefOcTree::new(res);
    if r.random_bool(0.2) {
        let (hit, miss) = (r.random_range(0.55..0.95), r.random_range(0.05..0.45));
        let (cmin, cmax) = (r.random_range(0.05..0.3), r.random_range(0.7..0.99));
        let p = ours.params_mut();
        p.set_prob_hit(hit).unwrap();
        p.set_prob_miss(miss).unwrap();
        p.set_clamping_thres_min(cmin).unwrap();
        p.set_clamping_thres_max(cmax).unwrap();
        theirs.set_prob_hit(hit);
        theirs.set_prob_miss(miss);
        theirs.set_clamping_thres_min(cmin);
        theirs.set_clamping_thres_max(cmax);
    }
    (ours, theirs)
}

fn finite_only(points: &[Point3f]) -> Vec<Point3f> {
    points
        .iter()
        .copied()
        .filter(|p| p.iter().all(|c| c.is_finite()))
        .collect()
}

fn sorted_changes(t: &OcTree) -> Vec<([u16; 3], bool)> {
    let mut v: Vec<_> = t.changed_keys().iter().map(|(k, &b)| (k.0, b)).collect();
    v.sort();
    v
}

fn one_cloud_case(case: usize) {
    let mut r = gen::rng(1, case);
    let res = gen::resolution(&mut r);
    let (mut ours, mut theirs) = pair(res, &mut r);
    let detect = r.random_bool(0.3);
    ours.enable_change_detection(detect);
    theirs.enable_change_detection(detect);
    for scan in 0..r.random_range(1..4) {
        let origin = if r.random_bool(0.1) {
            gen::odd_point(&mut r, res, 2.0)
        } else {
            gen::point(&mut r, res, 1.0)
        };
        let n = r.random_range(1..40);
        let span = if r.random_bool(0.6) { 1.0 } else { 3.0 };
        let wild = r.random_bool(0.5);
        let cloud = gen::cloud(&mut r, res, n, span, wild);
        let max_range = gen::max_range(&mut r);
        let opts = InsertOptions {
            max_range,
            lazy: r.random_bool(0.2),
            discretize: r.random_bool(0.3),
        };
        ours.insert_point_cloud(&cloud, origin, &opts);
        // OctoMap's discretized path turns NaN/inf points into the origin cell (an undefined
        // cast); we skip them, so the reference gets the finite points only there.
        let theirs_cloud = if opts.discretize {
            finite_only(&cloud)
        } else {
            cloud.clone()
        };
        theirs.insert_point_cloud(
            &theirs_cloud,
            origin,
            opts.max_range,
            opts.lazy,
            opts.discretize,
        );
        if opts.lazy {
            ours.update_inner_occupancy();
            theirs.update_inner_occupancy();
            if r.random_bool(0.5) {
                ours.prune();
                theirs.prune();
            }
        }
        let ctx = format!("cloud case {case} scan {scan} res {res} {opts:?} origin {origin:?}");
        assert_eq!(ours.size(), theirs.size(), "{ctx}: size");
        assert_same_nodes(&ours, &theirs, &ctx);
        if detect {
            assert_eq!(
                sorted_changes(&ours),
                theirs.changed_keys(),
                "{ctx}: changed keys"
            );
            if r.random_bool(0.5) {
                ours.reset_change_detection();
                theirs.reset_change_detection();
            }
        }
    }
    assert_same(
        &ours,
        &theirs,
        &format!("cloud case {case} before writeBinary"),
    );
    assert!(
        ours.write_bt() == theirs.write_binary(),
        "cloud case {case}: writeBinary bytes"
    );
    assert_same(
        &ours,
        &theirs,
        &format!("cloud case {case} after writeBinary"),
    );
}

fn bbx_case(case: usize) {
    let mut r = gen::rng(2, case);
    let res = gen::resolution(&mut r);
    let (mut ours, mut theirs) = pair(res, &mut r);
    let origin = gen::point(&mut r, res, 2.0);
    // a box around the origin most of the time (so rays cross its faces), anywhere otherwise
    let (a, b) = if r.random_bool(0.8) {
        let s: [f32; 6] = std::array::from_fn(|_| r.random_range(0.05..2.0));
        (
            std::array::from_fn(|i| origin[i] - s[i]),
            std::array::from_fn(|i| origin[i] + s[i + 3]),
        )
    } else {
        (gen::point(&mut r, res, 1.5), gen::point(&mut r, res, 1.5))
    };
    let lo: Point3f = std::array::from_fn(|i| a[i].min(b[i]));
    let hi: Point3f = std::array::from_fn(|i| a[i].max(b[i]));
    ours.set_bbx(lo, hi).unwrap();
    theirs.set_bbx_min(lo);
    theirs.set_bbx_max(hi);
    theirs.use_bbx_limit(true);
    let cloud = {
        let n = r.random_range(1..50);
        gen::cloud(&mut r, res, n, 3.0, false)
    };
    let max_range = gen::max_range(&mut r);
    ours.insert_point_cloud(
        &cloud,
        origin,
        &InsertOptions {
            max_range,
            ..Default::default()
        },
    );
    theirs.insert_point_cloud(&cloud, origin, max_range, false, false);
    assert_same(
        &ours,
        &theirs,
        &format!("bbx case {case} res {res} box {lo:?}..{hi:?}"),
    );
}

fn rays_case(case: usize) {
    let mut r = gen::rng(3, case);
    let res = gen::resolution(&mut r);
    let (mut ours, mut theirs) = pair(res, &mut r);
    let origin = gen::point(&mut r, res, 1.0);
    let cloud = {
        let n = r.random_range(1..30);
        let mut c = gen::cloud(&mut r, res, n, 2.0, false);
        if r.random_bool(0.3) {
            c.push(gen::odd_point(&mut r, res, 2.0));
        }
        c
    };
    ours.insert_point_cloud_rays(&cloud, origin, false);
    theirs.insert_point_cloud_rays(&cloud, origin, -1.0, false);
    for _ in 0..r.random_range(0..10) {
        let end = gen::odd_point(&mut r, res, 2.0);
        let max_range = gen::max_range(&mut r);
        let ok_ours = ours.insert_ray(origin, end, max_range, false).is_ok();
        let ok_theirs = theirs.insert_ray(origin, end, max_range, false);
        assert_eq!(
            ok_ours, ok_theirs,
            "rays case {case}: insertRay result for {end:?}"
        );
    }
    assert_same(&ours, &theirs, &format!("rays case {case} res {res}"));
}

#[test]
fn insert_point_cloud_matches_octomap() {
    let n = 2500 * crate::scale();
    (0..n).for_each(one_cloud_case);
    crate::report("insertPointCloud", n);
}

#[test]
fn bbx_insertion_matches_octomap_1_9_7() {
    let n = 1000 * crate::scale();
    (0..n).for_each(bbx_case);
    crate::report("insertPointCloud+BBX", n);
}

#[test]
fn insert_rays_match_octomap() {
    let n = 1000 * crate::scale();
    (0..n).for_each(rays_case);
    crate::report("insertPointCloudRays/insertRay", n);
}

fn far_case(case: usize) {
    let mut r = gen::rng(11, case);
    let res = gen::resolution(&mut r);
    let (mut ours, mut theirs) = pair(res, &mut r);
    let origin = gen::point(&mut r, res, 1.0);
    let cloud: Vec<Point3f> = (0..r.random_range(1..4))
        .map(|_| gen::wild_point_far(&mut r, res, 3.0, 1))
        .collect();
    let max_range = gen::max_range(&mut r);
    let discretize = r.random_bool(0.3);
    ours.insert_point_cloud(
        &cloud,
        origin,
        &InsertOptions {
            max_range,
            lazy: false,
            discretize,
        },
    );
    theirs.insert_point_cloud(&cloud, origin, max_range, false, discretize);
    assert_same(
        &ours,
        &theirs,
        &format!("far case {case} res {res} {cloud:?}"),
    );
}

#[test]
fn far_points_match_octomap() {
    let n = 200 * crate::scale();
    (0..n).for_each(far_case);
    crate::report("insertPointCloud far points", n);
}

/// A per-scan sensor model (docs/design.md §4.6, eq. (57)): each scan's batch prepared with
/// the tree's own log-odds and re-weighted to a share of them (`PreparedInsert::set_log_odds`)
/// builds liboctomap's tree when liboctomap is given those shares' probabilities
/// (`setProbHit` / `setProbMiss`) before each `insertPointCloud`.
fn per_scan_model_case(case: usize) {
    let mut r = gen::rng(12, case);
    let res = gen::resolution(&mut r);
    let mut ours = OcTree::new(res).unwrap();
    let mut theirs = RefOcTree::new(res);
    let p = *ours.params();
    let opts = InsertOptions::default();
    for scan in 0..r.random_range(2..8) {
        let origin = gen::point(&mut r, res, 1.0);
        let n = r.random_range(1..40);
        let cloud: Vec<Point3f> = (0..n).map(|_| gen::point(&mut r, res, 1.0)).collect();
        let share = r.random_range(1.0 / 32.0..=1.0);
        let hit = probability(share * p.prob_hit_log as f64);
        let miss = probability(share * p.prob_miss_log as f64);
        let mut scaled = p;
        scaled.set_prob_hit(hit).unwrap();
        scaled.set_prob_miss(miss).unwrap();
        let mut prepared = ours
            .try_prepare_insert(&cloud, origin, &opts, false)
            .unwrap();
        prepared.set_log_odds(scaled.prob_hit_log, scaled.prob_miss_log);
        ours.apply_prepared(&prepared, false);
        theirs.set_prob_hit(hit);
        theirs.set_prob_miss(miss);
        theirs.insert_point_cloud(&cloud, origin, -1.0, false, false);
        assert_same(
            &ours,
            &theirs,
            &format!("per-scan model case {case} scan {scan}"),
        );
    }
}

#[test]
fn a_per_scan_sensor_model_matches_octomap() {
    let n = 300 * crate::scale();
    (0..n).for_each(per_scan_model_case);
    crate::report("insertPointCloud, per-scan prob_hit / prob_miss", n);
}
