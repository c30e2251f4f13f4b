//! OctoMap's own files: `log2graph` outputs reproduced byte for byte, `spherical_scan.graph`
//! round-tripped, `scan.dat.bz2` read, and `Pointcloud::read`'s number parsing.

use std::io::BufReader;

use octoslam::octree::io::{load_points, parse_points, read_points_bz2, ScanGraph};
use octoslam::octree::octomath::{Pose6D, Quaternion};

use super::fixture;
use super::parse_vectors::PARSE_CASES;

#[test]
fn log2graph_example_is_byte_identical() {
    let graph = ScanGraph::from_plain_ascii(&fixture("log2graph_example.log")).unwrap();
    assert_eq!(graph.nodes.len(), 2);
    assert_eq!(
        graph.nodes[0].points,
        vec![[1.0, 0.0, 0.0], [2.0, 0.0, 0.0]]
    );
    // The last line "3 3 3" has no newline: OctoMap drops it.
    assert_eq!(graph.nodes[1].points, vec![[1.0, 1.0, 1.0]]);
    assert_eq!(graph.edges.len(), 1);
    assert_eq!(
        graph.to_bytes().unwrap(),
        fixture("log2graph_example.graph")
    );
}

#[test]
fn log2graph_random_log_is_byte_identical() {
    // Comments, space-led lines, tabs, CRLF, `+1e+01`/`.5` numbers, gimbal-lock and ±π poses.
    let graph = ScanGraph::from_plain_ascii(&fixture("log2graph_random.log")).unwrap();
    assert_eq!(graph.nodes.len(), 12);
    assert_eq!(graph.edges.len(), 11);
    assert_eq!(graph.to_bytes().unwrap(), fixture("log2graph_random.graph"));
    let from_stream = ScanGraph::read_plain_ascii(&fixture("log2graph_random.log")[..]).unwrap();
    assert_eq!(
        from_stream.to_bytes().unwrap(),
        fixture("log2graph_random.graph")
    );
}

#[test]
fn golden_graphs_round_trip_byte_identical() {
    for name in [
        "log2graph_example.graph",
        "log2graph_random.graph",
        "spherical_scan.graph",
    ] {
        let bytes = fixture(name);
        let graph = ScanGraph::from_bytes(&bytes).unwrap();
        assert_eq!(graph.to_bytes().unwrap(), bytes, "{name}");
        let mut out = Vec::new();
        graph.write_to(&mut out).unwrap();
        assert_eq!(out, bytes, "{name}");
    }
}

#[test]
fn spherical_scan_graph_contents() {
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/spherical_scan.graph");
    let file = BufReader::new(std::fs::File::open(path).unwrap());
    let graph = ScanGraph::read_from(file).unwrap();
    assert_eq!(
        graph,
        ScanGraph::from_bytes(&fixture("spherical_scan.graph")).unwrap()
    );
    assert_eq!(graph.nodes.len(), 1);
    assert!(graph.edges.is_empty());
    let node = &graph.nodes[0];
    assert_eq!((node.points.len(), node.id), (10201, 0));
    assert_eq!(
        node.pose,
        Pose6D::new([1.0, 0.0, -0.5], Quaternion::IDENTITY)
    );
    assert_eq!(graph.to_bytes().unwrap().len(), 285_708);
}

#[test]
fn scan_dat_bz2_matches_the_spec_summary() {
    let points = read_points_bz2(&fixture("scan.dat.bz2")[..]).unwrap();
    assert_eq!(points.len(), 88_206);
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/scan.dat.bz2");
    assert_eq!(load_points(dir).unwrap(), points);
    let (mut lo, mut hi) = ([f32::MAX; 3], [f32::MIN; 3]);
    for p in &points {
        for i in 0..3 {
            lo[i] = lo[i].min(p[i]);
            hi[i] = hi[i].max(p[i]);
        }
    }
    // docs/octomap-compat.md §13.1: x -0.08..27.16, y -15.10..16.46, z -1.04..10.11
    // (printed to 2 decimals).
    let expect = [(-0.08, 27.16), (-15.10, 16.46), (-1.04, 10.11)];
    for (i, (l, h)) in expect.into_iter().enumerate() {
        assert!(
            (lo[i] - l).abs() < 0.006 && (hi[i] - h).abs() < 0.006,
            "{lo:?} {hi:?}"
        );
    }
}

#[test]
fn number_parsing_matches_libstdcxx() {
    let mut bad = Vec::new();
    for (text, expect) in PARSE_CASES {
        let ours: Vec<[u32; 3]> = parse_points(text)
            .iter()
            .map(|p| p.map(f32::to_bits))
            .collect();
        if ours != *expect {
            bad.push(format!(
                "{:?}: ours {ours:x?}, octomap {expect:x?}",
                String::from_utf8_lossy(text)
            ));
        }
    }
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}
