//! The cells a straight segment passes through, in order (Amanatides–Woo traversal on the
//! lattice of docs/design.md §5.1 in N dimensions: cell i covers [i·s, (i+1)·s) per axis).
//!
//! Entry point: [`for_each_cell`].

use crate::math::floor_i64;

/// Largest |coordinate / s| accepted, so that cell indices and their neighbours fit in i64 and
/// the traversal's arithmetic stays exact enough.
pub const MAX_CELL_INDEX: f64 = (1u64 << 40) as f64;

/// Calls `visit` with every cell of spacing `s` that the segment `start → end` touches, from
/// the one holding `start` to the one holding `end`, at most `max_cells` of them. Returns the
/// number visited, or `None` (nothing visited) for a non-finite or absurdly far point, or a bad
/// spacing.
pub fn for_each_cell<const N: usize>(
    start: [f64; N],
    end: [f64; N],
    s: f64,
    max_cells: usize,
    mut visit: impl FnMut([i64; N]),
) -> Option<usize> {
    if !(s.is_finite() && s > 0.0) {
        return None;
    }
    let inside = |p: &[f64; N]| p.iter().all(|v| (v / s).abs() < MAX_CELL_INDEX);
    if !inside(&start) || !inside(&end) {
        return None; // also NaN
    }
    let mut cell = start.map(|v| floor_i64(v / s));
    let last = end.map(|v| floor_i64(v / s));
    let mut step = [0i64; N];
    let mut t_max = [f64::INFINITY; N];
    let mut t_delta = [f64::INFINITY; N];
    for a in 0..N {
        let d = end[a] - start[a];
        if d > 0.0 {
            step[a] = 1;
            t_max[a] = ((cell[a] + 1) as f64 * s - start[a]) / d;
            t_delta[a] = s / d;
        } else if d < 0.0 {
            step[a] = -1;
            t_max[a] = (cell[a] as f64 * s - start[a]) / d;
            t_delta[a] = -s / d;
        }
    }
    // Each step moves one index by one towards `last`: the traversal ends after the L1 distance.
    let total: i64 = (0..N).map(|a| (last[a] - cell[a]).abs()).sum();
    let count = (total as usize + 1).min(max_cells);
    for k in 0..count {
        visit(cell);
        if k + 1 == count {
            break;
        }
        // The axis whose boundary comes first, among those that still have cells to go.
        let mut axis = usize::MAX;
        for a in 0..N {
            if cell[a] != last[a] && (axis == usize::MAX || t_max[a] < t_max[axis]) {
                axis = a;
            }
        }
        if axis == usize::MAX {
            break;
        }
        cell[axis] += step[axis];
        t_max[axis] += t_delta[axis];
    }
    Some(count)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cells<const N: usize>(a: [f64; N], b: [f64; N], s: f64) -> Vec<[i64; N]> {
        let mut v = Vec::new();
        for_each_cell(a, b, s, usize::MAX, |c| v.push(c)).unwrap();
        v
    }

    #[test]
    fn walks_a_connected_path_from_start_to_end() {
        let path = cells([0.01, 0.02, 0.03], [1.23, -0.71, 0.4], 0.1);
        assert_eq!(path[0], [0, 0, 0]);
        assert_eq!(*path.last().unwrap(), [12, -8, 4]);
        for w in path.windows(2) {
            let diff: i64 = (0..3).map(|a| (w[1][a] - w[0][a]).abs()).sum();
            assert_eq!(diff, 1, "{:?}", w);
        }
        assert_eq!(path.len(), 1 + 12 + 8 + 4);
    }

    #[test]
    fn every_sampled_point_of_the_segment_is_in_a_visited_cell() {
        let (a, b, s) = ([-0.37, 2.11], [3.9, -1.05], 0.05);
        let path = cells(a, b, s);
        // Interior points: the ends themselves may round into a neighbouring cell here.
        for i in 1..10_000 {
            let t = i as f64 / 10_000.0;
            let p = [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])];
            let c = [(p[0] / s).floor() as i64, (p[1] / s).floor() as i64];
            assert!(path.contains(&c), "{p:?}");
        }
    }

    #[test]
    fn degenerate_and_bad_segments() {
        assert_eq!(cells([0.5], [0.5], 1.0), vec![[0]]);
        assert_eq!(cells([-0.5, 0.2], [-0.5, 0.2], 1.0), vec![[-1, 0]]);
        assert_eq!(for_each_cell([0.0], [f64::NAN], 1.0, 10, |_| ()), None);
        assert_eq!(for_each_cell([0.0], [1e300], 1.0, 10, |_| ()), None);
        assert_eq!(for_each_cell([0.0], [1.0], 0.0, 10, |_| ()), None);
        assert_eq!(for_each_cell([0.0], [100.0], 1.0, 5, |_| ()), Some(5));
    }
}
