//! Size, alignment and field offsets of every `#[repr(C)]` type: header (bindgen) = library.

use std::collections::BTreeSet;
use std::mem::{align_of, offset_of, size_of};

use octoslam::ffi as rs;

use crate::sys;

/// Asserts that `rs::$t` and `sys::$t` have the same size, alignment and field offsets;
/// evaluates to the type's name.
macro_rules! same_layout {
    ($t:ident $(, $field:ident)*) => {{
        let name = stringify!($t);
        assert_eq!(size_of::<rs::$t>(), size_of::<sys::$t>(), "size of {name}");
        assert_eq!(align_of::<rs::$t>(), align_of::<sys::$t>(), "alignment of {name}");
        $(assert_eq!(offset_of!(rs::$t, $field), offset_of!(sys::$t, $field), "{name}.{}", stringify!($field));)*
        name
    }};
}

/// The names of the `#[repr(C)]` structs and enums defined in `src/ffi/*.rs`.
fn repr_c_types_in_sources() -> BTreeSet<String> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../src/ffi");
    let mut names = BTreeSet::new();
    for f in std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().path()) {
        let src = std::fs::read_to_string(&f).unwrap();
        let mut after_repr = false;
        for line in src.lines().map(str::trim) {
            if line == "#[repr(C)]" {
                after_repr = true;
            } else if after_repr
                && (line.starts_with("pub struct ") || line.starts_with("pub enum "))
            {
                let name = line.split_whitespace().nth(2).unwrap();
                names.insert(name.trim_end_matches(['{', '(']).to_string());
                after_repr = false;
            }
        }
    }
    names
}

#[test]
fn every_repr_c_type_has_the_same_layout() {
    let checked: BTreeSet<String> = [
        same_layout!(octoslam_status),
        same_layout!(octoslam_ray_stop),
        same_layout!(octoslam_point3f, x, y, z),
        same_layout!(
            octoslam_node_counts,
            nodes,
            leafs,
            occupied_leafs,
            free_leafs
        ),
        same_layout!(
            octoslam_memory_figures,
            octomap_memory_usage,
            heap_bytes,
            full_grid_bytes
        ),
        same_layout!(
            octoslam_occupancy,
            probability,
            log_odds,
            depth,
            known,
            occupied
        ),
        same_layout!(octoslam_ray, origin, direction, max_range, ignore_unknown),
        same_layout!(octoslam_ray_hit, end, hit, stop),
        same_layout!(octoslam_point_cloud, xyz, count, sensor_origin),
        same_layout!(octoslam_insert_options, max_range, discretize),
        same_layout!(
            octoslam_insert_stats,
            free_cells,
            occupied_cells,
            skipped_non_finite
        ),
        same_layout!(octoslam_voxel, x, y, z, size),
        same_layout!(octoslam_planar_pose, x, y, yaw),
        same_layout!(octoslam_mount_pose, x, y, z, roll, pitch, yaw),
        same_layout!(
            octoslam_slam_config,
            struct_size,
            mode,
            mapping,
            map_resolution,
            map_multi_res_levels,
            map_update_distance_thresh,
            map_update_angle_thresh,
            laser_min_dist,
            laser_max_dist,
            laser_z_min_value,
            laser_z_max_value,
            widen_unknown_space,
            base_from_laser,
            altitude_offset,
            initial_pose
        ),
        same_layout!(
            octoslam_laser_scan,
            stamp,
            angle_min,
            angle_increment,
            range_min,
            range_max,
            ranges,
            count
        ),
        same_layout!(octoslam_attitude, stamp, roll, pitch),
        same_layout!(octoslam_altitude, stamp, value, kind),
        same_layout!(octoslam_motion_prior, kind, dx, dy, dyaw, yaw_rate),
        same_layout!(octoslam_slam_input, scan, attitude, altitude, prior),
        same_layout!(
            octoslam_estimate,
            stamp,
            map_from_base_xyz,
            map_from_base_quat_xyzw,
            map_from_base_matrix,
            pose,
            covariance,
            hessian_eigenvalues,
            mapped,
            points_matched,
            points_used,
            beams_skipped,
            final_residual,
            filter_seconds,
            matching_seconds,
            mapping_seconds
        ),
        same_layout!(
            octoslam_sync_config,
            struct_size,
            nearest_tolerance_s,
            attitude_window_s,
            wait_s,
            jump_back_s,
            capacity,
            use_imu,
            use_altitude,
            use_odometry
        ),
        same_layout!(octoslam_imu_reading, stamp, roll, pitch, yaw, yaw_rate),
        same_layout!(octoslam_push_result),
        same_layout!(octoslam_stamped_pose, stamp, xyz, quat_xyzw),
    ]
    .into_iter()
    .map(str::to_string)
    .collect();
    assert_eq!(
        checked,
        repr_c_types_in_sources(),
        "add the new #[repr(C)] type to this test"
    );
}

#[test]
fn typedefs_have_the_same_layout() {
    same_layout!(octoslam_format);
    same_layout!(octoslam_voxel_callback);
    same_layout!(octoslam_map_mode);
    same_layout!(octoslam_mapping_policy);
    same_layout!(octoslam_map_kind);
    same_layout!(octoslam_altitude_kind);
    same_layout!(octoslam_motion_prior_kind);
    assert_eq!(
        size_of::<*mut sys::octoslam_octree>(),
        size_of::<*mut rs::octoslam_octree>()
    );
    assert_eq!(
        size_of::<*mut sys::octoslam_slam>(),
        size_of::<*mut rs::octoslam_slam>()
    );
    assert_eq!(
        size_of::<*mut sys::octoslam_sensor_sync>(),
        size_of::<*mut rs::octoslam_sensor_sync>()
    );
}

