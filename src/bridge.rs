//! The `#[cxx::bridge]` behind the C++ facade `include/octoslam.hpp` (feature `cxx`).
//!
//! This file is the bridge declaration only; the Rust side of each concept lives in
//! `status` (the panic boundary and the error encoding), `config`, `octree`, `slam` (with its
//! signed-distance map in `slam_sdf`),
//! `map_reader` and `sync`; the C++ side in `cpp/facade/*.cc`, which hides every `rust::`
//! type behind std and Eigen types.
//!
//! Rules of the boundary:
//! - every function runs inside `status::guard` (a `catch_unwind`): a panic becomes an error
//!   with status `OCTOSLAM_STATUS_PANIC` and never reaches cxx (which would abort the process);
//!   a handle that panicked while being changed is poisoned (`OCTOSLAM_STATUS_POISONED`);
//! - errors reach C++ as `rust::Error` whose message is `"<status>|<text>"`, `<status>` the
//!   `octoslam_status` number of the C ABI (`include/octoslam.h`); the facade rethrows it as
//!   `octoslam::Error`;
//! - strings (paths, TOML) cross as bytes: a path need not be UTF-8, TOML is checked here;
//! - points cross as flat `x, y, z` `f32` arrays, poses as column-major 4×4 `f64` matrices; a
//!   SLAM estimate crosses as the C ABI's `octoslam_estimate` (row-major matrices), the same
//!   conversion the C functions use.

pub mod config;
pub mod map_reader;
pub mod octree;
pub mod slam;
pub mod status;
pub mod sync;

use config::{config_defaults, config_from_toml, config_to_toml};
use map_reader::RsMapReader;
use octree::{octree_from_bytes, octree_new, octree_read, RsOcTree};
use slam::{slam_new, RsSlam};
use status::debug_force_panic;
use sync::{sensor_sync_new, RsSensorSync};

// SAFETY: `octoslam_estimate` is `#[repr(C)]` plain data (numbers and bools, no pointers, no
// destructor), declared identically in `include/octoslam.h` (the header cbindgen generates from
// it; `tests/abi-check` compares the layouts), so C++ may move it by value.
unsafe impl cxx::ExternType for crate::ffi::octoslam_estimate {
    type Id = cxx::type_id!("octoslam_estimate");
    type Kind = cxx::kind::Trivial;
}

/// The types and functions shared with C++ (namespace `octoslam::bridge`).
#[cxx::bridge(namespace = "octoslam::bridge")]
#[allow(missing_docs)] // reason: the C++ facade documents each item; fields mirror it 1:1
pub mod ffi {
    /// `octoslam::SlamConfig`'s fields, plus the whole Rust tree they were taken from.
    #[derive(Debug)]
    struct ConfigFields {
        /// 0 = "3d", 1 = "2d".
        mode: u8,
        /// 0 = constant, 1 = threshold, 2 = off.
        mapping: u8,
        /// 0 = occupancy, 1 = sdf.
        map_kind: u8,
        map_resolution: f64,
        map_multi_res_levels: i32,
        map_update_distance_thresh: f64,
        map_update_angle_thresh: f64,
        laser_min_dist: f64,
        laser_max_dist: f64,
        laser_z_min_value: f64,
        laser_z_max_value: f64,
        widen_unknown_space: bool,
        /// Column-major 4×4 `base_from_laser`.
        base_from_laser: [f64; 16],
        altitude_offset: f64,
        /// x, y, yaw (m, m, rad).
        initial_pose: [f64; 3],
        /// TOML of the whole tree; the fields above override it. Empty = defaults.
        toml: String,
    }

    #[derive(Debug)]
    struct Vec3f {
        x: f32,
        y: f32,
        z: f32,
    }

    #[derive(Debug)]
    struct Pose2 {
        x: f64,
        y: f64,
        yaw: f64,
    }

    #[derive(Debug)]
    struct ScanHeader {
        stamp: f64,
        angle_min: f64,
        angle_increment: f64,
        range_min: f64,
        range_max: f64,
    }

    #[derive(Debug)]
    struct AttitudeIn {
        stamp: f64,
        roll: f64,
        pitch: f64,
    }

    #[derive(Debug)]
    struct AltitudeIn {
        stamp: f64,
        value: f64,
        downward_range: bool,
    }

