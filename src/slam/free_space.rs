//! Free space that stops short of each endpoint (`map.free_space_stop_distance`,
//! `map.free_space_grazing_margin`, docs/design.md §4.4): per endpoint the distance before it
//! where its ray stops clearing, and the rays so shortened.
//!
//! Entry points: the crate-internal `free_space_stops`, `shorten_rays`.

use super::maps::to_f32;
use crate::math::Vec3;
use crate::octree::Point3f;

/// Largest grazing-angle stop (m).
const MAX_GRAZING_STOP: f64 = 0.5;

/// Per endpoint, how far before it free space stops: `stop`, or `margin / sin(α)` when larger,
/// α between the ray and the surface through the neighbouring endpoints (taken as
/// perpendicular when the neighbours are missing or too far apart to be the same surface).
pub(crate) fn free_space_stops(
    hits: &[Point3f],
    origin: Point3f,
    stop: f64,
    margin: f64,
) -> Vec<f64> {
    if margin <= 0.0 {
        return vec![stop; hits.len()];
    }
    let v = |p: &Point3f| Vec3::new(p[0].into(), p[1].into(), p[2].into());
    let o = v(&origin);
    (0..hits.len())
        .map(|i| {
            let ray = v(&hits[i]) - o;
            let (a, b) = (
                v(&hits[i.saturating_sub(1)]),
                v(&hits[(i + 1).min(hits.len() - 1)]),
            );
            let along = b - a;
            let (range, span) = (ray.norm(), along.norm());
            let same_surface = span > 1e-9 && span < (0.2 * range).max(0.3);
            let sin = if same_surface && range > 1e-9 {
                (ray / range).cross(&(along / span)).norm()
            } else {
                1.0
            };
            let grazing = (margin / sin.max(margin / MAX_GRAZING_STOP)).min(MAX_GRAZING_STOP);
            stop.max(grazing)
        })
        .collect()
}

/// Each endpoint moved its `stops[i]` metres towards `origin`; rays shorter than that are
/// dropped.
pub(crate) fn shorten_rays(hits: &[Point3f], origin: Point3f, stops: &[f64]) -> Vec<Point3f> {
    let o = Vec3::new(origin[0].into(), origin[1].into(), origin[2].into());
    hits.iter()
        .zip(stops)
        .filter_map(|(h, &stop)| {
            let ray = Vec3::new(h[0].into(), h[1].into(), h[2].into()) - o;
            let length = ray.norm();
            (length > stop).then(|| to_f32(o + ray * ((length - stop) / length)))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Endpoints on the wall y = 1 seen from the origin, beams spread along it.
    fn wall_hits(xs: &[f32]) -> Vec<Point3f> {
        xs.iter().map(|&x| [x, 1.0, 0.0]).collect()
    }

    #[test]
    fn grazing_stops_grow_with_incidence_and_are_capped() {
        let hits = wall_hits(&[
            -0.1, 0.0, 0.1, 1.9, 2.0, 2.1, 19.9, 20.0, 20.1, 39.9, 40.0, 40.1,
        ]);
        let stops = free_space_stops(&hits, [0.0; 3], 0.0, 0.02);
        // straight on: the margin itself
        assert!((stops[1] - 0.02).abs() < 1e-9, "{}", stops[1]);
        // at x = 2 the ray meets the wall at sin α = 1/√5
        assert!((stops[4] - 0.02 * 5f64.sqrt()).abs() < 1e-6, "{}", stops[4]);
        // at x = 20: sin α = 1/√401; at x = 40 the stop would pass 0.5 m: capped
        assert!(
            (stops[7] - 0.02 * 401f64.sqrt()).abs() < 1e-6,
            "{}",
            stops[7]
        );
        assert_eq!(stops[10], MAX_GRAZING_STOP);
        // neighbours on another surface (the 1.8 m jump at x = 0.1 → 1.9): taken as straight on
        assert!((stops[2] - 0.02).abs() < 1e-9);
        // off: the fixed stop everywhere
        assert!(free_space_stops(&hits, [0.0; 3], 0.05, 0.0)
            .iter()
            .all(|&s| s == 0.05));
        // rays shorter than their stop are dropped, the others end `stop` short
        let short = shorten_rays(&hits[..2], [0.0; 3], &[2.0, 0.5]);
        assert_eq!(short.len(), 1);
        assert!((short[0][1] - 0.5).abs() < 1e-6);
    }
}
