//! [`RefOcTree`] `.bt` / `.ot` serialisation and the three node iterators ([`NodeRecord`]).

use std::ffi::{c_int, c_void};
use std::ptr::NonNull;

use super::{check, ffi, RefOcTree};

/// One node as OctoMap's iterators report it.
///
/// Layout is `#[repr(C)]` and identical to the shim's `octoslam_ref_node`.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NodeRecord {
    /// `getKey()`: the node's center key at its depth.
    pub key: [u16; 3],
    /// `getDepth()` (root = 0, finest = 16).
    pub depth: u8,
    /// The node's log-odds value.
    pub value: f32,
    /// `getSize()`: edge length (m).
    pub size: f64,
    /// `getX()`, `getY()`, `getZ()`: the node's center (m, f64).
    pub coord: [f64; 3],
}

/// Runs one shim read that produces a tree or an error message.
fn read_tree(
    call: impl FnOnce(*mut *mut ffi::Tree, ffi::Sink, *mut c_void) -> ffi::Status,
) -> Result<RefOcTree, String> {
    let mut raw: *mut ffi::Tree = std::ptr::null_mut();
    let (status, msg) = ffi::collect::<u8>(|sink, ctx| call(&mut raw, sink, ctx));
    match (status, NonNull::new(raw)) {
        (ffi::STATUS_OK, Some(ptr)) => Ok(RefOcTree::from_raw(ptr)),
        (ffi::STATUS_EXCEPTION, _) => Err(format!("C++ exception: {}", ffi::last_error())),
        _ => Err(String::from_utf8_lossy(&msg).into_owned()),
    }
}

impl RefOcTree {
    fn write(&mut self, format: c_int, what: &str) -> Vec<u8> {
        // SAFETY: valid handle and a byte sink.
        let (s, bytes) = ffi::collect::<u8>(|sink, ctx| unsafe {
            ffi::octoslam_ref_tree_write(self.raw_mut(), format, sink, ctx)
        });
        check(s, what);
        bytes
    }

    /// `writeBinary(stream)`: `.bt` bytes after `toMaxLikelihood()` and `prune()` of the live
    /// tree (the tree itself is changed, as in OctoMap).
    pub fn write_binary(&mut self) -> Vec<u8> {
        self.write(ffi::FORMAT_BINARY, "writeBinary")
    }

    /// `writeBinaryConst(stream)`: `.bt` bytes of the tree as it is.
    pub fn write_binary_const(&self) -> Vec<u8> {
        // SAFETY: valid handle and a byte sink; writeBinaryConst is a const C++ call.
        let (s, bytes) = ffi::collect::<u8>(|sink, ctx| unsafe {
            ffi::octoslam_ref_tree_write(self.raw_mut(), ffi::FORMAT_BINARY_CONST, sink, ctx)
        });
        check(s, "writeBinaryConst");
        bytes
    }

    /// `AbstractOcTree::write(stream)`: `.ot` bytes (full tree, log-odds verbatim).
    pub fn write_ot(&self) -> Vec<u8> {
        // SAFETY: valid handle and a byte sink; write is a const C++ call.
        let (s, bytes) = ffi::collect::<u8>(|sink, ctx| unsafe {
            ffi::octoslam_ref_tree_write(self.raw_mut(), ffi::FORMAT_OT, sink, ctx)
        });
        check(s, "write");
        bytes
    }

    /// `OcTree(resolution_hint)` then `readBinary(stream over bytes)`.
    ///
    /// # Errors
    /// When `readBinary` returns false (bad header, node count mismatch, …; OctoMap's reason is
    /// on stderr), or when the data is truncated. OctoMap's recursive reader does not check the
    /// stream and would branch on uninitialised bytes past the end; the shim appends zero padding
    /// (so it reads "no children" instead and stops deterministically) and reports any read past
    /// the real end as an error. One divergence follows: a header whose `data` line ends at EOF
    /// without its newline is an error here. Deeply nested hostile payloads still recurse once
    /// per level in OctoMap (stack use grows with the file length).
    pub fn read_binary(bytes: &[u8], resolution_hint: f64) -> Result<RefOcTree, String> {
        read_tree(|out, sink, ctx| {
            // SAFETY: the byte slice is valid for the call; out and the error sink are ours.
            unsafe {
                ffi::octoslam_ref_tree_read_binary(
                    bytes.as_ptr(),
                    bytes.len(),
                    resolution_hint,
                    out,
                    sink,
                    ctx,
                )
            }
        })
    }

