//! Registration on synthetic maps (issue #4, tests): known start offsets up to ±0.3 m / ±15°
//! are recovered in a box room, a corridor with a few features and a room with tilted walls,
//! against the 2D grid pyramid (the Hector baseline) and the octree (OctoSLAM, via
//! [`OctreeMap`]); the covariance of a featureless corridor is large along it and small across
//! (for the octree: mapped without grazing rays, which texture its walls);
//! 2D and 3D agree on vertical walls with roll = pitch = 0.
//!
//! The worlds are rectangles in 3D, ray-cast here by hand (no dependence on `octoslam_tools::sim`);
//! the maps are built from perfect scans, the matched scan is a perfect scan from the truth.

use nalgebra::Rotation3;
use octoslam::config::MapConfig;
use octoslam::grid2d::{GridConfig, GridPyramid};
use octoslam::matching::octree_map::OctreeMap;
use octoslam::matching::{match_scan, MatchResult, MatcherConfig, StabilizedScan};
use octoslam::math::{Vec2, Vec3};
use octoslam::octree::{InsertOptions, OcTree, Point3f};
use octoslam::scan::PlanarPose;

/// A rectangle `p0 + a·u + b·v`, a, b ∈ [0, 1], u ⊥ v (map frame, m).
struct Quad {
    p0: Vec3,
    u: Vec3,
    v: Vec3,
}

/// Walls are moved off the 5 cm lattice, as real walls are.
const OFF_LATTICE: Vec3 = Vec3::new(0.013, 0.021, 0.0);

/// A wall from (a) to (b) on the floor up to height `h`, leaning by `lean` (m per m of height)
/// to the left of a→b.
fn wall(a: (f64, f64), b: (f64, f64), h: f64, lean: f64) -> Quad {
    let (a, b) = (Vec3::new(a.0, a.1, 0.0), Vec3::new(b.0, b.1, 0.0));
    let u = b - a;
    let left = Vec3::new(-u.y, u.x, 0.0).normalize();
    Quad {
        p0: a + OFF_LATTICE,
        u,
        v: Vec3::new(0.0, 0.0, h) + left * (lean * h),
    }
}

/// A horizontal rectangle [x0, x1] × [y0, y1] at height z.
fn slab(x: (f64, f64), y: (f64, f64), z: f64) -> Quad {
    Quad {
        p0: Vec3::new(x.0, y.0, z),
        u: Vec3::new(x.1 - x.0, 0.0, 0.0),
        v: Vec3::new(0.0, y.1 - y.0, 0.0),
    }
}

/// A vertical box (pillar) [x0, x1] × [y0, y1], height h.
fn pillar(x: (f64, f64), y: (f64, f64), h: f64) -> Vec<Quad> {
    let c = [(x.0, y.0), (x.1, y.0), (x.1, y.1), (x.0, y.1)];
    (0..4).map(|i| wall(c[i], c[(i + 1) % 4], h, 0.0)).collect()
}

struct World {
    quads: Vec<Quad>,
}

impl World {
    /// A 6 m × 4.5 m × 3 m room with floor and ceiling.
    fn box_room() -> Self {
        let c = [(0.0, 0.0), (6.0, 0.0), (6.0, 4.5), (0.0, 4.5)];
        let mut quads: Vec<Quad> = (0..4)
            .map(|i| wall(c[i], c[(i + 1) % 4], 3.0, 0.0))
            .collect();
        quads.push(slab((0.0, 6.0), (0.0, 4.5), 0.0));
        quads.push(slab((0.0, 6.0), (0.0, 4.5), 3.0));
        Self { quads }
    }

