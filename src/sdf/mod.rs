//! Signed-distance maps (docs/design.md §18): every cell stores the weighted mean of the signed
//! distances to the measured surface along the beams through it — positive in free space,
//! negative behind the surface, unknown while it has no weight — fused incrementally
//! (eqs. (38)–(39)) with a weight that tapers behind the surface and towards the sensor. Unlike
//! an occupancy cell, which puts a surface at its centre, the zero crossing keeps the surface's
//! position inside the cell.
//!
//! Entry points:
//! - maps: [`SdfMap2`] (dense 2D grids) and [`SdfMap3`] (sparse 3D volumes of 8³-voxel
//!   blocks), both [`SdfPyramid`]s: [`SdfPyramid::new`], [`SdfPyramid::fuse_scan`],
//!   [`SdfPyramid::sample`]; one level: [`SdfGrid2`], [`SdfVolume`];
//! - settings: [`SdfConfig`] (defaults from the laser's σ), [`WeightFunction`], [`Falloff`];
//! - registration: [`match_scan_sdf`] (Gauss–Newton coarse to fine, through [`SdfMatchView`]);
//! - files: [`save_sdf`], [`load_sdf`], [`encode_sdf`], [`decode_sdf`] (format of §18.6),
//!   [`AnySdfMap`];
//! - export: [`surface_to_octree`], [`save_surface_bt`] (the zero crossing as an OctoMap tree
//!   or `.bt` file), [`grid_surface_to_octree`].
//!
//! The pieces: [`voxel`] (the update), [`weight`], [`dda`] (cells along a segment),
//! [`beam`] (one beam), [`normals`], [`interp`] (bilinear / trilinear reads).

pub mod beam;
pub mod block;
pub mod config;
pub mod dda;
mod export;
pub mod grid2;
pub mod interp;
pub mod io;
pub mod level;
pub mod normals;
pub mod pyramid;
pub mod registration;
pub mod volume;
pub mod voxel;
pub mod weight;

#[cfg(test)]
mod registration_tests;
#[cfg(test)]
mod test_scenes;
#[cfg(test)]
mod tests;

pub use config::{LevelParams, SdfConfig};
pub use export::{grid_surface_to_octree, save_surface_bt, surface_to_octree};
pub use grid2::SdfGrid2;
pub use interp::SdfSample;
pub use io::{
    decode_sdf, encode_sdf, load_sdf, save_sdf, AnySdfMap, SdfCodec, SdfFileError, HEADER_BYTES,
};
pub use level::SdfLevel;
pub use pyramid::{FuseStats, SdfMap2, SdfMap3, SdfPyramid};
pub use registration::{match_scan_sdf, SdfMatchView};
pub use volume::SdfVolume;
pub use voxel::SdfVoxel;
pub use weight::{Falloff, WeightFunction};
