//! A check of a bag's structure before the `rosbag` crate maps it: the magic line, a well-formed
//! bag header record, an `index_pos` inside the file, and records in the chunk section whose
//! lengths fit the file and whose compressed chunks announce a plausible uncompressed size. (The
//! crate slices the file at `index_pos` without checking it — an unindexed bag, a recording that
//! was not closed, has `index_pos = 0` — and allocates a compressed chunk's announced size before
//! decompressing it.)
//!
//! Entry point: [`check_bag_header`].

use octoslam::{Error, Result};
use std::io::{BufReader, Read, Seek, SeekFrom};
use std::path::Path;

/// Largest record header accepted in the chunk section (real ones are < 200 bytes).
const MAX_RECORD_HEADER: u32 = 1 << 20;
/// A compressed chunk may announce at most this size, or 1000 × its compressed length if larger
/// (rosbag's chunks are 768 KiB uncompressed by default).
const MAX_CHUNK_SIZE: u64 = 64 << 20;

const MAGIC: &[u8] = b"#ROSBAG V2.0\n";

fn u32_at(buf: &[u8], pos: usize) -> Option<u32> {
    let b = buf.get(pos..pos.checked_add(4)?)?;
    Some(u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
}

/// The value of field `name` in a record header, if present.
fn field<'a>(mut fields: &'a [u8], name: &[u8]) -> Option<&'a [u8]> {
    while !fields.is_empty() {
        let n = u32_at(fields, 0)? as usize;
        let f = fields.get(4..4usize.checked_add(n)?)?;
        fields = &fields[4 + n..];
        if let Some(v) = f
            .strip_prefix(name)
            .and_then(|v| v.strip_prefix(b"=".as_slice()))
        {
            return Some(v);
        }
    }
    None
}

fn index_pos(fields: &[u8]) -> Option<u64> {
    Some(u64::from_le_bytes(
        field(fields, b"index_pos")?.try_into().ok()?,
    ))
}

fn read_u32(r: &mut impl Read) -> std::io::Result<u32> {
    let mut b = [0u8; 4];
    r.read_exact(&mut b)?;
    Ok(u32::from_le_bytes(b))
}

/// Walks the records in `[start, end)` and checks their lengths and chunk sizes.
fn check_chunk_section(
    file: std::fs::File,
    start: u64,
    end: u64,
) -> std::result::Result<(), String> {
    let mut r = BufReader::new(file);
    r.seek(SeekFrom::Start(start)).map_err(|e| e.to_string())?;
    let mut pos = start;
    while pos < end {
        let short = || format!("record at {pos} runs past the chunk section");
        let hlen = read_u32(&mut r).map_err(|_| short())?;
        if hlen > MAX_RECORD_HEADER || pos + 8 + hlen as u64 > end {
            return Err(short());
        }
        let mut header = vec![0u8; hlen as usize];
        r.read_exact(&mut header).map_err(|_| short())?;
        let dlen = read_u32(&mut r).map_err(|_| short())? as u64;
        if pos + 8 + hlen as u64 + dlen > end {
            return Err(short());
        }
        let compressed = field(&header, b"compression").is_some_and(|c| c != b"none");
        let size =
            field(&header, b"size").and_then(|v| Some(u32::from_le_bytes(v.try_into().ok()?)));
        if let (true, Some(size)) = (compressed, size) {
            if size as u64 > MAX_CHUNK_SIZE.max(dlen * 1000) {
                return Err(format!("chunk at {pos} announces {size} bytes from {dlen}"));
            }
        }
        r.seek_relative(dlen as i64).map_err(|e| e.to_string())?;
        pos += 8 + hlen as u64 + dlen;
    }
    Ok(())
}

/// Checks that `path` is an indexed ROS bag 2.0 whose index lies inside the file and whose
/// chunk section is made of records that fit it, with plausible chunk sizes.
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
    check_chunk_section(std::fs::File::open(path)?, first_record, index_pos).map_err(|e| err(&e))
}
