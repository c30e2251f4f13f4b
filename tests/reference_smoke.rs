//! Smoke test of the liboctomap reference binding against verified examples of the semantics in
//! docs/octomap-compat.md §2–§7 and the golden files in tests/data (see tests/data/README.md).
#![cfg(feature = "octomap-reference")]

use octomap_ref::{
    graph_read, graph_write, pose_inv, pose_transform, RefGraph, RefOcTree, RefScanNode,
};

const TINY_BT: &[u8] = include_bytes!("data/tiny.bt");
const TINY_OT: &[u8] = include_bytes!("data/tiny.ot");
const C: u16 = 32768;

/// `tiny` (docs/octomap-compat.md §13.1): res 0.1, one hit at (0.05, 0.05, 0.05), one miss at
/// (-0.05, 0.05, 0.05).
fn tiny() -> RefOcTree {
    let mut t = RefOcTree::new(0.1);
    assert!(t
        .update_node_point([0.05, 0.05, 0.05], true, false)
        .is_some());
    assert!(t
        .update_node_point([-0.05, 0.05, 0.05], false, false)
        .is_some());
    t
}

/// Keys given relative to the center key 32768, as docs/octomap-compat.md §6.1 writes them.
fn keys(rel: &[[i32; 3]]) -> Vec<[u16; 3]> {
    rel.iter()
        .map(|k| k.map(|c| (i32::from(C) + c) as u16))
        .collect()
}

#[test]
fn tiny_writes_the_golden_bt_and_ot_bytes() {
    let t = tiny();
    assert_eq!(t.size(), 33);
    assert_eq!(t.calc_num_nodes(), 33);
    assert_eq!(t.num_leaf_nodes(), 2);
    assert_eq!(t.memory_usage(), 320 + 16 * 33 + 64 * 31);
    assert_eq!(t.write_binary_const(), TINY_BT);
    assert_eq!(t.write_ot(), TINY_OT);
}

#[test]
fn tiny_metric_extent() {
    let t = tiny();
    let (min, max) = (t.metric_min(), t.metric_max());
    for (got, want) in min.iter().chain(&max).zip([-0.1, 0.0, 0.0, 0.1, 0.1, 0.1]) {
        assert!((got - want).abs() < 1e-12, "min {min:?} max {max:?}");
    }
    let size = t.metric_size();
    assert!((t.volume() - size[0] * size[1] * size[2]).abs() < 1e-15);
    assert!(t.memory_full_grid() > 0);
}

#[test]
fn golden_files_read_back() {
    let t = tiny();
    let from_ot = RefOcTree::read_ot(TINY_OT).expect("tiny.ot reads");
    assert!(from_ot.eq(&t));
    // .bt stores only the ML state, so values differ from `t`, but the bytes round trip.
    let from_bt = RefOcTree::read_binary(TINY_BT, 0.5).expect("tiny.bt reads");
    assert_eq!(from_bt.resolution(), 0.1);
    assert_eq!(from_bt.size(), 33);
    assert_eq!(from_bt.write_binary_const(), TINY_BT);
    assert!(!from_bt.eq(&t));
}

#[test]
fn non_octree_ot_is_an_error_naming_its_type() {
    let color = b"# Octomap OcTree file\n#\nid ColorOcTree\nsize 0\nres 0.1\ndata\n";
    let err = RefOcTree::read_ot(color).expect_err("ColorOcTree is not an OcTree");
    assert!(err.contains("ColorOcTree"), "{err}");
    assert!(RefOcTree::read_binary(&TINY_BT[..TINY_BT.len() - 4], 0.1).is_err());
}

#[test]
fn iterator_counts_and_records() {
    let t = tiny();
    assert_eq!(t.tree_nodes(0).len(), 33);
    assert_eq!(t.tree_nodes(8).len(), 17);
    assert_eq!(t.leaf_nodes(8).len(), 2);
    let leaves = t.leaf_nodes(0);
    assert_eq!(leaves.len(), 2);
    // Pre-order, children 0..7: the free leaf (child 6 of the root) comes first.
    assert_eq!(leaves[0].key, [C - 1, C, C]);
    assert_eq!(leaves[1].key, [C, C, C]);
    assert_eq!(leaves[1].depth, 16);
    assert_eq!(leaves[1].size, 0.1);
    assert_eq!(leaves[1].coord, [0.05, 0.05, 0.05]);
    assert_eq!(leaves[1].value.to_bits(), 0x3F58_E883);
    let bbx = t.leaf_bbx_nodes([C, C, C], [C + 5, C + 5, C + 5], 0);
    assert_eq!(bbx, vec![leaves[1]]);
    let root = t.tree_nodes(0)[0];
    assert_eq!((root.key, root.depth), ([C, C, C], 0));
}

