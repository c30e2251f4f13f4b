//! The corridor world (paper Fig. 1, left): a 24 m × 2.6 m × 3 m corridor whose walls carry
//! structure that differs with height, so a 2D scan sees a different corridor at every altitude:
//! doors (openings up to 2.1 m) into rooms, windows at 1.0–1.9 m and 1.3–2.0 m, a low hatch at
//! 0.15–0.7 m, a three-board shelf, a ceiling duct, a heating pipe, vertical downpipes, a low
//! cabinet, a high cupboard, a radiator, and a window in the far end wall that opens to nothing.
//! Above the door tops (2.1–2.6 m, where the flights go up to 2.5 m) transom windows over the
//! left doors, a wall-mounted air conditioner, a projecting sign, an alarm box, an emergency
//! light and the duct's two runs keep the band from being a featureless tube: without them a
//! scan at that height sees two smooth walls and nothing along the axis within 5.6 m, and any
//! scan matcher loses the along-axis position there.

use super::parts::{block, floor_and_ceiling, hole, shelf, side_room, wall};
use crate::sim::geometry::{Aabb, Cylinder, Primitive};
use crate::sim::World;
use octoslam::math::Vec2;
use octoslam::Result;

const LENGTH: f64 = 24.0;
const HALF_WIDTH: f64 = 1.3;
const HEIGHT: f64 = 3.0;
const DOOR_TOP: f64 = 2.1;
/// Heights of the transom windows above the left doors (m).
const TRANSOM: (f64, f64) = (2.25, 2.6);

/// Builds the corridor world.
///
/// # Errors
/// None in practice; [`World::new`] validates the geometry.
pub fn corridor() -> Result<World> {
    let mut p = floor_and_ceiling((-0.5, LENGTH + 0.5), (-4.5, 4.5), HEIGHT);
    p.extend(left_wall());
    p.extend(right_wall());
    p.extend(end_walls());
    let bounds = Aabb::from_ranges((0.8, LENGTH - 0.8), (-0.6, 0.6), (0.5, 2.5));
    let start = Aabb::from_ranges((1.2, 2.2), (-0.3, 0.3), (0.6, 1.2));
    World::new("corridor", p, bounds, start)
}

/// The wall at y = +1.3 with its openings, the rooms behind them, and what hangs on it.
fn left_wall() -> Vec<Primitive> {
    let y = HALF_WIDTH;
    let holes = [
        hole((3.0, 4.0), (0.0, DOOR_TOP)),
        hole((8.0, 10.5), (1.0, 1.9)),
        hole((18.0, 19.2), (0.15, 0.7)),
        hole((20.5, 21.5), (0.0, DOOR_TOP)),
        hole((3.0, 4.0), (TRANSOM.0, TRANSOM.1)),
        hole((20.5, 21.5), (TRANSOM.0, TRANSOM.1)),
    ];
    let mut p = wall(
        Vec2::new(0.0, y),
        Vec2::new(LENGTH, y),
        (0.0, HEIGHT),
        &holes,
    );
    p.extend(side_room((2.0, 5.5), (y, 4.3), y, HEIGHT));
    p.extend(side_room((7.0, 12.0), (y, 4.0), y, HEIGHT));
    p.push(block((8.0, 9.5), (2.5, 3.3), (0.0, 0.75))); // table seen through the window
    p.push(block((10.5, 11.9), (3.5, 3.95), (0.0, 1.9))); // cabinet in the window room
    p.extend(hatch_duct(18.0, 19.2, y));
    p.extend(side_room((20.0, 23.0), (y, 3.5), y, HEIGHT));
    p.extend(shelf((13.0, 16.0), (y - 0.35, y), &[0.6, 1.2, 1.8], 2.0));
    p.push(block((13.2, 13.8), (y - 0.3, y), (0.63, 0.9))); // books
    p.push(block((14.5, 15.4), (y - 0.25, y), (1.23, 1.5)));
    p.push(block((13.5, 14.2), (y - 0.3, y), (1.83, 1.95)));
    p.push(Cylinder::new(Vec2::new(6.5, y - 0.12), 0.09, 0.1, 0.7).into()); // extinguisher
    p.push(block((11.2, 12.2), (y - 0.22, y), (2.15, 2.55))); // air conditioner
    p.push(block((16.8, 16.86), (y - 0.35, y), (2.2, 2.6))); // projecting sign, hung from the ceiling
    p
}

/// A closed duct box behind the low hatch.
fn hatch_duct(x0: f64, x1: f64, y: f64) -> Vec<Primitive> {
    let (z0, z1, depth) = (0.15, 0.7, 0.8);
    let mut p = side_room((x0, x1), (y, y + depth), y, z1);
    // side_room starts its walls at the floor; the duct's floor and lid close it.
    p.push(block((x0, x1), (y, y + depth), (z0 - 0.02, z0)));
    p.push(block((x0, x1), (y, y + depth), (z1, z1 + 0.02)));
    p
}

