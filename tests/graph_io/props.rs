//! Property tests: `.graph` write → read → write is the identity, for any f32 bit patterns
//! (NaN and infinities included), any weights, duplicate ids and any edges between known ids.

use octoslam::octree::io::{ScanEdge, ScanGraph, ScanNode};
use octoslam::octree::octomath::{Pose6D, Quaternion};
use proptest::prelude::*;

fn any_f32() -> impl Strategy<Value = f32> {
    prop_oneof![any::<u32>().prop_map(f32::from_bits), -1e3f32..1e3]
}

fn any_pose() -> impl Strategy<Value = Pose6D> {
    (
        prop::array::uniform3(any_f32()),
        prop::array::uniform4(any_f32()),
    )
        .prop_map(|(t, q)| Pose6D::new(t, Quaternion::new(q[0], q[1], q[2], q[3])))
}

fn any_node() -> impl Strategy<Value = ScanNode> {
    let points = prop::collection::vec(prop::array::uniform3(any_f32()), 0..20);
    (points, any_pose(), 0u32..6).prop_map(|(points, pose, id)| ScanNode { points, pose, id })
}

fn any_graph() -> impl Strategy<Value = ScanGraph> {
    prop::collection::vec(any_node(), 1..5).prop_flat_map(|nodes| {
        let ids: Vec<u32> = nodes.iter().map(|n| n.id).collect();
        let id = prop::sample::select(ids);
        let edge =
            (id.clone(), id, any_pose(), any::<u64>()).prop_map(|(first, second, c, w)| ScanEdge {
                first,
                second,
                constraint: c,
                weight: f64::from_bits(w),
            });
        prop::collection::vec(edge, 0..6).prop_map(move |edges| ScanGraph {
            nodes: nodes.clone(),
            edges,
        })
    })
}

proptest! {
    #[test]
    fn write_read_write_is_identity(graph in any_graph()) {
        let bytes = graph.to_bytes().unwrap();
        let back = ScanGraph::from_bytes(&bytes).unwrap();
        prop_assert_eq!(&back.to_bytes().unwrap(), &bytes);
        let streamed = ScanGraph::read_from(&bytes[..]).unwrap();
        prop_assert_eq!(streamed.to_bytes().unwrap(), bytes);
        prop_assert_eq!(back.nodes.len(), graph.nodes.len());
        prop_assert_eq!(back.num_points(), graph.num_points());
    }

    #[test]
    fn finite_graphs_read_back_equal(graph in any_graph()) {
        let finite = |p: &Pose6D| p.trans.iter().chain([&p.rot.w, &p.rot.x, &p.rot.y, &p.rot.z]).all(|c| c.is_finite());
        prop_assume!(graph.nodes.iter().all(|n| finite(&n.pose) && n.points.iter().flatten().all(|c| c.is_finite())));
        prop_assume!(graph.edges.iter().all(|e| finite(&e.constraint) && e.weight.is_finite()));
        prop_assert_eq!(ScanGraph::from_bytes(&graph.to_bytes().unwrap()).unwrap(), graph);
    }
}
