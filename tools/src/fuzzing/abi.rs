//! The fuzz target `abi`: the C ABI (`include/octoslam.h`) driven by a program read from the
//! fuzzer's bytes, as a careless or hostile C caller would drive it — pipelines made from
//! arbitrary TOML, scans with any count, range and stamp (NaN, ∞, 1e308), NULL buffers with a
//! length, undersized output buffers, maps and trees read back from arbitrary bytes, octree
//! insertions of far points, sensor-synchronisation streams out of order. Every call must return
//! a status; none may panic through the boundary, abort, or allocate beyond the budget
//! (docs/design.md §17.5).
//!
//! The program is a sequence of one-byte operations, each followed by the bytes it consumes
//! ([`Op`]); reading past the end yields zeros, so every input is a valid program. Pointers
//! passed are always valid for the lengths passed (a C caller lying about a buffer's length is
//! undefined behaviour that no callee can detect); NULL is passed where the contract allows it.

use octoslam::ffi::*;
use std::mem::MaybeUninit;
use std::ptr;

/// Budget of every tree and pipeline the program makes (bytes): small, so the fuzzer finds the
/// paths that allocate by an input's size rather than running out of memory legitimately.
const ABI_BUDGET: u64 = 64 << 20;

/// Most ranges of one scan and points of one cloud (a 1081-beam scanner is the largest in use;
/// more only slows the fuzzer down).
const MAX_BEAMS: usize = 2048;

/// Most points of one cloud. A ray may cross up to 2¹⁶·√3 cells of the tree whatever its
/// resolution (OctoMap's semantics: the work of an insertion is proportional to its rays; the
/// budget bounds its memory), so 64 operations of 255 far points each would only measure the
/// fuzzer's patience (a timeout of 10 s under its instrumentation), not find a fault.
const MAX_CLOUD: usize = 16;

/// Most cloud insertions of one program (later ones become queries), for the same reason as
/// [`MAX_CLOUD`]: 4 × 16 rays of at most 2¹⁶·√3 cells stay well within the 10 s per input.
const MAX_INSERTS: usize = 4;

/// The fuzzer's bytes as a stream of values; past the end every read gives zero.
struct Reader<'a> {
    data: &'a [u8],
}

impl<'a> Reader<'a> {
    fn bytes(&mut self, n: usize) -> &'a [u8] {
        let n = n.min(self.data.len());
        let (head, tail) = self.data.split_at(n);
        self.data = tail;
        head
    }

    fn u8(&mut self) -> u8 {
        self.bytes(1).first().copied().unwrap_or(0)
    }

    fn u16(&mut self) -> u16 {
        u16::from(self.u8()) | (u16::from(self.u8()) << 8)
    }

    fn u32(&mut self) -> u32 {
        u32::from(self.u16()) | (u32::from(self.u16()) << 16)
    }

    /// A value a sensor could plausibly give (centimetre steps within ±327 m) or, one time in
    /// four, any `f64` bit pattern (NaN, ∞, 1e308, subnormals).
    fn f64(&mut self) -> f64 {
        let mode = self.u8();
        if mode % 4 == 0 {
            let mut raw = [0u8; 8];
            raw.copy_from_slice(&pad::<8>(self.bytes(8)));
            f64::from_le_bytes(raw)
        } else {
            f64::from(self.u16() as i16) * 0.01
        }
    }

    fn f32(&mut self) -> f32 {
        self.f64() as f32
    }

    /// A point of a cloud: like [`Reader::f32`], but the plausible values within ±65 m (2 mm
    /// steps), so that most rays are a scanner's (see [`MAX_CLOUD`]).
    fn cloud_point(&mut self) -> [f32; 3] {
        let mut c = [0f32; 3];
        for v in &mut c {
            let mode = self.u8();
            *v = if mode % 4 == 0 {
                f32::from_le_bytes(pad::<4>(self.bytes(4)))
            } else {
                f32::from(self.u16() as i16) * 0.002
            };
        }
        c
    }

    fn point(&mut self) -> octoslam_point3f {
        octoslam_point3f {
            x: self.f32(),
            y: self.f32(),
            z: self.f32(),
        }
    }

    fn finished(&self) -> bool {
        self.data.is_empty()
    }
}

/// `bytes` zero-padded (or cut) to `N`.
fn pad<const N: usize>(bytes: &[u8]) -> [u8; N] {
    let mut out = [0u8; N];
    out[..bytes.len().min(N)].copy_from_slice(&bytes[..bytes.len().min(N)]);
    out
}