    /// A 40 m corridor along x, 2 m wide, 3 m high; with `features`, three pillars.
    fn corridor(features: bool) -> Self {
        let mut quads = vec![
            wall((-20.0, -1.0), (20.0, -1.0), 3.0, 0.0),
            wall((20.0, 1.0), (-20.0, 1.0), 3.0, 0.0),
            slab((-20.0, 20.0), (-1.0, 1.0), 0.0),
            slab((-20.0, 20.0), (-1.0, 1.0), 3.0),
        ];
        if features {
            quads.extend(pillar((-2.0, -1.7), (-1.0, -0.7), 3.0));
            quads.extend(pillar((1.5, 2.0), (0.75, 1.0), 3.0));
            quads.extend(pillar((4.0, 4.4), (-1.0, -0.8), 3.0));
        }
        Self { quads }
    }

    /// A 7 m × 5.5 m × 3 m room: the wall at x = 7 leans in by 20°, the one at y = 5.5 leans
    /// out by 15°, the wall at x = 0 leans in by 10°.
    fn tilted() -> Self {
        let (t20, t15, t10) = (
            20f64.to_radians().tan(),
            15f64.to_radians().tan(),
            10f64.to_radians().tan(),
        );
        let quads = vec![
            wall((0.0, 0.0), (7.0, 0.0), 3.0, 0.0),
            wall((7.0, 0.0), (7.0, 5.5), 3.0, t20),
            wall((7.0, 5.5), (0.0, 5.5), 3.0, -t15),
            wall((0.0, 5.5), (0.0, 0.0), 3.0, t10),
            slab((-1.0, 8.0), (-1.0, 7.0), 0.0),
            slab((-1.0, 8.0), (-1.0, 7.0), 3.0),
        ];
        Self { quads }
    }

    /// Distance from `o` along unit `d` to the nearest rectangle.
    fn cast(&self, o: &Vec3, d: &Vec3) -> Option<f64> {
        let mut best: Option<f64> = None;
        for q in &self.quads {
            let n = q.u.cross(&q.v);
            let denom = n.dot(d);
            if denom.abs() < 1e-12 {
                continue;
            }
            let t = n.dot(&(q.p0 - o)) / denom;
            let w = o + d * t - q.p0;
            let (a, b) = (
                w.dot(&q.u) / q.u.norm_squared(),
                w.dot(&q.v) / q.v.norm_squared(),
            );
            if t > 1e-9 && (0.0..=1.0).contains(&a) && (0.0..=1.0).contains(&b) {
                best = Some(best.map_or(t, |x| x.min(t)));
            }
        }
        best
    }
}

/// Where the laser is: planar pose, height and attitude (roll, pitch in rad).
#[derive(Clone, Copy, Debug)]
struct View {
    pose: PlanarPose,
    z: f64,
    roll: f64,
    pitch: f64,
}

fn view(x: f64, y: f64, yaw: f64, z: f64) -> View {
    View {
        pose: PlanarPose::new(x, y, yaw),
        z,
        roll: 0.0,
        pitch: 0.0,
    }
}

const MAX_RANGE: f64 = 8.0;

/// The beams of a survey from `v` that meet the corridor's walls within 10° of their normal
/// (beams at ±80°…±100° of the view's yaw, every 0.25°), so none grazes a wall.
fn survey_scan(world: &World, v: &View) -> Vec<Vec3> {
    let map_from_stabilized = Rotation3::from_euler_angles(0.0, 0.0, v.pose.yaw);
    let origin = Vec3::new(v.pose.x, v.pose.y, v.z);
    (0..=80)
        .flat_map(|i| [80.0 + 0.25 * i as f64, -80.0 - 0.25 * i as f64])
        .filter_map(|deg: f64| {
            let a = deg.to_radians();
            let dir = Vec3::new(a.cos(), a.sin(), 0.0);
            let r = world.cast(&origin, &(map_from_stabilized * dir))?;
            (r <= MAX_RANGE).then_some(dir * r)
        })
        .collect()
}

