//! Matching two trajectories by stamp, the way the TUM RGB-D benchmark's `associate.py` does:
//! every pair closer than `max_diff` in time is a candidate, candidates are taken closest first,
//! and each pose is used at most once. Matches come out in the order of the first trajectory.
//!
//! Entry points: [`associate`] (stamps → index pairs), [`associate_poses`] (→ [`Matched`]).

use crate::io::StampedPose;
use octoslam::math::Iso3;
use octoslam::{Error, Result};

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
    let mut order: Vec<usize> = (0..second.len()).collect();
    order.sort_by(|&a, &b| second[a].total_cmp(&second[b]));
    let shifted: Vec<f64> = order.iter().map(|&j| second[j] + offset).collect();
    let mut candidates = Vec::new();
    for (i, &a) in first.iter().enumerate() {
        let start = shifted.partition_point(|&b| b <= a - max_diff);
        for (k, &b) in shifted.iter().enumerate().skip(start) {
            if b >= a + max_diff {
                break;
            }
            let diff = (a - b).abs();
            if diff < max_diff {
                candidates.push((diff, i, order[k]));
            }
        }
    }
    candidates.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)).then(x.2.cmp(&y.2)));
    let (mut used_a, mut used_b) = (vec![false; first.len()], vec![false; second.len()]);
    let mut pairs = Vec::new();
    for (_, i, j) in candidates {
        if !used_a[i] && !used_b[j] {
            used_a[i] = true;
            used_b[j] = true;
            pairs.push((i, j));
        }
    }
    pairs.sort_by(|x, y| first[x.0].total_cmp(&first[y.0]).then(x.0.cmp(&y.0)));
    Ok(pairs)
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
