//! One configuration tree for the whole pipeline, with defaults, [`SlamConfig::validate`] and
//! TOML load/save. Names follow hector_mapping where the meaning is the same, OctoMap's
//! vocabulary for the sensor model.
//!
//! Entry points: [`SlamConfig`] (`from_toml_str`, `to_toml_string`, `load`, `save`,
//! `validate`; the default and the preset [`SlamConfig::for_planar_logs`]); the sections
//! [`MapConfig`] (with [`MapMode`], [`MappingPolicy`]), [`FramesConfig`] (with [`MountPose`])
//! [`AltitudeConfig`], [`BoundsConfig`] and [`LocalizationConfig`] live in [`map`], [`frames`],
//! [`altitude`], [`bounds`] and [`localization`]; [`removed`] lists the
//! keys this version no longer reads. hector_slam's own matcher is
//! [`MatcherConfig::hector`].
//!
//! ```toml
//! [map]                       # what is mapped, when, and how (MapConfig)
//! mode = "3d"                 # "3d": OctoSLAM on the octree; "2d": the Hector baseline
//! mapping = "auto"            # "constant", "threshold" (map_update_*_thresh), "auto":
//!                             # constant in 3d, threshold in 2d; "off": localize in a
//!                             # loaded map without changing it (mode 3d)
//! map_resolution = 0.05
//! [filter]                    # beam filter (crate::scan::FilterConfig)
//! laser_max_dist = 5.6
//! [matcher]                   # Gauss–Newton (crate::matching::MatcherConfig)
//! [grid]                      # the 2D map of mode "2d" (crate::grid2d::GridConfig)
//! [frames]                    # base_from_laser = { z = 0.1 }, altitude_offset
//! [altitude]                  # floor_step_threshold, max_climb_rate (AltitudeConfig)
//! [bounds]                    # max_prior_step, max_prior_turn, max_altitude, max_position
//! [initial_pose]              # x, y, yaw
//! [localization]              # search_radius, search_yaw: the start in a loaded map
//! ```
//!
//! `map.map_resolution` and `map.map_multi_res_levels` are the single source of the map's
//! resolution and level count in both modes. `[grid]` may repeat them but must agree; when a
//! TOML file leaves them out of `[grid]` they are copied from `[map]`.

pub mod altitude;
pub mod bounds;
pub mod frames;
pub mod localization;
pub mod map;
pub mod map_kind;
pub mod removed;

pub use altitude::AltitudeConfig;
pub use bounds::BoundsConfig;
pub use frames::{FramesConfig, MountPose};
pub use localization::LocalizationConfig;
pub use map::{MapConfig, MapMode, MappingPolicy};
pub use map_kind::MapKind;

use crate::grid2d::GridConfig;
use crate::matching::{CorrelativeStart, MatcherConfig};
use crate::math::Iso3;
use crate::scan::{FilterConfig, PlanarPose};
use crate::{Error, Result};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// The whole configuration (module docs show the TOML layout). [`SlamConfig::default`] is
/// every section's default, the matcher included ([`MatcherConfig::default`], the pipeline's).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SlamConfig {
    /// The map: mode, policy, resolution, sensor model.
    pub map: MapConfig,
    /// Beam filter.
    pub filter: FilterConfig,
    /// Gauss–Newton registration.
    pub matcher: MatcherConfig,
    /// The 2D grid of mode "2d"; its `map_resolution` / `map_multi_res_levels` must equal
    /// `[map]`'s (module docs).
    pub grid: GridConfig,
    /// Fixed frames.
    pub frames: FramesConfig,
    /// Height from a downward range sensor: floor steps.
    pub altitude: AltitudeConfig,
    /// Physical bounds of the inputs ([`bounds`]).
    pub bounds: BoundsConfig,
    /// Pose T = (x, y, ψ) of the first scan (m, m, rad). Default the origin.
    pub initial_pose: PlanarPose,
    /// The search that starts tracking in a loaded prior map ([`localization`]).
    pub localization: LocalizationConfig,
}

/// Writes `over` into `base`, table by table (keys of `over` win).
fn merge_tables(base: &mut toml::Table, over: toml::Table) {
    for (key, value) in over {
        match (base.get_mut(&key), value) {
            (Some(toml::Value::Table(b)), toml::Value::Table(o)) => merge_tables(b, o),
            (_, value) => {
                base.insert(key, value);
            }
        }
    }
}

