//! `map.kind`: whether scans are registered against the occupancy maps (the octree in mode
//! "3d", the grid pyramid in mode "2d") or against signed-distance maps of the same dimension
//! (docs/design.md §18.9), and the signed-distance maps' settings (`[map.sdf]`).
//!
//! Entry points: [`MapKind`], [`MapConfig::sdf_config`].

use super::MapConfig;
use crate::sdf::SdfConfig;
use serde::{Deserialize, Serialize};

/// The kind of registration map.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum MapKind {
    /// Occupancy: the octree (mode "3d") or the grid pyramid (mode "2d").
    #[default]
    Occupancy,
    /// Signed distance: a sparse 3D volume (mode "3d") or a dense 2D grid (mode "2d"); the
    /// octree is still built from every mapped scan (for saving and publishing).
    Sdf,
}

impl MapConfig {
    /// The signed-distance maps' settings: `[map.sdf]` with the cell edge and the number of
    /// levels of the map (`map_resolution`, `map_multi_res_levels`).
    pub fn sdf_config(&self) -> SdfConfig {
        SdfConfig {
            resolution: self.map_resolution,
            levels: self.map_multi_res_levels,
            ..self.sdf.clone()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kind_and_sdf_settings_from_toml() {
        let c: MapConfig = toml::from_str(
            "kind = \"sdf\"\nmap_resolution = 0.1\n[sdf]\nrange_sigma = 0.01\nfalloff = \"exponential\"",
        )
        .unwrap();
        assert_eq!(c.kind, MapKind::Sdf);
        let sdf = c.sdf_config();
        assert_eq!(
            (sdf.resolution, sdf.levels, sdf.range_sigma),
            (0.1, 3, 0.01)
        );
        assert!(c.validate().is_ok());
        assert_eq!(MapConfig::default().kind, MapKind::Occupancy);
        let bad: MapConfig = toml::from_str("[sdf]\nrange_sigma = -1.0").unwrap();
        assert!(bad.validate().is_err());
        assert!(toml::from_str::<MapConfig>("kind = \"tsdf\"").is_err());
    }
}
