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
    t.integrate_point([-0.05, 0.05, 0.05], false, false)
        .unwrap();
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
    assert_eq!(
        t.size(),
        23,
        "the early exit keeps the equal depth-15 blocks"
    );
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
    assert_eq!(
        t.root_value().unwrap(),
        t.params().clamping_thres_max,
        "reader root quirk"
    );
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

/// OctoMap's `unit_tests` sphere: 360 × 360 endpoints 2 m around (0.01, 0.01, 0.02), made with
/// `rotate_IP` as Debian's build computes it.
fn unit_test_sphere() -> Vec<[f32; 3]> {
    use octoslam::octree::octomath::Vector3;
    let origin = [0.01f32, 0.01, 0.02];
    let mut on_surface = [2.01f32, 0.01, 0.01];
    // OctoMap's DEG2RAD literal, digit for digit.
    #[allow(clippy::excessive_precision)]
    let deg = 1.0 * 0.017_453_292_519_943_295_75;
    let mut out = Vec::with_capacity(360 * 360);
    for _ in 0..360 {
        for _ in 0..360 {
            out.push(origin.add(on_surface));
            on_surface.rotate_ip_as_debian(0.0, 0.0, deg);
        }
        on_surface.rotate_ip_as_debian(0.0, deg, 0.0);
    }
    out
}

#[test]
fn unit_tests_insert_scan_golden() {
    let mut t = OcTree::new(0.05).unwrap();
    t.insert_point_cloud(&unit_test_sphere(), [0.01, 0.01, 0.02], &Default::default());
    assert_eq!(t.size(), 53_959);
    assert!(t.write_ot() == data("insertscan.ot"), "insertscan.ot");
    assert!(
        t.write_bt_const() == data("insertscan_const.bt"),
        "insertscan_const.bt"
    );
}

#[test]
fn unit_tests_insert_ray_golden() {
    let mut t = OcTree::new(0.05).unwrap();
    for p in unit_test_sphere() {
        t.insert_ray([0.01, 0.01, 0.02], p, -1.0, false).unwrap();
    }
    assert_eq!(t.size(), 59_271);
    assert!(t.write_bt() == data("sphere_rays.bt"), "sphere_rays.bt");
    assert_eq!(t.size(), 50_615);
}

/// `test_raycasting`'s 500 × 500-beam sphere around (0.01, 0.01, 0.02).
fn raycasting_sphere(beams: usize) -> (Vec<[f32; 3]>, f64) {
    use octoslam::octree::octomath::Vector3;
    let origin = [0.01f32, 0.01, 0.02];
    let mut on_surface = [2.01f32, 0.01, 0.01];
    let angle = 2.0 * std::f64::consts::PI / beams as f64;
    let mut out = Vec::with_capacity(beams * beams);
    for _ in 0..beams {
        for _ in 0..beams {
            out.push(origin.add(on_surface));
            on_surface.rotate_ip_as_debian(0.0, 0.0, angle);
        }
        on_surface.rotate_ip_as_debian(0.0, angle, 0.0);
    }
    (out, angle)
}

#[test]
fn test_raycasting_sphere_golden_and_cast_rays() {
    use octoslam::octree::octomath::Vector3;
    let origin = [0.01f32, 0.01, 0.02];
    let (cloud, angle) = raycasting_sphere(500);
    let mut t = OcTree::new(0.05).unwrap();
    t.insert_point_cloud(&cloud, origin, &Default::default());
    assert!(t.write_bt() == data("sphere500.bt"), "sphere500.bt");
    assert_eq!(t.size(), 54_800);
    let (mut hits, mut dist) = (0usize, 0.0f64);
    let mut direction = [1.0f32, 0.0, 0.0];
    for _ in 0..500 {
        for _ in 0..500 {
            let c = t.cast_ray(origin, direction, false, 3.0).unwrap();
            if c.hit {
                hits += 1;
                dist += c.end.sub(origin).norm();
            }
            direction.rotate_ip_as_debian(0.0, 0.0, angle);
        }
        direction.rotate_ip_as_debian(0.0, angle, 0.0);
    }
    assert_eq!(hits, 250_000, "test_raycasting expects every ray to hit");
    let mean = dist / hits as f64;
    assert!((mean - 2.0).abs() < 0.05, "mean obstacle distance {mean}");
}

#[test]
fn test_scans_golden() {
    use octoslam::octree::octomath::Vector3;
    // test_scans: rotate_IP of (4.01, 0.01, 0.01) by pitch i·0.5°, yaw j·0.5°, i, j in -50..=50,
    // inserted in global coordinates from (1, 0, -0.5) at 0.05 m, then writeBinary.
    // OctoMap's DEG2RAD literal, digit for digit.
    #[allow(clippy::excessive_precision)]
    let deg = 0.017_453_292_519_943_295_75;
    let mut cloud = Vec::with_capacity(101 * 101);
    for i in -50..=50 {
        for j in -50..=50 {
            let mut p = [4.01f32, 0.01, 0.01];
            p.rotate_ip_as_debian(0.0, f64::from(i) * 0.5 * deg, f64::from(j) * 0.5 * deg);
            cloud.push(p);
        }
    }
    let mut t = OcTree::new(0.05).unwrap();
    t.insert_point_cloud(&cloud, [1.0, 0.0, -0.5], &Default::default());
    assert_eq!(t.size(), 21_438);
    assert!(
        t.write_bt() == data("spherical_scan_test.bt"),
        "spherical_scan_test.bt"
    );
}
