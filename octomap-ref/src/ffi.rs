//! Raw declarations of the C shim in `cpp/reference/octomap_ref.h` (compiled and linked by
//! `build.rs`), the `#[repr(C)]` mirrors of its structs, and the sink callbacks that copy
//! C++-owned results into Rust vectors. Only the safe wrappers in this module tree use them.

use std::ffi::{c_char, c_int, c_void};

/// `octoslam_ref_status` (a C enum: `int` on our targets).
pub(crate) type Status = c_int;
pub(crate) const STATUS_OK: Status = 0;
pub(crate) const STATUS_FALSE: Status = 1;
pub(crate) const STATUS_NULL_ARG: Status = 2;
pub(crate) const STATUS_EXCEPTION: Status = 3;
pub(crate) const STATUS_INVALID: Status = 4;

/// Opaque `octoslam_ref_tree` (an `octomap::OcTree` plus a KeyRay).
#[repr(C)]
pub(crate) struct Tree {
    _opaque: [u8; 0],
}

/// `octoslam_ref_sink`: receives `count` elements at `data`.
pub(crate) type Sink = unsafe extern "C" fn(ctx: *mut c_void, data: *const c_void, count: usize);

/// `octoslam_ref_pose`: translation and quaternion (w, x, y, z).
#[repr(C)]
#[derive(Clone, Copy)]
pub(crate) struct Pose {
    pub t: [f32; 3],
    pub q: [f32; 4],
}

/// `octoslam_ref_cloud`: borrowed x, y, z triples.
#[repr(C)]
pub(crate) struct Cloud {
    pub xyz: *const f32,
    pub len: usize,
}

/// `octoslam_ref_insert_opts`.
#[repr(C)]
pub(crate) struct InsertOpts {
    pub max_range: f64,
    pub lazy: c_int,
    pub discretize: c_int,
}

/// `octoslam_ref_cast_opts`.
#[repr(C)]
pub(crate) struct CastOpts {
    pub ignore_unknown: c_int,
    pub max_range: f64,
}

/// `octoslam_ref_changed_key`.
#[repr(C)]
#[derive(Clone, Copy)]
pub(crate) struct ChangedKey {
    pub key: [u16; 3],
    pub occupied: u8,
}

/// `octoslam_ref_iter_query`.
#[repr(C)]
pub(crate) struct IterQuery {
    pub kind: c_int,
    pub max_depth: u8,
    pub min_key: [u16; 3],
    pub max_key: [u16; 3],
}

/// `octoslam_ref_scan_node`.
#[repr(C)]
pub(crate) struct ScanNode {
    pub id: u32,
    pub pose: Pose,
    pub points: Cloud,
}

/// `octoslam_ref_scan_edge`.
#[repr(C)]
#[derive(Clone, Copy)]
pub(crate) struct ScanEdge {
    pub first: u32,
    pub second: u32,
    pub pose: Pose,
    pub weight: f64,
}

/// `octoslam_ref_graph`.
#[repr(C)]
pub(crate) struct Graph {
    pub nodes: *const ScanNode,
    pub num_nodes: usize,
    pub edges: *const ScanEdge,
    pub num_edges: usize,
}

/// `octoslam_ref_graph_sinks`.
#[repr(C)]
pub(crate) struct GraphSinks {
    pub node: Sink,
    pub node_ctx: *mut c_void,
    pub edge: Sink,
    pub edge_ctx: *mut c_void,
    pub err: Sink,
    pub err_ctx: *mut c_void,
}

const _: () = assert!(std::mem::size_of::<ChangedKey>() == 8);
const _: () = assert!(std::mem::size_of::<Pose>() == 28);
const _: () = assert!(std::mem::size_of::<super::NodeRecord>() == 48);

// Selector values of the C enums.
pub(crate) const ITER_TREE: c_int = 0;
pub(crate) const ITER_LEAF: c_int = 1;
pub(crate) const ITER_LEAF_BBX: c_int = 2;
pub(crate) const PARAM_PROB_HIT: c_int = 0;
pub(crate) const PARAM_PROB_MISS: c_int = 1;
pub(crate) const PARAM_CLAMP_MIN: c_int = 2;
pub(crate) const PARAM_CLAMP_MAX: c_int = 3;
pub(crate) const PARAM_OCC_THRES: c_int = 4;
pub(crate) const OP_UPDATE_INNER: c_int = 0;
pub(crate) const OP_PRUNE: c_int = 1;
pub(crate) const OP_EXPAND: c_int = 2;
pub(crate) const OP_TO_ML: c_int = 3;
pub(crate) const OP_CLEAR: c_int = 4;
pub(crate) const COUNT_SIZE: c_int = 0;
pub(crate) const COUNT_CALC_NUM_NODES: c_int = 1;
pub(crate) const COUNT_NUM_LEAF_NODES: c_int = 2;
pub(crate) const COUNT_MEMORY_USAGE: c_int = 3;
pub(crate) const COUNT_MEMORY_FULL_GRID: c_int = 4;
pub(crate) const METRIC_MIN: c_int = 0;
pub(crate) const METRIC_MAX: c_int = 1;
pub(crate) const METRIC_SIZE: c_int = 2;
pub(crate) const FORMAT_BINARY: c_int = 0;
pub(crate) const FORMAT_BINARY_CONST: c_int = 1;
pub(crate) const FORMAT_OT: c_int = 2;

