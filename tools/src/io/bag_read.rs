//! Reading ROS 1 bags (format 2.0) as a stream, chunk by chunk and message by message
//! (docs/design.md §17.4–§17.5): the connections of the index section first, then every record
//! of the chunk section in file order; each chunk (uncompressed, bz2 or lz4) is decompressed on
//! its own with its size bounded ([`read_chunk_data`]) and its wanted messages are handed to the
//! caller one at a time, borrowed from the chunk, so at most one decompressed chunk is held. What
//! the read keeps (connections, messages that come before their connection, the caller's decoded
//! data) is booked against a [`MemoryBudget`]. Several connections per topic are merged; errors
//! name the file, the offset of the record or chunk and the reason.
//!
//! Entry points: [`read_bag_messages`] / [`read_bag_messages_with`] → [`BagMessage`]s; the
//! crate-internal [`walk_bag`] streams [`MessageView`]s to a visitor (`read_sensor_log`).

use super::bag_chunk::{read_chunk_data, Compression};
use super::bag_header::{read_layout, BagLayout};
use super::bag_record::{
    read_head, read_vec, split_record, Fields, OP_CHUNK, OP_CONNECTION, OP_MSG_DATA,
};
use super::budget::{alloc_failed, Ledger, MemoryBudget};
use super::RosTime;
use octoslam::{Error, Result};
use std::collections::HashMap;
use std::io::{BufReader, Read, Seek, SeekFrom};
use std::path::Path;

/// One message as stored in a bag.
#[derive(Debug, Clone, PartialEq)]
pub struct BagMessage {
    /// Topic of its connection.
    pub topic: String,
    /// ROS type name of its connection.
    pub msg_type: String,
    /// md5sum of its connection's type (32 hex digits).
    pub md5sum: String,
    /// Record time (the recorder's receive time).
    pub time: RosTime,
    /// Serialized message.
    pub data: Vec<u8>,
}

/// A connection: topic, type and md5sum.
#[derive(Debug, Clone)]
pub(crate) struct ConnInfo {
    pub(crate) topic: String,
    pub(crate) msg_type: String,
    pub(crate) md5sum: String,
}

/// One message of the chunk being read.
#[derive(Debug)]
pub(crate) struct MessageView<'a> {
    /// Its connection.
    pub(crate) conn: &'a ConnInfo,
    /// Record time.
    pub(crate) time: RosTime,
    /// Serialized message.
    pub(crate) data: &'a [u8],
}

impl MessageView<'_> {
    /// An owned copy.
    pub(crate) fn to_owned(&self) -> Result<BagMessage> {
        let mut data = Vec::new();
        data.try_reserve_exact(self.data.len())
            .map_err(|_| alloc_failed("message data", self.data.len() as u64))?;
        data.extend_from_slice(self.data);
        Ok(BagMessage {
            topic: self.conn.topic.clone(),
            msg_type: self.conn.msg_type.clone(),
            md5sum: self.conn.md5sum.clone(),
            time: self.time,
            data,
        })
    }
}

/// Receives each wanted message and the ledger to book what it keeps.
pub(crate) type Visitor<'v> = dyn FnMut(&MessageView<'_>, &mut Ledger) -> Result<()> + 'v;

/// Bytes booked per connection or pending message besides its strings and data.
const RECORD_OVERHEAD: u64 = 96;

fn io_err(path: &Path, e: std::io::Error) -> Error {
    Error::Io(std::io::Error::new(
        e.kind(),
        format!("{}: {e}", path.display()),
    ))
}

/// Prefixes an error of the data at `where_` with the file and that place.
fn located(path: &Path, where_: &str) -> impl Fn(Error) -> Error {
    let at = format!("{}: {where_}", path.display());
    move |e| match e {
        Error::Format(m) => Error::Format(format!("{at}: {m}")),
        Error::InvalidArgument(m) => Error::InvalidArgument(format!("{at}: {m}")),
        Error::Rejected(m) => Error::Rejected(format!("{at}: {m}")),
        other => other,
    }
}

/// The state of one walk through one file.
struct Walk<'a> {
    path: &'a Path,
    ledger: &'a mut Ledger,
    wanted: &'a dyn Fn(&str) -> bool,
    conns: HashMap<u32, ConnInfo>,
    pending: Vec<(u32, RosTime, Vec<u8>)>,
}

/// Streams the messages of the topics for which `wanted` is true, in file order (messages that
/// come before their connection record last), to `visit`.
///
/// # Errors
/// [`Error::Io`] when the file cannot be read; [`Error::Format`] when it is not an indexed ROS
/// bag 2.0, a record is malformed or a chunk does not decompress to its announced size;
/// [`Error::Rejected`] when the data exceeds the budget; whatever `visit` returns.
pub(crate) fn walk_bag(
    path: &Path,
    ledger: &mut Ledger,
    wanted: &dyn Fn(&str) -> bool,
    visit: &mut Visitor<'_>,
) -> Result<()> {
    let file = std::fs::File::open(path).map_err(|e| io_err(path, e))?;
    let len = file.metadata().map_err(|e| io_err(path, e))?.len();
    walk_stream(&mut BufReader::new(file), len, path, ledger, wanted, visit)
}

