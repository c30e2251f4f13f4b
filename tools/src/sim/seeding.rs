//! Seeded random streams: one ChaCha8 stream per (seed, purpose, index), so each sensor and each
//! scan draws from its own reproducible sequence, whatever the order of evaluation.
//!
//! Entry points: [`Stream`], [`rng`].

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// What a random stream is used for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Stream {
    /// Waypoints, speeds, pauses, wobble (index: planning attempt).
    Trajectory = 1,
    /// Laser noise and dropouts (index: scan number).
    Laser = 2,
    /// IMU noise and bias (index 0).
    Imu = 3,
    /// Altimeter noise (index 0).
    Altimeter = 4,
    /// Sensor clock offsets (index 0).
    Timing = 5,
}

/// The generator for `(seed, stream, index)`.
pub(crate) fn rng(seed: u64, stream: Stream, index: u64) -> ChaCha8Rng {
    let mut r = ChaCha8Rng::seed_from_u64(seed);
    r.set_stream(((stream as u64) << 48) ^ index);
    r
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::Rng;

    #[test]
    fn streams_are_reproducible_and_distinct() {
        let a: u64 = rng(7, Stream::Laser, 3).random();
        assert_eq!(a, rng(7, Stream::Laser, 3).random::<u64>());
        assert_ne!(a, rng(7, Stream::Laser, 4).random::<u64>());
        assert_ne!(a, rng(7, Stream::Imu, 3).random::<u64>());
        assert_ne!(a, rng(8, Stream::Laser, 3).random::<u64>());
    }
}
