//! Matching two trajectories by stamp, the way the TUM RGB-D benchmark's `associate.py` does:
//! every pair closer than `max_diff` in time is a candidate, candidates are taken closest first
//! (ties: lower index of the first trajectory, then of the second), and each pose is used at
//! most once. Matches come out in the order of the first trajectory.
//!
//! The candidates are never listed (with many equal stamps they are quadratic in number): on
//! the merged, sorted stamps the closest remaining candidate always joins two neighbouring
//! groups of equal stamps, one of each trajectory, so a heap of neighbouring groups yields the
//! same sequence in O(n log n) time and O(n) memory. Differences are compared exactly (the
//! rounding error of the subtraction breaks ties between different stamps); they are equal to
//! the rounded ones whenever the two stamps are within a factor of two of each other.
//!
//! Entry points: [`associate`] (stamps → index pairs), [`associate_poses`] (→ [`Matched`]).

use crate::io::StampedPose;
use octoslam::math::Iso3;
use octoslam::{Error, Result};
use std::cmp::{Ordering, Reverse};
use std::collections::BinaryHeap;

/// `associate.py`'s default maximum stamp difference (s).
pub const DEFAULT_MAX_DIFF_S: f64 = 0.02;

/// One estimated pose and the reference pose matched to it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Matched {
    /// The estimate's stamp (s).
    pub stamp: f64,
    /// Estimated `map_from_base`.
    pub estimate: Iso3,
    /// Reference (ground-truth) `map_from_base`.
    pub reference: Iso3,
}

/// Index pairs `(i, j)` with `|first[i] − (second[j] + offset)| < max_diff`, chosen closest first,
/// each index at most once, sorted by `first[i]` (stamps in s; inputs need not be sorted).
///
/// # Errors
/// [`Error::InvalidArgument`] if `max_diff` is not positive and finite or `offset` is not
/// finite; [`Error::NonFinite`] for a NaN or infinite stamp.
pub fn associate(
    first: &[f64],
    second: &[f64],
    max_diff: f64,
    offset: f64,
) -> Result<Vec<(usize, usize)>> {
    if !(max_diff.is_finite() && max_diff > 0.0 && offset.is_finite()) {
        return Err(Error::invalid(format!(
            "association needs a finite max_diff > 0 and a finite offset, got {max_diff}, {offset}"
        )));
    }
    if first.iter().chain(second).any(|t| !t.is_finite()) {
        return Err(Error::NonFinite("trajectory stamp".into()));
    }
    let shifted: Vec<f64> = second.iter().map(|&b| b + offset).collect();
    let mut groups = Groups::new(first, &shifted);
    let mut pairs = groups.match_equal(max_diff);
    pairs.extend(groups.match_neighbours(max_diff));
    pairs.sort_by(|x, y| first[x.0].total_cmp(&first[y.0]).then(x.0.cmp(&y.0)));
    Ok(pairs)
}

/// `associate.py`'s candidate test of stamps `a` (first) and `b` (second, shifted).
fn candidate(a: f64, b: f64, max_diff: f64) -> bool {
    b > a - max_diff && b < a + max_diff && (a - b).abs() < max_diff
}

/// `hi − lo` (hi ≥ lo) exactly, as the rounded difference and its rounding error (TwoSum).
fn exact_gap(lo: f64, hi: f64) -> (f64, f64) {
    let s = hi - lo;
    let v = s - hi;
    let e = (hi - (s - v)) + (-lo - v);
    (s, e)
}

/// The stamps of one value: the unused indices of either trajectory, ascending.
#[derive(Debug)]
struct Group {
    value: f64,
    first: Vec<usize>,
    second: Vec<usize>,
    /// Next unused position in `first` / `second`.
    next: (usize, usize),
    /// Neighbouring live groups in value order.
    prev: Option<usize>,
    succ: Option<usize>,
    /// Bumped whenever the group's lowest unused indices change (stales heap entries).
    version: u32,
}