extern "C" {
    pub(crate) fn octoslam_ref_silence_stderr() -> i32;
    pub(crate) fn octoslam_ref_last_error(sink: Sink, ctx: *mut c_void) -> Status;
    pub(crate) fn octoslam_ref_tree_new(resolution: f64) -> *mut Tree;
    pub(crate) fn octoslam_ref_tree_free(tree: *mut Tree);
    pub(crate) fn octoslam_ref_tree_resolution(tree: *const Tree, out: *mut f64) -> Status;
    pub(crate) fn octoslam_ref_tree_set_param(tree: *mut Tree, which: c_int, prob: f64) -> Status;
    pub(crate) fn octoslam_ref_tree_update_node_key(
        tree: *mut Tree,
        key: *const u16,
        delta: f32,
        lazy: c_int,
        out: *mut f32,
    ) -> Status;
    pub(crate) fn octoslam_ref_tree_update_node_point(
        tree: *mut Tree,
        p: *const f32,
        occupied: c_int,
        lazy: c_int,
        out: *mut f32,
    ) -> Status;
    pub(crate) fn octoslam_ref_tree_set_node_value_key(
        tree: *mut Tree,
        key: *const u16,
        value: f32,
        lazy: c_int,
        out: *mut f32,
    ) -> Status;
    pub(crate) fn octoslam_ref_tree_apply(tree: *mut Tree, op: c_int) -> Status;
    pub(crate) fn octoslam_ref_tree_delete_node_key(
        tree: *mut Tree,
        key: *const u16,
        depth: u8,
    ) -> Status;
    pub(crate) fn octoslam_ref_tree_search_key(
        tree: *const Tree,
        key: *const u16,
        depth: u8,
        out: *mut f32,
    ) -> Status;
    pub(crate) fn octoslam_ref_tree_search_point(
        tree: *const Tree,
        p: *const f32,
        depth: u8,
        out: *mut f32,
    ) -> Status;
    pub(crate) fn octoslam_ref_tree_count(tree: *mut Tree, which: c_int, out: *mut u64) -> Status;
    pub(crate) fn octoslam_ref_tree_metric(tree: *mut Tree, which: c_int, out: *mut f64) -> Status;
    pub(crate) fn octoslam_ref_tree_volume(tree: *mut Tree, out: *mut f64) -> Status;
    pub(crate) fn octoslam_ref_tree_eq(a: *const Tree, b: *const Tree, out: *mut c_int) -> Status;

    pub(crate) fn octoslam_ref_tree_compute_ray_keys(
        tree: *mut Tree,
        origin: *const f32,
        end: *const f32,
        sink: Sink,
        ctx: *mut c_void,
    ) -> Status;
    pub(crate) fn octoslam_ref_tree_cast_ray(
        tree: *const Tree,
        origin: *const f32,
        direction: *const f32,
        opts: *const CastOpts,
        out_end: *mut f32,
        out_hit: *mut c_int,
    ) -> Status;
    pub(crate) fn octoslam_ref_tree_insert_point_cloud(
        tree: *mut Tree,
        cloud: *const Cloud,
        origin: *const f32,
        opts: *const InsertOpts,
    ) -> Status;
    pub(crate) fn octoslam_ref_tree_insert_point_cloud_pose(
        tree: *mut Tree,
        cloud: *const Cloud,
        sensor_origin: *const f32,
        frame_origin: *const Pose,
        opts: *const InsertOpts,
    ) -> Status;
    pub(crate) fn octoslam_ref_tree_insert_point_cloud_rays(
        tree: *mut Tree,
        cloud: *const Cloud,
        origin: *const f32,
        opts: *const InsertOpts,
    ) -> Status;
    pub(crate) fn octoslam_ref_tree_insert_ray(
        tree: *mut Tree,
        origin: *const f32,
        end: *const f32,
        opts: *const InsertOpts,
    ) -> Status;
    pub(crate) fn octoslam_ref_tree_use_bbx_limit(tree: *mut Tree, enable: c_int) -> Status;
    pub(crate) fn octoslam_ref_tree_set_bbx(
        tree: *mut Tree,
        is_max: c_int,
        p: *const f32,
    ) -> Status;
    pub(crate) fn octoslam_ref_tree_enable_change_detection(
        tree: *mut Tree,
        enable: c_int,
    ) -> Status;
    pub(crate) fn octoslam_ref_tree_reset_change_detection(tree: *mut Tree) -> Status;
    pub(crate) fn octoslam_ref_tree_changed_keys(
        tree: *const Tree,
        sink: Sink,
        ctx: *mut c_void,
    ) -> Status;

    pub(crate) fn octoslam_ref_tree_write(
        tree: *mut Tree,
        format: c_int,
        sink: Sink,
        ctx: *mut c_void,
    ) -> Status;
    pub(crate) fn octoslam_ref_tree_read_binary(
        data: *const u8,
        len: usize,
        resolution_hint: f64,
        out: *mut *mut Tree,
        err_sink: Sink,
        err_ctx: *mut c_void,
    ) -> Status;
    pub(crate) fn octoslam_ref_tree_read_ot(
        data: *const u8,
        len: usize,
        out: *mut *mut Tree,
        err_sink: Sink,
        err_ctx: *mut c_void,
    ) -> Status;
    pub(crate) fn octoslam_ref_tree_nodes(
        tree: *const Tree,
        query: *const IterQuery,
        sink: Sink,
        ctx: *mut c_void,
    ) -> Status;

    pub(crate) fn octoslam_ref_quat_from_rpy(rpy: *const f64, out: *mut f32) -> Status;
    pub(crate) fn octoslam_ref_quat_mul(a: *const f32, b: *const f32, out: *mut f32) -> Status;
    pub(crate) fn octoslam_ref_quat_rotate(q: *const f32, v: *const f32, out: *mut f32) -> Status;
    pub(crate) fn octoslam_ref_pose_transform(
        pose: *const Pose,
        v: *const f32,
        out: *mut f32,
    ) -> Status;
    pub(crate) fn octoslam_ref_pose_inv(pose: *const Pose, out: *mut Pose) -> Status;
    pub(crate) fn octoslam_ref_pose_mul(a: *const Pose, b: *const Pose, out: *mut Pose) -> Status;
    pub(crate) fn octoslam_ref_rotate_ip(v: *const f32, rpy: *const f64, out: *mut f32) -> Status;

    pub(crate) fn octoslam_ref_graph_read(
        data: *const u8,
        len: usize,
        sinks: *const GraphSinks,
    ) -> Status;
    pub(crate) fn octoslam_ref_graph_write(
        graph: *const Graph,
        sink: Sink,
        ctx: *mut c_void,
    ) -> Status;
    pub(crate) fn octoslam_ref_pointcloud_read_ascii(
        text: *const c_char,
        len: usize,
        sink: Sink,
        ctx: *mut c_void,
    ) -> Status;
}

