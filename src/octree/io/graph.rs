//! OctoMap's ScanGraph `.graph` binary format (`ScanGraph.cpp`, `Pointcloud.cpp`,
//! `src/math/*.cpp`; docs/octomap-compat.md §11.1), byte-identical to liboctomap 1.9.7.
//!
//! Entry points: [`ScanGraph`] ([`ScanGraph::from_bytes`], [`ScanGraph::read_from`],
//! [`ScanGraph::to_bytes`], [`ScanGraph::write_to`], [`ScanGraph::add_node`],
//! [`ScanGraph::connect_previous`]), [`ScanNode`], [`ScanEdge`].
//!
//! Layout (little-endian, no padding):
//! ```text
//! u32 node_count, then per node:  u32 point_count, point_count × (i32 3, f64 x, f64 y, f64 z),
//!                                 pose (i32 3, f64 tx, ty, tz, i32 4, f64 qw, qx, qy, qz), u32 id
//! u32 edge_count, then per edge:  u32 first_id, u32 second_id, pose, f64 weight
//! ```
//! Coordinates are f32 widened to f64 on write and rounded back on read; the `3`/`4` tags are
//! read and ignored, as OctoMap does.
//!
//! Hostile input: counts are never trusted for allocation (capacity is bounded by the bytes that
//! remain, or grows with the data for a stream); truncation, edges naming unknown node ids and
//! other malformations are [`Error::Format`]. Where OctoMap prints an error and keeps what it
//! read so far, we return the error.

use std::collections::HashSet;
use std::io::{ErrorKind, Read, Write};

use crate::error::{Error, Result};
use crate::octree::octomath::{Point3f, Pose6D, Quaternion};

/// Bytes of one point record (`Vector3::writeBinary`).
const POINT_BYTES: usize = 4 + 3 * 8;
/// Bytes of one pose record (`Pose6D::writeBinary`).
const POSE_BYTES: usize = POINT_BYTES + 4 + 4 * 8;
/// Smallest node record: no points.
const MIN_NODE_BYTES: usize = 4 + POSE_BYTES + 4;
/// Bytes of one edge record.
const EDGE_BYTES: usize = 4 + 4 + POSE_BYTES + 8;
/// Initial capacity bound when reading from a stream of unknown length.
const STREAM_RESERVE: usize = 4096;

/// One scan: points in the sensor frame, the pose it was taken from (`world_from_sensor`).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ScanNode {
    /// Points in the node's own frame (m).
    pub points: Vec<Point3f>,
    /// The node's pose: maps its points into the graph's (world) frame.
    pub pose: Pose6D,
    /// The node's id (OctoMap's `ScanNode::id`; not necessarily unique or dense).
    pub id: u32,
}

/// A constraint between two nodes, named by their ids.
#[derive(Debug, Clone, PartialEq)]
pub struct ScanEdge {
    /// Id of the first node.
    pub first: u32,
    /// Id of the second node.
    pub second: u32,
    /// Relative pose `first.pose.inv() * second.pose` (`first_from_second`).
    pub constraint: Pose6D,
    /// Edge weight (OctoMap's default 1.0).
    pub weight: f64,
}

/// OctoMap's `ScanGraph`: scans with poses, connected by edges.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ScanGraph {
    /// The nodes in file order.
    pub nodes: Vec<ScanNode>,
    /// The edges in file order.
    pub edges: Vec<ScanEdge>,
}

impl ScanGraph {
    /// An empty graph.
    pub fn new() -> Self {
        Self::default()
    }

    /// `addNode`: appends a node whose id is the current node count; returns that id.
    pub fn add_node(&mut self, points: Vec<Point3f>, pose: Pose6D) -> u32 {
        let id = self.nodes.len() as u32;
        self.nodes.push(ScanNode { points, pose, id });
        id
    }

