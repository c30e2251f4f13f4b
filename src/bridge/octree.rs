//! `octoslam::OcTree` over [`OcTree`]: [`RsOcTree`] and its constructors [`octree_new`],
//! [`octree_read`], [`octree_from_bytes`]; the format helpers [`decode`], [`encode`] and
//! [`occupied_centers`] are shared with the map reader.

use std::ffi::OsStr;
use std::os::unix::ffi::OsStrExt;
use std::path::Path;

use super::ffi::{OccupancyOut, ParamsIO, RayOut, Vec3f};
use super::status::{guard, guard_change, guard_read, BridgeResult};
use crate::ffi::failure::Guarded;
use crate::octree::io::{BT_MAGIC, OT_MAGIC};
use crate::octree::{probability, InsertOptions, OcTree, Point3f};
use crate::{Error, Result};

/// An octree owned by a C++ `octoslam::OcTree`.
#[derive(Debug)]
pub struct RsOcTree {
    tree: Guarded<OcTree>,
}

impl RsOcTree {
    /// Wraps a tree.
    pub fn boxed(tree: OcTree) -> Box<Self> {
        Box::new(Self {
            tree: Guarded::new(tree),
        })
    }
}

/// A path given as bytes (Unix: any bytes but NUL).
pub fn path_of(bytes: &[u8]) -> Result<&Path> {
    if bytes.is_empty() || bytes.contains(&0) {
        return Err(Error::invalid("path is empty or holds a NUL byte"));
    }
    Ok(Path::new(OsStr::from_bytes(bytes)))
}

/// `.bt` or `.ot` bytes, told apart by the first line (a legacy `.bt` has no text header).
pub fn decode(bytes: &[u8]) -> Result<OcTree> {
    if bytes.starts_with(OT_MAGIC.as_bytes()) && !bytes.starts_with(BT_MAGIC.as_bytes()) {
        OcTree::from_ot(bytes)
    } else {
        OcTree::from_bt(bytes)
    }
}

/// 0 = `.bt` (OctoMap `writeBinary`, on a copy), 1 = `.ot` (`write`).
pub fn encode(tree: &OcTree, format: u8) -> Result<Vec<u8>> {
    match format {
        0 => Ok(tree.clone().write_bt()),
        1 => Ok(tree.write_ot()),
        f => Err(Error::invalid(format!("map format value {f}"))),
    }
}

/// Centers of the occupied leaves as flat x, y, z (leaf iterator order).
pub fn occupied_centers(tree: &OcTree) -> Vec<f32> {
    let keys = tree.key_space();
    tree.iter_leafs(0)
        .filter(|l| tree.params().is_occupied(l.value))
        .flat_map(|l| l.coordinate(keys))
        .collect()
}

fn point(p: &Vec3f) -> Point3f {
    [p.x, p.y, p.z]
}

/// `OcTree(resolution)`.
pub fn octree_new(resolution: f64) -> BridgeResult<Box<RsOcTree>> {
    guard(|| Ok(RsOcTree::boxed(OcTree::new(resolution)?)))
}

/// `OcTree::read(path)`.
pub fn octree_read(path: &[u8]) -> BridgeResult<Box<RsOcTree>> {
    guard(|| {
        let path = path_of(path)?;
        let bytes = std::fs::read(path).map_err(|e| {
            Error::Io(std::io::Error::new(
                e.kind(),
                format!("{}: {e}", path.display()),
            ))
        })?;
        Ok(RsOcTree::boxed(decode(&bytes)?))
    })
}

/// `OcTree::fromBytes(bytes)`.
pub fn octree_from_bytes(bytes: &[u8]) -> BridgeResult<Box<RsOcTree>> {
    guard(|| Ok(RsOcTree::boxed(decode(bytes)?)))
}

impl RsOcTree {
    fn read<T>(&self, body: impl FnOnce(&OcTree) -> Result<T>) -> BridgeResult<T> {
        guard_read(&self.tree, body)
    }

    fn change<T>(&mut self, body: impl FnOnce(&mut OcTree) -> Result<T>) -> BridgeResult<T> {
        guard_change(&mut self.tree, body)
    }

    /// Writes `.bt` (0) or `.ot` (1) to `path`.
    pub fn write(&self, path: &[u8], format: u8) -> BridgeResult<()> {
        self.read(|t| {
            let (path, bytes) = (path_of(path)?, encode(t, format)?);
            std::fs::write(path, bytes).map_err(|e| {
                Error::Io(std::io::Error::new(
                    e.kind(),
                    format!("{}: {e}", path.display()),
                ))
            })
        })
    }

    /// `.bt` (0) or `.ot` (1) bytes.
    pub fn to_bytes(&self, format: u8) -> BridgeResult<Vec<u8>> {
        self.read(|t| encode(t, format))
    }

    /// Leaf edge (m).
    pub fn resolution(&self) -> BridgeResult<f64> {
        self.read(|t| Ok(t.resolution()))
    }