    /// An odometry increment, or a yaw rate when `yaw_rate_kind`; `present = false` means no
    /// prior.
    #[derive(Debug)]
    struct PriorIn {
        present: bool,
        dx: f64,
        dy: f64,
        dyaw: f64,
        yaw_rate_kind: bool,
        yaw_rate: f64,
    }

    /// OctoMap's five occupancy parameters as probabilities.
    #[derive(Debug)]
    struct ParamsIO {
        prob_hit: f64,
        prob_miss: f64,
        clamping_thres_min: f64,
        clamping_thres_max: f64,
        occupancy_thres: f64,
    }

    #[derive(Debug)]
    struct OccupancyOut {
        known: bool,
        probability: f64,
    }

    #[derive(Debug)]
    struct RayOut {
        hit: bool,
        end: Vec3f,
    }

    #[derive(Debug)]
    struct SliceOut {
        origin_x: f64,
        origin_y: f64,
        resolution: f64,
        width: i32,
        height: i32,
        cells: Vec<i8>,
    }

    /// `octoslam::SyncConfig`'s fields.
    #[derive(Debug)]
    struct SyncConfigFields {
        nearest_tolerance_s: f64,
        attitude_window_s: f64,
        wait_s: f64,
        jump_back_s: f64,
        capacity: usize,
        use_imu: bool,
        use_altitude: bool,
        use_odometry: bool,
    }

    /// An IMU reading, or a scan's attitude; NaN yaw / yaw_rate = none.
    #[derive(Debug)]
    struct AttitudeSample {
        stamp: f64,
        roll: f64,
        pitch: f64,
        yaw: f64,
        yaw_rate: f64,
    }

    #[derive(Debug)]
    struct OdometryIn {
        stamp: f64,
        /// Column-major 4×4 `odom_from_base`.
        odom_from_base: [f64; 16],
    }

    /// A scan's attitude; `found = false` (and `why`) when no reading is close enough.
    #[derive(Debug)]
    struct AttitudeAt {
        found: bool,
        why: String,
        attitude: AttitudeSample,
    }

    /// A scan's altitude; `found = false` (and `why`) when no reading is close enough.
    #[derive(Debug)]
    struct AltitudeAt {
        found: bool,
        why: String,
        altitude: AltitudeIn,
    }

    /// `odom_from_base` (column-major 4×4) at a stamp; `found = false` outside the span.
    #[derive(Debug)]
    struct PoseAt {
        found: bool,
        odom_from_base: [f64; 16],
    }

    /// An odometry increment; `found = false` when a stamp is outside the span.
    #[derive(Debug)]
    struct IncrementAt {
        found: bool,
        dx: f64,
        dy: f64,
        dyaw: f64,
    }

    // The C ABI's estimate (`include/octoslam.h`): one flattening of `crate::slam::Estimate`
    // for both interfaces.
    #[namespace = ""]
    unsafe extern "C++" {
        include!("octoslam.h");
        type octoslam_estimate = crate::ffi::octoslam_estimate;
    }