#[test]
fn default_log_odds_bit_patterns() {
    let key = [C, C, C];
    let mut t = RefOcTree::new(0.1);
    t.update_node_point([0.05, 0.05, 0.05], true, false);
    assert_eq!(t.search_key(key, 0).map(f32::to_bits), Some(0x3F58_E883)); // prob_hit 0.7
    for _ in 0..10 {
        t.update_node_point([0.05, 0.05, 0.05], true, false);
    }
    assert_eq!(t.search_key(key, 0).map(f32::to_bits), Some(0x4060_B4BA)); // clamp max 0.971
    let mut t = RefOcTree::new(0.1);
    t.update_node_point([0.05, 0.05, 0.05], false, false);
    assert_eq!(t.search_key(key, 0).map(f32::to_bits), Some(0xBECF_991F)); // prob_miss 0.4
    for _ in 0..10 {
        t.update_node_point([0.05, 0.05, 0.05], false, false);
    }
    assert_eq!(t.search_key(key, 0).map(f32::to_bits), Some(0xC000_0075)); // clamp min 0.1192
}

#[test]
fn compute_ray_keys_spec_vectors() {
    let t = RefOcTree::new(0.1);
    let ray = |o, e| t.compute_ray_keys(o, e).expect("in bounds");
    let want = keys(&[
        [0, 0, 0],
        [1, 0, 0],
        [1, 1, 0],
        [2, 1, 0],
        [3, 1, 0],
        [4, 1, 0],
        [4, 2, 0],
    ]);
    assert_eq!(ray([0.05, 0.05, 0.05], [0.55, 0.25, 0.05]), want);
    let want = keys(&[
        [0, 0, 0],
        [0, 1, 0],
        [1, 1, 0],
        [1, 2, 0],
        [2, 2, 0],
        [2, 3, 0],
    ]);
    assert_eq!(ray([0.0, 0.0, 0.0], [0.3, 0.3, 0.0]), want);
    let want = keys(&[
        [5, -3, 1],
        [4, -3, 1],
        [4, -3, 0],
        [4, -2, 0],
        [3, -2, 0],
        [3, -1, 0],
        [2, -1, 0],
        [2, 0, 0],
        [2, 0, -1],
        [1, 0, -1],
        [1, 1, -1],
        [0, 1, -1],
        [-1, 1, -1],
        [-1, 2, -1],
        [-1, 2, -2],
        [-2, 2, -2],
        [-2, 3, -2],
        [-3, 3, -2],
        [-3, 4, -2],
    ]);
    assert_eq!(ray([0.55, -0.25, 0.12], [-0.31, 0.44, -0.2]), want);
}

#[test]
fn cast_ray_spec_example() {
    // Free cells x = 0..8, occupied x = 9, along +x from (0.05, 0.05, 0.05).
    let mut t = RefOcTree::new(0.1);
    for i in 0..10u16 {
        t.update_node_key([C + i, C, C], if i == 9 { 1.0 } else { -1.0 }, false);
    }
    let o = [0.05, 0.05, 0.05];
    assert_eq!(
        t.cast_ray(o, [1.0, 0.0, 0.0], false, -1.0),
        (true, [0.95, 0.05, 0.05])
    );
    assert_eq!(
        t.cast_ray(o, [1.0, 0.0, 0.0], false, 0.5),
        (false, [0.65, 0.05, 0.05])
    );
    assert_eq!(
        t.cast_ray(o, [0.0, 1.0, 0.0], false, -1.0),
        (false, [0.05, 0.15, 0.05])
    );
    // Origin out of bounds: OctoMap leaves `end` untouched, i.e. at the origin.
    let far = [1.0e6, 0.0, 0.0];
    assert_eq!(t.cast_ray(far, [1.0, 0.0, 0.0], false, -1.0), (false, far));
}