impl SlamConfig {
    /// The preset `octoslam run --carmen` uses without `--config`: a ground robot's planar logs
    /// (CARMEN) in mode "2d" with the odometry prior, four matching levels (40 cm coarsest
    /// cells for the larger motion between keyframes), 12 fine / 8 coarse Gauss–Newton steps,
    /// a stronger pull towards the odometry prediction (200 instead of 40) and a local grid of
    /// the last 20 mapped scans (`grid.window_scans`); together they lowered the keyframe error
    /// on the Intel, ACES and FR079 logs (docs/experiments.md §5). A ground robot does not
    /// accelerate by tilting: the multirotor model is off (`matcher.tilt_acceleration`).
    /// Without odometry (`--odometry none`) the match starts with the correlative search
    /// (`matcher.unaided_correlative_start`, docs/design.md §8.6).
    pub fn for_planar_logs() -> Self {
        let mut config = Self::default();
        config.map.mode = MapMode::TwoD;
        config.map.map_multi_res_levels = 4;
        config.grid.map_multi_res_levels = 4;
        config.matcher.fine_iterations = 12;
        config.matcher.coarse_iterations = 8;
        config.matcher.prior_weight_translation = 200.0;
        config.matcher.prior_weight_rotation = 200.0;
        config.matcher.tilt_acceleration = false;
        config.grid.window_scans = 20;
        // Without odometry (docs/design.md §8.6): the correlative start over the keyframes'
        // ~1 m / 35°, a weak pull towards the constant-velocity prediction, which is carried
        // over at most 1 s. With odometry these keys are not used.
        config.matcher.unaided_correlative_start = CorrelativeStart::Both;
        config.matcher.correlative_window_translation = 1.0;
        config.matcher.correlative_window_rotation = 35f64.to_radians();
        config.matcher.unaided_prior_weight_translation = 0.6;
        config.matcher.constant_velocity_horizon = 1.0;
        // Keyframes seconds apart: each registered move is a fresh velocity measurement, so
        // the fixed half of eq. (49) rather than a time constant (eq. (58)).
        config.matcher.velocity_time_constant = 0.0;
        config
    }

    /// In mode "2d": the grid pyramid at its largest ([`GridConfig::max_bytes`]) must fit in
    /// `[map] max_memory_bytes` (a grid of 2²⁰ cells a side would take 8 TiB).
    fn check_grid_budget(&self) -> Result<()> {
        let (bytes, max) = (self.grid.max_bytes(), self.map.max_memory_bytes);
        if self.map.mode == MapMode::TwoD && bytes > max {
            return Err(Error::Config(format!(
                "grid: map_size / map_max_size allow {bytes} bytes of cells, over [map] \
                 max_memory_bytes = {max}"
            )));
        }
        Ok(())
    }

    /// Checks every section.
    ///
    /// # Errors
    /// [`Error::Config`] naming the first bad field.
    pub fn validate(&self) -> Result<()> {
        self.map.validate()?;
        self.filter.validate()?;
        self.matcher.validate()?;
        self.grid.validate()?;
        self.altitude.validate()?;
        self.bounds.validate()?;
        self.localization.validate()?;
        if self.grid.map_resolution != self.map.map_resolution
            || self.grid.map_multi_res_levels != self.map.map_multi_res_levels
        {
            return Err(Error::Config(format!(
                "grid: map_resolution / map_multi_res_levels ({} / {}) differ from [map]'s ({} / {})",
                self.grid.map_resolution,
                self.grid.map_multi_res_levels,
                self.map.map_resolution,
                self.map.map_multi_res_levels
            )));
        }
        self.check_grid_budget()?;
        let pose = &self.initial_pose;
        let finite = [pose.x, pose.y, pose.yaw].iter().all(|v| v.is_finite());
        if !finite
            || !self.frames.base_from_laser.is_finite()
            || !self.frames.altitude_offset.is_finite()
        {
            return Err(Error::Config(
                "frames / initial_pose: values must be finite".into(),
            ));
        }
        Ok(())
    }

