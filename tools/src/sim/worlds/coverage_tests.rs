//! Whether a short-range scan pins the vehicle down everywhere along simulated flights: from
//! poses along flights of every pilot, the URG-04LX's beams (240°, 5.6 m) are cast exactly and
//! the surface normals of their hits summed into the 2 × 2 information matrix of a horizontal
//! translation, `Σ n_xy n_xyᵀ`. A stretch where the scan sees only the two long walls of a hall
//! has one eigenvalue near 0 (the position along the hall is unobservable without odometry);
//! the smallest eigenvalue must stay above a floor everywhere.

use crate::sim::geometry::Ray;
use crate::sim::{LaserModel, PilotStyle, Trajectory, World};
use octoslam::math::Vec3;

/// Smallest eigenvalue of `Σ n_xy n_xyᵀ` over the URG's beams that hit within its range, from
/// the pose of `traj` at `t`.
fn translation_information(world: &World, traj: &Trajectory, t: f64) -> f64 {
    let laser = LaserModel::urg_04lx();
    let pose = traj.map_from_base(t);
    let origin = pose.translation.vector;
    let (mut a, mut b, mut c) = (0.0, 0.0, 0.0);
    for k in 0..laser.beams {
        let angle = laser.angle_min() + k as f64 * laser.angle_increment();
        let dir = pose.rotation * Vec3::new(angle.cos(), angle.sin(), 0.0);
        let Ok(ray) = Ray::new(origin, dir) else {
            continue;
        };
        if let Some(hit) = world.cast(&ray, laser.range_max) {
            let (nx, ny) = (hit.normal.x, hit.normal.y);
            a += nx * nx;
            b += nx * ny;
            c += ny * ny;
        }
    }
    // Smallest eigenvalue of [[a, b], [b, c]].
    0.5 * (a + c) - (0.25 * (a - c).powi(2) + b * b).sqrt()
}

/// The smallest information over flights of `pilots` (seeds 1–2, 60 s, every 0.25 s) and
/// where it occurs.
fn weakest_pose(name: &str, pilots: &[PilotStyle]) -> (f64, String) {
    let world = World::by_name(name).unwrap();
    let mut weakest = (f64::INFINITY, String::new());
    for &pilot in pilots {
        for seed in [1, 2] {
            let cfg = pilot.trajectory_config();
            let traj = Trajectory::generate(&world, &cfg, seed, 60.0).unwrap();
            for k in 0..240 {
                let t = k as f64 * 0.25;
                let info = translation_information(&world, &traj, t);
                if info < weakest.0 {
                    let p = traj.position(t);
                    let at = format!("{} seed {seed} t {t:.2} at {p:.2?}", pilot.name());
                    weakest = (info, at);
                }
            }
        }
    }
    weakest
}

/// The floor on the smallest eigenvalue: as much as ten beams hitting a surface square on to
/// the weak direction.
const MIN_INFORMATION: f64 = 10.0;

#[test]
#[ignore = "a diagnostic: prints the weakest pose of every world and pilot"]
fn print_weakest_poses() {
    for name in World::NAMES {
        for pilot in PilotStyle::ALL {
            let (info, at) = weakest_pose(name, &[pilot]);
            eprintln!("{name}: {info:.2} ({at})");
        }
    }
}

#[test]
fn long_hall_has_structure_within_urg_range_along_every_flight() {
    let (info, at) = weakest_pose("long_hall", &PilotStyle::ALL);
    assert!(info >= MIN_INFORMATION, "long_hall: {info:.2} ({at})");
}

/// The brisk pilot is left out: tilted by up to 15° under the deck's 1.05 m underside, its scan
/// plane meets the floor on one side and the underside on the other within 2–4 m (information
/// 2 at the weakest pose of seed 2), which is what the world is for.
#[test]
fn mezzanine_has_structure_within_urg_range_along_calm_flights() {
    let (info, at) = weakest_pose("mezzanine", &[PilotStyle::Gentle, PilotStyle::Normal]);
    assert!(info >= MIN_INFORMATION, "mezzanine: {info:.2} ({at})");
}

#[test]
fn a_bare_hall_fails_the_check() {
    use crate::sim::geometry::{Aabb, Rect};
    use octoslam::math::Vec2;
    // Two 40 m walls 4 m apart: along the hall nothing within 5.6 m away from the ends.
    let prims = vec![
        Rect::horizontal((-1.0, 41.0), (-1.0, 5.0), 0.0).into(),
        Rect::vertical(Vec2::new(0.0, 0.0), Vec2::new(40.0, 0.0), 0.0, 3.0).into(),
        Rect::vertical(Vec2::new(0.0, 4.0), Vec2::new(40.0, 4.0), 0.0, 3.0).into(),
    ];
    let region = Aabb::from_ranges((10.0, 30.0), (1.0, 3.0), (0.5, 2.5));
    let start = Aabb::from_ranges((19.0, 21.0), (1.5, 2.5), (0.8, 1.2));
    let world = World::new("bare", prims, region, start).unwrap();
    let traj =
        Trajectory::generate(&world, &PilotStyle::Normal.trajectory_config(), 1, 5.0).unwrap();
    assert!(translation_information(&world, &traj, 2.0) < 1.0);
}