/// The live handles of a program; every one is released when the program ends.
struct Handles {
    slam: *mut octoslam_slam,
    tree: *mut octoslam_octree,
    reader: *mut octoslam_map_reader,
    sync: *mut octoslam_sensor_sync,
}

impl Drop for Handles {
    fn drop(&mut self) {
        // SAFETY: each pointer is NULL or a live handle made by the ABI and not yet released.
        unsafe {
            octoslam_map_reader_free(self.reader);
            octoslam_slam_free(self.slam);
            octoslam_octree_free(self.tree);
            octoslam_sensor_sync_free(self.sync);
        }
    }
}

/// The operations of a program, by the value of their leading byte modulo their number.
#[derive(Debug, Clone, Copy)]
enum Op {
    SlamDefault,
    SlamToml,
    Process,
    SetPose,
    Reset,
    MapRoundTrip,
    MapReadBytes,
    TreeNew,
    TreeReadBytes,
    TreeInsert,
    TreeQuery,
    TreeWrite,
    MapCopy,
    Readers,
    Sync,
}

const OPS: [Op; 15] = [
    Op::SlamDefault,
    Op::SlamToml,
    Op::Process,
    Op::SetPose,
    Op::Reset,
    Op::MapRoundTrip,
    Op::MapReadBytes,
    Op::TreeNew,
    Op::TreeReadBytes,
    Op::TreeInsert,
    Op::TreeQuery,
    Op::TreeWrite,
    Op::MapCopy,
    Op::Readers,
    Op::Sync,
];

/// Runs the program in `data` (see the module docs); at most 64 operations, of them at most
/// four cloud insertions (`MAX_INSERTS`).
pub fn abi(data: &[u8]) {
    let mut input = Reader { data };
    let mut h = Handles {
        slam: ptr::null_mut(),
        tree: ptr::null_mut(),
        reader: ptr::null_mut(),
        sync: ptr::null_mut(),
    };
    let mut inserts = 0;
    for _ in 0..64 {
        if input.finished() {
            break;
        }
        let mut op = OPS[usize::from(input.u8()) % OPS.len()];
        if matches!(op, Op::TreeInsert) {
            inserts += 1;
            if inserts > MAX_INSERTS {
                op = Op::TreeQuery;
            }
        }
        // SAFETY: every handle in `h` is NULL or live, and each operation passes pointers valid
        // for the lengths it passes (see `run`).
        unsafe { run(op, &mut input, &mut h) };
    }
}

/// One operation.
///
/// # Safety
/// The handles in `h` are NULL or live.
unsafe fn run(op: Op, input: &mut Reader, h: &mut Handles) {
    // SAFETY (every call below): the handles are NULL or live (caller), buffers are Rust
    // allocations of at least the length passed, out-pointers point to local storage.
    unsafe {
        match op {
            Op::SlamDefault => new_default_slam(h),
            Op::SlamToml => new_toml_slam(input, h),
            Op::Process => process(input, h.slam),
            Op::SetPose => {
                let pose = octoslam_planar_pose {
                    x: input.f64(),
                    y: input.f64(),
                    yaw: input.f64(),
                };
                octoslam_slam_set_initial_pose(h.slam, pose);
            }
            Op::Reset => {
                octoslam_slam_reset(h.slam);
            }
            Op::MapRoundTrip => map_round_trip(input, h),
            Op::MapReadBytes => {
                let len = usize::from(input.u16());
                let bytes = input.bytes(len);
                let format = u32::from(input.u8() % 4);
                octoslam_slam_map_read_buffer(h.slam, data_ptr(bytes), bytes.len(), format);
            }
            Op::TreeNew => {
                octoslam_octree_free(h.tree);
                h.tree = ptr::null_mut();
                octoslam_octree_new(input.f64(), &mut h.tree);
                octoslam_octree_set_max_memory_bytes(h.tree, ABI_BUDGET);
            }
            Op::TreeReadBytes => {
                let len = usize::from(input.u16());
                let bytes = input.bytes(len);
                let format = u32::from(input.u8() % 4);
                replace_tree(&mut h.tree, |out| {
                    octoslam_octree_read_buffer(data_ptr(bytes), bytes.len(), format, out)
                });
            }
            Op::TreeInsert => tree_insert(input, h.tree),
            Op::TreeQuery => tree_query(input, h.tree),
            Op::TreeWrite => tree_write(input, h.tree),
            Op::MapCopy => replace_tree(&mut h.tree, |out| octoslam_slam_map_copy(h.slam, out)),
            Op::Readers => readers(input, h),
            Op::Sync => sync(input, h),
        }
    }
}

