//! Byte-level builders of ROS bags 2.0 for the hardening tests: records, connection and message
//! records, chunks with any `compression` and any announced `size` (true or not), and whole bags
//! around them, plus bz2 / lz4 compression of chunk data.

#![allow(dead_code)] // each test file uses its own subset

use octoslam_tools::io::msg_defs::{self, MsgDef};
use octoslam_tools::io::ros_msg::{Header, LaserScanMsg, RosMessage};
use octoslam_tools::io::RosTime;
use std::io::Write;

/// Appends a header field `name=value` with its u32 length.
pub fn field(out: &mut Vec<u8>, name: &str, value: &[u8]) {
    out.extend_from_slice(&((name.len() + 1 + value.len()) as u32).to_le_bytes());
    out.extend_from_slice(name.as_bytes());
    out.push(b'=');
    out.extend_from_slice(value);
}

/// A record: u32 header length, header, u32 data length, data.
pub fn record(header: &[u8], data: &[u8]) -> Vec<u8> {
    let mut out = (header.len() as u32).to_le_bytes().to_vec();
    out.extend_from_slice(header);
    out.extend_from_slice(&(data.len() as u32).to_le_bytes());
    out.extend_from_slice(data);
    out
}

/// A connection record of `def` on `topic`.
pub fn connection(id: u32, topic: &str, def: MsgDef) -> Vec<u8> {
    let mut header = Vec::new();
    field(&mut header, "op", &[0x07]);
    field(&mut header, "conn", &id.to_le_bytes());
    field(&mut header, "topic", topic.as_bytes());
    let mut data = Vec::new();
    field(&mut data, "topic", topic.as_bytes());
    field(&mut data, "type", def.name.as_bytes());
    field(&mut data, "md5sum", def.md5sum.as_bytes());
    field(&mut data, "message_definition", def.definition.as_bytes());
    record(&header, &data)
}

/// A message data record.
pub fn message(id: u32, time: RosTime, data: &[u8]) -> Vec<u8> {
    let mut header = Vec::new();
    field(&mut header, "op", &[0x02]);
    field(&mut header, "conn", &id.to_le_bytes());
    let mut t = time.sec.to_le_bytes().to_vec();
    t.extend_from_slice(&time.nsec.to_le_bytes());
    field(&mut header, "time", &t);
    record(&header, data)
}

/// A chunk record announcing `size` bytes of decompressed data.
pub fn chunk(compression: &str, size: u32, data: &[u8]) -> Vec<u8> {
    let mut header = Vec::new();
    field(&mut header, "op", &[0x05]);
    field(&mut header, "compression", compression.as_bytes());
    field(&mut header, "size", &size.to_le_bytes());
    record(&header, data)
}

/// `#ROSBAG V2.0`, the bag header (index at the end of `records`), `records`, `index`.
pub fn bag(records: &[u8], index: &[u8]) -> Vec<u8> {
    let mut header = Vec::new();
    field(&mut header, "op", &[0x03]);
    let padding = b"    ";
    let header_len = 4 + header.len() + (4 + 10 + 8) + (4 + 15) + (4 + 16) + 4 + padding.len();
    let index_pos = (13 + header_len + records.len()) as u64;
    field(&mut header, "index_pos", &index_pos.to_le_bytes());
    field(&mut header, "conn_count", &1u32.to_le_bytes());
    field(&mut header, "chunk_count", &1u32.to_le_bytes());
    let mut out = b"#ROSBAG V2.0\n".to_vec();
    out.extend(record(&header, padding));
    assert_eq!(out.len() as u64 - 13, header_len as u64);
    out.extend_from_slice(records);
    out.extend_from_slice(index);
    out
}

/// bzip2 at level 9.
pub fn bz2(data: &[u8]) -> Vec<u8> {
    let mut e = bzip2::write::BzEncoder::new(Vec::new(), bzip2::Compression::best());
    e.write_all(data).unwrap();
    e.finish().unwrap()
}

/// The LZ4 frame format (as roslz4 writes it).
pub fn lz4(data: &[u8]) -> Vec<u8> {
    let mut e = lz4::EncoderBuilder::new().build(Vec::new()).unwrap();
    e.write_all(data).unwrap();
    let (out, r) = e.finish();
    r.unwrap();
    out
}

/// An lz4 frame of `n` zero bytes, compressed 1 MiB at a time (an lz4 bomb).
pub fn lz4_zeros(n: usize) -> Vec<u8> {
    let mut e = lz4::EncoderBuilder::new()
        .level(1)
        .build(Vec::new())
        .unwrap();
    let block = vec![0u8; 1 << 20];
    for _ in 0..n / block.len() {
        e.write_all(&block).unwrap();
    }
    let (out, r) = e.finish();
    r.unwrap();
    out
}

/// A serialized LaserScan of `beams` ranges at `sec` s, frame `laser`.
pub fn scan_bytes(beams: usize, sec: u32) -> Vec<u8> {
    let msg = LaserScanMsg {
        header: Header {
            seq: sec,
            stamp: RosTime { sec, nsec: 0 },
            frame_id: "laser".into(),
        },
        angle_min: -1.5,
        angle_max: -1.5 + 0.005 * (beams as f32 - 1.0),
        angle_increment: 0.005,
        range_min: 0.1,
        range_max: 30.0,
        ranges: vec![2.5; beams],
        ..Default::default()
    };
    msg.encode().unwrap()
}

/// The content of one chunk: a `/scan` connection and `count` scans of `beams` ranges.
pub fn scan_chunk_content(count: u32, beams: usize) -> Vec<u8> {
    let mut content = connection(0, "/scan", msg_defs::LASER_SCAN);
    for k in 0..count {
        let t = RosTime {
            sec: 1 + k,
            nsec: 0,
        };
        content.extend(message(0, t, &scan_bytes(beams, 1 + k)));
    }
    content
}

/// A bag of `copies` identical bz2 chunks, each `count` scans of `beams` ranges: a few hundred
/// bytes per chunk on disk, `count × (4 beams + ≈ 100)` bytes decompressed.
pub fn bz2_bomb(copies: usize, count: u32, beams: usize) -> Vec<u8> {
    let content = scan_chunk_content(count, beams);
    let one = chunk("bz2", content.len() as u32, &bz2(&content));
    let records: Vec<u8> = (0..copies).flat_map(|_| one.iter().copied()).collect();
    bag(&records, &connection(0, "/scan", msg_defs::LASER_SCAN))
}