/// [`walk_bag`] on the `len` bytes of `r`, named `path` in errors.
pub(crate) fn walk_stream<R: Read + Seek>(
    r: &mut R,
    len: u64,
    path: &Path,
    ledger: &mut Ledger,
    wanted: &dyn Fn(&str) -> bool,
    visit: &mut Visitor<'_>,
) -> Result<()> {
    let layout =
        read_layout(r, len).map_err(|e| Error::format(format!("{}: {e}", path.display())))?;
    let mut walk = Walk {
        path,
        ledger,
        wanted,
        conns: HashMap::new(),
        pending: Vec::new(),
    };
    walk.index_section(r, &layout)?;
    walk.chunk_section(r, &layout, visit)?;
    walk.pending_messages(visit)
}

impl Walk<'_> {
    fn seek(&self, r: &mut impl Seek, pos: u64) -> Result<()> {
        r.seek(SeekFrom::Start(pos))
            .map_err(|e| io_err(self.path, e))?;
        Ok(())
    }

    /// The connection records after `index_pos`.
    fn index_section<R: Read + Seek>(&mut self, r: &mut R, l: &BagLayout) -> Result<()> {
        let mut pos = l.index_pos;
        self.seek(r, pos)?;
        while pos < l.len {
            let (path, here) = (self.path, format!("index record at offset {pos}"));
            let fmt = |e: String| located(path, &here)(Error::Format(e));
            let head = read_head(r, l.len - pos).map_err(fmt)?;
            let fields = Fields::parse(&head.header).map_err(fmt)?;
            if fields.op() == Ok(OP_CONNECTION) {
                let data = read_vec(r, head.data_len as u64).map_err(fmt)?;
                self.connection(&fields, &data)
                    .map_err(located(self.path, &here))?;
            }
            pos += head.total_len();
            self.seek(r, pos)?;
        }
        Ok(())
    }

    /// Files a connection record (header `conn`, `topic`; data: the connection header).
    fn connection(&mut self, fields: &Fields<'_>, data: &[u8]) -> Result<()> {
        let id = fields.u32("conn").map_err(Error::Format)?;
        let c = Fields::parse(data).map_err(Error::Format)?;
        let topic = match c.get("topic") {
            Some(_) => c.string("topic"),
            None => fields.string("topic"),
        };
        let md5sum = c
            .string("md5sum")
            .map_err(Error::Format)?
            .to_ascii_lowercase();
        if md5sum.len() != 32 || !md5sum.bytes().all(|b| b.is_ascii_hexdigit()) {
            return Err(Error::format(format!(
                "md5sum {md5sum:?} is not 32 hex digits"
            )));
        }
        let info = ConnInfo {
            topic: topic.map_err(Error::Format)?,
            msg_type: c.string("type").map_err(Error::Format)?,
            md5sum,
        };
        if !self.conns.contains_key(&id) {
            let bytes = RECORD_OVERHEAD + (info.topic.len() + info.msg_type.len()) as u64;
            self.ledger.charge(bytes, &|| "connections".into())?;
        }
        self.conns.insert(id, info);
        Ok(())
    }

    /// The records between the bag header and `index_pos`: chunks, and connection records
    /// outside chunks (others are skipped).
    fn chunk_section<R: Read + Seek>(
        &mut self,
        r: &mut R,
        l: &BagLayout,
        visit: &mut Visitor<'_>,
    ) -> Result<()> {
        let mut pos = l.chunks_start;
        self.seek(r, pos)?;
        while pos < l.index_pos {
            let (path, here) = (self.path, format!("record at offset {pos}"));
            let fmt = |e: String| located(path, &here)(Error::Format(e));
            let head = read_head(r, l.index_pos - pos).map_err(fmt)?;
            let fields = Fields::parse(&head.header).map_err(fmt)?;
            match fields.op() {
                Ok(OP_CHUNK) => self.chunk(r, pos, &fields, head.data_len, visit)?,
                Ok(OP_CONNECTION) => {
                    let data = read_vec(r, head.data_len as u64).map_err(fmt)?;
                    self.connection(&fields, &data)
                        .map_err(located(self.path, &here))?;
                }
                Ok(_) => {}
                Err(e) => return Err(fmt(e)),
            }
            pos += head.total_len();
            self.seek(r, pos)?;
        }
        Ok(())
    }

    /// Decompresses the chunk at `pos` (within what the budget leaves) and walks its records.
    fn chunk(
        &mut self,
        r: &mut impl Read,
        pos: u64,
        fields: &Fields<'_>,
        data_len: u32,
        visit: &mut Visitor<'_>,
    ) -> Result<()> {
        let (path, here) = (self.path, format!("chunk at offset {pos}"));
        let fmt = |e: String| located(path, &here)(Error::Format(e));
        let compression = fields
            .get("compression")
            .ok_or_else(|| "chunk header without 'compression'".to_string())
            .and_then(Compression::from_field)
            .map_err(fmt)?;
        let size = fields.u32("size").map_err(fmt)?;
        let limit = self.ledger.free().min(self.ledger.chunk_limit());
        let data = read_chunk_data(r, data_len, compression, size, limit).map_err(fmt)?;
        self.ledger.charge(size as u64, &|| "chunk".into())?;
        let walked = self.chunk_records(&data, visit);
        self.ledger.release(size as u64);
        walked.map_err(located(self.path, &here))
    }

    /// The connection and message records of one decompressed chunk.
    fn chunk_records(&mut self, chunk: &[u8], visit: &mut Visitor<'_>) -> Result<()> {
        let mut rest = chunk;
        while !rest.is_empty() {
            let at = chunk.len() - rest.len();
            let inner = |e: String| Error::format(format!("record at +{at}: {e}"));
            let (fields, data, tail) = split_record(rest).map_err(inner)?;
            match fields.op().map_err(inner)? {
                OP_MSG_DATA => self.message(&fields, data, visit)?,
                OP_CONNECTION => self.connection(&fields, data)?,
                op => return Err(inner(format!("record of op {op:#04x} inside a chunk"))),
            }
            rest = tail;
        }
        Ok(())
    }

    /// Hands a wanted message to `visit`; keeps one of an unknown connection for later.
    fn message(&mut self, f: &Fields<'_>, data: &[u8], visit: &mut Visitor<'_>) -> Result<()> {
        let id = f.u32("conn").map_err(Error::Format)?;
        let time = f.time("time").map_err(Error::Format)?;
        match self.conns.get(&id) {
            Some(conn) if (self.wanted)(&conn.topic) => {
                visit(&MessageView { conn, time, data }, self.ledger)
            }
            Some(_) => Ok(()),
            None => {
                let bytes = RECORD_OVERHEAD + data.len() as u64;
                self.ledger
                    .charge(bytes, &|| "messages before their connection".into())?;
                let mut owned = Vec::new();
                owned
                    .try_reserve_exact(data.len())
                    .map_err(|_| alloc_failed("message data", data.len() as u64))?;
                owned.extend_from_slice(data);
                self.pending.push((id, time, owned));
                Ok(())
            }
        }
    }

    /// The messages that came before their connection record (legal, not written by rosbag).
    fn pending_messages(&mut self, visit: &mut Visitor<'_>) -> Result<()> {
        for (id, time, data) in std::mem::take(&mut self.pending) {
            let conn = self.conns.get(&id).ok_or_else(|| {
                Error::format(format!(
                    "{}: message on unknown connection {id}",
                    self.path.display()
                ))
            })?;
            if (self.wanted)(&conn.topic) {
                let data = data.as_slice();
                visit(&MessageView { conn, time, data }, self.ledger)?;
            }
            self.ledger.release(RECORD_OVERHEAD + data.len() as u64);
        }
        Ok(())
    }
}

