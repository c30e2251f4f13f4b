//! Roll and pitch at a stamp from a least-squares line through the IMU samples around it
//! (docs/design.md §13, eq. (34)): an IMU's attitude output carries white noise (MinIMU-9 class:
//! σ ≈ 0.5° per sample, design.md §15.1) that the two samples a linear interpolation uses pass
//! on in full, while a line fitted through the n samples within ±w of the stamp keeps a linear
//! trend exactly and divides the noise by about √n (50 Hz, w = 100 ms as `octoslam run` and the
//! ROS node use: 11 samples, σ 0.5° → 0.15°).
//!
//! Entry points: [`attitude_fit_at`].

use super::interpolate::attitude_at;
use crate::math::wrap_angle;
use crate::scan::Attitude;

/// [`attitude_at`] with roll and pitch replaced by the value at `t` of a least-squares line
/// through the samples with stamps in `[t − half_window, t + half_window]` (s), when there are
/// at least three of them and some on each side of `t` (never extrapolated); otherwise
/// [`attitude_at`] as is. Yaw and yaw rate come from [`attitude_at`]. `None` where
/// [`attitude_at`] is `None`; `half_window ≤ 0` or non-finite = [`attitude_at`].
pub fn attitude_fit_at(samples: &[Attitude], t: f64, half_window: f64) -> Option<Attitude> {
    let at = attitude_at(samples, t)?;
    if !(half_window.is_finite() && half_window > 0.0) {
        return Some(at);
    }
    let lo = samples.partition_point(|s| s.stamp < t - half_window);
    let hi = samples.partition_point(|s| s.stamp <= t + half_window);
    let window = samples.get(lo..hi).unwrap_or(&[]);
    let before = window.iter().any(|s| s.stamp < t);
    let after = window.iter().any(|s| s.stamp > t);
    if window.len() < 3 || !before || !after {
        return Some(at);
    }
    let fit = |value: fn(&Attitude) -> f64, reference: f64| {
        line_at(
            window
                .iter()
                .map(|s| (s.stamp - t, wrap_angle(value(s) - reference))),
        )
        .map(|v| wrap_angle(reference + v))
    };
    Some(Attitude {
        roll: fit(|s| s.roll, at.roll).unwrap_or(at.roll),
        pitch: fit(|s| s.pitch, at.pitch).unwrap_or(at.pitch),
        ..at
    })
}

/// The value at 0 of the least-squares line through `(τ, v)` points; `None` when the τ are all
/// equal. Centred sums keep it exact for a linear `v`.
fn line_at(points: impl Iterator<Item = (f64, f64)> + Clone) -> Option<f64> {
    let n = points.clone().count() as f64;
    let (st, sv) = points
        .clone()
        .fold((0.0, 0.0), |(a, b), (t, v)| (a + t, b + v));
    let (mt, mv) = (st / n, sv / n);
    let (stt, stv) = points.fold((0.0, 0.0), |(a, b), (t, v)| {
        (a + (t - mt) * (t - mt), b + (t - mt) * (v - mv))
    });
    (stt > 0.0).then(|| mv - (stv / stt) * mt)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn samples(f: impl Fn(f64) -> (f64, f64)) -> Vec<Attitude> {
        (0..100)
            .map(|k| {
                let t = k as f64 * 0.02;
                let (roll, pitch) = f(t);
                Attitude {
                    stamp: t,
                    roll,
                    pitch,
                    ..Default::default()
                }
            })
            .collect()
    }

    #[test]
    fn a_linear_attitude_is_kept_exactly_and_noise_is_averaged() {
        let s = samples(|t| (0.1 + 0.3 * t, -0.05 - 0.2 * t));
        let a = attitude_fit_at(&s, 0.517, 0.05).unwrap();
        assert!((a.roll - (0.1 + 0.3 * 0.517)).abs() < 1e-12, "{a:?}");
        assert!((a.pitch - (-0.05 - 0.2 * 0.517)).abs() < 1e-12);
        // Alternating ±1° about 0: the fit over 5 samples is far closer than one sample.
        let noisy = samples(|t| {
            let k = (t / 0.02).round() as i64;
            (if k % 2 == 0 { 0.0175 } else { -0.0175 }, 0.0)
        });
        let a = attitude_fit_at(&noisy, 1.0, 0.05).unwrap();
        assert!(a.roll.abs() < 0.005, "{a:?}");
        assert_eq!(attitude_at(&noisy, 1.0).unwrap().roll, 0.0175);
    }

    #[test]
    fn edges_and_degenerate_windows_fall_back_to_interpolation() {
        let s = samples(|t| (0.3 * t, 0.0));
        // At the first sample there is nothing before it: plain interpolation.
        assert_eq!(attitude_fit_at(&s, 0.0, 0.05), attitude_at(&s, 0.0));
        assert_eq!(attitude_fit_at(&s, 0.5, 0.0), attitude_at(&s, 0.5));
        assert_eq!(attitude_fit_at(&s, 0.5, f64::NAN), attitude_at(&s, 0.5));
        // Window narrower than the sample spacing: fewer than three samples.
        assert_eq!(attitude_fit_at(&s, 0.51, 0.011), attitude_at(&s, 0.51));
        assert!(attitude_fit_at(&s, 5.0, 0.05).is_none());
        assert!(attitude_fit_at(&[], 0.0, 0.05).is_none());
        // Angles near ±π are fitted across the wrap.
        let wrapped = samples(|t| (std::f64::consts::PI - 0.01 + 0.5 * t, 0.0));
        let a = attitude_fit_at(&wrapped, 0.04, 0.05).unwrap();
        let expect = wrap_angle(std::f64::consts::PI - 0.01 + 0.02);
        assert!(wrap_angle(a.roll - expect).abs() < 1e-9, "{a:?}");
    }
}