impl Group {
    fn head(&self) -> (Option<usize>, Option<usize>) {
        (
            self.first.get(self.next.0).copied(),
            self.second.get(self.next.1).copied(),
        )
    }
}

/// A heap entry: the gap between two neighbouring groups, their lowest indices, and the groups
/// with the versions the entry was made at.
type Entry = Reverse<(Gap, usize, usize, (usize, u32), (usize, u32))>;

/// An exact difference, ordered by total order on its two parts.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Gap(f64, f64);

impl Eq for Gap {}
impl PartialOrd for Gap {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Gap {
    fn cmp(&self, o: &Self) -> Ordering {
        self.0.total_cmp(&o.0).then(self.1.total_cmp(&o.1))
    }
}

/// The merged stamps of both trajectories as groups of equal value in ascending order.
struct Groups<'a> {
    first: &'a [f64],
    groups: Vec<Group>,
}

impl<'a> Groups<'a> {
    fn new(first: &'a [f64], second: &[f64]) -> Self {
        let mut all: Vec<(f64, bool, usize)> = Vec::with_capacity(first.len() + second.len());
        all.extend(first.iter().enumerate().map(|(i, &t)| (t, false, i)));
        all.extend(second.iter().enumerate().map(|(j, &t)| (t, true, j)));
        all.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)).then(x.2.cmp(&y.2)));
        let mut groups: Vec<Group> = Vec::new();
        for (value, is_second, index) in all {
            if groups.last().map_or(true, |g| g.value != value) {
                let n = groups.len();
                groups.push(Group {
                    value,
                    first: Vec::new(),
                    second: Vec::new(),
                    next: (0, 0),
                    prev: n.checked_sub(1),
                    succ: None,
                    version: 0,
                });
                if n > 0 {
                    groups[n - 1].succ = Some(n);
                }
            }
            let g = groups.last_mut().expect("pushed above");
            if is_second {
                g.second.push(index);
            } else {
                g.first.push(index);
            }
        }
        Groups { first, groups }
    }

    /// Pairs of equal stamps (difference 0, taken first): within a group, the lowest index of
    /// the first trajectory with the lowest of the second, and so on.
    fn match_equal(&mut self, max_diff: f64) -> Vec<(usize, usize)> {
        let mut pairs = Vec::new();
        for g in &mut self.groups {
            if !candidate(g.value, g.value, max_diff) {
                // max_diff is below the stamps' resolution here: no pair with them is close.
                g.next = (g.first.len(), g.second.len());
                continue;
            }
            let n = g.first.len().min(g.second.len());
            pairs.extend(
                g.first[..n]
                    .iter()
                    .copied()
                    .zip(g.second[..n].iter().copied()),
            );
            g.next = (n, n);
        }
        pairs
    }

    fn is_empty(&self, g: usize) -> bool {
        self.groups[g].head() == (None, None)
    }

    fn unlink(&mut self, g: usize) {
        let (p, s) = (self.groups[g].prev, self.groups[g].succ);
        if let Some(p) = p {
            self.groups[p].succ = s;
        }
        if let Some(s) = s {
            self.groups[s].prev = p;
        }
    }

    /// The heap entry of neighbouring groups `lo` < `hi` when one holds stamps of the first
    /// trajectory, the other of the second, and they are candidates.
    fn entry(&self, lo: usize, hi: usize, max_diff: f64) -> Option<Entry> {
        let (l, h) = (&self.groups[lo], &self.groups[hi]);
        let (i, j, a, b) = match (l.head(), h.head()) {
            ((Some(i), None), (None, Some(j))) => (i, j, l.value, h.value),
            ((None, Some(j)), (Some(i), None)) => (i, j, h.value, l.value),
            _ => return None,
        };
        debug_assert_eq!(a, self.first[i]);
        if !candidate(a, b, max_diff) {
            return None;
        }
        let (s, e) = exact_gap(l.value, h.value);
        Some(Reverse((Gap(s, e), i, j, (lo, l.version), (hi, h.version))))
    }

    /// Pairs across groups, closest first: pops the closest neighbouring pair, uses the lowest
    /// index of each side, and pushes the neighbours that change.
    fn match_neighbours(&mut self, max_diff: f64) -> Vec<(usize, usize)> {
        for g in 0..self.groups.len() {
            if self.is_empty(g) {
                self.unlink(g);
            }
        }
        let mut heap: BinaryHeap<Entry> = BinaryHeap::new();
        for g in (0..self.groups.len()).filter(|&g| !self.is_empty(g)) {
            if let Some(e) = self.groups[g].succ.and_then(|s| self.entry(g, s, max_diff)) {
                heap.push(e);
            }
        }
        let mut pairs = Vec::new();
        while let Some(Reverse((_, i, j, (lo, vl), (hi, vh)))) = heap.pop() {
            if self.groups[lo].version != vl || self.groups[hi].version != vh {
                continue;
            }
            pairs.push((i, j));
            let (left, right) = (self.groups[lo].prev, self.groups[hi].succ);
            let mut chain: Vec<usize> = left.into_iter().collect();
            for g in [lo, hi] {
                let grp = &mut self.groups[g];
                if grp.head().0 == Some(i) {
                    grp.next.0 += 1;
                } else {
                    grp.next.1 += 1;
                }
                grp.version += 1;
                if self.is_empty(g) {
                    self.unlink(g);
                } else {
                    chain.push(g);
                }
            }
            chain.extend(right);
            for w in chain.windows(2) {
                heap.extend(self.entry(w[0], w[1], max_diff));
            }
        }
        pairs
    }
}
/// [`associate`] on two trajectories (offset 0), returning the matched poses.
///
/// # Errors
/// As [`associate`]; also [`Error::InvalidArgument`] when no pose could be matched.
pub fn associate_poses(
    estimate: &[StampedPose],
    reference: &[StampedPose],
    max_diff: f64,
) -> Result<Vec<Matched>> {
    let a: Vec<f64> = estimate.iter().map(|p| p.stamp).collect();
    let b: Vec<f64> = reference.iter().map(|p| p.stamp).collect();
    let pairs = associate(&a, &b, max_diff, 0.0)?;
    if pairs.is_empty() {
        return Err(Error::invalid(format!(
            "no estimated pose ({} poses) lies within {max_diff} s of a reference pose ({} poses)",
            estimate.len(),
            reference.len()
        )));
    }
    Ok(pairs
        .into_iter()
        .map(|(i, j)| Matched {
            stamp: estimate[i].stamp,
            estimate: estimate[i].pose,
            reference: reference[j].pose,
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use octoslam::math::iso3_from_xyz_rpy;

    #[test]
    fn closest_first_each_once() {
        // 1.00 could take 1.005 or 1.012; 1.01 is closer to 1.012 (0.002) and takes it first,
        // so 1.00 keeps 1.005 (0.005). 3.0 has no partner within 0.02.
        let a = [1.00, 1.01, 2.0, 3.0];
        let b = [1.012, 1.005, 2.019, 3.03];
        let pairs = associate(&a, &b, 0.02, 0.0).unwrap();
        assert_eq!(pairs, vec![(0, 1), (1, 0), (2, 2)]);
    }

    #[test]
    fn one_reference_for_two_estimates_goes_to_the_closer() {
        let pairs = associate(&[0.0, 0.015], &[0.01], 0.02, 0.0).unwrap();
        assert_eq!(pairs, vec![(1, 0)]);
    }

    #[test]
    fn offset_and_strict_bound() {
        let pairs = associate(&[10.0, 11.0], &[0.0, 1.0], 0.02, 10.0).unwrap();
        assert_eq!(pairs, vec![(0, 0), (1, 1)]);
        assert!(associate(&[0.0], &[0.02], 0.02, 0.0).unwrap().is_empty());
        assert!(associate(&[0.0], &[0.0], 0.0, 0.0).is_err());
        assert!(associate(&[f64::NAN], &[0.0], 0.02, 0.0).is_err());
    }

    /// `associate.py`'s algorithm as written: every candidate listed, sorted, taken greedily.
    fn listed(first: &[f64], second: &[f64], max_diff: f64, offset: f64) -> Vec<(usize, usize)> {
        let mut candidates = Vec::new();
        for (i, &a) in first.iter().enumerate() {
            for (j, &b) in second.iter().enumerate() {
                let b = b + offset;
                if candidate(a, b, max_diff) {
                    candidates.push(((a - b).abs(), i, j));
                }
            }
        }
        candidates.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)).then(x.2.cmp(&y.2)));
        let (mut used_a, mut used_b) = (vec![false; first.len()], vec![false; second.len()]);
        let mut pairs = Vec::new();
        for (_, i, j) in candidates {
            if !used_a[i] && !used_b[j] {
                (used_a[i], used_b[j]) = (true, true);
                pairs.push((i, j));
            }
        }
        pairs.sort_by(|x, y| first[x.0].total_cmp(&first[y.0]).then(x.0.cmp(&y.0)));
        pairs
    }

    #[test]
    fn same_pairs_as_the_listed_candidates() {
        let mut state = 12345u64;
        let mut next = |n: u64| {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 33) % n
        };
        for round in 0..400 {
            // Stamps on a coarse grid (many ties, equal stamps) or a fine one (few ties).
            let step = if round % 2 == 0 { 0.005 } else { 0.0001 };
            let (na, nb) = (1 + next(40) as usize, 1 + next(40) as usize);
            let a: Vec<f64> = (0..na).map(|_| 100.0 + step * next(60) as f64).collect();
            let b: Vec<f64> = (0..nb).map(|_| 100.0 + step * next(60) as f64).collect();
            let offset = [0.0, 0.003, -0.01][round % 3];
            let max_diff = [0.02, 0.0051, 0.5][round % 3];
            assert_eq!(
                associate(&a, &b, max_diff, offset).unwrap(),
                listed(&a, &b, max_diff, offset),
                "{a:?} {b:?} {max_diff} {offset}"
            );
        }
    }

    #[test]
    fn many_equal_stamps_are_linear() {
        let n = 200_000;
        let a = vec![5.0; n];
        let mut b = vec![5.0; n / 2];
        b.extend(vec![5.01; n / 2]);
        let started = std::time::Instant::now();
        let pairs = associate(&a, &b, 0.02, 0.0).unwrap();
        assert_eq!(pairs.len(), n);
        assert_eq!(&pairs[..2], &[(0, 0), (1, 1)]);
        assert_eq!(pairs[n / 2], (n / 2, n / 2));
        assert!(
            started.elapsed().as_secs_f64() < 5.0,
            "{:?}",
            started.elapsed()
        );
    }

    #[test]
    fn poses_are_carried_and_empty_is_an_error() {
        let p = |t: f64, x: f64| StampedPose::new(t, iso3_from_xyz_rpy(x, 0.0, 0.0, 0.0, 0.0, 0.0));
        let est = [p(0.0, 1.0), p(0.1, 2.0)];
        let gt = [p(0.101, 20.0), p(0.001, 10.0)];
        let m = associate_poses(&est, &gt, 0.02).unwrap();
        assert_eq!(m.len(), 2);
        assert_eq!((m[0].stamp, m[0].reference.translation.x), (0.0, 10.0));
        assert_eq!(
            (m[1].estimate.translation.x, m[1].reference.translation.x),
            (2.0, 20.0)
        );
        assert!(associate_poses(&est, &[p(5.0, 0.0)], 0.02).is_err());
    }
}
