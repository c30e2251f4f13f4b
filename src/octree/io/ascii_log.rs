//! The plain-text scan log of OctoMap's `log2graph` (`ScanGraph::readPlainASCII`,
//! `ScanGraph.cpp`; docs/octomap-compat.md §11.2).
//!
//! Entry points: [`ScanGraph::from_plain_ascii`] (bytes in memory) and
//! [`ScanGraph::read_plain_ascii`] (a buffered stream).
//!
//! Format, one record per line:
//! ```text
//! NODE x y z roll pitch yaw     starts a scan taken from Pose6D(x, y, z, roll, pitch, yaw)
//! x y z                         a point of the current scan, in its sensor frame
//! ```
//! OctoMap's quirks, kept so that `log2graph` output is reproduced byte for byte:
//! - lines that are empty or start with `#` **or a space** are skipped (a line holding only
//!   `\r` or a tab is *not* skipped: it is read as a point);
//! - only lines ending in `\n` are read — a last line without a newline is dropped;
//! - numbers are read like `istream >> float` (see [`super::pointcloud`]); roll, pitch and yaw
//!   are f32 widened to f64. A field that fails to parse reads as 0 (±`f32::MAX` on overflow) and
//!   so do the fields after it, where OctoMap leaves them uninitialised;
//! - every node gets id 0: OctoMap never sets the id, and Debian's `log2graph` writes the zeroed
//!   heap memory it gets;
//! - each new node is joined to the previous one ([`ScanGraph::connect_previous`]).
//!
//! Where OctoMap prints an error and stops (a point line before the first `NODE`), we return
//! [`Error::Format`].

use std::io::BufRead;

use super::graph::{ScanGraph, ScanNode};
use super::pointcloud::{extract_f32, is_c_space};
use crate::error::{Error, Result};
use crate::octree::octomath::Pose6D;

impl ScanGraph {
    /// Parses a `log2graph` text log held in memory.
    ///
    /// # Errors
    /// [`Error::Format`] if a point line comes before the first `NODE` line.
    pub fn from_plain_ascii(text: &[u8]) -> Result<ScanGraph> {
        Self::read_plain_ascii(text)
    }

    /// Reads a `log2graph` text log from a buffered stream.
    ///
    /// # Errors
    /// [`Error::Format`] as for [`ScanGraph::from_plain_ascii`]; [`Error::Io`] if reading fails.
    pub fn read_plain_ascii(mut reader: impl BufRead) -> Result<ScanGraph> {
        let mut graph = ScanGraph::new();
        let mut current: Option<ScanNode> = None;
        let mut line = Vec::new();
        loop {
            line.clear();
            reader.read_until(b'\n', &mut line)?;
            // `getline` then `good() && !eof()`: only newline-terminated lines count.
            let Some(content) = line.strip_suffix(b"\n") else {
                break;
            };
            if content.is_empty() || content[0] == b'#' || content[0] == b' ' {
                continue;
            }
            if content.starts_with(b"NODE") {
                if let Some(done) = current.replace(node_from_line(content)) {
                    graph.push_connected(done);
                }
            } else if let Some(node) = current.as_mut() {
                let [x, y, z] = fields(content, 0);
                node.points.push([x, y, z]);
            } else {
                return Err(Error::format("log line before the first NODE line"));
            }
        }
        if let Some(done) = current {
            graph.push_connected(done);
        }
        Ok(graph)
    }

    /// Appends `node` and joins it to the previous node.
    fn push_connected(&mut self, node: ScanNode) {
        self.nodes.push(node);
        self.connect_previous();
    }
}

/// `ss >> tmp >> x >> y >> z >> roll >> pitch >> yaw`, then `Pose6D(x, y, z, roll, pitch, yaw)`.
fn node_from_line(line: &[u8]) -> ScanNode {
    // Skip the keyword token ("NODE" plus anything glued to it), as `ss >> tmp` does.
    let keyword_end = line
        .iter()
        .position(|&b| is_c_space(b))
        .unwrap_or(line.len());
    let [x, y, z, roll, pitch, yaw] = fields(line, keyword_end);
    let pose = Pose6D::from_xyz_rpy(x, y, z, f64::from(roll), f64::from(pitch), f64::from(yaw));
    ScanNode {
        points: Vec::new(),
        pose,
        id: 0,
    }
}

/// `N` chained `>> float` extractions from `line[pos..]`: after the first failure the stream is
/// failed, so the failing field keeps libstdc++'s value and the rest read as 0.
fn fields<const N: usize>(line: &[u8], mut pos: usize) -> [f32; N] {
    let mut out = [0.0f32; N];
    for v in &mut out {
        match extract_f32(line, &mut pos) {
            Ok(x) => *v = x,
            Err(x) => {
                *v = x;
                break;
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn skips_comments_and_drops_unterminated_last_line() {
        let g =
            ScanGraph::from_plain_ascii(b"# c\n\n skip\nNODE 0 0 0 0 0 0\n1 2 3\n4 5 6").unwrap();
        assert_eq!(g.nodes.len(), 1);
        assert_eq!(g.nodes[0].points, vec![[1.0, 2.0, 3.0]]);
        assert!(g.edges.is_empty());
    }

    #[test]
    fn nodes_are_connected_with_relative_poses() {
        let g =
            ScanGraph::from_plain_ascii(b"NODE 1 0 0 0 0 0\nNODE 1 2 0 0 0 0.5\n0 0 0\n").unwrap();
        assert_eq!(g.nodes.len(), 2);
        assert_eq!(g.edges.len(), 1);
        let e = &g.edges[0];
        assert_eq!((e.first, e.second, e.weight), (0, 0, 1.0));
        assert_eq!(e.constraint, g.nodes[0].pose.inv() * g.nodes[1].pose);
        assert_eq!(e.constraint.trans, [0.0, 2.0, 0.0]);
    }

    #[test]
    fn malformed_fields_read_as_zero() {
        let g = ScanGraph::from_plain_ascii(b"NODEx 1 oops 3 0 0 0\n\r\n7 8\n1e99 2 3\n").unwrap();
        let n = &g.nodes[0];
        assert_eq!(n.pose.trans, [1.0, 0.0, 0.0]);
        assert_eq!(
            n.points,
            vec![[0.0; 3], [7.0, 8.0, 0.0], [f32::MAX, 0.0, 0.0]]
        );
    }

    #[test]
    fn point_before_node_is_an_error() {
        assert!(matches!(
            ScanGraph::from_plain_ascii(b"1 2 3\n"),
            Err(Error::Format(_))
        ));
        assert_eq!(ScanGraph::from_plain_ascii(b"").unwrap(), ScanGraph::new());
    }
}
