//! The office world: an open-plan office, 16 m × 12 m × 2.8 m, with two desk clusters split by
//! 1.5 m partitions, filing cabinets, a tall bookshelf, pillars, a plant, a copier, a meeting room
//! (door and interior window) and windows in the outer wall that open to nothing.

use super::parts::{block, floor_and_ceiling, hole, wall};
use crate::sim::geometry::{Aabb, Cylinder, Primitive};
use crate::sim::World;
use octoslam::math::Vec2;
use octoslam::Result;

const SIZE_X: f64 = 16.0;
const SIZE_Y: f64 = 12.0;
const HEIGHT: f64 = 2.8;
const DESK_TOP: f64 = 0.75;

/// Builds the office world.
///
/// # Errors
/// None in practice; [`World::new`] validates the geometry.
pub fn office() -> Result<World> {
    let mut p = floor_and_ceiling((-0.5, SIZE_X + 0.5), (-0.5, SIZE_Y + 0.5), HEIGHT);
    p.extend(outer_walls());
    p.extend(meeting_room());
    p.extend(desk_cluster(2.0, 3.0));
    p.extend(desk_cluster(2.0, 7.5));
    p.push(block((0.0, 0.45), (2.0, 6.0), (0.0, 1.2))); // filing cabinets
    p.push(block((0.0, 0.35), (7.0, 9.0), (0.0, 2.0))); // bookshelf
    for c in [Vec2::new(9.5, 6.0), Vec2::new(9.5, 1.5)] {
        p.push(Cylinder::new(c, 0.25, 0.0, HEIGHT).into());
    }
    p.push(Cylinder::new(Vec2::new(14.5, 2.0), 0.2, 0.0, 0.5).into()); // plant pot
    p.push(Cylinder::new(Vec2::new(14.5, 2.0), 0.45, 0.5, 1.6).into()); // foliage
    p.push(block((15.2, 16.0), (6.5, 7.3), (0.0, 1.1))); // copier
    let bounds = Aabb::from_ranges((0.6, SIZE_X - 0.6), (0.6, SIZE_Y - 0.6), (0.5, 2.25));
    let start = Aabb::from_ranges((6.5, 8.0), (5.6, 6.4), (0.8, 1.4));
    World::new("office", p, bounds, start)
}

/// The four outer walls: windows (0.9–2.3 m) to the south, a door to the east.
fn outer_walls() -> Vec<Primitive> {
    let z = (0.0, HEIGHT);
    let windows: Vec<_> = [2.0, 6.0, 10.0]
        .iter()
        .map(|&s| hole((s, s + 2.0), (0.9, 2.3)))
        .collect();
    let c = [
        Vec2::new(0.0, 0.0),
        Vec2::new(SIZE_X, 0.0),
        Vec2::new(SIZE_X, SIZE_Y),
        Vec2::new(0.0, SIZE_Y),
    ];
    let mut p = wall(c[0], c[1], z, &windows);
    p.extend(wall(c[1], c[2], z, &[hole((3.0, 4.2), (0.0, 2.1))]));
    p.extend(wall(c[2], c[3], z, &[]));
    p.extend(wall(c[3], c[0], z, &[]));
    p
}

/// The meeting room in the north-east corner: two walls with a door and an interior window,
/// a table on a pedestal.
fn meeting_room() -> Vec<Primitive> {
    let (x0, y0) = (11.0, 8.0);
    let mut p = wall(
        Vec2::new(x0, y0),
        Vec2::new(x0, SIZE_Y),
        (0.0, HEIGHT),
        &[hole((1.0, 2.2), (0.0, 2.1))],
    );
    p.extend(wall(
        Vec2::new(x0, y0),
        Vec2::new(SIZE_X, y0),
        (0.0, HEIGHT),
        &[hole((1.5, 4.0), (1.0, 2.0))],
    ));
    p.push(block((12.5, 14.5), (9.5, 10.8), (0.72, 0.76)));
    p.push(Cylinder::new(Vec2::new(13.5, 10.15), 0.15, 0.0, 0.72).into());
    p
}

/// Six desks (two rows of three facing each other) from corner (x, y), 4.8 m × 2 m, with a
/// 1.5 m partition between the rows.
fn desk_cluster(x: f64, y: f64) -> Vec<Primitive> {
    let mut p = Vec::new();
    for row in 0..2 {
        let y0 = y + row as f64 * 1.0;
        for k in 0..3 {
            let x0 = x + k as f64 * 1.6;
            p.push(block(
                (x0, x0 + 1.6),
                (y0 + 0.1, y0 + 0.9),
                (DESK_TOP - 0.03, DESK_TOP),
            ));
            p.push(block(
                (x0, x0 + 0.03),
                (y0 + 0.1, y0 + 0.9),
                (0.0, DESK_TOP - 0.03),
            ));
            p.push(block(
                (x0 + 1.57, x0 + 1.6),
                (y0 + 0.1, y0 + 0.9),
                (0.0, DESK_TOP - 0.03),
            ));
            p.push(block(
                (x0 + 0.6, x0 + 1.0),
                (y0 + 0.3, y0 + 0.7),
                (DESK_TOP, DESK_TOP + 0.4),
            )); // monitor
        }
    }
    p.push(block((x, x + 4.8), (y + 0.98, y + 1.02), (0.0, 1.5)));
    p
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::geometry::Ray;
    use octoslam::math::Vec3;

    #[test]
    fn partition_is_low_enough_to_see_over() {
        let w = office().unwrap();
        let t = |z: f64| {
            w.cast(&Ray::new(Vec3::new(5.0, 6.0, z), -Vec3::y()).unwrap(), 30.0)
                .map(|h| h.t)
        };
        // Looking south from y = 6 over the first desk cluster (y 3–5): at 1.2 m the partition
        // (y 3.98–4.02) is hit, at 2.0 m the south wall.
        assert!((t(1.2).unwrap() - (6.0 - 4.02)).abs() < 1e-9);
        assert!((t(2.0).unwrap() - 6.0).abs() < 1e-9);
        // Through a south window: nothing.
        let out = Ray::new(Vec3::new(3.0, 2.0, 1.5), -Vec3::y()).unwrap();
        assert!(w.cast(&out, 30.0).is_none());
    }
}
