//! Integration tests for OctoMap's `.graph` format, `log2graph`'s text log, `x y z` point clouds
//! and the octomath pose arithmetic, against files and bit patterns from Debian's OctoMap 1.9.7
//! (origins in `tests/data/README.md`). One binary, one module per topic.

#[path = "graph_io/alloc_probe.rs"]
mod alloc_probe;
#[path = "graph_io/files.rs"]
mod files;
#[path = "graph_io/hostile.rs"]
mod hostile;
#[path = "graph_io/octomath_vectors.rs"]
mod octomath_vectors;
#[path = "graph_io/parse_vectors.rs"]
mod parse_vectors;
#[path = "graph_io/pose_vectors.rs"]
mod pose_vectors;
#[path = "graph_io/props.rs"]
mod props;

/// A fixture from `tests/data/`.
fn fixture(name: &str) -> Vec<u8> {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(name);
    std::fs::read(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}
