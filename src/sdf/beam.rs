//! Fusing one beam into a map level: the cells along the ray around its endpoint receive the
//! projective signed distance d = r − t (t the cell centre's distance along the ray), optionally
//! scaled by the surface normal, weighted by w(d) and truncated at τ (docs/design.md §18.2,
//! eqs. (40)–(42)).
//!
//! Entry points: [`CellStore`] (what a level provides), [`fuse_beam`], [`band_reach`].

use super::config::LevelParams;
use super::dda::for_each_cell;
use super::voxel::SdfVoxel;

/// Most cells one beam may touch (a 30 m ray through 5 mm cells is 6000).
pub const MAX_CELLS_PER_BEAM: usize = 1 << 16;

/// A level's cells, addressed by lattice index.
pub trait CellStore<const N: usize> {
    /// The cell at `index`, allocated if need be; `None` if the level cannot hold it.
    fn cell_mut(&mut self, index: [i64; N]) -> Option<&mut SdfVoxel>;
}

/// What one beam did.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct BeamOutcome {
    /// Cells whose distance and weight were updated.
    pub cells_updated: usize,
    /// Cells on the ray the level could not hold.
    pub cells_outside: usize,
}

/// |n·r̂| used for the correction of eq. (42), or 1 without one.
fn normal_factor<const N: usize>(
    params: &LevelParams,
    direction: &[f64; N],
    normal: Option<&[f64; N]>,
) -> f64 {
    match normal {
        Some(n) if params.normal_correction => {
            let dot: f64 = (0..N).map(|a| n[a] * direction[a]).sum();
            dot.abs().clamp(params.min_normal_cosine, 1.0)
        }
        _ => 1.0,
    }
}

/// How far along the ray from the sensor the fused part starts and ends: t ∈ [t₀, t₁] with
/// t₀ = 0 when carving free space, else max(0, r − τ/c), and t₁ = r + τ/c (c = |n·r̂|).
pub fn band_reach(params: &LevelParams, range: f64, factor: f64) -> (f64, f64) {
    let half = params.truncation() / factor;
    let t0 = if params.carve_free_space {
        0.0
    } else {
        (range - half).max(0.0)
    };
    (t0, range + half)
}

/// Fuses the beam `origin → endpoint` (map frame, m; `normal` a unit surface normal at the
/// endpoint, if known) into `store`. Nothing happens for a zero-length or non-finite beam.
pub fn fuse_beam<const N: usize, S: CellStore<N> + ?Sized>(
    store: &mut S,
    params: &LevelParams,
    origin: &[f64; N],
    endpoint: &[f64; N],
    normal: Option<&[f64; N]>,
) -> BeamOutcome {
    let mut out = BeamOutcome::default();
    let delta: [f64; N] = std::array::from_fn(|a| endpoint[a] - origin[a]);
    let range = delta.iter().map(|v| v * v).sum::<f64>().sqrt();
    if !(range.is_finite() && range > 1e-9) {
        return out;
    }
    let dir = delta.map(|v| v / range);
    let factor = normal_factor(params, &dir, normal);
    let (t0, t1) = band_reach(params, range, factor);
    let start = std::array::from_fn(|a| origin[a] + dir[a] * t0);
    let end = std::array::from_fn(|a| origin[a] + dir[a] * t1);
    let (s, tau, cap) = (params.resolution, params.truncation(), params.max_weight);
    let _ = for_each_cell(start, end, s, MAX_CELLS_PER_BEAM, |cell| {
        let t: f64 = (0..N)
            .map(|a| ((cell[a] as f64 + 0.5) * s - origin[a]) * dir[a])
            .sum();
        let d = factor * (range - t);
        let w = params.weight.weight(d);
        if w <= 0.0 {
            return;
        }
        match store.cell_mut(cell) {
            Some(voxel) => {
                voxel.fuse(d.min(tau), w, cap);
                out.cells_updated += 1;
            }
            None => out.cells_outside += 1,
        }
    });
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sdf::config::SdfConfig;
    use std::collections::HashMap;

    #[derive(Default)]
    struct Cells(HashMap<[i64; 1], SdfVoxel>);
    impl CellStore<1> for Cells {
        fn cell_mut(&mut self, index: [i64; 1]) -> Option<&mut SdfVoxel> {
            Some(self.0.entry(index).or_default())
        }
    }

    fn params(carve: bool) -> LevelParams {
        SdfConfig {
            resolution: 0.01,
            range_sigma: 0.01,
            truncation: Some(0.1),
            max_weight: None,
            carve_free_space: carve,
            ..SdfConfig::default()
        }
        .level(0)
    }

    #[test]
    fn one_dimensional_beam_stores_the_truncated_signed_distance() {
        let p = params(false);
        let mut cells = Cells::default();
        let out = fuse_beam(&mut cells, &p, &[0.0], &[1.003], None);
        assert!(out.cells_updated >= 19 && out.cells_outside == 0);
        for (i, v) in &cells.0 {
            let x = (i[0] as f64 + 0.5) * 0.01;
            assert!((v.distance - (1.003 - x)).abs() < 1e-12, "cell {i:?}");
            assert!(x > 1.003 - 0.1 - 0.01 && x < 1.003 + 0.1 + 0.01);
        }
        // Carving: the free space up to the sensor holds τ with a tapering weight.
        let mut carved = Cells::default();
        fuse_beam(&mut carved, &params(true), &[0.0], &[1.003], None);
        let near = carved.0[&[10]];
        assert_eq!(near.distance, 0.1);
        assert!((near.weight - 0.1 / (1.003 - 0.105)).abs() < 1e-12);
    }

    #[test]
    fn the_normal_shrinks_oblique_distances() {
        let p = params(false);
        let mut cells = Cells::default();
        // A beam at 60° to the normal: distances are halved, the band twice as long.
        fuse_beam(&mut cells, &p, &[0.0], &[1.003], Some(&[0.5]));
        let v = cells.0[&[90]];
        assert!((v.distance - 0.5 * (1.003 - 0.905)).abs() < 1e-12);
        assert!(cells.0.contains_key(&[82]));
    }
}
