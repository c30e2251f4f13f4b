//! Tests of the correlative start on a synthetic 2D map: a room with a pillar, drawn into a
//! [`GridPyramid`] from ray-cast scans.

use super::*;
use crate::grid2d::{GridConfig, GridPyramid};
use crate::matching::quality::occupancy_fit;
use crate::matching::{match_scan, CorrelativeStart, MatcherConfig};
use crate::math::Vec2;

/// A 9 m × 6 m room with a 1 m × 0.6 m pillar off its centre and a 1 m notch in one wall.
fn walls() -> Vec<(Vec2, Vec2)> {
    let ring = |c: &[(f64, f64)]| -> Vec<(Vec2, Vec2)> {
        (0..c.len())
            .map(|i| {
                let (a, b) = (c[i], c[(i + 1) % c.len()]);
                (Vec2::new(a.0, a.1), Vec2::new(b.0, b.1))
            })
            .collect()
    };
    let room = [
        (-4.5, -3.0),
        (4.5, -3.0),
        (4.5, 3.0),
        (1.0, 3.0),
        (1.0, 2.2),
        (0.0, 2.2),
        (0.0, 3.0),
        (-4.5, 3.0),
    ];
    let pillar = [(1.5, -1.0), (2.5, -1.0), (2.5, -0.4), (1.5, -0.4)];
    let mut all = ring(&room);
    all.extend(ring(&pillar));
    // On 5 cm cell centres, so that the map's optimum is the true pose (no quantization bias).
    let on_centres = Vec2::new(0.025, 0.025);
    all.iter()
        .map(|(a, b)| (a + on_centres, b + on_centres))
        .collect()
}

/// Range from `origin` along the unit `dir` to the nearest wall.
fn cast(walls: &[(Vec2, Vec2)], origin: &Vec2, dir: &Vec2) -> Option<f64> {
    let cross = |a: &Vec2, b: &Vec2| a.x * b.y - a.y * b.x;
    walls
        .iter()
        .filter_map(|(a, b)| {
            let e = b - a;
            let denom = cross(dir, &e);
            let w = a - origin;
            let (t, u) = (cross(&w, &e) / denom, cross(&w, dir) / denom);
            (denom.abs() > 1e-12 && t > 1e-9 && (0.0..=1.0).contains(&u)).then_some(t)
        })
        .min_by(f64::total_cmp)
}

/// A 240° scan of 480 beams at `pose`, endpoints in the stabilized frame.
fn scan_at(pose: &PlanarPose) -> Vec<Vec3> {
    let walls = walls();
    let origin = Vec2::new(pose.x, pose.y);
    (0..480)
        .filter_map(|i| {
            let a = (-120.0 + 0.5 * f64::from(i)).to_radians();
            let dir = Vec2::new((a + pose.yaw).cos(), (a + pose.yaw).sin());
            let r = cast(&walls, &origin, &dir).filter(|r| *r < 8.0)?;
            Some(Vec3::new(r * a.cos(), r * a.sin(), 0.0))
        })
        .collect()
}

/// The hector-default pyramid (5 cm, 3 levels) filled from scans at a few poses.
fn room_grid() -> GridPyramid {
    let mut grid = GridPyramid::new(&GridConfig::default()).unwrap();
    for pose in [
        PlanarPose::new(-2.0, 0.0, 0.0),
        PlanarPose::new(2.0, 1.0, 2.5),
        PlanarPose::new(0.0, -1.5, -1.6),
        PlanarPose::new(-3.0, 1.5, 1.0),
    ] {
        let hits: Vec<Vec2> = scan_at(&pose)
            .iter()
            .map(|d| pose.transform(d, 0.0).xy())
            .collect();
        grid.insert_scan(&Vec2::new(pose.x, pose.y), &hits, &[])
            .unwrap();
    }
    grid
}

fn error(a: &PlanarPose, b: &PlanarPose) -> (f64, f64) {
    (
        (a.x - b.x).hypot(a.y - b.y),
        wrap_angle(a.yaw - b.yaw).abs(),
    )
}

const TRUTH: PlanarPose = PlanarPose {
    x: -0.8,
    y: 0.4,
    yaw: 0.3,
};

/// Starts 0.5 m and 20° off at once: 16 directions × ±20°.
fn far_starts() -> Vec<PlanarPose> {
    (0..32)
        .map(|i| {
            let a = f64::from(i / 2) * std::f64::consts::PI / 8.0;
            let dyaw = if i % 2 == 0 { 20f64 } else { -20.0 }.to_radians();
            PlanarPose::new(
                TRUTH.x + 0.5 * a.cos(),
                TRUTH.y + 0.5 * a.sin(),
                TRUTH.yaw + dyaw,
            )
        })
        .collect()
}

