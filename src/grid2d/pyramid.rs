//! Hector's multi-resolution map: L log-odds grids with cells r, 2r, 4r, …, each updated with
//! every mapped scan by Bresenham rays (docs/design.md §14.2), and sampled for matching.
//!
//! Entry points: [`GridPyramid::new`], [`GridPyramid::insert_scan`], [`InsertStats`]; the
//! pyramid implements [`CellLattice`] and [`InterpolatedMap`] (z ignored).

use super::bresenham::for_each_cell_before;
use super::log_odds_grid::{CellWindow, LogOddsGrid};
use super::GridConfig;
use crate::matching::{sample_lattice, CellLattice, InterpolatedMap, MapSample};
use crate::math::{Vec2, Vec3};
use crate::{Error, Result};

/// Log-odds above which hits are no longer added (hector_mapping).
const OCCUPIED_LOG_ODDS_CAP: f32 = 50.0;
/// Largest |coordinate| accepted in an update (m); keeps cell arithmetic far from overflow.
const MAX_COORDINATE: f64 = 1.0e7;

/// What one [`GridPyramid::insert_scan`] did, counted on the finest level.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct InsertStats {
    /// Rays traced (hits + clearing rays).
    pub rays: usize,
    /// Rays dropped because the origin or the end lies outside a fixed-size map (hector).
    pub rays_outside: usize,
}

/// The per-scan update values and marks.
struct Update {
    free: f32,
    occupied: f32,
    free_mark: u32,
    occupied_mark: u32,
}

/// L log-odds grids on the shared lattice; level k has cells of `map_resolution · 2ᵏ`.
#[derive(Debug, Clone, PartialEq)]
pub struct GridPyramid {
    config: GridConfig,
    levels: Vec<LogOddsGrid>,
    scans: u32,
}

impl GridPyramid {
    /// An all-unknown pyramid.
    ///
    /// # Errors
    /// [`Error::Config`] if `config` does not validate.
    pub fn new(config: &GridConfig) -> Result<Self> {
        config.validate()?;
        let levels = (0..config.map_multi_res_levels)
            .map(|k| {
                LogOddsGrid::new(
                    config.map_resolution * f64::from(1u32 << k),
                    initial_window(config, k),
                )
            })
            .collect::<Result<Vec<_>>>()?;
        Ok(Self {
            config: config.clone(),
            levels,
            scans: 0,
        })
    }

    /// The configuration the pyramid was built with.
    pub fn config(&self) -> &GridConfig {
        &self.config
    }

    /// Level `k` (0 = finest), if it exists.
    pub fn level(&self, k: usize) -> Option<&LogOddsGrid> {
        self.levels.get(k)
    }

    /// Inserts one scan, all in the map frame (m): the laser origin, the endpoints (free ray +
    /// occupied end cell) and the ends of clearing rays of no-return beams (free ray only, the
    /// end cell untouched). On every level each cell is updated at most once per scan and an
    /// occupied cell is never also freed ("occupied wins"); hits add `logodds(update_factor_occupied)`
    /// while the cell's log-odds is below 50, free cells add `logodds(update_factor_free)`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite coordinate, [`Error::OutOfBounds`] for a coordinate
    /// beyond ±10⁷ m or a growable map that would exceed `map_max_size`; the map is unchanged.
    pub fn insert_scan(
        &mut self,
        laser_in_map: &Vec2,
        hits_in_map: &[Vec2],
        clear_to_in_map: &[Vec2],
    ) -> Result<InsertStats> {
        for p in std::iter::once(laser_in_map)
            .chain(hits_in_map)
            .chain(clear_to_in_map)
        {
            check_coordinate(p)?;
        }
        if self.config.map_growable {
            self.grow_levels(laser_in_map, hits_in_map, clear_to_in_map)?;
        }
        let update = self.next_update();
        let mut stats = InsertStats::default();
        for (k, grid) in self.levels.iter_mut().enumerate() {
            let s = update_level(grid, &update, laser_in_map, hits_in_map, clear_to_in_map);
            if k == 0 {
                stats = s;
            }
        }
        Ok(stats)
    }

    /// Grows every level to hold the scan's rays; all or nothing.
    fn grow_levels(&mut self, origin: &Vec2, hits: &[Vec2], clear: &[Vec2]) -> Result<()> {
        let boxes: Vec<_> = self
            .levels
            .iter()
            .map(|grid| {
                let first = grid.cell_of(origin);
                let (mut lo, mut hi) = (first, first);
                for c in hits.iter().chain(clear).map(|p| grid.cell_of(p)) {
                    lo = (lo.0.min(c.0), lo.1.min(c.1));
                    hi = (hi.0.max(c.0), hi.1.max(c.1));
                }
                (lo, hi)
            })
            .collect();
        let max_side = |k: usize| self.config.map_max_size >> k;
        for (k, (grid, (lo, hi))) in self.levels.iter().zip(&boxes).enumerate() {
            grid.check_room(*lo, *hi, max_side(k))?;
        }
        for (k, (lo, hi)) in boxes.into_iter().enumerate() {
            let side = max_side(k);
            self.levels[k].grow_to_contain(lo, hi, side)?;
        }
        Ok(())
    }

