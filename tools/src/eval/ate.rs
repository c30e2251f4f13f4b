//! Absolute trajectory error (evo's APE): per matched pose the translation error `‖p − q‖` (m)
//! and rotation error `∠(Q⁻¹P)` (deg), after an optional rigid alignment of the estimate.
//!
//! Entry points: [`ate`], [`AteOptions`], [`AteResult`].

use super::{align_se3, apply_alignment, position_errors, ErrorStats, Matched};
use octoslam::math::Iso3;
use octoslam::Result;

/// How the ATE is computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct AteOptions {
    /// Align the estimate onto the reference with [`align_se3`] first (evo `--align`).
    pub align: bool,
}

/// The absolute trajectory error.
#[derive(Debug, Clone, PartialEq)]
pub struct AteResult {
    /// Translation errors (m), one per matched pose.
    pub translation_errors: Vec<f64>,
    /// Statistics of the translation errors (m).
    pub translation: ErrorStats,
    /// Statistics of the rotation errors (deg).
    pub rotation_deg: ErrorStats,
    /// `reference_from_estimate` when aligned.
    pub alignment: Option<Iso3>,
}

/// The ATE of `matched` (estimate vs reference).
///
/// # Errors
/// [`octoslam::Error::InvalidArgument`] for no poses, or an alignment on fewer than 3 or collinear
/// positions; [`octoslam::Error::NonFinite`] for non-finite poses.
pub fn ate(matched: &[Matched], options: AteOptions) -> Result<AteResult> {
    let (aligned, alignment) = if options.align {
        let t = align_se3(matched)?;
        (apply_alignment(matched, &t), Some(t))
    } else {
        (matched.to_vec(), None)
    };
    let translation_errors = position_errors(&aligned);
    let rotation: Vec<f64> = aligned
        .iter()
        .map(|m| {
            m.reference
                .rotation
                .angle_to(&m.estimate.rotation)
                .to_degrees()
        })
        .collect();
    Ok(AteResult {
        translation: ErrorStats::new(&translation_errors)?,
        rotation_deg: ErrorStats::new(&rotation)?,
        translation_errors,
        alignment,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use octoslam::math::iso3_from_xyz_rpy;

    #[test]
    fn offset_trajectory_aligned_and_not() {
        let shift = iso3_from_xyz_rpy(0.5, 0.0, 0.0, 0.0, 0.0, 10f64.to_radians());
        let matched: Vec<Matched> = (0..20)
            .map(|k| {
                let f = k as f64;
                let q = iso3_from_xyz_rpy(f.cos() * 3.0, f.sin() * 2.0, 0.1 * f, 0.0, 0.0, f);
                Matched {
                    stamp: f,
                    estimate: shift * q,
                    reference: q,
                }
            })
            .collect();
        let raw = ate(&matched, AteOptions::default()).unwrap();
        assert!(raw.translation.rmse > 0.1 && raw.alignment.is_none());
        assert!(
            (raw.rotation_deg.mean - 10.0).abs() < 1e-9,
            "{}",
            raw.rotation_deg.mean
        );
        let aligned = ate(&matched, AteOptions { align: true }).unwrap();
        assert!(aligned.translation.max < 1e-9 && aligned.rotation_deg.max < 1e-6);
        let t = aligned.alignment.unwrap();
        assert!((t * shift).translation.vector.norm() < 1e-9);
        assert_eq!(aligned.translation_errors.len(), 20);
    }
}
