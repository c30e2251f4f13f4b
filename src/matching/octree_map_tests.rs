//! Tests of [`super::OctreeMap`]: levels, the formula (docs/design.md §5.2, with eqs. (9)–(12)),
//! bad input, the unknown-space widening (the basin of attraction it buys is measured in
//! `tests/registration/basin.rs`).

mod sampling {
    use super::super::*;
    use crate::matching::bilinear_sample;
    use crate::math::Vec2;
    use crate::octree::{probability, Point3f};

    const RES: f64 = 0.1;

    /// A tree with the given leaves set to the given log-odds (non-lazy, so inner nodes hold maxima).
    fn tree_with(leaves: &[(Point3f, f32)]) -> OcTree {
        let mut tree = OcTree::new(RES).unwrap();
        for &(p, l) in leaves {
            let key = tree.key_space().point_to_key_checked(p).unwrap();
            tree.set_node_value(key, l, false).unwrap();
        }
        tree
    }

    #[test]
    fn levels_are_depths_and_inner_nodes_are_the_max() {
        // Two leaves in the same depth-15 node [0, 0.2)³: free (−1) and occupied (+2).
        let tree = tree_with(&[([0.05, 0.05, 0.05], -1.0), ([0.15, 0.05, 0.05], 2.0)]);
        let map = OctreeMap::new(&tree, 3).unwrap();
        let at = |x: f64, level: usize| map.sample(&Vec3::new(x, 0.05, 0.05), level).unwrap();
        // At a leaf centre the bilinear weights are (1, 0): the leaf itself.
        assert!((at(0.05, 0).value - probability(-1.0)).abs() < 1e-12);
        assert!((at(0.15, 0).value - probability(2.0)).abs() < 1e-12);
        assert_eq!(at(0.05, 0).spacing, RES);
        // Level 1 (depth 15, 0.2 m cells): the cell centred at 0.1 holds max(−1, 2).
        let coarse = map.sample(&Vec3::new(0.1, 0.1, 0.05), 1).unwrap();
        assert!(
            (coarse.value - probability(2.0)).abs() < 1e-12,
            "{coarse:?}"
        );
        assert_eq!(coarse.spacing, 2.0 * RES);
        // Unknown space: 0.5, flat.
        let far = map.sample(&Vec3::new(5.0, 5.0, 0.05), 0).unwrap();
        assert_eq!((far.value, far.gradient), (0.5, Vec2::zeros()));
        assert!(map.sample(&Vec3::new(0.05, 0.05, 0.05), 3).is_none());
    }

    #[test]
    fn z_interpolation_blends_the_slices_around_the_height() {
        // One column: occupied (+2) in the slice centred at z = 1.05, free (−1) at 1.15.
        let tree = tree_with(&[([0.05, 0.05, 1.05], 2.0), ([0.05, 0.05, 1.15], -1.0)]);
        let map = OctreeMap::new(&tree, 1).unwrap().with_z_interpolation(true);
        let at = |z: f64| map.sample(&Vec3::new(0.05, 0.05, z), 0).unwrap().value;
        let (occupied, free) = (probability(2.0), probability(-1.0));
        assert!((at(1.05) - occupied).abs() < 1e-12);
        assert!((at(1.075) - (0.75 * occupied + 0.25 * free)).abs() < 1e-12);
        // Below 1.05 the other slice is unknown: the known one is taken as it is.
        assert!((at(1.01) - occupied).abs() < 1e-12);
        // Off, the slice containing z is read.
        let flat = OctreeMap::new(&tree, 1).unwrap();
        let v = flat.sample(&Vec3::new(0.05, 0.05, 1.075), 0).unwrap().value;
        assert!((v - occupied).abs() < 1e-12);
    }

    #[test]
    fn samples_equal_the_spec_formula_on_the_slice_through_the_endpoint() {
        let tree = tree_with(&[
            ([0.05, 0.05, 1.05], 1.5),
            ([0.15, 0.05, 1.05], -0.5),
            ([0.05, 0.15, 1.05], 0.75),
            ([0.15, 0.15, 1.15], 3.0), // one slice higher: unknown at z = 1.05
        ]);
        let map = OctreeMap::new(&tree, 1).unwrap();
        let (x, y, z) = (0.12, 0.08, 1.07);
        let got = map.sample(&Vec3::new(x, y, z), 0).unwrap();
        let cell = |ix: i64, iy: i64| match (ix, iy) {
            (0, 0) => probability(1.5),
            (1, 0) => probability(-0.5),
            (0, 1) => probability(0.75),
            _ => 0.5,
        };
        let want = bilinear_sample(x, y, RES, cell).unwrap();
        assert!((got.value - want.value).abs() < 1e-12);
        assert!((got.gradient - want.gradient).norm() < 1e-12);
        // The slice above sees only the (1, 1) cell.
        let above = map.sample(&Vec3::new(0.15, 0.15, 1.12), 0).unwrap();
        assert!((above.value - probability(3.0)).abs() < 1e-12);
    }

    /// `n` leaves at random places within ±`half_span` (m), random log-odds.
    fn random_tree(r: &mut impl rand::Rng, n: usize, half_span: f32) -> OcTree {
        let leaves: Vec<(Point3f, f32)> = (0..n)
            .map(|_| {
                let p = std::array::from_fn(|_| r.random_range(-half_span..half_span));
                (p, r.random_range(-2.0f32..3.5))
            })
            .collect();
        tree_with(&leaves)
    }

