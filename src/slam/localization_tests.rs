//! Localization in a known map on the tiny scene of [`super::tests`]: mapping "off" keeps a
//! loaded map, the localization search arms once per load or pose, mode 2d refuses, a map over
//! the budget is refused whole.

use super::tests::{altitude, scan, slam};
use super::*;
use crate::octree::OcTree;

#[test]
fn mapping_off_keeps_a_loaded_map_and_the_search_runs_once_per_load_or_pose() {
    let mut builder = slam(MapMode::ThreeD);
    builder
        .process(&scan(1.0), &Attitude::default(), &altitude(1.0), None)
        .unwrap();
    let prior = builder.map_bytes_bt().unwrap();
    let mut config = SlamConfig::default();
    config.map.mapping = MappingPolicy::Off;
    let mut s = Slam::new(config).unwrap();
    assert!(!s.has_prior_map() && !s.localization_pending());
    s.set_initial_pose(PlanarPose::new(0.1, 0.0, 0.0)).unwrap();
    assert!(!s.localization_pending(), "no prior map: plain tracking");
    s.load_map_bytes(&prior).unwrap();
    assert!(s.has_prior_map() && s.localization_pending());
    let loaded = s.map_bytes_bt().unwrap();
    for k in 0..3 {
        let e = s
            .process(
                &scan(2.0 + f64::from(k)),
                &Attitude::default(),
                &altitude(1.0),
                None,
            )
            .unwrap();
        assert!(!e.diagnostics.mapped && !s.localization_pending());
    }
    assert_eq!(
        s.map_bytes_bt().unwrap(),
        loaded,
        "mapping off changes nothing"
    );
    assert_eq!(s.scans_mapped(), 0);
    assert!(
        s.pose().x.abs() < 0.05,
        "the search and GN find the centre: {:?}",
        s.pose()
    );
    s.set_initial_pose(PlanarPose::new(0.2, -0.1, 0.1)).unwrap();
    assert!(s.localization_pending());
    s.reset().unwrap();
    assert!(!s.has_prior_map() && !s.localization_pending());
}

#[test]
fn mode_2d_refuses_mapping_off_and_does_not_arm_the_search() {
    let mut config = SlamConfig::default();
    config.map.mode = MapMode::TwoD;
    config.map.mapping = MappingPolicy::Off;
    assert!(matches!(Slam::new(config), Err(Error::Config(_))));
    let mut builder = slam(MapMode::ThreeD);
    builder
        .process(&scan(1.0), &Attitude::default(), &altitude(1.0), None)
        .unwrap();
    let mut two_d = slam(MapMode::TwoD);
    two_d
        .load_map_bytes(&builder.map_bytes_bt().unwrap())
        .unwrap();
    assert!(
        !two_d.has_prior_map(),
        "the grid, not the octree, is mode 2d's target"
    );
}

#[test]
fn a_map_over_the_memory_budget_is_refused_whole() {
    let mut big = OcTree::new(0.05).unwrap();
    let space = big.key_space().clone();
    // A checkerboard slice of 80,000 voxels, which no pruning shrinks: over 1 MiB in memory.
    for i in 0..400 {
        for j in (i % 2..400).step_by(2) {
            let p = [0.05 * i as f32, 0.05 * j as f32, 0.0];
            big.set_node_value(space.point_to_key(p), 2.0, true)
                .unwrap();
        }
    }
    big.update_inner_occupancy();
    let (bt, ot) = (big.clone().write_bt(), big.write_ot());
    let mut config = SlamConfig::default();
    config.map.max_memory_bytes = crate::config::map::MIN_MEMORY_BYTES;
    let mut s = Slam::new(config).unwrap();
    for bytes in [&bt, &ot] {
        assert!(matches!(s.load_map_bytes(bytes), Err(Error::OverBudget(_))));
        assert!(s.map_handle().read().unwrap().is_empty() && !s.has_prior_map());
    }
    let mut roomy = Slam::new(SlamConfig::default()).unwrap();
    roomy.load_map_bytes(&bt).unwrap();
    assert!(roomy.has_prior_map());
}
