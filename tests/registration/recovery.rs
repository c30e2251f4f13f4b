//! Known start offsets up to ±0.3 m / ±15° are recovered in a box room, a corridor with a few
//! features and a room with tilted walls, against the 2D grid pyramid and the octree; 2D and
//! 3D agree on vertical walls with roll = pitch = 0.

use crate::matchers::{lv, matcher_2d, matcher_3d, mc, register, Matcher, MAX_RANGE};
use crate::scans::{grid, octree, view, View};
use crate::worlds;
use octoslam::scan::PlanarPose;
use octoslam_tools::sim::World;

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
    let world = worlds::box_room();
    let g = grid(&world, &box_room_views(), lv(), MAX_RANGE);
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
    let world = worlds::box_room();
    let tree = octree(&world, &box_room_views(), MAX_RANGE);
    let m = matcher_3d(&tree, lv(), mc());
    let tilted = View {
        roll: 0.12,
        pitch: -0.15,
        ..view(3.6, 2.6, -2.2, 1.4)
    };
    assert_recovers("box 3D", &m, &world, &[view(2.4, 1.9, 0.5, 1.2), tilted]);
}

#[test]
fn corridor_with_features_2d_and_3d_recover_offsets() {
    let world = worlds::corridor(true);
    let views = crate::corridor::corridor_views();
    let truths = [
        view(0.8, -0.2, 0.2, 1.2),
        View {
            roll: -0.1,
            pitch: 0.08,
            ..view(2.6, 0.2, 2.9, 1.3)
        },
    ];
    let g = grid(&world, &views, lv(), MAX_RANGE);
    assert_recovers("corridor 2D", &matcher_2d(&g, mc()), &world, &truths[..1]);
    let tree = octree(&world, &views, MAX_RANGE);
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
    let world = worlds::tilted();
    let views = tilted_views();
    let g = grid(&world, &views, lv(), MAX_RANGE);
    let level = [view(3.0, 2.5, 0.6, 1.2)];
    assert_recovers("tilted 2D", &matcher_2d(&g, mc()), &world, &level);
    let tree = octree(&world, &views, MAX_RANGE);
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

#[test]
fn two_d_and_three_d_agree_on_vertical_walls_at_zero_roll_pitch() {
    let world = worlds::box_room();
    let views = box_room_views();
    let g = grid(&world, &views, lv(), MAX_RANGE);
    let tree = octree(&world, &views, MAX_RANGE);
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
