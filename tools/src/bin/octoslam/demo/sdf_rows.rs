//! The demo's signed-distance rows (`--maps occupancy,sdf`) against the occupancy rows, and
//! their pictures: per world and method the SDF/occupancy ratio of the mean RMSE; the first
//! trial's signed-distance slice and, for a 2D map, its height field.
//!
//! Entry points: [`sdf_verdicts`], [`sdf_plots`].

use std::path::Path;

use octoslam::config::{MapKind, MapMode, MappingPolicy};
use octoslam::Result;
use octoslam_tools::io::{replace_with, write_atomic};
use octoslam_tools::report::{write_sdf_height_field, write_sdf_slice};
use octoslam_tools::sim::Flight;

use super::trial::{map_name, mapping_name, run_tag, TrialResult};
use super::Row;
use crate::sdf_view::PICTURE;

/// What the map-quality column means for the signed-distance rows.
pub const SDF_QUALITY_NOTE: &str = "In the 3D SDF rows, map P / R / d̄ score the signed-distance \
map's zero crossing (cells within half a cell of the surface, docs/design.md §18.8) instead of \
the octree; in the 2D SDF rows the octree built along the run's poses.";

/// ` --maps …` for the command line in the summary; empty for the default (occupancy only).
pub fn maps_option(kinds: &[MapKind]) -> String {
    if kinds == [MapKind::Occupancy] {
        return String::new();
    }
    let names: Vec<&str> = kinds
        .iter()
        .map(|k| {
            if *k == MapKind::Sdf {
                "sdf"
            } else {
                "occupancy"
            }
        })
        .collect();
    format!(" --maps {}", names.join(","))
}

/// Per world and method, the signed-distance row against the occupancy row: the SDF/occupancy
/// ratio of the mean RMSE and whether the CIs are apart (none without signed-distance rows).
pub fn sdf_verdicts(rows: &[Row]) -> Vec<String> {
    let same = |a: &Row, b: &Row| (&a.world, a.mode, a.mapping) == (&b.world, b.mode, b.mapping);
    let sdf = rows.iter().filter(|r| r.kind == MapKind::Sdf);
    sdf.filter_map(|s| {
        let o = rows.iter().find(|o| o.kind == MapKind::Occupancy && same(o, s))?;
        Some(format!(
            "{} world, {}, {} mapping: SDF RMSE {:.4} m vs occupancy {:.4} m (SDF/occupancy = {:.2}); 95 % CIs {}",
            s.world,
            if s.mode == MapMode::ThreeD { "3D" } else { "2D" },
            mapping_name(s.mapping),
            s.summary.mean,
            o.summary.mean,
            s.summary.mean / o.summary.mean,
            if s.summary.ci95_apart(&o.summary) { "apart" } else { "overlap" }
        ))
    })
    .collect()
}

/// The first trial's signed-distance pictures of `flight` under constant mapping (a slice per
/// mode, the height field of the 2D map) and the zero crossings as `maps/*_surface.bt`; returns
/// the files written (relative to `out`).
pub fn sdf_plots(out: &Path, results: &[TrialResult], flight: &Flight) -> Result<Vec<String>> {
    let mut written = Vec::new();
    let first = results.iter().filter(|r| {
        r.world == flight.world
            && r.trial == 0
            && r.kind == MapKind::Sdf
            && r.mapping == MappingPolicy::Constant
    });
    for r in first {
        let Some((field, bt)) = &r.sdf else { continue };
        let tag = run_tag(r.mode, r.mapping, r.kind);
        let name = format!("plots/sdf_slice_{}_{tag}.png", r.world);
        let title = format!(
            "{}: {} (constant mapping), seed {}",
            r.world,
            map_name(r.mode, r.kind),
            r.seed
        );
        replace_with(&out.join(&name), |tmp| {
            write_sdf_slice(tmp, &title, field, PICTURE).map(drop)
        })?;
        written.push(name);
        if r.mode == MapMode::TwoD {
            let name = format!("plots/sdf_height_{}_{tag}.png", r.world);
            replace_with(&out.join(&name), |tmp| {
                write_sdf_height_field(tmp, &title, field, PICTURE).map(drop)
            })?;
            written.push(name);
        }
        let name = format!("maps/{}_seed{}_{tag}_surface.bt", r.world, r.seed);
        write_atomic(&out.join(&name), |w| Ok(std::io::Write::write_all(w, bt)?))?;
        written.push(name);
    }
    Ok(written)
}