/// `bytes` as a C data pointer: NULL for an empty slice (the ABI must refuse a NULL with a
/// length, and accept or refuse a NULL without one).
fn data_ptr(bytes: &[u8]) -> *const u8 {
    if bytes.is_empty() {
        ptr::null()
    } else {
        bytes.as_ptr()
    }
}

/// A write's format (valid or not) and its output buffer, of an input-given capacity.
fn write_target(input: &mut Reader) -> (u32, Vec<u8>) {
    let format = u32::from(input.u8() % 3);
    let capacity = usize::from(input.u16()) << (input.u8() % 8);
    (format, vec![0u8; capacity])
}

/// `buf` as a C output pointer: NULL for an empty buffer, as [`data_ptr`].
fn data_ptr_mut(buf: &mut [u8]) -> *mut u8 {
    if buf.is_empty() {
        ptr::null_mut()
    } else {
        buf.as_mut_ptr()
    }
}

/// Replaces the program's tree by the one `make` returns through its out-pointer, bounded by
/// the budget.
///
/// # Safety
/// `*tree` is NULL or live; `make` writes NULL or a live tree.
unsafe fn replace_tree(
    tree: &mut *mut octoslam_octree,
    make: impl FnOnce(*mut *mut octoslam_octree) -> octoslam_status,
) {
    let mut fresh: *mut octoslam_octree = ptr::null_mut();
    make(&mut fresh);
    if !fresh.is_null() {
        // SAFETY: `*tree` is NULL or live (caller) and `fresh` is a live tree.
        unsafe {
            octoslam_octree_free(*tree);
            octoslam_octree_set_max_memory_bytes(fresh, ABI_BUDGET);
        }
        *tree = fresh;
    }
}

/// A configuration struct filled by its `*_config_default(struct_size, out)` function.
///
/// # Safety
/// `fill` writes a whole `T` when it returns `Ok` for `size_of::<T>()`.
unsafe fn defaulted<T>(fill: unsafe extern "C" fn(usize, *mut T) -> octoslam_status) -> Option<T> {
    let mut out = MaybeUninit::<T>::zeroed();
    // SAFETY: `out` is local storage of the size passed; on `Ok` it is initialised (caller).
    unsafe {
        (fill(std::mem::size_of::<T>(), out.as_mut_ptr()) == octoslam_status::Ok)
            .then(|| out.assume_init())
    }
}

/// A pipeline with the default configuration and the program's budget.
///
/// # Safety
/// `h.slam` is NULL or live.
unsafe fn new_default_slam(h: &mut Handles) {
    // SAFETY: the filler writes a whole configuration of the size it is given.
    let Some(mut config) = (unsafe { defaulted(octoslam_slam_config_default) }) else {
        return;
    };
    // SAFETY: `h.slam` is NULL or live.
    unsafe {
        config.max_memory_bytes = ABI_BUDGET;
        octoslam_slam_free(h.slam);
        h.slam = ptr::null_mut();
        octoslam_slam_new(&config, &mut h.slam);
    }
}

/// A pipeline from arbitrary TOML text after a `[map]` table that sets the program's budget
/// (a second `[map]` table in the text is an error, so the text cannot lift it).
///
/// # Safety
/// `h.slam` is NULL or live.
unsafe fn new_toml_slam(input: &mut Reader, h: &mut Handles) {
    let len = usize::from(input.u8());
    let text = input.bytes(len);
    let mut toml = format!("[map]\nmax_memory_bytes = {ABI_BUDGET}\n").into_bytes();
    toml.extend(text.iter().copied().filter(|&b| b != 0));
    toml.push(0);
    // SAFETY: `toml` is NUL-terminated; `h.slam` is NULL or live.
    unsafe {
        octoslam_slam_free(h.slam);
        h.slam = ptr::null_mut();
        octoslam_slam_new_from_toml(toml.as_ptr().cast(), &mut h.slam);
    }
}

