//! The SLAM pipeline called through bindgen's declarations only, next to a Rust `Slam` fed
//! the same scans: poses, covariances and map bytes must be identical, so a wrong field order,
//! type or parameter in the header shows up as a different value.

use std::ptr::{null, null_mut};

use octoslam::config::{MappingPolicy, SlamConfig};
use octoslam::scan::{Altitude, AltitudeKind, Attitude, LaserScan, MotionPrior};
use octoslam::slam::Slam;

use crate::sys;

const BEAMS: usize = 360;

/// Ranges from (x, y, yaw) to the walls of the box room [−2, 5] × [−3, 2.5] (m).
fn room_ranges(x: f64, y: f64, yaw: f64) -> Vec<f32> {
    let step = 2.0 * std::f64::consts::PI / BEAMS as f64;
    (0..BEAMS)
        .map(|i| {
            let a = yaw - std::f64::consts::PI + i as f64 * step;
            let (d, p, lo, hi) = ([a.cos(), a.sin()], [x, y], [-2.0, -3.0], [5.0, 2.5]);
            let wall = |k: usize| if d[k] > 0.0 { hi[k] } else { lo[k] };
            // A beam along the other axis (d = 0 exactly) never reaches these walls.
            let hit = |k: usize| {
                if d[k] == 0.0 {
                    f64::INFINITY
                } else {
                    (wall(k) - p[k]) / d[k]
                }
            };
            hit(0).min(hit(1)) as f32
        })
        .collect()
}

/// The C config: defaults, constant mapping, a mounted laser, an initial pose.
unsafe fn c_config() -> sys::octoslam_slam_config {
    let mut c: sys::octoslam_slam_config = std::mem::zeroed();
    let size = std::mem::size_of::<sys::octoslam_slam_config>();
    assert_eq!(
        sys::octoslam_slam_config_default(size, &mut c),
        sys::OCTOSLAM_STATUS_OK
    );
    c.mapping = sys::OCTOSLAM_MAPPING_CONSTANT;
    c.laser_max_dist = 12.0;
    c.base_from_laser.z = 0.1;
    c.initial_pose.yaw = 0.01;
    c
}

/// The same configuration in Rust.
fn rust_config() -> SlamConfig {
    let mut c = SlamConfig::default();
    c.map.mapping = MappingPolicy::Constant;
    c.filter.laser_max_dist = 12.0;
    c.frames.base_from_laser.z = 0.1;
    c.initial_pose.yaw = 0.01;
    c
}

