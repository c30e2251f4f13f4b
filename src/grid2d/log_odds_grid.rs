//! One level of the 2D map: a dense window of log-odds cells on the shared lattice (cell
//! `(ix, iy)` covers `[ix·s, (ix+1)·s) × [iy·s, (iy+1)·s)`), growable on demand.
//!
//! Entry points: [`LogOddsGrid`], [`CellWindow`], [`probability_from_log_odds`].

use crate::math::Vec2;
use crate::{Error, Result};

/// Occupancy probability of a log-odds value: M = 1 − 1/(1 + eˡ).
pub fn probability_from_log_odds(log_odds: f32) -> f64 {
    1.0 - 1.0 / (1.0 + f64::from(log_odds).exp())
}

/// A rectangle of cells `[min_x, min_x + width) × [min_y, min_y + height)`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct CellWindow {
    /// Smallest x index.
    pub min_x: i64,
    /// Smallest y index.
    pub min_y: i64,
    /// Cells along x.
    pub width: usize,
    /// Cells along y.
    pub height: usize,
}

impl CellWindow {
    /// Whether cell `(ix, iy)` lies in the window.
    pub fn contains(&self, ix: i64, iy: i64) -> bool {
        let (dx, dy) = (ix.wrapping_sub(self.min_x), iy.wrapping_sub(self.min_y));
        (0..self.width as i64).contains(&dx) && (0..self.height as i64).contains(&dy)
    }
}

/// One cell: its log-odds and the mark of the last scan that updated it.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(crate) struct Cell {
    pub(crate) log_odds: f32,
    pub(crate) stamp: u32,
}

/// A dense log-odds grid of spacing `s` over a [`CellWindow`]; cells outside are unknown.
#[derive(Debug, Clone, PartialEq)]
pub struct LogOddsGrid {
    spacing: f64,
    window: CellWindow,
    cells: Vec<Cell>,
}

/// Extra cells added on a side that grows (at least), so that growth is rare.
const MIN_GROWTH_PAD: usize = 64;

impl LogOddsGrid {
    /// An all-unknown grid (log-odds 0) of spacing `spacing` (m) over `window`.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] if the spacing is not finite and positive or the window is empty.
    pub fn new(spacing: f64, window: CellWindow) -> Result<Self> {
        if !(spacing.is_finite() && spacing > 0.0) || window.width == 0 || window.height == 0 {
            return Err(Error::invalid(format!(
                "grid2d: spacing {spacing} m, window {}×{} cells",
                window.width, window.height
            )));
        }
        let n = window.width.checked_mul(window.height);
        let n = n.ok_or_else(|| Error::invalid("grid2d: window too large"))?;
        let mut cells = Vec::new();
        cells.try_reserve_exact(n).map_err(|_| {
            Error::OverBudget(format!(
                "grid2d: cannot allocate {}×{} cells",
                window.width, window.height
            ))
        })?;
        cells.resize(n, Cell::default());
        Ok(Self {
            spacing,
            window,
            cells,
        })
    }

    /// Cell edge (m).
    pub fn spacing(&self) -> f64 {
        self.spacing
    }

    /// The stored window of cells.
    pub fn window(&self) -> CellWindow {
        self.window
    }

    /// The cell containing map point `p` (m); `p` must be finite and of sane magnitude.
    pub fn cell_of(&self, p: &Vec2) -> (i64, i64) {
        (
            (p.x / self.spacing).floor() as i64,
            (p.y / self.spacing).floor() as i64,
        )
    }

    fn index(&self, ix: i64, iy: i64) -> Option<usize> {
        if !self.window.contains(ix, iy) {
            return None;
        }
        let (dx, dy) = (
            (ix - self.window.min_x) as usize,
            (iy - self.window.min_y) as usize,
        );
        Some(dy * self.window.width + dx)
    }

    /// Log-odds of cell `(ix, iy)`; `None` outside the window.
    pub fn log_odds(&self, ix: i64, iy: i64) -> Option<f32> {
        self.index(ix, iy).map(|i| self.cells[i].log_odds)
    }

    /// Occupancy probability of cell `(ix, iy)`: M = 1 − 1/(1 + eˡ), 0.5 outside the window.
    pub fn probability(&self, ix: i64, iy: i64) -> f64 {
        self.log_odds(ix, iy).map_or(0.5, probability_from_log_odds)
    }

    pub(crate) fn cell_mut(&mut self, ix: i64, iy: i64) -> Option<&mut Cell> {
        self.index(ix, iy).map(move |i| &mut self.cells[i])
    }

    /// Clears every cell's scan mark (when the scan counter wraps).
    pub(crate) fn reset_stamps(&mut self) {
        self.cells.iter_mut().for_each(|c| c.stamp = 0);
    }

    /// Whether [`grow_to_contain`](Self::grow_to_contain) would succeed (no allocation).
    ///
    /// # Errors
    /// As [`grow_to_contain`](Self::grow_to_contain).
    pub fn check_room(&self, lo: (i64, i64), hi: (i64, i64), max_side: usize) -> Result<()> {
        let w = self.window;
        grow_axis(w.min_x, w.width, (lo.0, hi.0), max_side)?;
        grow_axis(w.min_y, w.height, (lo.1, hi.1), max_side)?;
        Ok(())
    }