/// [`read_bag_messages_with`] under the default [`MemoryBudget`].
///
/// # Errors
/// As [`read_bag_messages_with`].
pub fn read_bag_messages(path: &Path, wanted: &dyn Fn(&str) -> bool) -> Result<Vec<BagMessage>> {
    read_bag_messages_with(path, wanted, MemoryBudget::default())
}

/// The messages on the topics for which `wanted` is true, in file order (not sorted), with
/// everything read held within `budget`.
///
/// # Errors
/// [`Error::Io`] when the file cannot be read; [`Error::Format`] when it is not an indexed
/// ROS bag 2.0 (an unindexed bag needs `rosbag reindex`), a record is malformed, or a chunk does
/// not decompress to the size it announces; [`Error::Rejected`] when the messages exceed the
/// budget.
pub fn read_bag_messages_with(
    path: &Path,
    wanted: &dyn Fn(&str) -> bool,
    budget: MemoryBudget,
) -> Result<Vec<BagMessage>> {
    let mut ledger = Ledger::new(budget);
    let mut out = Vec::new();
    walk_bag(path, &mut ledger, wanted, &mut |m, ledger| {
        let bytes = (m.data.len() + m.conn.topic.len() + m.conn.msg_type.len() + 32) as u64;
        ledger.charge(RECORD_OVERHEAD + bytes, &|| "messages".into())?;
        out.try_reserve(1)
            .map_err(|_| alloc_failed("messages", out.len() as u64 + 1))?;
        out.push(m.to_owned()?);
        Ok(())
    })?;
    Ok(out)
}
