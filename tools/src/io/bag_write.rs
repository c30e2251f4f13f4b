//! A ROS bag format 2.0 writer (uncompressed chunks), written from the format description at
//! <http://wiki.ros.org/Bags/Format/2.0>:
//!
//! ```text
//! "#ROSBAG V2.0\n"
//! bag header record (op 0x03: index_pos, conn_count, chunk_count), padded to 4096 bytes
//! per chunk: chunk record (op 0x05, compression=none, size) holding connection records (op 0x07,
//!            first use of a connection) and message data records (op 0x02: conn, time),
//!            then one index data record (op 0x04, ver 1: time + offset per message) per connection
//! index section (at index_pos): every connection record, then one chunk info record (op 0x06)
//!            per chunk
//! ```
//!
//! The bag header is rewritten by [`BagWriter::finish`]; a bag whose writer was dropped without
//! `finish` has `index_pos = 0` and needs `rosbag reindex`.
//!
//! Entry points: [`BagWriter::create`], [`BagWriter::new`], [`BagWriter::write`],
//! [`BagWriter::finish`].

use super::msg_defs::MsgDef;
use super::ros_msg::RosMessage;
use super::ros_wire::RosTime;
use octoslam::{Error, Result};
use std::collections::{BTreeMap, HashMap};
use std::io::{BufWriter, Seek, SeekFrom, Write};
use std::path::Path;

const MAGIC: &[u8] = b"#ROSBAG V2.0\n";
/// Size of the bag header record's header + padding, as rosbag writes it.
const BAG_HEADER_PADDED: usize = 4096;
/// rosbag's default chunk size.
const CHUNK_THRESHOLD: usize = 768 * 1024;

/// Appends a header field `name=value` with its u32 length.
fn field(out: &mut Vec<u8>, name: &str, value: &[u8]) {
    out.extend_from_slice(&((name.len() + 1 + value.len()) as u32).to_le_bytes());
    out.extend_from_slice(name.as_bytes());
    out.push(b'=');
    out.extend_from_slice(value);
}

fn time_bytes(t: RosTime) -> [u8; 8] {
    let mut b = [0u8; 8];
    b[..4].copy_from_slice(&t.sec.to_le_bytes());
    b[4..].copy_from_slice(&t.nsec.to_le_bytes());
    b
}

/// Appends a record: u32 header length, header, u32 data length, data.
fn record(out: &mut Vec<u8>, header: &[u8], data: &[u8]) -> Result<()> {
    for part in [header, data] {
        let n = u32::try_from(part.len()).map_err(|_| Error::invalid("bag record over 4 GiB"))?;
        out.extend_from_slice(&n.to_le_bytes());
        out.extend_from_slice(part);
    }
    Ok(())
}

#[derive(Debug)]
struct Connection {
    topic: String,
    def: MsgDef,
    callerid: String,
    latching: bool,
}

impl Connection {
    fn append_record(&self, id: u32, out: &mut Vec<u8>) -> Result<()> {
        let mut header = Vec::new();
        field(&mut header, "op", &[0x07]);
        field(&mut header, "conn", &id.to_le_bytes());
        field(&mut header, "topic", self.topic.as_bytes());
        let mut data = Vec::new();
        field(&mut data, "topic", self.topic.as_bytes());
        field(&mut data, "type", self.def.name.as_bytes());
        field(&mut data, "md5sum", self.def.md5sum.as_bytes());
        field(
            &mut data,
            "message_definition",
            self.def.definition.as_bytes(),
        );
        if !self.callerid.is_empty() {
            field(&mut data, "callerid", self.callerid.as_bytes());
        }
        if self.latching {
            field(&mut data, "latching", b"1");
        }
        record(out, &header, &data)
    }
}

#[derive(Debug)]
struct ChunkInfo {
    pos: u64,
    start: RosTime,
    end: RosTime,
    counts: Vec<(u32, u32)>,
}