    /// OctoMap `insertPointCloud(xyz, origin, max_range)`; NaN points are skipped.
    ///
    /// Errors: a length that is not a multiple of 3, a non-finite origin or NaN range.
    pub fn insert_point_cloud(
        &mut self,
        xyz: &[f32],
        origin: &Vec3f,
        max_range: f64,
    ) -> BridgeResult<()> {
        self.change(|t| {
            if xyz.len() % 3 != 0 {
                return Err(Error::invalid(format!(
                    "{} coordinates are not x, y, z triples",
                    xyz.len()
                )));
            }
            let origin = point(origin);
            t.key_space().point_to_key_checked(origin)?;
            if max_range.is_nan() {
                return Err(Error::NonFinite("max_range is NaN".into()));
            }
            let points: Vec<Point3f> = xyz.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect();
            let opts = InsertOptions {
                max_range,
                ..InsertOptions::default()
            };
            t.insert_point_cloud(&points, origin, &opts);
            Ok(())
        })
    }

    /// OctoMap `updateNode(point, occupied)`.
    pub fn update_node(&mut self, p: &Vec3f, occupied: bool) -> BridgeResult<()> {
        self.change(|t| t.integrate_point(point(p), occupied, false).map(|_| ()))
    }

    /// Occupancy of the node at `p`: unknown, or its probability.
    pub fn occupancy(&self, p: &Vec3f) -> BridgeResult<OccupancyOut> {
        self.read(|t| {
            let found = t.search_point(point(p), 0)?;
            Ok(OccupancyOut {
                known: found.is_some(),
                probability: found.map_or(0.5, |n| probability(f64::from(n.value))),
            })
        })
    }

    /// OctoMap `castRay`.
    pub fn cast_ray(
        &self,
        origin: &Vec3f,
        direction: &Vec3f,
        ignore_unknown: bool,
        max_range: f64,
    ) -> BridgeResult<RayOut> {
        self.read(|t| {
            if max_range.is_nan() {
                return Err(Error::NonFinite("max_range is NaN".into()));
            }
            let r = t.cast_ray(point(origin), point(direction), ignore_unknown, max_range)?;
            let [x, y, z] = r.end;
            Ok(RayOut {
                hit: r.hit,
                end: Vec3f { x, y, z },
            })
        })
    }

    /// OctoMap `size()`.
    pub fn size(&self) -> BridgeResult<usize> {
        self.read(|t| Ok(t.size()))
    }

    /// OctoMap `getNumLeafNodes()`.
    pub fn leaf_count(&self) -> BridgeResult<usize> {
        self.read(|t| Ok(t.num_leaf_nodes()))
    }

    /// Bytes the tree holds in memory (ours, not OctoMap's `memoryUsage()` formula).
    pub fn memory_bytes(&self) -> BridgeResult<usize> {
        self.read(|t| Ok(t.heap_bytes()))
    }

    /// Occupied leaf centers, flat x, y, z.
    pub fn occupied_centers(&self) -> BridgeResult<Vec<f32>> {
        self.read(|t| Ok(occupied_centers(t)))
    }

    /// OctoMap's `getProbHit()` … `getOccupancyThres()`.
    pub fn params(&self) -> BridgeResult<ParamsIO> {
        self.read(|t| {
            let p = t.params();
            Ok(ParamsIO {
                prob_hit: p.prob_hit(),
                prob_miss: p.prob_miss(),
                clamping_thres_min: p.clamping_thres_min_prob(),
                clamping_thres_max: p.clamping_thres_max_prob(),
                occupancy_thres: p.occupancy_thres(),
            })
        })
    }

    /// OctoMap's `setProbHit(…)` … `setOccupancyThres(…)`, all or nothing.
    pub fn set_params(&mut self, io: &ParamsIO) -> BridgeResult<()> {
        self.change(|t| {
            let mut p = *t.params();
            p.set_prob_hit(io.prob_hit)?;
            p.set_prob_miss(io.prob_miss)?;
            p.set_clamping_thres_min(io.clamping_thres_min)?;
            p.set_clamping_thres_max(io.clamping_thres_max)?;
            p.set_occupancy_thres(io.occupancy_thres)?;
            *t.params_mut() = p;
            Ok(())
        })
    }

    /// An independent copy.
    pub fn clone_tree(&self) -> BridgeResult<Box<RsOcTree>> {
        self.read(|t| Ok(RsOcTree::boxed(t.clone())))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn formats_are_told_apart_by_content() {
        let mut t = octree_new(0.1).unwrap();
        let origin = Vec3f {
            x: 0.0,
            y: 0.0,
            z: 0.0,
        };
        t.insert_point_cloud(&[1.0, 0.0, 0.0, 0.0, 1.0, 0.0], &origin, -1.0)
            .unwrap();
        for format in [0, 1] {
            let bytes = t.to_bytes(format).unwrap();
            let back = octree_from_bytes(&bytes).unwrap();
            assert_eq!(back.to_bytes(format).unwrap(), bytes);
        }
        assert_eq!(t.to_bytes(2).unwrap_err().status, 1);
        assert_eq!(octree_from_bytes(b"junk").unwrap_err().status, 5);
        assert_eq!(
            t.insert_point_cloud(&[1.0], &origin, -1.0)
                .unwrap_err()
                .status,
            1
        );
        let nan = Vec3f {
            x: f32::NAN,
            ..origin
        };
        assert_eq!(t.update_node(&nan, true).unwrap_err().status, 2);
        assert_eq!(octree_new(0.0).unwrap_err().status, 1);
        assert_eq!(octree_read(b"/nonexistent/x.bt").unwrap_err().status, 4);
    }
}
