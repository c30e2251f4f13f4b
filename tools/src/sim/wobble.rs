//! The small unsteadiness of a manually flown quadrotor: a slow wander (≈0.1 Hz, a few cm) and
//! a faster sway (0.5–1 Hz, ≈0.2 m/s²) on each axis, as a sum of seeded sinusoids. Its
//! accelerations tilt the vehicle by a few degrees even in hover.
//!
//! Entry point: [`Wobble`].

use octoslam::math::Vec3;
use rand::Rng;
use std::f64::consts::TAU;

/// One sinusoid `amp · sin(omega · t + phase)` (m, rad/s, rad).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Term {
    amp: f64,
    omega: f64,
    phase: f64,
}

/// Sum of sinusoids per axis; `scale = 0` disables it.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Wobble {
    axes: [Vec<Term>; 3],
}

impl Wobble {
    /// Draws a wobble of overall size `scale` (1 = the default amplitudes) from `rng`.
    pub(crate) fn new(scale: f64, rng: &mut impl Rng) -> Wobble {
        let mut axis = |slow_amp: f64, sway_accel: f64| {
            let mut terms = vec![Term {
                amp: scale * slow_amp * rng.random_range(0.5..1.0),
                omega: TAU * rng.random_range(0.07..0.15),
                phase: TAU * rng.random::<f64>(),
            }];
            for _ in 0..2 {
                let omega = TAU * rng.random_range(0.5..1.0);
                let accel = scale * sway_accel * rng.random_range(0.5..1.0);
                terms.push(Term {
                    amp: accel / (omega * omega),
                    omega,
                    phase: TAU * rng.random::<f64>(),
                });
            }
            terms
        };
        let (x, y, z) = (axis(0.05, 0.2), axis(0.05, 0.2), axis(0.02, 0.05));
        Wobble { axes: [x, y, z] }
    }

    /// Offset, velocity and acceleration at time `t` (s).
    pub(crate) fn eval(&self, t: f64) -> (Vec3, Vec3, Vec3) {
        let (mut p, mut v, mut a) = (Vec3::zeros(), Vec3::zeros(), Vec3::zeros());
        for (k, terms) in self.axes.iter().enumerate() {
            for w in terms {
                let (s, c) = (w.omega * t + w.phase).sin_cos();
                p[k] += w.amp * s;
                v[k] += w.amp * w.omega * c;
                a[k] -= w.amp * w.omega * w.omega * s;
            }
        }
        (p, v, a)
    }

    /// An upper bound of `|offset|` (m).
    pub(crate) fn offset_bound(&self) -> f64 {
        self.bound(|w| w.amp)
    }

    /// An upper bound of `|offset|` along z alone (m).
    pub(crate) fn vertical_bound(&self) -> f64 {
        self.axes[2].iter().map(|w| w.amp).sum()
    }

    /// An upper bound of `|velocity|` (m/s).
    pub(crate) fn speed_bound(&self) -> f64 {
        self.bound(|w| w.amp * w.omega)
    }

    fn bound(&self, f: impl Fn(&Term) -> f64) -> f64 {
        self.axes
            .iter()
            .map(|terms| terms.iter().map(&f).sum::<f64>().powi(2))
            .sum::<f64>()
            .sqrt()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    #[test]
    fn bounded_and_consistent() {
        let w = Wobble::new(1.0, &mut ChaCha8Rng::seed_from_u64(3));
        assert!(w.offset_bound() < 0.15 && w.speed_bound() < 0.3);
        let h = 1e-6;
        for k in 0..500 {
            let t = k as f64 * 0.173;
            let (p, v, a) = w.eval(t);
            assert!(p.norm() <= w.offset_bound() && v.norm() <= w.speed_bound());
            assert!(a.norm() < 0.7);
            let (p1, v1, _) = w.eval(t + h);
            assert!(((p1 - p) / h - v).norm() < 1e-5 && ((v1 - v) / h - a).norm() < 1e-4);
        }
        let off = Wobble::new(0.0, &mut ChaCha8Rng::seed_from_u64(3));
        assert_eq!(off.eval(12.3).0, Vec3::zeros());
    }
}