#[test]
fn a_run_matches_the_rust_pipeline() {
    unsafe {
        let mut slam = null_mut();
        assert_eq!(
            sys::octoslam_slam_new(&c_config(), &mut slam),
            sys::OCTOSLAM_STATUS_OK
        );
        let mut reference = Slam::new(rust_config()).unwrap();
        let prior = sys::octoslam_motion_prior {
            kind: sys::OCTOSLAM_MOTION_PRIOR_ODOMETRY_INCREMENT,
            dx: 0.03,
            dy: 0.0,
            dyaw: 0.0,
            yaw_rate: 0.0,
        };
        for k in 0..8 {
            let stamp = 0.1 * k as f64;
            let ranges = room_ranges(0.03 * k as f64, 0.01, 0.0);
            let input = sys::octoslam_slam_input {
                scan: sys::octoslam_laser_scan {
                    stamp,
                    angle_min: -std::f64::consts::PI,
                    angle_increment: 2.0 * std::f64::consts::PI / BEAMS as f64,
                    range_min: 0.1,
                    range_max: 20.0,
                    ranges: ranges.as_ptr(),
                    count: ranges.len(),
                },
                attitude: sys::octoslam_attitude {
                    stamp,
                    roll: 0.02,
                    pitch: -0.01,
                },
                altitude: sys::octoslam_altitude {
                    stamp,
                    value: 1.1,
                    kind: sys::OCTOSLAM_ALTITUDE_DOWNWARD_RANGE,
                },
                prior: if k % 2 == 1 { &prior } else { null() },
            };
            let mut e: sys::octoslam_estimate = std::mem::zeroed();
            assert_eq!(
                sys::octoslam_slam_process(slam, &input, &mut e),
                sys::OCTOSLAM_STATUS_OK
            );
            let scan = LaserScan {
                stamp,
                angle_min: input.scan.angle_min,
                angle_increment: input.scan.angle_increment,
                range_min: 0.1,
                range_max: 20.0,
                ranges: ranges.clone(),
                intensities: Vec::new(),
            };
            let attitude = Attitude {
                stamp,
                roll: 0.02,
                pitch: -0.01,
                ..Attitude::default()
            };
            let altitude = Altitude {
                stamp,
                value: 1.1,
                kind: AltitudeKind::DownwardRange,
            };
            let p = (k % 2 == 1).then_some(MotionPrior::OdometryIncrement {
                dx: 0.03,
                dy: 0.0,
                dyaw: 0.0,
            });
            let r = reference.process(&scan, &attitude, &altitude, p).unwrap();
            assert_eq!(
                (e.pose.x, e.pose.y, e.pose.yaw),
                (r.pose.x, r.pose.y, r.pose.yaw)
            );
            let t = r.map_from_base.translation.vector;
            assert_eq!(e.map_from_base_xyz, [t.x, t.y, t.z]);
            let q = r.map_from_base.rotation.coords;
            assert_eq!(e.map_from_base_quat_xyzw, [q.x, q.y, q.z, q.w]);
            let m = r.map_from_base.to_homogeneous();
            assert_eq!(e.map_from_base_matrix[4 + 3], m[(1, 3)]);
            assert_eq!(e.map_from_base_matrix[2 * 4 + 1], m[(2, 1)]);
            assert_eq!(e.covariance[1], r.covariance[(0, 1)]);
            assert_eq!(e.covariance[8], r.covariance[(2, 2)]);
            let d = &r.diagnostics;
            assert_eq!(
                (e.mapped, e.points_matched, e.points_used),
                (d.mapped, d.points_matched, d.points_used)
            );
            assert_eq!(
                (e.beams_skipped, e.final_residual),
                (d.skipped.total(), d.final_residual)
            );
            assert_eq!(e.hessian_eigenvalues[2], d.eigenvalues.z);
        }
        let mut len = 0;
        let st = sys::octoslam_slam_map_write_buffer(
            slam,
            sys::OCTOSLAM_FORMAT_OT,
            null_mut(),
            &mut len,
        );
        assert_eq!(st, sys::OCTOSLAM_STATUS_OK);
        let mut buf = vec![0u8; len];
        let st = sys::octoslam_slam_map_write_buffer(
            slam,
            sys::OCTOSLAM_FORMAT_OT,
            buf.as_mut_ptr(),
            &mut len,
        );
        assert_eq!(st, sys::OCTOSLAM_STATUS_OK);
        assert_eq!(buf, reference.map_handle().read().unwrap().write_ot());
        let mut copy = null_mut();
        assert_eq!(
            sys::octoslam_slam_map_copy(slam, &mut copy),
            sys::OCTOSLAM_STATUS_OK
        );
        let mut counts: sys::octoslam_node_counts = std::mem::zeroed();
        assert_eq!(
            sys::octoslam_octree_counts(copy, &mut counts),
            sys::OCTOSLAM_STATUS_OK
        );
        assert_eq!(counts.nodes, reference.map_handle().read().unwrap().size());
        sys::octoslam_octree_free(copy);
        let mut pose: sys::octoslam_planar_pose = std::mem::zeroed();
        assert_eq!(
            sys::octoslam_slam_pose(slam, &mut pose),
            sys::OCTOSLAM_STATUS_OK
        );
        assert_eq!(pose.x, reference.pose().x);
        sys::octoslam_slam_free(slam);
    }
}

#[test]
fn config_values_and_errors_cross_the_header() {
    unsafe {
        let c = c_config();
        assert_eq!(c.map_resolution, 0.05);
        assert_eq!(c.map_multi_res_levels, 3);
        assert_eq!(c.laser_z_min_value, -1.0);
        assert!(!c.widen_unknown_space);
        let mut bad = c;
        bad.map_resolution = -1.0;
        let mut slam = null_mut();
        assert_eq!(
            sys::octoslam_slam_new(&bad, &mut slam),
            sys::OCTOSLAM_STATUS_CONFIG
        );
        let toml = b"[map]\nmode = \"2d\"\n[frames]\naltitude_offset = 0.2\n\0";
        let st = sys::octoslam_slam_new_from_toml(toml.as_ptr().cast(), &mut slam);
        assert_eq!(st, sys::OCTOSLAM_STATUS_OK);
        let moved = sys::octoslam_planar_pose {
            x: 1.0,
            y: 2.0,
            yaw: 3.0,
        };
        assert_eq!(
            sys::octoslam_slam_set_initial_pose(slam, moved),
            sys::OCTOSLAM_STATUS_OK
        );
        let mut pose: sys::octoslam_planar_pose = std::mem::zeroed();
        sys::octoslam_slam_pose(slam, &mut pose);
        assert_eq!((pose.x, pose.y, pose.yaw), (1.0, 2.0, 3.0));
        assert_eq!(sys::octoslam_slam_reset(slam), sys::OCTOSLAM_STATUS_OK);
        sys::octoslam_slam_free(slam);
    }
}
