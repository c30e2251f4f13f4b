//! Interpolated map access: the occupancy M(p) and its gradient ∇M = (∂M/∂x, ∂M/∂y) at a 3D
//! point, bilinearly interpolated in the horizontal plane through the point (docs/design.md §5.1,
//! eqs. (9)–(12)).
//!
//! Entry points: [`InterpolatedMap`] (what the matcher needs from a map), [`MapSample`],
//! [`CellLattice`] + [`sample_lattice`] (a map made of square cells implements the trait in
//! one line), [`bilinear_sample`] (the formula, for any cell accessor), [`bilinear`].
//!
//! Cell lattice convention (shared by the octree and the 2D grid): at spacing `s`, cell
//! `(ix, iy)` covers `[ix·s, (ix+1)·s) × [iy·s, (iy+1)·s)` in the map frame and its value
//! belongs to its centre. OctoMap's keys obey this at every depth (key 32768 ↔ `[0, res)`).
//!
//! Implementing the trait: a 2D grid forwards to [`sample_lattice`]. The octree maps level k to
//! depth 16 − k (inner nodes hold the max of their children, unknown = 0.5); for the paper's
//! unknown-space heuristic it picks, per endpoint, `used = max(k, 16 − depth of the deepest
//! existing node containing the endpoint)` and calls [`sample_lattice`] (or [`bilinear_sample`])
//! at `used`, so [`MapSample::spacing`] reports the widened `s` (its `lattice_levels()` then
//! covers all 17 depths while `levels()` stays the L levels matched).
//!
//! The gradient uses the weights of docs/design.md §5.1, eqs. (11)–(12) — `∂M/∂x` weighted by `fy`,
//! `∂M/∂y` by `fx` — the exact derivatives of the bilinear interpolant; hector_slam's code swaps
//! them (its #16/#36/#69).

use crate::math::{floor_i64, Vec2, Vec3};

/// M and ∇M at one point, and the spacing they were computed with.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MapSample {
    /// Interpolated occupancy probability M(p) ∈ [0, 1]; 0.5 = unknown.
    pub value: f64,
    /// (∂M/∂x, ∂M/∂y) in 1/m, map frame.
    pub gradient: Vec2,
    /// Cell spacing `s` used for the interpolation (m).
    pub spacing: f64,
}

/// A map the Gauss–Newton matcher can register against, at `levels()` resolutions
/// (level 0 = finest; level k has nominally 2ᵏ× the finest spacing).
pub trait InterpolatedMap {
    /// Number of resolution levels (≥ 1).
    fn levels(&self) -> usize;

    /// M and ∇M at `point_in_map` (map frame, m) on `level`; `None` if the point cannot be
    /// sampled (non-finite, beyond the octree's addressable extent, level out of range). Cells
    /// outside the stored part of a map read as unknown (0.5), so such points add nothing to H.
    /// Maps without height (the 2D grid) ignore `point_in_map.z`.
    fn sample(&self, point_in_map: &Vec3, level: usize) -> Option<MapSample>;

    /// [`InterpolatedMap::sample`] for endpoint `index` of the scan being matched: the same
    /// value. A map may keep state per endpoint for the life of one match (the octree reuses
    /// the four cells of the endpoint's previous sample while the endpoint stays between the
    /// same cell centres, as it does in most Gauss–Newton steps).
    fn sample_endpoint(
        &self,
        index: usize,
        point_in_map: &Vec3,
        level: usize,
    ) -> Option<MapSample> {
        let _ = index;
        self.sample(point_in_map, level)
    }

    /// A second view of the same map for a helper thread: the same values from
    /// [`InterpolatedMap::sample`] and [`InterpolatedMap::sample_endpoint`], with its own
    /// per-match state. `None` (the default) when the map has none to offer; the matcher then
    /// samples on one thread.
    fn fork(&self) -> Option<Box<dyn InterpolatedMap + Send + '_>> {
        None
    }
}

/// A map made of square cells on the shared lattice (module docs): enough to implement
/// [`InterpolatedMap`] through [`sample_lattice`].
pub trait CellLattice {
    /// Number of resolution levels (≥ 1).
    fn lattice_levels(&self) -> usize;
    /// Cell edge `s` at `level` (m).
    fn cell_spacing(&self, level: usize) -> f64;
    /// Occupancy probability of cell `(ix, iy)` at `level` in the horizontal plane at height `z`
    /// (m); 0.5 for unknown cells.
    fn cell_probability(&self, ix: i64, iy: i64, level: usize, z: f64) -> f64;
}

/// [`InterpolatedMap::sample`] for a [`CellLattice`] at the level's own spacing.
pub fn sample_lattice<C: CellLattice + ?Sized>(
    lattice: &C,
    point_in_map: &Vec3,
    level: usize,
) -> Option<MapSample> {
    if level >= lattice.lattice_levels() {
        return None;
    }
    let z = point_in_map.z;
    bilinear_sample(
        point_in_map.x,
        point_in_map.y,
        lattice.cell_spacing(level),
        |ix, iy| lattice.cell_probability(ix, iy, level, z),
    )
}

/// Largest |cell index| accepted, so that `ix + 1` and the casts below cannot overflow.
const MAX_INDEX: f64 = (1u64 << 52) as f64;

/// Bilinear M and ∇M at map point (x, y) on a lattice of spacing `s`, reading the four cells
/// around it through `cell_probability(ix, iy)`. `None` if x, y or s is non-finite, s ≤ 0, or
/// the point is absurdly far away.
pub fn bilinear_sample<F>(x: f64, y: f64, s: f64, mut cell_probability: F) -> Option<MapSample>
where
    F: FnMut(i64, i64) -> f64,
{
    let (ix, iy, fx, fy) = bilinear_cell(x, y, s)?;
    let m = [
        cell_probability(ix, iy),
        cell_probability(ix + 1, iy),
        cell_probability(ix, iy + 1),
        cell_probability(ix + 1, iy + 1),
    ];
    Some(bilinear(fx, fy, m, s))
}

