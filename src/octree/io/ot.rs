//! `.ot` full-tree files: OctoMap's `AbstractOcTree::write/read` with `OcTree`'s payload
//! (docs/octomap-compat.md §10.3): per node in pre-order its f32 log-odds and a child-existence
//! byte.
//!
//! Entry points: [`OcTree::write_ot`], [`OcTree::from_ot`].

use super::header::{first_line, read_header, write_header, OCTREE_ID, OT_MAGIC};
use crate::octree::storage::NONE;
use crate::octree::OcTree;
use crate::{Error, Result};

/// Tree types OctoMap registers in its `.ot` factory that this crate does not read.
const KNOWN_OTHER_TYPES: [&str; 4] = [
    "ColorOcTree",
    "OcTreeStamped",
    "CountingOcTree",
    "OcTreeBase",
];

impl OcTree {
    /// OctoMap `write(ostream)`: the tree verbatim as `.ot` bytes (no ML conversion, no prune).
    pub fn write_ot(&self) -> Vec<u8> {
        let mut out = Vec::with_capacity(140 + 5 * self.size());
        write_header(
            &mut out,
            OT_MAGIC,
            OCTREE_ID,
            self.size(),
            self.resolution(),
        );
        if self.store.has_root {
            out.extend_from_slice(&self.store.root_value.to_le_bytes());
            let b = self.store.root_children;
            out.push(if b == NONE { 0 } else { self.store.mask(b, 1) });
            if b != NONE {
                self.write_ot_block(b, 1, &mut out);
            }
        }
        out
    }

    /// Writes the children in block `b` (at `child_depth`) and their subtrees, in pre-order:
    /// per node its log-odds and its children's existence mask.
    fn write_ot_block(&self, b: u32, child_depth: u8, out: &mut Vec<u8>) {
        if child_depth == 16 {
            let blk = &self.store.leaf[b as usize];
            for i in (0..8).filter(|i| blk.mask & (1 << i) != 0) {
                out.extend_from_slice(&blk.value[i].to_le_bytes());
                out.push(0);
            }
            return;
        }
        let blk = &self.store.inner[b as usize];
        for i in (0..8).filter(|&i| blk.exists(i)) {
            out.extend_from_slice(&blk.value[i].to_le_bytes());
            let c = blk.child[i];
            if c == NONE {
                out.push(0);
            } else {
                out.push(self.store.mask(c, child_depth + 1));
                self.write_ot_block(c, child_depth + 1, out);
            }
        }
    }

    /// OctoMap `AbstractOcTree::read` for an `OcTree` file: a new tree with default parameters.
    ///
    /// # Errors
    /// [`Error::UnsupportedTreeType`] for another tree type (ColorOcTree, OcTreeStamped, …);
    /// [`Error::Format`] for a bad header, truncated payload or a tree deeper than 16 levels.
    pub fn from_ot(data: &[u8]) -> Result<OcTree> {
        let (line, rest) = first_line(data);
        if !line.starts_with(OT_MAGIC.as_bytes()) {
            return Err(Error::format("not a .ot file (first line)"));
        }
        let (h, payload) = read_header(rest)?;
        if h.id != OCTREE_ID {
            let known = KNOWN_OTHER_TYPES.contains(&h.id.as_str());
            let what = if known {
                "an OctoMap type this crate does not read"
            } else {
                "unknown"
            };
            return Err(Error::UnsupportedTreeType(format!(
                "{} ({what}; only OcTree is supported)",
                h.id
            )));
        }
        let mut t =
            OcTree::new(h.resolution).map_err(|e| Error::format(format!("bad resolution: {e}")))?;
        if h.size > 0 {
            t.store.create_root();
            let mut pos = 0;
            let (value, mask) = ot_record(payload, &mut pos)?;
            t.store.root_value = value;
            if mask != 0 {
                t.store.root_children = t.read_ot_block(mask, 1, payload, &mut pos)?;
            }
        }
        Ok(t)
    }

    /// Reads the children `mask` announces (at `child_depth`) with their subtrees into a new
    /// block and returns it.
    fn read_ot_block(
        &mut self,
        mask: u8,
        child_depth: u8,
        data: &[u8],
        pos: &mut usize,
    ) -> Result<u32> {
        let b = self.store.alloc_block(child_depth, mask, 0.0);
        self.store.size += mask.count_ones() as usize;
        for i in (0..8).filter(|i| mask & (1 << i) != 0) {
            let (value, m) = ot_record(data, pos)?;
            if child_depth == 16 {
                if m != 0 {
                    return Err(Error::format(".ot tree is deeper than 16 levels"));
                }
                self.store.leaf[b as usize].value[i] = value;
                continue;
            }
            self.store.inner[b as usize].value[i] = value;
            if m != 0 {
                let c = self.read_ot_block(m, child_depth + 1, data, pos)?;
                self.store.inner[b as usize].child[i] = c;
            }
        }
        Ok(b)
    }
}

/// One node record at `*pos`: f32 log-odds and the children's existence mask.
fn ot_record(data: &[u8], pos: &mut usize) -> Result<(f32, u8)> {
    let rec = data
        .get(*pos..*pos + 5)
        .ok_or_else(|| Error::format(format!(".ot payload truncated at byte {pos}")))?;
    *pos += 5;
    Ok((f32::from_le_bytes([rec[0], rec[1], rec[2], rec[3]]), rec[4]))
}