/// One scan with attitude, altitude and an optional prior, all from the input; the ranges
/// pointer is NULL (with a count) one time in eight, the estimate's out-pointer one in sixteen.
///
/// # Safety
/// `slam` is NULL or live.
unsafe fn process(input: &mut Reader, slam: *mut octoslam_slam) {
    let count = usize::from(input.u16()) % (MAX_BEAMS + 1);
    let flags = input.u8();
    let constant = input.f32();
    let ranges: Vec<f32> = (0..count)
        .map(|i| {
            if flags & 0x10 != 0 {
                constant + 0.001 * i as f32
            } else {
                input.f32()
            }
        })
        .collect();
    let scan = octoslam_laser_scan {
        stamp: input.f64(),
        angle_min: input.f64(),
        angle_increment: input.f64(),
        range_min: input.f64(),
        range_max: input.f64(),
        ranges: if flags & 0x7 == 0 {
            ptr::null()
        } else {
            ranges.as_ptr()
        },
        count,
    };
    let prior = octoslam_motion_prior {
        kind: u32::from(input.u8() % 4),
        dx: input.f64(),
        dy: input.f64(),
        dyaw: input.f64(),
        yaw_rate: input.f64(),
    };
    let request = octoslam_slam_input {
        scan,
        attitude: octoslam_attitude {
            stamp: input.f64(),
            roll: input.f64(),
            pitch: input.f64(),
        },
        altitude: octoslam_altitude {
            stamp: input.f64(),
            value: input.f64(),
            kind: u32::from(input.u8() % 4),
        },
        prior: if flags & 0x20 != 0 {
            &prior
        } else {
            ptr::null()
        },
    };
    let mut estimate = octoslam_estimate::default();
    let out = if flags & 0xc0 == 0xc0 && flags & 0x8 != 0 {
        ptr::null_mut()
    } else {
        &mut estimate as *mut _
    };
    // SAFETY: `request`'s pointers are NULL or valid for `count` values; `slam` NULL or live.
    unsafe { octoslam_slam_process(slam, &request, out) };
}

/// The pipeline's map written to a buffer of an input-given capacity (NULL for zero), then
/// read back into the pipeline and into a new tree when it fitted.
///
/// # Safety
/// The handles in `h` are NULL or live.
unsafe fn map_round_trip(input: &mut Reader, h: &mut Handles) {
    let (format, mut buf) = write_target(input);
    let mut capacity = buf.len();
    let buf_ptr = data_ptr_mut(&mut buf);
    // SAFETY: `buf` holds `capacity` bytes; the handles are NULL or live.
    unsafe {
        if octoslam_slam_map_write_buffer(h.slam, format, buf_ptr, &mut capacity)
            != octoslam_status::Ok
        {
            return;
        }
        let written = &buf[..capacity.min(buf.len())];
        octoslam_slam_map_read_buffer(h.slam, written.as_ptr(), written.len(), format);
        replace_tree(&mut h.tree, |out| {
            octoslam_octree_read_buffer(written.as_ptr(), written.len(), format, out)
        });
    }
}

/// A point cloud from the input (far points included) into the tree, with or without options.
///
/// # Safety
/// `tree` is NULL or live.
unsafe fn tree_insert(input: &mut Reader, tree: *mut octoslam_octree) {
    let count = usize::from(input.u8()) % (MAX_CLOUD + 1);
    let xyz: Vec<f32> = (0..count).flat_map(|_| input.cloud_point()).collect();
    let cloud = octoslam_point_cloud {
        xyz: if count == 0 {
            ptr::null()
        } else {
            xyz.as_ptr()
        },
        count,
        sensor_origin: input.point(),
    };
    let options = octoslam_insert_options {
        max_range: input.f64(),
        discretize: input.u8() & 1 == 1,
    };
    let with_options = input.u8() & 1 == 1;
    let mut stats = octoslam_insert_stats::default();
    // SAFETY: `xyz` holds `3 · count` floats; `tree` NULL or live.
    unsafe {
        octoslam_octree_insert_point_cloud(
            tree,
            &cloud,
            if with_options { &options } else { ptr::null() },
            &mut stats,
        );
        let mut log_odds = 0f32;
        octoslam_octree_update_node(tree, input.point(), input.u8() & 1 == 1, &mut log_odds);
    }
}

