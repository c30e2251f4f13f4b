//! The library called through bindgen's declarations only; every result is compared with the
//! same operation done through the Rust API, so a wrong parameter or struct layout in the
//! header would show up as a different value.

use std::ffi::{c_void, CStr};
use std::ptr::{null, null_mut};

use octoslam::octree::{InsertOptions, OcTree, Point3f};

use crate::sys;

fn p(x: f32, y: f32, z: f32) -> sys::octoslam_point3f {
    sys::octoslam_point3f { x, y, z }
}

/// A slanted wall of points and the sensor origin.
fn scan() -> (Vec<Point3f>, Point3f) {
    let pts = (0..400)
        .map(|i| {
            [
                1.5 + 0.002 * i as f32,
                -1.0 + 0.005 * i as f32,
                0.3 * ((i % 20) as f32 / 20.0),
            ]
        })
        .collect();
    (pts, [0.1, 0.0, 0.2])
}

/// The same tree built through the C API (`sys`) and through Rust.
unsafe fn both_trees() -> (*mut sys::octoslam_octree, OcTree) {
    let (pts, origin) = scan();
    let mut c_tree = null_mut();
    assert_eq!(
        sys::octoslam_octree_new(0.05, &mut c_tree),
        sys::OCTOSLAM_STATUS_OK
    );
    let cloud = sys::octoslam_point_cloud {
        xyz: pts.as_ptr().cast(),
        count: pts.len(),
        sensor_origin: p(origin[0], origin[1], origin[2]),
    };
    let options = sys::octoslam_insert_options {
        max_range: 1.8,
        discretize: true,
    };
    let mut stats = sys::octoslam_insert_stats {
        free_cells: 0,
        occupied_cells: 0,
        skipped_non_finite: 9,
    };
    assert_eq!(
        sys::octoslam_octree_insert_point_cloud(c_tree, &cloud, &options, &mut stats),
        sys::OCTOSLAM_STATUS_OK
    );
    let mut r_tree = OcTree::new(0.05).unwrap();
    let opts = InsertOptions {
        max_range: 1.8,
        lazy: false,
        discretize: true,
    };
    let s = r_tree.insert_point_cloud(&pts, origin, &opts);
    assert_eq!(
        (
            stats.free_cells,
            stats.occupied_cells,
            stats.skipped_non_finite
        ),
        (s.free, s.occupied, 0)
    );
    (c_tree, r_tree)
}

#[test]
fn queries_match_the_rust_api() {
    unsafe {
        let (tree, reference) = both_trees();
        for (i, q) in [
            [1.55f32, -0.9, 0.1],
            [1.0, 0.0, 0.2],
            [0.5, -0.2, 0.25],
            [9.0, 9.0, 9.0],
        ]
        .into_iter()
        .enumerate()
        {
            let mut occ: sys::octoslam_occupancy = std::mem::zeroed();
            assert_eq!(
                sys::octoslam_octree_occupancy(tree, p(q[0], q[1], q[2]), &mut occ),
                sys::OCTOSLAM_STATUS_OK
            );
            let found = reference.search_point(q, 0).unwrap();
            assert_eq!(occ.known, found.is_some(), "query {i}");
            assert_eq!(occ.log_odds, found.map_or(0.0, |f| f.value), "query {i}");
        }
        let ray = sys::octoslam_ray {
            origin: p(0.1, 0.0, 0.2),
            direction: p(1.0, 0.1, 0.0),
            max_range: -1.0,
            ignore_unknown: true,
        };
        let mut hit: sys::octoslam_ray_hit = std::mem::zeroed();
        assert_eq!(
            sys::octoslam_octree_cast_ray(tree, &ray, &mut hit),
            sys::OCTOSLAM_STATUS_OK
        );
        let r = reference
            .cast_ray([0.1, 0.0, 0.2], [1.0, 0.1, 0.0], true, -1.0)
            .unwrap();
        assert_eq!((hit.hit, [hit.end.x, hit.end.y, hit.end.z]), (r.hit, r.end));
        let mut counts: sys::octoslam_node_counts = std::mem::zeroed();
        assert_eq!(
            sys::octoslam_octree_counts(tree, &mut counts),
            sys::OCTOSLAM_STATUS_OK
        );
        assert_eq!(
            (counts.nodes, counts.leafs),
            (reference.size(), reference.num_leaf_nodes())
        );
        let mut mem: sys::octoslam_memory_figures = std::mem::zeroed();
        assert_eq!(
            sys::octoslam_octree_memory(tree, &mut mem),
            sys::OCTOSLAM_STATUS_OK
        );
        assert_eq!(mem.octomap_memory_usage, reference.memory_usage());
        sys::octoslam_octree_free(tree);
    }
}

