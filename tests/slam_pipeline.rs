//! The whole pipeline on a synthetic 3D world: a convex room with two tilted walls, made of the
//! simulator's rectangles and ray-cast by `octoslam_tools::sim::World`, flown along a scripted
//! 6-DoF trajectory (roll/pitch ±10°, climbs and descents). 3D mode must track within 5 cm RMSE; 2D mode (the Hector baseline) is worse on
//! the tilted walls; threshold mapping inserts fewer scans; rejected inputs change nothing.

use octoslam::config::{MapKind, MapMode, MappingPolicy, SlamConfig};
use octoslam::math::{iso3_from_xyz_rpy, Iso3, Vec3};
use octoslam::scan::{Altitude, AltitudeKind, Attitude, LaserScan, PlanarPose};
use octoslam::slam::Slam;
use octoslam::Error;
use rand::rngs::StdRng;
use rand::SeedableRng;
use rand_distr::{Distribution, Normal};

mod world {
    use super::*;
    use octoslam_tools::sim::geometry::{Primitive, Ray, Rect};
    use octoslam_tools::sim::World;

    /// Half extent of each wall's rectangle (m): far beyond the room's faces.
    const WALL_HALF: f64 = 12.0;

    /// The plane `n·p = d` (n normalized here; moved off the 5 cm lattice in x and y, as real
    /// walls are) as a square of the simulator centred on the plane's point nearest `centre`.
    fn plane(n: Vec3, d: f64, centre: &Vec3) -> Primitive {
        let d = d + n.dot(&Vec3::new(0.013, 0.021, 0.0));
        let (n, d) = (n / n.norm(), d / n.norm());
        let u = if n.z.abs() > 0.9 {
            Vec3::x()
        } else {
            Vec3::z()
        };
        let u = (u - n * n.dot(&u)).normalize();
        let v = n.cross(&u);
        let on_plane = centre + n * (d - n.dot(centre));
        Rect::new(on_plane, u * WALL_HALF, v * WALL_HALF).into()
    }

    /// 7 m × 5.5 m × 3 m, the intersection of half-spaces `n·p ≤ d`; the wall at x = 7 leans in
    /// by 20° (x + 0.36·z ≤ 7), the wall at y = 5.5 leans out by 15° (y − 0.27·z ≤ 5.5); a
    /// vertical chamfer cuts the corner. Each plane is a large rectangle: from inside a convex
    /// room the nearest of them along any ray is the room's own face.
    pub fn tilted() -> World {
        let c = Vec3::new(3.5, 2.75, 1.5);
        let planes = [
            (Vec3::new(0.0, 0.0, -1.0), 0.0),
            (Vec3::new(0.0, 0.0, 1.0), 3.0),
            (Vec3::new(-1.0, 0.0, 0.0), 0.0),
            (Vec3::new(0.0, -1.0, 0.0), 0.0),
            (Vec3::new(1.0, 0.0, 0.36), 7.0),
            (Vec3::new(0.0, 1.0, -0.27), 5.5),
            (Vec3::new(1.0, 1.0, 0.0), 11.0),
        ];
        let walls = planes.iter().map(|(n, d)| plane(*n, *d, &c)).collect();
        World::from_primitives("tilted_room", walls).unwrap()
    }

    /// Distance from `origin` (inside) along unit `dir` to the first wall (m).
    pub fn cast(room: &World, origin: &Vec3, dir: &Vec3) -> f64 {
        let ray = Ray {
            origin: *origin,
            dir: *dir,
        };
        room.cast(&ray, 1e3).map_or(f64::INFINITY, |hit| hit.t)
    }

    /// Take-off: a climb from 0.4 m to 1.9 m over [`CLIMB`] s on the spot, turning once and
    /// wobbling ±3°, as a multirotor starts; it maps the walls at every height.
    pub const CLIMB: f64 = 10.0;

