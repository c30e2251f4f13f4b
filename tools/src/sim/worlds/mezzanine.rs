//! The mezzanine world (docs/design.md §15.2): a 24 m × 14 m warehouse, 6 m high, on two levels. The east half's
//! south part carries a mezzanine deck (x 12–24, y 0–9) whose walking surface is at 1.2 m, open
//! underneath between its posts, with a railing (posts, rails at 1.7 and 2.25 m) along its open
//! edges and a stair up from the hall floor. Climbing changes what the scan plane sees: below
//! 1.05 m it passes under the deck to the posts and the pallets stored there; at the deck's edge
//! it meets the slab; above 1.2 m it sweeps the railing, the shelves and crates on the deck and
//! a cabin. The altimeter reads the deck, not the hall floor, while the vehicle is over it. The
//! west half has two pallet-rack rows and a forklift, a north aisle with a row of columns runs the full length.

use super::parts::{block, floor_and_ceiling, hole, shelf, wall};
use crate::sim::geometry::{Aabb, Cylinder, Primitive};
use crate::sim::World;
use octoslam::math::Vec2;
use octoslam::Result;

const SIZE_X: f64 = 24.0;
const SIZE_Y: f64 = 14.0;
const HEIGHT: f64 = 6.0;
/// The deck's extent (m).
const DECK_X: (f64, f64) = (12.0, SIZE_X);
const DECK_Y: (f64, f64) = (0.0, 9.0);
/// Underside and walking surface of the deck (m).
pub const DECK_Z: (f64, f64) = (1.05, 1.2);
/// The stair's width along y (m); it climbs eastwards to the deck's west edge.
const STAIR_Y: (f64, f64) = (3.0, 4.2);

/// Builds the mezzanine world.
///
/// # Errors
/// None in practice; [`World::new`] validates the geometry.
pub fn mezzanine() -> Result<World> {
    let mut p = floor_and_ceiling((-0.5, SIZE_X + 0.5), (-0.5, SIZE_Y + 0.5), HEIGHT);
    p.extend(hall_walls());
    p.extend(deck());
    p.extend(railing());
    p.extend(stair());
    p.extend(on_deck());
    p.extend(lower_level());
    let bounds = Aabb::from_ranges((0.6, SIZE_X - 0.6), (0.6, SIZE_Y - 0.6), (0.5, 2.5));
    let start = Aabb::from_ranges((1.5, 3.0), (4.0, 5.2), (0.6, 1.2));
    World::new("mezzanine", p, bounds, start)
}

/// The hall's walls: a roller door in the south wall, high windows in the north wall.
fn hall_walls() -> Vec<Primitive> {
    let z = (0.0, HEIGHT);
    let c = [
        Vec2::new(0.0, 0.0),
        Vec2::new(SIZE_X, 0.0),
        Vec2::new(SIZE_X, SIZE_Y),
        Vec2::new(0.0, SIZE_Y),
    ];
    let windows: Vec<_> = [3.0, 9.0, 15.0]
        .iter()
        .map(|&s| hole((s, s + 3.0), (3.5, 5.0)))
        .collect();
    let mut p = wall(c[0], c[1], z, &[hole((4.0, 8.0), (0.0, 4.0))]);
    p.extend(wall(c[1], c[2], z, &[]));
    p.extend(wall(c[2], c[3], z, &windows));
    p.extend(wall(c[3], c[0], z, &[]));
    p
}

/// The deck slab and the posts under it on a 4 m grid.
fn deck() -> Vec<Primitive> {
    let mut p = vec![block(DECK_X, DECK_Y, DECK_Z)];
    for x in [12.2, 16.0, 20.0, 23.8] {
        for y in [0.2, 4.5, 8.8] {
            p.push(block(
                (x - 0.1, x + 0.1),
                (y - 0.1, y + 0.1),
                (0.0, DECK_Z.0),
            ));
        }
    }
    p
}

/// Railing along the deck's west and north edges: posts every 1.5 m, a mid rail at 1.7 m and a
/// top rail at 2.25 m, open where the stair arrives.
fn railing() -> Vec<Primitive> {
    let top = DECK_Z.1;
    let (post, rails) = ((top, 2.3), [(1.7, 1.75), (2.25, 2.3)]);
    let (x0, y1) = (DECK_X.0, DECK_Y.1);
    let mut p = Vec::new();
    for (ya, yb) in [(DECK_Y.0 + 0.3, STAIR_Y.0), (STAIR_Y.1, y1)] {
        for z in rails {
            p.push(block((x0, x0 + 0.05), (ya, yb), z));
        }
        let n = ((yb - ya) / 1.5).ceil() as usize;
        for k in 0..=n {
            let y = ya + (yb - ya) * k as f64 / n as f64;
            p.push(block((x0, x0 + 0.05), (y - 0.025, y + 0.025), post));
        }
    }
    for z in rails {
        p.push(block((x0, SIZE_X - 0.3), (y1 - 0.05, y1), z));
    }
    for k in 0..8 {
        let x = x0 + 1.5 * k as f64;
        p.push(block((x, x + 0.05), (y1 - 0.05, y1), post));
    }
    p
}

