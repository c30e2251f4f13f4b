//! One cell of a signed-distance map: the fused distance Mᵢ and the accumulated weight Wᵢ, and
//! the incremental update with its weight cap (docs/design.md §18.1, eqs. (38)–(39)).
//!
//! Entry points: [`SdfVoxel`], [`SdfVoxel::fuse`].

/// The fused signed distance M (m) and its weight W of one cell; W = 0 means unknown.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SdfVoxel {
    /// M: weighted mean of the distances fused so far (m); positive in free space.
    pub distance: f64,
    /// W: the sum of the weights fused so far (capped at the map's maximum weight).
    pub weight: f64,
}

impl SdfVoxel {
    /// An unknown cell.
    pub const UNKNOWN: SdfVoxel = SdfVoxel {
        distance: 0.0,
        weight: 0.0,
    };

    /// Whether anything was fused into the cell.
    #[inline]
    pub fn is_known(&self) -> bool {
        self.weight > 0.0
    }

    /// Fuses distance `d` with weight `w` (eqs. (38)–(39)):
    /// M ← (W·M + w·d)/(W + w), W ← min(W + w, `max_weight`). A weight ≤ 0 or a non-finite
    /// input leaves the cell as it was; `max_weight = f64::INFINITY` is the uncapped average.
    #[inline]
    pub fn fuse(&mut self, d: f64, w: f64, max_weight: f64) {
        if !(w > 0.0 && w.is_finite() && d.is_finite()) {
            return;
        }
        let total = self.weight + w;
        self.distance = (self.weight * self.distance + w * d) / total;
        self.weight = total.min(max_weight);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::seq::SliceRandom;
    use rand::{Rng, SeedableRng};

    /// The batch formula (2.61): M = Σ wᵢdᵢ / Σ wᵢ.
    fn batch(samples: &[(f64, f64)]) -> f64 {
        let num: f64 = samples.iter().map(|(d, w)| w * d).sum();
        let den: f64 = samples.iter().map(|(_, w)| w).sum();
        num / den
    }

    fn incremental(samples: &[(f64, f64)]) -> SdfVoxel {
        let mut v = SdfVoxel::UNKNOWN;
        for &(d, w) in samples {
            v.fuse(d, w, f64::INFINITY);
        }
        v
    }

    /// Every order of `samples` (Heap's algorithm) fed to `check`.
    fn for_each_permutation(samples: &mut [(f64, f64)], check: &mut impl FnMut(&[(f64, f64)])) {
        let n = samples.len();
        let mut c = vec![0; n];
        check(samples);
        let mut i = 0;
        while i < n {
            if c[i] < i {
                let j = if i % 2 == 0 { 0 } else { c[i] };
                samples.swap(j, i);
                check(samples);
                c[i] += 1;
                i = 0;
            } else {
                c[i] = 0;
                i += 1;
            }
        }
    }

    #[test]
    fn incremental_equals_batch_in_every_order() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(11);
        for n in 1..=7 {
            let mut samples: Vec<(f64, f64)> = (0..n)
                .map(|_| (rng.random_range(-0.1..0.1), rng.random_range(0.05..1.0)))
                .collect();
            let expect = batch(&samples);
            let total: f64 = samples.iter().map(|s| s.1).sum();
            let mut orders = 0;
            for_each_permutation(&mut samples, &mut |s| {
                let v = incremental(s);
                assert!((v.distance - expect).abs() < 1e-12, "n {n}");
                assert!((v.weight - total).abs() < 1e-12);
                orders += 1;
            });
            assert_eq!(orders, (1..=n).product::<usize>());
        }
    }

    #[test]
    fn weight_is_capped_and_the_cell_follows_change() {
        let mut v = SdfVoxel::UNKNOWN;
        for _ in 0..1000 {
            v.fuse(0.05, 1.0, 20.0);
        }
        assert_eq!(v.weight, 20.0);
        // The surface moves by 5 cm: with the cap the cell follows within ~5 W_max readings.
        for _ in 0..100 {
            v.fuse(0.0, 1.0, 20.0);
        }
        assert!(v.distance.abs() < 0.05 * (20.0f64 / 21.0).powi(100) + 1e-12);
        let mut uncapped = incremental(&vec![(0.05, 1.0); 1000]);
        for _ in 0..100 {
            uncapped.fuse(0.0, 1.0, f64::INFINITY);
        }
        assert!(uncapped.distance > 0.045);
    }

    #[test]
    fn bad_samples_change_nothing() {
        let mut v = SdfVoxel {
            distance: 0.03,
            weight: 2.0,
        };
        let before = v;
        for (d, w) in [(f64::NAN, 1.0), (0.1, f64::NAN), (0.1, 0.0), (0.1, -1.0)] {
            v.fuse(d, w, f64::INFINITY);
            assert_eq!(v, before);
        }
        let mut rng = rand::rngs::StdRng::seed_from_u64(3);
        let mut s: Vec<(f64, f64)> = (0..40).map(|_| (rng.random(), 1.0)).collect();
        s.shuffle(&mut rng);
        assert!((incremental(&s).distance - batch(&s)).abs() < 1e-12);
    }
}
