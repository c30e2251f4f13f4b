//! Perfect scans of the synthetic worlds (the simulator's exact ray casting, no noise) and the
//! maps built from them: the 2D grid pyramid and the SLAM's 5 cm octree.
//!
//! Entry points: [`View`] / [`view`] (where the laser is), [`scan`] (270°, 541 beams),
//! [`survey_scan`] (only beams near a corridor wall's normal), [`grid`], [`octree`],
//! [`octree_from`].

use nalgebra::Rotation3;
use octoslam::config::MapConfig;
use octoslam::grid2d::{GridConfig, GridPyramid};
use octoslam::math::{Vec2, Vec3};
use octoslam::octree::{InsertOptions, OcTree, Point3f};
use octoslam::scan::PlanarPose;
use octoslam_tools::sim::geometry::Ray;
use octoslam_tools::sim::World;

/// Where the laser is: planar pose, height and attitude (roll, pitch in rad).
#[derive(Clone, Copy, Debug)]
pub struct View {
    pub pose: PlanarPose,
    pub z: f64,
    pub roll: f64,
    pub pitch: f64,
}

/// A level view at (x, y, yaw) and height z.
pub fn view(x: f64, y: f64, yaw: f64, z: f64) -> View {
    View {
        pose: PlanarPose::new(x, y, yaw),
        z,
        roll: 0.0,
        pitch: 0.0,
    }
}

/// The endpoints d' = Ry(θ)·Rx(φ)·d (stabilized frame, the laser at the base origin) of the
/// beams at `angles` (rad, in the laser's plane) from `v` that hit within `max_range`.
fn beams(world: &World, v: &View, max_range: f64, angles: impl Iterator<Item = f64>) -> Vec<Vec3> {
    let stabilized_from_laser = Rotation3::from_euler_angles(v.roll, v.pitch, 0.0);
    let map_from_stabilized = Rotation3::from_euler_angles(0.0, 0.0, v.pose.yaw);
    let origin = Vec3::new(v.pose.x, v.pose.y, v.z);
    angles
        .filter_map(|a| {
            let dir = stabilized_from_laser * Vec3::new(a.cos(), a.sin(), 0.0);
            let ray = Ray {
                origin,
                dir: map_from_stabilized * dir,
            };
            Some(dir * world.cast(&ray, max_range)?.t)
        })
        .collect()
}

/// A perfect 270° scan of 541 beams (every 0.5°) from `v`, ranges up to `max_range` (m).
pub fn scan(world: &World, v: &View, max_range: f64) -> Vec<Vec3> {
    let angles = (0..541).map(|i| (-135.0 + 0.5 * i as f64).to_radians());
    beams(world, v, max_range, angles)
}

/// The beams of a survey from `v` that meet the corridor's walls within 10° of their normal
/// (beams at ±80°…±100° of the view's yaw, every 0.25°), so none grazes a wall.
pub fn survey_scan(world: &World, v: &View, max_range: f64) -> Vec<Vec3> {
    let angles = (0..=80)
        .flat_map(|i| [80.0 + 0.25 * i as f64, -80.0 - 0.25 * i as f64])
        .map(f64::to_radians);
    beams(world, v, max_range, angles)
}

/// Stabilized-frame endpoints seen from `v` in the map frame.
pub fn to_map(v: &View, points: &[Vec3]) -> Vec<Vec3> {
    points.iter().map(|d| v.pose.transform(d, v.z)).collect()
}

/// The 2D grid (`levels` levels, otherwise [`GridConfig::default`]) from [`scan`]s at `views`.
pub fn grid(world: &World, views: &[View], levels: usize, max_range: f64) -> GridPyramid {
    let config = GridConfig {
        map_multi_res_levels: levels,
        ..GridConfig::default()
    };
    let mut grid = GridPyramid::new(&config).expect("grid config");
    for v in views {
        let points = scan(world, v, max_range);
        let hits: Vec<Vec2> = to_map(v, &points).iter().map(|p| p.xy()).collect();
        grid.insert_scan(&Vec2::new(v.pose.x, v.pose.y), &hits, &[])
            .expect("inside the grid");
    }
    grid
}

/// A scan function: [`scan`] or [`survey_scan`].
pub type Beams = fn(&World, &View, f64) -> Vec<Vec3>;

/// The SLAM's 5 cm octree (`MapConfig`'s sensor model: hit 0.7, miss 0.45, clamping
/// 0.12 / 0.97) with [`scan`]s (up to `max_range`) from the views inserted at every height
/// 0.3 … 2.5 m.
pub fn octree(world: &World, views: &[View], max_range: f64) -> OcTree {
    octree_from(world, views, max_range, scan)
}

/// [`octree`] with the beams of `beams` at each view and height.
pub fn octree_from(world: &World, views: &[View], max_range: f64, beams: Beams) -> OcTree {
    let mut tree = OcTree::new(0.05).expect("resolution");
    let map = MapConfig::default();
    let params = tree.params_mut();
    params.set_prob_hit(map.prob_hit).expect("prob_hit");
    params.set_prob_miss(map.prob_miss).expect("prob_miss");
    params
        .set_clamping_thres_min(map.clamping_thres_min)
        .expect("clamping min");
    params
        .set_clamping_thres_max(map.clamping_thres_max)
        .expect("clamping max");
    let f = |p: &Vec3| [p.x as f32, p.y as f32, p.z as f32];
    for v in views {
        for k in 0..=44 {
            let v = View {
                z: 0.3 + 0.05 * k as f64,
                ..*v
            };
            let points = beams(world, &v, max_range);
            let cloud: Vec<Point3f> = to_map(&v, &points).iter().map(f).collect();
            let origin = f(&Vec3::new(v.pose.x, v.pose.y, v.z));
            tree.insert_point_cloud(&cloud, origin, &InsertOptions::default());
        }
    }
    tree
}