    /// Grows the window (keeping all cells) so that it contains the inclusive cell box
    /// `lo..=hi`, with some spare room on the sides that grow.
    ///
    /// # Errors
    /// [`Error::OutOfBounds`] if the box does not fit in `max_side` × `max_side` cells together
    /// with the current window.
    pub fn grow_to_contain(
        &mut self,
        lo: (i64, i64),
        hi: (i64, i64),
        max_side: usize,
    ) -> Result<()> {
        let w = self.window;
        if w.contains(lo.0, lo.1) && w.contains(hi.0, hi.1) {
            return Ok(());
        }
        let (min_x, width) = grow_axis(w.min_x, w.width, (lo.0, hi.0), max_side)?;
        let (min_y, height) = grow_axis(w.min_y, w.height, (lo.1, hi.1), max_side)?;
        let mut grown = LogOddsGrid::new(
            self.spacing,
            CellWindow {
                min_x,
                min_y,
                width,
                height,
            },
        )?;
        for row in 0..w.height {
            let src = &self.cells[row * w.width..(row + 1) * w.width];
            let start = grown
                .index(w.min_x, w.min_y + row as i64)
                .expect("the grown window contains the old one");
            grown.cells[start..start + w.width].copy_from_slice(src);
        }
        *self = grown;
        Ok(())
    }
}

/// New (min, len) of one axis of a window `[min, min + len)` grown to contain `[a, b]`.
fn grow_axis(min: i64, len: usize, (a, b): (i64, i64), max_side: usize) -> Result<(i64, usize)> {
    let max = min + len as i64 - 1;
    let (lo, hi) = (a.min(min), b.max(max));
    let need = u64::try_from(i128::from(hi) - i128::from(lo) + 1).unwrap_or(u64::MAX);
    if need > max_side as u64 {
        return Err(Error::OutOfBounds(format!(
            "grid2d: map would need {need} cells along an axis (map_max_size {max_side})"
        )));
    }
    let need = need as usize;
    let pad = MIN_GROWTH_PAD.max(len / 2).min((max_side - need) / 2);
    let lo_pad = if lo < min { pad } else { 0 };
    let hi_pad = if hi > max { pad } else { 0 };
    Ok((lo - lo_pad as i64, need + lo_pad + hi_pad))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn window(min_x: i64, min_y: i64, width: usize, height: usize) -> CellWindow {
        CellWindow {
            min_x,
            min_y,
            width,
            height,
        }
    }

    #[test]
    fn probability_of_log_odds() {
        assert_eq!(probability_from_log_odds(0.0), 0.5);
        assert!((probability_from_log_odds((0.9f32 / 0.1).ln()) - 0.9).abs() < 1e-6);
        assert!((probability_from_log_odds(-0.405_465) - 0.4).abs() < 1e-6);
    }

    #[test]
    fn cells_follow_the_lattice() {
        let g = LogOddsGrid::new(0.05, window(-10, -10, 20, 20)).unwrap();
        assert_eq!(g.cell_of(&Vec2::new(0.0, -0.001)), (0, -1));
        assert_eq!(g.cell_of(&Vec2::new(0.149, 0.151)), (2, 3));
        assert_eq!(g.log_odds(-10, 9), Some(0.0));
        assert_eq!(g.log_odds(10, 0), None);
        assert_eq!(g.probability(100, 100), 0.5);
    }

    #[test]
    fn growing_keeps_cells_and_respects_the_limit() {
        let mut g = LogOddsGrid::new(0.1, window(0, 0, 4, 3)).unwrap();
        g.cell_mut(3, 2).unwrap().log_odds = 1.5;
        g.cell_mut(0, 0).unwrap().log_odds = -0.5;
        g.grow_to_contain((-5, 1), (2, 40), 1000).unwrap();
        let w = g.window();
        assert!(w.contains(-5, 40) && w.contains(3, 0) && w.width + w.height < 1000);
        assert_eq!(
            (g.log_odds(3, 2), g.log_odds(0, 0)),
            (Some(1.5), Some(-0.5))
        );
        assert_eq!(g.log_odds(1, 1), Some(0.0));
        assert!(matches!(
            g.grow_to_contain((0, 0), (2000, 0), 1000),
            Err(Error::OutOfBounds(_))
        ));
        assert_eq!(g.window(), w);
        assert!(g
            .grow_to_contain((0, 0), (999 + w.min_x - 1, 0), 1000)
            .is_ok());
        assert!(g.window().width <= 1000);
    }

    #[test]
    fn rejects_bad_grids() {
        assert!(LogOddsGrid::new(0.0, window(0, 0, 1, 1)).is_err());
        assert!(LogOddsGrid::new(f64::NAN, window(0, 0, 1, 1)).is_err());
        assert!(LogOddsGrid::new(0.1, window(0, 0, 0, 1)).is_err());
    }
}