    extern "Rust" {
        type RsOcTree;
        type RsSlam;
        type RsMapReader;
        type RsSensorSync;

        fn config_defaults() -> Result<ConfigFields>;
        fn config_from_toml(text: &[u8]) -> Result<ConfigFields>;
        fn config_to_toml(fields: &ConfigFields) -> Result<String>;

        fn octree_new(resolution: f64) -> Result<Box<RsOcTree>>;
        fn octree_read(path: &[u8]) -> Result<Box<RsOcTree>>;
        fn octree_from_bytes(bytes: &[u8]) -> Result<Box<RsOcTree>>;
        /// `format`: 0 = .bt, 1 = .ot.
        fn write(self: &RsOcTree, path: &[u8], format: u8) -> Result<()>;
        fn to_bytes(self: &RsOcTree, format: u8) -> Result<Vec<u8>>;
        fn resolution(self: &RsOcTree) -> Result<f64>;
        fn insert_point_cloud(
            self: &mut RsOcTree,
            xyz: &[f32],
            origin: &Vec3f,
            max_range: f64,
        ) -> Result<()>;
        fn update_node(self: &mut RsOcTree, point: &Vec3f, occupied: bool) -> Result<()>;
        fn occupancy(self: &RsOcTree, point: &Vec3f) -> Result<OccupancyOut>;
        fn cast_ray(
            self: &RsOcTree,
            origin: &Vec3f,
            direction: &Vec3f,
            ignore_unknown: bool,
            max_range: f64,
        ) -> Result<RayOut>;
        fn size(self: &RsOcTree) -> Result<usize>;
        fn leaf_count(self: &RsOcTree) -> Result<usize>;
        fn memory_bytes(self: &RsOcTree) -> Result<usize>;
        fn occupied_centers(self: &RsOcTree) -> Result<Vec<f32>>;
        fn clone_tree(self: &RsOcTree) -> Result<Box<RsOcTree>>;
        fn params(self: &RsOcTree) -> Result<ParamsIO>;
        fn set_params(self: &mut RsOcTree, params: &ParamsIO) -> Result<()>;

        fn slam_new(config: &ConfigFields) -> Result<Box<RsSlam>>;
        fn process(
            self: &mut RsSlam,
            header: &ScanHeader,
            ranges: &[f32],
            attitude: &AttitudeIn,
            altitude: &AltitudeIn,
            prior: &PriorIn,
        ) -> Result<octoslam_estimate>;
        fn pose(self: &RsSlam) -> Result<Pose2>;
        fn set_initial_pose(self: &mut RsSlam, pose: &Pose2) -> Result<()>;
        fn reset(self: &mut RsSlam) -> Result<()>;
        fn save_map(self: &RsSlam, path: &[u8]) -> Result<()>;
        fn load_map(self: &mut RsSlam, path: &[u8]) -> Result<()>;
        fn map_bytes(self: &RsSlam, format: u8) -> Result<Vec<u8>>;
        fn map_reader(self: &RsSlam) -> Result<Box<RsMapReader>>;
        fn has_sdf_map(self: &RsSlam) -> Result<bool>;
        fn save_sdf_map(self: &RsSlam, path: &[u8]) -> Result<()>;
        fn load_sdf_map(self: &mut RsSlam, path: &[u8]) -> Result<()>;
        fn sdf_map_bytes(self: &RsSlam) -> Result<Vec<u8>>;
        fn load_sdf_map_bytes(self: &mut RsSlam, bytes: &[u8]) -> Result<()>;
        fn sdf_surface(self: &RsSlam) -> Result<Box<RsOcTree>>;
        fn save_sdf_surface_bt(self: &RsSlam, path: &[u8]) -> Result<()>;

        fn clone_reader(self: &RsMapReader) -> Result<Box<RsMapReader>>;
        fn occupied_centers(self: &RsMapReader) -> Result<Vec<f32>>;
        fn slice(self: &RsMapReader, z_min: f64, z_max: f64) -> Result<SliceOut>;
        fn to_bytes(self: &RsMapReader, format: u8) -> Result<Vec<u8>>;
        fn snapshot(self: &RsMapReader) -> Result<Box<RsOcTree>>;
        fn size(self: &RsMapReader) -> Result<usize>;

        fn sensor_sync_new(config: &SyncConfigFields) -> Result<Box<RsSensorSync>>;
        /// The `octoslam::PushResult` code: 0 stored, 1 out of order, 2 jumped back, 3 non-finite.
        fn push_imu(self: &mut RsSensorSync, reading: &AttitudeSample) -> Result<u8>;
        fn push_altitude(self: &mut RsSensorSync, reading: &AltitudeIn) -> Result<u8>;
        fn push_odometry(self: &mut RsSensorSync, reading: &OdometryIn) -> Result<u8>;
        fn settled(self: &RsSensorSync, t: f64, newest_scan: f64) -> Result<bool>;
        fn attitude_at(self: &RsSensorSync, t: f64) -> Result<AttitudeAt>;
        fn altitude_at(self: &RsSensorSync, t: f64) -> Result<AltitudeAt>;
        fn odometry_at(self: &RsSensorSync, t: f64) -> Result<PoseAt>;
        fn odometry_increment(self: &RsSensorSync, t_prev: f64, t: f64) -> Result<IncrementAt>;
        fn clear(self: &mut RsSensorSync) -> Result<()>;

        /// For octoslam's tests only: panics inside the boundary (message `what`).
        fn debug_force_panic(what: &[u8]) -> Result<()>;
    }
}