/// A perfect 270° scan of 541 beams from `v`: endpoints d' = Ry(θ)·Rx(φ)·d in the stabilized
/// frame (the laser at the base origin).
fn scan(world: &World, v: &View) -> Vec<Vec3> {
    let stabilized_from_laser = Rotation3::from_euler_angles(v.roll, v.pitch, 0.0);
    let map_from_stabilized = Rotation3::from_euler_angles(0.0, 0.0, v.pose.yaw);
    let origin = Vec3::new(v.pose.x, v.pose.y, v.z);
    (0..541)
        .filter_map(|i| {
            let a = (-135.0 + 0.5 * i as f64).to_radians();
            let dir = stabilized_from_laser * Vec3::new(a.cos(), a.sin(), 0.0);
            let r = world.cast(&origin, &(map_from_stabilized * dir))?;
            (r <= MAX_RANGE).then_some(dir * r)
        })
        .collect()
}

fn to_map(v: &View, points: &[Vec3]) -> Vec<Vec3> {
    points.iter().map(|d| v.pose.transform(d, v.z)).collect()
}

/// The 2D grid (`levels` levels) from level scans at `views`.
fn grid(world: &World, views: &[View], levels: usize) -> GridPyramid {
    let config = GridConfig {
        map_multi_res_levels: levels,
        ..GridConfig::default()
    };
    let mut grid = GridPyramid::new(&config).expect("grid config");
    for v in views {
        let hits: Vec<Vec2> = to_map(v, &scan(world, v)).iter().map(|p| p.xy()).collect();
        grid.insert_scan(&Vec2::new(v.pose.x, v.pose.y), &hits, &[])
            .expect("inside the grid");
    }
    grid
}

/// The 5 cm octree from scans at `views`, each repeated at heights 0.3 … 2.5 m.
/// The SLAM's octree (`MapConfig`'s sensor model: hit 0.7, miss 0.45, clamping 0.12 / 0.97)
/// with the views' scans inserted at every height 0.3 … 2.5 m.
fn octree(world: &World, views: &[View]) -> OcTree {
    octree_from(world, views, scan)
}

/// [`octree`] with the beams of `beams` at each view and height.
fn octree_from(world: &World, views: &[View], beams: fn(&World, &View) -> Vec<Vec3>) -> OcTree {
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
            let cloud: Vec<Point3f> = to_map(&v, &beams(world, &v)).iter().map(f).collect();
            let origin = f(&Vec3::new(v.pose.x, v.pose.y, v.z));
            tree.insert_point_cloud(&cloud, origin, &InsertOptions::default());
        }
    }
    tree
}

fn register(
    map: &dyn Fn(&StabilizedScan<'_>, &PlanarPose) -> MatchResult,
    world: &World,
    truth: &View,
    start: &PlanarPose,
) -> MatchResult {
    let points = scan(world, truth);
    let s = StabilizedScan {
        points_in_stabilized: &points,
        z: truth.z,
    };
    map(&s, start)
}

/// Start offsets (dx, dy, dyaw): up to 0.3 m and 15°.
fn offsets() -> Vec<(f64, f64, f64)> {
    let d = 15f64.to_radians();
    let c = 0.3 / 2f64.sqrt();
    vec![
        (0.3, 0.0, 0.0),
        (-0.3, 0.0, 0.0),
        (0.0, 0.3, 0.0),
        (0.0, -0.3, 0.0),
        (0.0, 0.0, d),
        (0.0, 0.0, -d),
        (c, c, d),
        (-c, c, -d),
        (c, -c, -d),
        (-c, -c, d),
    ]
}

type Matcher<'m> = Box<dyn Fn(&StabilizedScan<'_>, &PlanarPose) -> MatchResult + 'm>;

fn matcher_2d<'m>(grid: &'m GridPyramid, config: MatcherConfig) -> Matcher<'m> {
    Box::new(move |s, start| match_scan(grid, s, start, &config).expect("match"))
}

fn matcher_3d<'m>(tree: &'m OcTree, levels: usize, config: MatcherConfig) -> Matcher<'m> {
    Box::new(move |s, start| {
        let map = OctreeMap::new(tree, levels).expect("levels");
        match_scan(&map, s, start, &config).expect("match")
    })
}

