//! Hostile `.graph` bytes: ≥ 10,000 mutations of a valid file (every truncation, random bit
//! flips and byte overwrites, huge counts). Reading must return `Ok` or `Err`, never panic, and
//! never make an allocation that the input's size does not justify.

use octoslam::octree::io::ScanGraph;
use octoslam::octree::octomath::Pose6D;
use octoslam::Error;
use rand::{Rng, SeedableRng};

use super::alloc_probe::peak_of;

/// Largest single allocation allowed while reading `len` bytes from a slice.
fn slice_budget(len: usize) -> usize {
    4 * len + 4096
}
/// Largest single allocation allowed while reading from a stream (capacity grows with data).
const STREAM_BUDGET: usize = 1 << 20;

fn valid_graph() -> Vec<u8> {
    let mut g = ScanGraph::new();
    g.add_node(vec![[1.0, 2.0, 3.0], [-4.0, 0.5, 1e-3]], Pose6D::IDENTITY);
    g.add_node(vec![], Pose6D::from_xyz_rpy(1.0, 0.0, -0.5, 0.1, 0.2, 0.3));
    g.add_node(
        vec![[0.0; 3]; 3],
        Pose6D::from_xyz_rpy(-2.0, 3.0, 0.5, -1.0, 0.5, 3.0),
    );
    g.connect_previous();
    g.edges.insert(0, g.edges[0].clone());
    g.to_bytes().unwrap()
}

/// Reads `bytes` both ways; checks the allocation budget and that an `Ok` graph re-encodes.
fn probe(bytes: &[u8]) -> bool {
    let (from_slice, peak) = peak_of(|| ScanGraph::from_bytes(bytes));
    assert!(
        peak <= slice_budget(bytes.len()),
        "slice read allocated {peak} B for {} B",
        bytes.len()
    );
    let (from_stream, peak) = peak_of(|| ScanGraph::read_from(bytes));
    assert!(peak <= STREAM_BUDGET, "stream read allocated {peak} B");
    match (&from_slice, &from_stream) {
        (Ok(a), Ok(b)) => {
            let out = a.to_bytes().expect("a graph that was read can be written");
            assert_eq!(out, b.to_bytes().unwrap());
            assert_eq!(
                ScanGraph::from_bytes(&out).unwrap().to_bytes().unwrap(),
                out
            );
        }
        (Err(Error::Format(_)), Err(Error::Format(_))) => {}
        other => panic!("slice and stream readers disagree: {other:?}"),
    }
    from_slice.is_ok()
}

#[test]
fn every_truncation_is_a_format_error() {
    let bytes = valid_graph();
    for len in 0..bytes.len() {
        assert!(!probe(&bytes[..len]), "prefix of {len} B was accepted");
    }
    assert!(probe(&bytes));
}

#[test]
fn random_mutations_never_panic() {
    let bytes = valid_graph();
    let mut rng = rand::rngs::StdRng::seed_from_u64(0x0c70_5a7a);
    let mut accepted = 0;
    for round in 0..10_000 {
        let mut m = bytes.clone();
        for _ in 0..rng.random_range(1..=4) {
            let at = rng.random_range(0..m.len());
            if round % 2 == 0 {
                m[at] ^= 1 << rng.random_range(0..8);
            } else {
                m[at] = rng.random();
            }
        }
        if round % 7 == 0 {
            m.truncate(rng.random_range(0..=m.len()));
        }
        accepted += usize::from(probe(&m));
    }
    // Flips in coordinates, tags and weights are harmless, so many mutants must still read.
    assert!(accepted > 1000, "only {accepted} mutants were readable");
}

#[test]
fn huge_counts_are_not_trusted() {
    let bytes = valid_graph();
    // Offsets of every count field: nodes, each node's points, edges.
    let point_counts = [4, 4 + 4 + 2 * 28 + 68, 4 + 2 * (4 + 68) + 2 * 28];
    let edge_count = 4 + 3 * 72 + 5 * 28;
    for at in [
        0,
        point_counts[0],
        point_counts[1],
        point_counts[2],
        edge_count,
    ] {
        for count in [u32::MAX, 0x8000_0000, 0x0100_0000, 10_000, 4] {
            let mut m = bytes.clone();
            m[at..at + 4].copy_from_slice(&count.to_le_bytes());
            probe(&m);
            m.truncate(at + 4);
            assert!(!probe(&m));
        }
    }
}

#[test]
fn ascii_log_and_point_text_survive_garbage() {
    let log = super::fixture("log2graph_random.log");
    let mut rng = rand::rngs::StdRng::seed_from_u64(7);
    for _ in 0..2_000 {
        let mut m = log.clone();
        for _ in 0..rng.random_range(1..=8) {
            let at = rng.random_range(0..m.len());
            m[at] = rng.random();
        }
        let _ = ScanGraph::from_plain_ascii(&m);
        let _ = octoslam::octree::io::parse_points(&m);
    }
}