/// Six steps of 0.2 m rising eastwards to the deck.
fn stair() -> Vec<Primitive> {
    (0..6)
        .map(|k| {
            let x0 = DECK_X.0 - 0.4 * (6 - k) as f64;
            block((x0, x0 + 0.4), STAIR_Y, (0.0, 0.2 * (k + 1) as f64))
        })
        .collect()
}

/// Shelves, crates and a cabin standing on the deck.
fn on_deck() -> Vec<Primitive> {
    let top = DECK_Z.1;
    let mut p = Vec::new();
    for x in [15.0, 19.0] {
        p.push(block((x, x + 0.03), (0.3, 0.9), (top, 3.2)));
        p.push(block((x + 1.97, x + 2.0), (0.3, 0.9), (top, 3.2)));
        for z in [1.6, 2.2, 2.8] {
            p.push(block((x, x + 2.0), (0.3, 0.9), (z, z + 0.03)));
        }
    }
    p.push(block((14.0, 15.2), (5.5, 6.5), (top, top + 0.9))); // crates
    p.push(block((17.5, 18.3), (6.8, 7.6), (top, top + 1.4)));
    // A cabin in the south-east corner: two walls 2.4 m high with a door, a window.
    let (cz, cx, cy) = ((top, top + 2.4), 20.5, 5.5);
    p.extend(wall(
        Vec2::new(cx, 0.0),
        Vec2::new(cx, cy),
        cz,
        &[hole((3.5, 4.4), (top, top + 2.0))],
    ));
    p.extend(wall(
        Vec2::new(cx, cy),
        Vec2::new(SIZE_X, cy),
        cz,
        &[hole((1.0, 2.5), (top + 1.0, top + 1.8))],
    ));
    p
}

/// The lower level: pallets under the deck, two rack rows and a forklift in the west half,
/// boxes along the north aisle, a row of hall columns along it.
fn lower_level() -> Vec<Primitive> {
    let mut p = vec![
        block((13.5, 14.7), (1.0, 2.2), (0.0, 0.7)), // pallets under the deck
        block((17.0, 18.2), (6.0, 7.2), (0.0, 0.9)),
        block((21.0, 22.2), (2.5, 3.7), (0.0, 0.5)),
        block((5.0, 7.2), (11.8, 12.9), (0.0, 1.2)), // forklift body and mast
        block((7.2, 7.4), (11.9, 12.8), (0.0, 2.3)),
        block((15.0, 16.2), (12.8, 13.6), (0.0, 1.0)), // boxes along the north wall
        block((19.0, 19.8), (13.0, 13.7), (0.0, 1.6)),
    ];
    for y in [(2.0, 2.9), (6.2, 7.1)] {
        for x in [1.0, 4.0, 7.0] {
            p.extend(shelf((x, x + 3.0), y, &[0.1, 1.3, 2.5], 3.0));
        }
    }
    for k in 0..6 {
        let x = 2.0 + 4.0 * k as f64;
        p.push(Cylinder::new(Vec2::new(x, 10.5), 0.25, 0.0, HEIGHT).into());
    }
    p
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::geometry::Ray;
    use octoslam::math::Vec3;

    #[test]
    fn scan_plane_height_decides_what_is_seen() {
        let w = mezzanine().unwrap();
        let east = |z: f64| {
            w.cast(&Ray::new(Vec3::new(11.0, 6.3, z), Vec3::x()).unwrap(), 30.0)
                .map(|h| h.t)
        };
        // Under the deck: between the posts (y 4.4–4.6, 8.7–8.9) to the pallets at x = 17.
        assert!((east(0.8).unwrap() - 6.0).abs() < 1e-9, "{:?}", east(0.8));
        // At the slab: its west edge at x = 12.
        assert!((east(1.1).unwrap() - 1.0).abs() < 1e-9);
        // At the mid rail: the railing at x = 12.
        assert!((east(1.72).unwrap() - 1.0).abs() < 1e-9);
        // Between the rails: over the deck to the crates at x = 14.
        assert!((east(2.0).unwrap() - 3.0).abs() < 1e-9, "{:?}", east(2.0));
        // The altimeter over the deck sees the deck.
        let down = Ray::new(Vec3::new(16.5, 3.0, 2.0), -Vec3::z()).unwrap();
        assert!((w.cast(&down, 5.0).unwrap().t - (2.0 - DECK_Z.1)).abs() < 1e-9);
    }
}
