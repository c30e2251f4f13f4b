//! Bit tricks behind the keys and the search: [`floor_i64`] (`floor` without libm). A key's
//! child indices along its path, all at once, are its Morton code ([`super::batch::morton`]).

/// `x.floor() as i64` without a call or a branch (the baseline x86-64 target has no rounding
/// instruction, so `f64::floor` calls libm, whose branches on the sign of `x` are mispredicted
/// for random points and stall the searches after them). Equal for every non-NaN `x`.
#[inline]
pub(crate) fn floor_i64(x: f64) -> i64 {
    let t = x as i64; // toward zero, saturating
    t.saturating_sub(i64::from(t as f64 > x))
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    #[test]
    fn inline_floor_equals_libm_floor() {
        let mut r = rand::rngs::StdRng::seed_from_u64(3);
        let special = [
            0.0,
            -0.5,
            0.5,
            -1.0,
            1.0,
            -1e-300,
            4503599627370495.5,
            -4503599627370495.5,
        ];
        let special = special
            .into_iter()
            .chain([2f64.powi(52), -2f64.powi(60), 1e300, -1e300]);
        let random: Vec<f64> = (0..100_000).map(|_| f64::from_bits(r.random())).collect();
        let scaled: Vec<f64> = (0..100_000).map(|_| r.random_range(-1e6..1e6)).collect();
        for x in special.chain(random).chain(scaled).filter(|x| !x.is_nan()) {
            assert_eq!(floor_i64(x), x.floor() as i64, "{x:e}");
        }
        assert_eq!(floor_i64(f64::NEG_INFINITY), i64::MIN);
    }
}
