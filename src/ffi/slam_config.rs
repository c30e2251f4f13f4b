//! The SLAM configuration as a C struct: [`octoslam_slam_config`] (with [`octoslam_mount_pose`]
//! and [`octoslam_planar_pose`]), filled by [`octoslam_slam_config_default`] and turned into a
//! validated [`SlamConfig`] by the crate-internal `to_slam_config`.
//!
//! The struct carries the keys a C caller usually changes; everything else keeps
//! [`SlamConfig::default`]'s value. The full tree is reachable through TOML
//! (`octoslam_slam_new_from_toml()`).
//!
//! ABI evolution: `struct_size` is `sizeof(octoslam_slam_config)` of the header the caller was
//! compiled against. Later versions only append fields and keep accepting the sizes of earlier
//! ones (the missing fields then take their defaults); this first version accepts exactly its
//! own size.

use super::boundary::{status_boundary, Failure, FfiResult, Out};
use super::status::octoslam_status;
use crate::config::{MapMode, MappingPolicy, MountPose, SlamConfig};
use crate::scan::PlanarPose;
use crate::Error;

/// Registration target: `OCTOSLAM_MAP_MODE_3D` or `OCTOSLAM_MAP_MODE_2D`.
pub type octoslam_map_mode = u32;
/// OctoSLAM: endpoints in 3D against the occupancy octree (config `mode = "3d"`).
pub const OCTOSLAM_MAP_MODE_3D: octoslam_map_mode = 1;
/// The Hector baseline: down-projected endpoints against a 2D grid pyramid (`mode = "2d"`).
pub const OCTOSLAM_MAP_MODE_2D: octoslam_map_mode = 2;

/// When a scan is inserted into the map: `OCTOSLAM_MAPPING_*`.
pub type octoslam_mapping_policy = u32;
/// Constant in mode 3d, threshold in mode 2d (config `mapping = "auto"`).
pub const OCTOSLAM_MAPPING_AUTO: octoslam_mapping_policy = 1;
/// Every scan is inserted (`mapping = "constant"`).
pub const OCTOSLAM_MAPPING_CONSTANT: octoslam_mapping_policy = 2;
/// Only after moving more than `map_update_distance_thresh` or turning more than
/// `map_update_angle_thresh` since the last insertion (`mapping = "threshold"`).
pub const OCTOSLAM_MAPPING_THRESHOLD: octoslam_mapping_policy = 3;
/// Never: scans are registered against a loaded prior map and never inserted (`mapping =
/// "off"`, mode 3d only): localization in a known map.
pub const OCTOSLAM_MAPPING_OFF: octoslam_mapping_policy = 4;

/// The registered part of a pose, T = (x, y, yaw): the base in the map frame (m, m, rad).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct octoslam_planar_pose {
    /// Base x in the map frame (m).
    pub x: f64,
    /// Base y in the map frame (m).
    pub y: f64,
    /// Yaw about the map z axis (rad).
    pub yaw: f64,
}

impl From<octoslam_planar_pose> for PlanarPose {
    fn from(p: octoslam_planar_pose) -> Self {
        PlanarPose::new(p.x, p.y, p.yaw)
    }
}

impl From<PlanarPose> for octoslam_planar_pose {
    fn from(p: PlanarPose) -> Self {
        octoslam_planar_pose {
            x: p.x,
            y: p.y,
            yaw: p.yaw,
        }
    }
}

/// A fixed mounting: translation (m) and roll, pitch, yaw (rad), composed as
/// Trans(x, y, z) · Rz(yaw) · Ry(pitch) · Rx(roll).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct octoslam_mount_pose {
    /// Forward offset (m).
    pub x: f64,
    /// Leftward offset (m).
    pub y: f64,
    /// Upward offset (m).
    pub z: f64,
    /// Rotation about x (rad).
    pub roll: f64,
    /// Rotation about y (rad).
    pub pitch: f64,
    /// Rotation about z (rad).
    pub yaw: f64,
}