#[test]
fn buffers_match_the_rust_api() {
    unsafe {
        let (tree, reference) = both_trees();
        for (format, expected) in [
            (sys::OCTOSLAM_FORMAT_BT, reference.clone().write_bt()),
            (sys::OCTOSLAM_FORMAT_OT, reference.write_ot()),
        ] {
            let mut len = 0;
            assert_eq!(
                sys::octoslam_octree_write_buffer(tree, format, null_mut(), &mut len),
                sys::OCTOSLAM_STATUS_OK
            );
            let mut buf = vec![0u8; len];
            assert_eq!(
                sys::octoslam_octree_write_buffer(tree, format, buf.as_mut_ptr(), &mut len),
                sys::OCTOSLAM_STATUS_OK
            );
            assert_eq!(buf, expected);
            let mut back = null_mut();
            assert_eq!(
                sys::octoslam_octree_read_buffer(buf.as_ptr(), buf.len(), format, &mut back),
                sys::OCTOSLAM_STATUS_OK
            );
            sys::octoslam_octree_free(back);
        }
        sys::octoslam_octree_free(tree);
    }
}

unsafe extern "C" fn collect(user: *mut c_void, x: f32, y: f32, z: f32, size: f64) {
    (*user.cast::<Vec<sys::octoslam_voxel>>()).push(sys::octoslam_voxel { x, y, z, size });
}

#[test]
fn voxels_match_buffer_and_callback() {
    unsafe {
        let (tree, reference) = both_trees();
        let mut count = 0;
        assert_eq!(
            sys::octoslam_octree_occupied_voxels(tree, null_mut(), &mut count),
            sys::OCTOSLAM_STATUS_OK
        );
        let mut buf: Vec<sys::octoslam_voxel> = vec![std::mem::zeroed(); count];
        assert_eq!(
            sys::octoslam_octree_occupied_voxels(tree, buf.as_mut_ptr(), &mut count),
            sys::OCTOSLAM_STATUS_OK
        );
        let mut seen: Vec<sys::octoslam_voxel> = Vec::new();
        let user = (&mut seen as *mut Vec<sys::octoslam_voxel>).cast();
        assert_eq!(
            sys::octoslam_octree_for_each_occupied(tree, Some(collect), user),
            sys::OCTOSLAM_STATUS_OK
        );
        let key = |v: &sys::octoslam_voxel| {
            (
                v.x.to_bits(),
                v.y.to_bits(),
                v.z.to_bits(),
                v.size.to_bits(),
            )
        };
        assert_eq!(
            buf.iter().map(key).collect::<Vec<_>>(),
            seen.iter().map(key).collect::<Vec<_>>()
        );
        assert_eq!(count, reference.occupied_free_leafs().0);
        sys::octoslam_octree_free(tree);
    }
}

#[test]
fn errors_and_strings() {
    unsafe {
        assert_eq!(
            sys::octoslam_octree_new(0.1, null_mut()),
            sys::OCTOSLAM_STATUS_NULL_ARGUMENT
        );
        let mut t = null_mut();
        assert_eq!(
            sys::octoslam_octree_new(f64::NAN, &mut t),
            sys::OCTOSLAM_STATUS_INVALID_ARGUMENT
        );
        assert!(t.is_null());
        assert_eq!(
            sys::octoslam_octree_resolution(null(), null_mut()),
            sys::OCTOSLAM_STATUS_NULL_ARGUMENT
        );
        let msg = CStr::from_ptr(sys::octoslam_status_str(sys::OCTOSLAM_STATUS_PANIC as i32));
        assert_eq!(
            msg.to_str().unwrap(),
            "internal panic caught at the C boundary"
        );
        let v = CStr::from_ptr(sys::octoslam_version());
        let expected = format!(
            "{}.{}.{}",
            sys::OCTOSLAM_VERSION_MAJOR,
            sys::OCTOSLAM_VERSION_MINOR,
            sys::OCTOSLAM_VERSION_PATCH
        );
        assert_eq!(v.to_str().unwrap(), expected);
        assert_eq!(sys::octoslam_version_number(), sys::OCTOSLAM_VERSION_NUMBER);
    }
}
