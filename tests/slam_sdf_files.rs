//! The pipeline's signed-distance map from outside (`map.kind = "sdf"`, docs/design.md §18.9):
//! saved and loaded in the format of §18.6 bit for bit, refused for another dimension or cell
//! edge and without a signed-distance map, and its zero crossing exported as `.bt`.

use octoslam::config::{MapKind, MapMode, SlamConfig};
use octoslam::octree::OcTree;
use octoslam::scan::{Altitude, AltitudeKind, Attitude, LaserScan};
use octoslam::slam::{SdfMapRef, Slam};
use octoslam::Error;

/// A circle of 2 m radius seen from its centre, at 1.2 m above the floor.
fn scan(stamp: f64) -> (LaserScan, Altitude) {
    let scan = LaserScan {
        stamp,
        angle_min: -2.0,
        angle_increment: 0.01,
        range_min: 0.1,
        range_max: 10.0,
        ranges: vec![2.0; 400],
        ..Default::default()
    };
    let altitude = Altitude {
        stamp,
        value: 1.2,
        kind: AltitudeKind::DownwardRange,
    };
    (scan, altitude)
}

fn mapped(mode: MapMode, kind: MapKind) -> Slam {
    let mut config = SlamConfig::default();
    config.map.mode = mode;
    config.map.kind = kind;
    let mut slam = Slam::new(config).unwrap();
    for i in 0..3 {
        let (s, a) = scan(0.1 * (i + 1) as f64);
        slam.process(&s, &Attitude::default(), &a, None).unwrap();
    }
    slam
}

fn dir() -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("octoslam-sdf-files-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn save_load_round_trip_in_both_modes() {
    for (mode, name) in [(MapMode::ThreeD, "3d"), (MapMode::TwoD, "2d")] {
        let slam = mapped(mode, MapKind::Sdf);
        let bytes = slam.sdf_map().unwrap().encode();
        let path = dir().join(format!("map-{name}.sdf"));
        slam.save_sdf_map(&path).unwrap();
        assert_eq!(std::fs::read(&path).unwrap(), bytes);
        let mut fresh = mapped(mode, MapKind::Sdf);
        fresh.reset().unwrap();
        assert_ne!(fresh.sdf_map().unwrap().encode(), bytes);
        fresh.load_sdf_map(&path).unwrap();
        assert_eq!(fresh.sdf_map().unwrap().encode(), bytes, "{name}");
        let left: Vec<_> = std::fs::read_dir(dir())
            .unwrap()
            .filter_map(|e| e.ok())
            .filter(|e| e.file_name().to_string_lossy().ends_with(".tmp"))
            .collect();
        assert!(left.is_empty(), "temporary files left: {left:?}");
    }
}

#[test]
fn the_zero_crossing_is_exported_as_bt() {
    for mode in [MapMode::ThreeD, MapMode::TwoD] {
        let slam = mapped(mode, MapKind::Sdf);
        let tree = slam.sdf_surface_octree().unwrap();
        let path = dir().join(format!("surface-{mode:?}.bt"));
        slam.save_sdf_surface_bt(&path).unwrap();
        let read = OcTree::from_bt(&std::fs::read(&path).unwrap()).unwrap();
        assert!(read.size() > 0 && tree.size() > 0);
        // A cell on the circle (2 m from the origin, in the scan plane) is occupied.
        let z = if mode == MapMode::ThreeD { 1.2 } else { 0.0 };
        let occupied = read.iter_leafs(16).any(|leaf| {
            let c = leaf.center(read.key_space());
            let r = c[0].hypot(c[1]);
            (r - 2.0).abs() < 0.05
                && (c[2] - z).abs() < 0.1
                && read.params().is_occupied(leaf.value)
        });
        assert!(occupied, "{mode:?}");
    }
}

#[test]
fn refusals_leave_the_map_unchanged() {
    let occupancy = mapped(MapMode::ThreeD, MapKind::Occupancy);
    assert!(occupancy.sdf_map().is_none());
    let path = dir().join("none.sdf");
    assert!(matches!(
        occupancy.save_sdf_map(&path),
        Err(Error::InvalidArgument(_))
    ));
    assert!(!path.exists());
    let three = mapped(MapMode::ThreeD, MapKind::Sdf);
    let mut two = mapped(MapMode::TwoD, MapKind::Sdf);
    assert!(matches!(three.sdf_map(), Some(SdfMapRef::ThreeD(_))));
    let before = two.sdf_map().unwrap().encode();
    let other = three.sdf_map().unwrap().encode();
    assert!(matches!(
        two.load_sdf_map_bytes(&other),
        Err(Error::InvalidArgument(_))
    ));
    let mut cut = before.clone();
    cut.truncate(cut.len() - 9);
    assert!(matches!(
        two.load_sdf_map_bytes(&cut),
        Err(Error::Format(_))
    ));
    let mut config = SlamConfig::default();
    config.map.kind = MapKind::Sdf;
    config.map.mode = MapMode::TwoD;
    config.map.map_resolution = 0.1;
    config.grid.map_resolution = 0.1;
    let mut coarse = Slam::new(config).unwrap();
    assert!(matches!(
        coarse.load_sdf_map_bytes(&before),
        Err(Error::InvalidArgument(_))
    ));
    assert_eq!(two.sdf_map().unwrap().encode(), before);
}
