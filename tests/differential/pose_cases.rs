//! octomath's f32 pose arithmetic and the ScanGraph format against liboctomap.

use octomap_ref::{self as refm, RefGraph, RefPose, RefScanNode};
use octoslam::octree::io::ScanGraph;
use octoslam::octree::octomath::{Pose6D, Quaternion, Vector3};
use octoslam::octree::Point3f;
use rand::rngs::StdRng;
use rand::Rng;

use crate::gen;

fn q4(q: Quaternion) -> [u32; 4] {
    [q.w, q.x, q.y, q.z].map(f32::to_bits)
}

fn bits(v: Point3f) -> [u32; 3] {
    v.map(f32::to_bits)
}

fn angle(r: &mut StdRng) -> f64 {
    match r.random_range(0..4) {
        0 => 0.0,
        1 => std::f64::consts::FRAC_PI_2 * r.random_range(-4..=4) as f64,
        _ => r.random_range(-7.0..7.0),
    }
}

fn pose(r: &mut StdRng) -> Pose6D {
    let t = gen::point(r, 0.1, 20.0);
    Pose6D::new(t, Quaternion::from_rpy(angle(r), angle(r), angle(r)))
}

fn to_ref(p: Pose6D) -> RefPose {
    (p.trans, [p.rot.w, p.rot.x, p.rot.y, p.rot.z])
}

fn assert_pose(p: Pose6D, q: RefPose, ctx: &str) {
    assert_eq!(bits(p.trans), bits(q.0), "{ctx}: translation");
    assert_eq!(q4(p.rot), q.1.map(f32::to_bits), "{ctx}: rotation");
}

fn pose_case(case: usize) {
    let mut r = gen::rng(9, case);
    let (roll, pitch, yaw) = (angle(&mut r), angle(&mut r), angle(&mut r));
    let q = Quaternion::from_rpy(roll, pitch, yaw);
    assert_eq!(
        q4(q),
        refm::quaternion_from_rpy(roll, pitch, yaw).map(f32::to_bits),
        "case {case}: Quaternion({roll},{pitch},{yaw})"
    );
    let (a, b) = (pose(&mut r), pose(&mut r));
    let v = gen::point(&mut r, 0.05, 10.0);
    assert_eq!(
        bits(a.transform(v)),
        bits(refm::pose_transform(a.trans, to_ref(a).1, v)),
        "case {case}: transform"
    );
    assert_eq!(
        q4(a.rot * b.rot),
        refm::quat_mul(to_ref(a).1, to_ref(b).1).map(f32::to_bits),
        "case {case}: quat mul"
    );
    assert_eq!(
        bits(a.rot.rotate(v)),
        bits(refm::quat_rotate(to_ref(a).1, v)),
        "case {case}: rotate"
    );
    assert_pose(
        a.inv(),
        refm::pose_inv(a.trans, to_ref(a).1),
        &format!("case {case}: inv"),
    );
    assert_pose(
        a * b,
        refm::pose_mul(to_ref(a), to_ref(b)),
        &format!("case {case}: mul"),
    );
    let mut w = v;
    w.rotate_ip_as_debian(roll, pitch, yaw);
    assert_eq!(
        bits(w),
        bits(refm::rotate_ip(v, roll, pitch, yaw)),
        "case {case}: rotate_IP"
    );
}

fn graph_case(case: usize) {
    let mut r = gen::rng(10, case);
    let mut ours = ScanGraph::new();
    let mut theirs = RefGraph::default();
    for _ in 0..r.random_range(0..4) {
        let n = r.random_range(0..20);
        let points = gen::cloud(&mut r, 0.1, n, 5.0, false);
        let p = pose(&mut r);
        let id = ours.add_node(points.clone(), p);
        theirs.nodes.push(RefScanNode {
            points,
            pose: to_ref(p),
            id,
        });
    }
    ours.connect_previous();
    let bytes = ours.to_bytes().unwrap();
    let back = refm::graph_read(&bytes).unwrap();
    assert_eq!(back.nodes.len(), theirs.nodes.len(), "graph case {case}");
    assert!(
        refm::graph_write(&back) == bytes,
        "graph case {case}: OctoMap rewrites our bytes differently"
    );
    assert_eq!(
        ScanGraph::from_bytes(&bytes).unwrap().to_bytes().unwrap(),
        bytes,
        "graph case {case}: our round trip"
    );
}

#[test]
fn pose_arithmetic_matches_octomath() {
    let n = 1000 * crate::scale();
    (0..n).for_each(pose_case);
    crate::report("octomath pose arithmetic (x7 ops)", n);
}

#[test]
fn scan_graphs_match_octomap() {
    let n = 300 * crate::scale();
    (0..n).for_each(graph_case);
    crate::report("ScanGraph .graph bytes", n);
}
