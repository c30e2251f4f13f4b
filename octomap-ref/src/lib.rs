//! The real C++ OctoMap 1.9.7 (Debian `liboctomap-dev`) beside our octree, for differential
//! tests and benchmarks. Built only with the Cargo feature `octomap-reference`.
//!
//! Entry points:
//! - [`RefOcTree`]: one `octomap::OcTree` — updates ([`RefOcTree::update_node_key`], …), whole-tree
//!   operations ([`RefOcTree::prune`], …), queries and statistics, ray casting and scan insertion,
//!   BBX and change detection, `.bt` / `.ot` I/O, and the three iterators as [`NodeRecord`]s.
//! - octomath pose arithmetic: [`quaternion_from_rpy`], [`quat_mul`], [`quat_rotate`],
//!   [`pose_transform`], [`pose_inv`], [`pose_mul`], [`rotate_ip`].
//! - ScanGraph and Pointcloud I/O: [`graph_read`], [`graph_write`] over [`RefGraph`],
//!   [`pointcloud_read_ascii`].
//!
//! Every call runs the C++ function it is named after through a small C shim
//! (`cpp/reference/octomap_ref.h`); nothing is reimplemented here. Points are `[f32; 3]` in
//! metres, keys `[u16; 3]`, quaternions `[f32; 4]` in the order w, x, y, z, log-odds `f32`.
//!
//! # Panics
//! No C++ exception crosses the shim. A method whose OctoMap call cannot fail panics only if the
//! shim reports a caught C++ exception (in practice: out of memory). OctoMap's own `assert`s are
//! active as in Debian's build and **abort the process** — e.g. `delete_node_key` on an inner node
//! that has children, or a ray longer than OctoMap's 100,000-key `KeyRay`. OctoMap also prints
//! debug lines to stderr (e.g. "Writing 33 nodes to output stream... done."); they are not errors.

mod ffi;
mod graph;
mod io;
mod math;
mod ray;
mod tree;

pub use graph::{
    graph_read, graph_write, pointcloud_read_ascii, RefGraph, RefScanEdge, RefScanNode,
};
pub use io::NodeRecord;

/// Points the whole process's stderr (fd 2) at `/dev/null`, silencing liboctomap's debug and
/// warning lines (one per `.bt` read/write, one per out-of-bounds ray). Test harnesses that
/// capture output are unaffected; with `--nocapture`, panic messages go to stdout's summary.
/// Returns false if the redirection failed.
pub fn silence_octomap_stderr() -> bool {
    // SAFETY: no arguments; the C function only calls open/dup2/close.
    unsafe { ffi::octoslam_ref_silence_stderr() == 0 }
}
pub use math::{
    pose_inv, pose_mul, pose_transform, quat_mul, quat_rotate, quaternion_from_rpy, rotate_ip,
};

use std::cell::Cell;
use std::ffi::c_int;
use std::marker::PhantomData;
use std::ptr::NonNull;

/// A pose as octomath stores it: translation (m) and unit quaternion (w, x, y, z), both `f32`.
pub type RefPose = ([f32; 3], [f32; 4]);

/// An `octomap::OcTree` owned through the C shim.
///
/// `Send` (the tree has no thread affinity) but not `Sync`: OctoMap's updates are not race-free
/// and some queries refresh internal caches, so one thread at a time.
pub struct RefOcTree {
    ptr: NonNull<ffi::Tree>,
    /// Makes the type `!Sync` (while `Send` is restored below).
    _not_sync: PhantomData<Cell<()>>,
}

// SAFETY: the C++ tree owns all its memory and has no thread-local state, so it may move between
// threads; it stays !Sync (see the type's docs).
unsafe impl Send for RefOcTree {}

impl Drop for RefOcTree {
    fn drop(&mut self) {
        // SAFETY: ptr came from octoslam_ref_tree_new / _read_* and is freed exactly once here.
        unsafe { ffi::octoslam_ref_tree_free(self.ptr.as_ptr()) }
    }
}

impl std::fmt::Debug for RefOcTree {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("RefOcTree")
            .field("resolution", &self.resolution())
            .field("size", &self.size())
            .finish()
    }
}