/// Where `(x, y)` sits on the lattice of spacing `s`: the cell `(i0, j0)` whose centre is the
/// lower-left of the four around the point, and the fractions `fx, fy ∈ [0, 1)` towards
/// `(i0 + 1, j0 + 1)`; `None` for a bad spacing or a non-finite or absurd point.
#[inline]
pub fn bilinear_cell(x: f64, y: f64, s: f64) -> Option<(i64, i64, f64, f64)> {
    if !(s.is_finite() && s > 0.0) {
        return None;
    }
    // Cell centres sit at (i + ½)·s: shift by ½ so that the four neighbours are i0, i0 + 1.
    let (u, v) = (x / s - 0.5, y / s - 0.5);
    if !(u.abs() < MAX_INDEX && v.abs() < MAX_INDEX) {
        return None; // also catches NaN
    }
    // |u|, |v| < 2⁵² here, so the integer floor converts back exactly.
    let (i0, j0) = (floor_i64(u), floor_i64(v));
    Some((i0, j0, u - i0 as f64, v - j0 as f64))
}

/// The formulas of docs/design.md §5.1, eqs. (9)–(12): fractions `fx, fy ∈ [0, 1)` and cell values
/// `[M00, M10, M01, M11]` (`Mab` = cell `(i0 + a, j0 + b)`), spacing `s` (m).
#[inline]
pub fn bilinear(fx: f64, fy: f64, m: [f64; 4], s: f64) -> MapSample {
    let [m00, m10, m01, m11] = m;
    let value = (1.0 - fy) * ((1.0 - fx) * m00 + fx * m10) + fy * ((1.0 - fx) * m01 + fx * m11);
    let dx = (fy * (m11 - m01) + (1.0 - fy) * (m10 - m00)) / s;
    let dy = (fx * (m11 - m10) + (1.0 - fx) * (m01 - m00)) / s;
    MapSample {
        value,
        gradient: Vec2::new(dx, dy),
        spacing: s,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A smooth synthetic field sampled at cell centres.
    fn field(x: f64, y: f64) -> f64 {
        0.5 + 0.3 * (1.3 * x).sin() * (0.7 * y + 0.4).cos() + 0.05 * x * y
    }

    fn sample_field(x: f64, y: f64, s: f64) -> MapSample {
        let cell = |ix: i64, iy: i64| field((ix as f64 + 0.5) * s, (iy as f64 + 0.5) * s);
        bilinear_sample(x, y, s, cell).unwrap()
    }

    #[test]
    fn interpolates_exactly_at_cell_centres() {
        let s = 0.1;
        for (ix, iy) in [(0i64, 0i64), (3, -4), (-7, 2)] {
            let (x, y) = ((ix as f64 + 0.5) * s, (iy as f64 + 0.5) * s);
            assert!((sample_field(x, y, s).value - field(x, y)).abs() < 1e-12);
        }
    }

    #[test]
    fn gradient_matches_finite_differences() {
        // Inside a cell the bilinear interpolant is smooth, so central differences of M must
        // reproduce the analytic gradient (this fails with hector's swapped weights).
        let (s, h) = (0.25, 1e-6);
        for &(x, y) in &[(0.31, 0.77), (-1.13, 0.42), (2.71, -3.33), (0.6, 0.6)] {
            let g = sample_field(x, y, s).gradient;
            let fdx =
                (sample_field(x + h, y, s).value - sample_field(x - h, y, s).value) / (2.0 * h);
            let fdy =
                (sample_field(x, y + h, s).value - sample_field(x, y - h, s).value) / (2.0 * h);
            assert!((g.x - fdx).abs() < 1e-6, "x: {} vs {fdx}", g.x);
            assert!((g.y - fdy).abs() < 1e-6, "y: {} vs {fdy}", g.y);
            // And it approximates the field's own gradient to O(s).
            let tx = (field(x + h, y) - field(x - h, y)) / (2.0 * h);
            assert!((g.x - tx).abs() < 0.2, "field x: {} vs {tx}", g.x);
        }
    }

    #[test]
    fn weights_are_not_swapped() {
        // M00 = 0, M10 = 1, M01 = 0, M11 = 0: ∂M/∂x = (1 − fy)/s, independent of fx.
        let g = bilinear(0.9, 0.2, [0.0, 1.0, 0.0, 0.0], 0.5).gradient;
        assert!((g.x - 0.8 / 0.5).abs() < 1e-12);
        assert!((g.y - (-0.9 / 0.5)).abs() < 1e-12);
    }

    #[test]
    fn negative_coordinates_use_floor() {
        // x = −0.01 at s = 0.1: u = −0.6 → cells −1 and 0 with fx = 0.4.
        let cell = |ix: i64, _iy: i64| if ix == 0 { 1.0 } else { 0.0 };
        let m = bilinear_sample(-0.01, 0.05, 0.1, cell).unwrap();
        assert!((m.value - 0.4).abs() < 1e-12);
    }

    #[test]
    fn rejects_bad_input() {
        let cell = |_: i64, _: i64| 0.5;
        assert!(bilinear_sample(f64::NAN, 0.0, 0.1, cell).is_none());
        assert!(bilinear_sample(0.0, f64::INFINITY, 0.1, cell).is_none());
        assert!(bilinear_sample(0.0, 0.0, 0.0, cell).is_none());
        assert!(bilinear_sample(1e300, 0.0, 0.1, cell).is_none());
    }
}
