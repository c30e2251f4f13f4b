//! Files across the language border: our `.bt`/`.ot` read by liboctomap and theirs read by us.

use octomap_ref::RefOcTree;
use octoslam::octree::{InsertOptions, OcTree};
use rand::Rng;

use crate::compare::assert_same;
use crate::gen;

fn io_case(case: usize) {
    let mut r = gen::rng(8, case);
    let res = gen::resolution(&mut r);
    let mut ours = OcTree::new(res).unwrap();
    let mut theirs = RefOcTree::new(res);
    let origin = gen::point(&mut r, res, 0.5);
    let cloud = {
        let n = r.random_range(0..60);
        gen::cloud(&mut r, res, n, 3.0, false)
    };
    ours.insert_point_cloud(&cloud, origin, &InsertOptions::default());
    theirs.insert_point_cloud(&cloud, origin, -1.0, false, false);
    let ctx = format!("io case {case} res {res}");
    // theirs -> ours
    let ot = theirs.write_ot();
    let from_theirs = OcTree::from_ot(&ot).unwrap();
    assert_same(
        &from_theirs,
        &theirs,
        &format!("{ctx}: .ot written by OctoMap"),
    );
    let bt = theirs.write_binary_const();
    let read_ours = OcTree::from_bt(&bt).unwrap();
    let read_theirs = RefOcTree::read_binary(&bt, 0.1).unwrap();
    assert_same(
        &read_ours,
        &read_theirs,
        &format!("{ctx}: .bt read by both"),
    );
    // ours -> theirs
    let back = RefOcTree::read_ot(&ours.write_ot()).unwrap();
    assert_same(&ours, &back, &format!("{ctx}: .ot written by us"));
    let mut ours_ml = ours.clone();
    let bt_ours = ours_ml.write_bt();
    let mut back = RefOcTree::read_binary(&bt_ours, 0.1).unwrap();
    assert!(
        back.write_binary() == bt_ours,
        "{ctx}: .bt written by us, rewritten by OctoMap"
    );
}

#[test]
fn files_cross_read() {
    let n = 500 * crate::scale();
    (0..n).for_each(io_case);
    crate::report(".bt/.ot cross reads", n);
}