/// OK → `true`, FALSE → `false`; anything else is a broken shim invariant or a caught C++
/// exception (out of memory) and panics with the shim's message.
pub(crate) fn check(status: ffi::Status, what: &str) -> bool {
    match status {
        ffi::STATUS_OK => true,
        ffi::STATUS_FALSE => false,
        ffi::STATUS_EXCEPTION => panic!(
            "liboctomap reference: {what}: C++ exception: {}",
            ffi::last_error()
        ),
        ffi::STATUS_NULL_ARG => panic!("liboctomap reference: {what}: NULL argument (shim bug)"),
        other => panic!("liboctomap reference: {what}: status {other}"),
    }
}

/// Maps an OctoMap "returned node" result: OK → `Some(value)`, FALSE → `None`.
pub(crate) fn node_value(status: ffi::Status, value: f32, what: &str) -> Option<f32> {
    check(status, what).then_some(value)
}

/// Rust `bool` → C `int`.
pub(crate) fn c_bool(b: bool) -> c_int {
    c_int::from(b)
}

impl RefOcTree {
    /// `new OcTree(resolution)` (resolution in m, passed through unchecked as OctoMap does).
    ///
    /// # Panics
    /// If the C++ allocation fails.
    pub fn new(resolution: f64) -> RefOcTree {
        // SAFETY: plain constructor call; a NULL result is handled below.
        let raw = unsafe { ffi::octoslam_ref_tree_new(resolution) };
        let ptr = NonNull::new(raw).unwrap_or_else(|| {
            panic!(
                "liboctomap reference: new OcTree failed: {}",
                ffi::last_error()
            )
        });
        RefOcTree::from_raw(ptr)
    }

    /// Wraps a handle returned by the shim (ownership moves to the wrapper).
    pub(crate) fn from_raw(ptr: NonNull<ffi::Tree>) -> RefOcTree {
        RefOcTree {
            ptr,
            _not_sync: PhantomData,
        }
    }

    /// The handle for `const` shim calls.
    pub(crate) fn raw(&self) -> *const ffi::Tree {
        self.ptr.as_ptr()
    }

    /// The handle for shim calls that mutate. Also used from `&self` methods whose C++ call
    /// refreshes only an internal cache (metric bounds, the KeyRay): sound because the type is
    /// `!Sync` and no call re-enters the tree.
    pub(crate) fn raw_mut(&self) -> *mut ffi::Tree {
        self.ptr.as_ptr()
    }

    /// `getResolution()` (m).
    pub fn resolution(&self) -> f64 {
        let mut out = 0.0;
        // SAFETY: valid handle and out-pointer.
        check(
            unsafe { ffi::octoslam_ref_tree_resolution(self.raw(), &mut out) },
            "getResolution",
        );
        out
    }

    fn set_param(&mut self, which: c_int, prob: f64, what: &str) {
        // SAFETY: valid handle; `which` is one of the shim's selector values.
        check(
            unsafe { ffi::octoslam_ref_tree_set_param(self.raw_mut(), which, prob) },
            what,
        );
    }

    /// `setProbHit(p)` (probability; stored as f32 log-odds).
    pub fn set_prob_hit(&mut self, p: f64) {
        self.set_param(ffi::PARAM_PROB_HIT, p, "setProbHit");
    }

    /// `setProbMiss(p)` (probability; stored as f32 log-odds).
    pub fn set_prob_miss(&mut self, p: f64) {
        self.set_param(ffi::PARAM_PROB_MISS, p, "setProbMiss");
    }

    /// `setClampingThresMin(p)` (probability; stored as f32 log-odds).
    pub fn set_clamping_thres_min(&mut self, p: f64) {
        self.set_param(ffi::PARAM_CLAMP_MIN, p, "setClampingThresMin");
    }

    /// `setClampingThresMax(p)` (probability; stored as f32 log-odds).
    pub fn set_clamping_thres_max(&mut self, p: f64) {
        self.set_param(ffi::PARAM_CLAMP_MAX, p, "setClampingThresMax");
    }

    /// `setOccupancyThres(p)` (probability; stored as f32 log-odds).
    pub fn set_occupancy_thres(&mut self, p: f64) {
        self.set_param(ffi::PARAM_OCC_THRES, p, "setOccupancyThres");
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn new_tree_is_empty_with_its_resolution() {
        let t = RefOcTree::new(0.05);
        assert_eq!(t.resolution(), 0.05);
        assert_eq!(t.size(), 0);
    }

    #[test]
    fn ref_tree_is_send() {
        fn assert_send<T: Send>() {}
        assert_send::<RefOcTree>();
    }
}
