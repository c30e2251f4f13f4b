//! The start of a ROS bag 2.0 file: the magic line and the bag header record, whose
//! `index_pos` splits the file into the chunk section and the index section (connection and
//! chunk-info records). An unindexed bag — a recording that was not closed — has
//! `index_pos = 0` and needs `rosbag reindex`.
//!
//! Entry point: [`read_layout`] → [`BagLayout`].

use super::bag_record::{read_head, read_vec, Fields, OP_BAG_HEADER};
use std::io::Read;

const MAGIC: &[u8] = b"#ROSBAG V2.0\n";

/// Where a bag's sections lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct BagLayout {
    /// Offset of the first record after the bag header (the chunk section).
    pub(crate) chunks_start: u64,
    /// Offset of the index section (connection and chunk-info records) up to the end.
    pub(crate) index_pos: u64,
    /// File length.
    pub(crate) len: u64,
}

/// Reads the magic line and the bag header record of a file of `len` bytes from its start.
///
/// # Errors
/// A reason when the file is not a ROS bag 2.0, its header is malformed, it is not indexed, or
/// its `index_pos` lies outside the file.
pub(crate) fn read_layout(r: &mut impl Read, len: u64) -> Result<BagLayout, String> {
    let magic = read_vec(r, MAGIC.len() as u64).unwrap_or_default();
    if magic != MAGIC {
        return Err("not a ROS bag 2.0 (missing '#ROSBAG V2.0')".into());
    }
    let left = len - MAGIC.len() as u64;
    let head = read_head(r, left).map_err(|e| format!("bag header: {e}"))?;
    let fields = Fields::parse(&head.header).map_err(|e| format!("bag header: {e}"))?;
    if fields.op() != Ok(OP_BAG_HEADER) {
        return Err("first record is not a bag header".into());
    }
    let index_pos = fields
        .u64("index_pos")
        .map_err(|e| format!("bag header: {e}"))?;
    // The header's data is padding.
    let pad = std::io::copy(&mut r.take(head.data_len as u64), &mut std::io::sink());
    if pad.ok() != Some(head.data_len as u64) {
        return Err("file ends inside the bag header".into());
    }
    let chunks_start = MAGIC.len() as u64 + head.total_len();
    if index_pos == 0 {
        return Err("bag is not indexed (index_pos = 0; run `rosbag reindex`)".into());
    }
    if index_pos < chunks_start || index_pos > len {
        return Err(format!(
            "index_pos {index_pos} outside the file ({len} bytes)"
        ));
    }
    Ok(BagLayout {
        chunks_start,
        index_pos,
        len,
    })
}
