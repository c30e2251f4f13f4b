//! Reading a signed-distance level between cell centres: bilinear (2D) and trilinear (3D)
//! interpolation of the distance and its analytic gradient (docs/design.md §18.4, eqs.
//! (43)–(44)); a point is unknown when any of the corners has no weight.
//!
//! Entry points: [`SdfSample`], [`bilinear_distance`], [`trilinear_distance`].
//!
//! The lattice is the matcher's (docs/design.md §5.1): the value of cell i belongs to its
//! centre (i + ½)·s, and the horizontal formulas are eqs. (9)–(12) applied to distances.

use crate::matching::map_access::{bilinear, bilinear_cell};
use crate::math::Vec3;

/// The interpolated distance at a point and its gradient.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SdfSample {
    /// Signed distance (m); positive in free space.
    pub distance: f64,
    /// (∂d/∂x, ∂d/∂y, ∂d/∂z), dimensionless (z = 0 on a 2D level).
    pub gradient: Vec3,
    /// The smallest weight among the corners.
    pub min_weight: f64,
}

/// Bilinear distance and gradient at (x, y) on spacing `s`; `corner(ix, iy)` gives a cell's
/// (distance, weight), weight 0 = unknown. `None` if any corner is unknown or the point cannot
/// be placed on the lattice.
pub fn bilinear_distance<F>(x: f64, y: f64, s: f64, mut corner: F) -> Option<SdfSample>
where
    F: FnMut(i64, i64) -> (f64, f64),
{
    let (i, j, fx, fy) = bilinear_cell(x, y, s)?;
    let c = [
        corner(i, j),
        corner(i + 1, j),
        corner(i, j + 1),
        corner(i + 1, j + 1),
    ];
    let min_weight = c.iter().map(|v| v.1).fold(f64::INFINITY, f64::min);
    if min_weight.is_nan() || min_weight <= 0.0 {
        return None;
    }
    let m = bilinear(fx, fy, c.map(|v| v.0), s);
    Some(SdfSample {
        distance: m.value,
        gradient: Vec3::new(m.gradient.x, m.gradient.y, 0.0),
        min_weight,
    })
}

/// Trilinear distance and gradient at `p` on spacing `s`; `corner(ix, iy, iz)` as in
/// [`bilinear_distance`]. The two z slices around p are interpolated bilinearly and blended
/// with f_z; ∂d/∂z = (d_upper − d_lower)/s.
pub fn trilinear_distance<F>(p: &Vec3, s: f64, mut corner: F) -> Option<SdfSample>
where
    F: FnMut(i64, i64, i64) -> (f64, f64),
{
    // bilinear_cell's x handles z the same way (its y is ignored here).
    let (k, _, fz, _) = bilinear_cell(p.z, 0.0, s)?;
    let lower = bilinear_distance(p.x, p.y, s, |i, j| corner(i, j, k))?;
    let upper = bilinear_distance(p.x, p.y, s, |i, j| corner(i, j, k + 1))?;
    let mix = |a: f64, b: f64| (1.0 - fz) * a + fz * b;
    Some(SdfSample {
        distance: mix(lower.distance, upper.distance),
        gradient: Vec3::new(
            mix(lower.gradient.x, upper.gradient.x),
            mix(lower.gradient.y, upper.gradient.y),
            (upper.distance - lower.distance) / s,
        ),
        min_weight: lower.min_weight.min(upper.min_weight),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn field(p: &Vec3) -> f64 {
        0.3 * (1.1 * p.x).sin() + 0.2 * (0.7 * p.y + 0.3).cos() * p.z + 0.05 * p.x * p.z
    }

    fn sample(p: &Vec3, s: f64) -> Option<SdfSample> {
        trilinear_distance(p, s, |i, j, k| {
            let c = Vec3::new(i as f64 + 0.5, j as f64 + 0.5, k as f64 + 0.5) * s;
            (field(&c), 1.0)
        })
    }

    #[test]
    fn gradients_agree_with_finite_differences() {
        let (s, h) = (0.1, 1e-6);
        for p in [
            Vec3::new(0.31, 0.77, 1.13),
            Vec3::new(-1.13, 0.42, 0.61),
            Vec3::new(2.71, -3.33, -0.27),
        ] {
            let g = sample(&p, s).unwrap().gradient;
            for a in 0..3 {
                let mut e = Vec3::zeros();
                e[a] = h;
                let fd = (sample(&(p + e), s).unwrap().distance
                    - sample(&(p - e), s).unwrap().distance)
                    / (2.0 * h);
                assert!((g[a] - fd).abs() < 1e-6, "axis {a}: {} vs {fd}", g[a]);
            }
        }
    }

    #[test]
    fn exact_at_cell_centres_and_linear_fields_everywhere() {
        let s = 0.05;
        let c = Vec3::new(3.5, -2.5, 7.5) * s;
        assert!((sample(&c, s).unwrap().distance - field(&c)).abs() < 1e-12);
        // A plane's distance is reproduced exactly, with its normal as the gradient.
        let n = Vec3::new(0.6, -0.48, 0.64);
        let plane = |i: i64, j: i64, k: i64| {
            let q = Vec3::new(i as f64 + 0.5, j as f64 + 0.5, k as f64 + 0.5) * s;
            (n.dot(&q) - 0.2, 2.0)
        };
        let p = Vec3::new(0.123, 0.456, -0.789);
        let m = trilinear_distance(&p, s, plane).unwrap();
        assert!((m.distance - (n.dot(&p) - 0.2)).abs() < 1e-12);
        assert!((m.gradient - n).norm() < 1e-12 && m.min_weight == 2.0);
    }

    #[test]
    fn unknown_when_any_corner_is_unknown() {
        let s = 0.1;
        let p = Vec3::new(0.12, 0.17, 0.14);
        // Corner (1, 1, 1) of the eight around p (cells 0–1 per axis) has no weight.
        let holes = |i: i64, j: i64, k: i64| (0.1, if (i, j, k) == (1, 1, 1) { 0.0 } else { 1.0 });
        assert!(trilinear_distance(&p, s, holes).is_none());
        let flat = |i: i64, j: i64| (0.1, if (i, j) == (0, 1) { 0.0 } else { 1.0 });
        assert!(bilinear_distance(p.x, p.y, s, flat).is_none());
        assert!(bilinear_distance(p.x + 0.1, p.y, s, flat).is_some());
        assert!(bilinear_distance(f64::NAN, 0.0, s, flat).is_none());
    }
}