    /// `AbstractOcTree::read(stream over bytes)` (the `.ot` factory).
    ///
    /// # Errors
    /// When the read fails, the data is truncated (handled as in [`RefOcTree::read_binary`]),
    /// or the tree read is not an `OcTree` (the message names its type, e.g. `ColorOcTree`).
    pub fn read_ot(bytes: &[u8]) -> Result<RefOcTree, String> {
        read_tree(|out, sink, ctx| {
            // SAFETY: the byte slice is valid for the call; out and the error sink are ours.
            unsafe { ffi::octoslam_ref_tree_read_ot(bytes.as_ptr(), bytes.len(), out, sink, ctx) }
        })
    }

    fn nodes(&self, query: ffi::IterQuery, what: &str) -> Vec<NodeRecord> {
        // SAFETY: valid handle, query, and a sink over NodeRecord (same layout as the shim's).
        let (s, recs) = ffi::collect::<NodeRecord>(|sink, ctx| unsafe {
            ffi::octoslam_ref_tree_nodes(self.raw(), &query, sink, ctx)
        });
        check(s, what);
        recs
    }

    /// Every node from `begin_tree(max_depth)` (pre-order; `max_depth` 0 means 16).
    pub fn tree_nodes(&self, max_depth: u8) -> Vec<NodeRecord> {
        let q = ffi::IterQuery {
            kind: ffi::ITER_TREE,
            max_depth,
            min_key: [0; 3],
            max_key: [0; 3],
        };
        self.nodes(q, "tree_iterator")
    }

    /// Every node from `begin_leafs(max_depth)`.
    pub fn leaf_nodes(&self, max_depth: u8) -> Vec<NodeRecord> {
        let q = ffi::IterQuery {
            kind: ffi::ITER_LEAF,
            max_depth,
            min_key: [0; 3],
            max_key: [0; 3],
        };
        self.nodes(q, "leaf_iterator")
    }

    /// Every node from `begin_leafs_bbx(min_key, max_key, max_depth)` (inclusive key box).
    pub fn leaf_bbx_nodes(
        &self,
        min_key: [u16; 3],
        max_key: [u16; 3],
        max_depth: u8,
    ) -> Vec<NodeRecord> {
        let q = ffi::IterQuery {
            kind: ffi::ITER_LEAF_BBX,
            max_depth,
            min_key,
            max_key,
        };
        self.nodes(q, "leaf_bbx_iterator")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn garbage_is_an_error_not_a_crash() {
        assert!(RefOcTree::read_binary(b"not an octree", 0.1).is_err());
        assert!(RefOcTree::read_ot(b"").is_err());
    }

    #[test]
    fn every_truncation_is_an_error() {
        let mut t = RefOcTree::new(0.1);
        t.update_node_point([0.05, 0.05, 0.05], true, false);
        t.update_node_point([-0.05, 0.05, 0.05], false, false);
        let (bt, ot) = (t.write_binary_const(), t.write_ot());
        for cut in 0..bt.len() {
            assert!(
                RefOcTree::read_binary(&bt[..cut], 0.1).is_err(),
                ".bt cut at {cut}"
            );
        }
        for cut in 0..ot.len() {
            assert!(RefOcTree::read_ot(&ot[..cut]).is_err(), ".ot cut at {cut}");
        }
        assert!(RefOcTree::read_binary(&bt, 0.1).is_ok() && RefOcTree::read_ot(&ot).is_ok());
    }

    #[test]
    fn empty_tree_round_trips_through_both_formats() {
        let t = RefOcTree::new(0.05);
        let bt = RefOcTree::read_binary(&t.write_binary_const(), 0.1).expect("read .bt");
        let ot = RefOcTree::read_ot(&t.write_ot()).expect("read .ot");
        assert!(bt.eq(&t) && ot.eq(&t));
        assert!(t.tree_nodes(0).is_empty());
    }
}
