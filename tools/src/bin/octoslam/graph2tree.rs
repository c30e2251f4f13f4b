//! `octoslam graph2tree` — OctoMap's `graph2tree`: inserts every scan of a ScanGraph into an
//! octree and writes `OUT.ot` (lossless), `OUT_ml.ot` (max likelihood + pruned) and `OUT`
//! (`.bt` via `writeBinary`), with the same options, file names and statistics.
//!
//! Beyond graph2tree: the tree's memory budget `--max-memory` (docs/design.md §17.6). A scan
//! whose rays or whose growth of the tree could exceed it stops the command with
//! [`Error::OverBudget`] naming the scan (kilometre-far end points end in an error within
//! a second, not in minutes of tracing and gigabytes).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

use octoslam::octree::io::{format_g, ScanGraph};
use octoslam::octree::octomath::{Pose6D, Quaternion};
use octoslam::octree::{InsertOptions, OcTree, OccupancyParams};
use octoslam::{Error, Result};

use octoslam_tools::io::{parse_bytes, Outputs};

use crate::tree_file::{named, read_bytes, write_file};

/// Arguments of `octoslam graph2tree` (graph2tree's single-dash spellings are accepted).
#[derive(clap::Args)]
pub struct Args {
    /// Input ScanGraph (`.graph`).
    #[arg(short = 'i')]
    input: PathBuf,
    /// Output `.bt`; `OUT.ot` and `OUT_ml.ot` are written beside it.
    #[arg(short = 'o')]
    output: PathBuf,
    /// Resolution (m).
    #[arg(long = "res", default_value_t = 0.1)]
    res: f64,
    /// Maximum range (m) for insertion; negative = unlimited.
    #[arg(short = 'm', default_value_t = -1.0, allow_negative_numbers = true)]
    max_range: f64,
    /// Insert only the first N scans.
    #[arg(short = 'n', default_value_t = -1, allow_negative_numbers = true)]
    max_scans: i64,
    /// Write `OUT.log` with the memory after each scan.
    #[arg(long = "log")]
    log: bool,
    /// Nodes are already in global coordinates (no transformation).
    #[arg(short = 'g')]
    global: bool,
    /// Maximum-likelihood compression after every scan.
    #[arg(long = "compressML")]
    compress_ml: bool,
    /// No effect (kept for compatibility; OctoMap warns too).
    #[arg(long = "compress")]
    compress: bool,
    /// Ray-by-ray insertion (`insertPointCloudRays`).
    #[arg(long = "simple")]
    simple: bool,
    /// Discretized insertion (one ray per endpoint cell).
    #[arg(long = "discretize")]
    discretize: bool,
    /// Clamping probabilities `p_min p_max`.
    #[arg(long = "clamping", num_args = 2, value_names = ["P_MIN", "P_MAX"])]
    clamping: Option<Vec<f64>>,
    /// Sensor model `p_miss p_hit`.
    #[arg(long = "sensor", num_args = 2, value_names = ["P_MISS", "P_HIT"])]
    sensor: Option<Vec<f64>>,
    /// Most bytes the tree and one scan's key sets may take (e.g. 512M, 8G).
    #[arg(long = "max-memory", default_value = "8G", value_parser = parse_bytes)]
    max_memory: u64,
}

const LONG_SPELLINGS: [&str; 8] = [
    "-res",
    "-log",
    "-compressML",
    "-compress",
    "-simple",
    "-discretize",
    "-clamping",
    "-sensor",
];

/// Turns graph2tree's `-res`-style options into clap's `--res` when the subcommand is
/// `graph2tree`.
pub fn rewrite_single_dash_options(argv: Vec<String>) -> Vec<String> {
    if argv.get(1).map(String::as_str) != Some("graph2tree") {
        return argv;
    }
    argv.into_iter()
        .map(|a| {
            if LONG_SPELLINGS.contains(&a.as_str()) {
                format!("-{a}")
            } else {
                a
            }
        })
        .collect()
}

