//! The record layer of a ROS bag 2.0 file (docs/design.md §17.4): a record is a u32 header
//! length, a header of `name=value` fields (each with its u32 length), a u32 data length and the
//! data. Every length read from the file is checked against what is left of the file (or of the
//! decompressed chunk) before anything is allocated, and every allocation sized by the file is
//! fallible (`try_reserve`), so a lying length is an error, never an abort.
//!
//! Entry points: [`Fields`] (a parsed header), [`read_head`] / [`read_vec`] (records of the
//! file), [`split_record`] (records inside a decompressed chunk).

use super::RosTime;
use std::io::Read;

/// Message data record.
pub(crate) const OP_MSG_DATA: u8 = 0x02;
/// Bag header record.
pub(crate) const OP_BAG_HEADER: u8 = 0x03;
/// Chunk record.
pub(crate) const OP_CHUNK: u8 = 0x05;
/// Connection record.
pub(crate) const OP_CONNECTION: u8 = 0x07;

/// Largest record header accepted (real ones are under 200 bytes).
const MAX_HEADER: u32 = 1 << 20;

/// The fields of one record header, checked to be well formed.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Fields<'a>(&'a [u8]);

impl<'a> Fields<'a> {
    /// Checks that `raw` is a sequence of length-prefixed `name=value` fields.
    pub(crate) fn parse(raw: &'a [u8]) -> Result<Self, String> {
        let mut rest = raw;
        while !rest.is_empty() {
            let (f, tail) = take_field(rest).ok_or("header field runs past the header")?;
            if !f.contains(&b'=') {
                return Err("header field without '='".into());
            }
            rest = tail;
        }
        Ok(Fields(raw))
    }

    /// The value of field `name`, if present.
    pub(crate) fn get(&self, name: &str) -> Option<&'a [u8]> {
        let mut rest = self.0;
        while let Some((f, tail)) = take_field(rest) {
            if let Some(v) = f.strip_prefix(name.as_bytes()) {
                if let Some(v) = v.strip_prefix(b"=".as_slice()) {
                    return Some(v);
                }
            }
            rest = tail;
        }
        None
    }

    fn fixed<const N: usize>(&self, name: &str) -> Result<[u8; N], String> {
        let v = self
            .get(name)
            .ok_or_else(|| format!("header without '{name}'"))?;
        v.try_into()
            .map_err(|_| format!("'{name}' has {} bytes, expected {N}", v.len()))
    }

    /// The record's op code.
    pub(crate) fn op(&self) -> Result<u8, String> {
        Ok(self.fixed::<1>("op")?[0])
    }

    /// A little-endian u32 field.
    pub(crate) fn u32(&self, name: &str) -> Result<u32, String> {
        Ok(u32::from_le_bytes(self.fixed(name)?))
    }

    /// A little-endian u64 field.
    pub(crate) fn u64(&self, name: &str) -> Result<u64, String> {
        Ok(u64::from_le_bytes(self.fixed(name)?))
    }

    /// A `time` field (u32 seconds, u32 nanoseconds; nanoseconds ≥ 10⁹ carry into seconds).
    pub(crate) fn time(&self, name: &str) -> Result<RosTime, String> {
        let b: [u8; 8] = self.fixed(name)?;
        let sec = u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as u64;
        let nsec = u32::from_le_bytes([b[4], b[5], b[6], b[7]]) as u64;
        let nanos = sec * 1_000_000_000 + nsec;
        Ok(RosTime {
            sec: (nanos / 1_000_000_000) as u32,
            nsec: (nanos % 1_000_000_000) as u32,
        })
    }

    /// A string field (invalid UTF-8 replaced).
    pub(crate) fn string(&self, name: &str) -> Result<String, String> {
        let v = self
            .get(name)
            .ok_or_else(|| format!("header without '{name}'"))?;
        Ok(String::from_utf8_lossy(v).into_owned())
    }
}

/// Splits one length-prefixed field off `buf`.
fn take_field(buf: &[u8]) -> Option<(&[u8], &[u8])> {
    let n = u32::from_le_bytes(buf.get(..4)?.try_into().ok()?) as usize;
    let end = 4usize.checked_add(n)?;
    Some((buf.get(4..end)?, &buf[end..]))
}

/// `n` bytes of `r` in a fallibly allocated buffer.
pub(crate) fn read_vec(r: &mut impl Read, n: u64) -> Result<Vec<u8>, String> {
    let n = usize::try_from(n).map_err(|_| format!("{n} bytes do not fit in memory"))?;
    let mut buf = Vec::new();
    buf.try_reserve_exact(n)
        .map_err(|_| format!("cannot allocate {n} bytes"))?;
    r.take(n as u64)
        .read_to_end(&mut buf)
        .map_err(|e| e.to_string())?;
    if buf.len() != n {
        return Err(format!(
            "file ends {} bytes into a {n}-byte field",
            buf.len()
        ));
    }
    Ok(buf)
}

