//! Inserts OctoMap's `scan.dat` sample (88,206 points, one 3D sweep from the origin) at a given
//! resolution and prints time, nodes and bytes per node.
//!
//! `cargo run --release --example scan_dat -- 0.05`

use std::io::Read;
use std::time::Instant;

use octoslam::octree::{InsertOptions, OcTree, Point3f};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let res: f64 = std::env::args()
        .nth(1)
        .map(|s| s.parse())
        .transpose()?
        .unwrap_or(0.1);
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/scan.dat.bz2");
    let mut text = String::new();
    bzip2::read::BzDecoder::new(std::fs::File::open(path)?).read_to_string(&mut text)?;
    let v: Vec<f32> = text
        .split_whitespace()
        .map_while(|t| t.parse().ok())
        .collect();
    let cloud: Vec<Point3f> = v.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect();
    let mut tree = OcTree::new(res)?;
    let t0 = Instant::now();
    let stats = tree.insert_point_cloud(&cloud, [0.0; 3], &InsertOptions::default());
    let secs = t0.elapsed().as_secs_f64();
    println!(
        "scan.dat @ {res} m: {} points, {} free + {} occupied keys; insertPointCloud {secs:.3} s",
        cloud.len(),
        stats.free,
        stats.occupied,
    );
    println!(
        "{} nodes, {} B real ({:.2} B/node), memoryUsage {} B",
        tree.size(),
        tree.heap_bytes(),
        tree.heap_bytes() as f64 / tree.size() as f64,
        tree.memory_usage()
    );
    Ok(())
}
