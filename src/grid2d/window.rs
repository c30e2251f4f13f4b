//! A local 2D map: the grid pyramid rebuilt from the last N mapped scans only
//! ([`GridConfig::window_scans`]).
//!
//! Hector's grid keeps every scan. Without loop closure the pose drifts, so a place seen again
//! after a loop is in the grid twice, offset by the drift, and the match there jumps between the
//! two. A grid of the recent scans holds only what was mapped with the recent poses: the
//! motion between consecutive scans stays consistent (what the keyframe error of Kümmerle et
//! al. 2009 scores), at the price of forgetting places beyond the window.
//!
//! Entry point: [`ScanWindow`].

use super::{GridConfig, GridPyramid};
use crate::math::Vec2;
use crate::Result;
use std::collections::VecDeque;

/// One mapped scan in the map frame: laser origin, endpoints, clear-only points.
#[derive(Debug, Clone)]
struct MappedScan {
    origin: Vec2,
    hits: Vec<Vec2>,
    clear: Vec<Vec2>,
}

/// The last `capacity` mapped scans, and the grid they make.
#[derive(Debug, Clone)]
pub struct ScanWindow {
    capacity: usize,
    scans: VecDeque<MappedScan>,
}

impl ScanWindow {
    /// An empty window of `capacity` ≥ 1 scans.
    pub fn new(capacity: usize) -> Self {
        Self {
            capacity: capacity.max(1),
            scans: VecDeque::with_capacity(capacity.max(1)),
        }
    }

    /// Scans held.
    pub fn len(&self) -> usize {
        self.scans.len()
    }

    /// Whether no scan is held.
    pub fn is_empty(&self) -> bool {
        self.scans.is_empty()
    }

    /// Adds a scan (map frame) and returns the grid of the window's scans, the oldest dropped
    /// when full, built with `config` in insertion order.
    ///
    /// # Errors
    /// The grid's errors for the new scan (out of bounds, non-finite); the window is unchanged.
    pub fn insert(
        &mut self,
        config: &GridConfig,
        origin: Vec2,
        hits: Vec<Vec2>,
        clear: Vec<Vec2>,
    ) -> Result<GridPyramid> {
        let full = self.scans.len() >= self.capacity;
        let kept = self.scans.iter().skip(usize::from(full));
        let mut grid = GridPyramid::new(config)?;
        for s in kept {
            grid.insert_scan(&s.origin, &s.hits, &s.clear)?;
        }
        grid.insert_scan(&origin, &hits, &clear)?;
        if full {
            self.scans.pop_front();
        }
        self.scans.push_back(MappedScan {
            origin,
            hits,
            clear,
        });
        Ok(grid)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::matching::CellLattice;

    fn wall_at(x: f64) -> (Vec2, Vec<Vec2>, Vec<Vec2>) {
        let hits = (-10..=10)
            .map(|k| Vec2::new(x, f64::from(k) * 0.05))
            .collect();
        (Vec2::zeros(), hits, Vec::new())
    }

    /// Occupancy of the finest cell holding `p`.
    fn occupied(grid: &GridPyramid, p: Vec2) -> bool {
        let s = 0.05;
        let (ix, iy) = ((p.x / s).floor() as i64, (p.y / s).floor() as i64);
        grid.cell_probability(ix, iy, 0, 0.0) > 0.5
    }

    #[test]
    fn holds_only_the_last_scans() {
        let config = GridConfig::default();
        let mut window = ScanWindow::new(2);
        let mut grid = None;
        for x in [1.0, 2.0, 3.0] {
            let (o, h, c) = wall_at(x);
            grid = Some(window.insert(&config, o, h, c).unwrap());
        }
        let grid = grid.unwrap();
        assert_eq!(window.len(), 2);
        assert!(
            !occupied(&grid, Vec2::new(1.01, 0.01)),
            "the oldest scan is gone"
        );
        assert!(occupied(&grid, Vec2::new(2.01, 0.01)));
        assert!(occupied(&grid, Vec2::new(3.01, 0.01)));
    }

    #[test]
    fn a_refused_scan_changes_nothing() {
        let config = GridConfig {
            map_growable: false,
            ..GridConfig::default()
        };
        let mut window = ScanWindow::new(3);
        let (o, h, c) = wall_at(1.0);
        window.insert(&config, o, h, c).unwrap();
        let bad = vec![Vec2::new(f64::NAN, 0.0)];
        assert!(window
            .insert(&config, Vec2::zeros(), bad, Vec::new())
            .is_err());
        assert_eq!(window.len(), 1);
    }
}
