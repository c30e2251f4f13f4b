//! `.ot` full-tree files: OctoMap's `AbstractOcTree::write/read` with `OcTree`'s payload
//! (spec §9.3): per node in pre-order its f32 log-odds and a child-existence byte.

use super::header::{first_line, read_header, write_header, OCTREE_ID, OT_MAGIC};
use crate::octree::storage::NodeRef;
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
            self.write_ot_node(NodeRef::ROOT, &mut out);
        }
        out
    }

    fn write_ot_node(&self, node: NodeRef, out: &mut Vec<u8>) {
        out.extend_from_slice(&self.store.value(node).to_le_bytes());
        let b = self.store.children(node);
        let mask = if b == crate::octree::storage::NONE {
            0
        } else {
            self.store.mask(b, node.depth + 1)
        };
        out.push(mask);
        for i in 0..8 {
            if let Some(c) = self.store.child(node, i) {
                self.write_ot_node(c, out);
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
            t.read_ot_node(NodeRef::ROOT, payload, &mut pos)?;
            t.store.size = t.calc_num_nodes();
        }
        Ok(t)
    }

    fn read_ot_node(&mut self, node: NodeRef, data: &[u8], pos: &mut usize) -> Result<()> {
        let rec = data
            .get(*pos..*pos + 5)
            .ok_or_else(|| Error::format(format!(".ot payload truncated at byte {pos}")))?;
        let value = f32::from_le_bytes([rec[0], rec[1], rec[2], rec[3]]);
        let mask = rec[4];
        *pos += 5;
        self.store.set_value(node, value);
        if mask != 0 && node.depth == 16 {
            return Err(Error::format(".ot tree is deeper than 16 levels"));
        }
        for i in 0..8 {
            if mask & (1 << i) != 0 {
                let c = self.store.create_child(node, i);
                self.read_ot_node(c, data, pos)?;
            }
        }
        Ok(())
    }
}
