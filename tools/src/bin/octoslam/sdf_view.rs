//! `octoslam sdf-view MAP.sdf --png OUT.png [--z H] [--height-field OUT.png] [--bt OUT.bt]` —
//! pictures of a signed-distance map file (docs/design.md §18.6): a slice seen from above
//! (diverging colours for the distance, grey unknown, the zero crossing in black), for a 2D map
//! or on request the distance as a surface over x, y, and the zero crossing as `.bt` (§18.8).
//! `octoslam run --sdf-png` and the demo draw the same pictures.

use std::path::{Path, PathBuf};

use octoslam::sdf::load_sdf;
use octoslam::slam::SdfMapRef;
use octoslam::Result;
use octoslam_tools::io::{replace_with, Outputs};
use octoslam_tools::report::{write_sdf_height_field, write_sdf_slice, DistanceField};

use crate::eval::with_path;

/// Arguments of `octoslam sdf-view`.
#[derive(clap::Args)]
pub struct Args {
    /// The signed-distance map (`.sdf`, as `octoslam run --sdf-map` writes it).
    map: PathBuf,
    /// The slice seen from above.
    #[arg(long, value_name = "OUT.png")]
    png: Option<PathBuf>,
    /// The height-field view: the distance as a surface over x, y.
    #[arg(long, value_name = "OUT.png")]
    height_field: Option<PathBuf>,
    /// Height of a 3D map's slice (m; default: the layer with the most known voxels).
    #[arg(long)]
    z: Option<f64>,
    /// The zero crossing as an OctoMap tree.
    #[arg(long, value_name = "OUT.bt")]
    bt: Option<PathBuf>,
}

/// Picture size (pixels).
pub const PICTURE: (u32, u32) = (900, 800);

/// The height of the 3D layer with the most known voxels (m; 0 for a 2D map or none).
pub fn busiest_layer(map: SdfMapRef<'_>) -> f64 {
    let SdfMapRef::ThreeD(m) = map else {
        return 0.0;
    };
    let Some(level) = m.level(0) else { return 0.0 };
    let mut counts = std::collections::BTreeMap::<i64, usize>::new();
    for (index, _) in level.known_voxels() {
        *counts.entry(index[2]).or_default() += 1;
    }
    let best = counts
        .iter()
        .max_by_key(|(k, n)| (**n, -**k))
        .map(|(k, _)| *k);
    best.map_or(0.0, |k| (k as f64 + 0.5) * level.params().resolution)
}

/// Draws the slice at `z` (default [`busiest_layer`]) to `png` and, if given, the height field
/// to `height`; returns a line for the summary.
///
/// # Errors
/// An empty slice, or a file that cannot be written.
pub fn draw(
    map: SdfMapRef<'_>,
    z: Option<f64>,
    png: Option<&Path>,
    height: Option<&Path>,
) -> Result<String> {
    let z = z.unwrap_or_else(|| busiest_layer(map));
    let field = DistanceField::from_sdf(map, z)?;
    let dims = if matches!(map, SdfMapRef::TwoD(_)) {
        "2D".to_string()
    } else {
        format!("3D at z = {z:.2} m")
    };
    let mut note = format!("sdf slice ({dims}): {} known cells", field.known());
    if let Some(path) = png {
        let title = format!("signed distance, {dims} (τ = {:.2} m)", field.truncation);
        let mut n = 0;
        replace_with(path, |tmp| {
            n = write_sdf_slice(tmp, &title, &field, PICTURE)?;
            Ok(())
        })
        .map_err(with_path(path))?;
        note.push_str(&format!(
            ", {n} zero-crossing segments → {}",
            path.display()
        ));
    }
    if let Some(path) = height {
        let title = format!("signed distance over x, y ({dims})");
        let mut n = 0;
        replace_with(path, |tmp| {
            n = write_sdf_height_field(tmp, &title, &field, PICTURE)?;
            Ok(())
        })
        .map_err(with_path(path))?;
        note.push_str(&format!(
            ", height field of {n} patches → {}",
            path.display()
        ));
    }
    Ok(note)
}

/// Runs the subcommand.
pub fn run(a: &Args) -> Result<()> {
    let mut outputs = Outputs::new(std::slice::from_ref(&a.map));
    for p in [&a.png, &a.height_field].into_iter().flatten() {
        outputs.add(p, &["png"])?;
    }
    if let Some(p) = &a.bt {
        outputs.add(p, &["bt"])?;
    }
    let loaded = load_sdf(&a.map).map_err(with_path(&a.map))?;
    let map = SdfMapRef::from(&loaded);
    let note = draw(map, a.z, a.png.as_deref(), a.height_field.as_deref())?;
    println!("{note}");
    if let Some(path) = &a.bt {
        let mut tree = map.surface_octree()?;
        replace_with(path, |tmp| Ok(std::fs::write(tmp, tree.write_bt())?))
            .map_err(with_path(path))?;
        println!("zero crossing: {} nodes → {}", tree.size(), path.display());
    }
    Ok(())
}
