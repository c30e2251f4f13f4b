//! Tests of `map_reader` through the C ABI: readers on other threads while the pipeline maps,
//! a poisoned map refused after a panic during insertion, bounds and budgets that refuse a
//! step without wedging the pipeline.

use super::*;
use crate::ffi::octree::{octoslam_octree_counts, octoslam_octree_free, octoslam_octree_new};
use crate::ffi::octree_update::{octoslam_octree_insert_point_cloud, octoslam_point_cloud};
use crate::ffi::slam::{octoslam_slam_free, octoslam_slam_new_from_toml, octoslam_slam_reset};
use crate::ffi::slam_estimate::octoslam_estimate;
use crate::ffi::slam_scan::tests::{drive, input, new_slam, room_ranges};
use crate::ffi::slam_scan::{
    octoslam_motion_prior, octoslam_slam_process, OCTOSLAM_MOTION_PRIOR_ODOMETRY_INCREMENT,
};
use crate::slam::maps_test_hooks::PANIC_IN_INSERT;
use std::ffi::CString;
use std::ptr::null_mut;

fn reader_on(s: *mut octoslam_slam) -> *mut octoslam_map_reader {
    let mut r = null_mut();
    assert_eq!(
        // SAFETY: test code: live handles and valid pointers made above.
        unsafe { octoslam_slam_map_reader(s, &mut r) },
        octoslam_status::Ok
    );
    r
}

fn nodes(r: *const octoslam_map_reader) -> Result<usize, octoslam_status> {
    let mut n = 0;
    // SAFETY: test code: live handles and valid pointers made above.
    match unsafe { octoslam_map_reader_size(r, &mut n) } {
        octoslam_status::Ok => Ok(n),
        st => Err(st),
    }
}

#[test]
fn readers_on_other_threads_see_the_map_grow() {
    let s = new_slam();
    let r = reader_on(s);
    let addr = r as usize;
    let readers: Vec<_> = (0..3)
        .map(|_| {
            std::thread::spawn(move || {
                let r = addr as *const octoslam_map_reader;
                let mut last = 0;
                for _ in 0..50 {
                    let n = nodes(r).unwrap();
                    assert!(n >= last, "the map never shrinks while mapping");
                    last = n;
                    let mut t = null_mut();
                    assert_eq!(
                        // SAFETY: test code: live handles and valid pointers made above.
                        unsafe { octoslam_map_reader_copy(r, &mut t) },
                        octoslam_status::Ok
                    );
                    // SAFETY: test code: live handles and valid pointers made above.
                    unsafe { octoslam_octree_free(t) };
                }
            })
        })
        .collect();
    drive(s, 15);
    readers.into_iter().for_each(|h| h.join().unwrap());
    assert!(nodes(r).unwrap() > 1000);
    // SAFETY: test code: live handles and valid pointers made above.
    unsafe { octoslam_slam_free(s) };
    assert!(nodes(r).unwrap() > 1000, "a reader outlives its pipeline");
    // SAFETY: test code: live handles and valid pointers made above.
    unsafe { octoslam_map_reader_free(r) };
}

#[test]
fn a_panic_during_insertion_poisons_the_map_for_its_readers() {
    let s = new_slam();
    drive(s, 3);
    let r = reader_on(s);
    PANIC_IN_INSERT.with(|p| p.set(true));
    let ranges = room_ranges(0.06, 0.0, 0.0);
    let mut e = octoslam_estimate::default();
    // SAFETY: test code: live handles and valid pointers made above.
    let st = unsafe { octoslam_slam_process(s, &input(0.3, &ranges), &mut e) };
    assert_eq!(st, octoslam_status::Panic);
    assert_eq!(nodes(r), Err(octoslam_status::Poisoned));
    let mut t = null_mut();
    assert_eq!(
        // SAFETY: test code: live handles and valid pointers made above.
        unsafe { octoslam_map_reader_copy(r, &mut t) },
        octoslam_status::Poisoned
    );
    assert!(t.is_null());
    // The pipeline that panicked is poisoned too; only `_free` works on it.
    // SAFETY: test code: live handles and valid pointers made above.
    assert_eq!(unsafe { octoslam_slam_reset(s) }, octoslam_status::Poisoned);
    // SAFETY: test code: live handles and valid pointers made above.
    unsafe { octoslam_slam_free(s) };
    // SAFETY: test code: live handles and valid pointers made above.
    unsafe { octoslam_map_reader_free(r) };
}