/// Whether `pose` is the truth to 1 cm and 0.3°.
fn recovered(pose: &PlanarPose) -> bool {
    let (dt, dr) = error(pose, &TRUTH);
    dt < 0.01 && dr < 0.005
}

#[test]
fn search_recovers_half_a_metre_and_twenty_degrees_where_gauss_newton_alone_does_not() {
    let grid = room_grid();
    let points = scan_at(&TRUTH);
    let scan = StabilizedScan {
        points_in_stabilized: &points,
        z: 0.0,
    };
    let window = SearchWindow {
        translation: 0.6,
        rotation: 25f64.to_radians(),
        candidates: 4,
        tie: 0.005,
    };
    let robust = MatcherConfig::default();
    let searched = MatcherConfig {
        correlative_start: CorrelativeStart::Always,
        correlative_window_translation: window.translation,
        correlative_window_rotation: window.rotation,
        ..MatcherConfig::default()
    };
    let mut gn_failures = 0;
    for start in far_starts() {
        let c = correlative_search(&grid, &scan, &start, &window).unwrap();
        let (dt, dr) = error(&c.pose, &TRUTH);
        assert!(dt < 0.1 && dr < 0.05, "search from {start:?}: {:?}", c.pose);
        assert!(c.score > c.score_at_prediction + 0.1, "{c:?}");
        let gn = match_scan(&grid, &scan, &start, &robust).unwrap();
        gn_failures += usize::from(!recovered(&gn.pose));
        let both = match_scan(&grid, &scan, &start, &searched).unwrap();
        assert!(recovered(&both.pose), "from {start:?}: {:?}", both.pose);
        assert!(
            both.started_from_search && both.fit.fraction() > 0.9,
            "{both:?}"
        );
    }
    // Gauss–Newton alone (the default matcher, 20 cm coarsest cells) fails from 23 of the 32.
    assert!(
        gn_failures >= 20,
        "Gauss–Newton alone failed from {gn_failures} of 32"
    );
}

#[test]
fn search_keeps_a_good_prediction_and_poor_mode_runs_only_when_needed() {
    let grid = room_grid();
    let points = scan_at(&TRUTH);
    let scan = StabilizedScan {
        points_in_stabilized: &points,
        z: 0.0,
    };
    let window = SearchWindow {
        translation: 0.5,
        rotation: 20f64.to_radians(),
        candidates: 4,
        tie: 0.005,
    };
    // From the truth the search stays within a fraction of a coarse cell.
    let c = correlative_search(&grid, &scan, &TRUTH, &window).unwrap();
    let (dt, dr) = error(&c.pose, &TRUTH);
    assert!(dt < 0.1 && dr < 0.03, "{:?}", c.pose);
    let poor = MatcherConfig {
        correlative_start: CorrelativeStart::WhenPoor,
        ..MatcherConfig::default()
    };
    let near = PlanarPose::new(TRUTH.x + 0.05, TRUTH.y, TRUTH.yaw);
    let r = match_scan(&grid, &scan, &near, &poor).unwrap();
    assert!(!r.started_from_search && recovered(&r.pose), "{r:?}");
    // From far starts: the search runs exactly where Gauss–Newton alone ends poorly.
    let robust = MatcherConfig::default();
    for start in far_starts() {
        let alone = match_scan(&grid, &scan, &start, &robust).unwrap();
        let r = match_scan(&grid, &scan, &start, &poor).unwrap();
        assert!(recovered(&r.pose), "from {start:?}: {r:?}");
        assert_eq!(r.started_from_search, !recovered(&alone.pose), "{start:?}");
    }
}

#[test]
fn occupancy_fit_tells_a_registered_scan_from_a_diverged_one() {
    let grid = room_grid();
    let points = scan_at(&TRUTH);
    let scan = StabilizedScan {
        points_in_stabilized: &points,
        z: 0.0,
    };
    let good = occupancy_fit(&grid, &scan, &TRUTH, 0);
    assert!(good.known > 300 && good.fraction() > 0.9, "{good:?}");
    for start in far_starts() {
        let bad = occupancy_fit(&grid, &scan, &start, 0);
        assert!(bad.fraction() < 0.3, "{start:?}: {bad:?}");
        assert!(bad.is_poor(0.5, 20) && !bad.is_poor(0.5, bad.known + 1));
    }
    // An empty map judges nothing.
    let empty = GridPyramid::new(&GridConfig::default()).unwrap();
    let none = occupancy_fit(&empty, &scan, &TRUTH, 0);
    assert_eq!((none.known, none.fraction()), (0, 1.0));
    assert!(!none.is_poor(0.99, 0));
    assert!(correlative_search(
        &empty,
        &scan,
        &TRUTH,
        &SearchWindow {
            translation: 0.5,
            rotation: 0.3,
            candidates: 1,
            tie: 0.0,
        }
    )
    .is_some_and(|c| c.pose == TRUTH));
}