/// The wall at y = −1.3 with its openings, rooms, duct and pipes.
fn right_wall() -> Vec<Primitive> {
    let y = -HALF_WIDTH;
    let holes = [
        hole((9.0, 10.0), (0.0, DOOR_TOP)),
        hole((16.0, 18.0), (1.3, 2.0)),
    ];
    let mut p = wall(
        Vec2::new(0.0, y),
        Vec2::new(LENGTH, y),
        (0.0, HEIGHT),
        &holes,
    );
    p.extend(side_room((8.5, 10.5), (-2.5, y), y, HEIGHT));
    p.extend(side_room((15.5, 19.0), (-4.0, y), y, HEIGHT));
    p.push(block((16.5, 17.2), (-3.9, -3.2), (0.0, 2.2))); // locker behind the window
                                                           // The ceiling duct in two runs, the gap where it turns into the room behind the door.
    p.push(block((1.0, 8.2), (y, y + 0.25), (2.3, 2.55)));
    p.push(block((10.8, 23.0), (y, y + 0.25), (2.3, 2.55)));
    p.push(block((4.0, 4.35), (y, y + 0.1), (2.05, 2.28))); // alarm box
    p.push(block((17.4, 18.0), (y, y + 0.14), (2.05, 2.27))); // emergency light
    p.push(block((1.0, 8.5), (y, y + 0.1), (0.25, 0.35))); // heating pipe
    for x in [6.0, 14.0] {
        p.push(Cylinder::new(Vec2::new(x, y + 0.1), 0.06, 0.0, HEIGHT).into()); // downpipes
    }
    p.push(block((3.0, 5.0), (y, y + 0.5), (0.0, 0.9))); // low cabinet
    p.push(block((11.0, 13.0), (y, y + 0.35), (1.6, 2.2))); // high cupboard
    p.push(block((19.5, 21.0), (y, y + 0.12), (0.2, 0.8))); // radiator
    p
}

/// The end walls: closed at x = 0, a window to the outside at x = 24.
fn end_walls() -> Vec<Primitive> {
    let (a, b) = (Vec2::new(0.0, -HALF_WIDTH), Vec2::new(0.0, HALF_WIDTH));
    let mut p = wall(a, b, (0.0, HEIGHT), &[]);
    let (a, b) = (
        Vec2::new(LENGTH, -HALF_WIDTH),
        Vec2::new(LENGTH, HALF_WIDTH),
    );
    p.extend(wall(a, b, (0.0, HEIGHT), &[hole((0.5, 2.1), (1.2, 2.2))]));
    p
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::geometry::Ray;
    use octoslam::math::Vec3;

    fn range(w: &World, o: [f64; 3], d: [f64; 3]) -> Option<f64> {
        w.cast(&Ray::new(Vec3::from(o), Vec3::from(d)).unwrap(), 40.0)
            .map(|h| h.t)
    }

    #[test]
    fn walls_differ_with_height() {
        let w = corridor().unwrap();
        // Looking left at x = 8.5: wall at 1.3 m below the window, the room's far wall through it.
        assert!((range(&w, [8.5, 0.0, 0.5], [0.0, 1.0, 0.0]).unwrap() - 1.3).abs() < 1e-9);
        assert!((range(&w, [8.6, 0.0, 1.5], [0.0, 1.0, 0.0]).unwrap() - 4.0).abs() < 1e-9);
        // Looking left at x = 14: the shelf board edge at 1.2 m, the wall between boards.
        assert!((range(&w, [14.0, 0.0, 1.21], [0.0, 1.0, 0.0]).unwrap() - 0.95).abs() < 1e-9);
        assert!((range(&w, [14.7, 0.0, 1.0], [0.0, 1.0, 0.0]).unwrap() - 1.3).abs() < 1e-9);
        // Looking right at x = 4: the low cabinet, then the wall above it.
        assert!((range(&w, [4.0, 0.0, 0.5], [0.0, -1.0, 0.0]).unwrap() - 0.8).abs() < 1e-9);
        assert!((range(&w, [4.0, 0.0, 1.5], [0.0, -1.0, 0.0]).unwrap() - 1.3).abs() < 1e-9);
        // Down the corridor through the end window: no return.
        assert!(range(&w, [2.0, 0.0, 1.7], [1.0, 0.0, 0.0]).is_none());
        assert!((range(&w, [2.0, 0.0, 0.5], [1.0, 0.0, 0.0]).unwrap() - 22.0).abs() < 1e-9);
        assert!(w.bounds().size().x >= 20.0);
    }

    #[test]
    fn the_band_above_the_doors_has_features_along_the_axis() {
        let w = corridor().unwrap();
        let left = |x: f64| range(&w, [x, 0.0, 2.4], [0.0, 1.0, 0.0]).unwrap();
        let right = |x: f64| range(&w, [x, 0.0, 2.4], [0.0, -1.0, 0.0]).unwrap();
        // Through the transom into the first room; the bare wall beside it; the air conditioner.
        assert!((left(3.5) - 4.3).abs() < 1e-9 && (left(6.0) - 1.3).abs() < 1e-9);
        assert!((left(11.7) - 1.08).abs() < 1e-9);
        // The duct, the gap between its runs, the duct again.
        assert!((right(6.0) - 1.05).abs() < 1e-9 && (right(9.5) - 1.3).abs() < 1e-9);
        assert!((right(12.0) - 1.05).abs() < 1e-9);
    }
}
