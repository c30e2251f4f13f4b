//! The Hector-style 2D baseline map (docs/design.md §14): a pyramid of log-odds occupancy grids
//! (cells r, 2r, 4r, …) updated by Bresenham rays and matched coarse to fine.
//!
//! Entry points: [`GridPyramid`] (build with [`GridPyramid::new`], update with
//! [`GridPyramid::insert_scan`], match with [`crate::matching::match_scan`]), [`GridConfig`],
//! [`LogOddsGrid`] (one level).
//!
//! All levels share the map-frame lattice of [`crate::matching::CellLattice`]: cell `(ix, iy)`
//! of level k covers `[ix·s, (ix+1)·s) × [iy·s, (iy+1)·s)` with `s = map_resolution · 2ᵏ`, so
//! the cells of coarser levels nest exactly over the finer ones.

mod bresenham;
mod log_odds_grid;
mod pyramid;
mod window;

pub use bresenham::for_each_cell_before;
pub use log_odds_grid::{probability_from_log_odds, CellWindow, LogOddsGrid};
pub use pyramid::{GridPyramid, InsertStats};
pub use window::ScanWindow;

use crate::{Error, Result};
use serde::{Deserialize, Serialize};

/// The 2D map's parameters (hector_mapping names and defaults, except `map_growable` and
/// `map_max_size`, which hector does not have).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct GridConfig {
    /// Finest cell edge r (m). Default 0.05, hector's.
    pub map_resolution: f64,
    /// Number of levels L (cells r … 2^(L−1)·r). Default 3, hector's.
    pub map_multi_res_levels: usize,
    /// Cells per side of the finest level at start (coarser levels: halved per level).
    /// Default 1024, hector's.
    pub map_size: usize,
    /// Where the map origin sits along x as a fraction of the width. Default 0.5, hector's.
    pub map_start_x: f64,
    /// Where the map origin sits along y as a fraction of the height. Default 0.5, hector's.
    pub map_start_y: f64,
    /// Grow the map when a scan leaves it. Default true: hector's fixed map (51 m across at
    /// the defaults) drops the rays that leave it.
    pub map_growable: bool,
    /// Upper bound on cells per side of the finest level when growing (≈8 bytes per cell).
    /// Default 8192: a 410 m square at 5 cm, about 0.5 GB for the finest level.
    pub map_max_size: usize,
    /// Probability of a free observation (log-odds ≈ −0.405). Default 0.4, hector's.
    pub update_factor_free: f64,
    /// Probability of an occupied observation (log-odds ≈ +2.197). Default 0.9, hector's.
    pub update_factor_occupied: f64,
    /// Hold only the last N mapped scans (a local map, rebuilt at every mapped scan; see
    /// [`ScanWindow`]); 0 = every scan. Default 0, hector's global map;
    /// `SlamConfig::for_planar_logs` uses 20.
    pub window_scans: usize,
}

impl Default for GridConfig {
    fn default() -> Self {
        Self {
            map_resolution: 0.05,
            map_multi_res_levels: 3,
            map_size: 1024,
            map_start_x: 0.5,
            map_start_y: 0.5,
            map_growable: true,
            map_max_size: 8192,
            update_factor_free: 0.4,
            update_factor_occupied: 0.9,
            window_scans: 0,
        }
    }
}

impl GridConfig {
    /// Checks the parameters.
    ///
    /// # Errors
    /// [`Error::Config`] naming the first bad field.
    pub fn validate(&self) -> Result<()> {
        let bad = |what: &str| Err(Error::Config(format!("grid2d: {what}")));
        if !(self.map_resolution.is_finite() && self.map_resolution > 0.0) {
            return bad("map_resolution must be finite and > 0");
        }
        if !(1..=16).contains(&self.map_multi_res_levels) {
            return bad("map_multi_res_levels must be in 1..=16");
        }
        let coarsest = 1usize << (self.map_multi_res_levels - 1);
        if self.map_size < coarsest || self.map_size > self.map_max_size {
            return bad("need 2^(levels-1) <= map_size <= map_max_size");
        }
        if self.map_max_size > 1 << 20 {
            return bad("map_max_size must be <= 2^20 cells");
        }
        if !((0.0..=1.0).contains(&self.map_start_x) && (0.0..=1.0).contains(&self.map_start_y)) {
            return bad("map_start_x/y must be in [0, 1]");
        }
        let (free, occ) = (self.update_factor_free, self.update_factor_occupied);
        if !(free > 0.0 && free < 0.5 && occ > 0.5 && occ < 1.0) {
            return bad("need 0 < update_factor_free < 0.5 < update_factor_occupied < 1");
        }
        Ok(())
    }

    /// Bytes of the pyramid's cells at its largest (`map_max_size` when growable, else
    /// `map_size`, per side of the finest level; each coarser level a quarter of the one
    /// before). Growing a level holds the old and the new one for a moment.
    pub fn max_bytes(&self) -> u64 {
        let side = if self.map_growable {
            self.map_max_size
        } else {
            self.map_size
        } as u64;
        let cell = std::mem::size_of::<log_odds_grid::Cell>() as u64;
        (0..self.map_multi_res_levels.min(16))
            .map(|k| (side >> k).max(1).pow(2) * cell)
            .sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_validate_and_bad_values_do_not() {
        assert!(GridConfig::default().validate().is_ok());
        let with = |f: fn(&mut GridConfig)| {
            let mut c = GridConfig::default();
            f(&mut c);
            c.validate()
        };
        assert!(with(|c| c.map_resolution = 0.0).is_err());
        assert!(with(|c| c.map_multi_res_levels = 0).is_err());
        assert!(with(|c| c.map_size = 9000).is_err());
        assert!(with(|c| c.map_start_x = 1.5).is_err());
        assert!(with(|c| c.update_factor_free = 0.6).is_err());
        assert!(with(|c| c.update_factor_occupied = f64::NAN).is_err());
    }

    #[test]
    fn config_reads_hector_names() {
        let c: GridConfig =
            toml::from_str("map_resolution = 0.1\nmap_multi_res_levels = 2").unwrap();
        assert_eq!(
            (c.map_resolution, c.map_multi_res_levels, c.map_size),
            (0.1, 2, 1024)
        );
        let text = toml::to_string(&c).unwrap();
        assert_eq!(toml::from_str::<GridConfig>(&text).unwrap(), c);
    }
}
