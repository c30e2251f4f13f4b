//! The pipeline's contract on a tiny scene (a round room seen from its centre): rejected inputs
//! change nothing, priors move the start, mapping policies, map files, the shared handle.

use super::*;
use crate::scan::AltitudeKind;

pub(super) fn scan(stamp: f64) -> LaserScan {
    LaserScan {
        stamp,
        angle_min: -2.0,
        angle_increment: 0.01,
        range_min: 0.1,
        range_max: 10.0,
        ranges: vec![3.0; 400],
        ..Default::default()
    }
}

pub(super) fn altitude(value: f64) -> Altitude {
    Altitude {
        stamp: 0.0,
        value,
        kind: AltitudeKind::DownwardRange,
    }
}

pub(super) fn slam(mode: MapMode) -> Slam {
    let mut config = SlamConfig::default();
    config.map.mode = mode;
    config.map.mapping = MappingPolicy::Constant;
    Slam::new(config).unwrap()
}

/// Everything a rejected input must leave alone.
fn snapshot(s: &Slam) -> (PlanarPose, Vec<u8>, usize, Option<GridPyramid>) {
    (
        s.pose(),
        s.map_bytes_bt().unwrap(),
        s.scans_mapped(),
        s.grid().cloned(),
    )
}

#[test]
fn rejected_inputs_change_neither_pose_nor_map() {
    for mode in [MapMode::ThreeD, MapMode::TwoD] {
        let mut s = slam(mode);
        let level = Attitude::default();
        let prior = Some(MotionPrior::YawRate(0.3));
        s.process(&scan(1.0), &level, &altitude(1.0), None).unwrap();
        s.process(&scan(2.0), &level, &altitude(1.0), prior)
            .unwrap();
        let before = snapshot(&s);
        let nan_roll = Attitude {
            roll: f64::NAN,
            ..level
        };
        let mut no_beams = scan(3.0);
        no_beams.ranges.fill(f32::NAN);
        let mut bad_header = scan(3.0);
        bad_header.angle_increment = f64::INFINITY;
        let bad_prior = Some(MotionPrior::OdometryIncrement {
            dx: f64::NAN,
            dy: 0.0,
            dyaw: 0.0,
        });
        let results = [
            s.process(&scan(1.5), &level, &altitude(1.0), None),
            s.process(&scan(3.0), &nan_roll, &altitude(1.0), None),
            s.process(&scan(3.0), &level, &altitude(f64::NAN), None),
            s.process(&scan(3.0), &level, &altitude(-1.0), None),
            s.process(&no_beams, &level, &altitude(1.0), None),
            s.process(&bad_header, &level, &altitude(1.0), None),
            s.process(&scan(3.0), &level, &altitude(1.0), bad_prior),
        ];
        for (i, r) in results.iter().enumerate() {
            assert!(
                matches!(r, Err(Error::Rejected(_))),
                "{mode:?} case {i}: {r:?}"
            );
            assert!(
                snapshot(&s) == before,
                "{mode:?} case {i} changed the state"
            );
        }
        let e = s.process(&scan(3.0), &level, &altitude(1.0), None).unwrap();
        assert!(e.diagnostics.mapped && s.scans_mapped() == 3);
    }
}

#[test]
fn two_d_mode_rejects_a_scan_with_nothing_in_the_z_band() {
    let mut s = slam(MapMode::TwoD);
    let steep = Attitude {
        pitch: 1.2, // beams ahead end 3·sin(1.2) = 2.8 m below or above the laser
        ..Default::default()
    };
    let mut ahead = scan(1.0);
    ahead.angle_min = -0.1;
    ahead.ranges.truncate(20);
    let r = s.process(&ahead, &steep, &altitude(1.0), None);
    assert!(matches!(r, Err(Error::Rejected(_))), "{r:?}");
    // In 3D every endpoint is registered while the floor is unknown (a z reading) …
    let z = Altitude {
        kind: AltitudeKind::Z,
        ..altitude(1.0)
    };
    assert!(slam(MapMode::ThreeD)
        .process(&ahead, &steep, &z, None)
        .is_ok());
    // … but below the floor a downward range sees (0.36 m under the base) they are floor
    // hits, left out of the match (docs/design.md §3.4): nothing is left to register.
    let r = slam(MapMode::ThreeD).process(&ahead, &steep, &altitude(1.0), None);
    assert!(matches!(r, Err(Error::Rejected(_))), "{r:?}");
}