#[test]
fn point_cloud_insertion_variants_agree_where_octomap_says_so() {
    let points: Vec<[f32; 3]> = (0..20)
        .map(|i| [1.0, -0.5 + 0.05 * i as f32, 0.3])
        .collect();
    let origin = [0.01, 0.02, 0.03];
    let mut plain = RefOcTree::new(0.05);
    plain.insert_point_cloud(&points, origin, -1.0, false, false);
    // Identity frame: the pose variant must give the same tree.
    let mut posed = RefOcTree::new(0.05);
    posed.insert_point_cloud_pose(
        &points,
        origin,
        ([0.0; 3], [1.0, 0.0, 0.0, 0.0]),
        -1.0,
        false,
        false,
    );
    assert!(posed.eq(&plain));
    // Lazy + updateInnerOccupancy + prune gives the non-lazy tree (docs/octomap-compat.md §5.4).
    let mut lazy = RefOcTree::new(0.05);
    lazy.insert_point_cloud(&points, origin, -1.0, true, false);
    lazy.update_inner_occupancy();
    lazy.prune();
    assert!(lazy.eq(&plain));
    let mut rays = RefOcTree::new(0.05);
    rays.insert_point_cloud_rays(&points, origin, -1.0, false);
    assert!(rays.size() > 1);
}

#[test]
fn graph_bytes_round_trip() {
    let graph = RefGraph {
        nodes: vec![RefScanNode {
            points: vec![[4.01, 0.01, 0.01]],
            pose: ([1.0, 0.0, -0.5], [1.0, 0.0, 0.0, 0.0]),
            id: 0,
        }],
        edges: vec![],
    };
    let bytes = graph_write(&graph);
    assert_eq!(bytes.len(), 4 + (4 + 28 + 64 + 4) + 4);
    assert_eq!(graph_read(&bytes), Ok(graph));
}

/// A fixture from tests/data (copies of OctoMap sample data and Debian 1.9.7 golden outputs).
fn data(name: &str) -> Vec<u8> {
    let path = format!("{}/tests/data/{name}", env!("CARGO_MANIFEST_DIR"));
    std::fs::read(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

#[test]
fn geb079_round_trip_and_stats() {
    let file = data("geb079.bt");
    let mut t = RefOcTree::read_binary(&file, 0.1).expect("geb079.bt reads");
    assert_eq!(
        (t.resolution(), t.size(), t.num_leaf_nodes()),
        (0.08, 532_566, 428_144)
    );
    assert_eq!(t.memory_usage(), 15_204_384);
    assert_eq!(t.write_binary_const(), file);
    assert_eq!(t.write_binary(), file);
    assert_eq!(t.write_ot().len(), 2_662_965);
    let root = t.tree_nodes(0)[0];
    assert_eq!(
        root.value, 3.511_030_7,
        "readBinary leaves the root at clamp max"
    );
    t.expand();
    assert_eq!(t.size(), 1_342_038);
}

#[test]
fn prune_early_break_golden() {
    let input = data("prune_earlybreak_input.ot");
    let mut t = RefOcTree::read_ot(&input).expect("input reads");
    assert_eq!(t.size(), 23);
    assert_eq!(t.write_binary(), data("prune_earlybreak_writeBinary.bt"));
    assert_eq!(t.size(), 23);
    assert_eq!(t.write_ot(), data("prune_earlybreak_after.ot"));
}

#[test]
fn spherical_scan_graph_reproduces_graph2tree() {
    let file = data("spherical_scan.graph");
    let graph = graph_read(&file).expect("graph reads");
    assert_eq!(graph.nodes.len(), 1);
    assert_eq!(graph.nodes[0].points.len(), 10_201);
    assert_eq!(graph_write(&graph), file);
    // graph2tree's per-node arithmetic (docs/octomap-compat.md §11.3), then its two outputs
    // before the ML step.
    let mut t = RefOcTree::new(0.1);
    for node in &graph.nodes {
        let (trans, rot) = node.pose;
        let inv = pose_inv(trans, rot);
        let sensor = pose_transform(inv.0, inv.1, trans);
        t.insert_point_cloud_pose(&node.points, sensor, node.pose, -1.0, false, false);
    }
    assert_eq!(
        (t.size(), t.num_leaf_nodes(), t.memory_usage()),
        (6_296, 4_926, 188_736)
    );
    assert_eq!(t.write_ot(), data("spherical_scan_res0.1.bt.ot"));
    t.to_max_likelihood();
    t.prune();
    assert_eq!(t.write_ot(), data("spherical_scan_res0.1.bt_ml.ot"));
    assert_eq!(t.write_binary(), data("spherical_scan_res0.1.bt"));
}
