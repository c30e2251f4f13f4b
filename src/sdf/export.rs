//! The zero-crossing surface of a signed-distance map as an OctoMap tree (docs/design.md
//! §18.8): a known cell within half a cell of the surface (|M| ≤ s/2) is occupied, one farther
//! on the free side (M > s/2) is free, the rest stays unknown. The tree has the finest level's
//! resolution, whose lattice its keys share, and can be written as `.bt`.
//!
//! Entry points: [`surface_to_octree`] (3D), [`grid_surface_to_octree`] (2D, one layer),
//! [`save_surface_bt`] (the 3D surface as a `.bt` file).

use super::pyramid::{SdfMap2, SdfMap3};
use super::voxel::SdfVoxel;
use crate::octree::OcTree;
use crate::{Error, Result};

/// What a known cell exports as: `Some(true)` occupied, `Some(false)` free, `None` unknown.
pub fn classify(cell: &SdfVoxel, resolution: f64) -> Option<bool> {
    if !cell.is_known() {
        None
    } else if cell.distance.abs() <= 0.5 * resolution {
        Some(true)
    } else if cell.distance > 0.0 {
        Some(false)
    } else {
        None
    }
}

/// The finest level of `map` as an occupancy tree (leaves at the clamping bounds).
///
/// # Errors
/// [`Error::OutOfBounds`] if a surface cell lies outside the tree's ±32768-cell extent
/// (nothing is written then), [`Error::InvalidArgument`] for an empty map's missing level.
pub fn surface_to_octree(map: &SdfMap3) -> Result<OcTree> {
    let level = map
        .level(0)
        .ok_or_else(|| Error::invalid("sdf: no level"))?;
    let s = level.params().resolution;
    write_cells(s, level.known_voxels())
}

/// The finest level of a 2D `map` as one layer of an occupancy tree, the cells at height `z`.
///
/// # Errors
/// As [`surface_to_octree`]; [`Error::NonFinite`] for a non-finite `z`.
pub fn grid_surface_to_octree(map: &SdfMap2, z: f64) -> Result<OcTree> {
    if !z.is_finite() {
        return Err(Error::NonFinite(format!("sdf: layer height {z}")));
    }
    let level = map
        .level(0)
        .ok_or_else(|| Error::invalid("sdf: no level"))?;
    let s = level.params().resolution;
    let k = (z / s).floor() as i64;
    let (origin, size) = level.extent();
    let cells = level.cells().iter().enumerate().map(|(i, c)| {
        let (x, y) = ((i % size[0]) as i64, (i / size[0]) as i64);
        ([origin[0] + x, origin[1] + y, k], *c)
    });
    write_cells(s, cells)
}

/// [`surface_to_octree`] written to `path` as OctoMap `.bt` (maximum likelihood, pruned),
/// atomically as [`super::save_sdf`] writes.
///
/// # Errors
/// As [`surface_to_octree`], and [`Error::Io`] if the file cannot be written.
pub fn save_surface_bt(map: &SdfMap3, path: impl AsRef<std::path::Path>) -> Result<()> {
    let mut tree = surface_to_octree(map)?;
    super::io::write_atomically(path.as_ref(), &tree.write_bt())
}

fn write_cells(s: f64, cells: impl Iterator<Item = ([i64; 3], SdfVoxel)>) -> Result<OcTree> {
    let mut tree = OcTree::new(s)?;
    let (hit, miss) = (
        tree.params().clamping_thres_max,
        tree.params().clamping_thres_min,
    );
    let mut updates = Vec::new();
    for (index, cell) in cells {
        let Some(occupied) = classify(&cell, s) else {
            continue;
        };
        let centre = index.map(|i| ((i as f64 + 0.5) * s) as f32);
        let key = tree.key_space().point_to_key_checked(centre)?;
        updates.push((key, if occupied { hit } else { miss }));
    }
    for (key, value) in updates {
        tree.set_node_value(key, value, true)?;
    }
    tree.update_inner_occupancy();
    tree.prune();
    Ok(tree)
}
