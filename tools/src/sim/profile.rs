//! One-dimensional motion profiles the trajectory is assembled from.
//!
//! Entry points: [`SpeedProfile`] (a straight move: smooth ramp up, cruise, smooth ramp down,
//! continuous acceleration) and [`min_jerk`] (rest-to-rest, for yaw turns).

/// Motion along a straight move of length `len` (m): the speed ramps from 0 to `v` over `t_up`
/// with the smoothstep shape `3x² − 2x³` (acceleration `6x(1−x)·v/t_up`, zero at both ends,
/// peak `1.5·v/t_up`), cruises at `v`, and ramps down symmetrically over `t_down`.
///
/// Two consecutive moves blend without a stop when the second one's ramp up coincides with the
/// first one's ramp down (same duration, same start): their speeds then sum to a smooth turn.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct SpeedProfile {
    /// Length of the move (m).
    pub len: f64,
    /// Cruise speed (m/s).
    pub v: f64,
    /// Ramp-up time (s).
    pub t_up: f64,
    /// Cruise time (s).
    pub t_cruise: f64,
    /// Ramp-down time (s).
    pub t_down: f64,
}

impl SpeedProfile {
    /// A move from rest to rest: both ramps with peak acceleration `accel` (m/s²), cruise speed
    /// `v_max` or less if `len` is too short to reach it.
    pub(crate) fn from_rest(len: f64, v_max: f64, accel: f64) -> SpeedProfile {
        let v = v_max.min((len * accel / 1.5).sqrt());
        let t = 1.5 * v / accel;
        Self::assemble(len, v, t, t)
    }

    /// A move whose ramp up lasts `t_up` (s; the previous move's ramp down), with a ramp down
    /// of peak acceleration `accel` and a cruise speed `v_max` or less if `len` is short.
    pub(crate) fn continuing(len: f64, v_max: f64, t_up: f64, accel: f64) -> SpeedProfile {
        // Smallest length for speed v: v·t_up/2 + 0.75·v²/accel. Solve for v at equality.
        let k = 0.75 / accel;
        let v_fit = (-t_up / 2.0 + (t_up * t_up / 4.0 + 4.0 * k * len).sqrt()) / (2.0 * k);
        let v = v_max.min(v_fit);
        Self::assemble(len, v, t_up, 1.5 * v / accel)
    }

    fn assemble(len: f64, v: f64, t_up: f64, t_down: f64) -> SpeedProfile {
        let t_cruise = ((len - v * (t_up + t_down) / 2.0) / v).max(0.0);
        SpeedProfile {
            len,
            v,
            t_up,
            t_cruise,
            t_down,
        }
    }

    /// Total duration (s).
    pub(crate) fn duration(&self) -> f64 {
        self.t_up + self.t_cruise + self.t_down
    }

    /// Distance, speed and acceleration along the move at time `t` (s) after its start;
    /// clamped to rest before the start and after the end.
    pub(crate) fn eval(&self, t: f64) -> (f64, f64, f64) {
        let v = self.v;
        if t <= 0.0 {
            return (0.0, 0.0, 0.0);
        }
        if t < self.t_up {
            let x = t / self.t_up;
            return (
                v * self.t_up * ramp_integral(x),
                v * smoothstep(x),
                v / self.t_up * bump(x),
            );
        }
        let s_up = v * self.t_up / 2.0;
        if t < self.t_up + self.t_cruise {
            return (s_up + v * (t - self.t_up), v, 0.0);
        }
        let s_cruise = s_up + v * self.t_cruise;
        let td = t - self.t_up - self.t_cruise;
        if td < self.t_down {
            let x = td / self.t_down;
            let s = s_cruise + v * self.t_down * (x - ramp_integral(x));
            return (s, v * (1.0 - smoothstep(x)), -v / self.t_down * bump(x));
        }
        (s_cruise + v * self.t_down / 2.0, 0.0, 0.0)
    }
}

/// `3x² − 2x³`.
fn smoothstep(x: f64) -> f64 {
    x * x * (3.0 - 2.0 * x)
}

/// `∫₀ˣ smoothstep = x³ − x⁴/2`.
fn ramp_integral(x: f64) -> f64 {
    x * x * x * (1.0 - x / 2.0)
}

/// `d/dx smoothstep = 6x(1 − x)`.
fn bump(x: f64) -> f64 {
    6.0 * x * (1.0 - x)
}

/// The minimum-jerk rest-to-rest blend on `x ∈ [0, 1]` (clamped): value `10x³ − 15x⁴ + 6x⁵`
/// and its first and second derivatives with respect to `x`.
pub(crate) fn min_jerk(x: f64) -> (f64, f64, f64) {
    let x = x.clamp(0.0, 1.0);
    let (x2, x3) = (x * x, x * x * x);
    (
        x3 * (10.0 - 15.0 * x + 6.0 * x2),
        30.0 * x2 * (1.0 - x) * (1.0 - x),
        60.0 * x * (1.0 - x) * (1.0 - 2.0 * x),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check_consistent(p: &SpeedProfile) {
        let h = 1e-5;
        let mut t = 0.0;
        while t < p.duration() + 0.5 {
            let (s0, v0, a0) = p.eval(t);
            let (s1, v1, _) = p.eval(t + h);
            assert!(
                ((s1 - s0) / h - v0).abs() < 1e-3 * (1.0 + a0.abs()),
                "t {t}"
            );
            assert!(((v1 - v0) / h - a0).abs() < 2e-2, "t {t}");
            t += 0.013;
        }
        let (s, v, a) = p.eval(p.duration());
        assert!((s - p.len).abs() < 1e-9 && v.abs() < 1e-9 && a.abs() < 1e-9);
    }

    #[test]
    fn from_rest_reaches_length_with_bounded_accel() {
        for (len, v, a) in [(5.0, 1.0, 1.0), (0.5, 1.0, 1.2), (3.0, 0.4, 0.8)] {
            let p = SpeedProfile::from_rest(len, v, a);
            check_consistent(&p);
            assert!(p.v <= v + 1e-12 && p.t_cruise >= 0.0);
            let peak = (0..1000).map(|k| p.eval(k as f64 * p.duration() / 1000.0).2.abs());
            assert!(peak.fold(0.0, f64::max) <= a * (1.0 + 1e-9));
        }
    }

    #[test]
    fn continuing_keeps_given_ramp_up() {
        for (len, t_up) in [(4.0, 1.2), (0.6, 1.5)] {
            let p = SpeedProfile::continuing(len, 0.9, t_up, 1.0);
            assert_eq!(p.t_up, t_up);
            check_consistent(&p);
        }
    }

    #[test]
    fn two_blended_moves_keep_constant_speed_when_collinear() {
        let a = SpeedProfile::from_rest(4.0, 0.8, 1.0);
        let b = SpeedProfile::continuing(4.0, 0.8, a.t_down, 1.0);
        let start_b = a.duration() - a.t_down;
        for k in 0..20 {
            let t = start_b + k as f64 * a.t_down / 20.0;
            let v = a.eval(t).1 + b.eval(t - start_b).1;
            assert!((v - 0.8).abs() < 1e-12);
        }
    }

    #[test]
    fn min_jerk_ends() {
        assert_eq!(min_jerk(0.0), (0.0, 0.0, 0.0));
        let (m, d, dd) = min_jerk(1.0);
        assert!((m - 1.0).abs() < 1e-12 && d.abs() < 1e-12 && dd.abs() < 1e-12);
        assert!((min_jerk(0.5).1 - 1.875).abs() < 1e-12);
    }
}