/// A [`Sink`] that appends `count` elements of `T` to the `Vec<T>` behind `ctx`.
///
/// # Safety
/// `ctx` must point to a live `Vec<T>` and `data` to `count` valid `T`s (or be NULL / 0).
pub(crate) unsafe extern "C" fn sink_vec<T: Copy>(
    ctx: *mut c_void,
    data: *const c_void,
    count: usize,
) {
    // SAFETY: the caller passes the Vec<T> it owns as ctx, and the shim `count` elements of T.
    unsafe {
        let out = &mut *ctx.cast::<Vec<T>>();
        if count > 0 && !data.is_null() {
            out.extend_from_slice(std::slice::from_raw_parts(data.cast::<T>(), count));
        }
    }
}

/// Runs `call` with a [`sink_vec`] over a fresh `Vec<T>`; returns the status and the vector.
pub(crate) fn collect<T: Copy>(call: impl FnOnce(Sink, *mut c_void) -> Status) -> (Status, Vec<T>) {
    let mut out: Vec<T> = Vec::new();
    let status = call(sink_vec::<T>, (&mut out as *mut Vec<T>).cast());
    (status, out)
}

/// The calling thread's last C++ exception message.
pub(crate) fn last_error() -> String {
    // SAFETY: sink_vec::<u8> matches the char data the shim hands over.
    let (_, bytes) = collect::<u8>(|sink, ctx| unsafe { octoslam_ref_last_error(sink, ctx) });
    String::from_utf8_lossy(&bytes).into_owned()
}