#[test]
fn enum_values_and_macros_agree() {
    use rs::octoslam_status as S;
    let status = [
        (sys::OCTOSLAM_STATUS_OK, S::Ok),
        (sys::OCTOSLAM_STATUS_INVALID_ARGUMENT, S::InvalidArgument),
        (sys::OCTOSLAM_STATUS_NON_FINITE, S::NonFinite),
        (sys::OCTOSLAM_STATUS_OUT_OF_BOUNDS, S::OutOfBounds),
        (sys::OCTOSLAM_STATUS_IO, S::Io),
        (sys::OCTOSLAM_STATUS_FORMAT, S::Format),
        (
            sys::OCTOSLAM_STATUS_UNSUPPORTED_TREE_TYPE,
            S::UnsupportedTreeType,
        ),
        (sys::OCTOSLAM_STATUS_CONFIG, S::Config),
        (sys::OCTOSLAM_STATUS_REJECTED, S::Rejected),
        (sys::OCTOSLAM_STATUS_OVER_BUDGET, S::OverBudget),
        (sys::OCTOSLAM_STATUS_NULL_ARGUMENT, S::NullArgument),
        (sys::OCTOSLAM_STATUS_BUFFER_TOO_SMALL, S::BufferTooSmall),
        (sys::OCTOSLAM_STATUS_PANIC, S::Panic),
        (sys::OCTOSLAM_STATUS_POISONED, S::Poisoned),
    ];
    assert_eq!(status.len(), S::ALL.len(), "a status is missing here");
    for (c, r) in status {
        assert_eq!(c, r as u32, "{r:?}");
    }
    use rs::octoslam_ray_stop as R;
    let stops = [
        (sys::OCTOSLAM_RAY_STOP_OCCUPIED, R::Occupied),
        (sys::OCTOSLAM_RAY_STOP_UNKNOWN, R::Unknown),
        (sys::OCTOSLAM_RAY_STOP_MAX_RANGE, R::MaxRange),
        (sys::OCTOSLAM_RAY_STOP_MAP_BORDER, R::MapBorder),
    ];
    for (c, r) in stops {
        assert_eq!(c, r as u32, "{r:?}");
    }
    use rs::octoslam_push_result as P;
    let pushes = [
        (sys::OCTOSLAM_PUSH_RESULT_STORED, P::Stored),
        (sys::OCTOSLAM_PUSH_RESULT_OUT_OF_ORDER, P::OutOfOrder),
        (sys::OCTOSLAM_PUSH_RESULT_JUMPED_BACK, P::JumpedBack),
        (sys::OCTOSLAM_PUSH_RESULT_NON_FINITE, P::NonFinite),
    ];
    for (c, r) in pushes {
        assert_eq!(c, r as u32, "{r:?}");
    }
    assert_eq!(sys::OCTOSLAM_FORMAT_BT, rs::OCTOSLAM_FORMAT_BT);
    assert_eq!(sys::OCTOSLAM_FORMAT_OT, rs::OCTOSLAM_FORMAT_OT);
    let slam_values = [
        (sys::OCTOSLAM_MAP_MODE_3D, rs::OCTOSLAM_MAP_MODE_3D),
        (sys::OCTOSLAM_MAP_MODE_2D, rs::OCTOSLAM_MAP_MODE_2D),
        (sys::OCTOSLAM_MAPPING_AUTO, rs::OCTOSLAM_MAPPING_AUTO),
        (
            sys::OCTOSLAM_MAPPING_CONSTANT,
            rs::OCTOSLAM_MAPPING_CONSTANT,
        ),
        (
            sys::OCTOSLAM_MAPPING_THRESHOLD,
            rs::OCTOSLAM_MAPPING_THRESHOLD,
        ),
        (
            sys::OCTOSLAM_ALTITUDE_DOWNWARD_RANGE,
            rs::OCTOSLAM_ALTITUDE_DOWNWARD_RANGE,
        ),
        (sys::OCTOSLAM_ALTITUDE_Z, rs::OCTOSLAM_ALTITUDE_Z),
        (
            sys::OCTOSLAM_MOTION_PRIOR_ODOMETRY_INCREMENT,
            rs::OCTOSLAM_MOTION_PRIOR_ODOMETRY_INCREMENT,
        ),
        (
            sys::OCTOSLAM_MOTION_PRIOR_YAW_RATE,
            rs::OCTOSLAM_MOTION_PRIOR_YAW_RATE,
        ),
        (
            sys::OCTOSLAM_MAP_KIND_OCCUPANCY,
            rs::OCTOSLAM_MAP_KIND_OCCUPANCY,
        ),
        (sys::OCTOSLAM_MAP_KIND_SDF, rs::OCTOSLAM_MAP_KIND_SDF),
    ];
    for (c, r) in slam_values {
        assert_eq!(c, r);
    }
    assert_eq!(sys::OCTOSLAM_VERSION_MAJOR, rs::OCTOSLAM_VERSION_MAJOR);
    assert_eq!(sys::OCTOSLAM_VERSION_MINOR, rs::OCTOSLAM_VERSION_MINOR);
    assert_eq!(sys::OCTOSLAM_VERSION_PATCH, rs::OCTOSLAM_VERSION_PATCH);
    assert_eq!(sys::OCTOSLAM_VERSION_NUMBER, rs::OCTOSLAM_VERSION_NUMBER);
}
