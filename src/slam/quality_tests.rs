//! The match-quality check of [`super::Slam::process`]: a scan whose match leaves its endpoints
//! in free space keeps the predicted pose and is not mapped; off, it is mapped as before.

use super::*;
use crate::config::MapMode;
use crate::scan::AltitudeKind;

/// A round room of radius `r` seen from its centre.
fn scan(stamp: f64, r: f32) -> LaserScan {
    LaserScan {
        stamp,
        angle_min: -2.0,
        angle_increment: 0.01,
        range_min: 0.1,
        range_max: 10.0,
        ranges: vec![r; 400],
        ..Default::default()
    }
}

fn slam(mode: MapMode, reject_below: f64) -> Slam {
    let mut config = SlamConfig::default();
    config.map.mode = mode;
    config.map.mapping = MappingPolicy::Constant;
    config.matcher.reject_below_fraction = reject_below;
    Slam::new(config).unwrap()
}

#[test]
fn a_scan_that_lands_in_free_space_is_rejected_and_not_mapped() {
    let altitude = Altitude {
        stamp: 0.0,
        value: 1.0,
        kind: AltitudeKind::Z,
    };
    let level = Attitude::default();
    for mode in [MapMode::ThreeD, MapMode::TwoD] {
        for (threshold, rejects) in [(0.5, true), (0.0, false)] {
            let mut s = slam(mode, threshold);
            for k in 0..3 {
                let e = s.process(&scan(0.1 * f64::from(k), 3.0), &level, &altitude, None);
                let d = e.unwrap().diagnostics;
                assert!(
                    !d.rejected && d.mapped && d.occupied_fraction > 0.9,
                    "{d:?}"
                );
            }
            let (mapped, before) = (s.scans_mapped(), s.pose());
            // The room has shrunk to half its size: every endpoint falls in known free space.
            let prior = Some(MotionPrior::OdometryIncrement {
                dx: 0.02,
                dy: 0.0,
                dyaw: 0.0,
            });
            let e = s
                .process(&scan(0.4, 1.5), &level, &altitude, prior)
                .unwrap();
            let d = &e.diagnostics;
            assert_eq!(
                (d.rejected, d.mapped),
                (rejects, !rejects),
                "{mode:?} {d:?}"
            );
            assert!(d.occupied_fraction < 0.5, "{d:?}");
            if rejects {
                assert_eq!(s.scans_mapped(), mapped);
                // The prediction: the last pose moved by the odometry increment.
                let predicted = sensors::predict(&before, prior.as_ref(), 0.1);
                assert_eq!(e.pose, predicted);
                assert!((e.pose.x - before.x - 0.02).abs() < 1e-3, "{e:?}");
            }
        }
    }
}
