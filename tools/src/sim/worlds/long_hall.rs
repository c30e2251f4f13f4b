//! The long-hall world (docs/design.md §15.2): a 36 m × 7.5 m hall, 4 m high — six times the URG-04LX's 5.6 m range
//! — whose four walls lean 10–25° from vertical (the south and west walls overhang the hall, the
//! north and east walls lean away). Clutter at several heights keeps structure along the hall's
//! axis within 5.6 m of every point of the flight region (a scan that sees only the two long
//! walls cannot tell where along the hall it is): a row of pillars down the middle, shelf units
//! along both long walls, boxes hanging from the ceiling at 1.9–2.4 m on rods, a duct under the
//! ceiling with two drops to 1.6 m, cross beams at 3.5 m, crates and a workbench.

use super::parts::{block, floor_and_ceiling, shelf};
use crate::sim::geometry::{Aabb, Cylinder, InclinedWall, Primitive};
use crate::sim::World;
use octoslam::math::Vec2;
use octoslam::Result;

/// Length along x (m).
pub const LENGTH: f64 = 36.0;
/// Width along y (m).
pub const WIDTH: f64 = 7.5;
const HEIGHT: f64 = 4.0;
/// How far each wall extends past the hall's corners so that the walls cross (m).
const OVERLAP: f64 = 3.0;
/// Lean of the south (y = 0), east (x = 36), north (y = 7.5) and west (x = 0) walls (deg);
/// positive overhangs the hall.
pub const LEANS_DEG: [f64; 4] = [15.0, -10.0, -20.0, 25.0];

/// Builds the long-hall world.
///
/// # Errors
/// None in practice; [`World::new`] validates the geometry.
pub fn long_hall() -> Result<World> {
    let far = OVERLAP + 1.0;
    let mut p = floor_and_ceiling((-far, LENGTH + far), (-far, WIDTH + far), HEIGHT);
    p.extend(walls());
    for k in 0..6 {
        let x = 3.0 + 6.0 * k as f64;
        p.push(Cylinder::new(Vec2::new(x, 2.4), 0.2, 0.0, HEIGHT).into());
        if k < 5 {
            p.push(Cylinder::new(Vec2::new(x + 3.0, 5.1), 0.2, 0.0, HEIGHT).into());
        }
    }
    p.extend(shelves());
    p.extend(hanging_boxes());
    p.extend(ceiling_services());
    p.push(block((17.0, 18.2), (0.9, 1.7), (0.0, 0.8))); // crates
    p.push(block((33.0, 34.0), (5.6, 6.5), (0.0, 1.0)));
    p.push(block((8.6, 9.6), (6.0, 6.8), (0.0, 0.6)));
    p.push(block((24.0, 26.0), (0.9, 1.6), (0.86, 0.9))); // workbench top and legs
    p.push(block((24.0, 24.05), (0.9, 1.6), (0.0, 0.86)));
    p.push(block((25.95, 26.0), (0.9, 1.6), (0.0, 0.86)));
    let bounds = Aabb::from_ranges((0.8, LENGTH - 0.8), (0.8, WIDTH - 0.8), (0.5, 2.5));
    let start = Aabb::from_ranges((1.5, 3.0), (2.8, 4.6), (0.6, 1.2));
    World::new("long_hall", p, bounds, start)
}

/// The four leaning walls, running counter-clockwise so that a positive lean overhangs.
fn walls() -> Vec<Primitive> {
    let (x0, x1, y0, y1) = (-OVERLAP, LENGTH + OVERLAP, -OVERLAP, WIDTH + OVERLAP);
    let bases = [
        (Vec2::new(x0, 0.0), Vec2::new(x1, 0.0)),
        (Vec2::new(LENGTH, y0), Vec2::new(LENGTH, y1)),
        (Vec2::new(x1, WIDTH), Vec2::new(x0, WIDTH)),
        (Vec2::new(0.0, y1), Vec2::new(0.0, y0)),
    ];
    bases
        .iter()
        .zip(LEANS_DEG)
        .map(|(&(a, b), lean)| InclinedWall::new(a, b, 0.0, HEIGHT, lean.to_radians()).into())
        .collect()
}

/// Free-standing shelf units along both long walls, boards at four heights, 2.2 m tall, clear
/// of the overhanging south wall (which is 0.59 m into the hall at 2.2 m).
fn shelves() -> Vec<Primitive> {
    let levels = [0.1, 0.7, 1.3, 1.9];
    let mut p = Vec::new();
    for x in [1.0, 10.0, 19.5, 28.5] {
        p.extend(shelf((x, x + 2.4), (0.7, 1.2), &levels, 2.2));
    }
    for x in [5.0, 14.0, 23.0, 31.5] {
        p.extend(shelf((x, x + 2.4), (6.6, 7.1), &levels, 2.2));
    }
    p
}

/// Boxes hanging from the ceiling at 1.9–2.4 m (lamps, signs, heaters), each on a rod.
fn hanging_boxes() -> Vec<Primitive> {
    let mut p = Vec::new();
    let spots = [
        (7.5, 2.3),
        (16.5, 2.3),
        (25.5, 2.3),
        (34.0, 2.6),
        (2.0, 5.2),
        (11.0, 5.2),
        (20.0, 5.2),
        (29.0, 5.2),
    ];
    for (x, y) in spots {
        p.push(block((x - 0.3, x + 0.3), (y - 0.3, y + 0.3), (1.9, 2.4)));
        p.push(block(
            (x - 0.02, x + 0.02),
            (y - 0.02, y + 0.02),
            (2.4, HEIGHT),
        ));
    }
    p
}

/// A duct along the hall under the ceiling with two drops to 1.6 m, and cross beams.
fn ceiling_services() -> Vec<Primitive> {
    let mut p = vec![block((0.5, LENGTH - 0.5), (5.5, 6.1), (3.0, 3.4))];
    for x in [10.0, 26.0] {
        p.push(block((x - 0.2, x + 0.2), (5.6, 6.0), (1.6, 3.0)));
    }
    for k in 0..6 {
        let x = 3.0 + 6.0 * k as f64;
        p.push(block((x - 0.15, x + 0.15), (-1.5, WIDTH + 1.5), (3.5, 3.8)));
    }
    p
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::geometry::Ray;
    use octoslam::math::Vec3;

    #[test]
    fn walls_lean_and_the_hall_outruns_the_urg() {
        let w = long_hall().unwrap();
        // South wall overhangs by 15°: nearer at height (x = 13.5 is clear of the shelves).
        let t = |z: f64| {
            w.cast(
                &Ray::new(Vec3::new(13.5, 3.0, z), -Vec3::y()).unwrap(),
                30.0,
            )
            .unwrap()
            .t
        };
        let tan = 15f64.to_radians().tan();
        for z in [0.5, 1.5, 2.5] {
            assert!((t(z) - (3.0 - z * tan)).abs() < 1e-9, "z {z}: {}", t(z));
        }
        // Along the axis at 1.2 m from the west end: the east wall is beyond the URG's range.
        let along = Ray::new(Vec3::new(1.0, 3.0, 1.2), Vec3::x()).unwrap();
        assert!(w.cast(&along, 50.0).unwrap().t > 5.6 * 5.0);
    }
}