fn sensor_params(a: &Args) -> Result<OccupancyParams> {
    let defaults = OccupancyParams::default();
    let (cmin, cmax) = match &a.clamping {
        Some(v) => (v[0], v[1]),
        None => (
            defaults.clamping_thres_min_prob(),
            defaults.clamping_thres_max_prob(),
        ),
    };
    let (miss, hit) = match &a.sensor {
        Some(v) => (v[0], v[1]),
        None => (defaults.prob_miss(), defaults.prob_hit()),
    };
    if cmin >= cmax || cmin < 0.0 || cmax > 1.0 {
        return Err(Error::invalid(format!(
            "Error in clamping values:  0.0 <= [{cmin}] < [{cmax}] <= 1.0"
        )));
    }
    if miss >= hit || miss < 0.0 || hit > 1.0 {
        return Err(Error::invalid(format!(
            "Error in sensor model (hit/miss prob.):  0.0 <= [{miss}] < [{hit}] <= 1.0"
        )));
    }
    let mut p = defaults;
    p.set_clamping_thres_min(cmin)?;
    p.set_clamping_thres_max(cmax)?;
    p.set_prob_hit(hit)?;
    p.set_prob_miss(miss)?;
    Ok(p)
}

/// graph2tree's transformation: points into the global frame, pose := (sensor origin, identity).
fn to_global(graph: &mut ScanGraph) {
    for node in &mut graph.nodes {
        let frame = node.pose;
        let sensor = frame.inv().transform(frame.trans);
        for p in &mut node.points {
            *p = frame.transform(*p);
        }
        node.pose = Pose6D::new(frame.transform(sensor), Quaternion::IDENTITY);
    }
}

/// ScanGraph `getNumPoints(max_id)`: points of the nodes up to the one with id `max_id`.
fn num_points(graph: &ScanGraph, max_id: u32) -> usize {
    let mut n = 0;
    for node in &graph.nodes {
        n += node.points.len();
        if max_id > 0 && node.id == max_id {
            break;
        }
    }
    n
}

/// Runs the subcommand.
pub fn run(a: &Args) -> Result<()> {
    if a.res <= 0.0 || !a.res.is_finite() {
        return Err(Error::invalid("Resolution must be positive"));
    }
    let params = sensor_params(a)?;
    if a.compress {
        eprintln!("Argument -compress no longer has an effect, incremental pruning is done during each insertion.");
    }
    check_outputs(a)?;
    println!("\nReading Graph file\n===========================");
    let mut graph = ScanGraph::from_bytes(&read_bytes(&a.input)?).map_err(named(&a.input))?;
    let npoints = if a.max_scans > 0 {
        let n = num_points(&graph, (a.max_scans - 1) as u32);
        println!("\n Data points in graph up to scan {}: {n}", a.max_scans);
        n
    } else {
        let n = num_points(&graph, u32::MAX);
        println!("\n Data points in graph: {n}");
        n
    };
    if !a.global {
        to_global(&mut graph);
    }
    println!("\nCreating tree\n===========================");
    let mut tree = OcTree::new(a.res)?;
    *tree.params_mut() = params;
    tree.set_max_memory_bytes(a.max_memory);
    let start = Instant::now();
    let log = insert_scans(a, &graph, &mut tree, npoints)?;
    let secs = start.elapsed().as_secs_f64();
    if let Some(text) = log {
        write_file(&with_suffix(&a.output, ".log"), text.as_bytes())?;
    }
    println!("\nDone building tree.\n");
    println!("time to insert scans: {} sec", format_g(secs));
    let per = secs / (npoints as f64 / 100000.0);
    println!(
        "time to insert 100.000 points took: {} sec (avg)\n",
        format_g(per)
    );
    write_outputs(a, &mut tree)
}