    /// `connectPrevious`: if there are ≥ 2 nodes, adds an edge from the second-to-last node to
    /// the last with constraint `prev.pose.inv() * last.pose` and weight 1.
    pub fn connect_previous(&mut self) {
        if let [.., prev, last] = self.nodes.as_slice() {
            self.edges.push(ScanEdge {
                first: prev.id,
                second: last.id,
                constraint: prev.pose.inv() * last.pose,
                weight: 1.0,
            });
        }
    }

    /// `getNodeByID`: the first node with this id.
    pub fn node_by_id(&self, id: u32) -> Option<&ScanNode> {
        self.nodes.iter().find(|n| n.id == id)
    }

    /// Total number of points over all nodes.
    pub fn num_points(&self) -> usize {
        self.nodes.iter().map(|n| n.points.len()).sum()
    }

    /// Parses a `.graph` file held in memory. Bytes after the last edge are ignored (as OctoMap
    /// ignores them).
    ///
    /// # Errors
    /// [`Error::Format`] if the data is truncated or an edge names an unknown node id.
    pub fn from_bytes(bytes: &[u8]) -> Result<Self> {
        Decoder {
            src: bytes,
            remaining: Some(bytes.len()),
        }
        .graph()
    }

    /// Reads a `.graph` from a stream, consuming exactly the graph's bytes. Reads are small:
    /// wrap unbuffered sources (files, sockets) in a [`std::io::BufReader`].
    ///
    /// # Errors
    /// [`Error::Format`] as for [`ScanGraph::from_bytes`]; [`Error::Io`] if reading fails.
    pub fn read_from(reader: impl Read) -> Result<Self> {
        Decoder {
            src: reader,
            remaining: None,
        }
        .graph()
    }

    /// Serialises to OctoMap's `.graph` bytes.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] if a count exceeds `u32::MAX` or an edge names a node id that
    /// no node has (OctoMap could not represent either).
    pub fn to_bytes(&self) -> Result<Vec<u8>> {
        let size = 8
            + self.num_points() * POINT_BYTES
            + self.nodes.len() * MIN_NODE_BYTES
            + self.edges.len() * EDGE_BYTES;
        let mut out = Vec::with_capacity(size);
        self.write_to(&mut out)?;
        Ok(out)
    }

    /// Writes OctoMap's `.graph` bytes to `writer`, one node or edge at a time (wrap unbuffered
    /// sinks in a [`std::io::BufWriter`]).
    ///
    /// # Errors
    /// As [`ScanGraph::to_bytes`], plus [`Error::Io`] if writing fails. Nothing is written when
    /// the graph is invalid.
    pub fn write_to(&self, mut writer: impl Write) -> Result<()> {
        self.check_writable()?;
        let mut buf = Vec::new();
        put_u32(&mut buf, self.nodes.len() as u32);
        for node in &self.nodes {
            put_u32(&mut buf, node.points.len() as u32);
            for &p in &node.points {
                put_vector(&mut buf, p);
            }
            put_pose(&mut buf, &node.pose);
            put_u32(&mut buf, node.id);
            writer.write_all(&buf)?;
            buf.clear();
        }
        put_u32(&mut buf, self.edges.len() as u32);
        for edge in &self.edges {
            put_u32(&mut buf, edge.first);
            put_u32(&mut buf, edge.second);
            put_pose(&mut buf, &edge.constraint);
            buf.extend_from_slice(&edge.weight.to_le_bytes());
        }
        writer.write_all(&buf)?;
        Ok(())
    }

    /// Checks the counts fit in u32 and every edge names an existing node.
    fn check_writable(&self) -> Result<()> {
        let too_many = |n: usize, what: &str| {
            if u32::try_from(n).is_err() {
                Err(Error::invalid(format!(
                    "{n} {what} do not fit the .graph format's u32 count"
                )))
            } else {
                Ok(())
            }
        };
        too_many(self.nodes.len(), "nodes")?;
        too_many(self.edges.len(), "edges")?;
        for node in &self.nodes {
            too_many(node.points.len(), "points")?;
        }
        let ids: HashSet<u32> = self.nodes.iter().map(|n| n.id).collect();
        for e in &self.edges {
            if !ids.contains(&e.first) || !ids.contains(&e.second) {
                let msg = format!(
                    "edge {} -> {} names a node id no node has",
                    e.first, e.second
                );
                return Err(Error::invalid(msg));
            }
        }
        Ok(())
    }
}