/// Errors (m, rad) of the match from every offset start; the failures beyond (xy, yaw) listed.
fn recovery_failures(m: &Matcher<'_>, world: &World, truth: &View, tol: (f64, f64)) -> Vec<String> {
    let t = truth.pose;
    offsets()
        .into_iter()
        .filter_map(|(dx, dy, dyaw)| {
            let start = PlanarPose::new(t.x + dx, t.y + dy, t.yaw + dyaw);
            let r = register(m, world, truth, &start);
            let e = (r.pose.x - t.x).hypot(r.pose.y - t.y);
            let ey = (r.pose.yaw - t.yaw).abs();
            (e > tol.0 || ey > tol.1)
                .then(|| format!("start ({dx:.3},{dy:.3},{dyaw:.3}): err {e:.3} m {ey:.4} rad"))
        })
        .collect()
}

/// Levels for the ±0.3 m / ±15° recovery. At the defaults (L = 3, 20 cm coarsest cells, 6/4
/// iterations) the combined 0.3 m + 15° starts end 0.17–0.38 m off (box room, tilted walls)
/// and the 2D corridor slides 2.2 m along x from 0.3 m across; 12/12 iterations at L = 3 do
/// not fix it. L = 4 (40 cm) with 10 fine / 10 coarse iterations recovers every start.
fn lv() -> usize {
    4
}
/// 10 fine / 10 coarse Gauss–Newton steps (hector: 6 / 4; at L = 4 with 6 / 4 one combined
/// start in the 2D corridor stops 0.175 m along x).
fn mc() -> MatcherConfig {
    MatcherConfig {
        fine_iterations: 10,
        coarse_iterations: 10,
        ..MatcherConfig::hector()
    }
}

/// Tolerances: walls off the lattice bias the optimum by up to half a cell (2.5 cm).
const TOL: (f64, f64) = (0.03, 0.01);

