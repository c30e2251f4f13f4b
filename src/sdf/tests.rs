//! Fusion tests on whole maps: the chapter's 1D example against the batch formula, a thin
//! plate seen from both sides, the zero crossing of a fused noisy plane, gradients of fused
//! maps, rejected scans, the export.

use super::test_scenes::{fused_map, Quad, Scene, Shot};
use super::*;
use crate::math::Vec3;
use rand::seq::SliceRandom;
use rand::{Rng, SeedableRng};

/// The 1D sensor's settings: 5 cm cells, σ = 1 cm (τ = 10 cm, ε = 2 cm), no cap, no normals.
fn one_dimensional() -> SdfConfig {
    SdfConfig {
        range_sigma: 0.01,
        levels: 1,
        max_weight: None,
        normal_correction: false,
        grid_size: 128,
        ..SdfConfig::default()
    }
}

/// An immobile sensor at (0, y) on the x axis fusing `ranges` one measurement at a time.
fn fuse_1d(ranges: &[f64]) -> SdfMap2 {
    let mut map = SdfMap2::new(&one_dimensional()).unwrap();
    let o = Vec3::new(0.0, 0.013, 0.0);
    for &r in ranges {
        map.fuse_scan(&o, &[Vec3::new(r, 0.013, 0.0)]).unwrap();
    }
    map
}

/// Eq. (2.61) at every cell of row 0 within the truncation of all measurements, against the map.
fn check_batch(map: &SdfMap2, ranges: &[f64]) -> usize {
    let level = map.level(0).unwrap();
    let (s, w) = (level.params().resolution, level.params().weight);
    let mut checked = 0;
    for ix in 0..80 {
        let x = (ix as f64 + 0.5) * s;
        let d: Vec<f64> = ranges.iter().map(|r| r - x).collect();
        if !d.iter().all(|d| d.abs() < w.truncation) {
            continue;
        }
        let num: f64 = d.iter().map(|d| w.weight(*d) * d).sum();
        let den: f64 = d.iter().map(|d| w.weight(*d)).sum();
        let cell = level.cell([ix, 0]);
        assert!((cell.distance - num / den).abs() < 1e-12, "cell {ix}");
        assert!((cell.weight - den).abs() < 1e-12);
        checked += 1;
    }
    checked
}

#[test]
fn one_dimensional_sensor_incremental_equals_batch_for_every_order() {
    let mut rng = rand::rngs::StdRng::seed_from_u64(2);
    for n in 1..=7 {
        let mut ranges: Vec<f64> = (0..n)
            .map(|_| 2.0 + rng.random_range(-0.03..0.03))
            .collect();
        let mut perms = vec![ranges.clone()];
        permutations(&mut ranges, n, &mut perms);
        assert_eq!(perms.len(), (1..=n).product::<usize>() + 1);
        for order in &perms {
            assert!(check_batch(&fuse_1d(order), order) >= 2);
        }
    }
    let mut ranges: Vec<f64> = (0..60)
        .map(|_| 2.0 + rng.random_range(-0.03..0.03))
        .collect();
    for _ in 0..100 {
        ranges.shuffle(&mut rng);
        assert!(check_batch(&fuse_1d(&ranges), &ranges) >= 2);
    }
}

/// Every order of the first `k` items (Heap's algorithm), appended to `out`.
fn permutations(items: &mut Vec<f64>, k: usize, out: &mut Vec<Vec<f64>>) {
    if k <= 1 {
        out.push(items.clone());
        return;
    }
    for i in 0..k {
        permutations(items, k - 1, out);
        items.swap(if k % 2 == 0 { i } else { 0 }, k - 1);
    }
}

