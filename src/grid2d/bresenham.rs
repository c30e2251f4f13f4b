//! Integer Bresenham line between two cells.
//!
//! Entry point: [`for_each_cell_before`].

/// Calls `visit(ix, iy)` for every cell on the Bresenham line from `start` (included) to `end`
/// (excluded), in order. Nothing is visited if `start == end`.
pub fn for_each_cell_before(start: (i64, i64), end: (i64, i64), mut visit: impl FnMut(i64, i64)) {
    let (dx, dy) = ((end.0 - start.0).abs(), -(end.1 - start.1).abs());
    let (sx, sy) = ((end.0 - start.0).signum(), (end.1 - start.1).signum());
    let (mut x, mut y) = start;
    let mut err = dx + dy;
    while (x, y) != end {
        visit(x, y);
        let e2 = 2 * err;
        if e2 >= dy {
            err += dy;
            x += sx;
        }
        if e2 <= dx {
            err += dx;
            y += sy;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cells(a: (i64, i64), b: (i64, i64)) -> Vec<(i64, i64)> {
        let mut v = Vec::new();
        for_each_cell_before(a, b, |x, y| v.push((x, y)));
        v
    }

    #[test]
    fn straight_and_diagonal_lines() {
        assert_eq!(cells((0, 0), (3, 0)), vec![(0, 0), (1, 0), (2, 0)]);
        assert_eq!(cells((0, 0), (0, -2)), vec![(0, 0), (0, -1)]);
        assert_eq!(cells((1, 1), (-2, -2)), vec![(1, 1), (0, 0), (-1, -1)]);
        assert!(cells((5, 5), (5, 5)).is_empty());
    }

    #[test]
    fn steep_line_is_connected_and_ends_next_to_the_end() {
        for end in [(3, 11), (-7, 2), (9, -4), (-5, -13)] {
            let v = cells((0, 0), end);
            let n = end.0.abs().max(end.1.abs()) as usize;
            assert_eq!(v.len(), n, "one cell per step of the major axis");
            for w in v.windows(2) {
                assert!((w[1].0 - w[0].0).abs() <= 1 && (w[1].1 - w[0].1).abs() <= 1);
            }
            let last = v[v.len() - 1];
            assert!((end.0 - last.0).abs() <= 1 && (end.1 - last.1).abs() <= 1);
        }
    }
}
