//! `octoslam eval … --map M.(bt|ot|sdf) --world NAME` — scores a map against a built-in
//! world's true surface with the demo's measures (precision, recall, mean surface distance;
//! `octoslam_tools::eval::map_quality`): an octree as it is, a signed-distance map (docs/design.md
//! §18.6) by its zero crossing (§18.8). Without the flight's beams the recall counts every
//! surface sample of the world, seen or not, so it compares maps of one flight only.

use std::path::Path;

use octoslam::octree::OcTree;
use octoslam::sdf::load_sdf;
use octoslam::slam::SdfMapRef;
use octoslam::{Error, Result};
use octoslam_tools::eval::{map_quality, voxel_tolerance, SurfaceReference};
use octoslam_tools::sim::World;

use crate::demo::surface::SAMPLE_SPACING;
use crate::eval::with_path;

/// The map at `path` as an octree: `.bt` / `.ot` as stored, `.sdf` its zero crossing.
fn map_tree(path: &Path) -> Result<(OcTree, &'static str)> {
    let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("");
    match ext.to_ascii_lowercase().as_str() {
        "sdf" => {
            let map = load_sdf(path).map_err(with_path(path))?;
            let tree = SdfMapRef::from(&map).surface_octree()?;
            Ok((tree, "the signed-distance map's zero crossing"))
        }
        "bt" | "ot" => {
            let data = std::fs::read(path).map_err(|e| with_path(path)(e.into()))?;
            let tree = if ext.eq_ignore_ascii_case("bt") {
                OcTree::from_bt(&data)?
            } else {
                OcTree::from_ot(&data)?
            };
            Ok((tree, "the octree"))
        }
        _ => Err(Error::invalid(format!(
            "--map {}: the extension must be .bt, .ot or .sdf",
            path.display()
        ))),
    }
}

/// Prints the map quality of `path` against `world`'s true surface.
///
/// # Errors
/// An unreadable map, an unknown world.
pub fn print_map_quality(path: &Path, world: &str) -> Result<()> {
    let world = World::by_name(world)?;
    let (tree, what) = map_tree(path)?;
    let samples = world.surface_samples(SAMPLE_SPACING);
    let reference = SurfaceReference::new(&samples, &samples, voxel_tolerance(tree.resolution()));
    let distance = |p: &octoslam::math::Vec3| world.distance_to_surface(p);
    let q = map_quality(&tree, &reference, &distance)?;
    println!(
        "map {} ({what}) against the {} world's true surface: precision {:.3} of {} occupied \
         voxels, recall {:.3} of all {} surface samples, mean surface distance {:.4} m",
        path.display(),
        world.name(),
        q.precision,
        q.occupied,
        q.recall,
        q.observed,
        q.mean_distance
    );
    Ok(())
}
