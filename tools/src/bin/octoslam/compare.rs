//! `octoslam compare a.ot b.ot` — OctoMap's `compare_octrees`: expands both trees to full
//! resolution, checks equal resolution, leaf count and metric size, and prints the summed
//! per-leaf Kullback–Leibler divergence of tree 2's occupancy from tree 1's.

use std::path::PathBuf;

use octoslam::octree::io::format_g;
use octoslam::octree::{probability, OcTree};
use octoslam::{Error, Result};

use crate::tree_file::read_tree;

/// Arguments of `octoslam compare`.
#[derive(clap::Args)]
pub struct Args {
    /// First tree (reference).
    tree1: PathBuf,
    /// Second tree.
    tree2: PathBuf,
}

/// Runs the subcommand.
pub fn run(a: &Args) -> Result<()> {
    println!("\nReading octree files...");
    let mut t1 = read_tree(&a.tree1)?;
    let mut t2 = read_tree(&a.tree2)?;
    if (t1.resolution() - t2.resolution()).abs() > 1e-6 {
        return Err(Error::invalid("Tree resolutions don't match!"));
    }
    println!("Expanding octrees... ");
    t1.expand();
    t2.expand();
    let (n1, n2) = (t1.num_leaf_nodes(), t2.num_leaf_nodes());
    if n1 != n2 {
        return Err(Error::invalid(format!(
            "Octrees have different size: {n1}!={n2}"
        )));
    }
    println!("Expanded num. leafs: {n1}");
    let (s1, s2) = (t1.metric_size(), t2.metric_size());
    if (0..3).any(|i| (s1[i] - s2[i]).abs() > 1e-6) {
        return Err(Error::invalid(
            "Trees span over different volumes, results may be wrong",
        ));
    }
    println!("Comparing trees... ");
    println!("KLD: {}", format_g(kld_sum(&t1, &t2)?));
    Ok(())
}

/// Σ over tree 1's leaves of KL(p1 ‖ p2), with compare_octrees' special cases near 0 and 1.
fn kld_sum(t1: &OcTree, t2: &OcTree) -> Result<f64> {
    let mut sum = 0.0;
    for leaf in t1.iter_leafs(0) {
        let Some(n) = t2.search(leaf.key, 0) else {
            eprintln!("Could not find coordinate of 1st octree in 2nd octree");
            continue;
        };
        let p1 = probability(f64::from(leaf.value));
        let p2 = probability(f64::from(n.value));
        let kld = if p1 < 0.0001 {
            ((1.0 - p1) / (1.0 - p2)).ln() * (1.0 - p1)
        } else if p1 > 0.9999 {
            (p1 / p2).ln() * p1
        } else {
            0.0 + ((p1 / p2).ln() * p1 + ((1.0 - p1) / (1.0 - p2)).ln() * (1.0 - p1))
        };
        if kld.is_nan() {
            return Err(Error::NonFinite(format!("KLD is nan! KLD({p1},{p2})")));
        }
        sum += kld;
    }
    Ok(sum)
}
