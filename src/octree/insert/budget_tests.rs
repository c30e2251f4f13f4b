//! Tests of `budget`: checked insertion equals unchecked within the budget, and refuses
//! kilometre-far clouds and a full tree without changing it.

use super::*;
use std::time::Instant;

fn ring(n: usize, r: f32) -> Vec<Point3f> {
    (0..n)
        .map(|i| {
            let a = i as f32 / n as f32 * std::f32::consts::TAU;
            [r * a.cos(), r * a.sin(), 0.3 * (i % 3) as f32]
        })
        .collect()
}

#[test]
fn within_the_budget_the_tree_is_the_unchecked_one() {
    let opts = InsertOptions::default();
    let (mut a, mut b) = (OcTree::new(0.05).unwrap(), OcTree::new(0.05).unwrap());
    for k in 0..4 {
        let origin = [0.1 * k as f32, 0.0, 0.2];
        let cloud = ring(720, 4.0 + k as f32);
        let sa = a.insert_point_cloud(&cloud, origin, &opts);
        let sb = b.try_insert_point_cloud(&cloud, origin, &opts).unwrap();
        assert_eq!(sa, sb);
        let up = a.compute_update(&cloud, origin, &opts);
        assert_eq!(up, b.try_compute_update(&cloud, origin, &opts).unwrap());
    }
    assert!(a == b);
    let failed = b
        .try_insert_point_cloud_rays(&ring(30, 2.0), [0.0; 3], false)
        .unwrap();
    assert_eq!(
        failed,
        a.insert_point_cloud_rays(&ring(30, 2.0), [0.0; 3], false)
    );
    assert!(a == b);
}

#[test]
fn kilometre_far_endpoints_are_refused_quickly() {
    let mut tree = OcTree::new(0.05).unwrap();
    tree.set_max_memory_bytes(256 << 20);
    let far = ring(100_000, 1500.0);
    let start = Instant::now();
    let e = tree
        .try_insert_point_cloud(&far, [0.0; 3], &InsertOptions::default())
        .unwrap_err();
    assert!(matches!(e, Error::OverBudget(_)), "{e}");
    assert!(e.to_string().contains("max_memory_bytes"), "{e}");
    assert!(start.elapsed().as_secs_f64() < 1.0);
    assert!(tree.is_empty());
    // Ray by ray, the tree grows up to its budget and no further.
    tree.set_max_memory_bytes(16 << 20);
    let start = Instant::now();
    let e = tree
        .try_insert_point_cloud_rays(&far, [0.0; 3], false)
        .unwrap_err();
    assert!(matches!(e, Error::OverBudget(_)), "{e}");
    assert!(tree.heap_bytes() <= 16 << 20);
    assert!(tree.is_empty(), "refused before the first ray");
    // A budget the cloud's cells fit in as nodes: rays go in until one could exceed it.
    let few = ring(10, 1500.0);
    tree.set_max_memory_bytes(40 << 20);
    let e = tree
        .try_insert_point_cloud_rays(&few, [0.0; 3], false)
        .unwrap_err();
    assert!(
        e.to_string().starts_with("over the memory budget: ray "),
        "{e}"
    );
    assert!(tree.heap_bytes() <= 40 << 20);
    assert!(start.elapsed().as_secs_f64() < 5.0);
}

#[test]
fn a_full_tree_refuses_growth_and_stays_as_it_was() {
    let opts = InsertOptions::default();
    let mut tree = OcTree::new(0.05).unwrap();
    tree.try_insert_point_cloud(&ring(360, 3.0), [0.0; 3], &opts)
        .unwrap();
    tree.set_max_memory_bytes(tree.heap_bytes() as u64 + 4096);
    let before = tree.clone();
    let e = tree
        .try_insert_point_cloud(&ring(360, 6.0), [0.0, 0.0, 1.0], &opts)
        .unwrap_err();
    assert!(matches!(e, Error::OverBudget(_)), "{e}");
    assert!(tree == before);
    let up = tree.compute_update(&ring(360, 6.0), [0.0, 0.0, 1.0], &opts);
    assert!(tree.try_apply_update(&up, false).is_err());
    assert!(tree == before);
}