fn put_u32(buf: &mut Vec<u8>, v: u32) {
    buf.extend_from_slice(&v.to_le_bytes());
}

/// `Vector3::writeBinary`: tag 3, then each f32 component widened to f64.
fn put_vector(buf: &mut Vec<u8>, p: Point3f) {
    buf.extend_from_slice(&3i32.to_le_bytes());
    for c in p {
        buf.extend_from_slice(&f64::from(c).to_le_bytes());
    }
}

/// `Pose6D::writeBinary`: translation, then tag 4 and the quaternion (w, x, y, z) as f64.
fn put_pose(buf: &mut Vec<u8>, pose: &Pose6D) {
    put_vector(buf, pose.trans);
    buf.extend_from_slice(&4i32.to_le_bytes());
    let q = pose.rot;
    for c in [q.w, q.x, q.y, q.z] {
        buf.extend_from_slice(&f64::from(c).to_le_bytes());
    }
}

/// Reads records from `src`; `remaining` is the byte count left when it is known (a slice).
struct Decoder<R> {
    src: R,
    remaining: Option<usize>,
}

impl<R: Read> Decoder<R> {
    fn graph(mut self) -> Result<ScanGraph> {
        let node_count = self.u32("node count")?;
        let mut nodes = Vec::with_capacity(self.capacity(node_count, MIN_NODE_BYTES));
        for _ in 0..node_count {
            nodes.push(self.node()?);
        }
        let ids: HashSet<u32> = nodes.iter().map(|n: &ScanNode| n.id).collect();
        let edge_count = self.u32("edge count")?;
        let mut edges = Vec::with_capacity(self.capacity(edge_count, EDGE_BYTES));
        for _ in 0..edge_count {
            edges.push(self.edge(&ids)?);
        }
        Ok(ScanGraph { nodes, edges })
    }

    fn node(&mut self) -> Result<ScanNode> {
        let point_count = self.u32("point count")?;
        let mut points = Vec::with_capacity(self.capacity(point_count, POINT_BYTES));
        for _ in 0..point_count {
            points.push(self.vector("point")?);
        }
        let pose = self.pose("node pose")?;
        let id = self.u32("node id")?;
        Ok(ScanNode { points, pose, id })
    }

    fn edge(&mut self, ids: &HashSet<u32>) -> Result<ScanEdge> {
        let first = self.u32("edge first id")?;
        let second = self.u32("edge second id")?;
        for id in [first, second] {
            if !ids.contains(&id) {
                return Err(Error::format(format!(
                    "graph edge names unknown node id {id}"
                )));
            }
        }
        let constraint = self.pose("edge constraint")?;
        let weight = f64::from_le_bytes(self.bytes("edge weight")?);
        Ok(ScanEdge {
            first,
            second,
            constraint,
            weight,
        })
    }

    /// A capacity for `count` records of at least `record_bytes` each that the input can hold.
    fn capacity(&self, count: u32, record_bytes: usize) -> usize {
        let bound = self.remaining.map_or(STREAM_RESERVE, |r| r / record_bytes);
        (count as usize).min(bound)
    }

    fn bytes<const N: usize>(&mut self, what: &str) -> Result<[u8; N]> {
        let mut b = [0u8; N];
        self.src.read_exact(&mut b).map_err(|e| match e.kind() {
            ErrorKind::UnexpectedEof => Error::format(format!("graph truncated in {what}")),
            _ => Error::Io(e),
        })?;
        if let Some(r) = self.remaining.as_mut() {
            *r = r.saturating_sub(N);
        }
        Ok(b)
    }