/// Occupancy at a point and a ray cast from input values.
///
/// # Safety
/// `tree` is NULL or live.
unsafe fn tree_query(input: &mut Reader, tree: *mut octoslam_octree) {
    let mut occupancy = octoslam_occupancy::default();
    let ray = octoslam_ray {
        origin: input.point(),
        direction: input.point(),
        max_range: input.f64(),
        ignore_unknown: input.u8() & 1 == 1,
    };
    let mut hit = MaybeUninit::<octoslam_ray_hit>::uninit();
    let mut counts = octoslam_node_counts::default();
    let mut resolution = 0f64;
    // SAFETY: out-pointers point to local storage; `tree` NULL or live.
    unsafe {
        octoslam_octree_occupancy(tree, input.point(), &mut occupancy);
        octoslam_octree_cast_ray(tree, &ray, hit.as_mut_ptr());
        octoslam_octree_counts(tree, &mut counts);
        octoslam_octree_resolution(tree, &mut resolution);
    }
}

/// The tree written to a buffer of an input-given capacity (NULL for zero).
///
/// # Safety
/// `tree` is NULL or live.
unsafe fn tree_write(input: &mut Reader, tree: *mut octoslam_octree) {
    let (format, mut buf) = write_target(input);
    let mut capacity = buf.len();
    let buf_ptr = data_ptr_mut(&mut buf);
    let mut memory = octoslam_memory_figures::default();
    // SAFETY: `buf` holds `capacity` bytes; `tree` NULL or live.
    unsafe {
        octoslam_octree_write_buffer(tree, format, buf_ptr, &mut capacity);
        octoslam_octree_memory(tree, &mut memory);
    }
}

/// A map reader of the pipeline: made (replacing the last), copied and sized.
///
/// # Safety
/// The handles in `h` are NULL or live.
unsafe fn readers(input: &mut Reader, h: &mut Handles) {
    // SAFETY: the handles are NULL or live; out-pointers point to local storage.
    unsafe {
        if input.u8() & 1 == 1 {
            octoslam_map_reader_free(h.reader);
            h.reader = ptr::null_mut();
            octoslam_slam_map_reader(h.slam, &mut h.reader);
        }
        let mut nodes = 0usize;
        octoslam_map_reader_size(h.reader, &mut nodes);
        replace_tree(&mut h.tree, |out| octoslam_map_reader_copy(h.reader, out));
    }
}

/// The sensor synchroniser: made from an input-given configuration when absent, fed one reading
/// of each stream and asked for each at an input-given time.
///
/// # Safety
/// `h.sync` is NULL or live.
unsafe fn sync(input: &mut Reader, h: &mut Handles) {
    // SAFETY: the handle is NULL or live; out-pointers point to local storage.
    unsafe {
        if h.sync.is_null() {
            let Some(mut config) = defaulted(octoslam_sync_config_default) else {
                return;
            };
            config.nearest_tolerance_s = input.f64();
            config.attitude_window_s = input.f64();
            config.wait_s = input.f64();
            config.jump_back_s = input.f64();
            config.capacity = input.u32() as usize;
            octoslam_sensor_sync_new(&config, &mut h.sync);
        }
        let mut pushed = MaybeUninit::<octoslam_push_result>::uninit();
        let imu = octoslam_imu_reading {
            stamp: input.f64(),
            roll: input.f64(),
            pitch: input.f64(),
            yaw: input.f64(),
            yaw_rate: input.f64(),
        };
        octoslam_sensor_sync_push_imu(h.sync, imu, pushed.as_mut_ptr());
        let altitude = octoslam_altitude {
            stamp: input.f64(),
            value: input.f64(),
            kind: u32::from(input.u8() % 4),
        };
        octoslam_sensor_sync_push_altitude(h.sync, altitude, pushed.as_mut_ptr());
        let odometry = octoslam_stamped_pose {
            stamp: input.f64(),
            xyz: [input.f64(), input.f64(), input.f64()],
            quat_xyzw: [input.f64(), input.f64(), input.f64(), input.f64()],
        };
        octoslam_sensor_sync_push_odometry(h.sync, odometry, pushed.as_mut_ptr());
        let t = input.f64();
        let mut imu_out = octoslam_imu_reading::default();
        let mut altitude_out = octoslam_altitude::default();
        let mut odometry_out = octoslam_stamped_pose::default();
        let mut prior = octoslam_motion_prior::default();
        let mut settled = false;
        octoslam_sensor_sync_attitude(h.sync, t, &mut imu_out);
        octoslam_sensor_sync_altitude(h.sync, t, &mut altitude_out);
        octoslam_sensor_sync_odometry(h.sync, t, &mut odometry_out);
        octoslam_sensor_sync_odometry_increment(h.sync, t - 0.1, t, &mut prior);
        octoslam_sensor_sync_settled(h.sync, t, t, &mut settled);
    }
}
