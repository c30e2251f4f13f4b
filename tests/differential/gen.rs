//! Seeded random inputs: resolutions, origins, clouds with awkward points.

use octoslam::octree::{OcTreeKey, Point3f};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};

/// Resolutions the suite cycles through (0.1, 0.05, 0.03333, 0.08, 0.2 and 0.025).
pub const RESOLUTIONS: [f64; 6] = [0.1, 0.05, 0.03333, 0.08, 0.2, 0.025];

/// A seeded generator for case `i` of a topic.
pub fn rng(topic: u64, case: usize) -> StdRng {
    StdRng::seed_from_u64(topic.wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ case as u64)
}

/// A resolution from [`RESOLUTIONS`].
pub fn resolution(r: &mut StdRng) -> f64 {
    RESOLUTIONS[r.random_range(0..RESOLUTIONS.len())]
}

/// A coordinate on a cell border, near one, or anywhere in ±`span` m.
pub fn coord(r: &mut StdRng, res: f64, span: f32) -> f32 {
    match r.random_range(0..6) {
        0 => (r.random_range(-20..20) as f64 * res) as f32,
        1 => ((r.random_range(-20..20) as f64 + 0.5) * res) as f32,
        2 => {
            // one ULP either side of a cell border
            let c = (r.random_range(-20..20) as f64 * res) as f32;
            [ulp_step(c, false), c, ulp_step(c, true)][r.random_range(0..3)]
        }
        _ => r.random_range(-span..span),
    }
}

/// A point in ±`span` m with awkward coordinates mixed in.
pub fn point(r: &mut StdRng, res: f64, span: f32) -> Point3f {
    [
        coord(r, res, span),
        coord(r, res, span),
        coord(r, res, span),
    ]
}

/// A point that may be non-finite, far (5–30 % of the map extent on one axis: rays of thousands
/// of cells, below OctoMap's 100,000-key `KeyRay` limit) or out of bounds; `far_odds` = 1 in N.
pub fn wild_point_far(r: &mut StdRng, res: f64, span: f32, far_odds: u32) -> Point3f {
    let mut p = point(r, res, span);
    let bound = (32768.0 * res) as f32;
    if r.random_range(0..far_odds) == 0 {
        p[r.random_range(0..3)] = bound * r.random_range(0.05..0.3) * sign(r);
        return p;
    }
    match r.random_range(0..40) {
        0 => p[r.random_range(0..3)] = f32::NAN,
        1 => p[r.random_range(0..3)] = f32::INFINITY,
        2 => p[r.random_range(0..3)] = f32::NEG_INFINITY,
        3 => p[r.random_range(0..3)] = bound * r.random_range(1.0..3.0) * sign(r),
        4 => p[r.random_range(0..3)] = -bound,
        _ => {}
    }
    p
}

fn sign(r: &mut StdRng) -> f32 {
    if r.random_bool(0.5) {
        1.0
    } else {
        -1.0
    }
}

/// A non-finite, out-of-bounds or far point now and then (far ones rarely: they are slow).
pub fn wild_point(r: &mut StdRng, res: f64, span: f32) -> Point3f {
    wild_point_far(r, res, span, 20_000)
}

/// A point that may be non-finite or out of bounds but is never far inside the map (cheap rays).
pub fn odd_point(r: &mut StdRng, res: f64, span: f32) -> Point3f {
    let mut p = point(r, res, span);
    let bound = (32768.0 * res) as f32;
    match r.random_range(0..40) {
        0 => p[r.random_range(0..3)] = f32::NAN,
        1 => p[r.random_range(0..3)] = f32::INFINITY,
        2 => p[r.random_range(0..3)] = bound * r.random_range(1.0..3.0) * sign(r),
        3 => p[r.random_range(0..3)] = -bound,
        _ => {}
    }
    p
}

/// A cloud of `n` points around `center`.
pub fn cloud(r: &mut StdRng, res: f64, n: usize, span: f32, wild: bool) -> Vec<Point3f> {
    (0..n)
        .map(|_| {
            if wild {
                wild_point(r, res, span)
            } else {
                point(r, res, span)
            }
        })
        .collect()
}

/// A key near the map center.
pub fn key(r: &mut StdRng, spread: u16) -> OcTreeKey {
    let c = 32768u16;
    OcTreeKey(std::array::from_fn(|_| {
        c - spread + r.random_range(0..2 * spread)
    }))
}

/// A max range: unlimited, zero or a random distance.
pub fn max_range(r: &mut StdRng) -> f64 {
    match r.random_range(0..4) {
        0 => 0.0,
        1 => r.random_range(0.05..3.0),
        _ => -1.0,
    }
}

/// The neighbouring f32 of a finite `c` towards +∞ (`up`) or −∞: `f32::next_up` / `next_down`,
/// which need a newer Rust than the crate's MSRV (1.80).
fn ulp_step(c: f32, up: bool) -> f32 {
    if c == 0.0 {
        let tiny = f32::from_bits(1);
        return if up { tiny } else { -tiny };
    }
    let bits = c.to_bits();
    f32::from_bits(if (c > 0.0) == up { bits + 1 } else { bits - 1 })
}