    /// Parses TOML and validates it. Missing keys take [`SlamConfig::default`]'s values;
    /// `[grid]`'s resolution and levels default to `[map]`'s.
    ///
    /// # Errors
    /// [`Error::Config`] for a syntax error, a key this version no longer reads (the message
    /// names it and says why it went: [`removed`]), an unknown key, a wrong type or a failed
    /// [`SlamConfig::validate`].
    pub fn from_toml_str(text: &str) -> Result<Self> {
        let config_error = |e: toml::de::Error| Error::Config(e.to_string());
        let table: toml::Table = toml::from_str(text).map_err(config_error)?;
        removed::check(&table)?;
        let grid = table.get("grid").and_then(toml::Value::as_table);
        let has = |key: &str| grid.is_some_and(|g| g.contains_key(key));
        let (has_resolution, has_levels) = (has("map_resolution"), has("map_multi_res_levels"));
        let mut merged = toml::Table::try_from(SlamConfig::default())
            .map_err(|e| Error::Config(e.to_string()))?;
        merge_tables(&mut merged, table);
        let mut config: SlamConfig = merged.try_into().map_err(config_error)?;
        if !has_resolution {
            config.grid.map_resolution = config.map.map_resolution;
        }
        if !has_levels {
            config.grid.map_multi_res_levels = config.map.map_multi_res_levels;
        }
        config.validate()?;
        Ok(config)
    }

    /// The configuration as TOML (every key written, so the file documents the defaults).
    ///
    /// # Errors
    /// [`Error::Config`] if a value cannot be written (not for a validated configuration).
    pub fn to_toml_string(&self) -> Result<String> {
        toml::to_string(self).map_err(|e| Error::Config(e.to_string()))
    }

    /// Reads and validates a TOML file.
    ///
    /// # Errors
    /// [`Error::Io`] if the file cannot be read; otherwise as [`SlamConfig::from_toml_str`].
    pub fn load(path: impl AsRef<Path>) -> Result<Self> {
        Self::from_toml_str(&std::fs::read_to_string(path)?)
    }

    /// Writes the configuration as a TOML file.
    ///
    /// # Errors
    /// [`Error::Io`] if the file cannot be written.
    pub fn save(&self, path: impl AsRef<Path>) -> Result<()> {
        std::fs::write(path, self.to_toml_string()?)?;
        Ok(())
    }