    /// `sample_endpoint` returns `sample`'s value bit for bit while endpoints wander as in a
    /// match (small steps, occasional jumps, other levels, other heights), with and without
    /// the widening.
    #[test]
    fn endpoint_samples_equal_samples() {
        use rand::{Rng, SeedableRng};
        let mut r = rand::rngs::StdRng::seed_from_u64(11);
        let tree = random_tree(&mut r, 3000, 1.5);
        for widen in [false, true] {
            let mut map = OctreeMap::new(&tree, 3).unwrap().with_z_interpolation(true);
            if widen {
                map = map.with_widening(MAX_LATTICE_LEVEL);
            }
            let mut points: Vec<Vec3> = (0..40)
                .map(|_| Vec3::from_fn(|_, _| r.random_range(-1.6..1.6)))
                .collect();
            for step in 0..400 {
                let level = (step / 20) % 3;
                for (i, p) in points.iter_mut().enumerate() {
                    if r.random_bool(0.05) {
                        p.z = r.random_range(-1.6..1.6);
                    }
                    p.x += r.random_range(-0.03..0.03);
                    p.y += r.random_range(-0.03..0.03);
                    let (a, b) = (map.sample_endpoint(i, p, level), map.sample(p, level));
                    assert_eq!(a, b, "endpoint {i} at {p:?}, level {level}");
                }
            }
        }
    }

    /// Consecutive endpoints a centimetre apart along a tilted scan line (the reads the next
    /// endpoint takes over from the previous one, blended at its own height) sample exactly as
    /// [`OctreeMap::sample`] does.
    #[test]
    fn neighbouring_endpoints_sample_as_samples() {
        use rand::{Rng, SeedableRng};
        let mut r = rand::rngs::StdRng::seed_from_u64(12);
        let tree = random_tree(&mut r, 4000, 1.0);
        let map = OctreeMap::new(&tree, 3).unwrap().with_z_interpolation(true);
        let line: Vec<Vec3> = (0..150)
            .map(|k| {
                let t = f64::from(k) * 0.01;
                Vec3::new(-0.8 + t, 0.3 - 0.4 * t, 0.2 + 0.02 * t)
            })
            .collect();
        let mut shared = 0;
        for step in 0..60 {
            let level = (step / 20) % 3;
            let shift = Vec3::new(
                r.random_range(-0.04..0.04),
                r.random_range(-0.04..0.04),
                0.0,
            );
            for (i, d) in line.iter().enumerate() {
                let p = d + shift;
                let (a, b) = (map.sample_endpoint(i, &p, level), map.sample(&p, level));
                assert_eq!(a, b, "endpoint {i} at {p:?}, level {level}");
                let s = map.cell_spacing(level);
                let cell = |p: &Vec3| ((p.x / s - 0.5).floor(), (p.y / s - 0.5).floor());
                shared += usize::from(i > 0 && cell(&p) == cell(&(line[i - 1] + shift)));
            }
        }
        assert!(shared > 3000, "the line must revisit cells: {shared}");
    }

    #[test]
    fn rejects_what_it_cannot_sample() {
        let tree = tree_with(&[([0.0, 0.0, 0.0], 1.0)]);
        assert!(OctreeMap::new(&tree, 0).is_err());
        assert!(OctreeMap::new(&tree, 17).is_err());
        for widen in [false, true] {
            let map = OctreeMap::new(&tree, 16).unwrap();
            let map = if widen { map.with_widening(99) } else { map };
            assert!(map.sample(&Vec3::new(f64::NAN, 0.0, 0.0), 0).is_none());
            assert!(map.sample(&Vec3::new(0.0, 0.0, 1e5), 0).is_none());
            assert!(map.sample(&Vec3::new(3276.7, 0.0, 0.0), 15).is_some());
            assert_eq!(map.cell_probability(0, 0, 99, 0.0), 0.5);
            assert!(map.cell_spacing(16).is_nan());
        }
    }

    #[test]
    fn unknown_space_widens_to_the_deepest_existing_node() {
        // One occupied leaf at the origin: the tree's only path. An endpoint 0.35 m away in
        // unknown space shares the depth-13 node [0, 0.8)³ with it.
        let tree = tree_with(&[([0.05, 0.05, 0.05], 2.0)]);
        let p = Vec3::new(0.45, 0.05, 0.05);
        let key = tree
            .key_space()
            .point_to_key_checked([0.45, 0.05, 0.05])
            .unwrap();
        let plain = OctreeMap::new(&tree, 3).unwrap();
        let wide = OctreeMap::new(&tree, 3).unwrap().with_widening(15);
        assert_eq!(wide.deepest_existing_depth(key), Some(13));
        let origin_key = tree
            .key_space()
            .point_to_key_checked([0.05, 0.05, 0.05])
            .unwrap();
        assert_eq!(wide.deepest_existing_depth(origin_key), Some(16));
        assert_eq!(
            OctreeMap::new(&OcTree::new(RES).unwrap(), 1)
                .unwrap()
                .deepest_existing_depth(key),
            None
        );
        let unseen = plain.sample(&p, 0).unwrap();
        assert_eq!(
            (unseen.value, unseen.gradient, unseen.spacing),
            (0.5, Vec2::zeros(), RES)
        );
        let seen = wide.sample(&p, 0).unwrap();
        assert!((seen.spacing - 0.8).abs() < 1e-12, "{seen:?}");
        assert!(
            seen.gradient.x < 0.0,
            "M rises towards the occupied node: {seen:?}"
        );
        // Known leaves keep their level's spacing.
        assert_eq!(
            wide.sample(&Vec3::new(0.05, 0.05, 0.05), 1)
                .unwrap()
                .spacing,
            2.0 * RES
        );
    }
}
