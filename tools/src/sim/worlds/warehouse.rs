//! The warehouse world: a 22 m × 14 m hall, 6 m high, with three 16 m pallet-rack rows
//! (uprights, four decks at 0.1–3.85 m, cartons on about two thirds of the bays, so a scan sees
//! through empty bays at some heights and not at others), 2.5 m aisles, hall columns, pallet
//! stacks, a forklift and a dock door open to the outside.

use super::parts::{block, floor_and_ceiling, hole, wall};
use crate::sim::geometry::{Aabb, Cylinder, Primitive};
use crate::sim::World;
use octoslam::math::Vec2;
use octoslam::Result;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

const SIZE_X: f64 = 22.0;
const SIZE_Y: f64 = 14.0;
const HEIGHT: f64 = 6.0;
/// Rack rows along x: their y extents (m).
const ROWS: [(f64, f64); 3] = [(2.5, 3.5), (6.0, 7.0), (9.5, 10.5)];
const RACK_X: (f64, f64) = (3.0, 19.0);
const BAYS: usize = 6;
/// Bottom of each deck (m); decks are 0.05 m thick.
const DECKS: [f64; 4] = [0.1, 1.4, 2.6, 3.8];
const RACK_TOP: f64 = 4.5;
/// Fixed seed of the carton layout: the world is the same in every flight.
const LAYOUT_SEED: u64 = 0x5EED_0FF1CE;

/// Builds the warehouse world.
///
/// # Errors
/// None in practice; [`World::new`] validates the geometry.
pub fn warehouse() -> Result<World> {
    let mut p = floor_and_ceiling((-0.5, SIZE_X + 0.5), (-0.5, SIZE_Y + 0.5), HEIGHT);
    let c = [
        Vec2::new(0.0, 0.0),
        Vec2::new(SIZE_X, 0.0),
        Vec2::new(SIZE_X, SIZE_Y),
        Vec2::new(0.0, SIZE_Y),
    ];
    let z = (0.0, HEIGHT);
    p.extend(wall(c[0], c[1], z, &[hole((14.0, 17.5), (0.0, 4.0))])); // dock door
    p.extend(wall(c[1], c[2], z, &[]));
    p.extend(wall(c[2], c[3], z, &[]));
    p.extend(wall(c[3], c[0], z, &[]));
    let mut rng = ChaCha8Rng::seed_from_u64(LAYOUT_SEED);
    for row in ROWS {
        p.extend(rack_row(row, &mut rng));
    }
    for (x, y) in [(1.2, 4.75), (1.2, 8.25), (20.8, 4.75), (20.8, 8.25)] {
        p.push(Cylinder::new(Vec2::new(x, y), 0.25, 0.0, HEIGHT).into());
    }
    p.push(block((5.0, 6.2), (0.3, 1.3), (0.0, 1.3))); // pallet stacks
    p.push(block((11.0, 12.2), (0.3, 1.1), (0.0, 0.9)));
    p.push(block((8.0, 10.2), (12.2, 13.3), (0.0, 1.2))); // forklift body
    p.push(block((10.2, 10.4), (12.3, 13.2), (0.0, 2.3))); // forklift mast
    let bounds = Aabb::from_ranges((0.6, SIZE_X - 0.6), (0.6, SIZE_Y - 0.6), (0.5, 2.5));
    let start = Aabb::from_ranges((1.6, 2.3), (5.5, 7.5), (0.6, 1.2));
    World::new("warehouse", p, bounds, start)
}

/// One rack row spanning `y`: uprights at every bay boundary on both faces, decks, cartons.
fn rack_row(y: (f64, f64), rng: &mut ChaCha8Rng) -> Vec<Primitive> {
    const POST: f64 = 0.08;
    let bay = (RACK_X.1 - RACK_X.0) / BAYS as f64;
    let mut p = Vec::new();
    for k in 0..=BAYS {
        let x = (RACK_X.0 + k as f64 * bay - POST / 2.0).clamp(RACK_X.0, RACK_X.1 - POST);
        p.push(block((x, x + POST), (y.0, y.0 + POST), (0.0, RACK_TOP)));
        p.push(block((x, x + POST), (y.1 - POST, y.1), (0.0, RACK_TOP)));
    }
    for z in DECKS {
        p.push(block(RACK_X, y, (z, z + 0.05)));
    }
    for k in 0..BAYS {
        for (level, &z) in DECKS.iter().enumerate() {
            if rng.random::<f64>() < 0.65 {
                let room = DECKS.get(level + 1).map_or(0.6, |next| next - z - 0.1);
                p.push(carton(
                    RACK_X.0 + k as f64 * bay,
                    bay,
                    y,
                    z + 0.05,
                    room,
                    rng,
                ));
            }
        }
    }
    p
}

/// A carton in the bay starting at `x0` (width `bay`) on a deck at `z0`, at most `room` high.
fn carton(x0: f64, bay: f64, y: (f64, f64), z0: f64, room: f64, rng: &mut ChaCha8Rng) -> Primitive {
    let width = rng.random_range(0.8..(bay - 0.3));
    let x = x0 + 0.1 + rng.random::<f64>() * (bay - 0.2 - width);
    let depth = rng.random_range(0.7..0.9);
    let yc = (y.0 + y.1) / 2.0;
    let height = rng.random_range(0.4..room.max(0.45));
    block(
        (x, x + width),
        (yc - depth / 2.0, yc + depth / 2.0),
        (z0, z0 + height),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::geometry::Ray;
    use octoslam::math::Vec3;

    #[test]
    fn racks_block_some_heights_and_not_others() {
        let w = warehouse().unwrap();
        // Looking north from the outer aisle at every bay centre and height: the near rack
        // face is at y = 2.5, so every hit is at ≥ 1.5 m; some beams pass through empty bays.
        let mut through = 0;
        let mut blocked = 0;
        for k in 0..BAYS {
            let x = RACK_X.0 + (k as f64 + 0.5) * (RACK_X.1 - RACK_X.0) / BAYS as f64;
            for z in [0.6, 1.0, 1.9, 2.3] {
                let t = w
                    .cast(&Ray::new(Vec3::new(x, 1.0, z), Vec3::y()).unwrap(), 40.0)
                    .unwrap()
                    .t;
                assert!(t >= 1.5 - 1e-9);
                if t > 2.5 {
                    through += 1;
                } else {
                    blocked += 1;
                }
            }
        }
        assert!(
            through > 0 && blocked > 0,
            "through {through}, blocked {blocked}"
        );
    }
}
