//! Surface normals at a scan's endpoints from their neighbours in the scan, for the correction
//! of the projective distance (docs/design.md §18.2, eq. (42)).
//!
//! Entry point: [`scan_normals`].
//!
//! A 2D scanner sees a surface along one line, so the normal is the one within the scan plane,
//! perpendicular to the chord between the nearest neighbours i − k and i + k that are at least
//! `min_span` apart (k ≤ [`MAX_HALF_WINDOW`]), with no step between consecutive endpoints longer
//! than `max(min_span, 0.1 · range)`. A long chord averages the range noise out of the
//! direction: σ = 1 cm over 20 cm tilts it by about 4°. |n·r̂| from the in-plane normal is never
//! smaller than the true surface's, so the corrected distance is never shorter than the true one.

use crate::math::Vec3;

/// Most neighbours taken on each side.
pub const MAX_HALF_WINDOW: usize = 32;

/// Unit in-plane normals of `endpoints` (consecutive beams of one scan, map frame) seen from
/// `origin`; `None` where the neighbours are too few, too far apart or degenerate.
pub fn scan_normals(origin: &Vec3, endpoints: &[Vec3], min_span: f64) -> Vec<Option<Vec3>> {
    (0..endpoints.len())
        .map(|i| normal_at(origin, endpoints, i, min_span))
        .collect()
}

fn normal_at(origin: &Vec3, points: &[Vec3], i: usize, min_span: f64) -> Option<Vec3> {
    let p = points[i];
    let ray = p - origin;
    let gap = min_span.max(0.1 * ray.norm());
    let (mut lo, mut hi) = (i, i);
    for _ in 0..MAX_HALF_WINDOW {
        if (points[hi] - points[lo]).norm() >= min_span {
            break;
        }
        let step = |a: usize, b: usize| (points[a] - points[b]).norm() <= gap;
        let down = lo > 0 && step(lo - 1, lo);
        let up = hi + 1 < points.len() && step(hi + 1, hi);
        if !(down || up) {
            break;
        }
        lo -= usize::from(down);
        hi += usize::from(up);
    }
    let tangent = points[hi] - points[lo];
    if tangent.norm() < min_span {
        return None;
    }
    // The scan plane's normal, then the normal within it: tangent × (ray × tangent).
    let n = tangent.cross(&ray.cross(&tangent));
    n.try_normalize(1e-12 * (tangent.norm_squared() * ray.norm()).max(f64::MIN_POSITIVE))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normals_of_a_straight_wall() {
        // A wall x = 2 seen from the origin, beams in the xy plane, 2.5 cm apart.
        let pts: Vec<Vec3> = (-20..=20)
            .map(|k| Vec3::new(2.0, 2.0 * (0.0125 * k as f64).tan(), 0.3))
            .collect();
        let origin = Vec3::new(0.0, 0.0, 0.3);
        for n in scan_normals(&origin, &pts, 0.2) {
            let n = n.unwrap();
            assert!((n.x.abs() - 1.0).abs() < 1e-9 && n.z.abs() < 1e-9, "{n:?}");
        }
        // Isolated points have none.
        let far = [Vec3::new(2.0, 0.0, 0.0), Vec3::new(2.0, 3.0, 0.0)];
        assert!(scan_normals(&Vec3::zeros(), &far, 0.2)
            .iter()
            .all(Option::is_none));
    }
}
