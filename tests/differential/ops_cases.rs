//! Random sequences of updateNode / setNodeValue / deleteNode / prune / expand /
//! toMaxLikelihood / updateInnerOccupancy with change detection on.

use octomap_ref::RefOcTree;
use octoslam::octree::{OcTree, OcTreeKey};
use rand::rngs::StdRng;
use rand::Rng;

use crate::compare::{assert_same, assert_same_nodes};
use crate::gen;

/// Nodes `expand()` would create: Σ over leaves of 8^(16 - depth).
fn expanded_size(t: &OcTree) -> u64 {
    t.leaf_depth_histogram()
        .iter()
        .enumerate()
        .map(|(d, &n)| n as u64 * 8u64.pow(16 - d as u32))
        .sum()
}

fn delta(r: &mut StdRng) -> f32 {
    match r.random_range(0..5) {
        0 => 0.847_297_9,
        1 => -0.405_465_1,
        2 => 0.0,
        _ => r.random_range(-3.0..3.0),
    }
}

fn step(r: &mut StdRng, ours: &mut OcTree, theirs: &mut RefOcTree, spread: u16) -> String {
    let key = gen::key(r, spread);
    let lazy = r.random_bool(0.15);
    match r.random_range(0..100) {
        0..=44 => {
            let d = delta(r);
            let a = ours.update_node(key, d, lazy);
            let b = theirs.update_node_key(key.0, d, lazy).unwrap();
            assert_eq!(a.to_bits(), b.to_bits(), "updateNode return value");
            format!("updateNode({key:?}, {d}, {lazy})")
        }
        45..=59 => {
            let v = r.random_range(-4.0..4.0);
            let a = ours.set_node_value(key, v, lazy).unwrap();
            let b = theirs.set_node_value_key(key.0, v, lazy).unwrap();
            assert_eq!(a.to_bits(), b.to_bits(), "setNodeValue return value");
            format!("setNodeValue({key:?}, {v}, {lazy})")
        }
        60..=74 => delete(r, ours, theirs, key),
        75..=81 => {
            ours.prune();
            theirs.prune();
            "prune".into()
        }
        82..=86 => {
            ours.update_inner_occupancy();
            theirs.update_inner_occupancy();
            "updateInnerOccupancy".into()
        }
        87..=90 => {
            ours.to_max_likelihood();
            theirs.to_max_likelihood();
            "toMaxLikelihood".into()
        }
        91..=94 if expanded_size(ours) < 20_000 => {
            ours.expand();
            theirs.expand();
            "expand".into()
        }
        95 => {
            ours.clear();
            theirs.clear();
            "clear".into()
        }
        _ => {
            let (a, b) = (
                ours.search(key, 0).map(|f| f.value.to_bits()),
                theirs.search_key(key.0, 0).map(f32::to_bits),
            );
            assert_eq!(a, b, "search({key:?})");
            let d = r.random_range(1..=16);
            let (a, b) = (
                ours.search(key, d).map(|f| f.value.to_bits()),
                theirs.search_key(key.0, d).map(f32::to_bits),
            );
            assert_eq!(a, b, "search({key:?}, {d})");
            "search".into()
        }
    }
}

/// True when OctoMap's Debian build can delete the node at (`key`, `depth`) without tripping
/// the `children == NULL` assert in its node destructor: the node must be childless (and never
/// have had children, which a childless node reached here cannot have), and the deletion must
/// not cascade, i.e. its parent keeps another child (or is the root).
fn safe_to_delete(t: &OcTree, key: OcTreeKey, depth: u8) -> bool {
    let d = if depth == 0 { 16 } else { depth };
    match t.search(key, d) {
        None => true,
        Some(f) if f.depth < d => true, // a pruned ancestor gets expanded: siblings appear
        Some(f) if f.has_children => false,
        Some(_) if d == 1 => true,
        Some(_) => {
            let bit = 16 - u32::from(d);
            let siblings = (0..8u16).filter(|i| {
                let k = OcTreeKey(std::array::from_fn(|a| {
                    (key[a] & !(1 << bit)) | (((i >> a) & 1) << bit)
                }));
                t.search(k, d).is_some_and(|g| g.depth == d)
            });
            siblings.count() >= 2
        }
    }
}

fn delete(r: &mut StdRng, ours: &mut OcTree, theirs: &mut RefOcTree, key: OcTreeKey) -> String {
    let depth = [0, 16, 15, 14, 13][r.random_range(0..5)];
    if !safe_to_delete(ours, key, depth) {
        return "skip delete that would abort OctoMap".into();
    }
    let a = ours.delete_node(key, depth);
    let b = theirs.delete_node_key(key.0, depth);
    assert_eq!(a, b, "deleteNode({key:?}, {depth}) result");
    format!("deleteNode({key:?}, {depth})")
}

fn sorted_changes(t: &OcTree) -> Vec<([u16; 3], bool)> {
    let mut v: Vec<_> = t.changed_keys().iter().map(|(k, &b)| (k.0, b)).collect();
    v.sort();
    v
}

fn ops_case(case: usize) {
    let mut r = gen::rng(4, case);
    let res = gen::resolution(&mut r);
    let mut ours = OcTree::new(res).unwrap();
    let mut theirs = RefOcTree::new(res);
    ours.enable_change_detection(true);
    theirs.enable_change_detection(true);
    let spread = [2u16, 4, 8, 64][r.random_range(0..4)];
    let mut log = Vec::new();
    for _ in 0..r.random_range(5..60) {
        log.push(step(&mut r, &mut ours, &mut theirs, spread));
        assert_eq!(ours.size(), theirs.size(), "ops case {case} after {log:?}");
        assert_same_nodes(
            &ours,
            &theirs,
            &format!("ops case {case} after {}", log.last().unwrap()),
        );
        assert_eq!(
            sorted_changes(&ours),
            theirs.changed_keys(),
            "ops case {case}: changed keys after {log:?}"
        );
    }
    assert_same(&ours, &theirs, &format!("ops case {case} res {res}"));
}

#[test]
fn node_operations_match_octomap() {
    let n = 3000 * crate::scale();
    (0..n).for_each(ops_case);
    crate::report("update/set/delete/prune/expand/ML", n);
}
