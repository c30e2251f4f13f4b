//! `octoslam view TREE --out view.png` — a 3D picture of a tree's occupied voxels: cubes
//! coloured by height under an orthographic camera (isometric by default, or `--azimuth` /
//! `--elevation`), optionally with a TUM trajectory on top.

use std::path::PathBuf;

use octoslam::{Error, Result};
use octoslam_tools::io::{read_tum_file, Outputs};
use octoslam_tools::report::{write_map_view, Camera, MapView};

use crate::tree_file::{named, read_tree};

/// Arguments of `octoslam view`.
#[derive(clap::Args)]
pub struct Args {
    /// Tree file (`.bt` or `.ot`).
    tree: PathBuf,
    /// The PNG to write.
    #[arg(long)]
    out: PathBuf,
    /// Direction the camera looks from, about z from +x towards +y (deg); default: isometric.
    #[arg(long, default_value_t = Camera::ISOMETRIC.azimuth_deg, allow_hyphen_values = true)]
    azimuth: f64,
    /// Height of the camera direction above the x/y plane (deg); default: isometric.
    #[arg(long, default_value_t = Camera::ISOMETRIC.elevation_deg, allow_hyphen_values = true)]
    elevation: f64,
    /// A TUM trajectory (`t x y z qx qy qz qw`) drawn over the voxels.
    #[arg(long)]
    trajectory: Option<PathBuf>,
    /// Image width (pixels).
    #[arg(long, default_value_t = 1024)]
    width: u32,
    /// Image height (pixels).
    #[arg(long, default_value_t = 768)]
    height: u32,
}

/// Runs the subcommand.
pub fn run(a: &Args) -> Result<()> {
    if !(64..=8192).contains(&a.width) || !(64..=8192).contains(&a.height) {
        return Err(Error::invalid(format!(
            "image size {} x {} pixels (64 … 8192 each)",
            a.width, a.height
        )));
    }
    let mut inputs = vec![a.tree.clone()];
    inputs.extend(a.trajectory.iter().cloned());
    Outputs::new(&inputs).add(&a.out, &["png"])?;
    let tree = read_tree(&a.tree)?;
    let mut trajectories = Vec::new();
    if let Some(path) = &a.trajectory {
        let poses = read_tum_file(path).map_err(named(path))?;
        let line = poses
            .iter()
            .map(|p| p.pose.translation.vector.into())
            .collect();
        trajectories.push(line);
    }
    let view = MapView {
        title: a.tree.display().to_string(),
        tree: &tree,
        camera: Camera {
            azimuth_deg: a.azimuth,
            elevation_deg: a.elevation,
        },
        trajectories,
    };
    let stats = write_map_view(&a.out, &view, (a.width, a.height))?;
    println!(
        "wrote {} ({} x {} pixels): {} occupied voxels, z {:.3} … {:.3} m",
        a.out.display(),
        a.width,
        a.height,
        stats.voxels,
        stats.z_range.0,
        stats.z_range.1
    );
    Ok(())
}
