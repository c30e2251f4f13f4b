//! A 2D occupancy slice of the octree over a z band (what a `nav_msgs/OccupancyGrid` shows).
//!
//! Entry points: [`OcTree::grid_slice`] → [`GridSlice`] (values [`GridSlice::UNKNOWN`],
//! [`GridSlice::FREE`], [`GridSlice::OCCUPIED`]).
//!
//! The slice works on keys, so it is exact at the tree's resolution: cell (i, j) is the column
//! of depth-16 keys (x₀ + i, y₀ + j) where (x₀, y₀) is the smallest key of any leaf; the grid
//! spans every leaf's x/y extent (the map's known extent). A leaf counts when its key range in z
//! meets the keys of the band `[z_min, z_max]` (the cells containing z_min … z_max); a pruned
//! leaf covers all of its cells. Per cell, occupied wins over free, free over unknown.

use crate::octree::key::OcTreeKey;
use crate::octree::tree::OcTree;
use crate::{Error, Result};

/// Cells of edge `resolution` (m), row-major with row 0 at the smallest y.
#[derive(Clone, Debug, PartialEq)]
pub struct GridSlice {
    /// x of the grid's lower-left corner (m, map frame).
    pub origin_x: f64,
    /// y of the grid's lower-left corner (m, map frame).
    pub origin_y: f64,
    /// Cell edge (m): the tree's resolution.
    pub resolution: f64,
    /// Cells per row (along x).
    pub width: usize,
    /// Rows (along y).
    pub height: usize,
    /// `width · height` values, [`GridSlice::UNKNOWN`], [`GridSlice::FREE`] or
    /// [`GridSlice::OCCUPIED`]; cell (i, j) at index `j · width + i`.
    pub cells: Vec<i8>,
}

impl GridSlice {
    /// No leaf in the band covers the cell.
    pub const UNKNOWN: i8 = -1;
    /// Only free leaves in the band cover the cell.
    pub const FREE: i8 = 0;
    /// An occupied leaf in the band covers the cell.
    pub const OCCUPIED: i8 = 100;
    /// The largest grid [`OcTree::grid_slice`] builds (cells, 1 byte each).
    pub const MAX_CELLS: usize = 1 << 28;
}

/// Inclusive depth-16 key range of a leaf along one axis.
fn key_range(index_key: u16, depth: u8) -> (u32, u32) {
    let span = 1u32 << (16 - u32::from(depth.min(16)));
    let lo = u32::from(index_key);
    (lo, lo + span - 1)
}

impl OcTree {
    /// The slice over the band `[z_min, z_max]` (m), see the module docs. An empty tree gives
    /// an empty grid (width = height = 0) at the origin.
    ///
    /// # Errors
    /// [`Error::NonFinite`] / [`Error::OutOfBounds`] for a band limit outside the map,
    /// [`Error::InvalidArgument`] when `z_min > z_max` or the grid would exceed
    /// [`GridSlice::MAX_CELLS`].
    pub fn grid_slice(&self, z_min: f64, z_max: f64) -> Result<GridSlice> {
        let kz_min = u32::from(self.keys.coord_to_key_checked(z_min)?);
        let kz_max = u32::from(self.keys.coord_to_key_checked(z_max)?);
        if z_min > z_max {
            return Err(Error::invalid(format!("slice band {z_min} > {z_max} m")));
        }
        let Some((lo, hi)) = self.xy_key_extent() else {
            return Ok(self.empty_slice());
        };
        let (width, height) = ((hi[0] - lo[0] + 1) as usize, (hi[1] - lo[1] + 1) as usize);
        if width.saturating_mul(height) > GridSlice::MAX_CELLS {
            return Err(Error::invalid(format!(
                "slice of {width} x {height} cells exceeds {} cells",
                GridSlice::MAX_CELLS
            )));
        }
        let mut cells = vec![GridSlice::UNKNOWN; width * height];
        for leaf in self.iter_leafs(0) {
            let k = leaf.index_key();
            let (z0, z1) = key_range(k[2], leaf.depth);
            if z1 < kz_min || z0 > kz_max {
                continue;
            }
            let value = if self.params.is_occupied(leaf.value) {
                GridSlice::OCCUPIED
            } else {
                GridSlice::FREE
            };
            let ((x0, x1), (y0, y1)) = (key_range(k[0], leaf.depth), key_range(k[1], leaf.depth));
            for y in y0..=y1 {
                let row = (y - lo[1]) as usize * width;
                for x in x0..=x1 {
                    let cell = &mut cells[row + (x - lo[0]) as usize];
                    *cell = (*cell).max(value);
                }
            }
        }
        let half = self.resolution() / 2.0;
        Ok(GridSlice {
            origin_x: self.keys.key_to_coord(lo[0] as u16) - half,
            origin_y: self.keys.key_to_coord(lo[1] as u16) - half,
            resolution: self.resolution(),
            width,
            height,
            cells,
        })
    }