fn assert_recovers(label: &str, m: &Matcher<'_>, world: &World, truths: &[View]) {
    let mut failures = Vec::new();
    for truth in truths {
        for f in recovery_failures(m, world, truth, TOL) {
            failures.push(format!("{label} truth {:?}: {f}", truth.pose));
        }
    }
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

fn box_room_views() -> Vec<View> {
    vec![
        view(1.5, 1.2, 0.3, 1.2),
        view(4.5, 3.3, 2.5, 1.2),
        view(4.2, 1.0, -2.0, 1.2),
        view(1.3, 3.5, -0.9, 1.2),
    ]
}

#[test]
fn box_room_2d_recovers_offsets() {
    let world = World::box_room();
    let g = grid(&world, &box_room_views(), lv());
    let m = matcher_2d(&g, mc());
    assert_recovers(
        "box 2D",
        &m,
        &world,
        &[view(2.4, 1.9, 0.5, 1.2), view(3.6, 2.6, -2.2, 1.2)],
    );
}

#[test]
fn box_room_3d_recovers_offsets_also_tilted() {
    let world = World::box_room();
    let tree = octree(&world, &box_room_views());
    let m = matcher_3d(&tree, lv(), mc());
    let tilted = View {
        roll: 0.12,
        pitch: -0.15,
        ..view(3.6, 2.6, -2.2, 1.4)
    };
    assert_recovers("box 3D", &m, &world, &[view(2.4, 1.9, 0.5, 1.2), tilted]);
}

/// Survey positions every 0.1 m along the corridor's axis, so that the ±10° beams of
/// [`survey_scan`] (±0.18 m along each wall) cover the walls without gaps.
fn survey_views() -> Vec<View> {
    (0..=190)
        .map(|i| view(-8.5 + 0.1 * i as f64, 0.0, 0.0, 1.2))
        .collect()
}

fn corridor_views() -> Vec<View> {
    // Dense along the corridor: sparse views leave the far walls sampled with gaps (unknown
    // cells between hits), a texture along x that a real featureless corridor does not have.
    (0..19)
        .map(|i| {
            view(
                -8.0 + i as f64,
                0.0,
                if i % 2 == 0 { 0.0 } else { 3.1 },
                1.2,
            )
        })
        .collect()
}

#[test]
fn corridor_with_features_2d_and_3d_recover_offsets() {
    let world = World::corridor(true);
    let views = corridor_views();
    let truths = [
        view(0.8, -0.2, 0.2, 1.2),
        View {
            roll: -0.1,
            pitch: 0.08,
            ..view(2.6, 0.2, 2.9, 1.3)
        },
    ];
    let g = grid(&world, &views, lv());
    assert_recovers("corridor 2D", &matcher_2d(&g, mc()), &world, &truths[..1]);
    let tree = octree(&world, &views);
    assert_recovers(
        "corridor 3D",
        &matcher_3d(&tree, lv(), mc()),
        &world,
        &truths,
    );
}

fn tilted_views() -> Vec<View> {
    vec![
        view(1.5, 1.5, 0.4, 1.2),
        view(5.0, 4.0, 2.6, 1.2),
        view(5.2, 1.2, -2.0, 1.2),
        view(1.4, 4.2, -0.8, 1.2),
    ]
}

#[test]
fn tilted_walls_2d_and_3d_recover_offsets() {
    let world = World::tilted();
    let views = tilted_views();
    let g = grid(&world, &views, lv());
    let level = [view(3.0, 2.5, 0.6, 1.2)];
    assert_recovers("tilted 2D", &matcher_2d(&g, mc()), &world, &level);
    let tree = octree(&world, &views);
    let truths = [
        view(3.0, 2.5, 0.6, 1.2),
        View {
            roll: 0.15,
            pitch: -0.1,
            ..view(3.8, 2.9, -2.4, 1.6)
        },
        View {
            roll: -0.1,
            pitch: 0.17,
            ..view(2.6, 2.1, 1.9, 0.9)
        },
    ];
    assert_recovers("tilted 3D", &matcher_3d(&tree, lv(), mc()), &world, &truths);
}

/// σ along x and across (y) of the match at the truth.
fn sigmas(r: &MatchResult) -> (f64, f64) {
    (r.covariance[(0, 0)].sqrt(), r.covariance[(1, 1)].sqrt())
}

/// (σ along, σ across, H's eigenvalues) of the match at the truth in the plain and the
/// featured corridor: mode "2D" (the grid from the views' scans), "3D" (the octree from the
/// same scans) or "3D survey" (the octree from [`survey_scan`]s at the same views).
fn corridor_covariances(mode: &str) -> [(f64, f64, Vec3); 2] {
    let truth = view(0.8, -0.2, 0.2, 1.2);
    let views = corridor_views();
    [World::corridor(false), World::corridor(true)].map(|world| {
        let r = if mode == "2D" {
            let g = grid(&world, &views, lv());
            let m = matcher_2d(&g, mc());
            register(&m, &world, &truth, &truth.pose)
        } else {
            let tree = if mode == "3D survey" {
                octree_from(&world, &survey_views(), survey_scan)
            } else {
                octree_from(&world, &views, scan)
            };
            let m = matcher_3d(&tree, lv(), mc());
            register(&m, &world, &truth, &truth.pose)
        };
        let (along, across) = sigmas(&r);
        eprintln!(
            "{mode}: sigma along {along:.3e} across {across:.3e} eig {:?}",
            r.eigenvalues
        );
        (along, across, r.eigenvalues)
    })
}

fn assert_corridor_covariance(mode: &str) {
    let [(along, across, ev), (f_along, f_across, _)] = corridor_covariances(mode);
    assert!(
        across < 0.01 && f_across < 0.01,
        "{mode}: across {across} / {f_across}"
    );
    assert!(
        along > 100.0 * across,
        "{mode} plain: along {along} across {across}"
    );
    assert!(
        ev.min() < 1e-3 * ev.max(),
        "{mode} plain: not degenerate, {ev:?}"
    );
    assert!(
        along > 10.0 * f_along,
        "{mode}: pillars do not fix x: {along} vs {f_along}"
    );
}

#[test]
fn featureless_corridor_covariance_2d_is_large_along_and_small_across() {
    assert_corridor_covariance("2D");
}

/// The registration's covariance on a featureless octree: the corridor mapped by beams that
/// meet its walls within 10° of the normal ([`survey_views`], [`survey_scan`]), matched with
/// the full 270° scan. Measured: plain σ along 5.2 m (H's smallest eigenvalue 0), across
/// 0.33 mm; with the pillars σ along 3.5 mm.
#[test]
fn featureless_corridor_covariance_3d_is_large_along_and_small_across() {
    assert_corridor_covariance("3D survey");
}

/// The octree built from the same grazing 270° scans as the 2D grid is not featureless
/// along the walls, so its covariance ratio stays far below the survey's. A ray that meets a
/// wall at a grazing angle crosses the wall's own row of cells for (distance to the cell edge)
/// / tan(angle) before its endpoint and marks those cells free; the wall row ends up 0.6–0.97
/// in a pattern that depends on where the views were (hector's grid has the same rays but no
/// clamping, so its walls saturate). Measured with the SLAM's sensor model (miss 0.45): σ
/// along 5.1 mm, across 0.39 mm (ratio 13), H's smallest eigenvalue 3.8·10² of 2.4·10⁵;
/// OctoMap's (miss 0.4): ratio 6. Tried (2026-12-17): views every 0.1–0.25 m and off the
/// lattice (ratio 13–16), clamping max 0.99 / 0.999 (11), free space stopped `0.025 m /
/// sin(incidence)` before each endpoint (32), 0.05 m / sin (31). This is the texture that
/// lets the SLAM slide along featureless corridor walls (README, "What still falls short").
/// The check: along still exceeds across several times, the survey's ratio is more than twice
/// as high, and so is its eigenvalue spread.
#[test]
fn corridor_covariance_3d_from_grazing_scans_is_textured() {
    let [(along, across, ev), _] = corridor_covariances("3D");
    let [(s_along, s_across, s_ev), _] = corridor_covariances("3D survey");
    assert!(along > 5.0 * across, "along {along} across {across}");
    assert!(
        s_along / s_across > 2.0 * along / across,
        "survey ratio {} vs scans {}",
        s_along / s_across,
        along / across
    );
    assert!(ev.min() / ev.max() > s_ev.min() / s_ev.max());
}

#[test]
fn two_d_and_three_d_agree_on_vertical_walls_at_zero_roll_pitch() {
    let world = World::box_room();
    let views = box_room_views();
    let g = grid(&world, &views, lv());
    let tree = octree(&world, &views);
    let (m2, m3) = (matcher_2d(&g, mc()), matcher_3d(&tree, lv(), mc()));
    let truth = view(2.4, 1.9, 0.5, 1.2);
    let t = truth.pose;
    for (dx, dy, dyaw) in [(0.0, 0.0, 0.0), (0.1, -0.05, 0.05), (-0.08, 0.1, -0.08)] {
        let start = PlanarPose::new(t.x + dx, t.y + dy, t.yaw + dyaw);
        let (a, b) = (
            register(&m2, &world, &truth, &start).pose,
            register(&m3, &world, &truth, &start).pose,
        );
        let d = (a.x - b.x).hypot(a.y - b.y);
        eprintln!("2D {a:?} 3D {b:?}: {d:.4} m");
        assert!(
            d < 0.03 && (a.yaw - b.yaw).abs() < 0.01,
            "2D {a:?} vs 3D {b:?}"
        );
    }
}