fn read_u32(r: &mut impl Read) -> Result<u32, String> {
    let mut b = [0u8; 4];
    r.read_exact(&mut b)
        .map_err(|_| "file ends inside a record length".to_string())?;
    Ok(u32::from_le_bytes(b))
}

/// A record's header, read from the file, and the length of the data that follows it.
#[derive(Debug)]
pub(crate) struct RecordHead {
    /// The raw header (parse with [`Fields::parse`]).
    pub(crate) header: Vec<u8>,
    /// Bytes of data after the header.
    pub(crate) data_len: u32,
}

impl RecordHead {
    /// Bytes the whole record takes in the file.
    pub(crate) fn total_len(&self) -> u64 {
        8 + self.header.len() as u64 + self.data_len as u64
    }
}

/// Reads a record's header and data length; the record must fit in the `left` bytes that are
/// left of its section.
pub(crate) fn read_head(r: &mut impl Read, left: u64) -> Result<RecordHead, String> {
    let hlen = read_u32(r)?;
    if hlen > MAX_HEADER || 8 + hlen as u64 > left {
        return Err(format!(
            "header of {hlen} bytes does not fit in the {left} bytes left"
        ));
    }
    let header = read_vec(r, hlen as u64)?;
    let data_len = read_u32(r)?;
    let head = RecordHead { header, data_len };
    if head.total_len() > left {
        return Err(format!(
            "record of {} bytes does not fit in the {left} bytes left",
            head.total_len()
        ));
    }
    Ok(head)
}

/// Splits the first record off `buf` (a decompressed chunk): its header fields, its data and the
/// rest of the buffer.
pub(crate) fn split_record(buf: &[u8]) -> Result<(Fields<'_>, &[u8], &[u8]), String> {
    let short = || format!("record runs past the chunk ({} bytes left)", buf.len());
    let (header, rest) = take_field(buf).ok_or_else(short)?;
    let (data, rest) = take_field(rest).ok_or_else(short)?;
    Ok((Fields::parse(header)?, data, rest))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn field(out: &mut Vec<u8>, name: &str, value: &[u8]) {
        out.extend_from_slice(&((name.len() + 1 + value.len()) as u32).to_le_bytes());
        out.extend_from_slice(name.as_bytes());
        out.push(b'=');
        out.extend_from_slice(value);
    }

    #[test]
    fn fields_and_records() {
        let mut h = Vec::new();
        field(&mut h, "op", &[OP_MSG_DATA]);
        field(&mut h, "conn", &7u32.to_le_bytes());
        field(&mut h, "time", &[1, 0, 0, 0, 0x00, 0xca, 0x9a, 0x3b]);
        let f = Fields::parse(&h).unwrap();
        assert_eq!((f.op(), f.u32("conn")), (Ok(OP_MSG_DATA), Ok(7)));
        assert_eq!(f.time("time"), Ok(RosTime { sec: 2, nsec: 0 }));
        assert!(f.u64("conn").is_err() && f.get("con").is_none());
        let mut rec = (h.len() as u32).to_le_bytes().to_vec();
        rec.extend(&h);
        rec.extend(3u32.to_le_bytes());
        rec.extend(b"abcZ");
        let (f, data, rest) = split_record(&rec).unwrap();
        assert_eq!((f.u32("conn"), data, rest), (Ok(7), &b"abc"[..], &b"Z"[..]));
        assert!(split_record(&rec[..rec.len() - 2]).is_err());
        let head = read_head(&mut rec.as_slice(), rec.len() as u64).unwrap();
        assert_eq!((head.data_len, head.total_len()), (3, rec.len() as u64 - 1));
        assert!(read_head(&mut rec.as_slice(), 20).is_err());
    }

    #[test]
    fn lying_lengths_are_errors() {
        assert!(Fields::parse(&[9, 0, 0, 0, b'a']).is_err());
        assert!(Fields::parse(&[1, 0, 0, 0, b'a']).is_err());
        assert!(read_vec(&mut [1u8, 2].as_slice(), 3).is_err());
        assert!(read_vec(&mut [1u8].as_slice(), u64::MAX).is_err());
        let huge = [0xff, 0xff, 0xff, 0x7f];
        assert!(read_head(&mut huge.as_slice(), u64::MAX).is_err());
    }
}
