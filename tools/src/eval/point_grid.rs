//! A hash grid over a point set that answers "is any point within `r` of `q`?" exactly, for
//! radii up to the grid's cell size: the points are sorted by cell, each occupied cell maps to
//! its run, and a query looks at the 3 × 3 × 3 cells around `q`.
//!
//! Entry point: [`PointGrid`].

use octoslam::math::Vec3;
use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};

/// Cells per axis are packed into 21 bits each, offset so that negative cells fit.
const OFFSET: i64 = 1 << 20;

/// A multiplicative hasher for packed cell keys (the std hasher is several times slower here).
#[derive(Default)]
struct CellHasher(u64);

impl Hasher for CellHasher {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 = (self.0 ^ u64::from(b)).wrapping_mul(0x100_0000_01b3);
        }
    }
    fn write_u64(&mut self, v: u64) {
        self.0 = (v ^ (v >> 29)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    }
}

/// Points bucketed by cubic cells of edge `cell` (m).
pub struct PointGrid {
    cell: f64,
    points: Vec<Vec3>,
    runs: HashMap<u64, (u32, u32), BuildHasherDefault<CellHasher>>,
}

impl PointGrid {
    /// Buckets `points` into cells of edge `cell` (m, > 0).
    pub fn new(points: &[Vec3], cell: f64) -> PointGrid {
        let mut keyed: Vec<(u64, Vec3)> = points
            .iter()
            .filter(|p| p.iter().all(|v| v.is_finite()))
            .map(|p| (pack(cell_of(p, cell)), *p))
            .collect();
        keyed.sort_unstable_by_key(|(k, _)| *k);
        let mut runs = HashMap::default();
        let mut start = 0;
        for i in 1..=keyed.len() {
            if i == keyed.len() || keyed[i].0 != keyed[start].0 {
                runs.insert(keyed[start].0, (start as u32, i as u32));
                start = i;
            }
        }
        PointGrid {
            cell,
            points: keyed.into_iter().map(|(_, p)| p).collect(),
            runs,
        }
    }

    /// Number of points held.
    pub fn len(&self) -> usize {
        self.points.len()
    }

    /// Whether the grid holds no point.
    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }

    /// Whether some point lies within `radius` (m) of `q`; exact for `radius ≤ cell`.
    pub fn any_within(&self, q: &Vec3, radius: f64) -> bool {
        let c = cell_of(q, self.cell);
        let r2 = radius * radius;
        for dz in -1..=1 {
            for dy in -1..=1 {
                for dx in -1..=1 {
                    let key = pack([c[0] + dx, c[1] + dy, c[2] + dz]);
                    let Some(&(a, b)) = self.runs.get(&key) else {
                        continue;
                    };
                    let run = &self.points[a as usize..b as usize];
                    if run.iter().any(|p| (p - q).norm_squared() <= r2) {
                        return true;
                    }
                }
            }
        }
        false
    }
}

fn cell_of(p: &Vec3, cell: f64) -> [i64; 3] {
    [0, 1, 2].map(|k| (p[k] / cell).floor() as i64)
}

fn pack(c: [i64; 3]) -> u64 {
    let mask = (1u64 << 21) - 1;
    c.iter()
        .fold(0u64, |acc, &v| (acc << 21) | (((v + OFFSET) as u64) & mask))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matches_brute_force() {
        let points: Vec<Vec3> = (0..500)
            .map(|k| {
                let a = k as f64 * 0.37;
                Vec3::new(a.sin() * 3.0, (a * 1.3).cos() * 2.0 - 1.0, (a * 0.7).sin())
            })
            .collect();
        let grid = PointGrid::new(&points, 0.2);
        assert_eq!(grid.len(), 500);
        for k in 0..2000 {
            let a = k as f64 * 0.123;
            let q = Vec3::new(a.cos() * 3.1, (a * 0.9).sin() * 2.2 - 1.0, (a * 1.7).cos());
            for r in [0.05, 0.2] {
                let brute = points.iter().any(|p| (p - q).norm() <= r);
                assert_eq!(grid.any_within(&q, r), brute, "query {k}, r {r}");
            }
        }
        assert!(PointGrid::new(&[], 0.1).is_empty());
    }
}
