//! Diagnostics of the registration bias with perfect inputs (docs/design.md §15–§17): each scan
//! of a simulated flight is matched from its true pose against the octree built from the true
//! poses of the scans before it, with true roll, pitch and z. What remains is the map's own
//! bias: the cell lattice against the walls, and how insertion wears the walls.

use octoslam::config::SlamConfig;
use octoslam::scan::*;
use octoslam::slam::*;
use octoslam_tools::sim::{simulate, Flight, LaserModel, SensorModel, SimConfig};

/// A flight of `seconds` in `world`, with the URG-04LX's noise and dropouts or without.
fn flight(world: &str, noisy: bool, seconds: f64) -> Flight {
    let laser = if noisy {
        LaserModel::urg_04lx()
    } else {
        LaserModel::urg_04lx().without_noise()
    };
    let config = SimConfig {
        world: world.into(),
        seed: 1,
        sensor: SensorModel::Custom(laser),
        duration_s: seconds,
        ..Default::default()
    };
    simulate(&config).expect("simulated flight")
}

/// Per-scan error of the match from the true pose: (mean ‖e‖, max ‖e‖, mean ex, mean ey) (m).
/// `offset` moves the map frame against the world (x and y, m): ½ cell puts walls that sit on
/// cell boundaries onto cell centres.
fn errors_from_truth(flight: &Flight, config: SlamConfig, offset: f64) -> [f64; 4] {
    errors_from_start(flight, config, offset, 0.0)
}

/// The start of scan `k`'s match: `pose` moved by `distance` (m) in a direction that turns
/// from scan to scan, and turned by up to 0.3·`distance` rad (a prediction that is off).
fn perturbed(pose: &PlanarPose, k: usize, distance: f64) -> PlanarPose {
    let a = k as f64 * 1.3;
    PlanarPose::new(
        pose.x + distance * a.cos(),
        pose.y + distance * a.sin(),
        pose.yaw + 0.3 * distance * (k as f64 * 0.7).sin(),
    )
}

/// [`errors_from_truth`] with every match started `start_offset` (m) away from the truth
/// ([`perturbed`]).
fn errors_from_start(
    flight: &Flight,
    config: SlamConfig,
    offset: f64,
    start_offset: f64,
) -> [f64; 4] {
    let mut slam = Slam::new(config).expect("config");
    let (mut sum, mut max, mut ex, mut ey, mut n) = (0.0, 0.0f64, 0.0, 0.0, 0.0);
    for (scan, (_, truth)) in flight.scans.iter().zip(&flight.ground_truth) {
        let (roll, pitch, yaw) = truth.rotation.euler_angles();
        let attitude = Attitude {
            stamp: scan.stamp,
            roll,
            pitch,
            ..Attitude::default()
        };
        let altitude = Altitude {
            stamp: scan.stamp,
            value: truth.translation.z,
            kind: AltitudeKind::Z,
        };
        let t = truth.translation;
        let pose = PlanarPose::new(t.x + offset, t.y + offset, yaw);
        if slam.scans_mapped() > 0 {
            let start = perturbed(&pose, slam.scans_mapped(), start_offset);
            let Ok(m) = slam.match_from(scan, &attitude, &altitude, &start) else {
                continue;
            };
            let (dx, dy) = (m.pose.x - pose.x, m.pose.y - pose.y);
            sum += dx.hypot(dy);
            max = max.max(dx.hypot(dy));
            (ex, ey, n) = (ex + dx, ey + dy, n + 1.0);
        }
        if slam.map_at(scan, &attitude, &altitude, &pose).is_err() {
            continue;
        }
    }
    [sum / n, max, ex / n, ey / n]
}

fn config(interpolate_z: bool) -> SlamConfig {
    let mut config = SlamConfig::default();
    config.map.interpolate_z = interpolate_z;
    config
}

/// Prints the per-scan error from the true pose with and without z interpolation, exact and
/// noisy ranges, the map frame on the world's or half a cell off (docs/results.md §5:
/// `cargo test --release --test slam_bias bias_table -- --ignored --nocapture`).
#[test]
#[ignore = "diagnostic: prints per-scan errors, takes a minute"]
fn bias_table() {
    let seconds: f64 = std::env::var("BIAS_SECONDS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(15.0);
    for world in ["corridor", "tilted_wall"] {
        for noisy in [false, true] {
            let f = flight(world, noisy, seconds);
            for offset in [0.0, 0.025] {
                for z in [false, true] {
                    let [mean, max, ex, ey] = errors_from_truth(&f, config(z), offset);
                    println!(
                        "{world:12} noisy={noisy:5} offset={offset:.3} z={z:5}: \
                         mean {:5.1} mm, max {:5.1} mm, mean ex {:+5.1} ey {:+5.1} mm",
                        mean * 1e3,
                        max * 1e3,
                        ex * 1e3,
                        ey * 1e3
                    );
                }
            }
        }
    }
}

/// The matcher on its own, without the feedback of mapping with its own poses: every scan of
/// 30 s noisy flights matched against the octree built from the true poses, starting 0–0.2 m
/// (and up to 3.4°) off the truth. Prints the table of docs/results.md §5 and checks that every
/// start converges to within 3 cm on average (`cargo test --release --test slam_bias
/// convergence_table -- --ignored --nocapture`).
#[test]
#[ignore = "diagnostic: prints per-scan errors, takes a minute"]
fn convergence_table() {
    for world in ["corridor", "tilted_wall", "office"] {
        let f = flight(world, true, 30.0);
        for start in [0.0, 0.05, 0.1, 0.2] {
            let [mean, max, _, _] = errors_from_start(&f, SlamConfig::default(), 0.0, start);
            println!(
                "{world:12} start {start:.2} m off: mean {:5.1} mm, max {:6.1} mm",
                mean * 1e3,
                max * 1e3
            );
            assert!(
                mean < 0.03,
                "{world}: start {start} m off, mean error {mean} m"
            );
        }
    }
}
