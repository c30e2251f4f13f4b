//! The scripted flight of `slam_pipeline.rs` registered against signed-distance maps
//! (`map.kind = "sdf"`, docs/design.md §18.9).

use super::*;

/// `map.kind = "sdf"`: the same flight registered against signed-distance maps (measured: 3D
/// 48.2 / 43.9 mm perfect / noisy, 2D 206.6 / 205.5 mm; docs/design.md §18.9).
#[test]
fn signed_distance_maps_track_the_flight() {
    for (name, noise) in [("perfect", PERFECT), ("noisy", NOISY)] {
        let mut c = config(MapMode::ThreeD, MappingPolicy::Constant);
        c.map.kind = MapKind::Sdf;
        let three = run(c, noise);
        let mut c = config(MapMode::TwoD, MappingPolicy::Constant);
        c.map.kind = MapKind::Sdf;
        let two = run(c, noise);
        println!(
            "{name} scans, sdf: 3D RMSE {:.1} mm (match {:.1} ms + map {:.1} ms), 2D RMSE {:.1} mm",
            three.rmse * 1e3,
            three.ms.0,
            three.ms.1,
            two.rmse * 1e3
        );
        assert!(three.rmse < 0.06, "{name}: {} m", three.rmse);
        assert_eq!(three.mapped, SCANS);
    }
}

/// The 3D signed-distance track is worse than the octree's under constant mapping (48 against
/// 24 mm) because the map follows the pose error: every scan fused at a slightly wrong pose
/// moves the zero crossing by a share of that error (the weighted mean keeps sub-cell
/// positions, where an occupancy cell does not move until the error passes its edge), and the
/// next scan is matched against it. A map that forgets faster follows faster (W_max = 5: 53.6
/// mm); fusing fewer scans follows less: threshold mapping takes the same flight to 23.4 mm
/// (docs/design.md §18.9).
#[test]
fn threshold_mapping_keeps_the_3d_signed_distance_map_from_following_the_pose() {
    let mut c = config(MapMode::ThreeD, MappingPolicy::Threshold);
    c.map.kind = MapKind::Sdf;
    let threshold = run(c, PERFECT);
    println!(
        "perfect scans, 3D sdf, threshold mapping: RMSE {:.1} mm, {} of {SCANS} scans mapped",
        threshold.rmse * 1e3,
        threshold.mapped
    );
    assert!(threshold.rmse < 0.03, "{} m", threshold.rmse);
    assert!(threshold.mapped < SCANS);
}
