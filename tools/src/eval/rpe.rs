//! Relative pose error over a fixed travelled distance, evo's `evo_rpe --delta D --delta_unit m`
//! conventions: poses are picked where the path length accumulated since the previous pick first
//! reaches D (the first pick is the first pose at path ≥ D, as evo does), consecutive picks form
//! the pairs, and each pair's error is `E = (Q_i⁻¹ Q_j)⁻¹ (P_i⁻¹ P_j)` (Q reference, P estimate):
//! translation `‖t(E)‖` (m), rotation `∠E` (deg).
//!
//! Entry points: [`rpe`], [`RpeOptions`], [`RpeResult`].

use super::{ErrorStats, Matched};
use octoslam::{Error, Result};

/// Parameters of the RPE.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RpeOptions {
    /// Path distance between the two poses of a pair (m).
    pub delta_m: f64,
    /// Measure the path on the reference trajectory instead of the estimate (evo's
    /// `--pairs_from_reference`; evo's default is the estimate).
    pub pairs_from_reference: bool,
}

impl Default for RpeOptions {
    /// 1 m pairs on the estimate's path.
    fn default() -> Self {
        RpeOptions {
            delta_m: 1.0,
            pairs_from_reference: false,
        }
    }
}

/// The relative pose error.
#[derive(Debug, Clone, PartialEq)]
pub struct RpeResult {
    /// The index pairs into the matched poses.
    pub pairs: Vec<(usize, usize)>,
    /// Translation error statistics (m).
    pub translation: ErrorStats,
    /// Rotation error statistics (deg).
    pub rotation_deg: ErrorStats,
}

/// Indices where the accumulated path first reaches `delta` (evo's `filter_pairs_by_path`).
fn picks(positions: &[octoslam::math::Vec3], delta: f64) -> Vec<usize> {
    let mut ids = Vec::new();
    let mut path = 0.0;
    for i in 1..positions.len() {
        path += (positions[i] - positions[i - 1]).norm();
        if path >= delta {
            ids.push(i);
            path = 0.0;
        }
    }
    ids
}

/// The RPE of `matched` (in stamp order).
///
/// # Errors
/// [`Error::InvalidArgument`] if `delta_m` is not positive and finite or the path is too short
/// to form one pair; [`Error::NonFinite`] for non-finite poses.
pub fn rpe(matched: &[Matched], options: RpeOptions) -> Result<RpeResult> {
    if !(options.delta_m.is_finite() && options.delta_m > 0.0) {
        return Err(Error::invalid(format!(
            "RPE delta must be > 0 m, got {}",
            options.delta_m
        )));
    }
    let positions: Vec<_> = matched
        .iter()
        .map(|m| {
            if options.pairs_from_reference {
                m.reference
            } else {
                m.estimate
            }
        })
        .map(|p| p.translation.vector)
        .collect();
    let ids = picks(&positions, options.delta_m);
    let pairs: Vec<(usize, usize)> = ids.windows(2).map(|w| (w[0], w[1])).collect();
    if pairs.is_empty() {
        return Err(Error::invalid(format!(
            "RPE: the trajectory ({} poses) is too short for one pair {} m apart",
            matched.len(),
            options.delta_m
        )));
    }
    let (mut trans, mut rot) = (Vec::new(), Vec::new());
    for &(i, j) in &pairs {
        let reference = matched[i].reference.inverse() * matched[j].reference;
        let estimate = matched[i].estimate.inverse() * matched[j].estimate;
        let e = reference.inverse() * estimate;
        trans.push(e.translation.vector.norm());
        rot.push(e.rotation.angle().to_degrees());
    }
    Ok(RpeResult {
        pairs,
        translation: ErrorStats::new(&trans)?,
        rotation_deg: ErrorStats::new(&rot)?,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use octoslam::math::iso3_from_xyz_rpy;

    fn straight(n: usize, step: f64) -> Vec<Matched> {
        (0..n)
            .map(|k| {
                let x = k as f64 * step;
                let q = iso3_from_xyz_rpy(x, 0.0, 0.0, 0.0, 0.0, 0.0);
                Matched {
                    stamp: k as f64,
                    estimate: q,
                    reference: q,
                }
            })
            .collect()
    }

    #[test]
    fn picks_follow_evo() {
        // 0.4 m steps, delta 1 m: path 0.4, 0.8, 1.2 → pick 3; then 0.4, 0.8, 1.2 → pick 6, …
        let m = straight(10, 0.4);
        let r = rpe(&m, RpeOptions::default()).unwrap();
        assert_eq!(r.pairs, vec![(3, 6), (6, 9)]);
        assert_eq!((r.translation.max, r.rotation_deg.max), (0.0, 0.0));
    }

    #[test]
    fn hand_computed_drift() {
        // The estimate moves 1.1 m forward per reference metre and turns 1° more per pair.
        let m: Vec<Matched> = (0..5)
            .map(|k| {
                let f = k as f64;
                Matched {
                    stamp: f,
                    reference: iso3_from_xyz_rpy(f, 0.0, 0.0, 0.0, 0.0, 0.0),
                    estimate: iso3_from_xyz_rpy(1.1 * f, 0.0, 0.0, 0.0, 0.0, f.to_radians()),
                }
            })
            .collect();
        let opts = RpeOptions {
            delta_m: 1.0,
            pairs_from_reference: true,
        };
        let r = rpe(&m, opts).unwrap();
        assert_eq!(r.pairs, vec![(1, 2), (2, 3), (3, 4)]);
        // E = Q_rel⁻¹ P_rel: P_rel = R_i⁻¹ (1.1, 0, 0) with R_i = Rz(i°); translation error
        // ‖R_i⁻¹(1.1,0,0) − (1,0,0)‖ for i = 1, 2, 3 and rotation 1° for every pair.
        let a: Vec<f64> = [1.0f64, 2.0, 3.0]
            .iter()
            .map(|d| {
                let a = d.to_radians();
                ((1.1 * a.cos() - 1.0).powi(2) + (1.1 * a.sin()).powi(2)).sqrt()
            })
            .collect();
        assert!((r.translation.mean - a.iter().sum::<f64>() / 3.0).abs() < 1e-12);
        assert!((r.rotation_deg.mean - 1.0).abs() < 1e-9);
    }

    #[test]
    fn errors() {
        let m = straight(3, 0.1);
        assert!(rpe(&m, RpeOptions::default()).is_err());
        assert!(rpe(
            &m,
            RpeOptions {
                delta_m: 0.0,
                ..Default::default()
            }
        )
        .is_err());
    }
}