    /// Marks for the next scan; resets all marks before the counter would overflow.
    fn next_update(&mut self) -> Update {
        if self.scans >= u32::MAX / 2 - 1 {
            self.levels.iter_mut().for_each(LogOddsGrid::reset_stamps);
            self.scans = 0;
        }
        self.scans += 1;
        Update {
            free: logodds(self.config.update_factor_free),
            occupied: logodds(self.config.update_factor_occupied),
            free_mark: 2 * self.scans - 1,
            occupied_mark: 2 * self.scans,
        }
    }
}

fn logodds(p: f64) -> f32 {
    (p / (1.0 - p)).ln() as f32
}

fn check_coordinate(p: &Vec2) -> Result<()> {
    if !(p.x.is_finite() && p.y.is_finite()) {
        return Err(Error::NonFinite(format!(
            "grid2d: point ({}, {})",
            p.x, p.y
        )));
    }
    if p.x.abs() > MAX_COORDINATE || p.y.abs() > MAX_COORDINATE {
        return Err(Error::OutOfBounds(format!(
            "grid2d: point ({}, {})",
            p.x, p.y
        )));
    }
    Ok(())
}

/// Level k's window before any growth: `map_size / 2ᵏ` cells, the map origin at
/// (`map_start_x`, `map_start_y`) of its width and height (hector_mapping).
fn initial_window(config: &GridConfig, k: usize) -> CellWindow {
    let side = (config.map_size >> k).max(1);
    let start = |fraction: f64| -((fraction * side as f64).round() as i64);
    CellWindow {
        min_x: start(config.map_start_x),
        min_y: start(config.map_start_y),
        width: side,
        height: side,
    }
}

/// One scan into one level: hits first (so they win), then the free cells of all rays.
fn update_level(
    grid: &mut LogOddsGrid,
    u: &Update,
    origin: &Vec2,
    hits: &[Vec2],
    clear: &[Vec2],
) -> InsertStats {
    let start = grid.cell_of(origin);
    let window = grid.window();
    let mut stats = InsertStats::default();
    let mut ends = Vec::with_capacity(hits.len() + clear.len());
    for (i, p) in hits.iter().chain(clear).enumerate() {
        let end = grid.cell_of(p);
        if !window.contains(start.0, start.1) || !window.contains(end.0, end.1) {
            stats.rays_outside += 1;
            continue;
        }
        ends.push(end);
        let cell = grid
            .cell_mut(end.0, end.1)
            .expect("end cell checked inside");
        if i < hits.len() && cell.stamp != u.occupied_mark {
            if cell.log_odds < OCCUPIED_LOG_ODDS_CAP {
                cell.log_odds += u.occupied;
            }
            cell.stamp = u.occupied_mark;
        }
    }
    stats.rays = ends.len();
    for end in ends {
        for_each_cell_before(start, end, |ix, iy| {
            let cell = grid
                .cell_mut(ix, iy)
                .expect("a line between two inside cells stays inside");
            if cell.stamp < u.free_mark {
                cell.log_odds += u.free;
                cell.stamp = u.free_mark;
            }
        });
    }
    stats
}

impl CellLattice for GridPyramid {
    fn lattice_levels(&self) -> usize {
        self.levels.len()
    }
    fn cell_spacing(&self, level: usize) -> f64 {
        self.levels
            .get(level)
            .map_or(f64::NAN, LogOddsGrid::spacing)
    }
    fn cell_probability(&self, ix: i64, iy: i64, level: usize, _z: f64) -> f64 {
        self.levels
            .get(level)
            .map_or(0.5, |g| g.probability(ix, iy))
    }
}

