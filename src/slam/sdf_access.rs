//! The pipeline's signed-distance map seen from outside (`map.kind = "sdf"`, docs/design.md
//! §18.9): read it, save and load it in the file format of §18.6, export its zero crossing as an
//! OctoMap tree (§18.8).
//!
//! Entry points: [`Slam::sdf_map`] → [`SdfMapRef`], [`Slam::save_sdf_map`],
//! [`Slam::load_sdf_map`], [`Slam::load_sdf_map_bytes`], [`Slam::sdf_surface_octree`],
//! [`Slam::save_sdf_surface_bt`].

use super::sdf_maps::SdfMaps;
use super::Slam;
use crate::octree::OcTree;
use crate::sdf::io::MAX_FILE_BYTES as MAX_SDF_FILE_BYTES;
use crate::sdf::{
    decode_sdf, encode_sdf, grid_surface_to_octree, surface_to_octree, AnySdfMap, SdfConfig,
    SdfMap2, SdfMap3,
};
use crate::{Error, Result};
use std::path::Path;

/// The pipeline's signed-distance map, of the mode's dimension.
#[derive(Debug, Clone, Copy)]
pub enum SdfMapRef<'a> {
    /// Mode "2d": a pyramid of 2D grids.
    TwoD(&'a SdfMap2),
    /// Mode "3d": a pyramid of sparse 3D volumes.
    ThreeD(&'a SdfMap3),
}

impl SdfMapRef<'_> {
    /// The map's settings.
    pub fn config(&self) -> &SdfConfig {
        match self {
            SdfMapRef::TwoD(m) => m.config(),
            SdfMapRef::ThreeD(m) => m.config(),
        }
    }

    /// Bytes the map's cells take on the heap, all levels (3D: the allocated 8³-voxel blocks
    /// with their keys; 2D: the dense grids).
    pub fn heap_bytes(&self) -> usize {
        match self {
            SdfMapRef::TwoD(m) => (0..m.level_count())
                .filter_map(|k| m.level(k))
                .map(|l| std::mem::size_of_val(l.cells()))
                .sum(),
            SdfMapRef::ThreeD(m) => {
                let per_block = std::mem::size_of::<crate::sdf::block::VoxelBlock>()
                    + std::mem::size_of::<(crate::sdf::block::BlockIndex, usize)>();
                (0..m.level_count())
                    .filter_map(|k| m.level(k))
                    .map(|l| l.block_count() * per_block)
                    .sum()
            }
        }
    }

    /// The file's bytes (§18.6).
    pub fn encode(&self) -> Vec<u8> {
        match self {
            SdfMapRef::TwoD(m) => encode_sdf(*m),
            SdfMapRef::ThreeD(m) => encode_sdf(*m),
        }
    }

    /// The finest level's zero crossing as an occupancy tree (§18.8); a 2D grid as one layer
    /// at z = 0, the plane it is fused in.
    ///
    /// # Errors
    /// As [`surface_to_octree`].
    pub fn surface_octree(&self) -> Result<OcTree> {
        match self {
            SdfMapRef::TwoD(m) => grid_surface_to_octree(m, 0.0),
            SdfMapRef::ThreeD(m) => surface_to_octree(m),
        }
    }
}

/// The error for a pipeline without a signed-distance map.
fn no_sdf(what: &str) -> Error {
    Error::invalid(format!(
        "{what}: the pipeline has no signed-distance map (map.kind = \"occupancy\")"
    ))
}