/// Writes a ROS 1 bag (format 2.0, uncompressed chunks) that `rosbag info`, `rosbag play` and
/// the rosbag Python API read. One connection per (topic, type, callerid); `/tf_static`
/// connections are marked latching.
#[derive(Debug)]
pub struct BagWriter<W: Write + Seek> {
    out: W,
    /// Stream position of the magic line.
    start: u64,
    /// Current stream position.
    pos: u64,
    connections: Vec<Connection>,
    ids: HashMap<(String, &'static str, String), u32>,
    chunk: Vec<u8>,
    /// Index entries of the current chunk per connection: (time, offset in chunk).
    chunk_index: BTreeMap<u32, Vec<(RosTime, u32)>>,
    chunks: Vec<ChunkInfo>,
}

impl BagWriter<BufWriter<std::fs::File>> {
    /// Creates (or truncates) the bag file at `path`.
    ///
    /// # Errors
    /// [`Error::Io`] when the file cannot be created or written.
    pub fn create(path: impl AsRef<Path>) -> Result<Self> {
        BagWriter::new(BufWriter::new(std::fs::File::create(path)?))
    }
}

impl<W: Write + Seek> BagWriter<W> {
    /// Starts a bag at the current position of `out` (normally an empty file).
    ///
    /// # Errors
    /// [`Error::Io`] on write failure.
    pub fn new(mut out: W) -> Result<Self> {
        let start = out.stream_position()?;
        out.write_all(MAGIC)?;
        let header = bag_header_record(0, 0, 0)?;
        out.write_all(&header)?;
        let pos = start + (MAGIC.len() + header.len()) as u64;
        let (connections, ids, chunks) = (Vec::new(), HashMap::new(), Vec::new());
        let (chunk, chunk_index) = (Vec::new(), BTreeMap::new());
        Ok(BagWriter {
            out,
            start,
            pos,
            connections,
            ids,
            chunk,
            chunk_index,
            chunks,
        })
    }

    /// Appends `msg` on `topic` with record time `time` (rosbag's receive time; normally the
    /// message's header stamp). Messages need not be in time order.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] for an empty topic or an over-long message; [`Error::Io`] on
    /// write failure.
    pub fn write<M: RosMessage>(&mut self, topic: &str, time: RosTime, msg: &M) -> Result<()> {
        self.write_raw(topic, M::DEF, "", time, &msg.encode()?)
    }

    /// Appends an already serialized message of type `def`. Each distinct (topic, type,
    /// `callerid`) gets its own connection, as `rosbag record` gives each publisher one; an empty
    /// `callerid` is left out of the connection record.
    ///
    /// # Errors
    /// As [`BagWriter::write`].
    pub fn write_raw(
        &mut self,
        topic: &str,
        def: MsgDef,
        callerid: &str,
        time: RosTime,
        data: &[u8],
    ) -> Result<()> {
        if topic.is_empty() {
            return Err(Error::invalid("empty bag topic"));
        }
        let id = self.connection_id(topic, def, callerid)?;
        let offset =
            u32::try_from(self.chunk.len()).map_err(|_| Error::invalid("chunk over 4 GiB"))?;
        let mut header = Vec::new();
        field(&mut header, "op", &[0x02]);
        field(&mut header, "conn", &id.to_le_bytes());
        field(&mut header, "time", &time_bytes(time));
        record(&mut self.chunk, &header, data)?;
        self.chunk_index.entry(id).or_default().push((time, offset));
        if self.chunk.len() >= CHUNK_THRESHOLD {
            self.flush_chunk()?;
        }
        Ok(())
    }

    /// The connection for (topic, type, callerid), writing its record into the chunk on first use.
    fn connection_id(&mut self, topic: &str, def: MsgDef, callerid: &str) -> Result<u32> {
        let key = (topic.to_owned(), def.name, callerid.to_owned());
        if let Some(&id) = self.ids.get(&key) {
            return Ok(id);
        }
        let id = u32::try_from(self.connections.len())
            .map_err(|_| Error::invalid("too many connections"))?;
        let latching = topic.trim_start_matches('/') == "tf_static";
        let conn = Connection {
            topic: key.0.clone(),
            def,
            callerid: key.2.clone(),
            latching,
        };
        conn.append_record(id, &mut self.chunk)?;
        self.connections.push(conn);
        self.ids.insert(key, id);
        Ok(id)
    }

    /// Writes the current chunk record and its index data records.
    fn flush_chunk(&mut self) -> Result<()> {
        if self.chunk.is_empty() {
            return Ok(());
        }
        let mut header = Vec::new();
        field(&mut header, "op", &[0x05]);
        field(&mut header, "compression", b"none");
        field(
            &mut header,
            "size",
            &(self.chunk.len() as u32).to_le_bytes(),
        );
        let mut out = Vec::with_capacity(self.chunk.len() + 256);
        record(&mut out, &header, &self.chunk)?;
        let latest = RosTime {
            sec: u32::MAX,
            nsec: u32::MAX,
        };
        let (start, end) = (latest, RosTime::default());
        let mut info = ChunkInfo {
            pos: self.pos,
            start,
            end,
            counts: Vec::new(),
        };
        for (&id, entries) in self.chunk_index.iter_mut() {
            entries.sort_by_key(|e| e.0);
            info.start = info.start.min(entries[0].0);
            info.end = info.end.max(entries[entries.len() - 1].0);
            info.counts.push((id, entries.len() as u32));
            append_index_data(&mut out, id, entries)?;
        }
        self.emit(&out)?;
        self.chunks.push(info);
        self.chunk.clear();
        self.chunk_index.clear();
        Ok(())
    }