/// A 4 cm plate at x ∈ [2.013, 2.053], |y| ≤ 1, seen from x = 0 and from x = 4, fused with
/// τ = 10 cm, ε = 2 cm.
fn plate_map(falloff: Falloff) -> SdfMap2 {
    let face = |x: f64| Quad::wall((x, -1.0), (x, 1.0), 3.0, 0.0);
    let scene = Scene {
        quads: vec![face(2.013), face(2.053)],
    };
    // 1 cm cells, so that the lattice does not hide centimetres of growth; τ = 10 cm, ε = 2 cm.
    let config = SdfConfig {
        resolution: 0.01,
        range_sigma: 0.01,
        truncation: Some(0.1),
        falloff_start: Some(0.02),
        levels: 1,
        falloff,
        grid_size: 1024,
        ..SdfConfig::default()
    };
    let shots = [
        Shot::level(0.0, 0.013, 0.0, 1.0),
        Shot::level(4.0, 0.013, std::f64::consts::PI, 1.0),
    ];
    fused_map(&scene, &shots, &config)
}

/// The length of the region along y = 0.013 where the fused distance is negative.
fn negative_extent(map: &SdfMap2) -> f64 {
    let inside: Vec<f64> = (0..1000)
        .map(|i| 1.5 + 0.001 * i as f64)
        .filter(|&x| {
            map.sample(&Vec3::new(x, 0.013, 0.0), 0)
                .is_some_and(|m| m.distance < 0.0)
        })
        .collect();
    inside.last().unwrap_or(&0.0) - inside.first().unwrap_or(&0.0)
}

#[test]
fn a_plate_seen_from_both_sides_does_not_thicken_beyond_tau() {
    // Measured: 9.4 cm linear, 8.1 cm exponential, 15.4 cm constant (about t + 2·(τ − t)).
    let (t, tau) = (0.04, 0.1);
    for falloff in [Falloff::Linear, Falloff::Exponential] {
        let thick = negative_extent(&plate_map(falloff));
        assert!(
            thick >= t - 0.01 && thick - t <= tau,
            "{falloff:?}: {thick}"
        );
    }
    // Full weight behind the surface grows each face by about τ − t: the control.
    let thick = negative_extent(&plate_map(Falloff::Constant));
    assert!(thick - t > tau, "constant: {thick}");
}

#[test]
fn zero_crossing_of_a_noisy_plane_is_within_three_sigma_over_sqrt_n() {
    let (sigma, n, wall) = (0.01, 40, 2.013);
    let scene = Scene {
        quads: vec![Quad::wall((wall, -1.0), (wall, 1.0), 3.0, 0.0)],
    };
    let config = SdfConfig {
        range_sigma: sigma,
        levels: 1,
        grid_size: 256,
        ..SdfConfig::default()
    };
    let mut map = SdfMap2::new(&config).unwrap();
    let shot = Shot::level(0.0, 0.013, 0.0, 1.0);
    let origin = Vec3::new(0.0, 0.013, 1.0);
    for k in 0..n {
        let pts: Vec<Vec3> = scene
            .scan(&shot, 1081, sigma, 100 + k)
            .iter()
            .map(|d| d + origin)
            .collect();
        map.fuse_scan(&origin, &pts).unwrap();
    }
    let m = |x: f64| map.sample(&Vec3::new(x, 0.013, 0.0), 0).unwrap().distance;
    let (mut lo, mut hi) = (wall - 0.08, wall + 0.08);
    assert!(m(lo) > 0.0 && m(hi) < 0.0);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if m(mid) > 0.0 {
            lo = mid
        } else {
            hi = mid
        }
    }
    let bound = 3.0 * sigma / (n as f64).sqrt();
    assert!(
        (lo - wall).abs() <= bound,
        "zero crossing {lo}, truth {wall}, bound {bound}"
    );
}

/// A read of one level of a map.
type Sampler<'a> = dyn Fn(&Vec3) -> Option<SdfSample> + 'a;

fn room_shots() -> Vec<Shot> {
    let mut shots = Vec::new();
    for k in 0..120 {
        let z = 0.6 + 0.01 * k as f64;
        let (x, y) = [(0.0, 0.0), (2.5, -1.5), (-2.0, 2.0)][k % 3];
        shots.push(Shot::level(x, y, 0.3 * (k % 7) as f64, z));
    }
    shots
}

