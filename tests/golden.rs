//! Golden files written by Debian's OctoMap 1.9.7 (see tests/data/README.md) reproduced by our
//! octree without the C++ library.

use octoslam::octree::{OcTree, OcTreeKey};

fn data(name: &str) -> Vec<u8> {
    let path = format!("{}/tests/data/{name}", env!("CARGO_MANIFEST_DIR"));
    std::fs::read(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

#[test]
fn tiny_bt_and_ot_bytes() {
    let mut t = OcTree::new(0.1).unwrap();
    t.integrate_point([0.05, 0.05, 0.05], true, false).unwrap();
    t.integrate_point([-0.05, 0.05, 0.05], false, false).unwrap();
    assert_eq!(t.size(), 33);
    assert_eq!(t.write_bt_const(), data("tiny.bt"));
    assert_eq!(t.write_ot(), data("tiny.ot"));
    let back = OcTree::from_ot(&data("tiny.ot")).unwrap();
    assert!(back == t);
    let hit = t.search(OcTreeKey::ROOT, 0).unwrap();
    assert_eq!(hit.value.to_bits(), 0x3F58E883);
}

#[test]
fn prune_early_break() {
    let input = data("prune_earlybreak_input.ot");
    let mut t = OcTree::from_ot(&input).unwrap();
    assert_eq!(t.size(), 23);
    assert_eq!(t.write_ot(), input);
    assert_eq!(t.write_bt(), data("prune_earlybreak_writeBinary.bt"));
    assert_eq!(t.size(), 23, "the early exit keeps the equal depth-15 blocks");
    assert_eq!(t.write_ot(), data("prune_earlybreak_after.ot"));
}

#[test]
fn geb079_round_trip_and_stats() {
    let file = data("geb079.bt");
    let mut t = OcTree::from_bt(&file).unwrap();
    assert_eq!(t.size(), 532_566);
    assert_eq!(t.num_leaf_nodes(), 428_144);
    assert_eq!(t.occupied_free_leafs(), (143_729, 284_415));
    let h = t.leaf_depth_histogram();
    assert_eq!(&h[13..], &[232, 4_679, 42_137, 381_096]);
    assert_eq!(t.memory_usage(), 15_204_384);
    assert_eq!(t.root_value().unwrap(), t.params().clamping_thres_max, "reader root quirk");
    let (lo, hi) = t.metric_bounds();
    for (a, b) in lo.iter().zip([-8.0, -7.52, -0.32]) {
        assert!((a - b).abs() < 1e-9, "{lo:?}");
    }
    for (a, b) in hi.iter().zip([30.96, 7.44, 2.8]) {
        assert!((a - b).abs() < 1e-9, "{hi:?}");
    }
    assert_eq!(t.write_bt_const(), file);
    assert_eq!(t.write_bt(), file);
    assert_eq!(t.write_ot().len(), 2_662_965);
    let back = OcTree::from_ot(&t.write_ot()).unwrap();
    assert!(back == t);
    t.expand();
    assert_eq!(t.size(), 1_342_038);
    assert_eq!(t.calc_num_nodes(), 1_342_038);
}