impl Slam {
    /// The signed-distance map the scans are registered against (`map.kind = "sdf"`), or
    /// `None` for `map.kind = "occupancy"`.
    pub fn sdf_map(&self) -> Option<SdfMapRef<'_>> {
        self.maps.sdf().map(|s| match s {
            SdfMaps::TwoD(m) => SdfMapRef::TwoD(m),
            SdfMaps::ThreeD(m) => SdfMapRef::ThreeD(m),
        })
    }

    /// Writes the signed-distance map to `path` in the format of §18.6, atomically (a temporary
    /// file in the same directory, flushed, renamed over `path`).
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] without a signed-distance map, [`Error::Io`] if writing fails
    /// (`path` is then untouched).
    pub fn save_sdf_map(&self, path: impl AsRef<Path>) -> Result<()> {
        let map = self.sdf_map().ok_or_else(|| no_sdf("save_sdf_map"))?;
        crate::sdf::io::write_atomically(path.as_ref(), &map.encode())
    }

    /// Replaces the signed-distance map by a file's (§18.6). The file must hold the mode's
    /// dimension, the configured cell edge and number of levels; its other settings (τ, ε,
    /// W_max, …) are the file's. The pose, the octree and the 2D grid stay as they are.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] without a signed-distance map or for a file of another
    /// dimension, cell edge or number of levels, [`Error::Io`], [`Error::Format`] for a file the
    /// reader refuses; the map is unchanged then.
    pub fn load_sdf_map(&mut self, path: impl AsRef<Path>) -> Result<()> {
        let path = path.as_ref();
        let len = std::fs::metadata(path)?.len();
        if len > MAX_SDF_FILE_BYTES {
            return Err(Error::format(format!(
                "sdf map {}: {len} bytes (at most {MAX_SDF_FILE_BYTES})",
                path.display()
            )));
        }
        let data = std::fs::read(path)?;
        self.load_sdf_map_bytes(&data).map_err(|e| match e {
            Error::InvalidArgument(m) => Error::invalid(format!("{}: {m}", path.display())),
            Error::Format(m) => Error::format(format!("{}: {m}", path.display())),
            other => other,
        })
    }

    /// [`Slam::load_sdf_map`] from the file's bytes.
    ///
    /// # Errors
    /// As [`Slam::load_sdf_map`].
    pub fn load_sdf_map_bytes(&mut self, data: &[u8]) -> Result<()> {
        let current = self.sdf_map().ok_or_else(|| no_sdf("load_sdf_map"))?;
        let expected = current.config().clone();
        let want = if matches!(current, SdfMapRef::TwoD(_)) {
            2
        } else {
            3
        };
        let loaded = match decode_sdf(data)? {
            AnySdfMap::TwoD(m) => SdfMaps::TwoD(m),
            AnySdfMap::ThreeD(m) => SdfMaps::ThreeD(m),
        };
        let (dims, config) = match &loaded {
            SdfMaps::TwoD(m) => (2, m.config().clone()),
            SdfMaps::ThreeD(m) => (3, m.config().clone()),
        };
        if dims != want {
            return Err(Error::invalid(format!(
                "sdf map: {dims}D, the pipeline's is {want}D"
            )));
        }
        if config.resolution != expected.resolution || config.levels != expected.levels {
            return Err(Error::invalid(format!(
                "sdf map: {} levels of {} m cells, the configuration {} of {} m",
                config.levels, config.resolution, expected.levels, expected.resolution
            )));
        }
        self.maps.set_sdf(loaded);
        Ok(())
    }

    /// The signed-distance map's zero crossing as an occupancy tree ([`SdfMapRef::surface_octree`]).
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] without a signed-distance map; as [`surface_to_octree`].
    pub fn sdf_surface_octree(&self) -> Result<OcTree> {
        let map = self.sdf_map().ok_or_else(|| no_sdf("sdf_surface_octree"))?;
        map.surface_octree()
    }

    /// [`Slam::sdf_surface_octree`] written to `path` as OctoMap `.bt` (maximum likelihood,
    /// pruned), atomically as [`Slam::save_sdf_map`].
    ///
    /// # Errors
    /// As [`Slam::sdf_surface_octree`], and [`Error::Io`] if writing fails.
    pub fn save_sdf_surface_bt(&self, path: impl AsRef<Path>) -> Result<()> {
        let mut tree = self.sdf_surface_octree()?;
        crate::sdf::io::write_atomically(path.as_ref(), &tree.write_bt())
    }
}

impl<'a> From<&'a AnySdfMap> for SdfMapRef<'a> {
    fn from(map: &'a AnySdfMap) -> Self {
        match map {
            AnySdfMap::TwoD(m) => SdfMapRef::TwoD(m),
            AnySdfMap::ThreeD(m) => SdfMapRef::ThreeD(m),
        }
    }
}
