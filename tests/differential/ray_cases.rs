//! computeRayKeys, castRay and the three iterators (with depth limits and key boxes).

use octomap_ref::RefOcTree;
use octoslam::octree::{InsertOptions, OcTree, OcTreeKey};
use rand::Rng;

use crate::gen;

fn built_pair(topic: u64, case: usize) -> (OcTree, RefOcTree, rand::rngs::StdRng) {
    let mut r = gen::rng(topic, case);
    let res = gen::resolution(&mut r);
    let mut ours = OcTree::new(res).unwrap();
    let mut theirs = RefOcTree::new(res);
    for _ in 0..r.random_range(1..3) {
        let origin = gen::point(&mut r, res, 0.5);
        let cloud = {
            let n = r.random_range(5..80);
            gen::cloud(&mut r, res, n, 2.5, false)
        };
        ours.insert_point_cloud(&cloud, origin, &InsertOptions::default());
        theirs.insert_point_cloud(&cloud, origin, -1.0, false, false);
    }
    (ours, theirs, r)
}

fn ray_keys_case(case: usize) {
    let mut r = gen::rng(5, case);
    let res = gen::resolution(&mut r);
    let ours = OcTree::new(res).unwrap();
    let theirs = RefOcTree::new(res);
    let mut ray = Vec::new();
    for _ in 0..10 {
        let span = if r.random_bool(0.8) { 3.0 } else { 40.0 };
        let (o, e) = (
            gen::wild_point(&mut r, res, span),
            gen::wild_point(&mut r, res, span),
        );
        let a = ours
            .compute_ray_keys(o, e, &mut ray)
            .ok()
            .map(|_| ray.iter().map(|k| k.0).collect::<Vec<_>>());
        assert_eq!(
            a,
            theirs.compute_ray_keys(o, e),
            "computeRayKeys case {case} res {res}: {o:?} -> {e:?}"
        );
    }
}

fn cast_case(case: usize) {
    let (ours, theirs, mut r) = built_pair(6, case);
    let res = ours.resolution();
    for _ in 0..10 {
        let o = gen::point(&mut r, res, 1.0);
        let d = gen::point(&mut r, res, 1.0);
        let ignore = r.random_bool(0.3);
        // Unlimited rays that ignore unknown space walk to the map border (65,535 cells).
        let max_range = if ignore && r.random_bool(0.8) {
            r.random_range(0.1..4.0)
        } else {
            gen::max_range(&mut r)
        };
        let (hit, end) = theirs.cast_ray(o, d, ignore, max_range);
        match ours.cast_ray(o, d, ignore, max_range) {
            Ok(c) => assert_eq!(
                (c.hit, c.end.map(f32::to_bits)),
                (hit, end.map(f32::to_bits)),
                "castRay case {case}: {o:?} dir {d:?} ignore {ignore} max {max_range}"
            ),
            // zero direction: OctoMap returns false (end may be the origin cell's center)
            Err(_) => assert!(
                !hit,
                "castRay case {case}: we refused {o:?} dir {d:?}, OctoMap hit"
            ),
        }
    }
}

fn iter_case(case: usize) {
    let (ours, theirs, mut r) = built_pair(7, case);
    let depth = [0u8, 16, 15, 14, 12, 8][r.random_range(0..6)];
    let a: Vec<_> = ours
        .iter_leafs(depth)
        .map(|n| (n.key.0, n.depth, n.value.to_bits()))
        .collect();
    let b: Vec<_> = theirs
        .leaf_nodes(depth)
        .iter()
        .map(|n| (n.key, n.depth, n.value.to_bits()))
        .collect();
    assert_eq!(a, b, "leaf iterator case {case} depth {depth}");
    let a: Vec<_> = ours.iter_tree(depth).map(|n| (n.key.0, n.depth)).collect();
    let b: Vec<_> = theirs
        .tree_nodes(depth)
        .iter()
        .map(|n| (n.key, n.depth))
        .collect();
    assert_eq!(a, b, "tree iterator case {case} depth {depth}");
    let ks = ours.key_space();
    for n in ours
        .iter_leafs(depth)
        .zip(theirs.leaf_nodes(depth))
        .take(20)
    {
        assert_eq!(
            n.0.center(ks).map(f64::to_bits),
            n.1.coord.map(f64::to_bits),
            "leaf center case {case}"
        );
        assert_eq!(
            n.0.size(ks).to_bits(),
            n.1.size.to_bits(),
            "leaf size case {case}"
        );
    }
    let (k1, k2) = (gen::key(&mut r, 40), gen::key(&mut r, 40));
    let lo = OcTreeKey(std::array::from_fn(|i| k1[i].min(k2[i])));
    let hi = OcTreeKey(std::array::from_fn(|i| k1[i].max(k2[i])));
    let a: Vec<_> = ours
        .iter_leafs_bbx(lo, hi, depth)
        .map(|n| (n.key.0, n.depth))
        .collect();
    let b: Vec<_> = theirs
        .leaf_bbx_nodes(lo.0, hi.0, depth)
        .iter()
        .map(|n| (n.key, n.depth))
        .collect();
    assert_eq!(
        a, b,
        "leaf_bbx iterator case {case} depth {depth} box {lo:?}..{hi:?}"
    );
}

#[test]
fn compute_ray_keys_matches_octomap() {
    let n = 1000 * crate::scale();
    (0..n).for_each(ray_keys_case);
    crate::report("computeRayKeys (x10 rays)", n);
}

#[test]
fn cast_ray_matches_octomap() {
    let n = 500 * crate::scale();
    (0..n).for_each(cast_case);
    crate::report("castRay (x10 rays)", n);
}

#[test]
fn iterators_match_octomap() {
    let n = 500 * crate::scale();
    (0..n).for_each(iter_case);
    crate::report("tree/leaf/leaf_bbx iterators", n);
}
