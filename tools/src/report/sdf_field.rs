//! A horizontal slice of a signed-distance map as a plain grid of distances (docs/design.md
//! §18.4–§18.5), the input of the SDF pictures: the finest level of a 2D grid, or the layer of a
//! 3D volume that holds a height, cropped to its known cells; and the zero crossing through the
//! cell centres (marching squares on the bilinear interpolant of §18.4).
//!
//! Entry points: [`DistanceField::from_sdf`], [`DistanceField::zero_crossing`].

use octoslam::slam::SdfMapRef;
use octoslam::{Error, Result};

/// Most cells per side of a field (a crop wider than this is refused).
pub const MAX_FIELD_SIDE: usize = 4096;

/// Distances on a regular grid of cells, `None` where unknown.
#[derive(Debug, Clone, PartialEq)]
pub struct DistanceField {
    /// Lower-left corner of cell (0, 0) (m, map frame).
    pub origin: (f64, f64),
    /// Cell edge (m).
    pub cell: f64,
    /// Cells along x and y.
    pub size: (usize, usize),
    /// Distances (m), row by row, x fastest.
    pub values: Vec<Option<f64>>,
    /// The level's truncation τ (m): the colour scale's end.
    pub truncation: f64,
}

/// The smallest box `(min, max)` (inclusive lattice indices) holding every index.
fn bounds(indices: impl Iterator<Item = [i64; 2]>) -> Option<([i64; 2], [i64; 2])> {
    indices.fold(None, |b, [i, j]| {
        let (lo, hi) = b.unwrap_or(([i, j], [i, j]));
        Some(([lo[0].min(i), lo[1].min(j)], [hi[0].max(i), hi[1].max(j)]))
    })
}

impl DistanceField {
    /// The finest level of `map` cropped to its known cells (one unknown cell of margin): a
    /// 2D grid as it is, a 3D volume's layer of cells that holds height `z` (m).
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] for a map (or layer) without a known cell, a non-finite `z`
    /// or a crop wider than [`MAX_FIELD_SIDE`].
    pub fn from_sdf(map: SdfMapRef<'_>, z: f64) -> Result<DistanceField> {
        if !z.is_finite() {
            return Err(Error::invalid(format!("sdf slice at height {z}")));
        }
        let mut known: Vec<([i64; 2], f64)> = Vec::new();
        let (cell, truncation) = match map {
            SdfMapRef::TwoD(m) => {
                let level = m.level(0).ok_or_else(|| Error::invalid("sdf: no level"))?;
                let (origin, size) = level.extent();
                for (n, c) in level.cells().iter().enumerate() {
                    let index = [
                        origin[0] + (n % size[0]) as i64,
                        origin[1] + (n / size[0]) as i64,
                    ];
                    if c.is_known() {
                        known.push((index, c.distance));
                    }
                }
                (level.params().resolution, level.params().truncation())
            }
            SdfMapRef::ThreeD(m) => {
                let level = m.level(0).ok_or_else(|| Error::invalid("sdf: no level"))?;
                let s = level.params().resolution;
                let k = (z / s).floor() as i64;
                known.extend(
                    level
                        .known_voxels()
                        .filter(|(i, _)| i[2] == k)
                        .map(|(i, c)| ([i[0], i[1]], c.distance)),
                );
                (s, level.params().truncation())
            }
        };
        Self::from_cells(&known, cell, truncation)
    }

    fn from_cells(known: &[([i64; 2], f64)], cell: f64, truncation: f64) -> Result<Self> {
        let (lo, hi) = bounds(known.iter().map(|k| k.0))
            .ok_or_else(|| Error::invalid("sdf slice: no known cell"))?;
        let (lo, hi) = ([lo[0] - 1, lo[1] - 1], [hi[0] + 1, hi[1] + 1]);
        let side = |a: usize| (hi[a] - lo[a] + 1) as usize;
        let size = (side(0), side(1));
        if size.0 > MAX_FIELD_SIDE || size.1 > MAX_FIELD_SIDE {
            return Err(Error::invalid(format!(
                "sdf slice: {} × {} cells (at most {MAX_FIELD_SIDE} per side)",
                size.0, size.1
            )));
        }
        let mut values = vec![None; size.0 * size.1];
        for ([i, j], d) in known {
            values[(j - lo[1]) as usize * size.0 + (i - lo[0]) as usize] = Some(*d);
        }
        Ok(DistanceField {
            origin: (lo[0] as f64 * cell, lo[1] as f64 * cell),
            cell,
            size,
            values,
            truncation,
        })
    }

    /// The distance of cell (i, j), `None` outside or unknown.
    pub fn get(&self, i: usize, j: usize) -> Option<f64> {
        (i < self.size.0 && j < self.size.1)
            .then(|| self.values[j * self.size.0 + i])
            .flatten()
    }

    /// The centre of cell (i, j) (m).
    pub fn centre(&self, i: usize, j: usize) -> (f64, f64) {
        (
            self.origin.0 + (i as f64 + 0.5) * self.cell,
            self.origin.1 + (j as f64 + 0.5) * self.cell,
        )
    }

    /// Known cells.
    pub fn known(&self) -> usize {
        self.values.iter().filter(|v| v.is_some()).count()
    }

    /// The zero crossing as segments (m): in every square of four known cell centres, the
    /// points where the distance changes sign along its edges, joined in pairs.
    pub fn zero_crossing(&self) -> Vec<[(f64, f64); 2]> {
        let mut out = Vec::new();
        for j in 0..self.size.1.saturating_sub(1) {
            for i in 0..self.size.0.saturating_sub(1) {
                out.extend(self.square_crossing(i, j));
            }
        }
        out
    }

    fn square_crossing(&self, i: usize, j: usize) -> Vec<[(f64, f64); 2]> {
        let corners = [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)];
        let Some(d): Option<Vec<f64>> = corners.iter().map(|&(a, b)| self.get(a, b)).collect()
        else {
            return Vec::new();
        };
        let mut points = Vec::new();
        for e in 0..4 {
            let (a, b) = (e, (e + 1) % 4);
            if (d[a] < 0.0) != (d[b] < 0.0) {
                let f = d[a] / (d[a] - d[b]);
                let (pa, pb) = (
                    self.centre(corners[a].0, corners[a].1),
                    self.centre(corners[b].0, corners[b].1),
                );
                points.push((pa.0 + f * (pb.0 - pa.0), pa.1 + f * (pb.1 - pa.1)));
            }
        }
        points.chunks_exact(2).map(|p| [p[0], p[1]]).collect()
    }
}
