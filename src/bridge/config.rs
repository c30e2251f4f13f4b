//! `octoslam::SlamConfig` ↔ [`SlamConfig`]: the facade's named fields over the whole tree.
//!
//! Entry points: [`config_defaults`], [`config_from_toml`], [`config_to_toml`] (bridge
//! functions), [`to_slam_config`] (for `slam_new`).
//!
//! The C++ struct mirrors the fields a ROS node sets; everything else (matcher, grid, sensor
//! model …) travels in its `toml` text, so `fromToml` → `Slam` keeps the whole file.

use nalgebra::{Matrix3, Matrix4, Rotation3, Vector3};

use super::ffi::ConfigFields;
use super::status::{guard, BridgeResult};
use crate::config::{MapKind, MapMode, MappingPolicy, MountPose, SlamConfig};
use crate::math::{iso3_from_xyz_rpy, Iso3};
use crate::scan::PlanarPose;
use crate::{Error, Result};

/// Column-major 4×4 of a rigid transform.
pub fn iso3_to_array(pose: &Iso3) -> [f64; 16] {
    let m: Matrix4<f64> = pose.to_homogeneous();
    let mut out = [0.0; 16];
    out.copy_from_slice(m.as_slice());
    out
}

/// A mounting from a column-major 4×4: translation and roll/pitch/yaw of a rotation.
///
/// # Errors
/// [`Error::Config`] when a value is not finite or the upper-left 3×3 is not a rotation
/// (tolerance 1e-6).
fn mount_from_array(m: &[f64; 16]) -> Result<MountPose> {
    let m = Matrix4::from_column_slice(m);
    let r: Matrix3<f64> = m.fixed_view::<3, 3>(0, 0).into_owned();
    let orthonormal = (r.transpose() * r - Matrix3::identity()).amax() < 1e-6;
    if !m.iter().all(|v| v.is_finite()) || !orthonormal || (r.determinant() - 1.0).abs() > 1e-6 {
        return Err(Error::Config(format!(
            "frames: base_from_laser is not a finite rigid transform: {m}"
        )));
    }
    let (roll, pitch, yaw) = Rotation3::from_matrix_unchecked(r).euler_angles();
    let t: Vector3<f64> = m.fixed_view::<3, 1>(0, 3).into_owned();
    Ok(MountPose {
        x: t.x,
        y: t.y,
        z: t.z,
        roll,
        pitch,
        yaw,
    })
}

/// The fields of `config` and its whole tree as TOML.
fn to_fields(config: &SlamConfig) -> Result<ConfigFields> {
    let (map, filter, frames) = (&config.map, &config.filter, &config.frames);
    let b = &frames.base_from_laser;
    let base_from_laser = iso3_from_xyz_rpy(b.x, b.y, b.z, b.roll, b.pitch, b.yaw);
    Ok(ConfigFields {
        mode: u8::from(map.mode == MapMode::TwoD),
        mapping: match map.effective_mapping() {
            MappingPolicy::Threshold => 1,
            MappingPolicy::Off => 2,
            _ => 0,
        },
        map_kind: u8::from(map.kind == MapKind::Sdf),
        map_resolution: map.map_resolution,
        map_multi_res_levels: i32::try_from(map.map_multi_res_levels).unwrap_or(i32::MAX),
        map_update_distance_thresh: map.map_update_distance_thresh,
        map_update_angle_thresh: map.map_update_angle_thresh,
        laser_min_dist: filter.laser_min_dist,
        laser_max_dist: filter.laser_max_dist,
        laser_z_min_value: filter.laser_z_min_value,
        laser_z_max_value: filter.laser_z_max_value,
        widen_unknown_space: map.widen_unknown_space,
        base_from_laser: iso3_to_array(&base_from_laser),
        altitude_offset: frames.altitude_offset,
        initial_pose: [
            config.initial_pose.x,
            config.initial_pose.y,
            config.initial_pose.yaw,
        ],
        toml: config.to_toml_string()?,
    })
}