/// The SLAM configuration most callers need (names as in the TOML configuration; the other
/// keys keep their defaults). Fill it with `octoslam_slam_config_default()`, change fields,
/// pass it to `octoslam_slam_new()`.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct octoslam_slam_config {
    /// `sizeof(octoslam_slam_config)`, set by `octoslam_slam_config_default()` (ABI evolution:
    /// see the header's notes on `octoslam_slam_config_default()`).
    pub struct_size: usize,
    /// `OCTOSLAM_MAP_MODE_3D` (default) or `OCTOSLAM_MAP_MODE_2D`.
    pub mode: octoslam_map_mode,
    /// `OCTOSLAM_MAPPING_AUTO` (default), `_CONSTANT`, `_THRESHOLD` or `_OFF` (localization in
    /// a map loaded with `octoslam_slam_map_read_path()`, mode 3d).
    pub mapping: octoslam_mapping_policy,
    /// Finest cell edge (m): the octree's leaf and the 2D grid's finest cell. Default 0.05.
    pub map_resolution: f64,
    /// Matching levels, 1–16. Default 3.
    pub map_multi_res_levels: u32,
    /// Threshold mapping: distance moved since the last insertion (m). Default 0.4.
    pub map_update_distance_thresh: f64,
    /// Threshold mapping: yaw turned since the last insertion (rad). Default 0.9.
    pub map_update_angle_thresh: f64,
    /// Endpoints at or below this range are dropped (m). Default 0.4.
    pub laser_min_dist: f64,
    /// Endpoints at or beyond this range are dropped (m). Default 30.
    pub laser_max_dist: f64,
    /// Mode 2d: lowest endpoint height relative to the laser kept (m). Default −1.
    pub laser_z_min_value: f64,
    /// Mode 2d: highest endpoint height relative to the laser kept (m). Default +1.
    pub laser_z_max_value: f64,
    /// The paper's unknown-space heuristic for matching on the octree. Default false.
    pub widen_unknown_space: bool,
    /// The laser in the base frame. Default identity.
    pub base_from_laser: octoslam_mount_pose,
    /// Added to a downward range's height (m). Default 0.
    pub altitude_offset: f64,
    /// Pose of the first scan (and after `octoslam_slam_reset()`). Default (0, 0, 0).
    pub initial_pose: octoslam_planar_pose,
    /// Memory budget of each map (bytes, `[map] max_memory_bytes`): a scan whose insertion
    /// could take the octree past it is refused with `OCTOSLAM_STATUS_OVER_BUDGET`. Default
    /// 8 GiB.
    pub max_memory_bytes: u64,
}

fn mode_value(mode: MapMode) -> octoslam_map_mode {
    match mode {
        MapMode::ThreeD => OCTOSLAM_MAP_MODE_3D,
        MapMode::TwoD => OCTOSLAM_MAP_MODE_2D,
    }
}

fn mapping_value(policy: MappingPolicy) -> octoslam_mapping_policy {
    match policy {
        MappingPolicy::Auto => OCTOSLAM_MAPPING_AUTO,
        MappingPolicy::Constant => OCTOSLAM_MAPPING_CONSTANT,
        MappingPolicy::Threshold => OCTOSLAM_MAPPING_THRESHOLD,
        MappingPolicy::Off => OCTOSLAM_MAPPING_OFF,
    }
}

fn parse_mode(v: octoslam_map_mode) -> crate::Result<MapMode> {
    match v {
        OCTOSLAM_MAP_MODE_3D => Ok(MapMode::ThreeD),
        OCTOSLAM_MAP_MODE_2D => Ok(MapMode::TwoD),
        other => Err(Error::Config(format!(
            "mode {other} (1 = OCTOSLAM_MAP_MODE_3D, 2 = OCTOSLAM_MAP_MODE_2D)"
        ))),
    }
}

fn parse_mapping(v: octoslam_mapping_policy) -> crate::Result<MappingPolicy> {
    match v {
        OCTOSLAM_MAPPING_AUTO => Ok(MappingPolicy::Auto),
        OCTOSLAM_MAPPING_CONSTANT => Ok(MappingPolicy::Constant),
        OCTOSLAM_MAPPING_THRESHOLD => Ok(MappingPolicy::Threshold),
        OCTOSLAM_MAPPING_OFF => Ok(MappingPolicy::Off),
        other => Err(Error::Config(format!(
            "mapping {other} (1 = AUTO, 2 = CONSTANT, 3 = THRESHOLD, 4 = OFF)"
        ))),
    }
}