#[test]
fn the_prior_moves_the_start_and_z_comes_from_the_altitude() {
    let mut s = slam(MapMode::ThreeD);
    s.set_initial_pose(PlanarPose::new(1.0, 2.0, 0.5)).unwrap();
    assert!(s
        .set_initial_pose(PlanarPose::new(f64::NAN, 0.0, 0.0))
        .is_err());
    let prior = Some(MotionPrior::OdometryIncrement {
        dx: 0.2,
        dy: 0.0,
        dyaw: 0.1,
    });
    let tilted = Attitude {
        roll: 0.1,
        ..Default::default()
    };
    // The map is empty: the match cannot move the pose, so it returns the prediction.
    let e = s
        .process(&scan(1.0), &tilted, &altitude(2.0), prior)
        .unwrap();
    let expect = PlanarPose::new(1.0 + 0.2 * 0.5f64.cos(), 2.0 + 0.2 * 0.5f64.sin(), 0.6);
    assert!((e.pose.x - expect.x).abs() < 1e-12 && (e.pose.y - expect.y).abs() < 1e-12);
    assert!((e.pose.yaw - expect.yaw).abs() < 1e-12 && e.diagnostics.points_used == 0);
    let z = e.map_from_base.translation.vector.z;
    assert!((z - 2.0 * 0.1f64.cos()).abs() < 1e-12, "{z}");
    assert!(e.covariance.iter().all(|v| v.is_finite()));
    assert_eq!(e.diagnostics.points_matched, 400);
    s.reset().unwrap();
    assert_eq!((s.pose(), s.scans_mapped()), (PlanarPose::default(), 0));
    assert!(s.map_handle().read().unwrap().is_empty());
}

#[test]
fn a_step_under_the_range_sensor_holds_z_and_a_rejected_scan_keeps_the_floor() {
    let mut s = slam(MapMode::ThreeD);
    let level = Attitude::default();
    let z_at = |s: &mut Slam, t: f64, range: f64| {
        let e = s.process(&scan(t), &level, &altitude(range), None).unwrap();
        e.map_from_base.translation.vector.z
    };
    assert_eq!(z_at(&mut s, 0.0, 1.5), 1.5);
    // A 0.8 m crate under the sensor: z stays; a scan without beams is rejected in between.
    assert_eq!(z_at(&mut s, 0.1, 0.7), 1.5);
    let mut empty = scan(0.15);
    empty.ranges = vec![f64::NAN as f32; 400];
    assert!(s.process(&empty, &level, &altitude(3.0), None).is_err());
    assert!((z_at(&mut s, 0.2, 0.75) - 1.55).abs() < 1e-12);
    // Off the crate again: z follows the climb the last two scans showed (2.5 cm over 0.1 s
    // at 0.25 m/s), and a z reading is taken as is.
    assert!((z_at(&mut s, 0.3, 1.55) - 1.575).abs() < 1e-12);
    let z = Altitude {
        kind: AltitudeKind::Z,
        ..altitude(0.9)
    };
    let e = s.process(&scan(0.4), &level, &z, None).unwrap();
    assert_eq!(e.map_from_base.translation.vector.z, 0.9);
}

#[test]
fn threshold_mapping_waits_for_motion() {
    let mut counts = Vec::new();
    for policy in [MappingPolicy::Constant, MappingPolicy::Threshold] {
        let mut config = SlamConfig::default();
        config.map.mapping = policy;
        let mut s = Slam::new(config).unwrap();
        for i in 0..4 {
            let prior = (i == 3).then_some(MotionPrior::YawRate(10.0)); // 1 rad in 0.1 s
            s.process(
                &scan(0.1 * f64::from(i)),
                &Attitude::default(),
                &altitude(1.0),
                prior,
            )
            .unwrap();
        }
        counts.push(s.scans_mapped());
    }
    // A round room has no yaw information: the turn of the prior stays and triggers mapping.
    assert_eq!(counts, vec![4, 2]);
}