impl InterpolatedMap for GridPyramid {
    fn levels(&self) -> usize {
        self.levels.len()
    }
    fn sample(&self, point_in_map: &Vec3, level: usize) -> Option<MapSample> {
        sample_lattice(self, point_in_map, level)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const FREE: f32 = -0.405_465_1;
    const OCC: f32 = 2.197_224_6;

    fn one_level(growable: bool) -> GridPyramid {
        let config = GridConfig {
            map_resolution: 0.1,
            map_multi_res_levels: 1,
            map_size: 64,
            map_growable: growable,
            ..Default::default()
        };
        GridPyramid::new(&config).unwrap()
    }

    fn l(g: &GridPyramid, ix: i64, iy: i64) -> f32 {
        g.level(0).unwrap().log_odds(ix, iy).unwrap()
    }

    #[test]
    fn ray_frees_the_way_and_marks_the_end() {
        let mut g = one_level(false);
        let s = g
            .insert_scan(&Vec2::new(0.05, 0.05), &[Vec2::new(0.55, 0.05)], &[])
            .unwrap();
        assert_eq!((s.rays, s.rays_outside), (1, 0));
        for ix in 0..5 {
            assert!((l(&g, ix, 0) - FREE).abs() < 1e-6, "cell {ix}");
        }
        assert!((l(&g, 5, 0) - OCC).abs() < 1e-6);
        assert_eq!((l(&g, 6, 0), l(&g, 2, 1)), (0.0, 0.0));
    }

    #[test]
    fn each_cell_once_per_scan_and_occupied_wins() {
        let mut g = one_level(false);
        let origin = Vec2::new(0.05, 0.05);
        // Two beams end in cell (5, 0); a third passes through it to (9, 0); a clearing ray too.
        let hits = [
            Vec2::new(0.52, 0.02),
            Vec2::new(0.58, 0.08),
            Vec2::new(0.95, 0.05),
        ];
        let clear = [Vec2::new(0.75, 0.05)];
        g.insert_scan(&origin, &hits, &clear).unwrap();
        assert!((l(&g, 5, 0) - OCC).abs() < 1e-6, "hit once, never freed");
        assert!((l(&g, 3, 0) - FREE).abs() < 1e-6, "freed once by four rays");
        assert!((l(&g, 9, 0) - OCC).abs() < 1e-6);
        assert!(
            (l(&g, 7, 0) - FREE).abs() < 1e-6,
            "freed once (the ray to (9, 0) crosses it)"
        );
        // A second scan updates again.
        g.insert_scan(&origin, &hits, &clear).unwrap();
        assert!((l(&g, 5, 0) - 2.0 * OCC).abs() < 1e-5);
        assert!((l(&g, 3, 0) - 2.0 * FREE).abs() < 1e-5);
    }

    #[test]
    fn occupied_is_capped_at_50_and_free_is_not() {
        let mut g = one_level(false);
        let (o, hit) = (Vec2::new(0.05, 0.05), Vec2::new(0.35, 0.05));
        for _ in 0..30 {
            g.insert_scan(&o, &[hit], &[]).unwrap();
        }
        let top = l(&g, 3, 0);
        assert!((50.0..50.0 + OCC).contains(&top), "{top}");
        assert!((l(&g, 1, 0) - 30.0 * FREE).abs() < 1e-4);
        assert!(g.level(0).unwrap().probability(3, 0) > 0.999);
    }

    #[test]
    fn fixed_map_drops_rays_leaving_it_growable_map_grows() {
        let far = [Vec2::new(10.0, 0.05), Vec2::new(1.0, 0.05)];
        let o = Vec2::new(0.05, 0.05);
        let mut fixed = one_level(false);
        let s = fixed.insert_scan(&o, &far, &[]).unwrap();
        assert_eq!((s.rays, s.rays_outside), (1, 1));
        let mut grown = one_level(true);
        let s = grown.insert_scan(&o, &far, &[]).unwrap();
        assert_eq!((s.rays, s.rays_outside), (2, 0));
        assert!((l(&grown, 100, 0) - OCC).abs() < 1e-6 && (l(&grown, 50, 0) - FREE).abs() < 1e-6);
    }

    #[test]
    fn levels_nest_and_bad_points_are_errors() {
        let mut g = GridPyramid::new(&GridConfig::default()).unwrap();
        g.insert_scan(&Vec2::new(0.01, 0.01), &[Vec2::new(1.01, 0.01)], &[])
            .unwrap();
        for (k, cell) in [(0, 20), (1, 10), (2, 5)] {
            let grid = g.level(k).unwrap();
            assert!((grid.spacing() - 0.05 * f64::from(1u32 << k)).abs() < 1e-15);
            assert!(
                (grid.log_odds(cell, 0).unwrap() - OCC).abs() < 1e-6,
                "level {k}"
            );
        }
        let before = g.clone();
        let bad = [Vec2::new(f64::NAN, 0.0)];
        assert!(matches!(
            g.insert_scan(&Vec2::zeros(), &bad, &[]),
            Err(Error::NonFinite(_))
        ));
        let huge = [Vec2::new(1e8, 0.0)];
        assert!(matches!(
            g.insert_scan(&Vec2::zeros(), &huge, &[]),
            Err(Error::OutOfBounds(_))
        ));
        let beyond_max = [Vec2::new(500.0, 0.0)]; // 10000 cells > map_max_size 8192
        assert!(matches!(
            g.insert_scan(&Vec2::zeros(), &beyond_max, &[]),
            Err(Error::OutOfBounds(_))
        ));
        assert_eq!(g, before);
    }

    #[test]
    fn samples_as_an_interpolated_map() {
        let mut g = one_level(false);
        g.insert_scan(&Vec2::new(0.05, 0.05), &[Vec2::new(0.55, 0.05)], &[])
            .unwrap();
        let at_wall = g.sample(&Vec3::new(0.55, 0.05, 7.0), 0).unwrap();
        assert!((at_wall.value - 0.9).abs() < 1e-6 && at_wall.spacing == 0.1);
        let before = g.sample(&Vec3::new(0.5, 0.05, 0.0), 0).unwrap();
        assert!(before.gradient.x > 0.0, "M rises towards the wall");
        assert!(g.sample(&Vec3::new(0.5, 0.05, 0.0), 1).is_none());
    }
}