    /// The true 6-DoF pose at time t (s): the take-off, then a figure eight at 0.3–0.7 m/s with
    /// yaw swinging ±0.8 rad, altitude 0.7–1.9 m, roll and pitch ±10°.
    pub fn truth(t: f64) -> (PlanarPose, f64, f64, f64) {
        let tau = std::f64::consts::TAU;
        let f = (t - CLIMB).max(0.0);
        let w = tau / 20.0;
        let pose = PlanarPose::new(
            3.5 + 1.2 * (w * f).sin(),
            2.7 + 0.9 * (2.0 * w * f).sin(),
            if t < CLIMB {
                tau * t / CLIMB
            } else {
                0.8 * (tau * f / 16.0).sin()
            },
        );
        let z = if t < CLIMB {
            0.4 + 1.5 * t / CLIMB
        } else {
            1.3 + 0.6 * (tau * f / 12.0).cos()
        };
        let amplitude = (3.0 + 7.0 * (f / 2.0).min(1.0)).to_radians();
        let roll = amplitude * (tau * t / 4.0).sin();
        let pitch = amplitude * (tau * t / 5.0).sin();
        (pose, z, roll, pitch)
    }

    /// Sensor noise: σ of ranges (m), attitude (rad) and altitude (m).
    #[derive(Clone, Copy)]
    pub struct Noise {
        pub range: f64,
        pub attitude: f64,
        pub altitude: f64,
    }

    pub const PERFECT: Noise = Noise {
        range: 0.0,
        attitude: 0.0,
        altitude: 0.0,
    };
    pub const NOISY: Noise = Noise {
        range: 0.01,
        attitude: 0.003,
        altitude: 0.01,
    };

    /// One scan step: the sensor readings and the true pose.
    pub struct Step {
        pub scan: LaserScan,
        pub attitude: Attitude,
        pub altitude: Altitude,
        pub truth: PlanarPose,
    }

    fn gauss(rng: &mut StdRng, sigma: f64) -> f64 {
        if sigma == 0.0 {
            return 0.0;
        }
        Normal::new(0.0, sigma).unwrap().sample(rng)
    }

    /// A 270° scan of 541 beams (0.1–20 m) at time t, with a downward range to the floor.
    pub fn step(room: &World, t: f64, noise: Noise, rng: &mut StdRng) -> Step {
        let (pose, z, roll, pitch) = truth(t);
        let map_from_base: Iso3 = iso3_from_xyz_rpy(pose.x, pose.y, z, roll, pitch, pose.yaw);
        let origin = map_from_base.translation.vector;
        let angle_min = -135f64.to_radians();
        let angle_increment = 0.5f64.to_radians();
        let ranges = (0..541)
            .map(|i| {
                let a = angle_min + angle_increment * f64::from(i);
                let dir = map_from_base.rotation * Vec3::new(a.cos(), a.sin(), 0.0);
                let r = cast(room, &origin, &dir) + gauss(rng, noise.range);
                if r < 20.0 {
                    r as f32
                } else {
                    f32::INFINITY
                }
            })
            .collect();
        let down = map_from_base.rotation * Vec3::new(0.0, 0.0, -1.0);
        let attitude = Attitude {
            stamp: t,
            roll: roll + gauss(rng, noise.attitude),
            pitch: pitch + gauss(rng, noise.attitude),
            ..Default::default()
        };
        let altitude = Altitude {
            stamp: t,
            value: cast(room, &origin, &down) + gauss(rng, noise.altitude),
            kind: AltitudeKind::DownwardRange,
        };
        let scan = LaserScan {
            stamp: t,
            angle_min,
            angle_increment,
            range_min: 0.1,
            range_max: 20.0,
            ranges,
            ..Default::default()
        };
        Step {
            scan,
            attitude,
            altitude,
            truth: pose,
        }
    }
}

use world::{Noise, NOISY, PERFECT};

/// Scans at 10 Hz: the take-off and one figure eight (20 s).
const SCANS: usize = 300;

fn config(mode: MapMode, mapping: MappingPolicy) -> SlamConfig {
    let mut c = SlamConfig::default();
    c.map.mode = mode;
    c.map.mapping = mapping;
    c.initial_pose = world::truth(0.0).0;
    // The scripted flight rolls and pitches by ±10° at 0.3–0.7 m/s, as a handheld box does: its
    // tilt is not a multirotor's acceleration (docs/design.md §8.1), so the model is off.
    c.matcher.tilt_acceleration = false;
    // The 3D map that 2D mode also records (paper Fig. 3) does not change the track: skip it.
    c.map.octree_in_2d_mode = mode == MapMode::ThreeD;
    c
}