/// In mode 3d a climb or a tilt beyond its threshold maps a scan (a new slice for the octree);
/// in mode 2d, and with the 3D thresholds off, only planar motion does.
#[test]
fn threshold_mapping_in_3d_also_waits_for_height_and_tilt() {
    let steps: [(f64, f64); 5] = [
        (1.0, 0.0),
        (1.01, 0.0),
        (1.04, 0.0),
        (1.04, 0.005),
        (1.04, 0.02),
    ];
    let mapped = |mode: MapMode, thresholds: (f64, f64)| {
        let mut config = SlamConfig::default();
        config.map.mode = mode;
        config.map.mapping = MappingPolicy::Threshold;
        (
            config.map.map_update_height_thresh,
            config.map.map_update_tilt_thresh,
        ) = thresholds;
        let mut s = Slam::new(config).unwrap();
        let mut flags = Vec::new();
        for (i, &(z, roll)) in steps.iter().enumerate() {
            let attitude = Attitude {
                roll,
                ..Attitude::default()
            };
            let e = s.process(&scan(0.1 * i as f64), &attitude, &altitude(z), None);
            flags.push(e.unwrap().diagnostics.mapped);
        }
        flags
    };
    let defaults = {
        let m = MapConfig::default();
        (m.map_update_height_thresh, m.map_update_tilt_thresh)
    };
    assert_eq!(defaults, (0.025, 0.01));
    // first scan; +1 cm: no; +4 cm: yes; roll 0.005: no; roll 0.02: yes
    assert_eq!(
        mapped(MapMode::ThreeD, defaults),
        [true, false, true, false, true]
    );
    assert_eq!(
        mapped(MapMode::ThreeD, (0.0, 0.0)),
        [true, false, false, false, false]
    );
    assert_eq!(
        mapped(MapMode::TwoD, defaults),
        [true, false, false, false, false]
    );
}

