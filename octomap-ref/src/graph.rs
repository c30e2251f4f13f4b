//! OctoMap's `ScanGraph` binary `.graph` I/O ([`graph_read`], [`graph_write`] over [`RefGraph`])
//! and `Pointcloud::read` for ASCII `x y z` files ([`pointcloud_read_ascii`]).

use std::ffi::c_void;

use super::{check, ffi, RefPose};

/// One `ScanNode`: a scan in its sensor frame, the pose it was taken from, and its id.
#[derive(Clone, Debug, PartialEq)]
pub struct RefScanNode {
    /// The scan's points (m, in the node's frame).
    pub points: Vec<[f32; 3]>,
    /// `pose`: `map_from_node` as (translation, quaternion w, x, y, z).
    pub pose: RefPose,
    /// `id`.
    pub id: u32,
}

/// One `ScanEdge`: a constraint between two nodes (by id).
#[derive(Clone, Debug, PartialEq)]
pub struct RefScanEdge {
    /// `first->id`.
    pub first: u32,
    /// `second->id`.
    pub second: u32,
    /// `constraint` (`first_from_second`).
    pub pose: RefPose,
    /// `weight` (OctoMap's default 1.0).
    pub weight: f64,
}

/// A `ScanGraph`: nodes in file order and edges.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RefGraph {
    /// `nodes`.
    pub nodes: Vec<RefScanNode>,
    /// `edges`.
    pub edges: Vec<RefScanEdge>,
}

/// Node sink: copies one `octoslam_ref_scan_node` into the `Vec<RefScanNode>` behind `ctx`.
///
/// # Safety
/// `ctx` must be a live `Vec<RefScanNode>`, `data` one valid node whose points are readable.
unsafe extern "C" fn sink_node(ctx: *mut c_void, data: *const c_void, count: usize) {
    // SAFETY: graph_read passes its Vec<RefScanNode> as ctx; the shim passes `count` nodes.
    unsafe {
        let out = &mut *ctx.cast::<Vec<RefScanNode>>();
        for n in std::slice::from_raw_parts(data.cast::<ffi::ScanNode>(), count) {
            let points = if n.points.len == 0 {
                Vec::new()
            } else {
                std::slice::from_raw_parts(n.points.xyz.cast::<[f32; 3]>(), n.points.len).to_vec()
            };
            out.push(RefScanNode {
                points,
                pose: (n.pose.t, n.pose.q),
                id: n.id,
            });
        }
    }
}

/// `ScanGraph::readBinary` over `bytes` (the real reader, through an in-memory stream).
///
/// # Errors
/// Truncated data (rejected before OctoMap reads it: a short point list would trip its assert),
/// a stream failure, or an edge naming a node id that is not in the graph.
pub fn graph_read(bytes: &[u8]) -> Result<RefGraph, String> {
    let mut nodes: Vec<RefScanNode> = Vec::new();
    let mut edges: Vec<ffi::ScanEdge> = Vec::new();
    let mut err: Vec<u8> = Vec::new();
    let sinks = ffi::GraphSinks {
        node: sink_node,
        node_ctx: (&mut nodes as *mut Vec<RefScanNode>).cast(),
        edge: ffi::sink_vec::<ffi::ScanEdge>,
        edge_ctx: (&mut edges as *mut Vec<ffi::ScanEdge>).cast(),
        err: ffi::sink_vec::<u8>,
        err_ctx: (&mut err as *mut Vec<u8>).cast(),
    };
    // SAFETY: `bytes` is valid for the call; each sink matches the type behind its ctx.
    let status = unsafe { ffi::octoslam_ref_graph_read(bytes.as_ptr(), bytes.len(), &sinks) };
    match status {
        ffi::STATUS_OK => Ok(RefGraph {
            nodes,
            edges: edges.iter().map(edge_from_c).collect(),
        }),
        ffi::STATUS_EXCEPTION => Err(format!("C++ exception: {}", ffi::last_error())),
        _ => Err(String::from_utf8_lossy(&err).into_owned()),
    }
}

