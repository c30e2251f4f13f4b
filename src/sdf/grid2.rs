//! The 2D signed-distance map: one dense array of cells over a rectangle of the map's xy plane
//! that grows (doubling, up to a bound) when a scan reaches past it (docs/design.md §18.5).
//!
//! Entry points: [`SdfGrid2`] ([`SdfGrid2::new`], [`SdfGrid2::fuse_scan`],
//! [`SdfGrid2::sample`], [`SdfGrid2::cell`]).

use super::beam::{band_reach, fuse_beam, BeamOutcome, CellStore};
use super::config::LevelParams;
use super::interp::{bilinear_distance, SdfSample};
use super::voxel::SdfVoxel;
use crate::math::floor_i64;
use crate::math::Vec2;
use crate::{Error, Result};

/// A dense 2D grid of [`SdfVoxel`]s: cell (ix, iy) covers [ix·s, (ix+1)·s) × [iy·s, (iy+1)·s).
#[derive(Debug, Clone, PartialEq)]
pub struct SdfGrid2 {
    params: LevelParams,
    /// Lattice index of the stored cell (0, 0).
    origin: [i64; 2],
    size: [usize; 2],
    max_size: usize,
    cells: Vec<SdfVoxel>,
}

impl SdfGrid2 {
    /// An unknown grid of `size × size` cells centred on the map origin, allowed to grow to
    /// `max_size` cells per side.
    ///
    /// # Errors
    /// [`Error::Config`] for bad parameters or sizes; [`Error::InvalidArgument`] if the cells
    /// cannot be allocated.
    pub fn new(params: LevelParams, size: usize, max_size: usize) -> Result<Self> {
        params.validate()?;
        if size < 2 || max_size < size {
            return Err(Error::Config(format!(
                "sdf: grid size {size} must be >= 2 and <= max {max_size}"
            )));
        }
        let half = (size / 2) as i64;
        Self::from_cells(params, [-half, -half], [size, size], max_size, None)
    }

    /// A grid from its parts (the file reader's way in); `cells` row-major (x fastest), or all
    /// unknown when `None`.
    ///
    /// # Errors
    /// As [`SdfGrid2::new`], and [`Error::Format`] if `cells` has the wrong length.
    pub fn from_cells(
        params: LevelParams,
        origin: [i64; 2],
        size: [usize; 2],
        max_size: usize,
        cells: Option<Vec<SdfVoxel>>,
    ) -> Result<Self> {
        params.validate()?;
        let n = size[0]
            .checked_mul(size[1])
            .ok_or_else(|| Error::invalid("sdf: grid too large"))?;
        let cells = match cells {
            Some(c) if c.len() == n => c,
            Some(c) => return Err(Error::format(format!("sdf: {} cells, need {n}", c.len()))),
            None => unknown_cells(n)?,
        };
        Ok(Self {
            params,
            origin,
            size,
            max_size: max_size.max(size[0]).max(size[1]),
            cells,
        })
    }

    /// The level's parameters.
    pub fn params(&self) -> &LevelParams {
        &self.params
    }

    /// Lattice index of the first stored cell and the stored size (cells per axis).
    pub fn extent(&self) -> ([i64; 2], [usize; 2]) {
        (self.origin, self.size)
    }

    /// Upper bound on cells per side when growing.
    pub fn max_size(&self) -> usize {
        self.max_size
    }

    /// All stored cells, row-major (x fastest).
    pub fn cells(&self) -> &[SdfVoxel] {
        &self.cells
    }

    fn offset(&self, index: [i64; 2]) -> Option<usize> {
        let x = usize::try_from(index[0].checked_sub(self.origin[0])?).ok()?;
        let y = usize::try_from(index[1].checked_sub(self.origin[1])?).ok()?;
        (x < self.size[0] && y < self.size[1]).then(|| y * self.size[0] + x)
    }

    /// The cell at lattice index `index`; unknown outside the stored rectangle.
    pub fn cell(&self, index: [i64; 2]) -> SdfVoxel {
        self.offset(index)
            .map_or(SdfVoxel::UNKNOWN, |i| self.cells[i])
    }