    fn emit(&mut self, bytes: &[u8]) -> Result<()> {
        self.out.write_all(bytes)?;
        self.pos += bytes.len() as u64;
        Ok(())
    }

    /// Writes the last chunk, the index section and the final bag header; returns the output.
    ///
    /// # Errors
    /// [`Error::Io`] on write or seek failure.
    pub fn finish(mut self) -> Result<W> {
        self.flush_chunk()?;
        let index_pos = self.pos;
        let mut out = Vec::new();
        for (id, conn) in self.connections.iter().enumerate() {
            conn.append_record(id as u32, &mut out)?;
        }
        for c in &self.chunks {
            append_chunk_info(&mut out, c)?;
        }
        self.emit(&out)?;
        let header = bag_header_record(
            index_pos,
            self.connections.len() as u32,
            self.chunks.len() as u32,
        )?;
        self.out
            .seek(SeekFrom::Start(self.start + MAGIC.len() as u64))?;
        self.out.write_all(&header)?;
        self.out.seek(SeekFrom::End(0))?;
        self.out.flush()?;
        Ok(self.out)
    }
}

/// The bag header record, its header padded with spaces to 4096 bytes as rosbag does.
fn bag_header_record(index_pos: u64, conn_count: u32, chunk_count: u32) -> Result<Vec<u8>> {
    let mut header = Vec::new();
    field(&mut header, "op", &[0x03]);
    field(&mut header, "index_pos", &index_pos.to_le_bytes());
    field(&mut header, "conn_count", &conn_count.to_le_bytes());
    field(&mut header, "chunk_count", &chunk_count.to_le_bytes());
    let padding = vec![b' '; BAG_HEADER_PADDED - header.len()];
    let mut out = Vec::with_capacity(BAG_HEADER_PADDED + 8);
    record(&mut out, &header, &padding)?;
    Ok(out)
}

fn append_index_data(out: &mut Vec<u8>, id: u32, entries: &[(RosTime, u32)]) -> Result<()> {
    let mut header = Vec::new();
    field(&mut header, "op", &[0x04]);
    field(&mut header, "ver", &1u32.to_le_bytes());
    field(&mut header, "conn", &id.to_le_bytes());
    field(&mut header, "count", &(entries.len() as u32).to_le_bytes());
    let mut data = Vec::with_capacity(entries.len() * 12);
    for (t, offset) in entries {
        data.extend_from_slice(&time_bytes(*t));
        data.extend_from_slice(&offset.to_le_bytes());
    }
    record(out, &header, &data)
}

fn append_chunk_info(out: &mut Vec<u8>, c: &ChunkInfo) -> Result<()> {
    let mut header = Vec::new();
    field(&mut header, "op", &[0x06]);
    field(&mut header, "ver", &1u32.to_le_bytes());
    field(&mut header, "chunk_pos", &c.pos.to_le_bytes());
    field(&mut header, "start_time", &time_bytes(c.start));
    field(&mut header, "end_time", &time_bytes(c.end));
    field(&mut header, "count", &(c.counts.len() as u32).to_le_bytes());
    let mut data = Vec::with_capacity(c.counts.len() * 8);
    for (id, n) in &c.counts {
        data.extend_from_slice(&id.to_le_bytes());
        data.extend_from_slice(&n.to_le_bytes());
    }
    record(out, &header, &data)
}

/// A bag of one chunk record (`compression`, announced `size`, `data` as given, true or not)
/// whose index section holds a `/scan` LaserScan connection with id 0: the frame of the
/// `bag_chunk` fuzz target.
///
/// # Errors
/// [`Error::InvalidArgument`] when `data` exceeds 4 GiB.
pub(crate) fn single_chunk_bag(compression: &str, size: u32, data: &[u8]) -> Result<Vec<u8>> {
    let mut header = Vec::new();
    field(&mut header, "op", &[0x05]);
    field(&mut header, "compression", compression.as_bytes());
    field(&mut header, "size", &size.to_le_bytes());
    let mut chunk = Vec::new();
    record(&mut chunk, &header, data)?;
    let conn = Connection {
        topic: "/scan".into(),
        def: super::msg_defs::LASER_SCAN,
        callerid: String::new(),
        latching: false,
    };
    let first = bag_header_record(0, 1, 1)?;
    let index_pos = (MAGIC.len() + first.len() + chunk.len()) as u64;
    let mut out = MAGIC.to_vec();
    out.extend(bag_header_record(index_pos, 1, 1)?);
    out.extend(chunk);
    conn.append_record(0, &mut out)?;
    Ok(out)
}

#[cfg(test)]
#[path = "bag_tests.rs"]
mod tests;