fn edge_from_c(e: &ffi::ScanEdge) -> RefScanEdge {
    RefScanEdge {
        first: e.first,
        second: e.second,
        pose: (e.pose.t, e.pose.q),
        weight: e.weight,
    }
}

/// `ScanGraph::writeBinary` of a graph built from `graph` (node ids kept as given).
///
/// # Panics
/// If an edge names a node id that is not in `graph.nodes` (OctoMap cannot represent it), or on
/// a caught C++ exception.
pub fn graph_write(graph: &RefGraph) -> Vec<u8> {
    let nodes: Vec<ffi::ScanNode> = graph
        .nodes
        .iter()
        .map(|n| ffi::ScanNode {
            id: n.id,
            pose: ffi::Pose {
                t: n.pose.0,
                q: n.pose.1,
            },
            points: ffi::Cloud {
                xyz: n.points.as_ptr().cast::<f32>(),
                len: n.points.len(),
            },
        })
        .collect();
    let edges: Vec<ffi::ScanEdge> = graph
        .edges
        .iter()
        .map(|e| ffi::ScanEdge {
            first: e.first,
            second: e.second,
            pose: ffi::Pose {
                t: e.pose.0,
                q: e.pose.1,
            },
            weight: e.weight,
        })
        .collect();
    let g = ffi::Graph {
        nodes: nodes.as_ptr(),
        num_nodes: nodes.len(),
        edges: edges.as_ptr(),
        num_edges: edges.len(),
    };
    // SAFETY: `g` borrows `nodes`, `edges` and the point vectors for the call; byte sink.
    let (s, bytes) =
        ffi::collect::<u8>(|sink, ctx| unsafe { ffi::octoslam_ref_graph_write(&g, sink, ctx) });
    assert_ne!(
        s,
        ffi::STATUS_INVALID,
        "graph_write: an edge names a node id that is not in the graph"
    );
    check(s, "ScanGraph::writeBinary");
    bytes
}

/// `Pointcloud::read(stream over text)`: whitespace-separated `x y z` f32 triples until the
/// first parse failure (the format of OctoMap's `scan.dat`).
pub fn pointcloud_read_ascii(text: &str) -> Vec<[f32; 3]> {
    // SAFETY: `text` is valid for the call; sink over [f32; 3] matches the shim's float triples.
    let (s, points) = ffi::collect::<[f32; 3]>(|sink, ctx| unsafe {
        ffi::octoslam_ref_pointcloud_read_ascii(text.as_ptr().cast(), text.len(), sink, ctx)
    });
    check(s, "Pointcloud::read");
    points
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> RefGraph {
        let q = [1.0, 0.0, 0.0, 0.0];
        RefGraph {
            nodes: vec![
                RefScanNode {
                    points: vec![[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]],
                    pose: ([1.0, 0.0, -0.5], q),
                    id: 0,
                },
                RefScanNode {
                    points: vec![],
                    pose: ([0.0; 3], q),
                    id: 7,
                },
            ],
            edges: vec![RefScanEdge {
                first: 0,
                second: 7,
                pose: ([0.5, 0.0, 0.0], q),
                weight: 2.0,
            }],
        }
    }

    #[test]
    fn graph_round_trips_with_the_documented_size() {
        let g = sample();
        let bytes = graph_write(&g);
        assert_eq!(
            bytes.len(),
            4 + (4 + 2 * 28 + 64 + 4) + (4 + 64 + 4) + 4 + 80
        );
        assert_eq!(graph_read(&bytes), Ok(g));
    }

    #[test]
    fn truncated_graph_is_an_error() {
        let bytes = graph_write(&sample());
        for cut in [0, 3, 10, 100, bytes.len() - 1] {
            assert!(graph_read(&bytes[..cut]).is_err(), "cut {cut}");
        }
    }

    #[test]
    fn ascii_cloud_stops_at_the_first_bad_token() {
        assert_eq!(
            pointcloud_read_ascii("1 2 3\n4 5 6\n7 x 9\n"),
            vec![[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]]
        );
    }
}
