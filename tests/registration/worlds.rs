//! The synthetic worlds of the registration tests, built from the simulator's primitives
//! (`octoslam_tools::sim::geometry`) into [`World`]s that the simulator ray-casts.
//!
//! Entry points: the 3D rooms [`box_room`], [`corridor`], [`tilted`] (walls moved off the 5 cm
//! lattice by [`OFF_LATTICE`]) and the extruded floor plans [`l_room`], [`long_corridor`].

use octoslam::math::Vec2;
use octoslam_tools::sim::geometry::{Aabb, InclinedWall, Primitive, Rect};
use octoslam_tools::sim::World;

/// Walls are moved off the 5 cm lattice, as real walls are.
pub const OFF_LATTICE: Vec2 = Vec2::new(0.013, 0.021);

/// Height of the extruded floor plans' walls (m).
const PLAN_HEIGHT: f64 = 3.0;

fn world(name: &str, primitives: Vec<Primitive>) -> World {
    World::from_primitives(name, primitives).expect("a valid world")
}

/// A wall from `a` to `b` (moved by [`OFF_LATTICE`]) on the floor up to height `h`, leaning by
/// `lean` (rad) to the left of a→b.
fn wall(a: (f64, f64), b: (f64, f64), h: f64, lean: f64) -> Primitive {
    let (a, b) = (Vec2::new(a.0, a.1), Vec2::new(b.0, b.1));
    InclinedWall::new(a + OFF_LATTICE, b + OFF_LATTICE, 0.0, h, lean).into()
}

/// A horizontal rectangle [x0, x1] × [y0, y1] at height z (floors and ceilings stay on the
/// lattice).
fn slab(x: (f64, f64), y: (f64, f64), z: f64) -> Primitive {
    Rect::horizontal(x, y, z).into()
}

/// A solid pillar [x0, x1] × [y0, y1] (moved by [`OFF_LATTICE`]) from the floor to height `h`.
fn pillar(x: (f64, f64), y: (f64, f64), h: f64) -> Primitive {
    let d = OFF_LATTICE;
    Aabb::from_ranges((x.0 + d.x, x.1 + d.x), (y.0 + d.y, y.1 + d.y), (0.0, h)).into()
}

/// The closed polygon of walls through `corners`.
fn room(corners: &[(f64, f64)], h: f64, lean: &[f64]) -> Vec<Primitive> {
    let n = corners.len();
    (0..n)
        .map(|i| wall(corners[i], corners[(i + 1) % n], h, lean[i]))
        .collect()
}

/// A 6 m × 4.5 m × 3 m room with floor and ceiling.
pub fn box_room() -> World {
    let c = [(0.0, 0.0), (6.0, 0.0), (6.0, 4.5), (0.0, 4.5)];
    let mut p = room(&c, 3.0, &[0.0; 4]);
    p.push(slab((0.0, 6.0), (0.0, 4.5), 0.0));
    p.push(slab((0.0, 6.0), (0.0, 4.5), 3.0));
    world("box_room", p)
}

/// A 40 m corridor along x, 2 m wide, 3 m high; with `features`, three pillars.
pub fn corridor(features: bool) -> World {
    let mut p = vec![
        wall((-20.0, -1.0), (20.0, -1.0), 3.0, 0.0),
        wall((20.0, 1.0), (-20.0, 1.0), 3.0, 0.0),
        slab((-20.0, 20.0), (-1.0, 1.0), 0.0),
        slab((-20.0, 20.0), (-1.0, 1.0), 3.0),
    ];
    if features {
        p.push(pillar((-2.0, -1.7), (-1.0, -0.7), 3.0));
        p.push(pillar((1.5, 2.0), (0.75, 1.0), 3.0));
        p.push(pillar((4.0, 4.4), (-1.0, -0.8), 3.0));
    }
    world("corridor", p)
}

/// A 7 m × 5.5 m × 3 m room: the wall at x = 7 leans in by 20°, the one at y = 5.5 leans out
/// by 15°, the wall at x = 0 leans in by 10°.
pub fn tilted() -> World {
    let c = [(0.0, 0.0), (7.0, 0.0), (7.0, 5.5), (0.0, 5.5)];
    let lean = [0.0, 20f64, -15.0, 10.0].map(f64::to_radians);
    let mut p = room(&c, 3.0, &lean);
    p.push(slab((-1.0, 8.0), (-1.0, 7.0), 0.0));
    p.push(slab((-1.0, 8.0), (-1.0, 7.0), 3.0));
    world("tilted", p)
}

/// A vertical wall of the floor plans, from `a` to `b`, 0 … [`PLAN_HEIGHT`] m.
fn plan_wall(a: Vec2, b: Vec2) -> Primitive {
    Rect::vertical(a, b, 0.0, PLAN_HEIGHT).into()
}

/// An 8 m × 7 m L-shaped room (vertical walls, no floor or ceiling) with its corner (0, 0)
/// moved to `offset`.
pub fn l_room(offset: Vec2) -> World {
    let corners = [
        (0.0, 0.0),
        (8.0, 0.0),
        (8.0, 3.0),
        (3.0, 3.0),
        (3.0, 7.0),
        (0.0, 7.0),
    ];
    let p: Vec<Vec2> = corners
        .iter()
        .map(|&(x, y)| Vec2::new(x, y) + offset)
        .collect();
    let walls = (0..p.len())
        .map(|i| plan_wall(p[i], p[(i + 1) % p.len()]))
        .collect();
    world("l_room", walls)
}

/// A 60 m corridor along x, 2.02 m wide (vertical walls, no floor or ceiling), optionally with
/// a 1 m × 0.3 m niche at x ∈ [2, 3].
pub fn long_corridor(niche: bool) -> World {
    let (lo, hi) = (-1.013, 1.007);
    let mut top = vec![(-30.0, hi)];
    if niche {
        top.extend([(2.0, hi), (2.0, hi + 0.3), (3.0, hi + 0.3), (3.0, hi)]);
    }
    top.push((30.0, hi));
    let v = |(x, y): (f64, f64)| Vec2::new(x, y);
    let mut walls = vec![plan_wall(v((-30.0, lo)), v((30.0, lo)))];
    walls.extend(top.windows(2).map(|w| plan_wall(v(w[0]), v(w[1]))));
    world("long_corridor", walls)
}

/// The height at which the floor plans are scanned (m): any height between 0 and
/// [`PLAN_HEIGHT`] sees the same section.
pub const PLAN_SCAN_Z: f64 = 1.0;
