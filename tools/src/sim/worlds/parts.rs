//! Building blocks shared by the world builders: walls with openings, rooms, boxes.

use crate::sim::geometry::{Aabb, Primitive, Rect};
use octoslam::math::Vec2;

/// A rectangular opening in a wall: `s` along the wall from its start (m), `z` heights (m).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Hole {
    /// Along-wall interval (m from the wall's start point).
    pub s: (f64, f64),
    /// Height interval (m).
    pub z: (f64, f64),
}

/// A hole at along-wall `s` and heights `z`.
pub(crate) fn hole(s: (f64, f64), z: (f64, f64)) -> Hole {
    Hole { s, z }
}

/// A vertical wall on the floor segment `a → b` spanning heights `z`, with rectangular
/// `holes`, as a few rectangles (vertical strips between hole edges, merged where equal).
pub(crate) fn wall(a: Vec2, b: Vec2, z: (f64, f64), holes: &[Hole]) -> Vec<Primitive> {
    let len = (b - a).norm();
    let dir = (b - a) / len;
    let mut cuts = vec![0.0, len];
    for h in holes {
        cuts.extend([h.s.0.clamp(0.0, len), h.s.1.clamp(0.0, len)]);
    }
    cuts.sort_by(f64::total_cmp);
    cuts.dedup_by(|x, y| (*x - *y).abs() < 1e-9);
    let mut out = Vec::new();
    let mut run: Option<(f64, Vec<(f64, f64)>)> = None;
    for w in cuts.windows(2) {
        let mid = (w[0] + w[1]) / 2.0;
        let solid = solid_intervals(z, holes.iter().filter(|h| h.s.0 <= mid && mid <= h.s.1));
        match &run {
            Some((_, prev)) if *prev == solid => {}
            _ => {
                if let Some((s0, prev)) = run.take() {
                    push_strip(&mut out, a, dir, (s0, w[0]), &prev);
                }
                run = Some((w[0], solid));
            }
        }
    }
    if let Some((s0, prev)) = run {
        push_strip(&mut out, a, dir, (s0, len), &prev);
    }
    out
}

/// `z` minus the height intervals of `holes`.
fn solid_intervals<'a>(z: (f64, f64), holes: impl Iterator<Item = &'a Hole>) -> Vec<(f64, f64)> {
    let mut cut: Vec<(f64, f64)> = holes.map(|h| h.z).collect();
    cut.sort_by(|p, q| p.0.total_cmp(&q.0));
    let mut out = Vec::new();
    let mut lo = z.0;
    for (c0, c1) in cut {
        if c0 > lo + 1e-9 {
            out.push((lo, c0.min(z.1)));
        }
        lo = lo.max(c1);
    }
    if z.1 > lo + 1e-9 {
        out.push((lo, z.1));
    }
    out
}

fn push_strip(out: &mut Vec<Primitive>, a: Vec2, dir: Vec2, s: (f64, f64), solid: &[(f64, f64)]) {
    for &(z0, z1) in solid {
        out.push(Rect::vertical(a + dir * s.0, a + dir * s.1, z0, z1).into());
    }
}

/// A solid box `[x] × [y] × [z]` (m).
pub(crate) fn block(x: (f64, f64), y: (f64, f64), z: (f64, f64)) -> Primitive {
    Aabb::from_ranges(x, y, z).into()
}

/// Floor at z = 0 and ceiling at `height` over `[x] × [y]` (m).
pub(crate) fn floor_and_ceiling(x: (f64, f64), y: (f64, f64), height: f64) -> Vec<Primitive> {
    vec![
        Rect::horizontal(x, y, 0.0).into(),
        Rect::horizontal(x, y, height).into(),
    ]
}

/// The three walls of a room `[x] × [y]` that are not the side `open_y` (the y at which the
/// room opens onto its neighbour), `height` high.
pub(crate) fn side_room(x: (f64, f64), y: (f64, f64), open_y: f64, height: f64) -> Vec<Primitive> {
    let far = if (open_y - y.0).abs() < (open_y - y.1).abs() {
        y.1
    } else {
        y.0
    };
    let z = (0.0, height);
    let mut out = wall(Vec2::new(x.0, far), Vec2::new(x.1, far), z, &[]);
    out.extend(wall(Vec2::new(x.0, y.0), Vec2::new(x.0, y.1), z, &[]));
    out.extend(wall(Vec2::new(x.1, y.0), Vec2::new(x.1, y.1), z, &[]));
    out
}

/// A shelf unit against a wall: two side boards and `levels` boards over `[x] × [y]` (m).
pub(crate) fn shelf(x: (f64, f64), y: (f64, f64), levels: &[f64], top: f64) -> Vec<Primitive> {
    const BOARD: f64 = 0.03;
    let mut out = vec![
        block((x.0, x.0 + BOARD), y, (0.0, top)),
        block((x.1 - BOARD, x.1), y, (0.0, top)),
    ];
    for &z in levels {
        out.push(block(x, y, (z, z + BOARD)));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::geometry::Ray;
    use octoslam::math::Vec3;

    fn hits(prims: &[Primitive], o: Vec3) -> bool {
        let ray = Ray::new(o, Vec3::y()).unwrap();
        prims.iter().any(|p| p.intersect(&ray, 10.0).is_some())
    }

    #[test]
    fn wall_with_door_and_window() {
        // Wall y = 1 from x = 0 to 10; door x 2–3 below 2 m; window x 5–7 between 1 and 1.5 m.
        let holes = [hole((2.0, 3.0), (0.0, 2.0)), hole((5.0, 7.0), (1.0, 1.5))];
        let w = wall(
            Vec2::new(0.0, 1.0),
            Vec2::new(10.0, 1.0),
            (0.0, 3.0),
            &holes,
        );
        assert!(hits(&w, Vec3::new(1.0, 0.0, 1.0)));
        assert!(!hits(&w, Vec3::new(2.5, 0.0, 1.0)), "door");
        assert!(hits(&w, Vec3::new(2.5, 0.0, 2.5)), "lintel");
        assert!(!hits(&w, Vec3::new(6.0, 0.0, 1.2)), "window");
        assert!(hits(&w, Vec3::new(6.0, 0.0, 0.5)) && hits(&w, Vec3::new(6.0, 0.0, 2.0)));
        assert!(hits(&w, Vec3::new(9.0, 0.0, 2.9)));
        // Strips: [0,2] [2,3]×1 [3,5] [5,7]×2 [7,10]: the solid strips 0–2, 3–5 and 7–10 stay
        // separate because holes cut between them.
        assert_eq!(w.len(), 1 + 1 + 1 + 2 + 1);
        for p in &w {
            assert!(p.validate().is_ok());
        }
    }

    #[test]
    fn solid_intervals_merge_overlapping_holes() {
        let hs = [hole((0.0, 1.0), (0.5, 1.0)), hole((0.0, 1.0), (0.8, 1.5))];
        assert_eq!(
            solid_intervals((0.0, 3.0), hs.iter()),
            vec![(0.0, 0.5), (1.5, 3.0)]
        );
        let full = [hole((0.0, 1.0), (0.0, 3.0))];
        assert!(solid_intervals((0.0, 3.0), full.iter()).is_empty());
    }
}
