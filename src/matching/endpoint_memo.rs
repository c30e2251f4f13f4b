//! The octree map's per-endpoint memo (`super::octree_map`): where each endpoint's four
//! z-blended cells were last read, the cells, and the column reads behind them, so that a
//! Gauss–Newton step that leaves an endpoint between the same cells reuses them, and a memo
//! miss takes over the columns it shares with earlier reads (docs/performance.md §4.1).
//!
//! Entry points: [`EndpointMemo`], [`Place`], [`ColumnReads`].

/// Where an endpoint's four blended cells were last read: the level, the lower-left cell and the
/// height's bits. A sample at the same place reuses the cells (the values are the same).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Place {
    pub(super) level: usize,
    pub(super) ix: i64,
    pub(super) iy: i64,
    pub(super) z_bits: u64,
}

/// A [`Place`] no sample has (no level is this coarse).
const NO_PLACE: Place = Place {
    level: usize::MAX,
    ix: 0,
    iy: 0,
    z_bits: 0,
};

/// The slice reads of one endpoint's four columns before blending (below, above per column,
/// NaN = unknown or beyond the tree) and the slices' z keys: a later sample between the same
/// slices takes over every column it shares with them, blending it at its own height.
#[derive(Debug, Clone, Copy)]
pub(super) struct ColumnReads {
    pub(super) slice_keys: Option<(Option<u16>, Option<u16>)>,
    pub(super) columns: [[f64; 2]; 4],
}

/// The per-endpoint memo, one entry per endpoint in three arrays, so that the check every
/// sample makes reads only the places: where each endpoint's cells were read, the cells, and
/// the column reads behind them.
#[derive(Debug, Clone, Default)]
pub(super) struct EndpointMemo {
    pub(super) places: Vec<Place>,
    pub(super) cells: Vec<[f64; 4]>,
    pub(super) reads: Vec<ColumnReads>,
}

impl EndpointMemo {
    /// Makes room for endpoint `index` (new entries have no place).
    pub(super) fn reserve_for(&mut self, index: usize) {
        if self.places.len() <= index {
            let n = index + 1;
            self.places.resize(n, NO_PLACE);
            self.cells.resize(n, [f64::NAN; 4]);
            let none = ColumnReads {
                slice_keys: None,
                columns: [[f64::NAN; 2]; 4],
            };
            self.reads.resize(n, none);
        }
    }

    /// Copies into `columns` (bilinear order around `place`) those of the columns in `missing`
    /// (a bit mask) that endpoint `j`'s column reads share with `place`, if `j`'s were read on
    /// the same level between the same slices; returns the mask of the columns still missing.
    #[inline]
    pub(super) fn take_shared_columns(
        &self,
        j: usize,
        place: Place,
        slice_keys: Option<(Option<u16>, Option<u16>)>,
        columns: &mut [[f64; 2]; 4],
        mut missing: u8,
    ) -> u8 {
        let (from, reads) = (self.places[j], &self.reads[j]);
        if from.level != place.level || reads.slice_keys != slice_keys {
            return missing;
        }
        let (dx, dy) = (place.ix - from.ix, place.iy - from.iy);
        if dx.abs() > 1 || dy.abs() > 1 {
            return missing;
        }
        for (k, column) in columns.iter_mut().enumerate() {
            let (cx, cy) = corner(dx, dy, k);
            if missing & (1 << k) != 0 && (0..2).contains(&cx) && (0..2).contains(&cy) {
                *column = reads.columns[(cx + 2 * cy) as usize];
                missing &= !(1 << k);
            }
        }
        missing
    }
}

/// Corner `k` (bilinear order: 0 = (0, 0), 1 = (1, 0), 2 = (0, 1), 3 = (1, 1)) of the four
/// cells whose lower-left is `(ix, iy)`.
#[inline]
fn corner(ix: i64, iy: i64, k: usize) -> (i64, i64) {
    (ix + (k & 1) as i64, iy + (k >> 1) as i64)
}
