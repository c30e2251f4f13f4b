//! `octoslam::MapReader` over [`MapHandle`]: [`RsMapReader`]. Each call takes the map's read
//! lock only for as long as it copies or serialises (see `crate::slam::MapHandle`'s rules).

use super::ffi::SliceOut;
use super::octree::{encode, occupied_centers, RsOcTree};
use super::status::{guard, BridgeResult};
use crate::slam::MapHandle;
use crate::{Error, Result};

/// A shared handle on a pipeline's octree, owned by a C++ `octoslam::MapReader`.
#[derive(Debug)]
pub struct RsMapReader(MapHandle);

impl RsMapReader {
    /// Wraps a handle.
    pub fn boxed(handle: MapHandle) -> Box<Self> {
        Box::new(Self(handle))
    }

    /// Another reader on the same map (C++ copy).
    pub fn clone_reader(&self) -> BridgeResult<Box<RsMapReader>> {
        guard(|| Ok(Self::boxed(self.0.clone())))
    }

    /// Occupied leaf centers, flat x, y, z.
    pub fn occupied_centers(&self) -> BridgeResult<Vec<f32>> {
        guard(|| Ok(occupied_centers(&*self.0.read()?)))
    }

    /// The 2D slice over `[z_min, z_max]` (`crate::octree::OcTree::grid_slice`).
    pub fn slice(&self, z_min: f64, z_max: f64) -> BridgeResult<SliceOut> {
        guard(|| {
            let s = self.0.read()?.grid_slice(z_min, z_max)?;
            Ok(SliceOut {
                origin_x: s.origin_x,
                origin_y: s.origin_y,
                resolution: s.resolution,
                width: to_i32(s.width)?,
                height: to_i32(s.height)?,
                cells: s.cells,
            })
        })
    }

    /// `.bt` (0) or `.ot` (1) bytes of the map as it is now.
    pub fn to_bytes(&self, format: u8) -> BridgeResult<Vec<u8>> {
        guard(|| match format {
            // writeBinary converts and prunes: on a copy, after the lock is released.
            0 => {
                let mut copy = self.0.read()?.clone();
                Ok(copy.write_bt())
            }
            f => encode(&*self.0.read()?, f),
        })
    }

    /// An independent copy of the map.
    pub fn snapshot(&self) -> BridgeResult<Box<RsOcTree>> {
        guard(|| Ok(RsOcTree::boxed(self.0.read()?.clone())))
    }

    /// OctoMap `size()` of the map.
    pub fn size(&self) -> BridgeResult<usize> {
        guard(|| Ok(self.0.read()?.size()))
    }
}

fn to_i32(n: usize) -> Result<i32> {
    i32::try_from(n).map_err(|_| Error::invalid(format!("{n} cells do not fit a grid dimension")))
}
