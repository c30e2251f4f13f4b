//! `octoslam`: the command-line program.
//!
//! Subcommands mirroring Debian's octomap-tools (same arguments, same output files):
//! `graph2tree`, `convert` (= `convert_octree`), `compare` (= `compare_octrees`), plus `info`
//! and `view` (a 3D picture of a tree).
//!
//! SLAM subcommands: `sim` (a simulated flight → bag), `run` (replay a bag or CARMEN log),
//! `eval` (trajectory metrics), `demo` (the paper's Fig. 2 experiment with a report folder),
//! `bench-accuracy` (the accuracy matrix: worlds × sensors × pilots × held-out seeds),
//! `sdf-view` (pictures of a signed-distance map file), `soak` (a long simulated flight:
//! memory and time per scan).

mod bench_accuracy;
mod compare;
mod convert;
mod demo;
mod eval;
mod eval_map;
mod graph2tree;
mod info;
mod run;
mod sdf_view;
mod sim;
mod soak;
mod tree_file;
mod view;

use clap::{Parser, Subcommand};

/// OctoSLAM and OctoMap-compatible octree tools.
#[derive(Parser)]
#[command(name = "octoslam", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Insert a ScanGraph into an octree (OctoMap's `graph2tree`, same options and files).
    Graph2tree(graph2tree::Args),
    /// Convert between .bt and .ot (OctoMap's `convert_octree`).
    Convert(convert::Args),
    /// Print the KL divergence between two .ot trees (OctoMap's `compare_octrees`).
    Compare(compare::Args),
    /// Print a tree's statistics.
    Info(info::Args),
    /// Render a tree's occupied voxels in 3D (shaded by height) to a PNG.
    View(view::Args),
    /// Simulate a flight through a built-in world and record it as a ROS 1 bag.
    Sim(sim::Args),
    /// Score an estimated trajectory against a ground truth or a CARMEN corrected log.
    Eval(eval::Args),
    /// Replay a bag or a CARMEN log through the SLAM: trajectory, map, summary.
    Run(run::Args),
    /// The paper's simulated experiment (Fig. 2) on built-in data: table and report folder.
    Demo(demo::Args),
    /// Pictures of a signed-distance map file: a slice from above, the height field, the
    /// zero crossing as .bt.
    SdfView(sdf_view::Args),
    /// The accuracy matrix: worlds × sensors × pilots × seeds, 3D map vs 2D map, with tables,
    /// CSV and plots.
    BenchAccuracy(bench_accuracy::Args),
    /// A long simulated 40 Hz flight in-process: memory and time per scan as CSV.
    Soak(soak::Args),
}

fn main() {
    let argv = graph2tree::rewrite_single_dash_options(std::env::args().collect());
    let cli = Cli::parse_from(argv);
    let result = match cli.command {
        Command::Graph2tree(a) => graph2tree::run(&a),
        Command::Convert(a) => convert::run(&a),
        Command::Compare(a) => compare::run(&a),
        Command::Info(a) => info::run(&a),
        Command::View(a) => view::run(&a),
        Command::Sim(a) => sim::run(&a),
        Command::Eval(a) => eval::run(&a),
        Command::Run(a) => run::run(&a),
        Command::Demo(a) => demo::run(&a),
        Command::SdfView(a) => sdf_view::run(&a),
        Command::BenchAccuracy(a) => bench_accuracy::run(&a),
        Command::Soak(a) => soak::run(&a),
    };
    if let Err(e) = result {
        eprintln!("octoslam: error: {e}");
        std::process::exit(1);
    }
}
