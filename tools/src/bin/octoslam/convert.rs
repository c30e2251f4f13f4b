//! `octoslam convert in.(bt|ot) [out.(ot|bt)]` — OctoMap's `convert_octree`: `.bt` input is read
//! with `readBinary` (and must hold more than one node), `.bt` output is written with
//! `writeBinary` (maximum likelihood + prune), anything else as `.ot`. Default output: `IN.ot`.

use std::path::PathBuf;

use octoslam::octree::OcTree;
use octoslam::{Error, Result};
use octoslam_tools::io::Outputs;

use crate::tree_file::{is_bt, named, read_bytes, write_file};

/// Arguments of `octoslam convert`.
#[derive(clap::Args)]
pub struct Args {
    /// Input tree (`.bt` or `.ot`).
    input: PathBuf,
    /// Output tree (`.bt` or `.ot`; default: input + `.ot`).
    output: Option<PathBuf>,
}

/// Runs the subcommand.
pub fn run(a: &Args) -> Result<()> {
    let output = a
        .output
        .clone()
        .unwrap_or_else(|| PathBuf::from(format!("{}.ot", a.input.display())));
    Outputs::new(&[&a.input]).add(&output, &[])?;
    println!("\nReading OcTree file\n===========================");
    let bytes = read_bytes(&a.input)?;
    let mut tree = if is_bt(&a.input) {
        let t = OcTree::from_bt(&bytes).map_err(named(&a.input))?;
        if t.size() <= 1 {
            return Err(named(&a.input)(Error::format(
                "Could not detect binary OcTree format in file.",
            )));
        }
        t
    } else {
        OcTree::from_ot(&bytes).map_err(named(&a.input))?
    };
    if is_bt(&output) {
        eprintln!("Writing binary (BonsaiTree) file");
        write_file(&output, &tree.write_bt())?;
    } else {
        eprintln!("Writing general OcTree file");
        write_file(&output, &tree.write_ot())?;
    }
    println!("Finished writing to {}", output.display());
    Ok(())
}