    /// Smallest and largest depth-16 x/y keys covered by any leaf; `None` for an empty tree.
    fn xy_key_extent(&self) -> Option<([u32; 2], [u32; 2])> {
        let mut extent: Option<([u32; 2], [u32; 2])> = None;
        for leaf in self.iter_leafs(0) {
            let k: OcTreeKey = leaf.index_key();
            let (x, y) = (key_range(k[0], leaf.depth), key_range(k[1], leaf.depth));
            let (lo, hi) = extent.get_or_insert(([x.0, y.0], [x.1, y.1]));
            *lo = [lo[0].min(x.0), lo[1].min(y.0)];
            *hi = [hi[0].max(x.1), hi[1].max(y.1)];
        }
        extent
    }

    fn empty_slice(&self) -> GridSlice {
        GridSlice {
            origin_x: 0.0,
            origin_y: 0.0,
            resolution: self.resolution(),
            width: 0,
            height: 0,
            cells: Vec::new(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(s: &GridSlice, x: f64, y: f64) -> i8 {
        let i = ((x - s.origin_x) / s.resolution).floor() as usize;
        let j = ((y - s.origin_y) / s.resolution).floor() as usize;
        s.cells[j * s.width + i]
    }

    #[test]
    fn empty_tree_gives_an_empty_grid() {
        let s = OcTree::new(0.1).unwrap().grid_slice(-1.0, 1.0).unwrap();
        assert_eq!((s.width, s.height, s.cells.len()), (0, 0, 0));
        assert_eq!(s.resolution, 0.1);
    }

    #[test]
    fn occupied_beats_free_beats_unknown_inside_the_band() {
        let mut t = OcTree::new(0.1).unwrap();
        t.integrate_point([0.05, 0.05, 0.05], false, false).unwrap();
        t.integrate_point([0.05, 0.05, 0.55], true, false).unwrap(); // above the band
        t.integrate_point([0.35, 0.05, 0.05], false, false).unwrap();
        t.integrate_point([0.35, 0.05, 0.15], true, false).unwrap();
        t.integrate_point([0.05, 0.45, 0.05], true, false).unwrap();
        let s = t.grid_slice(0.0, 0.3).unwrap();
        assert_eq!((s.width, s.height), (4, 5));
        assert!((s.origin_x - 0.0).abs() < 1e-12 && (s.origin_y - 0.0).abs() < 1e-12);
        assert_eq!(at(&s, 0.05, 0.05), GridSlice::FREE);
        assert_eq!(at(&s, 0.35, 0.05), GridSlice::OCCUPIED);
        assert_eq!(at(&s, 0.05, 0.45), GridSlice::OCCUPIED);
        assert_eq!(at(&s, 0.15, 0.05), GridSlice::UNKNOWN);
        // The band that holds the high hit sees it; a band between the two sees nothing.
        assert_eq!(
            t.grid_slice(0.5, 0.6).unwrap().cells[0],
            GridSlice::OCCUPIED
        );
        let between = t.grid_slice(0.31, 0.49).unwrap();
        assert!(between.cells.iter().all(|&c| c == GridSlice::UNKNOWN));
    }

    #[test]
    fn a_pruned_leaf_covers_all_its_cells() {
        let mut t = OcTree::new(0.5).unwrap();
        for x in 0..2 {
            for y in 0..2 {
                for z in 0..2 {
                    let p = [
                        0.25 + 0.5 * x as f32,
                        0.25 + 0.5 * y as f32,
                        0.25 + 0.5 * z as f32,
                    ];
                    t.integrate_point(p, true, false).unwrap();
                }
            }
        }
        assert!(
            t.iter_leafs(0).all(|l| l.depth == 15),
            "the 8 leaves pruned"
        );
        let s = t.grid_slice(0.1, 0.1).unwrap();
        assert_eq!((s.width, s.height), (2, 2));
        assert!(s.cells.iter().all(|&c| c == GridSlice::OCCUPIED));
    }

    #[test]
    fn bad_bands_are_errors() {
        let t = OcTree::new(0.1).unwrap();
        assert!(matches!(
            t.grid_slice(1.0, 0.0),
            Err(Error::InvalidArgument(_))
        ));
        assert!(matches!(
            t.grid_slice(f64::NAN, 0.0),
            Err(Error::NonFinite(_))
        ));
        assert!(matches!(t.grid_slice(0.0, 1e9), Err(Error::OutOfBounds(_))));
    }
}
