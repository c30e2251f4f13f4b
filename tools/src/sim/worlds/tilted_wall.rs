//! The tilted-wall world (paper Fig. 1, right): a 10 m × 8 m room, 3.5 m high, whose four walls
//! lean 12–25° from vertical (two overhang the room, two lean away), so a 2D scan sees each
//! wall at a distance that depends on the altitude and attitude. A column, a crate and a
//! free-standing leaning panel break the symmetry.

use super::parts::{block, floor_and_ceiling};
use crate::sim::geometry::{Aabb, Cylinder, InclinedWall, Primitive};
use crate::sim::World;
use octoslam::math::Vec2;
use octoslam::Result;

const SIZE_X: f64 = 10.0;
const SIZE_Y: f64 = 8.0;
const HEIGHT: f64 = 3.5;
/// How far each wall extends past the room's corners so that the walls cross (m).
const OVERLAP: f64 = 3.0;

/// Lean of the south (y = 0), east (x = 10), north (y = 8) and west (x = 0) walls (deg);
/// positive overhangs the room.
pub const LEANS_DEG: [f64; 4] = [12.0, 25.0, -20.0, -15.0];

/// Builds the tilted-wall world.
///
/// # Errors
/// None in practice; [`World::new`] validates the geometry.
pub fn tilted_wall() -> Result<World> {
    let span = (-OVERLAP - 1.0, SIZE_X + OVERLAP + 1.0);
    let mut p = floor_and_ceiling(span, (-OVERLAP - 1.0, SIZE_Y + OVERLAP + 1.0), HEIGHT);
    p.extend(walls());
    p.push(Cylinder::new(Vec2::new(3.0, 5.5), 0.25, 0.0, HEIGHT).into());
    p.push(block((6.0, 7.2), (5.8, 6.6), (0.0, 0.8)));
    let panel = InclinedWall::new(
        Vec2::new(7.5, 2.2),
        Vec2::new(6.0, 2.2),
        0.0,
        2.0,
        18f64.to_radians(),
    );
    p.push(panel.into());
    let bounds = Aabb::from_ranges((0.6, SIZE_X - 1.4), (0.6, SIZE_Y - 0.6), (0.5, 2.5));
    let start = Aabb::from_ranges((1.5, 2.5), (1.5, 2.5), (0.6, 1.2));
    World::new("tilted_wall", p, bounds, start)
}

/// The four leaning walls, running counter-clockwise so that a positive lean overhangs.
fn walls() -> Vec<Primitive> {
    let (x0, x1, y0, y1) = (-OVERLAP, SIZE_X + OVERLAP, -OVERLAP, SIZE_Y + OVERLAP);
    let bases = [
        (Vec2::new(x0, 0.0), Vec2::new(x1, 0.0)),
        (Vec2::new(SIZE_X, y0), Vec2::new(SIZE_X, y1)),
        (Vec2::new(x1, SIZE_Y), Vec2::new(x0, SIZE_Y)),
        (Vec2::new(0.0, y1), Vec2::new(0.0, y0)),
    ];
    bases
        .iter()
        .zip(LEANS_DEG)
        .map(|(&(a, b), lean)| InclinedWall::new(a, b, 0.0, HEIGHT, lean.to_radians()).into())
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::geometry::Ray;
    use octoslam::math::Vec3;

    #[test]
    fn east_wall_distance_depends_on_height() {
        let w = tilted_wall().unwrap();
        let tan = 25f64.to_radians().tan();
        for z in [0.5, 1.5, 2.5] {
            let ray = Ray::new(Vec3::new(5.0, 4.0, z), Vec3::x()).unwrap();
            let t = w.cast(&ray, 20.0).unwrap().t;
            assert!((t - (5.0 - z * tan)).abs() < 1e-9, "z = {z}: {t}");
        }
        // The west wall leans away: further at height.
        let tan = 15f64.to_radians().tan();
        let ray = Ray::new(Vec3::new(5.0, 4.0, 2.0), -Vec3::x()).unwrap();
        assert!((w.cast(&ray, 20.0).unwrap().t - (5.0 + 2.0 * tan)).abs() < 1e-9);
    }

    #[test]
    fn room_is_closed() {
        let w = tilted_wall().unwrap();
        for k in 0..720 {
            let a = k as f64 * 0.5f64.to_radians();
            let o = Vec3::new(4.0, 4.0, 1.0 + (k % 5) as f64 * 0.3);
            let d = Vec3::new(a.cos(), a.sin(), ((k % 7) as f64 - 3.0) * 0.1);
            assert!(w.cast(&Ray::new(o, d).unwrap(), 30.0).is_some(), "beam {k}");
        }
    }
}