/// The tree of `fields.toml` (defaults when empty) with the named fields written over it,
/// validated. `[grid]`'s resolution and levels follow `[map]`'s.
///
/// # Errors
/// [`Error::Config`] for bad TOML, a bad field value or a failed validation.
pub fn to_slam_config(fields: &ConfigFields) -> Result<SlamConfig> {
    let mut c = if fields.toml.trim().is_empty() {
        SlamConfig::default()
    } else {
        SlamConfig::from_toml_str(&fields.toml)?
    };
    c.map.mode = match fields.mode {
        0 => MapMode::ThreeD,
        1 => MapMode::TwoD,
        m => return Err(Error::Config(format!("map: mode value {m}"))),
    };
    c.map.mapping = match fields.mapping {
        0 => MappingPolicy::Constant,
        1 => MappingPolicy::Threshold,
        2 => MappingPolicy::Off,
        m => return Err(Error::Config(format!("map: mapping value {m}"))),
    };
    c.map.kind = match fields.map_kind {
        0 => MapKind::Occupancy,
        1 => MapKind::Sdf,
        k => return Err(Error::Config(format!("map: kind value {k}"))),
    };
    c.map.map_resolution = fields.map_resolution;
    c.map.map_multi_res_levels = usize::try_from(fields.map_multi_res_levels)
        .map_err(|_| Error::Config("map: map_multi_res_levels must be >= 1".into()))?;
    c.map.map_update_distance_thresh = fields.map_update_distance_thresh;
    c.map.map_update_angle_thresh = fields.map_update_angle_thresh;
    c.map.widen_unknown_space = fields.widen_unknown_space;
    c.filter.laser_min_dist = fields.laser_min_dist;
    c.filter.laser_max_dist = fields.laser_max_dist;
    c.filter.laser_z_min_value = fields.laser_z_min_value;
    c.filter.laser_z_max_value = fields.laser_z_max_value;
    c.frames.base_from_laser = mount_from_array(&fields.base_from_laser)?;
    c.frames.altitude_offset = fields.altitude_offset;
    let [x, y, yaw] = fields.initial_pose;
    c.initial_pose = PlanarPose::new(x, y, yaw);
    c.grid.map_resolution = c.map.map_resolution;
    c.grid.map_multi_res_levels = c.map.map_multi_res_levels;
    c.validate()?;
    Ok(c)
}

/// `SlamConfig::defaults()`.
pub fn config_defaults() -> BridgeResult<ConfigFields> {
    guard(|| to_fields(&SlamConfig::default()))
}

/// `SlamConfig::fromToml`: the whole Rust tree (missing keys take the defaults).
pub fn config_from_toml(text: &[u8]) -> BridgeResult<ConfigFields> {
    guard(|| {
        let text = std::str::from_utf8(text)
            .map_err(|e| Error::Config(format!("TOML text is not UTF-8: {e}")))?;
        to_fields(&SlamConfig::from_toml_str(text)?)
    })
}

/// `SlamConfig::toToml`: the whole tree with the named fields applied.
pub fn config_to_toml(fields: &ConfigFields) -> BridgeResult<String> {
    guard(|| to_slam_config(fields)?.to_toml_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fields_round_trip_and_override_the_tree() {
        let mut fields = config_defaults().unwrap();
        assert_eq!((fields.mode, fields.mapping), (0, 0));
        assert_eq!(to_slam_config(&fields).unwrap().map.map_resolution, 0.05);
        let text =
            "[matcher]\nfine_iterations = 9\n[frames]\nbase_from_laser = { z = 0.1, yaw = 0.3 }\n";
        fields = config_from_toml(text.as_bytes()).unwrap();
        fields.map_resolution = 0.1;
        fields.mode = 1;
        fields.mapping = 1;
        let c = to_slam_config(&fields).unwrap();
        assert_eq!(c.matcher.fine_iterations, 9, "the tree survives");
        assert_eq!((c.map.map_resolution, c.grid.map_resolution), (0.1, 0.1));
        let b = c.frames.base_from_laser;
        assert!((b.z - 0.1).abs() < 1e-12 && (b.yaw - 0.3).abs() < 1e-12 && b.roll.abs() < 1e-12);
        let again = config_from_toml(config_to_toml(&fields).unwrap().as_bytes()).unwrap();
        assert_eq!(to_slam_config(&again).unwrap(), c);
    }

    #[test]
    fn bad_fields_are_config_errors() {
        let mut f = config_defaults().unwrap();
        f.map_resolution = 0.0;
        assert_eq!(config_to_toml(&f).unwrap_err().status, 7);
        let mut f = config_defaults().unwrap();
        f.base_from_laser[0] = 2.0; // a scaled axis is not a rotation
        assert_eq!(config_to_toml(&f).unwrap_err().status, 7);
        assert_eq!(config_from_toml(b"[map]\nnope = 1").unwrap_err().status, 7);
        assert_eq!(config_from_toml(&[0xff, 0xfe]).unwrap_err().status, 7);
    }
}
