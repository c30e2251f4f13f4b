//! `octoslam compare a.ot b.ot` — OctoMap's `compare_octrees`: expands both trees to full
//! resolution, checks equal resolution, leaf count and metric size, and prints the summed
//! per-leaf Kullback–Leibler divergence of tree 2's occupancy from tree 1's.
//!
//! A pruned leaf at depth d expands into a full subtree of (8^(17−d) − 8)/7 nodes: before
//! expanding, both trees' expanded size (8 bytes a node, [`BLOCK_BYTES`] per block of eight)
//! must fit in `--max-memory`, else the command stops with [`Error::OverBudget`] (a tree whose
//! root is one pruned leaf would expand to 2⁴⁸ nodes).

use std::path::PathBuf;

use octoslam::octree::io::format_g;
use octoslam::octree::{probability, OcTree, BLOCK_BYTES};
use octoslam::{Error, Result};
use octoslam_tools::io::parse_bytes;

use crate::tree_file::read_tree;

/// Arguments of `octoslam compare`.
#[derive(clap::Args)]
pub struct Args {
    /// First tree (reference).
    tree1: PathBuf,
    /// Second tree.
    tree2: PathBuf,
    /// Most bytes the two expanded trees may take (e.g. 512M, 8G).
    #[arg(long, default_value = "8G", value_parser = parse_bytes)]
    max_memory: u64,
}

/// Bytes `tree` takes once expanded to full resolution (module docs).
pub fn expanded_bytes(tree: &OcTree) -> u128 {
    let histogram = tree.leaf_depth_histogram();
    let nodes: u128 = (0..=16)
        .map(|d| {
            let below = (8u128.pow(17 - d as u32) - 8) / 7;
            histogram[d] as u128 * below
        })
        .sum();
    (tree.size() as u128 + nodes) * u128::from(BLOCK_BYTES) / 8
}

/// Refuses to expand trees beyond `max_memory` bytes together.
fn check_expansion(t1: &OcTree, t2: &OcTree, max_memory: u64) -> Result<()> {
    let bytes = expanded_bytes(t1) + expanded_bytes(t2);
    if bytes > u128::from(max_memory) {
        return Err(Error::OverBudget(format!(
            "the trees expanded to full resolution would take {bytes} bytes, over --max-memory \
             {max_memory}"
        )));
    }
    Ok(())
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
    check_expansion(&t1, &t2, a.max_memory)?;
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

#[cfg(test)]
mod tests {
    use super::*;
    use octoslam::octree::OcTreeKey;

    #[test]
    fn expansion_is_counted_and_refused_over_the_budget() {
        let mut tree = OcTree::new(0.1).unwrap();
        for i in 0..8u16 {
            let key = OcTreeKey([32768 + (i & 1), 32768 + (i >> 1 & 1), 32768 + (i >> 2)]);
            tree.set_node_value(key, 2.0, false).unwrap();
        }
        let full = expanded_bytes(&tree);
        tree.prune();
        assert_eq!(tree.size(), 16, "the eight leaves became one at depth 15");
        assert_eq!(
            expanded_bytes(&tree),
            full,
            "expanding gives back the eight leaves"
        );
        assert_eq!(full, 24 * 8);
        assert!(check_expansion(&tree, &tree, 1 << 20).is_ok());
        let e = check_expansion(&tree, &tree, 100).unwrap_err();
        assert!(matches!(e, Error::OverBudget(_)), "{e}");
        assert!(e.to_string().contains("--max-memory"), "{e}");
    }
}
