//! The atrium world: a 16 m × 16 m hall, 7 m high, with two galleries (balconies) around a
//! central 8 m × 8 m void — slabs at 2.0–2.2 m and 4.6–4.8 m with 1 m parapets — on columns.
//! Below the lower gallery the hall walls have shop doors and a shop window; in the void stand
//! a tree (crown 1.5–3.5 m), a sculpture and a bench. A scan at 1 m sees the shop fronts under
//! the gallery, one at 2.3 m the gallery's edge and parapet.

use super::parts::{block, floor_and_ceiling, hole, side_room, wall};
use crate::sim::geometry::{Aabb, Cylinder, Primitive};
use crate::sim::World;
use octoslam::math::Vec2;
use octoslam::Result;

const SIZE: f64 = 16.0;
const HEIGHT: f64 = 7.0;
/// The void spans `[VOID.0, VOID.1]` on both axes (m).
const VOID: (f64, f64) = (4.0, 12.0);
/// Bottom of each gallery slab (m); slabs are 0.2 m thick, parapets 1 m high.
const GALLERIES: [f64; 2] = [2.0, 4.6];

/// Builds the atrium world.
///
/// # Errors
/// None in practice; [`World::new`] validates the geometry.
pub fn atrium() -> Result<World> {
    let mut p = floor_and_ceiling((-3.5, SIZE + 3.5), (-3.5, SIZE + 3.5), HEIGHT);
    p.extend(hall_walls());
    for z in GALLERIES {
        p.extend(gallery(z));
    }
    for &x in &[VOID.0 - 0.3, (VOID.0 + VOID.1) / 2.0, VOID.1 + 0.3] {
        for &y in &[VOID.0 - 0.3, (VOID.0 + VOID.1) / 2.0, VOID.1 + 0.3] {
            if x != 8.0 || y != 8.0 {
                p.push(Cylinder::new(Vec2::new(x, y), 0.25, 0.0, HEIGHT).into());
            }
        }
    }
    p.push(Cylinder::new(Vec2::new(10.0, 6.0), 0.15, 0.0, 1.5).into()); // tree trunk
    p.push(Cylinder::new(Vec2::new(10.0, 6.0), 0.9, 1.5, 3.5).into()); // crown
    p.push(Cylinder::new(Vec2::new(9.8, 10.0), 0.4, 0.0, 1.2).into()); // sculpture
    p.push(block((5.5, 7.5), (10.0, 10.5), (0.0, 0.45))); // bench
    let bounds = Aabb::from_ranges((0.6, SIZE - 0.6), (0.6, SIZE - 0.6), (0.5, 2.5));
    let start = Aabb::from_ranges((6.5, 7.5), (6.0, 7.0), (0.8, 1.4));
    World::new("atrium", p, bounds, start)
}

/// The hall walls with shop doors and a shop window below the lower gallery, and the shops.
fn hall_walls() -> Vec<Primitive> {
    let z = (0.0, HEIGHT);
    let door = GALLERIES[0] - 0.1;
    let c = [
        Vec2::new(0.0, 0.0),
        Vec2::new(SIZE, 0.0),
        Vec2::new(SIZE, SIZE),
        Vec2::new(0.0, SIZE),
    ];
    let mut p = wall(c[0], c[1], z, &[hole((5.0, 7.0), (0.0, door))]);
    p.extend(side_room((4.5, 7.5), (-3.0, 0.0), 0.0, GALLERIES[0]));
    p.extend(wall(c[1], c[2], z, &[hole((9.0, 11.0), (0.0, door))]));
    p.extend(side_wing((SIZE, SIZE + 3.0), (8.5, 11.5)));
    p.extend(wall(c[2], c[3], z, &[]));
    // Wall x = 0 runs from y = 16 to 0: s = 16 − y. Shop window at y 3–6, 0.3–1.9 m.
    p.extend(wall(c[3], c[0], z, &[hole((10.0, 13.0), (0.3, 1.9))]));
    p.extend(side_wing((-3.0, 0.0), (2.5, 6.5)));
    p.push(block((-1.0, -0.4), (3.5, 5.0), (0.0, 1.4))); // shop counter
    p
}

/// A shop `[x] × [y]` behind the wall x = 0 or x = 16, as high as the lower gallery.
fn side_wing(x: (f64, f64), y: (f64, f64)) -> Vec<Primitive> {
    let far = if x.0 < 0.0 { x.0 } else { x.1 };
    let z = (0.0, GALLERIES[0]);
    let mut p = wall(Vec2::new(far, y.0), Vec2::new(far, y.1), z, &[]);
    p.extend(wall(Vec2::new(x.0, y.0), Vec2::new(x.1, y.0), z, &[]));
    p.extend(wall(Vec2::new(x.0, y.1), Vec2::new(x.1, y.1), z, &[]));
    p
}

/// One gallery: a ring slab between the hall walls and the void, and the parapets on its edge.
fn gallery(z0: f64) -> Vec<Primitive> {
    let (v0, v1) = VOID;
    let z = (z0, z0 + 0.2);
    let mut p = vec![
        block((0.0, SIZE), (0.0, v0), z),
        block((0.0, SIZE), (v1, SIZE), z),
        block((0.0, v0), (v0, v1), z),
        block((v1, SIZE), (v0, v1), z),
    ];
    let (r0, r1, t) = (z0 + 0.2, z0 + 1.2, 0.06);
    p.push(block((v0, v1), (v0 - t, v0), (r0, r1)));
    p.push(block((v0, v1), (v1, v1 + t), (r0, r1)));
    p.push(block((v0 - t, v0), (v0, v1), (r0, r1)));
    p.push(block((v1, v1 + t), (v0, v1), (r0, r1)));
    p
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::geometry::Ray;
    use octoslam::math::Vec3;

    #[test]
    fn gallery_edge_seen_only_from_above_its_underside() {
        let w = atrium().unwrap();
        let t = |z: f64| {
            w.cast(&Ray::new(Vec3::new(7.3, 6.5, z), -Vec3::y()).unwrap(), 30.0)
                .map(|h| h.t)
        };
        // Low: under the gallery to the south wall at y = 0 (no door at x = 7.3).
        assert!((t(1.0).unwrap() - 6.5).abs() < 1e-9);
        // At 2.1 m: the slab edge at y = 4.
        assert!((t(2.1).unwrap() - 2.5).abs() < 1e-9);
        // At 2.6 m: the parapet's void-side face at y = 4.
        assert!((t(2.6).unwrap() - 2.5).abs() < 1e-9);
    }
}