impl From<&SlamConfig> for octoslam_slam_config {
    fn from(c: &SlamConfig) -> Self {
        let (m, f, l) = (&c.map, &c.filter, &c.frames.base_from_laser);
        octoslam_slam_config {
            struct_size: std::mem::size_of::<octoslam_slam_config>(),
            mode: mode_value(m.mode),
            mapping: mapping_value(m.mapping),
            map_resolution: m.map_resolution,
            map_multi_res_levels: u32::try_from(m.map_multi_res_levels).unwrap_or(u32::MAX),
            map_update_distance_thresh: m.map_update_distance_thresh,
            map_update_angle_thresh: m.map_update_angle_thresh,
            laser_min_dist: f.laser_min_dist,
            laser_max_dist: f.laser_max_dist,
            laser_z_min_value: f.laser_z_min_value,
            laser_z_max_value: f.laser_z_max_value,
            widen_unknown_space: m.widen_unknown_space,
            base_from_laser: octoslam_mount_pose {
                x: l.x,
                y: l.y,
                z: l.z,
                roll: l.roll,
                pitch: l.pitch,
                yaw: l.yaw,
            },
            altitude_offset: c.frames.altitude_offset,
            initial_pose: c.initial_pose.into(),
            max_memory_bytes: m.max_memory_bytes,
        }
    }
}

/// `INVALID_ARGUMENT` unless `struct_size` is one this version knows.
fn check_struct_size(struct_size: usize) -> FfiResult<()> {
    let known = std::mem::size_of::<octoslam_slam_config>();
    if struct_size != known {
        return Err(Failure::invalid(format!(
            "octoslam_slam_config.struct_size is {struct_size}, this library knows {known}: \
             fill the struct with octoslam_slam_config_default(sizeof(octoslam_slam_config), …)"
        )));
    }
    Ok(())
}

/// The validated [`SlamConfig`]: [`SlamConfig::default`] with the struct's fields written over
/// it (the grid's resolution and levels follow the map's).
///
/// # Errors
/// `INVALID_ARGUMENT` for an unknown `struct_size`; `CONFIG` for a bad value.
pub(crate) fn to_slam_config(c: &octoslam_slam_config) -> FfiResult<SlamConfig> {
    check_struct_size(c.struct_size)?;
    let mut config = SlamConfig::default();
    let (m, f) = (&mut config.map, &mut config.filter);
    m.mode = parse_mode(c.mode)?;
    m.mapping = parse_mapping(c.mapping)?;
    m.map_resolution = c.map_resolution;
    m.map_multi_res_levels = c.map_multi_res_levels as usize;
    m.map_update_distance_thresh = c.map_update_distance_thresh;
    m.map_update_angle_thresh = c.map_update_angle_thresh;
    m.widen_unknown_space = c.widen_unknown_space;
    m.max_memory_bytes = c.max_memory_bytes;
    f.laser_min_dist = c.laser_min_dist;
    f.laser_max_dist = c.laser_max_dist;
    f.laser_z_min_value = c.laser_z_min_value;
    f.laser_z_max_value = c.laser_z_max_value;
    config.grid.map_resolution = c.map_resolution;
    config.grid.map_multi_res_levels = c.map_multi_res_levels as usize;
    let l = &c.base_from_laser;
    config.frames.base_from_laser = MountPose {
        x: l.x,
        y: l.y,
        z: l.z,
        roll: l.roll,
        pitch: l.pitch,
        yaw: l.yaw,
    };
    config.frames.altitude_offset = c.altitude_offset;
    config.initial_pose = c.initial_pose.into();
    config.validate()?;
    Ok(config)
}

