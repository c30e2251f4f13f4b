//! Truncated, bit-flipped and size-inflated `.bt`/`.ot` files: every read returns `Ok` or `Err`,
//! never panics, and never allocates what a header claims (readers grow with the bytes actually
//! present). ≥ 10,000 mutations.

use octoslam::octree::OcTree;
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};

fn data(name: &str) -> Vec<u8> {
    std::fs::read(format!("{}/tests/data/{name}", env!("CARGO_MANIFEST_DIR"))).unwrap()
}

/// Reads with both readers; a successful read must describe a consistent tree.
fn read_any(bytes: &[u8]) -> usize {
    let mut ok = 0;
    if let Ok(t) = OcTree::from_bt(bytes) {
        assert_eq!(t.size(), t.calc_num_nodes());
        ok += 1;
    }
    if let Ok(t) = OcTree::from_ot(bytes) {
        assert_eq!(t.size(), t.calc_num_nodes());
        let _ = t.write_ot();
        ok += 1;
    }
    ok
}

fn mutate(r: &mut StdRng, file: &[u8]) -> Vec<u8> {
    let mut m = file.to_vec();
    match r.random_range(0..5) {
        0 => m.truncate(r.random_range(0..file.len())),
        1 => {
            for _ in 0..r.random_range(1..8) {
                let i = r.random_range(0..m.len());
                m[i] ^= 1 << r.random_range(0..8);
            }
        }
        2 => {
            // inflate the header's size field
            let text = String::from_utf8_lossy(&m).into_owned();
            if let Some(pos) = text.find("size ") {
                let huge =
                    ["4294967295", "99999999999999999999", "-1", "0", "1"][r.random_range(0..5)];
                let end = pos + 5 + text[pos + 5..].find('\n').unwrap_or(0);
                m.splice(pos + 5..end, huge.bytes());
            }
        }
        3 => {
            let i = r.random_range(0..m.len());
            m[i] = r.random();
        }
        _ => {
            let i = r.random_range(0..m.len());
            m.splice(i..i, (0..r.random_range(1..6)).map(|_| r.random::<u8>()));
        }
    }
    m
}

#[test]
fn truncations_at_every_offset() {
    for name in [
        "tiny.bt",
        "tiny.ot",
        "prune_earlybreak_input.ot",
        "prune_earlybreak_writeBinary.bt",
    ] {
        let file = data(name);
        for cut in 0..file.len() {
            read_any(&file[..cut]);
        }
        assert!(read_any(&file) >= 1, "{name} itself must read");
    }
}

#[test]
fn ten_thousand_mutations() {
    let files: Vec<Vec<u8>> = [
        "tiny.bt",
        "tiny.ot",
        "prune_earlybreak_input.ot",
        "spherical_scan_res0.1.bt",
        "spherical_scan_res0.1.bt.ot",
    ]
    .iter()
    .map(|n| data(n))
    .collect();
    let mut r = StdRng::seed_from_u64(7);
    let mut read_ok = 0;
    let n = 12_000;
    for i in 0..n {
        let m = mutate(&mut r, &files[i % files.len()]);
        read_ok += read_any(&m);
    }
    println!("hostile files: {n} mutations, {read_ok} still parsed as a valid tree, no panic");
}

#[test]
fn bad_resolution_and_coordinates_are_errors() {
    for res in [0.0, -0.1, f64::NAN, f64::INFINITY] {
        assert!(OcTree::new(res).is_err());
    }
    let mut t = OcTree::new(0.1).unwrap();
    assert!(t
        .integrate_point([f32::NAN, 0.0, 0.0], true, false)
        .is_err());
    assert!(t
        .integrate_point([0.0, f32::INFINITY, 0.0], true, false)
        .is_err());
    assert!(t.integrate_point([0.0, 0.0, 3276.8], true, false).is_err());
    assert!(t.integrate_point([0.0, 0.0, -3276.9], true, false).is_err());
    assert!(t.is_empty(), "rejected input leaves the tree untouched");
    assert!(t.search_point([f32::NAN, 0.0, 0.0], 0).is_err());
    let good = t.clone();
    assert!(t
        .read_bt_into(b"# Octomap OcTree binary file\nid OcTree\nsize 5\nres 0.1\ndata\n\x03")
        .is_err());
    assert!(t == good, "a failed read keeps the tree");
}

#[test]
fn other_tree_types_are_a_clear_error() {
    for id in [
        "ColorOcTree",
        "OcTreeStamped",
        "CountingOcTree",
        "SomethingElse",
    ] {
        let file = format!("# Octomap OcTree file\nid {id}\nsize 1\nres 0.1\ndata\n\0\0\0\0\0\0\0");
        match OcTree::from_ot(file.as_bytes()) {
            Err(octoslam::Error::UnsupportedTreeType(msg)) => assert!(msg.contains(id), "{msg}"),
            other => panic!("{id}: expected UnsupportedTreeType, got {other:?}"),
        }
    }
}

/// A tree of an absurd resolution (6e151 m, which the key space accepts) and a ray to a point
/// 7.6e28 m away: the walk's border parameters degenerate, and the ray walk's step bound ends
/// it (OctoMap's own loop would not end). Found by the `abi` fuzz target.
#[test]
fn a_degenerate_ray_walk_ends() {
    use octoslam::octree::{InsertOptions, OcTree};
    let mut tree = OcTree::new(5.997510367034166e151).unwrap();
    let origin = [282.7, -288.18, 282.7];
    let far = [7.56344e28, 56.54, 56.54];
    let stats = tree
        .try_insert_point_cloud(&[far], origin, &InsertOptions::default())
        .unwrap();
    assert_eq!(stats.occupied, 1);
}
