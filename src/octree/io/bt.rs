//! `.bt` "bonsai tree" files: OctoMap's `writeBinary` / `writeBinaryConst` / `readBinary`
//! (docs/octomap-compat.md §10.2). Two bits per child (0 unknown, 1 free leaf, 2 occupied leaf,
//! 3 inner), two bytes per node that has children, pre-order.
//!
//! Entry points: [`OcTree::write_bt`], [`OcTree::write_bt_const`], [`OcTree::from_bt`],
//! [`OcTree::read_bt_into`].

use super::header::{first_line, read_header, write_header, BT_MAGIC, OCTREE_ID};
use crate::octree::storage::NONE;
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
            match self.store.root_children {
                NONE => out.extend_from_slice(&[0, 0]),
                b => self.write_bt_block(b, 1, &mut out),
            }
        }
        out
    }

    /// Writes the two bytes of the node whose children live in block `b` (at `child_depth`),
    /// then those of its children that have children, in pre-order.
    fn write_bt_block(&self, b: u32, child_depth: u8, out: &mut Vec<u8>) {
        let p = &self.params;
        let code = |v: f32| if p.is_occupied(v) { 2u16 } else { 1 };
        let mut bits: u16 = 0;
        if child_depth == 16 {
            let blk = &self.store.leaf[b as usize];
            for i in (0..8).filter(|i| blk.mask & (1 << i) != 0) {
                bits |= code(blk.value[i]) << (2 * i);
            }
            out.extend_from_slice(&bits.to_le_bytes());
            return;
        }
        let blk = &self.store.inner[b as usize];
        for i in (0..8).filter(|&i| blk.exists(i)) {
            let c = if blk.child[i] != NONE {
                3
            } else {
                code(blk.value[i])
            };
            bits |= c << (2 * i);
        }
        out.extend_from_slice(&bits.to_le_bytes());
        for i in (0..8).filter(|&i| blk.exists(i)) {
            if blk.child[i] != NONE {
                self.write_bt_block(blk.child[i], child_depth + 1, out);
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
            let (b, _) = t.read_bt_children(1, &mut rd)?;
            t.store.root_value = t.params.clamping_thres_max;
            t.store.root_children = b;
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

    /// Reads one node's two bytes and, recursively, its inner children: the block of its
    /// children at `child_depth` (or [`NONE`]) and their max value (−FLT_MAX without children,
    /// as OctoMap's `getMaxChildLogOdds`). Leaves get the clamping values; an inner child gets
    /// the max of its own children.
    fn read_bt_children(&mut self, child_depth: u8, rd: &mut BtReader<'_>) -> Result<(u32, f32)> {
        let bits = rd.u16()?;
        if bits == 0 {
            return Ok((NONE, f32::MIN));
        }
        let p = self.params;
        let mut mask = 0u8;
        let mut values = [0.0f32; 8];
        for (i, v) in values.iter_mut().enumerate() {
            *v = match (bits >> (2 * i)) & 3 {
                1 => p.clamping_thres_min,
                2 => p.clamping_thres_max,
                3 if child_depth == 16 => {
                    return Err(Error::format(".bt tree is deeper than 16 levels"))
                }
                3 => INNER_MARK,
                _ => continue,
            };
            mask |= 1 << i;
        }
        let b = self.store.alloc_block(child_depth, mask, 0.0);
        self.store.size += mask.count_ones() as usize;
        for i in (0..8).filter(|i| mask & (1 << i) != 0) {
            // OctoMap reads every child whose value looks like the marker
            if (values[i] - INNER_MARK).abs() < 1e-3 {
                if child_depth == 16 {
                    return Err(Error::format(".bt tree is deeper than 16 levels"));
                }
                let (cb, m) = self.read_bt_children(child_depth + 1, rd)?;
                self.store.inner[b as usize].child[i] = cb;
                values[i] = m;
            }
        }
        let mut max = f32::MIN;
        for i in (0..8).filter(|i| mask & (1 << i) != 0) {
            max = if values[i] > max { values[i] } else { max };
        }
        if child_depth == 16 {
            self.store.leaf[b as usize].value = values;
        } else {
            self.store.inner[b as usize].value = values;
        }
        Ok((b, max))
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
