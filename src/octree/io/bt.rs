//! `.bt` "bonsai tree" files: OctoMap's `writeBinary` / `writeBinaryConst` / `readBinary`
//! (spec §9.2). Two bits per child (0 unknown, 1 free leaf, 2 occupied leaf, 3 inner), two
//! bytes per node that has children, pre-order.

use super::header::{first_line, read_header, write_header, BT_MAGIC, OCTREE_ID};
use crate::octree::storage::NodeRef;
use crate::octree::OcTree;
use crate::{Error, Result};

/// Marker OctoMap's reader puts on inner children before reading them.
const INNER_MARK: f32 = -200.0;

impl OcTree {
    /// OctoMap `writeBinary`: converts the live tree to maximum likelihood and prunes it
    /// (both change `self`), then writes it as `.bt` bytes.
    pub fn write_bt(&mut self) -> Vec<u8> {
        self.to_max_likelihood();
        self.prune();
        self.write_bt_const()
    }

    /// OctoMap `writeBinaryConst`: the tree as it is, each leaf classified by the occupancy
    /// threshold.
    pub fn write_bt_const(&self) -> Vec<u8> {
        let mut out = Vec::with_capacity(160 + 2 * self.size() / 4);
        write_header(
            &mut out,
            BT_MAGIC,
            OCTREE_ID,
            self.size(),
            self.resolution(),
        );
        if self.store.has_root {
            self.write_bt_node(NodeRef::ROOT, &mut out);
        }
        out
    }

    fn write_bt_node(&self, node: NodeRef, out: &mut Vec<u8>) {
        let mut bits: u16 = 0;
        for i in 0..8 {
            if let Some(c) = self.store.child(node, i) {
                let code = if self.store.has_children(c) {
                    3
                } else if self.params.is_occupied(self.store.value(c)) {
                    2
                } else {
                    1
                };
                bits |= code << (2 * i);
            }
        }
        out.extend_from_slice(&bits.to_le_bytes());
        for i in 0..8 {
            if let Some(c) = self.store.child(node, i) {
                if self.store.has_children(c) {
                    self.write_bt_node(c, out);
                }
            }
        }
    }

    /// Reads `.bt` bytes into a new tree with default parameters (OctoMap `readBinary` on a
    /// fresh `OcTree`).
    ///
    /// # Errors
    /// See [`OcTree::read_bt_into`].
    pub fn from_bt(data: &[u8]) -> Result<OcTree> {
        let mut t = OcTree::new(0.1)?;
        t.read_bt_into(data)?;
        Ok(t)
    }

    /// OctoMap `readBinary`: replaces this tree's nodes and resolution with the file's, using
    /// this tree's clamping thresholds for leaf values; the root keeps `clamping_thres_max`
    /// (OctoMap's quirk). Also reads the legacy header (i32 type 3, f64 res, u32 size).
    ///
    /// # Errors
    /// [`Error::Format`] for a bad header, truncated payload, a tree deeper than 16 levels,
    /// trailing node count mismatch (OctoMap returns false there too). On error `self` is
    /// unchanged.
    pub fn read_bt_into(&mut self, data: &[u8]) -> Result<()> {
        let (line, rest) = first_line(data);
        let (size, res, payload) = if line.starts_with(BT_MAGIC.as_bytes()) {
            let (h, payload) = read_header(rest)?;
            (h.size, h.resolution, payload)
        } else {
            read_legacy_header(data)?
        };
        let mut t = OcTree::new(res).map_err(|e| Error::format(format!("bad resolution: {e}")))?;
        t.params = self.params;
        if size > 0 {
            t.store.create_root();
            let mut rd = BtReader {
                data: payload,
                pos: 0,
            };
            t.read_bt_node(NodeRef::ROOT, &mut rd)?;
            t.store.size = t.calc_num_nodes();
        }
        if t.size() != size as usize {
            return Err(Error::format(format!(
                "header says {size} nodes, payload holds {}",
                t.size()
            )));
        }
        self.keys = t.keys;
        self.store = t.store;
        Ok(())
    }

    fn read_bt_node(&mut self, node: NodeRef, rd: &mut BtReader<'_>) -> Result<()> {
        let bits = rd.u16()?;
        let p = self.params;
        self.store.set_value(node, p.clamping_thres_max);
        for i in 0..8 {
            let v = match (bits >> (2 * i)) & 3 {
                1 => p.clamping_thres_min,
                2 => p.clamping_thres_max,
                3 if node.depth == 15 => {
                    return Err(Error::format(".bt tree is deeper than 16 levels"))
                }
                3 => INNER_MARK,
                _ => continue,
            };
            let c = self.store.create_child(node, i);
            self.store.set_value(c, v);
        }
        for i in 0..8 {
            if let Some(c) = self.store.child(node, i) {
                if (self.store.value(c) - INNER_MARK).abs() < 1e-3 {
                    self.read_bt_node(c, rd)?;
                    let m = self.store.max_child_value(c);
                    self.store.set_value(c, m);
                }
            }
        }
        Ok(())
    }
}

/// `readBinaryLegacyHeader`: i32 tree type (must be 3), f64 resolution, u32 size.
fn read_legacy_header(data: &[u8]) -> Result<(u32, f64, &[u8])> {
    if data.len() < 16 {
        return Err(Error::format("not a .bt file (no header)"));
    }
    let kind = i32::from_le_bytes(data[0..4].try_into().expect("4 bytes"));
    if kind != 3 {
        return Err(Error::format(
            "not a .bt file (bad first line, no legacy header)",
        ));
    }
    let res = f64::from_le_bytes(data[4..12].try_into().expect("8 bytes"));
    let size = u32::from_le_bytes(data[12..16].try_into().expect("4 bytes"));
    Ok((size, res, &data[16..]))
}

struct BtReader<'a> {
    data: &'a [u8],
    pos: usize,
}

impl BtReader<'_> {
    fn u16(&mut self) -> Result<u16> {
        let b = self
            .data
            .get(self.pos..self.pos + 2)
            .ok_or_else(|| Error::format(format!(".bt payload truncated at byte {}", self.pos)))?;
        self.pos += 2;
        Ok(u16::from_le_bytes([b[0], b[1]]))
    }
}
