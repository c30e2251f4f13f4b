//! Exact comparison of our tree with the reference tree.

use octomap_ref::RefOcTree;
use octoslam::octree::OcTree;

/// Asserts node-by-node equality (pre-order: key, depth, f32 bits), sizes, leaf counts, metric
/// bounds, memory figures and `.bt`/`.ot` bytes.
pub fn assert_same(ours: &OcTree, theirs: &RefOcTree, ctx: &str) {
    assert_eq!(ours.size(), theirs.size(), "{ctx}: size");
    assert_same_nodes(ours, theirs, ctx);
    assert_eq!(
        ours.num_leaf_nodes(),
        theirs.num_leaf_nodes(),
        "{ctx}: leafs"
    );
    assert_eq!(
        ours.memory_usage(),
        theirs.memory_usage(),
        "{ctx}: memoryUsage"
    );
    assert_eq!(
        bits3(ours.metric_min()),
        bits3(theirs.metric_min()),
        "{ctx}: metric min"
    );
    assert_eq!(
        bits3(ours.metric_max()),
        bits3(theirs.metric_max()),
        "{ctx}: metric max"
    );
    assert!(
        ours.write_ot() == theirs.write_ot(),
        "{ctx}: .ot bytes differ"
    );
    assert!(
        ours.write_bt_const() == theirs.write_binary_const(),
        "{ctx}: .bt (const) bytes differ"
    );
}

/// Asserts identical pre-order node sequences.
pub fn assert_same_nodes(ours: &OcTree, theirs: &RefOcTree, ctx: &str) {
    let a: Vec<_> = ours
        .iter_tree(0)
        .map(|n| (n.key.0, n.depth, n.value.to_bits()))
        .collect();
    let b: Vec<_> = theirs
        .tree_nodes(0)
        .iter()
        .map(|n| (n.key, n.depth, n.value.to_bits()))
        .collect();
    if a != b {
        let first = a
            .iter()
            .zip(&b)
            .position(|(x, y)| x != y)
            .unwrap_or(a.len().min(b.len()));
        panic!(
            "{ctx}: node sequences differ at {first} (ours {} nodes, OctoMap {}): ours {:?} vs {:?}",
            a.len(),
            b.len(),
            a.get(first),
            b.get(first)
        );
    }
}

fn bits3(v: [f64; 3]) -> [u64; 3] {
    v.map(f64::to_bits)
}