/// What one run did.
struct Run {
    /// Position RMSE over all scans (m), the paper's measure.
    rmse: f64,
    /// Scans inserted into the map.
    mapped: usize,
    /// Mean time per scan of matching and of mapping (ms).
    ms: (f64, f64),
}

fn run(config: SlamConfig, noise: Noise) -> Run {
    let room = world::tilted();
    let mut rng = StdRng::seed_from_u64(7);
    let mut slam = Slam::new(config).unwrap();
    let (mut sum, mut matching, mut mapping) = (0.0, 0.0, 0.0);
    for i in 0..SCANS {
        let step = world::step(&room, i as f64 * 0.1, noise, &mut rng);
        let e = slam
            .process(&step.scan, &step.attitude, &step.altitude, None)
            .unwrap();
        sum += (e.pose.x - step.truth.x).powi(2) + (e.pose.y - step.truth.y).powi(2);
        matching += e.diagnostics.times.matching.as_secs_f64();
        mapping += e.diagnostics.times.mapping.as_secs_f64();
    }
    let per_scan_ms = |total: f64| total * 1e3 / SCANS as f64;
    Run {
        rmse: (sum / SCANS as f64).sqrt(),
        mapped: slam.scans_mapped(),
        ms: (per_scan_ms(matching), per_scan_ms(mapping)),
    }
}

fn compare_modes(name: &str, noise: Noise) {
    let three = run(config(MapMode::ThreeD, MappingPolicy::Constant), noise);
    let two = run(config(MapMode::TwoD, MappingPolicy::Constant), noise);
    let line = format!(
        "{name} scans, constant mapping: 3D RMSE {:.1} mm, 2D RMSE {:.1} mm \
         (per scan: 3D match {:.1} ms + map {:.1} ms, 2D {:.1} + {:.1} ms)",
        three.rmse * 1e3,
        two.rmse * 1e3,
        three.ms.0,
        three.ms.1,
        two.ms.0,
        two.ms.1
    );
    println!("{line}");
    assert!(three.rmse < 0.05, "{line}");
    assert!(two.rmse > 2.0 * three.rmse, "{line}");
    assert_eq!((three.mapped, two.mapped), (SCANS, SCANS));
}

#[test]
fn three_d_tracks_perfect_scans_and_two_d_does_not() {
    compare_modes("perfect", PERFECT);
}

#[test]
fn three_d_tracks_noisy_scans_and_two_d_does_not() {
    compare_modes("noisy", NOISY);
}

/// Hector's planar rule (0.4 m, 0.9 rad) maps under a quarter of the scans in both modes; in
/// mode 3d the default height/tilt triggers (0.025 m, 0.01 rad) also map the new slices a
/// tilting 2D scanner sees — most scans of this flight, still fewer than constant mapping.
#[test]
fn threshold_mapping_inserts_fewer_scans() {
    let threshold = run(config(MapMode::ThreeD, MappingPolicy::Threshold), PERFECT);
    let mut planar_config = config(MapMode::ThreeD, MappingPolicy::Threshold);
    planar_config.map.map_update_height_thresh = 0.0;
    planar_config.map.map_update_tilt_thresh = 0.0;
    let planar = run(planar_config, PERFECT);
    let hector = run(config(MapMode::TwoD, MappingPolicy::Threshold), PERFECT);
    println!(
        "threshold mapping, perfect scans: 3D {} of {SCANS} scans mapped, RMSE {:.1} mm; \
         3D with the planar rule only {} mapped, RMSE {:.1} mm; 2D {} mapped, RMSE {:.1} mm",
        threshold.mapped,
        threshold.rmse * 1e3,
        planar.mapped,
        planar.rmse * 1e3,
        hector.mapped,
        hector.rmse * 1e3
    );
    // Constant mapping maps all SCANS (asserted in `compare_modes`).
    assert!(planar.mapped < SCANS / 4 && hector.mapped < SCANS / 4);
    assert!(planar.mapped >= 1 && hector.mapped >= 1);
    assert!(threshold.mapped > planar.mapped && threshold.mapped < SCANS);
}