    /// Distance and gradient at (x, y) (eqs. (9)–(12) on distances); `None` where unknown.
    pub fn sample(&self, x: f64, y: f64) -> Option<SdfSample> {
        bilinear_distance(x, y, self.params.resolution, |i, j| {
            let c = self.cell([i, j]);
            (c.distance, c.weight)
        })
    }

    /// Fuses the beams `origin → endpoints[i]` (map frame; `normals[i]` unit or `None`). The
    /// caller checks that everything is finite ([`super::SdfPyramid`] does).
    pub fn fuse_scan(
        &mut self,
        origin: &Vec2,
        endpoints: &[Vec2],
        normals: &[Option<Vec2>],
    ) -> BeamOutcome {
        self.grow_to(origin, endpoints);
        let mut total = BeamOutcome::default();
        let params = self.params;
        for (i, p) in endpoints.iter().enumerate() {
            let n = normals.get(i).copied().flatten().map(|n| [n.x, n.y]);
            let out = fuse_beam(
                self,
                &params,
                &[origin.x, origin.y],
                &[p.x, p.y],
                n.as_ref(),
            );
            total.cells_updated += out.cells_updated;
            total.cells_outside += out.cells_outside;
        }
        total
    }

    /// Grows the grid (doubling per axis, up to `max_size`) to hold every beam's band.
    fn grow_to(&mut self, origin: &Vec2, endpoints: &[Vec2]) {
        let s = self.params.resolution;
        let reach = band_reach(&self.params, 0.0, self.params.min_normal_cosine).1;
        let (mut lo, mut hi) = (*origin, *origin);
        for p in endpoints {
            lo = lo.inf(&(p - Vec2::repeat(reach)));
            hi = hi.sup(&(p + Vec2::repeat(reach)));
        }
        let limit = super::dda::MAX_CELL_INDEX;
        if !(lo.amax() / s < limit && hi.amax() / s < limit) {
            return;
        }
        let want_lo = [floor_i64(lo.x / s), floor_i64(lo.y / s)];
        let want_hi = [floor_i64(hi.x / s), floor_i64(hi.y / s)];
        let (mut origin, mut size) = (self.origin, self.size);
        for a in 0..2 {
            loop {
                let short_lo = want_lo[a] < origin[a];
                let short_hi = want_hi[a] >= origin[a] + size[a] as i64;
                if !(short_lo || short_hi) || size[a] >= self.max_size {
                    break;
                }
                let add = size[a].min(self.max_size - size[a]);
                // Grow towards the side that is short (half each way when both are).
                let below = match (short_lo, short_hi) {
                    (true, true) => add / 2,
                    (true, false) => add,
                    _ => 0,
                };
                origin[a] -= below as i64;
                size[a] += add;
            }
        }
        if (origin, size) != (self.origin, self.size) {
            self.resize(origin, size);
        }
    }

    fn resize(&mut self, origin: [i64; 2], size: [usize; 2]) {
        let Ok(mut cells) = unknown_cells(size[0] * size[1]) else {
            return; // out of memory: the grid keeps its extent, beams past it are dropped
        };
        let dx = (self.origin[0] - origin[0]) as usize;
        let dy = (self.origin[1] - origin[1]) as usize;
        for (y, row) in self.cells.chunks(self.size[0]).enumerate() {
            let at = (y + dy) * size[0] + dx;
            cells[at..at + row.len()].copy_from_slice(row);
        }
        (self.origin, self.size, self.cells) = (origin, size, cells);
    }
}

impl CellStore<2> for SdfGrid2 {
    fn cell_mut(&mut self, index: [i64; 2]) -> Option<&mut SdfVoxel> {
        let i = self.offset(index)?;
        Some(&mut self.cells[i])
    }
}

/// `n` unknown cells, without aborting on a failed allocation.
pub(crate) fn unknown_cells(n: usize) -> Result<Vec<SdfVoxel>> {
    let mut v = Vec::new();
    v.try_reserve_exact(n)
        .map_err(|_| Error::invalid(format!("sdf: cannot allocate {n} cells")))?;
    v.resize(n, SdfVoxel::UNKNOWN);
    Ok(v)
}
