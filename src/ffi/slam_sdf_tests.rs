//! The signed-distance functions of the C ABI: the kind, buffers and files that round-trip, the
//! zero crossing as a tree and a `.bt` file, and the refusals of a pipeline without the map.

use super::*;
use crate::ffi::octree::octoslam_octree_free;
use crate::ffi::octree_io::{octoslam_octree_write_buffer, OCTOSLAM_FORMAT_BT};
use crate::ffi::slam::{octoslam_slam_free, octoslam_slam_new_from_toml, octoslam_slam_reset};
use crate::ffi::slam_scan::tests::{drive, new_slam};
use std::ptr::null_mut;

fn new_sdf_slam() -> *mut octoslam_slam {
    let mut s = null_mut();
    let toml = b"[map]\nkind = \"sdf\"\n\0";
    let st = unsafe { octoslam_slam_new_from_toml(toml.as_ptr().cast(), &mut s) };
    assert_eq!(st, octoslam_status::Ok);
    s
}

/// # Safety
/// `s` must be a live pipeline.
unsafe fn sdf_bytes(s: *const octoslam_slam) -> Vec<u8> {
    let mut len = 0;
    // SAFETY: `s` is live (the caller's contract); `len` is a local.
    let st = unsafe { octoslam_slam_sdf_write_buffer(s, null_mut(), &mut len) };
    assert_eq!(st, octoslam_status::Ok);
    let mut buf = vec![0u8; len];
    let mut short = len - 1;
    // SAFETY: `buf` holds `len` > `short` bytes.
    let st = unsafe { octoslam_slam_sdf_write_buffer(s, buf.as_mut_ptr(), &mut short) };
    assert_eq!((st, short), (octoslam_status::BufferTooSmall, len));
    // SAFETY: `buf` holds `len` bytes.
    let st = unsafe { octoslam_slam_sdf_write_buffer(s, buf.as_mut_ptr(), &mut len) };
    assert_eq!(st, octoslam_status::Ok);
    buf
}

#[test]
fn buffers_files_and_the_zero_crossing() {
    unsafe {
        let s = new_sdf_slam();
        let mut kind = 0;
        assert_eq!(octoslam_slam_map_kind(s, &mut kind), octoslam_status::Ok);
        assert_eq!(kind, OCTOSLAM_MAP_KIND_SDF);
        drive(s, 3);
        let live = sdf_bytes(s);
        let dir = std::env::temp_dir().join(format!("octoslam-ffi-sdf-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = format!("{}\0", dir.join("m.sdf").display());
        let st = octoslam_slam_sdf_write_path(s, path.as_ptr().cast());
        assert_eq!(st, octoslam_status::Ok);
        assert_eq!(std::fs::read(dir.join("m.sdf")).unwrap(), live);
        assert_eq!(octoslam_slam_reset(s), octoslam_status::Ok);
        assert_ne!(sdf_bytes(s), live);
        let st = octoslam_slam_sdf_read_path(s, path.as_ptr().cast());
        assert_eq!(st, octoslam_status::Ok);
        assert_eq!(sdf_bytes(s), live);
        let st = octoslam_slam_sdf_read_buffer(s, live.as_ptr(), live.len() / 2);
        assert_eq!(st, octoslam_status::Format);
        assert_eq!(
            octoslam_slam_sdf_read_buffer(s, live.as_ptr(), live.len()),
            octoslam_status::Ok
        );
        let mut tree = null_mut();
        assert_eq!(
            octoslam_slam_sdf_surface_copy(s, &mut tree),
            octoslam_status::Ok
        );
        let mut len = 0;
        octoslam_octree_write_buffer(tree, OCTOSLAM_FORMAT_BT, null_mut(), &mut len);
        let mut from_copy = vec![0u8; len];
        octoslam_octree_write_buffer(tree, OCTOSLAM_FORMAT_BT, from_copy.as_mut_ptr(), &mut len);
        octoslam_octree_free(tree);
        let bt = format!("{}\0", dir.join("surface.bt").display());
        let st = octoslam_slam_sdf_surface_write_bt(s, bt.as_ptr().cast());
        assert_eq!(st, octoslam_status::Ok);
        assert_eq!(std::fs::read(dir.join("surface.bt")).unwrap(), from_copy);
        std::fs::remove_dir_all(&dir).ok();
        octoslam_slam_free(s);
    }
}

#[test]
fn an_occupancy_pipeline_refuses_and_null_arguments() {
    unsafe {
        let s = new_slam();
        let mut kind = 0;
        assert_eq!(octoslam_slam_map_kind(s, &mut kind), octoslam_status::Ok);
        assert_eq!(kind, OCTOSLAM_MAP_KIND_OCCUPANCY);
        let mut len = 0;
        let st = octoslam_slam_sdf_write_buffer(s, null_mut(), &mut len);
        assert_eq!(st, octoslam_status::InvalidArgument);
        let st = octoslam_slam_sdf_read_buffer(s, [0u8; 4].as_ptr(), 4);
        assert_eq!(st, octoslam_status::InvalidArgument);
        let mut tree = null_mut();
        let st = octoslam_slam_sdf_surface_copy(s, &mut tree);
        assert_eq!(
            (st, tree.is_null()),
            (octoslam_status::InvalidArgument, true)
        );
        let st = octoslam_slam_sdf_write_path(s, std::ptr::null());
        assert_eq!(st, octoslam_status::NullArgument);
        let st = octoslam_slam_map_kind(std::ptr::null(), &mut kind);
        assert_eq!(st, octoslam_status::NullArgument);
        octoslam_slam_free(s);
    }
}