#[test]
fn gradients_of_fused_maps_agree_with_finite_differences() {
    let map3: SdfMap3 = fused_map(
        &Scene::room(0.2),
        &room_shots()[..60],
        &SdfConfig::default(),
    );
    let map2: SdfMap2 = fused_map(&Scene::room(0.0), &room_shots()[..6], &SdfConfig::default());
    let mut rng = rand::rngs::StdRng::seed_from_u64(5);
    let (mut checked, h) = ([0usize; 2], 1e-7);
    while checked.iter().any(|&c| c < 200) {
        let p = Vec3::new(
            rng.random_range(-4.0..5.0),
            rng.random_range(-3.0..4.0),
            rng.random_range(0.7..1.1),
        );
        let s2 = |q: &Vec3| map2.sample(q, 0);
        let s3 = |q: &Vec3| map3.sample(q, 0);
        let samplers: [&Sampler; 2] = [&s2, &s3];
        for (which, sample) in samplers.iter().enumerate() {
            let Some(m) = sample(&p) else { continue };
            for a in 0..(2 + which) {
                let mut e = Vec3::zeros();
                e[a] = h;
                let (Some(up), Some(down)) = (sample(&(p + e)), sample(&(p - e))) else {
                    continue;
                };
                let fd = (up.distance - down.distance) / (2.0 * h);
                // A stencil across a cell boundary sees the kink between two linear pieces.
                let kink = (up.gradient[a] - down.gradient[a]).abs() > 1e-9;
                assert!(
                    kink || (m.gradient[a] - fd).abs() < 1e-5,
                    "axis {a}: {} vs {fd}",
                    m.gradient[a]
                );
            }
            checked[which] += 1;
        }
    }
}

#[test]
fn rejected_scans_change_nothing() {
    let mut map: SdfMap3 = fused_map(&Scene::room(0.0), &room_shots()[..3], &SdfConfig::default());
    let before = map.clone();
    let o = Vec3::new(0.0, 0.0, 1.0);
    assert!(map
        .fuse_scan(
            &o,
            &[Vec3::new(1.0, 0.0, 1.0), Vec3::new(f64::NAN, 0.0, 1.0)]
        )
        .is_err());
    assert!(map
        .fuse_scan(&Vec3::new(f64::INFINITY, 0.0, 0.0), &[o])
        .is_err());
    let bad_normal = [Some(Vec3::new(2.0, 0.0, 0.0))];
    assert!(map
        .fuse_scan_with_normals(&o, &[Vec3::new(1.0, 0.0, 1.0)], &bad_normal)
        .is_err());
    assert!(map
        .fuse_scan_with_normals(&o, &[Vec3::new(1.0, 0.0, 1.0)], &[])
        .is_err());
    assert_eq!(map, before);
}

#[test]
fn export_marks_the_surface_occupied_and_the_band_in_front_free() {
    let shots: Vec<Shot> = room_shots().into_iter().take(60).collect();
    let map: SdfMap3 = fused_map(&Scene::room(0.0), &shots, &SdfConfig::default());
    let path = std::env::temp_dir().join(format!("octoslam-sdf-{}.bt", std::process::id()));
    save_surface_bt(&map, &path).unwrap();
    let tree = crate::octree::OcTree::from_bt(&std::fs::read(&path).unwrap()).unwrap();
    std::fs::remove_file(&path).unwrap();
    assert_eq!(tree.size(), surface_to_octree(&map).unwrap().size());
    let occupied = |p: [f32; 3]| {
        let key = tree.key_space().point_to_key(p);
        tree.search(key, 0).map(|f| f.value > 0.0)
    };
    // The wall y = −2.979 at heights the scans swept, and 7 cm in front of it.
    for x in [0.5f32, 2.0, 3.0] {
        assert_eq!(occupied([x, -2.979, 0.9]), Some(true), "x {x}");
        assert_eq!(occupied([x, -2.979 + 0.07, 0.9]), Some(false), "x {x}");
    }
    assert_eq!(occupied([0.0, 0.0, 2.5]), None);
}