    /// `frames.base_from_laser` as a transform.
    pub fn base_from_laser(&self) -> Iso3 {
        self.frames.base_from_laser.to_iso3()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_validate_and_match_hector_and_octomap_server() {
        let c = SlamConfig::default();
        c.validate().unwrap();
        let m = &c.map;
        assert_eq!((m.mode, m.mapping), (MapMode::ThreeD, MappingPolicy::Auto));
        assert_eq!(m.effective_mapping(), MappingPolicy::Constant);
        let two_d = MapConfig {
            mode: MapMode::TwoD,
            ..MapConfig::default()
        };
        assert_eq!(two_d.effective_mapping(), MappingPolicy::Threshold);
        assert_eq!(
            (m.map_update_distance_thresh, m.map_update_angle_thresh),
            (0.4, 0.9)
        );
        assert_eq!((m.map_resolution, m.map_multi_res_levels), (0.05, 3));
        assert_eq!(
            (
                m.prob_hit,
                m.prob_miss,
                m.clamping_thres_min,
                m.clamping_thres_max
            ),
            (0.7, 0.45, 0.12, 0.97)
        );
        assert_eq!(c.base_from_laser(), Iso3::identity());
    }

    #[test]
    fn planar_log_preset_is_2d_valid_and_keeps_grid_and_map_levels_equal() {
        let c = SlamConfig::for_planar_logs();
        c.validate().unwrap();
        assert_eq!(c.map.mode, MapMode::TwoD);
        assert_eq!(
            (c.map.map_multi_res_levels, c.grid.map_multi_res_levels),
            (4, 4)
        );
        let d = SlamConfig::default();
        assert_eq!((c.filter, c.frames), (d.filter, d.frames));
        // Without odometry: the correlative start; the default leaves every such key off.
        assert_eq!(c.matcher.unaided_correlative_start, CorrelativeStart::Both);
        assert_eq!(c.matcher.correlative_start, CorrelativeStart::Off);
        assert_eq!(c.matcher.constant_velocity_horizon, 1.0);
        assert_eq!(c.matcher.velocity_time_constant, 0.0);
        assert_eq!(d.matcher.velocity_time_constant, 0.2);
        assert_eq!(d.matcher.unaided_correlative_start, CorrelativeStart::Off);
        assert_eq!(
            (
                d.matcher.unaided_prior_weight_translation,
                d.matcher.constant_velocity_horizon
            ),
            (0.0, 0.0)
        );
    }

    #[test]
    fn toml_round_trip() {
        let mut c = SlamConfig::default();
        c.map.mode = MapMode::TwoD;
        c.map.mapping = MappingPolicy::Threshold;
        c.map.no_return_clear_distance = Some(4.0);
        c.filter.laser_max_dist = 5.6;
        c.matcher.max_translation_step = Some(0.3);
        c.frames.base_from_laser.z = 0.12;
        c.initial_pose = PlanarPose::new(1.0, -2.0, 0.5);
        let text = c.to_toml_string().unwrap();
        assert!(
            text.contains("mode = \"2d\"") && text.contains("mapping = \"threshold\""),
            "{text}"
        );
        assert_eq!(SlamConfig::from_toml_str(&text).unwrap(), c);
        let path =
            std::env::temp_dir().join(format!("octoslam-config-{}.toml", std::process::id()));
        c.save(&path).unwrap();
        assert_eq!(SlamConfig::load(&path).unwrap(), c);
        std::fs::remove_file(&path).unwrap();
    }

    #[test]
    fn partial_toml_takes_defaults_and_grid_follows_map() {
        let c = SlamConfig::from_toml_str(
            "[map]\nmode = \"2d\"\nmap_resolution = 0.1\nmap_multi_res_levels = 2\n\
             [frames]\nbase_from_laser = { z = 0.2 }\n",
        )
        .unwrap();
        assert_eq!(
            (c.grid.map_resolution, c.grid.map_multi_res_levels),
            (0.1, 2)
        );
        assert_eq!(
            (c.frames.base_from_laser.z, c.frames.base_from_laser.x),
            (0.2, 0.0)
        );
        assert_eq!(c.matcher, MatcherConfig::default());
        let partial = SlamConfig::from_toml_str("[matcher]\nfine_iterations = 9").unwrap();
        assert!(partial.matcher.backtracking && partial.matcher.fine_iterations == 9);
    }

    #[test]
    fn validate_and_parse_errors() {
        let with = |f: fn(&mut SlamConfig)| {
            let mut c = SlamConfig::default();
            f(&mut c);
            c.validate()
        };
        assert!(with(|c| c.map.map_resolution = 0.0).is_err());
        assert!(with(|c| c.map.map_multi_res_levels = 17).is_err());
        assert!(with(|c| c.map.prob_hit = 0.99).is_err()); // above clamping_thres_max
        assert!(with(|c| c.map.prob_miss = 0.6).is_err());
        assert!(with(|c| c.map.map_update_angle_thresh = f64::NAN).is_err());
        assert!(with(|c| c.map.max_range = Some(-1.0)).is_err());
        assert!(with(|c| c.map.no_return_clear_distance = Some(0.0)).is_err());
        assert!(with(|c| c.filter.laser_min_dist = 50.0).is_err());
        assert!(with(|c| c.matcher.fine_iterations = 0).is_err());
        assert!(with(|c| c.grid.map_resolution = 0.1).is_err()); // disagrees with [map]
        assert!(with(|c| c.frames.altitude_offset = f64::INFINITY).is_err());
        assert!(with(|c| c.altitude.floor_step_threshold = -0.1).is_err());
        assert!(with(|c| c.altitude.max_climb_rate = f64::NAN).is_err());
        assert!(with(|c| c.initial_pose.yaw = f64::NAN).is_err());
        assert!(with(|c| c.map.max_memory_bytes = 1000).is_err());
        let huge_grid = |c: &mut SlamConfig| {
            c.map.mode = MapMode::TwoD;
            c.grid.map_size = 1 << 20;
            c.grid.map_max_size = 1 << 20;
        };
        let e = with(huge_grid).unwrap_err().to_string();
        assert!(e.contains("over [map] max_memory_bytes"), "{e}");
        for text in [
            "[map]\nmode = \"4d\"",
            "[map]\nmap_reslution = 0.1",
            "[map]\nmap_resolution = \"fine\"",
            "[grid]\nmap_resolution = 0.1",
            "[initial_pose]\nx = \"one\"",
            "not toml",
        ] {
            assert!(
                matches!(SlamConfig::from_toml_str(text), Err(Error::Config(_))),
                "{text}"
            );
        }
        assert!(matches!(
            SlamConfig::load("/nonexistent/octoslam.toml"),
            Err(Error::Io(_))
        ));
    }
}
