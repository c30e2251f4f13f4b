//! `octoslam::Slam`'s signed-distance map over [`Slam`] (`map.kind = "sdf"`, docs/design.md
//! §18.9): whether the pipeline has one, the map in the file format of §18.6 to and from a path
//! (written atomically) or bytes, and its zero crossing (§18.8) as a tree or a `.bt` file.

use super::super::octree::{path_of, RsOcTree};
use super::super::status::BridgeResult;
use super::RsSlam;
use crate::Error;

impl RsSlam {
    /// Whether the pipeline registers against a signed-distance map.
    pub fn has_sdf_map(&self) -> BridgeResult<bool> {
        self.read(|s| Ok(s.sdf_map().is_some()))
    }

    /// `Slam::save_sdf_map`.
    pub fn save_sdf_map(&self, path: &[u8]) -> BridgeResult<()> {
        self.read(|s| s.save_sdf_map(path_of(path)?))
    }

    /// `Slam::load_sdf_map`; on an error the map is unchanged.
    pub fn load_sdf_map(&mut self, path: &[u8]) -> BridgeResult<()> {
        self.change(|s| s.load_sdf_map(path_of(path)?))
    }

    /// The map's file bytes (§18.6).
    pub fn sdf_map_bytes(&self) -> BridgeResult<Vec<u8>> {
        self.read(|s| {
            let map = s.sdf_map().ok_or_else(|| {
                Error::invalid("the pipeline has no signed-distance map (map.kind = \"occupancy\")")
            })?;
            Ok(map.encode())
        })
    }

    /// `Slam::load_sdf_map_bytes`; on an error the map is unchanged.
    pub fn load_sdf_map_bytes(&mut self, bytes: &[u8]) -> BridgeResult<()> {
        self.change(|s| s.load_sdf_map_bytes(bytes))
    }

    /// `Slam::sdf_surface_octree` as a new tree.
    pub fn sdf_surface(&self) -> BridgeResult<Box<RsOcTree>> {
        self.read(|s| Ok(RsOcTree::boxed(s.sdf_surface_octree()?)))
    }

    /// `Slam::save_sdf_surface_bt`.
    pub fn save_sdf_surface_bt(&self, path: &[u8]) -> BridgeResult<()> {
        self.read(|s| s.save_sdf_surface_bt(path_of(path)?))
    }
}