    fn u32(&mut self, what: &str) -> Result<u32> {
        Ok(u32::from_le_bytes(self.bytes(what)?))
    }

    /// `Vector3::readBinary`: skip the tag, narrow three f64 to f32.
    fn vector(&mut self, what: &str) -> Result<Point3f> {
        let b: [u8; POINT_BYTES] = self.bytes(what)?;
        Ok(std::array::from_fn(|i| f64_at(&b, 4 + 8 * i) as f32))
    }

    /// `Pose6D::readBinary`: translation, then the tagged quaternion (w, x, y, z).
    fn pose(&mut self, what: &str) -> Result<Pose6D> {
        let trans = self.vector(what)?;
        let b: [u8; 4 + 4 * 8] = self.bytes(what)?;
        let q = |i: usize| f64_at(&b, 4 + 8 * i) as f32;
        Ok(Pose6D::new(trans, Quaternion::new(q(0), q(1), q(2), q(3))))
    }
}

/// The little-endian f64 at `b[at..at + 8]` (callers pass in-range offsets of fixed arrays).
fn f64_at(b: &[u8], at: usize) -> f64 {
    let mut v = [0u8; 8];
    v.copy_from_slice(&b[at..at + 8]);
    f64::from_le_bytes(v)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> ScanGraph {
        let mut g = ScanGraph::new();
        g.add_node(vec![[1.0, 2.0, 3.0], [-0.5, 0.25, 1e-3]], Pose6D::IDENTITY);
        g.add_node(vec![], Pose6D::from_xyz_rpy(1.0, 0.0, -0.5, 0.1, 0.2, 0.3));
        g.connect_previous();
        g
    }

    #[test]
    fn sizes_follow_the_layout() {
        let bytes = sample().to_bytes().unwrap();
        assert_eq!(
            bytes.len(),
            4 + (MIN_NODE_BYTES + 2 * POINT_BYTES) + MIN_NODE_BYTES + 4 + EDGE_BYTES
        );
        assert_eq!(ScanGraph::new().to_bytes().unwrap(), vec![0u8; 8]);
    }

    #[test]
    fn round_trip_from_bytes_and_stream() {
        let g = sample();
        let bytes = g.to_bytes().unwrap();
        assert_eq!(ScanGraph::from_bytes(&bytes).unwrap(), g);
        let mut cursor = std::io::Cursor::new(&bytes);
        assert_eq!(ScanGraph::read_from(&mut cursor).unwrap(), g);
        assert_eq!(cursor.position() as usize, bytes.len());
    }

    #[test]
    fn truncation_is_a_format_error() {
        let bytes = sample().to_bytes().unwrap();
        for len in 0..bytes.len() {
            assert!(
                matches!(ScanGraph::from_bytes(&bytes[..len]), Err(Error::Format(_))),
                "{len}"
            );
            let stream = ScanGraph::read_from(&bytes[..len]);
            assert!(matches!(stream, Err(Error::Format(_))), "{len}");
        }
    }

    #[test]
    fn unknown_edge_ids_are_rejected() {
        let mut g = sample();
        g.edges[0].second = 7;
        assert!(matches!(g.to_bytes(), Err(Error::InvalidArgument(_))));
        let mut bytes = sample().to_bytes().unwrap();
        let second_at = bytes.len() - EDGE_BYTES + 4;
        bytes[second_at] = 7;
        assert!(matches!(
            ScanGraph::from_bytes(&bytes),
            Err(Error::Format(_))
        ));
    }

    #[test]
    fn huge_counts_do_not_allocate() {
        let mut bytes = vec![0xff; 4];
        bytes.extend_from_slice(&[0xff; 4]);
        assert!(ScanGraph::from_bytes(&bytes).is_err());
        assert!(ScanGraph::read_from(&bytes[..]).is_err());
    }
}
