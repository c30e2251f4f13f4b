//! `octoslam info TREE` — a tree's statistics: nodes, leaves, occupied/free leaves, leaves per
//! depth, metric extent, OctoMap's `memoryUsage()` and the bytes octoslam really holds.

use std::path::PathBuf;

use octoslam::octree::io::format_g;
use octoslam::Result;

use crate::tree_file::read_tree;

/// Arguments of `octoslam info`.
#[derive(clap::Args)]
pub struct Args {
    /// Tree file (`.bt` or `.ot`).
    tree: PathBuf,
}

fn g3(v: [f64; 3]) -> String {
    format!(
        "({}, {}, {})",
        format_g(v[0]),
        format_g(v[1]),
        format_g(v[2])
    )
}

/// Runs the subcommand.
pub fn run(a: &Args) -> Result<()> {
    let t = read_tree(&a.tree)?;
    let leafs = t.num_leaf_nodes();
    let (occ, free) = t.occupied_free_leafs();
    println!("file: {}", a.tree.display());
    println!("resolution: {} m", format_g(t.resolution()));
    println!(
        "nodes: {} ({} leafs, {} inner)",
        t.size(),
        leafs,
        t.size() - leafs
    );
    println!("leafs: {occ} occupied, {free} free");
    println!("leafs per depth:");
    for (d, n) in t
        .leaf_depth_histogram()
        .iter()
        .enumerate()
        .filter(|(_, &n)| n > 0)
    {
        println!(
            "  depth {d:2} ({} m): {n}",
            format_g(t.key_space().node_size(d as u8))
        );
    }
    let (lo, hi) = t.metric_bounds();
    println!("metric min: {}  max: {}", g3(lo), g3(hi));
    let s = t.metric_size();
    println!(
        "metric size: {} x {} x {} m^3",
        format_g(s[0]),
        format_g(s[1]),
        format_g(s[2])
    );
    let mem = t.memory_usage();
    println!(
        "memoryUsage (OctoMap formula): {mem} byte ({} MB)",
        format_g(mem as f64 / (1024.0 * 1024.0))
    );
    let real = t.heap_bytes();
    let per_node = if t.size() > 0 {
        real as f64 / t.size() as f64
    } else {
        0.0
    };
    println!(
        "octoslam real memory: {real} byte ({} bytes per node)",
        format_g(per_node)
    );
    Ok(())
}
