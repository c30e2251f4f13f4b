//! `octoslam run`'s output paths, checked before anything is read: the trajectory, the map
//! (`.bt` or `.ot`) and the diagnostics must lie in writable directories and be none of the
//! inputs (bags, CARMEN log, configuration, prior map) nor each other; and the signed-distance outputs,
//! written after the replay.

use octoslam::slam::Slam;
use octoslam::{Error, Result};
use octoslam_tools::io::Outputs;

use crate::eval::with_path;

use super::Args;

/// Checks every output of `a` against its inputs.
///
/// # Errors
/// As [`Outputs::add`].
pub fn check(a: &Args) -> Result<()> {
    let mut inputs = a.bag.clone();
    inputs.extend(a.carmen.iter().cloned());
    inputs.extend(a.config.iter().cloned());
    inputs.extend(a.map_in.iter().cloned());
    let mut outputs = Outputs::new(&inputs);
    if let Some(p) = &a.trajectory {
        outputs.add(p, &[])?;
    }
    if let Some(p) = &a.map {
        outputs.add(p, &["bt", "ot"])?;
    }
    if let Some(p) = &a.diagnostics {
        outputs.add(p, &[])?;
    }
    if let Some(p) = &a.sdf_map {
        outputs.add(p, &["sdf"])?;
    }
    if let Some(p) = &a.sdf_bt {
        outputs.add(p, &["bt"])?;
    }
    for p in [&a.sdf_png, &a.sdf_height_png].into_iter().flatten() {
        outputs.add(p, &["png"])?;
    }
    let wants_sdf = a.sdf_map.is_some()
        || a.sdf_bt.is_some()
        || a.sdf_png.is_some()
        || a.sdf_height_png.is_some();
    if wants_sdf && a.map_kind != Some(super::Kind::Sdf) && a.config.is_none() {
        return Err(Error::invalid(
            "--sdf-map / --sdf-bt / --sdf-png / --sdf-height-png need --map-kind sdf",
        ));
    }
    Ok(())
}

/// Writes the signed-distance outputs `a` asks for, with a note for each.
///
/// # Errors
/// A pipeline without a signed-distance map (`map.kind = "occupancy"`), an empty map, a file
/// that cannot be written.
pub fn write_sdf(a: &Args, slam: &Slam, notes: &mut Vec<String>) -> Result<()> {
    if let Some(path) = &a.sdf_map {
        slam.save_sdf_map(path).map_err(with_path(path))?;
        notes.push(format!("sdf map: {}", path.display()));
    }
    if let Some(path) = &a.sdf_bt {
        slam.save_sdf_surface_bt(path).map_err(with_path(path))?;
        notes.push(format!("sdf zero crossing: {}", path.display()));
    }
    if a.sdf_png.is_none() && a.sdf_height_png.is_none() {
        return Ok(());
    }
    let map = slam
        .sdf_map()
        .ok_or_else(|| Error::invalid("--sdf-png: the run has no signed-distance map"))?;
    let (png, height) = (a.sdf_png.as_deref(), a.sdf_height_png.as_deref());
    notes.push(crate::sdf_view::draw(map, None, png, height)?);
    Ok(())
}