/// Fills `*out` with the default configuration (the values of an empty TOML file) and
/// `out->struct_size = struct_size`. Pass `sizeof(octoslam_slam_config)` as `struct_size`: it
/// tells the library how large the caller's struct is, so that a newer library never writes
/// past an older caller's struct (later versions only append fields).
///
/// Returns `OCTOSLAM_STATUS_OK`; `OCTOSLAM_STATUS_INVALID_ARGUMENT` when `struct_size` is not
/// a size this library knows (`*out` untouched); `OCTOSLAM_STATUS_NULL_ARGUMENT`.
///
/// Ownership: the caller keeps ownership of every argument; octoslam keeps no pointer after the call returns.
///
/// Thread safety: may be called from any thread at any time.
///
/// # Safety
/// `out` must be NULL or valid for writing `struct_size` bytes.
#[no_mangle]
pub unsafe extern "C" fn octoslam_slam_config_default(
    struct_size: usize,
    out: *mut octoslam_slam_config,
) -> octoslam_status {
    status_boundary(|| {
        let out = Out::new(out, "out")?;
        check_struct_size(struct_size)?;
        // SAFETY: `Out` checked it non-NULL and aligned; valid for one write per `# Safety`.
        unsafe { out.write(octoslam_slam_config::from(&SlamConfig::default())) };
        Ok(())
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn default_config() -> octoslam_slam_config {
        let mut c = std::mem::MaybeUninit::<octoslam_slam_config>::uninit();
        let size = std::mem::size_of::<octoslam_slam_config>();
        // SAFETY: test code: live handles and valid pointers made above.
        let s = unsafe { octoslam_slam_config_default(size, c.as_mut_ptr()) };
        assert_eq!(s, octoslam_status::Ok);
        // SAFETY: test code: live handles and valid pointers made above.
        unsafe { c.assume_init() }
    }

    #[test]
    fn the_default_struct_is_the_default_config() {
        let c = default_config();
        assert_eq!(c.struct_size, std::mem::size_of::<octoslam_slam_config>());
        assert_eq!(to_slam_config(&c).unwrap(), SlamConfig::default());
    }

    #[test]
    fn every_field_reaches_the_config() {
        let mut c = default_config();
        c.mode = OCTOSLAM_MAP_MODE_2D;
        c.mapping = OCTOSLAM_MAPPING_CONSTANT;
        c.map_resolution = 0.1;
        c.map_multi_res_levels = 2;
        c.laser_max_dist = 12.0;
        c.widen_unknown_space = true;
        c.base_from_laser.z = 0.2;
        c.initial_pose = octoslam_planar_pose {
            x: 1.0,
            y: -2.0,
            yaw: 0.5,
        };
        let s = to_slam_config(&c).unwrap();
        assert_eq!(
            (s.map.mode, s.map.mapping),
            (MapMode::TwoD, MappingPolicy::Constant)
        );
        assert_eq!(
            (s.grid.map_resolution, s.grid.map_multi_res_levels),
            (0.1, 2)
        );
        assert!(s.map.widen_unknown_space && s.filter.laser_max_dist == 12.0);
        assert_eq!(s.frames.base_from_laser.z, 0.2);
        assert_eq!(s.initial_pose, PlanarPose::new(1.0, -2.0, 0.5));
        assert_eq!(octoslam_slam_config::from(&s), c);
    }

    #[test]
    fn bad_values_are_config_errors_and_bad_sizes_invalid() {
        let good = default_config();
        let bad: [fn(&mut octoslam_slam_config); 5] = [
            |c| c.mode = 0,
            |c| c.mapping = 9,
            |c| c.map_resolution = 0.0,
            |c| c.laser_min_dist = 40.0,
            |c| c.initial_pose.yaw = f64::NAN,
        ];
        for change in bad {
            let mut c = good;
            change(&mut c);
            assert_eq!(
                to_slam_config(&c).unwrap_err().status,
                octoslam_status::Config
            );
        }
        let mut c = good;
        c.struct_size -= 8;
        let e = to_slam_config(&c).unwrap_err();
        assert_eq!(e.status, octoslam_status::InvalidArgument);
        let mut out = good;
        // SAFETY: test code: live handles and valid pointers made above.
        let s = unsafe { octoslam_slam_config_default(4, &mut out) };
        assert_eq!(s, octoslam_status::InvalidArgument);
        // SAFETY: test code: live handles and valid pointers made above.
        let s = unsafe { octoslam_slam_config_default(64, std::ptr::null_mut()) };
        assert_eq!(s, octoslam_status::NullArgument);
    }
}
