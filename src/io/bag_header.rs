//! A check of a bag's header before the `rosbag` crate maps it: the magic line, a well-formed
//! bag header record and an `index_pos` inside the file. (The crate slices the file at
//! `index_pos` without checking it, and an unindexed bag — a recording that was not closed —
//! has `index_pos = 0`.)
//!
//! Entry point: [`check_bag_header`].

use crate::{Error, Result};
use std::io::Read;
use std::path::Path;

const MAGIC: &[u8] = b"#ROSBAG V2.0\n";

fn u32_at(buf: &[u8], pos: usize) -> Option<u32> {
    let b = buf.get(pos..pos.checked_add(4)?)?;
    Some(u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
}

/// The `index_pos` field of a header record's fields, if present and 8 bytes long.
fn index_pos(mut fields: &[u8]) -> Option<u64> {
    while !fields.is_empty() {
        let n = u32_at(fields, 0)? as usize;
        let f = fields.get(4..4usize.checked_add(n)?)?;
        fields = &fields[4 + n..];
        if let Some(v) = f.strip_prefix(b"index_pos=".as_slice()) {
            return Some(u64::from_le_bytes(v.try_into().ok()?));
        }
    }
    None
}

/// Checks that `path` is an indexed ROS bag 2.0 whose index lies inside the file.
///
/// # Errors
/// [`Error::Io`] when the file cannot be read; [`Error::Format`] otherwise.
pub(crate) fn check_bag_header(path: &Path) -> Result<()> {
    let file = std::fs::File::open(path)?;
    let len = file.metadata()?.len();
    let mut head = Vec::with_capacity(8192);
    file.take(8192).read_to_end(&mut head)?;
    let err = |msg: &str| Error::format(format!("{}: {msg}", path.display()));
    if !head.starts_with(MAGIC) {
        return Err(err("not a ROS bag 2.0 (missing '#ROSBAG V2.0')"));
    }
    let hlen = u32_at(&head, MAGIC.len()).ok_or_else(|| err("truncated bag header"))? as usize;
    let fields_start = MAGIC.len() + 4;
    let fields = head
        .get(fields_start..fields_start + hlen)
        .ok_or_else(|| err("truncated bag header"))?;
    let index_pos = index_pos(fields).ok_or_else(|| err("bag header without index_pos"))?;
    let dlen = u32_at(&head, fields_start + hlen).ok_or_else(|| err("truncated bag header"))?;
    let first_record = (fields_start + hlen + 4) as u64 + dlen as u64;
    if index_pos == 0 {
        return Err(err(
            "bag is not indexed (index_pos = 0; run `rosbag reindex`)",
        ));
    }
    if index_pos < first_record || index_pos > len {
        return Err(err(&format!(
            "index_pos {index_pos} outside the file ({len} bytes)"
        )));
    }
    Ok(())
}