#[test]
fn unknown_space_widening_measured() {
    // The paper's heuristic as docs/design.md §5.4, eq. (15) reads it: the deepest existing
    // node, however coarse.
    // It widens the basin (src/matching/octree_map.rs) but costs tracking accuracy here,
    // which is why it is off by default: 379 mm against the defaults' 23 mm on these perfect
    // scans (with OctoMap's full update on every scan it read under 250 mm). The bound is the
    // accuracy matrix's divergence threshold.
    let mut c = config(MapMode::ThreeD, MappingPolicy::Constant);
    c.map.widen_unknown_space = true;
    let r = run(c, PERFECT);
    println!(
        "perfect scans, unknown-space widening on: 3D RMSE {:.1} mm",
        r.rmse * 1e3
    );
    assert!(r.rmse < 0.5, "{} m", r.rmse);
}

#[test]
fn rejected_inputs_leave_pose_and_map_untouched() {
    let room = world::tilted();
    let mut rng = StdRng::seed_from_u64(3);
    let mut slam = Slam::new(config(MapMode::ThreeD, MappingPolicy::Constant)).unwrap();
    for i in 0..10 {
        let s = world::step(&room, f64::from(i) * 0.1, PERFECT, &mut rng);
        slam.process(&s.scan, &s.attitude, &s.altitude, None)
            .unwrap();
    }
    let (pose, map, mapped) = (
        slam.pose(),
        slam.map_bytes_bt().unwrap(),
        slam.scans_mapped(),
    );
    let good = world::step(&room, 1.0, PERFECT, &mut rng);
    let mut backwards = good.scan.clone();
    backwards.stamp = 0.5;
    let mut blind = good.scan.clone();
    blind.ranges.fill(f32::NAN);
    let nan_attitude = Attitude {
        pitch: f64::NAN,
        ..good.attitude
    };
    let nan_altitude = Altitude {
        value: f64::NAN,
        ..good.altitude
    };
    let results = [
        slam.process(&backwards, &good.attitude, &good.altitude, None),
        slam.process(&blind, &good.attitude, &good.altitude, None),
        slam.process(&good.scan, &nan_attitude, &good.altitude, None),
        slam.process(&good.scan, &good.attitude, &nan_altitude, None),
    ];
    for r in &results {
        assert!(matches!(r, Err(Error::Rejected(_))), "{r:?}");
    }
    assert_eq!((slam.pose(), slam.scans_mapped()), (pose, mapped));
    assert!(slam.map_bytes_bt().unwrap() == map, "the map changed");
    slam.process(&good.scan, &good.attitude, &good.altitude, None)
        .unwrap();
    assert_eq!(slam.scans_mapped(), mapped + 1);
}

#[test]
fn a_config_file_reproduces_the_run() {
    let mut c = config(MapMode::TwoD, MappingPolicy::Threshold);
    c.filter.laser_max_dist = 15.0;
    c.map.octree_in_2d_mode = true;
    let path = std::env::temp_dir().join(format!("octoslam-pipeline-{}.toml", std::process::id()));
    c.save(&path).unwrap();
    let loaded = SlamConfig::load(&path).unwrap();
    std::fs::remove_file(&path).unwrap();
    assert_eq!(loaded, c);
    let poses = |config: SlamConfig| {
        let room = world::tilted();
        let mut rng = StdRng::seed_from_u64(5);
        let mut slam = Slam::new(config).unwrap();
        (0..20)
            .map(|i| {
                let s = world::step(&room, f64::from(i) * 0.1, PERFECT, &mut rng);
                slam.process(&s.scan, &s.attitude, &s.altitude, None)
                    .unwrap()
                    .pose
            })
            .collect::<Vec<_>>()
    };
    assert_eq!(poses(loaded), poses(c));
}

#[test]
#[ignore = "measurement: prints the 3D RMSE with and without z interpolation"]
fn map_options_measured() {
    for (name, noise) in [("perfect", PERFECT), ("noisy", NOISY)] {
        for z in [false, true] {
            let mut c = config(MapMode::ThreeD, MappingPolicy::Constant);
            c.map.interpolate_z = z;
            let r = run(c, noise);
            println!(
                "{name} scans, z interpolation {z}: 3D RMSE {:.1} mm",
                r.rmse * 1e3
            );
        }
    }
}

#[path = "slam_pipeline/sdf.rs"]
mod sdf;