#[test]
fn map_files_round_trip_and_bad_paths_are_errors() {
    let mut s = slam(MapMode::ThreeD);
    s.process(&scan(1.0), &Attitude::default(), &altitude(1.0), None)
        .unwrap();
    let dir = std::env::temp_dir().join(format!("octoslam-slam-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (bt, ot) = (dir.join("map.bt"), dir.join("map.OT"));
    s.save_map(&bt).unwrap();
    s.save_map(&ot).unwrap();
    let live = s.map_handle().read().unwrap().clone();
    let mut other = slam(MapMode::ThreeD);
    other.load_map(&ot).unwrap();
    assert!(*other.map_handle().read().unwrap() == live);
    other.load_map(&bt).unwrap();
    let mut ml = live.clone();
    ml.to_max_likelihood();
    ml.prune();
    assert!(*other.map_handle().read().unwrap() == ml);
    assert!(matches!(
        s.save_map(dir.join("map.txt")),
        Err(Error::InvalidArgument(_))
    ));
    let missing = other.load_map(dir.join("none.bt"));
    assert!(matches!(missing, Err(Error::Io(_))));
    assert!(
        missing.unwrap_err().to_string().contains("none.bt"),
        "the error names the file"
    );
    let mut coarse = SlamConfig::default();
    coarse.map.map_resolution = 0.1;
    coarse.grid.map_resolution = 0.1;
    let mut coarse = Slam::new(coarse).unwrap();
    assert!(matches!(
        coarse.load_map(&bt),
        Err(Error::InvalidArgument(_))
    ));
    assert!(coarse.map_handle().read().unwrap().is_empty());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn map_bytes_load_like_map_files() {
    let mut s = slam(MapMode::ThreeD);
    s.process(&scan(1.0), &Attitude::default(), &altitude(1.0), None)
        .unwrap();
    let live = s.map_handle().read().unwrap().clone();
    let mut other = slam(MapMode::ThreeD);
    other.load_map_bytes(&live.write_ot()).unwrap();
    assert!(*other.map_handle().read().unwrap() == live);
    let bt = s.map_bytes_bt().unwrap();
    other.load_map_bytes(&bt).unwrap();
    let mut ml = live.clone();
    ml.to_max_likelihood();
    ml.prune();
    assert!(*other.map_handle().read().unwrap() == ml);
    for bad in [
        &b""[..],
        b"# Octomap",
        b"# Octomap OcTree binary file\nres 0.05\n",
    ] {
        assert!(matches!(other.load_map_bytes(bad), Err(Error::Format(_))));
    }
    assert!(
        *other.map_handle().read().unwrap() == ml,
        "a failed load changes nothing"
    );
    let mut coarse = SlamConfig::default();
    coarse.map.map_resolution = 0.1;
    coarse.grid.map_resolution = 0.1;
    let mut coarse = Slam::new(coarse).unwrap();
    assert!(matches!(
        coarse.load_map_bytes(&bt),
        Err(Error::InvalidArgument(_))
    ));
}

#[test]
fn a_publisher_thread_reads_while_the_pipeline_maps() {
    let mut s = slam(MapMode::ThreeD);
    let handle = s.map_handle();
    let done = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false));
    let stop = done.clone();
    let publisher = std::thread::spawn(move || {
        let mut largest = 0;
        while !stop.load(std::sync::atomic::Ordering::Relaxed) {
            largest = largest.max(handle.bytes_bt().unwrap().len());
        }
        largest.max(handle.bytes_bt().unwrap().len())
    });
    for i in 0..5 {
        let stamp = f64::from(i);
        s.process(
            &scan(stamp),
            &Attitude::default(),
            &altitude(1.0 + 0.1 * stamp),
            None,
        )
        .unwrap();
    }
    done.store(true, std::sync::atomic::Ordering::Relaxed);
    let largest = publisher.join().unwrap();
    assert_eq!(largest, s.map_bytes_bt().unwrap().len());
}

#[test]
fn no_return_beams_clear_up_to_the_distance_but_never_hit() {
    let hit_free_unknown = |clear: Option<f64>| {
        let mut config = SlamConfig::default();
        config.map.no_return_clear_distance = clear;
        let mut s = Slam::new(config).unwrap();
        let mut beams = scan(1.0);
        beams.angle_min = 0.0;
        beams.angle_increment = 0.002;
        beams.ranges = vec![0.8, f32::INFINITY, 12.0]; // 12 m ≥ range_max: no return either
        let z = Altitude {
            stamp: 1.0,
            value: 1.02,
            kind: AltitudeKind::Z,
        };
        let e = s.process(&beams, &Attitude::default(), &z, None).unwrap();
        assert_eq!(
            e.diagnostics.skipped.no_return + e.diagnostics.skipped.at_range_max,
            2
        );
        let tree = s.map_handle().read().unwrap().clone();
        let value = |x: f32| {
            tree.search_point([x, 0.003, 1.02], 0)
                .unwrap()
                .map(|f| f.value)
        };
        let params = *tree.params();
        // Occupied wins: the clearing rays pass through the hit cell but leave one hit in it.
        assert_eq!(value(0.8), Some(params.prob_hit_log));
        (value(1.5), value(2.2), params.prob_miss_log)
    };
    let (cleared, beyond, miss) = hit_free_unknown(Some(2.0));
    assert_eq!((cleared, beyond), (Some(miss), None));
    assert_eq!(hit_free_unknown(None).0, None);
}

#[test]
fn endpoints_beyond_max_range_only_clear() {
    let mut config = SlamConfig::default();
    config.map.max_range = Some(0.5);
    let mut s = Slam::new(config).unwrap();
    let z = Altitude {
        stamp: 1.0,
        value: 1.02,
        kind: AltitudeKind::Z,
    };
    s.process(&scan(1.0), &Attitude::default(), &z, None)
        .unwrap();
    let tree = s.map_handle().read().unwrap().clone();
    let at = |r: f32| {
        tree.search_point([r, 0.001, 1.02], 0)
            .unwrap()
            .map(|f| f.value)
    };
    let (hit, miss) = (tree.params().prob_hit_log, tree.params().prob_miss_log);
    assert_eq!((at(0.3), at(1.0), at(3.0)), (Some(miss), None, None));
    assert_ne!(at(0.3), Some(hit));
}