#[test]
fn a_huge_prior_is_refused_and_the_next_scan_works() {
    let s = new_slam();
    let before = drive(s, 3);
    let ranges = room_ranges(0.06, 0.0, 0.0);
    let huge = octoslam_motion_prior {
        kind: OCTOSLAM_MOTION_PRIOR_ODOMETRY_INCREMENT,
        dx: 1e308,
        ..Default::default()
    };
    let mut with_prior = input(0.3, &ranges);
    with_prior.prior = &huge;
    let mut e = octoslam_estimate::default();
    // SAFETY: test code: live handles and valid pointers made above.
    let st = unsafe { octoslam_slam_process(s, &with_prior, &mut e) };
    assert_eq!(st, octoslam_status::Rejected);
    let mut high = input(0.3, &ranges);
    high.altitude.value = 3e38;
    // SAFETY: test code: live handles and valid pointers made above.
    let st = unsafe { octoslam_slam_process(s, &high, &mut e) };
    assert_eq!(st, octoslam_status::Rejected);
    // SAFETY: test code: live handles and valid pointers made above.
    let st = unsafe { octoslam_slam_process(s, &input(0.3, &ranges), &mut e) };
    assert_eq!(st, octoslam_status::Ok);
    assert!(
        (e.pose.x - 0.06).abs() < 0.03,
        "{:?} after {:?}",
        e.pose,
        before.pose
    );
    assert_eq!(
        e.map_from_base_xyz[2], 1.0,
        "3e38 m never entered the trajectory"
    );
    // SAFETY: test code: live handles and valid pointers made above.
    unsafe { octoslam_slam_free(s) };
}

#[test]
fn configurations_over_the_budget_are_refused() {
    let toml =
        CString::new("[map]\nmode = \"2d\"\n[grid]\nmap_size = 1048576\nmap_max_size = 1048576\n")
            .unwrap();
    let mut s = null_mut();
    // SAFETY: test code: live handles and valid pointers made above.
    let st = unsafe { octoslam_slam_new_from_toml(toml.as_ptr(), &mut s) };
    assert_eq!(st, octoslam_status::Config);
    assert!(s.is_null());
}

#[test]
fn kilometre_far_points_are_over_the_budget() {
    let mut tree = null_mut();
    assert_eq!(
        // SAFETY: test code: live handles and valid pointers made above.
        unsafe { octoslam_octree_new(0.05, &mut tree) },
        octoslam_status::Ok
    );
    let xyz: Vec<f32> = (0..100_000)
        .flat_map(|i| {
            let a = i as f32 * 0.001;
            [1500.0 * a.cos(), 1500.0 * a.sin(), 10.0]
        })
        .collect();
    let cloud = octoslam_point_cloud {
        xyz: xyz.as_ptr(),
        count: 100_000,
        sensor_origin: Default::default(),
    };
    let start = std::time::Instant::now();
    let st =
        // SAFETY: test code: live handles and valid pointers made above.
        unsafe { octoslam_octree_insert_point_cloud(tree, &cloud, std::ptr::null(), null_mut()) };
    assert_eq!(st, octoslam_status::OverBudget);
    assert!(start.elapsed().as_secs_f64() < 1.0);
    let mut counts = Default::default();
    assert_eq!(
        // SAFETY: test code: live handles and valid pointers made above.
        unsafe { octoslam_octree_counts(tree, &mut counts) },
        octoslam_status::Ok
    );
    assert_eq!(counts.nodes, 0, "nothing was inserted");
    // SAFETY: test code: live handles and valid pointers made above.
    unsafe { octoslam_octree_free(tree) };
}