fn insert_scans(
    a: &Args,
    graph: &ScanGraph,
    tree: &mut OcTree,
    npoints: usize,
) -> Result<Option<String>> {
    let mut log = a.log.then(|| {
        let comp = if a.compress_ml { 2 } else { 1 };
        format!(
            "# Memory of processing {} over time\n# Resolution: {}; compression: {comp}; scan endpoints: {npoints}\n# [scan number] [bytes octree] [bytes full 3D grid]\n",
            a.input.display(),
            format_g(a.res)
        )
    });
    let total = graph.nodes.len();
    let opts = InsertOptions {
        max_range: a.max_range,
        lazy: false,
        discretize: a.discretize,
    };
    for (i, node) in graph.nodes.iter().enumerate() {
        let current = i + 1;
        let of = if a.max_scans > 0 {
            a.max_scans as usize
        } else {
            total
        };
        print!("({current}/{of}) ");
        let inserted = if a.simple {
            tree.try_insert_point_cloud_rays(&node.points, node.pose.trans, false)
                .map(|_| ())
        } else {
            tree.try_insert_point_cloud(&node.points, node.pose.trans, &opts)
                .map(|_| ())
        };
        inserted.map_err(|e| match e {
            Error::OverBudget(m) => Error::OverBudget(format!("scan {current}: {m}")),
            other => other,
        })?;
        if a.compress_ml {
            tree.to_max_likelihood();
            tree.prune();
        }
        if let Some(l) = log.as_mut() {
            let _ = writeln!(
                l,
                "{current} {} {}",
                tree.memory_usage(),
                tree.memory_full_grid()
            );
        }
        if a.max_scans > 0 && current == a.max_scans as usize {
            break;
        }
    }
    Ok(log)
}

/// `OUT`, `OUT.ot`, `OUT_ml.ot` (and `OUT.log`) checked against the input before any work.
fn check_outputs(a: &Args) -> Result<()> {
    let mut outputs = Outputs::new(&[&a.input]);
    outputs.add(&a.output, &[])?;
    outputs.add(&with_suffix(&a.output, ".ot"), &[])?;
    outputs.add(&with_suffix(&a.output, "_ml.ot"), &[])?;
    if a.log {
        outputs.add(&with_suffix(&a.output, ".log"), &[])?;
    }
    Ok(())
}

fn with_suffix(path: &Path, suffix: &str) -> PathBuf {
    PathBuf::from(format!("{}{suffix}", path.display()))
}

/// graph2tree's statistics block.
pub fn print_statistics(tree: &OcTree) {
    let thresholded = tree.num_thresholded_nodes();
    let other = tree.size() - thresholded;
    let mem = tree.memory_usage();
    let grid = tree.memory_full_grid();
    let mb = |b: f64| format_g(b / (1024.0 * 1024.0));
    println!(
        "Tree size: {} nodes ({} leafs). {thresholded} nodes thresholded, {other} other",
        tree.size(),
        tree.num_leaf_nodes()
    );
    println!("Memory: {mem} byte ({} MB)", mb(mem as f64));
    println!("Full grid: {grid} byte ({} MB)", mb(grid as f64));
    let s = tree.metric_size();
    println!(
        "Size: {} x {} x {} m^3\n",
        format_g(s[0]),
        format_g(s[1]),
        format_g(s[2])
    );
}

fn write_outputs(a: &Args, tree: &mut OcTree) -> Result<()> {
    let ot = with_suffix(&a.output, ".ot");
    let ml = with_suffix(&a.output, "_ml.ot");
    println!("Pruned tree (lossless compression)\n===========================");
    print_statistics(tree);
    write_file(&ot, &tree.write_ot())?;
    println!("Pruned max-likelihood tree (lossy compression)\n===========================");
    tree.to_max_likelihood();
    tree.prune();
    print_statistics(tree);
    println!("\nWriting tree files\n===========================");
    write_file(&ml, &tree.write_ot())?;
    println!("Full Octree (pruned) written to {}", ot.display());
    println!(
        "Full Octree (max.likelihood, pruned) written to {}",
        ml.display()
    );
    write_file(&a.output, &tree.write_bt())?;
    println!("Bonsai tree written to {}\n", a.output.display());
    Ok(())
}
